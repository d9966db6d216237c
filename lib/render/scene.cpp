// Scene helpers shared by the pictures.
#include <algorithm>
#include <set>

#include "render/render.h"

namespace gs::render {

int Scene::team_size() const {
  if (plan && plan->team_size > 0) return plan->team_size;
  if (poses && poses->team_size > 0) return poses->team_size;
  if (flight && !flight->empty()) {
    std::set<int> ids;
    for (const FlightSample& s : *flight) ids.insert(s.uav);
    return static_cast<int>(ids.size());
  }
  if (sweep && sweep->team_estimate_adapted > 0) return sweep->team_estimate_adapted;
  return 0;
}

std::string Scene::caption() const {
  std::string out = map_name.empty() ? std::string("map") : map_name;
  if (const int n = team_size(); n > 0) out += " - " + std::to_string(n) + (n == 1 ? " UAV" : " UAVs");
  return out;
}

std::vector<int> pick_steps(int count, int wanted) {
  std::vector<int> out;
  if (count <= 0 || wanted <= 0) return out;
  if (wanted == 1 || count == 1) return {count - 1};
  const int n = std::min(count, wanted);
  for (int i = 0; i < n; ++i) {
    const int s = static_cast<int>((static_cast<long long>(i) * (count - 1) + (n - 1) / 2) / (n - 1));
    if (out.empty() || s != out.back()) out.push_back(s);
  }
  return out;
}

}  // namespace gs::render
