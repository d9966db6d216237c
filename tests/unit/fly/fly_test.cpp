// Flying whole plans: tracking, synchronisation, statistics, determinism, failure limits.
#include "fly/fly.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/error.h"
#include "core/motion.h"
#include "testing/flight_terrain.h"

namespace {

using gs::Point3;
using gs::fly::fly_plan;
using gs::fly::FlyOptions;

gs::Mission mission() {
  gs::Mission m;
  m.max_speed = 1.0;
  m.max_acceleration = 1.0;
  m.clearance = 1.0;
  return m;
}

double dist(const Point3& a, const Point3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

TEST(Fly, SquareIsFlownWithinTolerance) {
  const auto terrain = gs::testing::flat_terrain(60, 60, 0.5);
  const std::vector<Point3> square{{5, 5, 6}, {15, 5, 6}, {15, 15, 6}, {5, 15, 6}, {5, 5, 6}};
  const auto plan = gs::testing::plan_from_waypoints({square}, terrain, mission());
  const auto r = fly_plan(plan, terrain, mission());
  // The controller follows the reference closely (stated bound: 0.3 m, the waypoint tolerance).
  EXPECT_LT(r.max_tracking_error, 0.3);
  EXPECT_GT(r.max_tracking_error, 0.0);
  for (size_t s = 0; s < square.size(); ++s) {
    // Each waypoint reached when its reference ended, give or take the settling.
    EXPECT_GE(r.arrival[0][s], r.step_start[s] + (s == 0 ? 0.0 : 11.0) - 1e-9);
    EXPECT_LT(r.arrival[0][s], r.step_start[s] + (s == 0 ? 0.0 : 11.0) + 1.5);
  }
  const auto& last = r.samples.back();
  EXPECT_LE(dist(last.position, square.back()), 0.3);
  EXPECT_EQ(last.step, 4);
  EXPECT_NEAR(r.summary.mission_time, plan.planned_mission_time, 4 * 1.5);
  EXPECT_GE(r.summary.mission_time, plan.planned_mission_time);
  EXPECT_NEAR(r.summary.uavs[0].total_distance, 40.0, 1.0);
  EXPECT_NEAR(r.summary.min_terrain_clearance, 6.0, 0.3);
  EXPECT_TRUE(std::isinf(r.summary.min_separation));  // one UAV: no pair
  // Every sample stays near the square's edges.
  for (const auto& s : r.samples) {
    const double dx = std::min(std::abs(s.position.x - 5), std::abs(s.position.x - 15));
    const double dy = std::min(std::abs(s.position.y - 5), std::abs(s.position.y - 15));
    EXPECT_LT(std::min(dx, dy), 0.3) << "t = " << s.t;
    EXPECT_NEAR(s.position.z, 6.0, 0.3);
  }
}

TEST(Fly, LogsAtTheLogRate) {
  const auto terrain = gs::testing::flat_terrain(40, 40, 0.5);
  const auto plan = gs::testing::plan_from_waypoints({{{2, 2, 6}, {6, 2, 6}}, {{2, 4, 6}, {2, 9, 6}}},
                                                     terrain, mission());
  const auto r = fly_plan(plan, terrain, mission());
  ASSERT_FALSE(r.samples.empty());
  // Rows come in groups of one per UAV at 0.1 s intervals, and a last group at the mission end.
  ASSERT_EQ(r.samples.size() % 2, 0u);
  const size_t groups = r.samples.size() / 2;
  for (size_t g = 0; g < groups; ++g) {
    EXPECT_EQ(r.samples[2 * g].uav, 0);
    EXPECT_EQ(r.samples[2 * g + 1].uav, 1);
    EXPECT_EQ(r.samples[2 * g].t, r.samples[2 * g + 1].t);
    if (g + 1 < groups) {
      EXPECT_NEAR(r.samples[2 * g].t, 0.1 * static_cast<double>(g), 1e-9);
    }
  }
  EXPECT_EQ(r.samples.back().t, r.summary.mission_time);
  EXPECT_GT(r.samples.back().t, r.samples[r.samples.size() - 3].t);
}

// Three UAVs with very different leg lengths: the short ones must wait for the long one at every
// step, and nobody leaves a waypoint before everybody has reached theirs.
TEST(Fly, ExecutionIsSynchronised) {
  const auto terrain = gs::testing::flat_terrain(100, 100, 0.5);
  const std::vector<std::vector<Point3>> w{
      {{5, 5, 6}, {35, 5, 6}, {5, 5, 6}, {35, 5, 6}},
      {{5, 10, 6}, {8, 10, 6}, {8, 13, 6}, {8, 10, 6}},
      {{5, 15, 6}, {5, 15, 6}, {20, 15, 6}, {20, 15, 6}},  // holds in steps 2 and 4
  };
  const auto plan = gs::testing::plan_from_waypoints(w, terrain, mission());
  const FlyOptions opt;
  const auto r = fly_plan(plan, terrain, mission(), opt);
  const size_t n = w.size(), steps = w[0].size();
  // Step s + 1 starts exactly when the last UAV reaches step s.
  for (size_t s = 0; s + 1 < steps; ++s) {
    double last = 0;
    for (size_t i = 0; i < n; ++i) {
      EXPECT_GE(r.arrival[i][s], r.step_start[s]);
      last = std::max(last, r.arrival[i][s]);
    }
    EXPECT_EQ(r.step_start[s + 1], last) << "step " << s;
  }
  // Waiting = time between a UAV's arrival and the start of the next step (or, at the last step,
  // the end of the mission).
  for (size_t i = 0; i < n; ++i) {
    double waiting = 0;
    for (size_t s = 0; s < steps; ++s)
      waiting += (s + 1 < steps ? r.step_start[s + 1] : r.summary.mission_time) - r.arrival[i][s];
    EXPECT_NEAR(r.summary.uavs[i].total_waiting, waiting, 1e-6) << "UAV " << i;
  }
  EXPECT_LT(r.summary.uavs[0].total_waiting, 1.0);   // the long legs: hardly ever waits
  EXPECT_GT(r.summary.uavs[1].total_waiting, 40.0);  // 3 m legs against 30 m legs
  EXPECT_GT(r.summary.uavs[2].total_waiting, 20.0);
  // In the log: step indices never differ by more than one; a waiting UAV hovers at its waypoint;
  // while any UAV has not reached step s, every UAV that has is still there.
  std::map<double, std::vector<gs::FlightSample>> by_time;
  for (const auto& s : r.samples) by_time[s.t].push_back(s);
  double logged_waiting = 0;
  for (const auto& [t, group] : by_time) {
    ASSERT_EQ(group.size(), n);
    int lo = 1 << 30, hi = -1;
    for (const auto& s : group) {
      lo = std::min(lo, s.step);
      hi = std::max(hi, s.step);
      if (s.waiting) {
        EXPECT_LE(dist(s.position, w[s.uav][s.step]), opt.position_tolerance + 0.05) << "t = " << t;
        logged_waiting += 0.1;
      }
      // Before the step begins nobody is on the way to the next waypoint.
      EXPECT_GE(t, r.step_start[s.step]);
      if (static_cast<size_t>(s.step) + 1 < steps) {
        EXPECT_LE(t, r.step_start[s.step + 1]);
      }
    }
    EXPECT_LE(hi - lo, 1);
  }
  double total_waiting = 0;
  for (const auto& u : r.summary.uavs) total_waiting += u.total_waiting;
  EXPECT_NEAR(logged_waiting, total_waiting, 0.1 * n * steps + 0.2);
  // Statistics: average velocity is distance over the time not spent waiting.
  for (size_t i = 0; i < n; ++i) {
    const auto& u = r.summary.uavs[i];
    EXPECT_NEAR(u.average_velocity, u.total_distance / (r.summary.mission_time - u.total_waiting), 1e-12);
  }
  EXPECT_NEAR(r.summary.uavs[0].total_distance, 90.0, 1.5);
  EXPECT_NEAR(r.summary.uavs[1].total_distance, 9.0, 0.5);
  EXPECT_NEAR(r.summary.uavs[2].total_distance, 15.0, 0.5);
  // Closest approach: UAV 1 at (8, 13) while UAV 2 passes along y = 15.
  EXPECT_GT(r.summary.min_separation, 1.7);
  EXPECT_LT(r.summary.min_separation, 2.3);
}

// Make before break (Plan's `phase`): a UAV of phase 1 leaves its waypoint only once every UAV
// of phase 0 of that step has arrived at its own.
TEST(Fly, PhasesReleaseOnArrival) {
  const auto terrain = gs::testing::flat_terrain(100, 100, 0.5);
  const std::vector<std::vector<Point3>> w{
      {{5, 5, 6}, {15, 5, 6}, {15, 5, 6}},    // the one that moves away: phase 1 in step 1
      {{30, 20, 6}, {5, 5, 6}, {5, 5, 6}},    // its replacement, a long flight
  };
  auto plan = gs::testing::plan_from_waypoints(w, terrain, mission());
  const FlyOptions opt;
  const auto free_run = fly_plan(plan, terrain, mission(), opt);
  plan.uavs[0].phase = {0, 1, 0};
  plan.uavs[1].phase = {0, 0, 0};
  const auto r = fly_plan(plan, terrain, mission(), opt);
  EXPECT_LT(free_run.arrival[0][1], free_run.arrival[1][1]) << "without phases it leaves at once";
  const double replaced = r.arrival[1][1];
  EXPECT_GT(r.arrival[0][1], replaced) << "with phases it arrives after its replacement";
  size_t held = 0;
  for (const auto& s : r.samples)
    if (s.uav == 0 && s.t >= r.step_start[1] && s.t < replaced) {
      EXPECT_LE(dist(s.position, w[0][0]), opt.position_tolerance + 0.05) << "t = " << s.t;
      ++held;
    }
  EXPECT_GT(held, 100u) << "it waited for the replacement's whole flight";
  EXPECT_NEAR(r.arrival[0][1] - replaced, free_run.arrival[0][1] - free_run.step_start[1], 0.5)
      << "then flew its usual leg";
}

// The barrier's UAVs fly their legs in lockstep (core/motion.h: GroupTiming): a line of three,
// one of which must climb over a wall, moves by different amounts; a fourth, not on the lines,
// flies ahead on its own.
TEST(Fly, BarrierFliesInLockstep) {
  auto terrain = gs::testing::flat_terrain(100, 100, 0.5);
  gs::testing::raise_block(terrain, 14, 0, 15, 9, 8.0);  // a wall under UAV 0's first leg only
  const std::vector<std::vector<Point3>> w{
      {{10, 5, 6}, {19, 5, 6}, {22, 6, 6}},
      {{10, 12, 6}, {19, 12, 6}, {20, 13, 6}},
      {{10, 19, 6}, {11, 19, 6}, {11, 19, 6}},  // holds in the last step
  };
  auto plan = gs::testing::plan_from_waypoints(w, terrain, mission(), true);
  const FlyOptions opt;
  const auto r = fly_plan(plan, terrain, mission(), opt);
  for (size_t s = 1; s < 3; ++s) {
    for (size_t i = 0; i < 3; ++i)
      EXPECT_NEAR(r.arrival[i][s] - r.step_start[s], plan.uavs[i].planned_arrival[s] - plan.uavs[0].planned_arrival[s - 1],
                  1.0)
          << "step " << s << " uav " << i << ": flown as planned";
    EXPECT_NEAR(r.arrival[0][s], r.arrival[1][s], 0.5) << "the barrier arrives together";
  }
  EXPECT_NEAR(r.arrival[2][2], r.step_start[2], 0.01) << "a UAV that holds arrives at once";
  // From the log: neighbours are never farther apart than at the two ends of the step, up to the
  // controller's tracking error.
  std::map<double, std::vector<gs::FlightSample>> by_time;
  for (const auto& s : r.samples) by_time[s.t].push_back(s);
  auto flat = [](const Point3& a, const Point3& b) { return std::hypot(a.x - b.x, a.y - b.y); };
  size_t checked = 0;
  for (const auto& [t, group] : by_time) {
    const int step = group[0].step;
    if (step == 0) continue;
    for (size_t i = 0; i + 1 < 3; ++i) {
      const double bound = std::max(flat(w[i][step - 1], w[i + 1][step - 1]), flat(w[i][step], w[i + 1][step]));
      EXPECT_LE(flat(group[i].position, group[i + 1].position), bound + 2 * r.max_tracking_error + 0.05)
          << "t = " << t << " uavs " << i << "-" << i + 1;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200u);
  // Flown on their own, UAV 1 would be across before UAV 0 has climbed over the wall, and the gap
  // between them would open far beyond both ends' distances.
  const auto alone = fly_plan(gs::testing::plan_from_waypoints(w, terrain, mission(), false), terrain, mission(), opt);
  double widest = 0;
  for (const auto& s : alone.samples)
    if (s.step == 1 && s.uav == 0)
      for (const auto& o : alone.samples)
        if (o.t == s.t && o.uav == 1) widest = std::max(widest, flat(s.position, o.position));
  EXPECT_GT(widest, std::max(flat(w[0][0], w[1][0]), flat(w[0][1], w[1][1])) + 1.0);
}

TEST(Fly, IsDeterministic) {
  const auto terrain = gs::testing::flat_terrain(60, 60, 0.5);
  const auto plan = gs::testing::plan_from_waypoints(
      {{{2, 2, 6}, {12, 7, 6}, {3, 20, 7}}, {{4, 2, 6}, {4, 12, 6}, {20, 20, 6}}}, terrain, mission());
  const auto a = fly_plan(plan, terrain, mission());
  const auto b = fly_plan(plan, terrain, mission());
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t k = 0; k < a.samples.size(); ++k) {
    const auto &x = a.samples[k], &y = b.samples[k];
    ASSERT_TRUE(x.t == y.t && x.uav == y.uav && x.step == y.step && x.position == y.position &&
                x.velocity == y.velocity && x.roll == y.roll && x.pitch == y.pitch && x.yaw == y.yaw &&
                x.waiting == y.waiting)
        << "sample " << k;
  }
  EXPECT_EQ(a.summary.mission_time, b.summary.mission_time);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.summary.uavs[i].total_distance, b.summary.uavs[i].total_distance);
    EXPECT_EQ(a.summary.uavs[i].total_waiting, b.summary.uavs[i].total_waiting);
  }
}

TEST(Fly, ClimbsOverTerrainKeepingClearance) {
  auto terrain = gs::testing::flat_terrain(80, 40, 0.5);
  gs::testing::raise_block(terrain, 15, 0, 20, 20, 10.0);  // a 10 m wall across the way
  auto m = mission();
  m.clearance = 2.0;
  const auto plan = gs::testing::plan_from_waypoints({{{5, 10, 6}, {30, 10, 6}, {5, 10, 6}}}, terrain, m);
  const auto r = fly_plan(plan, terrain, m);
  // Flying at 12 m over a 10 m wall: the smallest clearance is over the wall, close to 2 m.
  EXPECT_GT(r.summary.min_terrain_clearance, m.clearance - 0.3);
  EXPECT_LT(r.summary.min_terrain_clearance, m.clearance + 0.3);
  double top = 0;
  for (const auto& s : r.samples) top = std::max(top, s.position.z);
  EXPECT_NEAR(top, 12.0, 0.3);
  EXPECT_NEAR(r.summary.uavs[0].total_distance, 2 * (25.0 + 12.0), 1.5);
}

TEST(Fly, StartsFromTheLaunchPositions) {
  const auto terrain = gs::testing::flat_terrain(40, 40, 0.5);
  auto plan = gs::testing::plan_from_waypoints({{{5, 5, 6}, {9, 5, 6}}}, terrain, mission());
  plan.launch = {Point3{5, 1, 0.5}};
  const auto r = fly_plan(plan, terrain, mission());
  EXPECT_EQ(r.samples.front().position, (Point3{5, 1, 0.5}));
  // Climb 5.5 m then 4 m north: at least the trapezoid times of both legs.
  EXPECT_GE(r.arrival[0][0], gs::trapezoid_time(5.5, 1, 1) + gs::trapezoid_time(4, 1, 1));
  plan.launch.push_back(Point3{0, 0, 0});
  EXPECT_THROW(fly_plan(plan, terrain, mission()), gs::Error);
}

TEST(Fly, DivergingControllerFailsInsteadOfHanging) {
  const auto terrain = gs::testing::flat_terrain(40, 40, 0.5);
  const auto plan = gs::testing::plan_from_waypoints({{{5, 5, 6}, {15, 5, 6}}}, terrain, mission());
  FlyOptions opt;
  opt.quad.position_gain = {-0.5, -0.5, -0.5};  // pushes away from the reference
  try {
    fly_plan(plan, terrain, mission(), opt);
    FAIL() << "expected gs::Error";
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();
  }
}

TEST(Fly, UnreachableToleranceHitsTheStepTimeLimit) {
  const auto terrain = gs::testing::flat_terrain(40, 40, 0.5);
  const auto plan = gs::testing::plan_from_waypoints({{{5, 5, 6}, {8, 5, 6}}}, terrain, mission());
  FlyOptions opt;
  opt.position_tolerance = 1e-300;  // never reached
  opt.step_time_margin = 2.0;
  try {
    fly_plan(plan, terrain, mission(), opt);
    FAIL() << "expected gs::Error";
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("did not reach"), std::string::npos) << e.what();
  }
}

TEST(Fly, RejectsBadOptionsAndPlans) {
  const auto terrain = gs::testing::flat_terrain(40, 40, 0.5);
  const auto plan = gs::testing::plan_from_waypoints({{{5, 5, 6}, {8, 5, 6}}}, terrain, mission());
  FlyOptions opt;
  opt.physics_rate = 100;
  EXPECT_THROW(fly_plan(plan, terrain, mission(), opt), gs::Error);
  opt = {};
  opt.log_rate = 7;
  EXPECT_THROW(fly_plan(plan, terrain, mission(), opt), gs::Error);
  opt = {};
  opt.quad.rotor_max_thrust = 3.0;  // cannot lift 1.5 kg
  EXPECT_THROW(fly_plan(plan, terrain, mission(), opt), gs::Error);
  auto bad = plan;
  bad.team_size = 2;
  EXPECT_THROW(fly_plan(bad, terrain, mission()), gs::Error);
  bad = plan;
  bad.uavs[0].waypoints.clear();
  EXPECT_THROW(fly_plan(bad, terrain, mission()), gs::Error);
  gs::Plan two = gs::testing::plan_from_waypoints({{{5, 5, 6}, {8, 5, 6}}, {{5, 9, 6}, {8, 9, 6}}},
                                                  terrain, mission());
  two.uavs[1].waypoints.pop_back();
  EXPECT_THROW(fly_plan(two, terrain, mission()), gs::Error);
}

TEST(Fly, RotorThrustsStayWithinLimitsOnAPlan) {
  const auto terrain = gs::testing::flat_terrain(60, 60, 0.5);
  auto m = mission();
  m.max_speed = 4;
  m.max_acceleration = 4;
  const auto plan = gs::testing::plan_from_waypoints({{{5, 5, 6}, {25, 5, 16}, {5, 25, 6}}}, terrain, m);
  const auto r = fly_plan(plan, terrain, m);
  const FlyOptions opt;
  EXPECT_GE(r.min_rotor_thrust, opt.quad.rotor_min_thrust);
  EXPECT_LE(r.max_rotor_thrust, opt.quad.rotor_max_thrust);
  EXPECT_GT(r.max_rotor_thrust, 0.5 * opt.quad.mass * opt.quad.gravity / 4 * 2);  // really used
}

}  // namespace

namespace limits_test {
// A route with every kind of leg: horizontal moves of several lengths (short ones stay triangles),
// a turn back, and a climb over a wall and the descent behind it.
struct Route {
  gs::Terrain25D terrain;
  std::vector<Point3> waypoints;
};
Route route() {
  Route r{gs::testing::flat_terrain(120, 60, 0.5), {}};
  gs::testing::raise_block(r.terrain, 35, 0, 40, 30, 6.0);
  r.waypoints = {{5, 10, 3}, {6.2, 10, 3}, {12, 10, 3}, {12, 11, 3}, {30, 11, 3}, {50, 11, 3}, {50, 25, 5}, {5, 25, 3}};
  return r;
}
}  // namespace limits_test

// The mission's max_speed and max_acceleration hold for the flown state, not only for the
// reference: measured at every physics step, within gs-fly's stated tolerances (docs/flight.md:
// 2 % for speed, 15 % for acceleration, whose feedback adds to the feed-forward while the tilt
// catches up), at the bundled maps' limits and the variants'. Without the controller's speed limit
// the position loop's correction adds to the planned speed.
TEST(Fly, FlownStateKeepsTheSpeedAndAccelerationLimits) {
  const auto r = limits_test::route();
  for (const auto& [speed, acceleration] : std::vector<std::pair<double, double>>{
           {1, 1}, {0.25, 1}, {0.5, 1}, {2, 1}, {1, 0.5}, {1, 4}, {3, 3}}) {
    auto m = mission();
    m.max_speed = speed;
    m.max_acceleration = acceleration;
    const auto plan = gs::testing::plan_from_waypoints({r.waypoints}, r.terrain, m);
    const auto kept = fly_plan(plan, r.terrain, m);
    FlyOptions loose;
    loose.keep_limits = false;
    const auto free = fly_plan(plan, r.terrain, m, loose);
    std::printf("v %.2f a %.2f: kept %.4f m/s %.4f m/s² (deviation %.4f m, %.2f s); without %.4f m/s %.4f m/s² (%.4f m, %.2f s)\n",
                speed, acceleration, kept.summary.max_flown_speed, kept.summary.max_flown_acceleration,
                kept.summary.max_reference_deviation, kept.summary.mission_time, free.summary.max_flown_speed,
                free.summary.max_flown_acceleration, free.summary.max_reference_deviation, free.summary.mission_time);
    EXPECT_LE(kept.summary.max_flown_speed, (1 + gs::fly::kSpeedTolerance) * speed) << speed << " " << acceleration;
    EXPECT_LE(kept.summary.max_flown_acceleration, (1 + gs::fly::kAccelerationTolerance) * acceleration)
        << speed << " " << acceleration;
    EXPECT_GT(kept.summary.max_flown_speed, 0.95 * speed);
    EXPECT_LE(kept.summary.max_flown_speed, free.summary.max_flown_speed);
    // The protocol's tolerance is kept at every one of these limits.
    EXPECT_LE(kept.summary.max_reference_deviation, gs::kProtocolTolerance) << speed << " " << acceleration;
    // The samples of the log agree with the summary.
    for (const auto& s : kept.samples)
      EXPECT_LE(std::hypot(s.velocity.x, s.velocity.y, s.velocity.z), kept.summary.max_flown_speed + 1e-12);
  }
}
