#include "export/schedule.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/motion.h"
#include "core/terrain.h"
#include "core/trajectory.h"

namespace gs::exporter {

Schedule flown_schedule_of(const Plan& plan, const Terrain25D& terrain, const Mission& mission,
                           const std::string& name) {
  if (plan.trajectory.mode == "stop-and-go") return schedule_of(plan, name);
  for (const UavPlan& u : plan.uavs)
    if (u.waypoints.size() != plan.uavs.front().waypoints.size() || u.planned_arrival.size() != u.waypoints.size())
      return schedule_of(plan, name);  // its error names what is wrong
  Plan stopping = plan;
  time_plan(stopping, terrain, MotionLimits::of(mission), SmoothTrajectory{});
  stopping.trajectory = PlanTrajectory{};
  return schedule_of(stopping, name);
}

Schedule schedule_of(const Plan& plan, const std::string& name) {
  if (plan.uavs.empty()) throw Error(name, "the plan has no UAV");
  const size_t n = plan.uavs.size(), steps = plan.uavs.front().waypoints.size();
  for (size_t i = 0; i < n; ++i) {
    const UavPlan& u = plan.uavs[i];
    if (u.waypoints.size() != steps || u.planned_arrival.size() != steps ||
        (!u.phase.empty() && u.phase.size() != steps))
      throw Error(name, "/uavs/" + std::to_string(i) + ": expected " + std::to_string(steps) +
                            " waypoints, arrivals and phases like UAV 0");
    for (size_t t = 0; t < steps; ++t)
      if (!std::isfinite(u.planned_arrival[t]))
        throw Error(name, "/uavs/" + std::to_string(i) + "/planned_arrival/" + std::to_string(t) + ": must be finite");
  }
  if (!plan.launch.empty() && plan.launch.size() != n)
    throw Error(name,
                "/launch: " + std::to_string(plan.launch.size()) + " positions for " + std::to_string(n) + " UAVs");
  auto phase = [&](size_t i, size_t t) { return plan.uavs[i].phase.empty() ? 0 : plan.uavs[i].phase[t]; };

  Schedule s;
  s.uavs.resize(n);
  for (size_t i = 0; i < n; ++i)
    s.uavs[i].start = plan.launch.empty() ? plan.uavs[i].waypoints.front() : plan.launch[i];
  double start = 0;
  for (size_t t = 0; t < steps; ++t) {
    // A UAV free in step t (core/formats.h: kFreePhase) does not hold it back: it flies on.
    if (t > 0)
      for (size_t j = 0; j < n; ++j)
        if (phase(j, t) != kFreePhase) start = std::max(start, plan.uavs[j].planned_arrival[t - 1]);
    s.step_start.push_back(start);
    for (size_t i = 0; i < n; ++i) {
      ScheduledStep step;
      step.waypoint = plan.uavs[i].waypoints[t];
      step.arrive = plan.uavs[i].planned_arrival[t];
      step.wave = phase(i, t);
      const Point3& from = t == 0 ? s.uavs[i].start : plan.uavs[i].waypoints[t - 1];
      step.moves = !(from == step.waypoint);
      step.depart = start;
      // A free flight departs as its first step starts; its later steps repeat that departure.
      if (step.wave == kFreePhase && t > 0 && phase(i, t - 1) == kFreePhase) step.depart = s.uavs[i].steps[t - 1].depart;
      for (size_t j = 0; j < n; ++j) {
        if (phase(j, t) == kFreePhase || phase(j, t) >= step.wave) continue;
        step.depart = std::max(step.depart, plan.uavs[j].planned_arrival[t]);
        const Point3& jfrom = t == 0 ? s.uavs[j].start : plan.uavs[j].waypoints[t - 1];
        if (!(jfrom == plan.uavs[j].waypoints[t])) step.waits_for.push_back(static_cast<int>(j));
      }
      s.uavs[i].steps.push_back(step);
    }
  }
  for (const UavPlan& u : plan.uavs)
    if (steps > 0) s.mission_time = std::max(s.mission_time, u.planned_arrival.back());
  return s;
}

UavMission mission_of(const UavSchedule& uav, const Terrain25D& terrain, const Mission& mission) {
  UavMission m;
  m.home = {uav.start.x, uav.start.y, terrain_height_at(terrain, uav.start.x, uav.start.y)};
  m.items.push_back({ItemKind::takeoff, uav.start, 0, -1, 0});
  m.items.push_back({ItemKind::waypoint, uav.start, 0, -1, 0});
  double arrived = 0;  // at the last waypoint in m.items, mission time
  Point3 at = uav.start;
  // Climb and descent points of the transfer at → to (the motion model's vertical legs), leaving at
  // `depart` and taking `duration` (0: the solo model's own); returns the cruise altitude and the
  // arrival.
  auto legs = [&](const Point3& to, double depart, double duration) {
    const Transfer tr = plan_transfer(at, to, terrain, mission);
    const double scale = duration > 0 && tr.duration() > 0 ? duration / tr.duration() : 1;
    const double climbed = depart + tr.climb.duration() * scale;
    const double cruised = climbed + tr.cruise.duration() * scale;
    if (tr.cruise_z > at.z) m.items.push_back({ItemKind::waypoint, {at.x, at.y, tr.cruise_z}, 0, -1, climbed});
    if (tr.cruise_z > to.z) m.items.push_back({ItemKind::waypoint, {to.x, to.y, tr.cruise_z}, 0, -1, cruised});
    return std::make_pair(tr.cruise_z, depart + tr.duration() * scale);
  };
  if (!uav.steps.empty() && !uav.steps.front().moves) m.items.back().step = 0;
  for (size_t t = 0; t < uav.steps.size(); ++t) {
    const ScheduledStep& s = uav.steps[t];
    if (!s.moves) continue;  // holds through the step: the hold where it is grows
    // m.items.back() is the waypoint it leaves: its hold lasts until this departure.
    m.items.back().hold = s.depart - arrived;
    legs(s.waypoint, s.depart, s.arrive - s.depart);
    m.items.push_back({ItemKind::waypoint, s.waypoint, 0, static_cast<int>(t), s.arrive});
    at = s.waypoint;
    arrived = s.arrive;
  }
  // Home at the start's altitude (or the way back's cruise altitude), then straight down.
  double landed = arrived;
  if (!(at == uav.start)) {
    const auto [cruise, end] = legs(uav.start, arrived, 0);
    landed = end;
    if (!(cruise > uav.start.z)) m.items.push_back({ItemKind::waypoint, uav.start, 0, -1, end});
  }
  m.items.push_back({ItemKind::land, m.home, 0, -1, landed});
  return m;
}

std::vector<UavMission> missions_of(const Schedule& schedule, const Terrain25D& terrain, const Mission& mission,
                                    const std::string& plan_name) {
  std::vector<UavMission> out;
  for (size_t i = 0; i < schedule.uavs.size(); ++i) {
    const UavSchedule& u = schedule.uavs[i];
    const std::string uav = plan_name + ": UAV " + std::to_string(i);
    require_on_raster(terrain, u.start.x, u.start.y, uav + ": the launch position");
    for (const ScheduledStep& s : u.steps) require_on_raster(terrain, s.waypoint.x, s.waypoint.y, uav + ": a waypoint");
    out.push_back(mission_of(u, terrain, mission));
  }
  return out;
}

}  // namespace gs::exporter
