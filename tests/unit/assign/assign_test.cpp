#include "assign/assign.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/error.h"
#include "testing/flight_terrain.h"

namespace {

using gs::Point3;
using gs::assign::assign_plan;

// These tests check the travel-time assignment and the heuristic departure phases on random pose
// sets that sweep nothing; the certificate that may split those phases is tested on sweeps
// (certified_phases_test.cpp, the pipeline tests). They time the plan stop-and-go, the timing
// whose rules they check; smooth runs are compared with it below and tested in
// tests/unit/core/trajectory_test.cpp.
gs::assign::AssignOptions uncertified() {
  gs::assign::AssignOptions o;
  o.certify = false;
  o.trajectory = gs::TrajectoryMode::stop_and_go;
  return o;
}

gs::Mission test_mission() {
  gs::Mission m;
  m.max_speed = 1.5;
  m.max_acceleration = 0.8;
  m.clearance = 1.0;
  return m;
}

// Minimum total travel time from `from` to `targets` over every injective choice (brute force).
double best_step_time(const std::vector<Point3>& from, const std::vector<gs::Pose>& targets,
                      const gs::Terrain25D& t, const gs::Mission& m) {
  const Eigen::MatrixXd c = gs::assign::travel_time_matrix(from, targets, t, gs::MotionLimits::of(m));
  std::vector<int> rows(from.size());
  std::iota(rows.begin(), rows.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {  // the first |targets| entries of each permutation take poses 0..k-1
    double s = 0;
    for (size_t j = 0; j < targets.size(); ++j) s += c(rows[j], static_cast<Eigen::Index>(j));
    best = std::min(best, s);
  } while (std::next_permutation(rows.begin(), rows.end()));
  return best;
}

// Everything a plan promises, checked against the poses it was made from. Adds to `late` how many
// UAVs left a step late (phase > 0) for a replacement and to `joined` how many waited with a
// neighbour they would have parted from, so callers can tell that both rules were exercised.
void check_invariants(const gs::PoseSet& poses, const gs::Plan& plan, const gs::Terrain25D& t,
                      const gs::Mission& m, bool default_launch, size_t* late_count = nullptr,
                      size_t* joined_count = nullptr) {
  const size_t n = static_cast<size_t>(plan.team_size);
  const size_t steps = poses.steps.size();
  ASSERT_EQ(plan.uavs.size(), n);
  size_t largest = 0;
  for (const auto& s : poses.steps) largest = std::max(largest, s.poses.size());
  EXPECT_EQ(n, largest);
  double start = 0, distance = 0;
  size_t late = 0, joined = 0;
  std::vector<Point3> at(n);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(plan.uavs[i].waypoints.size(), steps);
    ASSERT_EQ(plan.uavs[i].planned_arrival.size(), steps);
    ASSERT_EQ(plan.uavs[i].pose.size(), steps);
    at[i] = default_launch ? plan.uavs[i].waypoints[0] : plan.launch[i];
  }
  // Where UAV i takes its next pose at or after step s (nullptr: never again).
  auto next_pose = [&](size_t i, size_t s) -> const Point3* {
    for (size_t k = s; k < steps; ++k)
      if (plan.uavs[i].pose[k] >= 0) return &poses.steps[k].poses[static_cast<size_t>(plan.uavs[i].pose[k])].position;
    return nullptr;
  };
  for (size_t s = 0; s < steps; ++s) {
    const auto& targets = poses.steps[s].poses;
    std::vector<int> taken(targets.size(), 0);
    std::vector<double> travel(n, 0);
    std::vector<gs::Transfer> transfer(n);
    int phases = 0;
    for (size_t i = 0; i < n; ++i) {
      const auto& u = plan.uavs[i];
      ASSERT_EQ(u.phase.size(), steps);
      ASSERT_GE(u.phase[s], 0);
      ASSERT_LT(u.phase[s], static_cast<int>(n));
      phases = std::max(phases, u.phase[s] + 1);
      const int k = u.pose[s];
      ASSERT_GE(k, -1);
      ASSERT_LT(k, static_cast<int>(targets.size()));
      if (k >= 0) {
        ++taken[k];
        EXPECT_EQ(u.waypoints[s], targets[k].position);
      } else if (s > 0 && u.pose[s - 1] < 0 && next_pose(i, s)) {
        EXPECT_EQ(u.waypoints[s], *next_pose(i, s)) << "an idle UAV flies ahead to its next pose";
      } else {
        EXPECT_EQ(u.waypoints[s], at[i]) << "a UAV that has just left a line holds where it is";
      }
      if (s > 0 || !default_launch) {
        transfer[i] = gs::plan_transfer(at[i], u.waypoints[s], t, m);
        travel[i] = transfer[i].duration();
        distance += transfer[i].distance();
      }
    }
    // The barrier's UAVs (a pose before and after) of one phase fly in lockstep: they all arrive
    // after the longest climb, the longest horizontal leg and the longest descent among them.
    for (int p = 0; p < phases && s > 0; ++p) {
      double climb = 0, cruise = 0, descend = 0;
      std::vector<size_t> group;
      for (size_t i = 0; i < n; ++i) {
        const auto& u = plan.uavs[i];
        if (u.phase[s] != p || u.pose[s - 1] < 0 || u.pose[s] < 0) continue;
        group.push_back(i);
        climb = std::max(climb, transfer[i].climb.duration());
        cruise = std::max(cruise, transfer[i].cruise.duration());
        descend = std::max(descend, transfer[i].descend.duration());
      }
      for (size_t i : group)
        if (transfer[i].distance() > 0) travel[i] = climb + cruise + descend;
    }
    // Make before break: a UAV that leaves its pose for one farther than half a sensor range
    // leaves after every UAV that comes from farther than a sensor range to take its place (a
    // waypoint within half a sensor range of it); a UAV leaves late only for such a replacement,
    // or with a neighbour it would part from. Neighbours (barrier UAVs whose poses before and
    // after are within two sensor ranges) never part: while one of them has moved and the other
    // waits, they are within 2 (s_range − margin).
    if (s > 0) {
      auto flat = [](const Point3& a, const Point3& b) { return std::hypot(a.x - b.x, a.y - b.y); };
      const double short_move = 0.5 * m.sensor_range, far_move = m.sensor_range;
      const double reach = 2 * (m.sensor_range - m.cover_margin), overlap = 2 * m.sensor_range;
      auto barrier = [&](size_t i) { return plan.uavs[i].pose[s - 1] >= 0 && plan.uavs[i].pose[s] >= 0; };
      auto neighbours = [&](size_t i, size_t k) {
        return barrier(i) && barrier(k) && flat(at[i], at[k]) <= overlap &&
               flat(plan.uavs[i].waypoints[s], plan.uavs[k].waypoints[s]) <= overlap;
      };
      auto would_part = [&](size_t early, size_t later) {  // early has moved, later has not
        return neighbours(early, later) && flat(plan.uavs[early].waypoints[s], at[later]) > reach;
      };
      for (size_t i = 0; i < n; ++i)
        for (size_t k = 0; k < n; ++k)
          if (plan.uavs[k].phase[s] < plan.uavs[i].phase[s]) {
            EXPECT_FALSE(would_part(k, i)) << "step " << s << ": " << k << " moves before " << i << " and parts from it";
          }
      for (size_t i = 0; i < n; ++i) {
        const auto& u = plan.uavs[i];
        bool waits = false;
        if (u.pose[s - 1] >= 0 && flat(at[i], u.waypoints[s]) > short_move)
          for (size_t j = 0; j < n; ++j)
            if (j != i && flat(at[j], plan.uavs[j].waypoints[s]) > far_move &&
                flat(plan.uavs[j].waypoints[s], at[i]) <= short_move) {
              waits = true;
              late += u.phase[s] > 0;
              EXPECT_GE(u.phase[s], plan.uavs[j].phase[s]) << "step " << s << ": " << i << " waits for " << j;
            }
        bool joins = false;
        for (size_t k = 0; k < n; ++k)
          joins = joins || (k != i && plan.uavs[k].phase[s] == u.phase[s] && would_part(i, k));
        if (!waits && u.phase[s] > 0) {
          EXPECT_TRUE(joins) << "step " << s << " uav " << i << " has nobody to wait for or with";
          joined += joins;
        }
      }
    }
    // Phase p departs when every lower phase has arrived.
    double departure = start, next = start;
    for (int p = 0; p < phases; ++p) {
      double end = departure;
      for (size_t i = 0; i < n; ++i) {
        if (plan.uavs[i].phase[s] != p) continue;
        EXPECT_NEAR(plan.uavs[i].planned_arrival[s], departure + travel[i], 1e-9) << "step " << s << " uav " << i;
        end = std::max(end, departure + travel[i]);
      }
      departure = end;
      next = std::max(next, end);
    }
    for (size_t i = 0; i < n; ++i) at[i] = plan.uavs[i].waypoints[s];
    for (size_t k = 0; k < targets.size(); ++k) EXPECT_EQ(taken[k], 1) << "step " << s << " pose " << k;
    start = next;
  }
  EXPECT_NEAR(plan.planned_mission_time, start, 1e-9);
  EXPECT_NEAR(plan.planned_total_distance, distance, 1e-9);
  if (late_count) *late_count += late;
  if (joined_count) *joined_count += joined;
}

TEST(AssignPlan, InvariantsOnRandomPoseSets) {
  const auto terrain = gs::testing::flat_terrain(60, 60, 0.5);
  const auto m = test_mission();
  size_t late = 0, joined = 0;
  // Sparse sets (30 m square) make replacements from far; dense ones (12 m) put neighbours close
  // enough that one moving early would part from one that waits.
  for (const double extent : {30.0, 12.0})
    for (uint32_t seed = 1; seed <= 10; ++seed) {
      const auto poses = gs::testing::random_pose_set(seed, 12, 6, extent, 6.0);
      const auto plan = assign_plan(poses, terrain, m, uncertified());
      check_invariants(poses, plan, terrain, m, true, &late, &joined);
      EXPECT_TRUE(plan.launch.empty());
    }
  EXPECT_GT(late, 0u) << "no UAV waited for a replacement: make before break went untested";
  EXPECT_GT(joined, 0u) << "no UAV waited with a neighbour: the rule against parting went untested";
}

TEST(AssignPlan, SmoothTimingChangesOnlyTheTimesAndIsNoSlower) {
  const auto terrain = gs::testing::flat_terrain(60, 60, 0.5);
  const auto m = test_mission();
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    const auto poses = gs::testing::random_pose_set(seed, 12, 6, 12.0, 6.0);
    const auto stop = assign_plan(poses, terrain, m, uncertified());
    gs::assign::AssignOptions o = uncertified();
    o.trajectory = gs::TrajectoryMode::smooth;
    const auto smooth = assign_plan(poses, terrain, m, o);
    EXPECT_EQ(stop.trajectory.mode, "stop-and-go");
    EXPECT_EQ(smooth.trajectory.mode, "smooth");
    EXPECT_LE(smooth.planned_mission_time, stop.planned_mission_time + 1e-9) << "seed " << seed;
    ASSERT_EQ(smooth.uavs.size(), stop.uavs.size());
    for (size_t i = 0; i < stop.uavs.size(); ++i) {
      EXPECT_EQ(smooth.uavs[i].pose, stop.uavs[i].pose);
      EXPECT_EQ(smooth.uavs[i].phase, stop.uavs[i].phase);
      for (size_t k = 0; k < stop.uavs[i].waypoints.size(); ++k)
        EXPECT_EQ(smooth.uavs[i].waypoints[k], stop.uavs[i].waypoints[k]);
    }
  }
}

// Free flights (AssignOptions::fly_ahead = free): the same waypoints as flying ahead directly, but
// a UAV that flies ahead is free (kFreePhase) in every step between leaving the lines (and holding
// one step) and its next pose; its flight leaves as the first of them starts, and only the step
// that needs its pose waits for it. So the mission is never longer.
TEST(AssignPlan, FreeFlightsHoldOnlyTheStepThatNeedsTheirPose) {
  const auto terrain = gs::testing::flat_terrain(60, 60, 0.5);
  const auto m = test_mission();
  size_t flights = 0, overlapping = 0, shorter = 0;
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    const auto poses = gs::testing::random_pose_set(seed, 12, 6, 30.0, 6.0);
    const auto direct = assign_plan(poses, terrain, m, uncertified());
    gs::assign::AssignOptions o = uncertified();
    o.fly_ahead = gs::assign::FlyAhead::free;
    const auto plan = assign_plan(poses, terrain, m, o);
    EXPECT_EQ(plan.fly_ahead, "free");
    EXPECT_EQ(direct.fly_ahead, "direct");
    EXPECT_LE(plan.planned_mission_time, direct.planned_mission_time + 1e-9) << "seed " << seed;
    shorter += plan.planned_mission_time < direct.planned_mission_time - 1e-6;
    const size_t n = plan.uavs.size(), steps = poses.steps.size();
    ASSERT_EQ(direct.uavs.size(), n);
    auto is_free = [&](size_t i, size_t k) { return plan.uavs[i].phase[k] == gs::kFreePhase; };
    for (size_t i = 0; i < n; ++i) {
      const auto &u = plan.uavs[i], &d = direct.uavs[i];
      EXPECT_EQ(u.pose, d.pose);
      for (size_t k = 0; k < steps; ++k) {
        EXPECT_EQ(u.waypoints[k], d.waypoints[k]) << "seed " << seed << " uav " << i << " step " << k;
        bool later = false;
        for (size_t j = k; j < steps; ++j) later = later || u.pose[j] >= 0;
        const bool ahead = k > 0 && u.pose[k] < 0 && u.pose[k - 1] < 0 && later;
        EXPECT_EQ(is_free(i, k), ahead) << "seed " << seed << " uav " << i << " step " << k;
      }
    }
    double start = 0, end = 0;
    for (size_t k = 0; k < steps; ++k) {
      if (k > 0) {
        start = 0;
        for (size_t i = 0; i < n; ++i)
          if (!is_free(i, k)) start = std::max(start, plan.uavs[i].planned_arrival[k - 1]);
      }
      for (size_t i = 0; i < n; ++i) {
        const auto& u = plan.uavs[i];
        if (!is_free(i, k)) {
          EXPECT_GE(u.planned_arrival[k], start - 1e-9) << "seed " << seed << " uav " << i << " step " << k;
          continue;
        }
        if (is_free(i, k - 1)) continue;
        size_t last = k;
        while (last + 1 < steps && is_free(i, last + 1)) ++last;
        ++flights;
        const double arrive = start + gs::plan_transfer(u.waypoints[k - 1], u.waypoints[last], terrain, m).duration();
        EXPECT_NEAR(u.planned_arrival[k], arrive, 1e-9);
        EXPECT_NEAR(u.planned_arrival[last], arrive, 1e-9);
        overlapping += last > k && [&] {
          double next = 0;  // the start of step k + 1: before the flight has arrived?
          for (size_t j = 0; j < n; ++j)
            if (!is_free(j, k + 1)) next = std::max(next, plan.uavs[j].planned_arrival[k]);
          return next < arrive - 1e-9;
        }();
      }
    }
    for (size_t i = 0; i < n; ++i) end = std::max(end, plan.uavs[i].planned_arrival[steps - 1]);
    EXPECT_NEAR(plan.planned_mission_time, end, 1e-9);
  }
  EXPECT_GT(flights, 10u);
  EXPECT_GT(overlapping, 0u) << "no free flight went on while the next step started: nothing tested";
  EXPECT_GT(shorter, 0u);
}

TEST(AssignPlan, EachStepMinimisesTotalTravelTime) {
  auto terrain = gs::testing::flat_terrain(60, 60, 0.5);
  gs::testing::raise_block(terrain, 10, 0, 14, 30, 8.0);  // a ridge worth climbing over
  const auto m = test_mission();
  for (uint32_t seed = 11; seed <= 16; ++seed) {
    const auto poses = gs::testing::random_pose_set(seed, 8, 6, 30.0, 6.0);
    const auto plan = assign_plan(poses, terrain, m, uncertified());
    // The matrix is built from where each UAV last held a pose (idle UAVs fly ahead later).
    std::vector<Point3> held;
    for (const auto& u : plan.uavs) held.push_back(u.waypoints[0]);
    for (size_t s = 1; s < poses.steps.size(); ++s) {
      for (size_t i = 0; i < plan.uavs.size(); ++i)
        if (plan.uavs[i].pose[s - 1] >= 0) held[i] = plan.uavs[i].waypoints[s - 1];
      double chosen = 0;
      for (size_t i = 0; i < plan.uavs.size(); ++i)
        if (plan.uavs[i].pose[s] >= 0)
          chosen += gs::plan_transfer(held[i], plan.uavs[i].waypoints[s], terrain, m).duration();
      EXPECT_NEAR(chosen, best_step_time(held, poses.steps[s].poses, terrain, m), 1e-9)
          << "seed " << seed << " step " << s;
    }
  }
}

TEST(AssignPlan, DefaultLaunchIsTheFirstStep) {
  gs::PoseSet poses;
  poses.steps.resize(3);
  poses.steps[0].poses = {{Point3{5, 5, 6}, 0, {}}};
  poses.steps[1].poses = {{Point3{5, 8, 6}, 0, {}}, {Point3{9, 5, 6}, 0, {}}, {Point3{5, 5, 6}, 0, {}}};
  poses.steps[2].poses = {{Point3{20, 8, 6}, 0, {}}};
  poses.team_size = 3;
  const auto terrain = gs::testing::flat_terrain(60, 60, 0.5);
  const auto plan = assign_plan(poses, terrain, test_mission(), uncertified());
  check_invariants(poses, plan, terrain, test_mission(), true);
  ASSERT_EQ(plan.team_size, 3);
  EXPECT_EQ(plan.uavs[0].pose[0], 0);
  EXPECT_EQ(plan.uavs[1].pose[0], -1);
  EXPECT_EQ(plan.uavs[2].pose[0], -1);
  for (const auto& u : plan.uavs) {
    EXPECT_EQ(u.waypoints[0], (Point3{5, 5, 6}));
    EXPECT_EQ(u.planned_arrival[0], 0.0);
  }
  // Step 2: one UAV has no travel at all (pose 2 is where they all are).
  int zero = 0;
  for (const auto& u : plan.uavs) zero += u.planned_arrival[1] == 0.0;
  EXPECT_EQ(zero, 1);
  // Step 3: only one pose, (20, 8); the UAV at (9, 5) is closest and takes it, the others hold.
  int holding = 0;
  for (const auto& u : plan.uavs) holding += u.pose[2] == -1;
  EXPECT_EQ(holding, 2);
  for (const auto& u : plan.uavs) {
    if (u.pose[2] == 0) {
      EXPECT_EQ(u.waypoints[1], (Point3{9, 5, 6}));
    }
  }
  const double rise = gs::kAccelerationRiseTime;
  const double expected_last = gs::trapezoid_time(std::hypot(11.0, 3.0), 1.5, 0.8, rise);
  EXPECT_NEAR(plan.planned_mission_time,
              gs::trapezoid_time(4.0, 1.5, 0.8, rise) + expected_last, 1e-9);
}

TEST(AssignPlan, ExplicitLaunchIsRecordedAndAssigned) {
  auto poses = gs::testing::random_pose_set(5, 6, 4, 20.0, 6.0);
  const auto terrain = gs::testing::flat_terrain(60, 60, 0.5);
  gs::assign::AssignOptions opt = uncertified();
  opt.launch = {Point3{0, 0, 6}, Point3{1, 0, 6}, Point3{2, 0, 6}, Point3{3, 0, 6}};
  const auto plan = assign_plan(poses, terrain, test_mission(), opt);
  EXPECT_EQ(plan.launch, opt.launch);
  check_invariants(poses, plan, terrain, test_mission(), false);
  opt.launch.pop_back();
  EXPECT_THROW(assign_plan(poses, terrain, test_mission(), opt), gs::Error);
}

TEST(AssignPlan, PrefersTheUavThatNeedNotClimb) {
  // Two UAVs, one pose beyond a tall wall. The UAV on the same side reaches it with no climb.
  auto terrain = gs::testing::flat_terrain(80, 20, 0.5);
  gs::testing::raise_block(terrain, 19, 0, 21, 10, 20.0);
  gs::PoseSet poses;
  poses.steps.resize(2);
  poses.steps[0].poses = {{Point3{10, 5, 6}, 0, {}}, {Point3{23, 5, 6}, 0, {}}};
  poses.steps[1].poses = {{Point3{33, 5, 6}, 0, {}}};
  const auto plan = assign_plan(poses, terrain, test_mission(), uncertified());
  EXPECT_EQ(plan.uavs[1].pose[1], 0);
  EXPECT_EQ(plan.uavs[0].pose[1], -1);
}

TEST(AssignPlan, IsDeterministicWithTies) {
  // Every UAV starts at the same place, so many assignments tie.
  gs::PoseSet poses;
  poses.steps.resize(4);
  poses.steps[0].poses = {{Point3{10, 10, 6}, 0, {}}};
  poses.steps[1].poses = {{Point3{12, 10, 6}, 0, {}}, {Point3{8, 10, 6}, 0, {}}, {Point3{10, 12, 6}, 0, {}},
                          {Point3{10, 8, 6}, 0, {}}};
  poses.steps[2].poses = {{Point3{10, 10, 6}, 0, {}}, {Point3{10, 10, 6}, 0, {}}};
  poses.steps[3].poses = poses.steps[1].poses;
  const auto terrain = gs::testing::flat_terrain(40, 40, 0.5);
  const auto a = assign_plan(poses, terrain, test_mission(), uncertified());
  check_invariants(poses, a, terrain, test_mission(), true);
  for (int rep = 0; rep < 3; ++rep) {
    const auto b = assign_plan(poses, terrain, test_mission(), uncertified());
    for (size_t i = 0; i < a.uavs.size(); ++i) {
      EXPECT_EQ(a.uavs[i].pose, b.uavs[i].pose);
      EXPECT_EQ(a.uavs[i].waypoints, b.uavs[i].waypoints);
      EXPECT_EQ(a.uavs[i].planned_arrival, b.uavs[i].planned_arrival);
    }
    EXPECT_EQ(a.planned_mission_time, b.planned_mission_time);
  }
}

TEST(AssignPlan, StepsWithoutPosesHold) {
  gs::PoseSet poses;
  poses.steps.resize(3);
  poses.steps[0].poses = {{Point3{4, 4, 6}, 0, {}}, {Point3{6, 4, 6}, 0, {}}};
  poses.steps[2].poses = {{Point3{4, 9, 6}, 0, {}}};
  const auto terrain = gs::testing::flat_terrain(40, 40, 0.5);
  const auto plan = assign_plan(poses, terrain, test_mission(), uncertified());
  check_invariants(poses, plan, terrain, test_mission(), true);
  for (const auto& u : plan.uavs) EXPECT_EQ(u.pose[1], -1);
}

TEST(AssignPlan, RejectsBadInput) {
  const auto terrain = gs::testing::flat_terrain(10, 10, 1.0);
  EXPECT_THROW(assign_plan(gs::PoseSet{}, terrain, test_mission(), uncertified()), gs::Error);
  gs::PoseSet empty_steps;
  empty_steps.steps.resize(2);
  EXPECT_THROW(assign_plan(empty_steps, terrain, test_mission(), uncertified()), gs::Error);
  auto poses = gs::testing::random_pose_set(1, 3, 3, 5.0, 6.0);
  poses.team_size = 5;
  EXPECT_THROW(assign_plan(poses, terrain, test_mission(), uncertified()), gs::Error);
  poses.team_size = 3;
  auto m = test_mission();
  m.max_speed = 0;
  EXPECT_THROW(assign_plan(poses, terrain, m, uncertified()), gs::Error);
  gs::PoseSet late;
  late.steps.resize(2);
  late.steps[1].poses = {{Point3{1, 1, 6}, 0, {}}};
  EXPECT_THROW(assign_plan(late, terrain, test_mission(), uncertified()), gs::Error);
}

}  // namespace
