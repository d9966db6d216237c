// Timing whole plans: stop-and-go steps wave by wave, smooth runs at their reach times, free
// flights on their own clock (core/timeline.h, core/trajectory.h).
#include "core/timeline.h"

#include <algorithm>

#include "core/error.h"

namespace gs {

// ---- Stop-and-go timing -------------------------------------------------------------------------

double wave_arrivals(double start, const std::vector<Transfer>& transfers, const std::vector<int>& phase,
                     const std::vector<char>& lockstep, std::vector<double>* arrival) {
  const size_t n = transfers.size();
  const std::vector<GroupTiming> timing = step_timings(transfers, phase, lockstep);
  const int phases = n == 0 ? 0 : *std::max_element(phase.begin(), phase.end()) + 1;
  arrival->assign(n, start);
  double departure = start, end = start;
  for (int p = 0; p < phases; ++p) {
    double phase_end = departure;
    for (size_t i = 0; i < n; ++i) {
      if (phase[i] != p) continue;
      (*arrival)[i] = departure + transfers[i].duration(timing[i]);
      phase_end = std::max(phase_end, (*arrival)[i]);
    }
    departure = phase_end;
    end = std::max(end, phase_end);
  }
  return end;
}

Timeline timeline_of(const Plan& plan, const Terrain25D& terrain, const MotionLimits& limits,
                     const SmoothTrajectory& smooth, double margin) {
  const size_t n = plan.uavs.size();
  const size_t steps = n == 0 ? 0 : plan.uavs.front().waypoints.size();
  if (!smooth.run_of_step.empty() && smooth.run_of_step.size() != steps)
    throw Error("trajectory", "the smooth trajectory is not the plan's");
  auto run_of = [&](size_t k) { return smooth.run_of_step.empty() ? -1 : smooth.run_of_step[k]; };
  auto free = [&](size_t i, size_t k) { return !plan.uavs[i].phase.empty() && plan.uavs[i].phase[k] == kFreePhase; };
  auto from = [&](size_t i, size_t k) -> const Point3& {
    const UavPlan& u = plan.uavs[i];
    return k > 0 ? u.waypoints[k - 1] : (plan.launch.empty() ? u.waypoints[0] : plan.launch[i]);
  };
  Timeline tl;
  tl.arrival.assign(n, std::vector<double>(steps, 0.0));
  std::vector<double> free_arrival(n, 0.0);
  auto launch_free = [&](size_t k, double at) {
    for (size_t i = 0; i < n; ++i) {
      if (!free(i, k) || (k > 0 && free(i, k - 1))) continue;
      size_t g = k;
      while (g + 1 < steps && free(i, g + 1)) ++g;
      free_arrival[i] = at + plan_transfer(from(i, k), plan.uavs[i].waypoints[g], terrain, limits).duration();
    }
  };
  auto gate = [&](size_t k) {
    double t = 0;
    for (size_t i = 0; i < n && k > 0; ++i)
      if (free(i, k - 1) && !free(i, k)) t = std::max(t, free_arrival[i]);
    return t;
  };
  double start = 0;
  std::vector<Transfer> transfers(n);
  std::vector<int> phase(n);
  std::vector<char> lockstep(n);
  std::vector<double> arrival;
  for (size_t k = 0; k < steps;) {
    start = std::max(start, gate(k));
    if (run_of(k) >= 0) {
      const SmoothRun& run = smooth.runs[static_cast<size_t>(run_of(k))];
      for (size_t j = run.first; j <= run.last; ++j) {
        const double begins = j == run.first ? start : start + run.reach[j - 1 - run.first];
        if (j > run.first && gate(j) + margin > begins) tl.late.push_back(j - 1);
        // Inside a run a UAV is within the tolerance of its waypoint when the step starts, not yet
        // at rest: its free flight leaves once the filters have settled.
        launch_free(j, j == run.first ? begins : begins + settle_time(limits));
        for (size_t i = 0; i < n; ++i)
          tl.arrival[i][j] = free(i, j) ? free_arrival[i]
                                        : start + (j < run.last ? run.reach[j - run.first] : run.arrival[i]);
      }
      start += run.reach.back();
      k = run.last + 1;
      continue;
    }
    launch_free(k, start);
    for (size_t i = 0; i < n; ++i) {
      const UavPlan& u = plan.uavs[i];
      transfers[i] = plan_transfer(from(i, k), u.waypoints[k], terrain, limits);
      phase[i] = u.phase.empty() ? 0 : u.phase[k];
      lockstep[i] = k > 0 && u.pose.size() == steps && flies_in_lockstep(u.pose[k - 1], u.pose[k]);
    }
    const double next = wave_arrivals(start, transfers, phase, lockstep, &arrival);
    for (size_t i = 0; i < n; ++i) tl.arrival[i][k] = free(i, k) ? free_arrival[i] : arrival[i];
    start = next;
    ++k;
  }
  tl.end = start;
  for (size_t i = 0; i < n && steps > 0; ++i)
    if (free(i, steps - 1)) tl.end = std::max(tl.end, free_arrival[i]);
  return tl;
}

void time_plan(Plan& plan, const Terrain25D& terrain, const MotionLimits& limits, const SmoothTrajectory& smooth) {
  const Timeline tl = timeline_of(plan, terrain, limits, smooth, 0);
  for (size_t i = 0; i < plan.uavs.size(); ++i) plan.uavs[i].planned_arrival = tl.arrival[i];
  plan.planned_mission_time = tl.end;
}

}  // namespace gs
