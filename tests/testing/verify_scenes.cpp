#include "testing/verify_scenes.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/terrain.h"

namespace gs::testing {

Terrain25D verify_open_field(int cols, int rows, double resolution) {
  Terrain25D t;
  t.height = Grid<float>(cols, rows, 0.0f);
  t.terrain = Grid<Terrain>(cols, rows, Terrain::free);
  t.reachable = Grid<uint8_t>(cols, rows, 1);
  t.geo.origin_x = 0;
  t.geo.origin_y = rows * resolution;
  t.geo.resolution = resolution;
  return t;
}

Terrain25D verify_corridor(int length, int width, double resolution, double wall_height) {
  Terrain25D t = verify_open_field(length, width + 2, resolution);
  for (int c = 0; c < length; ++c)
    for (int r : {0, width + 1}) {
      t.terrain.at(c, r) = Terrain::wall;
      t.height.at(c, r) = static_cast<float>(wall_height);
    }
  verify_set_reachable(t, Cell{0, 1});
  return t;
}

void verify_set_reachable(Terrain25D& terrain, Cell start) {
  std::optional<Cell> s;
  if (start.col >= 0) s = start;
  terrain.reachable = reachable_free_space(terrain.terrain, s);
}

Plan line_sweep_plan(const LineSweep& w) {
  Plan plan;
  plan.team_size = w.uavs;
  plan.uavs.resize(static_cast<size_t>(w.uavs));
  const int steps = 1 + static_cast<int>(std::ceil((w.x_end - w.x_start) / w.step - 1e-9));
  for (int k = 0; k < steps; ++k) {
    const double x = std::min(w.x_start + k * w.step, w.x_end);
    const double t = (x - w.x_start) / w.speed;
    for (int j = 0; j < w.uavs; ++j) {
      const double y = w.y_low + (j + 0.5) * (w.y_high - w.y_low) / w.uavs;
      UavPlan& u = plan.uavs[static_cast<size_t>(j)];
      u.waypoints.push_back({x, y, w.z});
      u.planned_arrival.push_back(t);
      u.pose.push_back(j);
    }
  }
  plan.planned_mission_time = plan.uavs.front().planned_arrival.back();
  plan.planned_total_distance = w.uavs * (w.x_end - w.x_start);
  return plan;
}

std::vector<FlightSample> flight_log_of(const Plan& plan, double rate) {
  const size_t n = plan.uavs.size(), steps = plan.uavs.front().waypoints.size();
  // Per step: departure (the previous step's last arrival) and each UAV's arrival.
  std::vector<double> depart(steps, 0.0), finish(steps, 0.0);
  double start = 0;
  for (size_t k = 0; k < steps; ++k) {
    depart[k] = start;
    for (size_t i = 0; i < n; ++i) start = std::max(start, plan.uavs[i].planned_arrival[k]);
    finish[k] = start;
  }
  std::vector<FlightSample> out;
  const long samples = static_cast<long>(std::floor(finish.back() * rate + 1e-9)) + 1;
  for (long s = 0; s < samples; ++s) {
    const double t = static_cast<double>(s) / rate;
    size_t k = 0;
    while (k + 1 < steps && t > finish[k]) ++k;
    for (size_t i = 0; i < n; ++i) {
      const UavPlan& u = plan.uavs[i];
      const Point3 a = k == 0 ? (plan.launch.empty() ? u.waypoints[0] : plan.launch[i]) : u.waypoints[k - 1];
      const Point3 b = u.waypoints[k];
      const double arrive = std::max(u.planned_arrival[k], depart[k]);
      const double f = arrive > depart[k] ? std::clamp((t - depart[k]) / (arrive - depart[k]), 0.0, 1.0) : 1.0;
      FlightSample row;
      row.t = t;
      row.uav = static_cast<int>(i);
      row.step = static_cast<int>(k);
      row.position = {a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f, a.z + (b.z - a.z) * f};
      row.waiting = f >= 1.0;
      out.push_back(row);
    }
  }
  return out;
}

}  // namespace gs::testing
