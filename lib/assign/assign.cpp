#include "assign/assign.h"

#include <optional>
#include <tuple>

#include <memory>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "assign/certified_phases.h"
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

const char* fly_ahead_name(FlyAhead mode) {
  switch (mode) {
    case FlyAhead::spread: return "spread";
    case FlyAhead::free: return "free";
    case FlyAhead::direct: break;
  }
  return "direct";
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
    u.phase.reserve(steps);
  }
  std::vector<Point3> at(n);  // where each UAV last held a pose (or launched)
  if (explicit_launch) {
    at = options.launch;
    plan.launch = options.launch;
  } else {
    const auto& first = poses.steps.front().poses;
    for (size_t i = 0; i < n; ++i) at[i] = first[i < first.size() ? i : 0].position;
  }

  // Pass 1: who takes which pose. The matrix uses where each UAV last held a pose (or launched):
  // that is where its flight to the new pose starts in the cost model, whenever it is flown.
  std::vector<std::vector<int>> chosen(steps, std::vector<int>(n, -1));
  // Pass 1 takes about 2 % of the time when pass 2 certifies (Freiburg), half of it when not.
  const double pass1_share = options.certify ? 0.03 : 0.5;
  const ProgressSink pass1_progress = progress_part(options.progress, 0, pass1_share);
  const ProgressSink pass2_progress = progress_part(options.progress, pass1_share, 1);
  for (size_t t = 0; t < steps; ++t) {
    report_progress(pass1_progress, t, steps);
    const auto& targets = poses.steps[t].poses;
    if (t == 0 && !explicit_launch) {
      for (size_t i = 0; i < targets.size(); ++i) chosen[t][i] = static_cast<int>(i);
    } else if (!targets.empty()) {
      const Eigen::MatrixXd cost = travel_time_matrix(at, targets, terrain, limits);
      chosen[t] = hungarian(cost);
    }
    for (size_t i = 0; i < n; ++i)
      if (chosen[t][i] >= 0) at[i] = targets[static_cast<size_t>(chosen[t][i])].position;
  }

  // Pass 2: waypoints and times. A UAV that leaves the lines holds where it is for one step (its
  // footprint may still be part of the barrier while the others move), then flies ahead to the
  // pose it will take next and waits there. So a UAV joining a line is in place before the step
  // in which its pose is needed starts: the others never move away from a part of the line that
  // a late newcomer is meant to cover.
  std::vector<Point3> where(n);
  if (explicit_launch) {
    where = options.launch;
  } else {
    const auto& first = poses.steps.front().poses;
    for (size_t i = 0; i < n; ++i) where[i] = first[i < first.size() ? i : 0].position;
  }
  // The next pose UAV i takes from step t on, and the step that needs it.
  auto next_pose = [&](size_t i, size_t t, size_t* needed = nullptr) -> const Point3* {
    for (size_t k = t; k < steps; ++k)
      if (chosen[k][i] >= 0) {
        if (needed) *needed = k;
        return &poses.steps[k].poses[static_cast<size_t>(chosen[k][i])].position;
      }
    return nullptr;
  };
  // Make before break: a UAV that leaves its pose for one farther than `short_move` waits, in a
  // later departure phase, until every UAV that takes over its place (a step-t waypoint within
  // `short_move` of where it is) and comes from farther than `far_move` has arrived. Short moves
  // are the lines' own motion and go at once. A replacement from nearer than a sensor range moves
  // in lockstep with its neighbours (core/motion.h: GroupTiming), so the barrier holds without
  // waiting for it; making the UAV wait would instead open a gap on its other side, where a
  // neighbour moves on without it (Freiburg, step 25).
  const double short_move = 0.5 * mission.sensor_range;
  const double far_move = mission.sensor_range;
  auto horizontal = [](const Point3& a, const Point3& b) { return std::hypot(a.x - b.x, a.y - b.y); };
  // A UAV flying ahead to a pose needed `steps_left` steps from now (it must be there the step
  // before, so it has this step and steps_left − 1 more) spreads the flight over them: each step it goes as far as the lines' own
  // longest move, or the share of what is left that gets it there in time, whichever is longer.
  // Its waypoints in between lie on the straight way at the cruise altitude of the whole
  // remaining transfer, so the pieces climb once, fly level and descend once (core/motion.h), and
  // a smooth run flies through them; no step waits for it longer than for its lines, where that
  // is possible. Flown in one piece it held the step it left in (Freiburg: 154 steps, 2722 s).
  auto fly_ahead = [&](const Point3& from, const Point3& to, size_t steps_left, double lines_move) -> Point3 {
    const double remaining = horizontal(from, to);
    if (steps_left <= 1 || remaining <= 0) return to;
    const double share = remaining / static_cast<double>(steps_left);
    const double go = std::max(lines_move, share);
    if (go >= remaining) return to;
    const double f = go / remaining;
    const double cruise = plan_transfer(from, to, terrain, limits).cruise_z;
    return {from.x + f * (to.x - from.x), from.y + f * (to.y - from.y), cruise};
  };
  std::unique_ptr<visibility::DetectionSets> sets;
  std::unique_ptr<certify::Certifier> certifier;
  PlanCertificate certificate;
  auto horizontal_of = [](const std::vector<Point3>& ps) {
    std::vector<Point2> out;
    out.reserve(ps.size());
    for (const Point3& p : ps) out.emplace_back(p.x, p.y);
    return out;
  };
  if (options.certify) {
    sets = std::make_unique<visibility::DetectionSets>(terrain, mission);
    certifier = std::make_unique<certify::Certifier>(*sets, horizontal_of(where), options.certificate);
    certificate.tolerance = options.certificate.tolerance;
  }
  double step_start = 0;
  double distance = 0;
  std::vector<Point3> target(n);
  std::vector<Transfer> transfer(n);
  std::vector<int> phase(n);
  std::vector<char> lockstep(n);
  // Free UAVs (AssignOptions::fly_ahead == free): flying ahead on their own clock in this step.
  std::vector<char> free(n, 0), was_free(n, 0);
  for (size_t t = 0; t < steps; ++t) {
    report_progress(pass2_progress, t, steps);
    const auto& targets = poses.steps[t].poses;
    const bool moves = t > 0 || explicit_launch;
    // The lines' own longest move in this step: how far a UAV flying ahead may go in it without
    // making the step longer.
    double lines_move = 0;
    for (size_t i = 0; i < n; ++i)
      if (chosen[t][i] >= 0)
        lines_move = std::max(lines_move, horizontal(where[i], targets[static_cast<size_t>(chosen[t][i])].position));
    for (size_t i = 0; i < n; ++i) {
      target[i] = where[i];
      free[i] = 0;
      if (chosen[t][i] >= 0) {
        target[i] = targets[static_cast<size_t>(chosen[t][i])].position;
      } else if (t > 0 && plan.uavs[i].pose.back() < 0) {
        size_t needed = 0;
        if (const Point3* ahead = next_pose(i, t, &needed)) {
          target[i] = options.fly_ahead == FlyAhead::spread ? fly_ahead(where[i], *ahead, needed - t, lines_move) : *ahead;
          free[i] = options.fly_ahead == FlyAhead::free;
        }
      }
      transfer[i] = moves ? plan_transfer(where[i], target[i], terrain, limits) : Transfer{};
    }
    for (size_t i = 0; i < n; ++i)
      lockstep[i] = t > 0 && flies_in_lockstep(plan.uavs[i].pose.back(), chosen[t][i]);
    std::fill(phase.begin(), phase.end(), 0);
    if (t > 0) {
      std::vector<std::vector<size_t>> waits_for(n);
      // A free UAV waits for nobody, and nobody waits for it: it takes no place now.
      for (size_t i = 0; i < n; ++i) {
        if (plan.uavs[i].pose.back() < 0 || free[i] || horizontal(where[i], target[i]) <= short_move) continue;
        for (size_t j = 0; j < n; ++j)
          if (j != i && !free[j] && horizontal(where[j], target[j]) > far_move &&
              horizontal(target[j], where[i]) <= short_move)
            waits_for[i].push_back(j);
      }
      // Phase p: every UAV whose replacements all leave in earlier phases. UAVs that wait for each
      // other in a cycle (swapping far places) cannot be ordered; they leave together.
      std::vector<char> placed(n, 0);
      size_t left = n;
      for (int p = 0; left > 0; ++p) {
        std::vector<size_t> now;
        for (size_t i = 0; i < n; ++i)
          if (!placed[i] && std::all_of(waits_for[i].begin(), waits_for[i].end(),
                                        [&](size_t j) { return placed[j] && phase[j] < p; }))
            now.push_back(i);
        if (now.empty())
          for (size_t i = 0; i < n; ++i)
            if (!placed[i]) now.push_back(i);
        for (size_t i : now) {
          phase[i] = p;
          placed[i] = 1;
        }
        left -= now.size();
      }
      // Neighbours that would part: two barrier UAVs in different phases are, while the earlier
      // one has moved and the later one waits, at the earlier one's new pose and the later one's
      // old one. When that is farther than two footprints reach (2 (s_range − margin)) while both
      // the poses before and the poses after are close enough to overlap, the barrier opens
      // between them (Freiburg, step 594: 8.5 m between UAVs of range 4.2 m): the earlier one waits
      // too, in the later one's phase, and flies in lockstep with it. Raising a phase may part
      // another pair; repeated until none parts. A UAV must still leave after its far
      // replacements: if raising phases would break that, the phases stay as they were.
      const double reach = 2 * std::max(0.0, mission.sensor_range - mission.cover_margin);
      const double overlap = 2 * mission.sensor_range;
      std::vector<int> raised = phase;
      bool changed = true;
      for (size_t round = 0; changed && round < n; ++round) {
        changed = false;
        for (size_t i = 0; i < n; ++i)
          for (size_t k = 0; k < n; ++k) {
            if (raised[k] >= raised[i] || !lockstep[i] || !lockstep[k]) continue;
            if (horizontal(where[i], where[k]) > overlap || horizontal(target[i], target[k]) > overlap) continue;
            if (horizontal(target[k], where[i]) <= reach) continue;
            raised[k] = raised[i];
            changed = true;
          }
      }
      bool ordered = !changed;
      for (size_t i = 0; ordered && i < n; ++i)
        for (size_t j : waits_for[i]) ordered = ordered && raised[j] < raised[i];
      if (ordered) phase = raised;
      for (size_t i = 0; i < n; ++i)
        if (free[i]) phase[i] = kFreePhase;
      phase = compact_phases(std::move(phase));
    }
    if (certifier) {
      const std::vector<Point2> from = horizontal_of(where), to = horizontal_of(target);
      if (from != to || free != was_free) {
        std::vector<char> idle(n);
        for (size_t i = 0; i < n; ++i) idle[i] = chosen[t][i] < 0;
        GuardedRepair repair = certified_with_guards(*certifier, from, to, phase, idle, static_cast<int>(t));
        phase = repair.phases.phases;
        for (size_t g : repair.guards) {
          // A guard hovers above its door like a pose there, at the flight height over its ground.
          free[g] = 0;
          const Point2& door = repair.to[g];
          const Cell cell = terrain.geo.cell_of(door);
          target[g] = {door.x(), door.y(), double(terrain.height.at(cell.col, cell.row)) + mission.flight_height};
          // A free guard's flight goes to its door instead, in the steps it was free: it is there
          // before this step starts.
          if (std::find(repair.relocated.begin(), repair.relocated.end(), g) != repair.relocated.end()) {
            auto& u = plan.uavs[g];
            for (size_t k = t; k-- > 0 && u.phase[k] == kFreePhase;) u.waypoints[k] = target[g];
            where[g] = target[g];
          }
          transfer[g] = plan_transfer(where[g], target[g], terrain, limits);
          lockstep[g] = 0;
        }
        certificate.guards += static_cast<int>(repair.guards.size());
        // A guard may be a UAV that was to fly ahead, now holding where it is: if it was the only
        // one to move, nobody moves, as gs-certify will see it.
        if (repair.to != repair.from || free != was_free) {
          ++certificate.transitions;
          if (repair.phases.failure) {
            certificate.failed_steps.push_back(static_cast<int>(t));
          } else {
            ++certificate.certified;
            certificate.repaired += repair.phases.repaired;
          }
        }
        certifier->advance(repair.to, phase);
      } else {
        certifier->advance(to, phase);
      }
    }
    was_free = free;
    std::vector<double> arrival;
    const double next_start = wave_arrivals(step_start, transfer, phase, lockstep, &arrival);
    for (size_t i = 0; i < n; ++i) {
      auto& u = plan.uavs[i];
      distance += transfer[i].distance();
      where[i] = target[i];
      u.waypoints.push_back(target[i]);
      u.planned_arrival.push_back(arrival[i]);
      u.pose.push_back(chosen[t][i]);
      u.phase.push_back(phase[i]);
    }
    step_start = next_start;
  }
  if (certifier) {
    certificate.ideal_final_cells = certifier->ideal_cells();
    plan.certificate = certificate;
  }
  plan.planned_mission_time = step_start;
  plan.planned_total_distance = distance;
  plan.fly_ahead = fly_ahead_name(options.fly_ahead);
  // Free flights hold only the step that needs their pose, which the step-by-step arrivals above
  // do not know: the plan is timed again as a whole.
  if (options.fly_ahead == FlyAhead::free) {
    time_plan(plan, terrain, limits, SmoothTrajectory{});
    // A free guard's flight was sent to its door after its steps were planned.
    plan.planned_total_distance = 0;
    for (size_t i = 0; i < n; ++i)
      for (size_t t = 1; t < steps; ++t)
        plan.planned_total_distance +=
            plan_transfer(plan.uavs[i].waypoints[t - 1], plan.uavs[i].waypoints[t], terrain, limits).distance();
    if (explicit_launch)
      for (size_t i = 0; i < n; ++i)
        plan.planned_total_distance += plan_transfer(options.launch[i], plan.uavs[i].waypoints[0], terrain, limits).distance();
  }
  plan.trajectory.stop_and_go_time = plan.planned_mission_time;
  if (options.trajectory == TrajectoryMode::smooth) time_smooth(plan, terrain, limits);
  report_progress(options.progress, 1, 1);
  return plan;
}

void time_smooth(Plan& plan, const Terrain25D& terrain, const MotionLimits& limits) {
  const double stop_and_go = plan.planned_mission_time;
  const SmoothTrajectory smooth = smooth_trajectory(plan, terrain, limits);
  time_plan(plan, terrain, limits, smooth);
  plan.trajectory = {trajectory_name(TrajectoryMode::smooth), smooth.flown_through, smooth.slowed, smooth.split,
                     stop_and_go};
}

Plan assign_best_cover(const PoseSet& poses, const Terrain25D& terrain, const Mission& mission,
                       const AssignOptions& options, std::vector<std::string>* tried) {
  std::vector<PoseSet> candidates{poses};
  if (options.certify && options.launch.empty())
    for (const CoverCandidate& c : poses.candidates)
      if (!c.steps.empty()) candidates.push_back(select_cover(poses, c.method));
  if (!options.certify) {
    Plan plan = assign_plan(poses, terrain, mission, options);
    plan.cover = poses.method;
    return plan;
  }
  std::optional<Plan> best;
  size_t best_index = 0;
  auto rank = [](const Plan& p) {
    const PlanCertificate& c = *p.certificate;
    const bool certified = c.certified == c.transitions && c.ideal_final_cells == 0;
    return std::make_tuple(!certified, c.ideal_final_cells > 0, c.transitions - c.certified, p.team_size);
  };
  // Each candidate, then the best of them with its flights ahead spread, and free: two plans more
  // than there are candidates. The plans are independent, so they are planned at once
  // (options.threads) and ranked afterwards in the order below: the result is that of planning
  // them one after another.
  auto plan_one = [&](size_t k, FlyAhead fly_ahead, ProgressSink progress) {
    AssignOptions o = options;
    o.fly_ahead = fly_ahead;
    // Only the plans compared last are timed smooth (below): the candidates' rank does not read
    // times, and smooth timing is most of a plan's cost on Freiburg.
    o.trajectory = TrajectoryMode::stop_and_go;
    o.progress = std::move(progress);
    Plan plan = assign_plan(candidates[k], terrain, mission, o);
    plan.cover = candidates[k].method;
    return plan;
  };
  // gs-assign's log line of a plan, before its smooth timing (the mission time is stop-and-go).
  auto tried_line = [](const Plan& plan, FlyAhead fly_ahead) {
    const PlanCertificate& c = *plan.certificate;
    return plan.cover +
           (fly_ahead == FlyAhead::direct ? "" : std::string(" (fly-ahead ") + fly_ahead_name(fly_ahead) + ")") +
           ": " + std::to_string(plan.team_size) + " UAVs, " + std::to_string(c.certified) + " of " +
           std::to_string(c.transitions) + " transitions certified, " + std::to_string(c.ideal_final_cells) +
           " cells left, " + std::to_string(static_cast<long long>(std::round(plan.planned_mission_time))) + " s";
  };
  const double share = options.compare_fly_ahead ? static_cast<double>(candidates.size()) / static_cast<double>(candidates.size() + 2) : 1;
  const ProgressSink candidates_progress = progress_part(options.progress, 0, share);
  ConcurrentParts bar(candidates_progress, candidates.size());
  const FlyAhead first = options.compare_fly_ahead ? FlyAhead::direct : options.fly_ahead;
  std::vector<std::optional<Plan>> planned(candidates.size());
  parallel_for(candidates.size(), options.threads, [&](size_t k) { planned[k] = plan_one(k, first, bar.part(k)); });
  for (size_t k = 0; k < candidates.size(); ++k) {
    if (tried) tried->push_back(tried_line(*planned[k], first));
    if (!best || rank(*planned[k]) < rank(*best)) {
      best = std::move(planned[k]);
      best_index = k;
    }
  }
  // The kept cover with its flights ahead spread over the steps before their poses, and with them
  // free: kept instead when the certificate ranks it no worse and the mission is shorter (town
  // 2824 s -> 1996 s spread, both certified; on Freiburg spreading leaves more transitions
  // uncertified). The kept plan's smooth timing and the two plans run at once.
  const MotionLimits limits = MotionLimits::of(mission);
  const bool smooth = options.trajectory == TrajectoryMode::smooth;
  if (!options.compare_fly_ahead) {
    if (smooth) time_smooth(*best, terrain, limits);
    return std::move(*best);
  }
  const ProgressSink last_progress = progress_part(options.progress, share, 1);
  ConcurrentParts last_bar(last_progress, 2);
  const FlyAhead others[] = {FlyAhead::spread, FlyAhead::free};
  std::vector<std::optional<Plan>> other(2);
  std::string other_lines[2];
  parallel_for(3, options.threads, [&](size_t k) {
    if (k == 2) {
      if (smooth) time_smooth(*best, terrain, limits);
      return;
    }
    Plan p = plan_one(best_index, others[k], last_bar.part(k));
    other_lines[k] = tried_line(p, others[k]);
    if (smooth) time_smooth(p, terrain, limits);
    other[k] = std::move(p);
  });
  for (size_t k = 0; k < 2; ++k) {
    std::optional<Plan>& p = other[k];
    if (tried) tried->push_back(other_lines[k]);
    if (rank(*p) < rank(*best) || (rank(*p) == rank(*best) && p->planned_mission_time < best->planned_mission_time))
      best = std::move(p);
  }
  return std::move(*best);
}

}  // namespace gs::assign
