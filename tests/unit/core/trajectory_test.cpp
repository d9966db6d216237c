// Smooth runs (core/trajectory.h): the filtered paths keep the limits and the protocol's
// tolerance on seeded plans, a single leg is the smoothed trapezoid, and a smooth plan flies,
// faster than stop-and-go, within the protocol.
#include "core/trajectory.h"

#include <gtest/gtest.h>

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

TEST(SmoothTrajectory, ModeNames) {
  EXPECT_EQ(gs::trajectory_mode("smooth"), gs::TrajectoryMode::smooth);
  EXPECT_EQ(gs::trajectory_mode("stop-and-go"), gs::TrajectoryMode::stop_and_go);
  EXPECT_THROW(gs::trajectory_mode("fast"), gs::Error);
}

}  // namespace
