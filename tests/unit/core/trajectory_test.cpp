// Smooth runs (core/trajectory.h): the filtered paths keep the limits and the protocol's
// tolerance on seeded plans, a single leg is the smoothed trapezoid, and a smooth plan flies,
// faster than stop-and-go, within the protocol.
#include "core/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fly/fly.h"
#include "testing/flight_terrain.h"

namespace {

using gs::Point3;

gs::MotionLimits limits(double v = 1, double a = 1) {
  gs::MotionLimits l;
  l.max_speed = v;
  l.max_acceleration = a;
  l.clearance = 1;
  return l;
}

gs::Mission mission_of(const gs::MotionLimits& l) {
  gs::Mission m;
  m.max_speed = l.max_speed;
  m.max_acceleration = l.max_acceleration;
  m.clearance = l.clearance;
  return m;
}

TEST(FilteredPath, OneLegFromRestIsTheSmoothedTrapezoid) {
  for (double d : {1.0, 2.5, 7.0})
    for (double rise : {0.0, 0.15}) {
      const double v = 1, a = 1;
      gs::RawPath raw;
      raw.time = {0, d / v};
      raw.position = {Eigen::Vector3d(2, 3, 6), Eigen::Vector3d(2 + d, 3, 6)};
      const gs::FilteredPath path(raw, v / a, rise);
      const gs::TrapezoidProfile trap = gs::trapezoid(d, v, a, rise);
      EXPECT_NEAR(path.end(), trap.duration(), 1e-12);
      for (double t = -0.5; t <= trap.duration() + 0.5; t += 0.01) {
        const gs::MotionState s = path.at(t);
        EXPECT_NEAR(s.position.x() - 2, trap.position(t), 1e-9) << "d " << d << " t " << t;
        EXPECT_NEAR(s.velocity.x(), trap.speed(t), 1e-9);
        EXPECT_NEAR(s.position.y(), 3, 1e-12);
      }
    }
}

// A plan of `uavs` UAVs over `steps` steps that mostly go straight on, with turns, turns back,
// pauses and moves of varied length, as the lines of a sweep do; every step one wave.
gs::Plan random_plan(uint32_t seed, int uavs, int steps, const gs::Terrain25D& terrain, const gs::Mission& m) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::vector<Point3>> waypoints(static_cast<size_t>(uavs));
  for (auto& w : waypoints) {
    double x = 10 + 20 * unit(rng), y = 10 + 20 * unit(rng), heading = 6.283 * unit(rng);
    w.push_back({x, y, 6});
    for (int k = 1; k < steps; ++k) {
      const double r = unit(rng);
      if (r < 0.15) heading += 1.5708 * (unit(rng) < 0.5 ? 1 : -1);
      else if (r < 0.2) heading += 3.1416;
      else heading += 0.3 * (unit(rng) - 0.5);
      const double len = unit(rng) < 0.1 ? 0.0 : 0.3 + 2.0 * unit(rng);
      x = std::clamp(x + len * std::cos(heading), 2.0, 38.0);
      y = std::clamp(y + len * std::sin(heading), 2.0, 38.0);
      w.push_back({x, y, 6 + 0.05 * (unit(rng) - 0.5)});
    }
  }
  return gs::testing::plan_from_waypoints(waypoints, terrain, m, true);
}

TEST(SmoothTrajectory, SeededPlansKeepTheLimitsAndTheProtocol) {
  const auto terrain = gs::testing::flat_terrain(80, 80, 0.5);
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    const gs::MotionLimits lim = seed % 3 == 0 ? limits(2, 0.5) : seed % 3 == 1 ? limits(1, 1) : limits(0.5, 4);
    const gs::Plan plan = random_plan(seed, 3, 40, terrain, mission_of(lim));
    const gs::SmoothTrajectory smooth = gs::smooth_trajectory(plan, terrain, lim);
    ASSERT_FALSE(smooth.runs.empty() && smooth.stopped_runs == 0) << "seed " << seed;
    const double dt = 0.002;
    for (const gs::SmoothRun& run : smooth.runs) {
      ASSERT_EQ(run.reach.size(), run.last - run.first + 1);
      for (size_t i = 0; i < plan.uavs.size(); ++i) {
        const auto& w = plan.uavs[i].waypoints;
        const gs::FilteredPath& path = run.paths[i];
        const Point3& start = run.first == 0 ? w[0] : w[run.first - 1];
        EXPECT_NEAR((path.at(0).position - Eigen::Vector3d(start.x, start.y, start.z)).norm(), 0, 1e-9);
        const Point3& end = w[run.last];
        EXPECT_NEAR((path.at(run.reach.back()).position - Eigen::Vector3d(end.x, end.y, end.z)).norm(), 0, 1e-9);
        size_t step = run.first;
        for (double t = 0; t <= run.reach.back(); t += dt) {
          while (step < run.last && t >= run.reach[step - run.first]) ++step;
          const gs::MotionState s = path.at(t);
          ASSERT_LE(s.velocity.norm(), lim.max_speed * (1 + 1e-9)) << "seed " << seed << " t " << t;
          ASSERT_LE(s.acceleration.norm(), lim.max_acceleration * (1 + 1e-6)) << "seed " << seed << " t " << t;
          const Point3& a = step == 0 ? w[0] : w[step - 1];
          const Point3& b = w[step];
          ASSERT_LE(gs::distance_from_reference(s.position.x(), s.position.y(), a.x, a.y, b.x, b.y),
                    gs::kSmoothReferenceTolerance + lim.max_speed * dt)
              << "seed " << seed << " UAV " << i << " step " << step << " t " << t;
        }
        for (size_t k = run.first; k < run.last; ++k) {
          const Eigen::Vector3d p = path.at(run.reach[k - run.first]).position;
          EXPECT_LE(std::hypot(p.x() - w[k].x, p.y() - w[k].y), gs::kSmoothReferenceTolerance)
              << "seed " << seed << " UAV " << i << " step " << k;
        }
      }
    }
    // Never slower than stopping at every waypoint, and deterministic.
    gs::Plan timed = plan;
    gs::time_plan(timed, terrain, lim, smooth);
    gs::Plan stopping = plan;
    gs::time_plan(stopping, terrain, lim, gs::SmoothTrajectory{});
    EXPECT_LE(timed.planned_mission_time, stopping.planned_mission_time) << "seed " << seed;
    if (lim.max_speed == 1) {
      EXPECT_LT(timed.planned_mission_time, 0.9 * stopping.planned_mission_time) << "seed " << seed;
    }
    gs::Plan again = plan;
    gs::time_plan(again, terrain, lim, gs::smooth_trajectory(plan, terrain, lim));
    EXPECT_EQ(again.planned_mission_time, timed.planned_mission_time);
  }
}

TEST(SmoothTrajectory, SmoothPlanFliesWithinTheProtocolAndSooner) {
  const auto terrain = gs::testing::flat_terrain(80, 80, 0.5);
  const gs::MotionLimits lim = limits();
  const gs::Mission m = mission_of(lim);
  gs::Plan plan = random_plan(7, 3, 30, terrain, m);
  const double stop_and_go = gs::fly::fly_plan(plan, terrain, m).summary.mission_time;
  const gs::SmoothTrajectory smooth = gs::smooth_trajectory(plan, terrain, lim);
  gs::time_plan(plan, terrain, lim, smooth);
  plan.trajectory.mode = gs::trajectory_name(gs::TrajectoryMode::smooth);
  const gs::fly::FlightResult r = gs::fly::fly_plan(plan, terrain, m);
  EXPECT_LT(r.summary.mission_time, 0.9 * stop_and_go);
  EXPECT_NEAR(r.summary.mission_time, plan.planned_mission_time, 1.0);
  EXPECT_LE(r.summary.max_reference_deviation, gs::kProtocolTolerance);
  EXPECT_LE(r.summary.max_flown_speed, m.max_speed * (1 + gs::fly::kSpeedTolerance));
  EXPECT_LE(r.summary.max_flown_acceleration, m.max_acceleration * (1 + gs::fly::kAccelerationTolerance));
}

// Free flights (core/formats.h: kFreePhase) among the lines of a seeded plan: UAV 3 leaves after
// step 5, is free in steps 6..f and flies to a point 14 m away, and holds there from step f + 1.
// Timed stop-and-go and smooth, no step after the flight's first waits for it but step f + 1,
// which starts only once it has arrived (inside a run with the filters' length to spare); gs-fly
// flies both within the protocol, and the flight arrives before that step starts.
TEST(SmoothTrajectory, FreeFlightsGoOnTheirOwnClockUntilTheirPoseIsNeeded) {
  const auto terrain = gs::testing::flat_terrain(80, 80, 0.5);
  const gs::MotionLimits lim = limits();
  const gs::Mission m = mission_of(lim);
  int rejoined_in_a_run = 0;
  for (size_t last_free : {8u, 24u}) {  // a flight longer than its steps, and one shorter
    gs::Plan plan = random_plan(11, 4, 30, terrain, m);
    for (auto& v : plan.uavs) v.phase.assign(v.waypoints.size(), 0);
    // The long flight: a step of two waves ends a run while UAV 3 is free, so the next run starts
    // with it free and it rejoins that run at step 25 (its path there at rest where it lands).
    if (last_free == 24) plan.uavs[0].phase[10] = 1;
    gs::UavPlan& u = plan.uavs[3];
    const Point3 from = u.waypoints[5];
    const Point3 to{std::clamp(from.x + 14, 2.0, 38.0), std::clamp(from.y - 14, 2.0, 38.0), 6};
    for (size_t k = 6; k < u.waypoints.size(); ++k) {
      u.waypoints[k] = to;
      if (k <= last_free) u.phase[k] = gs::kFreePhase;
    }
    u.pose.assign(u.waypoints.size(), -1);
    const double flight = gs::plan_transfer(from, to, terrain, lim).duration();
    for (bool smooth : {false, true}) {
      gs::Plan timed = plan;
      const gs::SmoothTrajectory trajectory = smooth ? gs::smooth_trajectory(plan, terrain, lim) : gs::SmoothTrajectory{};
      gs::time_plan(timed, terrain, lim, trajectory);
      auto step_start = [&](size_t k) {  // the latest arrival of the UAVs the step waits for: held before it, or landing from a free flight
        double t = 0;
        for (size_t i = 0; i < timed.uavs.size(); ++i)
          if (timed.uavs[i].phase[k - 1] != gs::kFreePhase || timed.uavs[i].phase[k] != gs::kFreePhase) t = std::max(t, timed.uavs[i].planned_arrival[k - 1]);
        return t;
      };
      // Inside a run the flight leaves once the UAV has settled on its waypoint.
      const bool inner = smooth && trajectory.run_of_step[6] >= 0 && trajectory.run_of_step[6] == trajectory.run_of_step[5];
      const double departs = step_start(6) + (inner ? gs::settle_time(lim) : 0.0), arrives = departs + flight;
      for (size_t k = 6; k <= last_free; ++k) EXPECT_NEAR(timed.uavs[3].planned_arrival[k], arrives, 1e-9);
      EXPECT_GE(step_start(last_free + 1), arrives - 1e-9) << "smooth " << smooth << ", last free " << last_free;
      if (last_free == 8) {
        EXPECT_LT(step_start(7), arrives) << "step 7 waited for the free flight";
      }
      if (smooth && trajectory.run_of_step[last_free] >= 0 &&
          trajectory.run_of_step[last_free] == trajectory.run_of_step[last_free + 1]) {
        EXPECT_GE(step_start(last_free + 1), arrives + 1.0) << "a run cannot wait: the flight ends in time";
        ++rejoined_in_a_run;
      }
      timed.trajectory.mode = gs::trajectory_name(smooth ? gs::TrajectoryMode::smooth : gs::TrajectoryMode::stop_and_go);
      const gs::fly::FlightResult r = gs::fly::fly_plan(timed, terrain, m);
      EXPECT_NEAR(r.summary.mission_time, timed.planned_mission_time, 1.0) << "smooth " << smooth;
      EXPECT_LE(r.summary.max_reference_deviation, gs::kProtocolTolerance);
      EXPECT_LE(r.arrival[3][last_free], r.step_start[last_free + 1] + 1e-9);
      EXPECT_LT(r.step_start[7], r.arrival[3][last_free]) << "the flight went on while step 7 was flown";
      EXPECT_LE(r.summary.max_flown_speed, m.max_speed * (1 + gs::fly::kSpeedTolerance));
      EXPECT_LE(r.summary.max_flown_acceleration, m.max_acceleration * (1 + gs::fly::kAccelerationTolerance))
          << "smooth " << smooth << ": a free flight left before the UAV was at rest, or rejoined a run moving";
    }
  }
  EXPECT_GT(rejoined_in_a_run, 0) << "no free flight ended inside a run: that case went untested";
}

// Two UAVs of a line flying in lockstep down a straight corridor, one with legs of 1.6 m, the
// other of 1.4 or 1.6 m, then both turning (a right angle, then 45 degrees) and going on: every
// straight step away from the turns and the ends takes its longest leg at max_speed (the crossing
// speeds' fixed point: the UAV that sets a step's length flies through at full speed), the turns
// are crossed without a slowdown found by the checks (the corner's speed is where the crossing
// starts), and each turn costs less than a stop would.
TEST(SmoothTrajectory, StraightStepsTakeTheirLongestLegAtFullSpeed) {
  const auto terrain = gs::testing::flat_terrain(120, 120, 0.5);
  const gs::MotionLimits lim = limits();
  std::vector<std::vector<Point3>> waypoints(2);
  const int straight = 14;
  for (int u = 0; u < 2; ++u) {
    double x = 10, y = 10 + 2.0 * u;
    waypoints[u].push_back({x, y, 6});
    for (int k = 1; k <= straight; ++k) waypoints[u].push_back({x += (u == 1 && k % 3 == 0 ? 1.4 : 1.6), y, 6});
    for (int k = 1; k <= straight; ++k) waypoints[u].push_back({x, y += 1.6, 6});
    for (int k = 1; k <= straight; ++k) waypoints[u].push_back({x += 1.6 * std::sqrt(0.5), y += 1.6 * std::sqrt(0.5), 6});
  }
  const gs::Plan plan = gs::testing::plan_from_waypoints(waypoints, terrain, mission_of(lim), true);
  const gs::SmoothTrajectory smooth = gs::smooth_trajectory(plan, terrain, lim);
  ASSERT_EQ(smooth.runs.size(), 1u);
  EXPECT_EQ(smooth.slowed, 0u) << "a turn needed a slowdown the corner's speed did not foresee";
  gs::Plan timed = plan;
  gs::time_plan(timed, terrain, lim, smooth);
  auto end = [&](size_t k) { return std::max(timed.uavs[0].planned_arrival[k], timed.uavs[1].planned_arrival[k]); };
  // Steps far enough from a turn or an end that its slowing reaches no further.
  for (int segment = 0; segment < 3; ++segment)
    for (int k = 5; k <= straight - 5; ++k) {
      const size_t step = static_cast<size_t>(segment * straight + k);
      EXPECT_NEAR(end(step) - end(step - 1), 1.6, 1e-6) << "step " << step;
    }
  // A turn (both boundaries it touches): at most a stop's cost (starting and stopping at 1 m/s² takes 1 s).
  for (size_t turn : {static_cast<size_t>(straight), static_cast<size_t>(2 * straight)}) {
    const double around = end(turn + 1) - end(turn - 1);
    EXPECT_GT(around, 3.2) << "a turn cannot be flown at full speed within the tolerance";
    EXPECT_LT(around, 3.2 + 1.0) << "turn at step " << turn;
  }
}

TEST(SmoothTrajectory, ModeNames) {
  EXPECT_EQ(gs::trajectory_mode("smooth"), gs::TrajectoryMode::smooth);
  EXPECT_EQ(gs::trajectory_mode("stop-and-go"), gs::TrajectoryMode::stop_and_go);
  EXPECT_THROW(gs::trajectory_mode("fast"), gs::Error);
}

}  // namespace
