#include "assign/assign.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/terrain.h"

namespace gs::assign {

Eigen::MatrixXd travel_time_matrix(const std::vector<Point3>& from, const std::vector<Pose>& to,
                                   const Terrain25D& terrain, const MotionLimits& limits) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(from.size()), static_cast<Eigen::Index>(to.size()));
  for (size_t i = 0; i < from.size(); ++i)
    for (size_t j = 0; j < to.size(); ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          plan_transfer(from[i], to[j].position, terrain, limits).duration();
  return m;
}

Plan assign_plan(const PoseSet& poses, const Terrain25D& terrain, const Mission& mission,
                 const AssignOptions& options) {
  const size_t steps = poses.steps.size();
  if (steps == 0) throw Error("poses", "no steps to assign");
  size_t n = 0;
  for (const auto& s : poses.steps) n = std::max(n, s.poses.size());
  if (n == 0) throw Error("poses", "no step has any pose");
  if (poses.team_size != 0 && static_cast<size_t>(poses.team_size) != n)
    throw Error("poses", "team_size is " + std::to_string(poses.team_size) +
                             " but the largest step has " + std::to_string(n) + " poses");
  const bool explicit_launch = !options.launch.empty();
  if (explicit_launch && options.launch.size() != n)
    throw Error("assign", "launch positions: " + std::to_string(options.launch.size()) +
                              " given for a team of " + std::to_string(n));
  if (!explicit_launch && poses.steps.front().poses.empty())
    throw Error("poses", "the first step has no poses, so it cannot give the launch positions");
  // A pose off the map has no terrain to fly over (and one far off would take forever to fly to).
  for (size_t t = 0; t < steps; ++t)
    for (size_t j = 0; j < poses.steps[t].poses.size(); ++j) {
      const Point3& p = poses.steps[t].poses[j].position;
      const std::string what = "poses: step " + std::to_string(t) + ", pose " + std::to_string(j);
      if (!std::isfinite(p.z)) throw Error(what + ": height is not finite");
      require_on_raster(terrain, p.x, p.y, what);
    }
  const MotionLimits limits = MotionLimits::of(mission);

  Plan plan;
  plan.team_size = static_cast<int>(n);
  plan.uavs.resize(n);
  for (auto& u : plan.uavs) {
    u.waypoints.reserve(steps);
    u.planned_arrival.reserve(steps);
    u.pose.reserve(steps);
  }
  std::vector<Point3> at(n);  // where each UAV is when the current step starts
  if (explicit_launch) {
    at = options.launch;
    plan.launch = options.launch;
  } else {
    const auto& first = poses.steps.front().poses;
    for (size_t i = 0; i < n; ++i) at[i] = first[i < first.size() ? i : 0].position;
  }

  double step_start = 0;
  double distance = 0;
  for (size_t t = 0; t < steps; ++t) {
    const auto& targets = poses.steps[t].poses;
    std::vector<int> chosen(n, -1);
    std::vector<Transfer> transfers;  // row-major n × |targets|, reused for the chosen pairs
    if (t == 0 && !explicit_launch) {
      for (size_t i = 0; i < targets.size(); ++i) chosen[i] = static_cast<int>(i);
    } else if (!targets.empty()) {
      Eigen::MatrixXd cost(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(targets.size()));
      transfers.reserve(n * targets.size());
      for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < targets.size(); ++j) {
          transfers.push_back(plan_transfer(at[i], targets[j].position, terrain, limits));
          cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = transfers.back().duration();
        }
      chosen = hungarian(cost);
    }
    double next_start = step_start;
    for (size_t i = 0; i < n; ++i) {
      auto& u = plan.uavs[i];
      double arrival = step_start;
      if (chosen[i] >= 0) {
        const Point3 target = targets[chosen[i]].position;
        if (!transfers.empty()) {
          const Transfer& tr = transfers[i * targets.size() + chosen[i]];
          arrival += tr.duration();
          distance += tr.distance();
        }
        at[i] = target;
      }
      u.waypoints.push_back(at[i]);
      u.planned_arrival.push_back(arrival);
      u.pose.push_back(chosen[i]);
      next_start = std::max(next_start, arrival);
    }
    step_start = next_start;
  }
  plan.planned_mission_time = step_start;
  plan.planned_total_distance = distance;
  return plan;
}

}  // namespace gs::assign
