// gs::verify on hand-made plans and flights: sweeps that must pass and sweeps built to fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/error.h"
#include "testing/verify_scenes.h"
#include "verify/verify.h"

namespace {

using gs::Plan;
using gs::Point3;
using gs::testing::LineSweep;
using gs::verify::VerifyReport;
using gs::visibility::Trajectory;

// A corridor 30 m long (200 cells of 0.15 m) with 60 free rows (9 m, y ∈ [0.15, 9.15]) between two
// walls; sensor range 1.5 m = 10 cells, so 4 UAVs 2.25 m apart form a closed line across it.
struct Corridor {
  gs::Terrain25D terrain = gs::testing::verify_corridor(200, 60, 0.15);
  gs::Mission mission;
  LineSweep sweep;
  Corridor() {
    mission.flight_height = 3.0;
    mission.sensor_range = 1.5;
    mission.target_height = 0.2;
    sweep.uavs = 4;
    sweep.y_low = 0.15;
    sweep.y_high = 9.15;
    sweep.x_start = 0.5;
    sweep.x_end = 29.5;
    sweep.step = 0.3;
    sweep.speed = 0.5;
  }
};

void shift_y(Plan& plan, int uav, double dy, size_t from_step = 0) {
  auto& w = plan.uavs[static_cast<size_t>(uav)].waypoints;
  for (size_t k = from_step; k < w.size(); ++k) w[k].y += dy;
}

void expect_sane(const VerifyReport& r, const Corridor& c) {
  EXPECT_EQ(r.free_cells, 200u * 60u);
  EXPECT_EQ(r.guarantee, r.contaminated_cells == 0);
  EXPECT_LE(r.cleared_fraction.size(), 1000u);
  ASSERT_FALSE(r.cleared_fraction.empty());
  EXPECT_DOUBLE_EQ(r.cleared_fraction.front().t, r.start_time);
  EXPECT_DOUBLE_EQ(r.cleared_fraction.back().t, r.end_time);
  EXPECT_NEAR(r.cleared_fraction.back().cleared, 1.0 - double(r.contaminated_cells) / r.free_cells, 1e-12);
  for (size_t k = 1; k < r.cleared_fraction.size(); ++k)
    EXPECT_LE(r.cleared_fraction[k - 1].t, r.cleared_fraction[k].t);
  EXPECT_EQ(r.uavs, c.sweep.uavs);
}

// The report's lasting recontamination against a count of our own over the samples the replay
// hands to on_sample: per cell the last sample at which it turned contaminated, and the earliest
// of those among the cells contaminated after the last sample. Returns the report.
VerifyReport expect_lasting_recontamination(
    const std::function<VerifyReport(const gs::verify::VerifyOptions&)>& verify) {
  constexpr size_t kNever = std::numeric_limits<size_t>::max();
  std::vector<size_t> turned;
  std::vector<uint8_t> contaminated;
  gs::verify::VerifyOptions options;
  options.on_sample = [&](const gs::visibility::ContaminationReplay& e) {
    if (turned.empty()) turned.assign(e.contaminated().data.size(), kNever);
    for (uint32_t k : e.newly_contaminated()) turned[k] = e.samples() - 1;
    contaminated = e.contaminated().data;
  };
  const VerifyReport r = verify(options);
  size_t earliest = kNever;
  for (size_t k = 0; k < turned.size(); ++k)
    if (contaminated[k]) earliest = std::min(earliest, turned[k]);
  if (earliest == kNever) {
    EXPECT_FALSE(r.lasting_recontamination.has_value());
    return r;
  }
  EXPECT_FALSE(r.guarantee);
  EXPECT_TRUE(r.lasting_recontamination.has_value());
  EXPECT_TRUE(r.first_recontamination.has_value());
  if (r.lasting_recontamination && r.first_recontamination) {
    EXPECT_EQ(r.lasting_recontamination->sample, earliest);
    EXPECT_GE(r.lasting_recontamination->sample, r.first_recontamination->sample);
    EXPECT_GE(r.lasting_recontamination->t, r.first_recontamination->t);
  }
  return r;
}

TEST(VerifyPlan, ClosedLineSweepingTheCorridorPasses) {
  Corridor c;
  const Plan plan = gs::testing::line_sweep_plan(c.sweep);
  VerifyReport r = gs::verify::verify_plan(c.terrain, c.mission, plan);
  expect_sane(r, c);
  EXPECT_TRUE(r.guarantee);
  EXPECT_EQ(r.source, "plan");
  EXPECT_EQ(r.contaminated_cells, 0u);
  EXPECT_FALSE(r.first_recontamination.has_value());
  EXPECT_FALSE(r.lasting_recontamination.has_value());
  EXPECT_EQ(r.recontamination_events, 0u);
  ASSERT_TRUE(r.all_clear_time.has_value());
  EXPECT_GT(*r.all_clear_time, 0.9 * r.end_time);
  EXPECT_NEAR(r.end_time, (29.5 - 0.5) / 0.5, 1e-9);
  for (size_t k = 1; k < r.cleared_fraction.size(); ++k)
    EXPECT_GE(r.cleared_fraction[k].cleared, r.cleared_fraction[k - 1].cleared);
  EXPECT_EQ(gs::verify::failure_summary(r), "guarantee held");
  // Every sample moves a UAV by at most one cell: ~one sample per cell of the 29 m sweep.
  EXPECT_GE(r.samples, 29.0 / 0.15);
}

TEST(VerifyPlan, FlownLogOfThePassingPlanPasses) {
  Corridor c;
  const auto log = gs::testing::flight_log_of(gs::testing::line_sweep_plan(c.sweep), 10.0);
  VerifyReport r = gs::verify::verify_flight_log(c.terrain, c.mission, log);
  EXPECT_EQ(r.source, "flight-log");
  EXPECT_TRUE(r.guarantee) << gs::verify::failure_summary(r);
}

TEST(VerifyPlan, GapInTheLineIsCaughtAndNamed) {
  Corridor c;
  Plan plan = gs::testing::line_sweep_plan(c.sweep);
  shift_y(plan, 1, -0.6);  // UAV 1 and UAV 2 move apart: 3.45 m between them, footprints 3 m
  shift_y(plan, 2, +0.6);
  const auto log = gs::testing::flight_log_of(plan, 10);
  for (const VerifyReport& r :
       {expect_lasting_recontamination([&](const auto& o) { return gs::verify::verify_plan(c.terrain, c.mission, plan, o); }),
        expect_lasting_recontamination([&](const auto& o) { return gs::verify::verify_flight_log(c.terrain, c.mission, log, o); })}) {
    expect_sane(r, c);
    EXPECT_FALSE(r.guarantee);
    EXPECT_GT(r.contaminated_cells, 1000u);
    ASSERT_TRUE(r.first_recontamination.has_value());
    const auto& f = *r.first_recontamination;
    EXPECT_EQ(f.kind, "gap") << f.cause;
    EXPECT_EQ(f.uavs, (std::vector<int>{1, 2})) << f.cause;
    EXPECT_EQ(f.cause, "gap between UAV 1 and UAV 2");
    EXPECT_LT(f.t, 2.0);  // from the first move on
    // The entry cell lies between the two lines of flight, near the start.
    EXPECT_GT(f.position.y(), 2.925);
    EXPECT_LT(f.position.y(), 6.375);
    EXPECT_LT(f.position.x(), 2.5);
    EXPECT_FALSE(r.all_clear_time.has_value());
    const std::string s = gs::verify::failure_summary(r);
    EXPECT_NE(s.find("guarantee violated: " + std::to_string(r.contaminated_cells) + " cells contaminated at the end"),
              std::string::npos) << s;
    EXPECT_NE(s.find("gap between UAV 1 and UAV 2"), std::string::npos) << s;
  }
}

TEST(VerifyPlan, UavRunningAheadOfTheLineIsCaught) {
  Corridor c;
  Plan plan = gs::testing::line_sweep_plan(c.sweep);
  // From step 40 (x = 12.5 m) on, UAV 2 is 10 steps (3 m) ahead of the others.
  auto& w = plan.uavs[2].waypoints;
  for (size_t k = 40; k < w.size(); ++k) w[k].x = std::min(29.5, 0.5 + (k + 10) * 0.3);
  VerifyReport r = gs::verify::verify_plan(c.terrain, c.mission, plan);
  expect_sane(r, c);
  EXPECT_FALSE(r.guarantee);
  ASSERT_TRUE(r.first_recontamination.has_value());
  const auto& f = *r.first_recontamination;
  EXPECT_GE(f.t, 39 * 0.3 / 0.5);
  EXPECT_NE(std::find(f.uavs.begin(), f.uavs.end(), 2), f.uavs.end()) << f.cause;
}

// The corridor's line of 4 UAVs sweeping at 0.5 m/s, but UAV 3 (next to the north wall) leaves for
// the far end at t = 20 s while the others still sweep.
std::vector<Trajectory> line_that_uav_3_leaves_early() {
  std::vector<Trajectory> trs;
  for (int j = 0; j < 4; ++j) {
    const double y = 0.15 + (j + 0.5) * 9.0 / 4;
    if (j == 3)
      trs.push_back({{0, 0.5, y}, {20, 10.5, y}, {30, 29.5, y}, {58, 29.5, y}});
    else
      trs.push_back({{0, 0.5, y}, {58, 29.5, y}});
  }
  return trs;
}

TEST(VerifyPlan, UavLeavingBeforeTheOthersArriveIsCaughtInAFlight) {
  // Trajectories: the line moves in sync at 0.5 m/s, but UAV 3 (next to the north wall) leaves for
  // the far end at t = 20 s while the others still sweep.
  Corridor c;
  std::vector<Trajectory> trs = line_that_uav_3_leaves_early();
  VerifyReport r = gs::verify::verify_trajectories(c.terrain, c.mission, trs);
  EXPECT_FALSE(r.guarantee);
  ASSERT_TRUE(r.first_recontamination.has_value());
  const auto& f = *r.first_recontamination;
  EXPECT_GT(f.t, 20.0);
  EXPECT_LT(f.t, 23.0);
  EXPECT_NE(std::find(f.uavs.begin(), f.uavs.end(), 3), f.uavs.end()) << f.cause;
  EXPECT_NE(std::find(f.left_by.begin(), f.left_by.end(), 3), f.left_by.end()) << f.cause;
  EXPECT_GT(f.position.y(), 5.775);  // between UAV 2's and UAV 3's lines of flight
  EXPECT_EQ(f.cause, "gap between UAV 2 and UAV 3");
}

// The first recontamination is harmless here: UAV 4 looks over the far, contaminated end of the
// corridor and moves on, and what it cleared there is contaminated again at once. What defeats the
// plan comes later, when UAV 3 leaves the line at t = 20 s; the report names that as the lasting
// recontamination, and the summary names both.
TEST(VerifyPlan, TheLastingRecontaminationIsTheOneThatStayed) {
  Corridor c;
  std::vector<Trajectory> trs = line_that_uav_3_leaves_early();
  trs.push_back({{0, 25.0, 4.5}, {4, 27.0, 4.5}, {58, 27.0, 4.5}});
  const VerifyReport r = expect_lasting_recontamination(
      [&](const gs::verify::VerifyOptions& o) { return gs::verify::verify_trajectories(c.terrain, c.mission, trs, o); });
  ASSERT_TRUE(r.first_recontamination.has_value());
  ASSERT_TRUE(r.lasting_recontamination.has_value());
  EXPECT_LT(r.first_recontamination->t, 4.0);
  EXPECT_GT(r.lasting_recontamination->t, 20.0);
  EXPECT_LT(r.lasting_recontamination->t, 23.0);
  EXPECT_EQ(r.lasting_recontamination->cause, "gap between UAV 2 and UAV 3");
  const std::string s = gs::verify::failure_summary(r);
  EXPECT_NE(s.find("; the contamination that stayed entered at t=2"), std::string::npos) << s;
}

TEST(VerifyPlan, TooShortSweepLeavesTheEndContaminated) {
  Corridor c;
  c.sweep.x_end = 20.0;
  VerifyReport r = gs::verify::verify_plan(c.terrain, c.mission, gs::testing::line_sweep_plan(c.sweep));
  expect_sane(r, c);
  EXPECT_FALSE(r.guarantee);
  EXPECT_FALSE(r.first_recontamination.has_value());  // never recontaminated: just never reached
  ASSERT_EQ(r.region_count, 1u);
  ASSERT_EQ(r.regions.size(), 1u);
  const auto& g = r.regions.front();
  EXPECT_EQ(g.cells, r.contaminated_cells);
  // Everything beyond x = 20 + 1.5 m is left: at least 8 m × 9 m.
  EXPECT_GE(r.contaminated_cells, size_t(8.0 / 0.15) * 60);
  EXPECT_GT(g.min.x(), 20.0);
  EXPECT_NEAR(g.max.x(), 30.0 - 0.075, 1e-9);
  EXPECT_NEAR(g.area, g.cells * 0.15 * 0.15, 1e-9);
  const std::string s = gs::verify::failure_summary(r);
  EXPECT_NE(s.find("never recontaminated"), std::string::npos) << s;
}

TEST(VerifyPlan, LineNarrowerThanTheCorridorFails) {
  Corridor c;
  c.sweep.y_high = 7.0;  // 4 UAVs spread over 6.85 m: the north 2 m are never watched
  VerifyReport r = gs::verify::verify_plan(c.terrain, c.mission, gs::testing::line_sweep_plan(c.sweep));
  EXPECT_FALSE(r.guarantee);
  ASSERT_TRUE(r.first_recontamination.has_value());
  EXPECT_EQ(r.first_recontamination->uavs.front(), 3) << r.first_recontamination->cause;
  EXPECT_EQ(r.first_recontamination->cause, "behind UAV 3");
}

TEST(VerifyPlan, EarlyArrivalsWaitForTheStep) {
  // UAV 0 is planned to arrive at every waypoint in half the time of the others; synchronised
  // replay makes it wait, so the line stays closed and the plan passes.
  Corridor c;
  Plan plan = gs::testing::line_sweep_plan(c.sweep);
  const auto reference = plan.uavs[1].planned_arrival;
  auto& a = plan.uavs[0].planned_arrival;
  for (size_t k = 1; k < a.size(); ++k) a[k] = reference[k - 1] + 0.5 * (reference[k] - reference[k - 1]);
  const auto trs = gs::verify::plan_trajectories(plan);
  ASSERT_EQ(trs.size(), 4u);
  // Step 1 runs from reference[0] = 0 to reference[1]; UAV 0 is there halfway and waits.
  const double t1 = reference[1];
  EXPECT_NEAR(gs::visibility::position_at(trs[0], 0.5 * t1).x(), 0.8, 1e-9);
  EXPECT_NEAR(gs::visibility::position_at(trs[0], 0.75 * t1).x(), 0.8, 1e-9);
  EXPECT_NEAR(gs::visibility::position_at(trs[1], 0.5 * t1).x(), 0.65, 1e-9);
  // Step 2 starts only at t1 for everybody.
  EXPECT_NEAR(gs::visibility::position_at(trs[0], t1 + 0.1).x(), 0.8 + 0.3 * (0.1 / (0.5 * (reference[2] - t1))), 1e-9);
  VerifyReport r = gs::verify::verify_plan(c.terrain, c.mission, plan);
  EXPECT_TRUE(r.guarantee) << gs::verify::failure_summary(r);
}

TEST(VerifyPlan, LaunchPositionsAreFlownFirst) {
  Corridor c;
  Plan plan = gs::testing::line_sweep_plan(c.sweep);
  for (auto& u : plan.uavs) {
    plan.launch.push_back(Point3{0.5, 0.5, 0.0});
    for (double& t : u.planned_arrival) t += 20.0;
  }
  const auto trs = gs::verify::plan_trajectories(plan);
  EXPECT_NEAR(gs::visibility::position_at(trs[3], 0).y(), 0.5, 1e-12);
  EXPECT_NEAR(gs::visibility::position_at(trs[3], 20).y(), plan.uavs[3].waypoints[0].y, 1e-12);
  VerifyReport r = gs::verify::verify_plan(c.terrain, c.mission, plan);
  EXPECT_NEAR(r.end_time, 20.0 + 58.0, 1e-9);
  EXPECT_TRUE(r.guarantee) << gs::verify::failure_summary(r);  // the line forms at x = 0.5 first
}

TEST(VerifyPlan, RejectsPlansThatMoveInNoTime) {
  Corridor c;
  Plan plan = gs::testing::line_sweep_plan(c.sweep);
  plan.uavs[2].planned_arrival[5] = plan.uavs[2].planned_arrival[4];
  for (auto& u : plan.uavs) u.planned_arrival[5] = u.planned_arrival[4];
  EXPECT_THROW(gs::verify::plan_trajectories(plan), gs::Error);
  Plan empty;
  EXPECT_THROW(gs::verify::plan_trajectories(empty), gs::Error);
}

TEST(VerifyPlan, FlightLogNeedsEveryUav) {
  Corridor c;
  auto log = gs::testing::flight_log_of(gs::testing::line_sweep_plan(c.sweep), 2.0);
  log.erase(std::remove_if(log.begin(), log.end(), [](const gs::FlightSample& s) { return s.uav == 1; }), log.end());
  EXPECT_THROW(gs::verify::verify_flight_log(c.terrain, c.mission, log), gs::Error);
}

TEST(VerifyPlan, ClearedFractionIsSubsampledConservatively) {
  Corridor c;
  Plan plan = gs::testing::line_sweep_plan(c.sweep);
  shift_y(plan, 1, -0.6);
  shift_y(plan, 2, +0.6);
  gs::verify::VerifyOptions o;
  o.max_fraction_points = 20;
  std::vector<std::pair<double, double>> all;
  o.on_sample = [&](const gs::visibility::ContaminationReplay& e) {
    all.push_back({e.time(), 1.0 - double(e.contaminated_cells()) / e.free_cells()});
  };
  VerifyReport r = gs::verify::verify_plan(c.terrain, c.mission, plan, o);
  ASSERT_EQ(all.size(), r.samples);
  ASSERT_GT(r.samples, 20u);
  EXPECT_EQ(r.cleared_fraction.size(), 20u);
  // Each point is an actual sample, and no sample between two points is less cleared than both.
  double lowest = 1.0;
  for (const auto& p : all) lowest = std::min(lowest, p.second);
  double lowest_point = 1.0;
  for (const auto& p : r.cleared_fraction) {
    lowest_point = std::min(lowest_point, p.cleared);
    EXPECT_NE(std::find(all.begin(), all.end(), std::make_pair(p.t, p.cleared)), all.end());
  }
  EXPECT_DOUBLE_EQ(lowest_point, lowest);
}

}  // namespace
