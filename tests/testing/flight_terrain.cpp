#include "testing/flight_terrain.h"

#include <algorithm>
#include <random>

#include "core/motion.h"

namespace gs::testing {

void raise_block(Terrain25D& terrain, double x0, double y0, double x1, double y1, double height) {
  for (int r = 0; r < terrain.height.rows; ++r)
    for (int c = 0; c < terrain.height.cols; ++c) {
      const Point2 p = terrain.geo.cell_centre(c, r);
      if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1)
        terrain.height.at(c, r) = static_cast<float>(height);
    }
}

PoseSet random_pose_set(uint32_t seed, int steps, int max_team, double extent, double z) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, extent);
  std::uniform_int_distribution<int> count(1, max_team);
  std::uniform_int_distribution<int> full_step(0, steps - 1);
  const int full = full_step(rng);
  PoseSet set;
  set.steps.resize(steps);
  for (int t = 0; t < steps; ++t) {
    const int k = t == full ? max_team : count(rng);
    for (int i = 0; i < k; ++i) {
      Pose p;
      p.position = {coord(rng), coord(rng), z};
      p.line = 0;
      set.steps[t].poses.push_back(p);
    }
  }
  set.team_size = max_team;
  return set;
}

Plan plan_from_waypoints(const std::vector<std::vector<Point3>>& waypoints, const Terrain25D& terrain,
                         const Mission& mission, bool barrier) {
  Plan plan;
  const size_t n = waypoints.size();
  plan.team_size = static_cast<int>(n);
  plan.uavs.resize(n);
  const size_t steps = waypoints.empty() ? 0 : waypoints.front().size();
  double start = 0;
  for (size_t s = 0; s < steps; ++s) {
    std::vector<Transfer> transfers(n);
    for (size_t i = 0; i < n; ++i)
      if (s > 0) transfers[i] = plan_transfer(waypoints[i][s - 1], waypoints[i][s], terrain, mission);
    const auto timing = step_timings(transfers, std::vector<int>(n, 0), std::vector<char>(n, barrier && s > 0));
    double next = start;
    for (size_t i = 0; i < n; ++i) {
      auto& u = plan.uavs[i];
      const double arrival = start + transfers[i].duration(timing[i]);
      plan.planned_total_distance += transfers[i].distance();
      u.waypoints.push_back(waypoints[i][s]);
      u.planned_arrival.push_back(arrival);
      u.pose.push_back(barrier ? static_cast<int>(i) : -1);
      next = std::max(next, arrival);
    }
    start = next;
  }
  plan.planned_mission_time = start;
  return plan;
}

}  // namespace gs::testing
