#include "sweep/evaluate.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <string>

#include "core/error.h"

namespace gs::sweep {

std::vector<BridgeGuard> find_bridges(const Geodesic& geo, const std::vector<bool>& artificial,
                                      double sensor_range) {
  std::vector<BridgeGuard> out;
  const int n = geo.size();
  if (artificial.empty()) return out;
  if (static_cast<int>(artificial.size()) != n)
    throw Error("polygon has " + std::to_string(n) + " vertices but " +
                std::to_string(artificial.size()) + " artificial flags");
  std::vector<int> twin(n, -1);
  for (int i = 0; i < n; ++i) {
    if (!artificial[i] || twin[i] >= 0) continue;
    for (int j = 0; j < n; ++j) {
      if (j == i || !artificial[j] || twin[j] >= 0) continue;
      if (geo.vertex(i) == geo.vertex(j + 1) && geo.vertex(i + 1) == geo.vertex(j)) {
        twin[i] = j;
        twin[j] = i;
        out.push_back({i, j, geo.edge_length(i) / (2 * sensor_range)});
        break;
      }
    }
    if (twin[i] < 0)
      throw Error("artificial edge " + std::to_string(i) + " has no coincident opposite edge (not a bridge)");
  }
  return out;
}

bool bridge_open(const BridgeGuard& bridge, const std::vector<char>& reached) {
  const int n = static_cast<int>(reached.size());
  auto state = [&](int s) {  // 0 untouched, 1 partly cleared, 2 closed
    if (!reached[s]) return 0;
    return reached[(s + 1) % n] && reached[(s + n - 1) % n] ? 2 : 1;
  };
  const int a = state(bridge.side_a), b = state(bridge.side_b);
  return !((a == 0 && b == 0) || (a == 2 && b == 2));
}

bool bridge_open_during(const BridgeGuard& bridge, std::vector<char>& reached, int edge) {
  if (bridge_open(bridge, reached)) return true;
  const char was = reached[edge];
  reached[edge] = 1;
  const bool open = bridge_open(bridge, reached);
  reached[edge] = was;
  return open;
}

void check_order(int n, int root, const std::vector<int>& order) {
  if (root < 0 || root >= n)
    throw Error("root edge " + std::to_string(root) + " is not an edge of a polygon with " +
                std::to_string(n) + " edges");
  std::vector<char> seen(n, 0);
  seen[root] = 1;
  for (int e : order) {
    if (e < 0 || e >= n) throw Error("order names edge " + std::to_string(e) + ", polygon has " + std::to_string(n));
    if (seen[e]) throw Error("order reaches edge " + std::to_string(e) + " twice (or reaches the root)");
    seen[e] = 1;
  }
  if (static_cast<int>(order.size()) != n - 1)
    throw Error("order must list every edge except the root exactly once: got " +
                std::to_string(order.size()) + " of " + std::to_string(n - 1));
}

namespace {

// B(S) from its definition: the sum over the circular gaps between consecutive members.
double blocking(const CostModel& costs, const std::set<int>& s) {
  if (s.size() == 1) return costs.block(*s.begin(), *s.begin());
  double sum = 0;
  for (auto it = s.begin(); it != s.end(); ++it) {
    auto next = std::next(it) == s.end() ? s.begin() : std::next(it);
    sum += costs.block(*it, *next);
  }
  return sum;
}

// Guards of the bridges open before or after the step: the bridge is a door into contaminated
// space for the whole step in either case.
double guards(const std::vector<BridgeGuard>& bridges, std::vector<char>& reached, int edge) {
  double sum = 0;
  for (const auto& g : bridges)
    if (bridge_open_during(g, reached, edge)) sum += g.cost;
  return sum;
}

}  // namespace

Evaluation evaluate(const CostModel& costs, const std::vector<BridgeGuard>& bridges, int root,
                    const std::vector<int>& order) {
  const int n = costs.size();
  check_order(n, root, order);
  Evaluation ev;
  std::set<int> s{root};
  std::vector<char> reached(n, 0);
  reached[root] = 1;
  ev.cost_adapted = guards(bridges, reached, root);
  for (int o : order) {
    auto after = s.upper_bound(o);
    int b = after == s.end() ? *s.begin() : *after;
    int a = after == s.begin() ? *s.rbegin() : *std::prev(after);
    SplitEvent e;
    e.edge = o;
    e.left = a;
    e.right = b;
    double c = costs.split(o, a, b, &e.split_point);
    e.step_cost = blocking(costs, s) - costs.block(a, b) + c;
    e.adapted_step_cost = e.step_cost + guards(bridges, reached, o);
    s.insert(o);
    reached[o] = 1;
    e.blocking_after = blocking(costs, s);
    ev.cost_2d = std::max(ev.cost_2d, e.step_cost);
    ev.cost_adapted = std::max(ev.cost_adapted, e.adapted_step_cost);
    ev.events.push_back(e);
  }
  return ev;
}

}  // namespace gs::sweep
