// DESIGN §4 pitfalls as properties, hand-checked polygons, bridges and input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "sweep/choice_set.h"
#include "sweep/evaluate.h"
#include "sweep/exact.h"
#include "sweep/sweep.h"
#include "sweep_test_util.h"
#include "testing/sweep_polygons.h"

namespace gs::sweep {
namespace {

double best_cost(const BridgedPolygon& p, const std::string& method = "choice-set", double range = 1.0) {
  SweepOptions o;
  o.method = method;
  o.sensor_range = range;
  o.motion = false;
  return plan_sweep(p, o).cost_2d;
}

TEST(Properties, CyclicRelabellingKeepsCost) {
  for (const char* f : {"random", "orthogonal", "comb", "spiral", "star"}) {
    for (int seed = 1; seed <= 3; ++seed) {
      BridgedPolygon p = testing::polygon_family(f, 9, 900 + seed);
      const double base = best_cost(p);
      for (int shift = 1; shift < static_cast<int>(p.size()); ++shift) {
        BridgedPolygon q = testing::relabel(p, shift);
        EXPECT_NEAR(best_cost(q), base, 1e-9) << f << " seed " << seed << " shift " << shift;
        EXPECT_NEAR(best_cost(q, "exact"), base, 1e-9) << f << " seed " << seed << " shift " << shift;
      }
    }
  }
}

TEST(Properties, MirroringAndTranslationKeepCost) {
  for (const char* f : {"random", "orthogonal", "comb", "spiral", "star"}) {
    for (int seed = 1; seed <= 4; ++seed) {
      BridgedPolygon p = testing::polygon_family(f, 11, 500 + seed);
      const double base = best_cost(p);
      // Mirroring reverses the orientation; world-sized coordinates exercise the local frame.
      EXPECT_NEAR(best_cost(testing::mirror(p)), base, 1e-9) << f << " seed " << seed;
      EXPECT_NEAR(best_cost(testing::translate(p, 612345.0, 5321987.0)), base, 1e-7) << f << " seed " << seed;
    }
  }
}

TEST(Properties, JitteringRectilinearPolygonsIsContinuous) {
  const double jitter = 1e-6;
  for (const char* f : {"orthogonal", "comb"}) {
    for (int seed = 1; seed <= 6; ++seed) {
      BridgedPolygon p = testing::polygon_family(f, 12, 300 + seed);
      const double base = best_cost(p);
      for (int j = 1; j <= 3; ++j) {
        BridgedPolygon q = testing::jitter(p, jitter, 17 * seed + j);
        // Each vertex moves by at most √2·jitter; every line has at most n legs, and a step's
        // cost sums at most n lines: a generous but still "matching" bound.
        const double bound = 2 * std::sqrt(2.0) * jitter * p.size() * p.size();
        EXPECT_NEAR(best_cost(q), base, bound) << f << " seed " << seed << " jitter " << j;
        EXPECT_NEAR(best_cost(q, "exact"), best_cost(q), 1e-9) << f << " seed " << seed;
      }
    }
  }
}

TEST(Properties, CostsStayRealUntilTheTeamIsCounted) {
  // A 10 m wide corridor with s_range = 0.5 m costs exactly 10 UAVs; so does its rotation by an
  // angle whose trigonometry leaves 10.000000000000002-like rounding in the line lengths.
  const double th = 0.3;
  std::vector<Point2> ring;
  for (auto [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {40, 0}, {40, 10}, {0, 10}})
    ring.emplace_back(x * std::cos(th) - y * std::sin(th), x * std::sin(th) + y * std::cos(th));
  SweepOptions o;
  o.sensor_range = 0.5;
  o.motion = false;
  SweepPlan plan = plan_sweep(testing::from_points(ring), o);
  EXPECT_NEAR(plan.cost_2d, 10.0, 1e-9);
  EXPECT_EQ(plan.team_estimate_2d, 10);
  // Three 1 m lines at s_range 0.75 are 2 UAVs in total, not 3 × ceil(0.667) = 3.
  BridgedPolygon comb = testing::from_points({{0, 0}, {5, 0}, {5, 6}, {4, 6}, {4, 1}, {3, 1}, {3, 6}, {2, 6},
                                              {2, 1}, {1, 1}, {1, 6}, {0, 6}});
  o.sensor_range = 0.75;
  plan = plan_sweep(comb, o);
  EXPECT_LE(plan.team_estimate_2d, static_cast<int>(std::ceil(plan.cost_2d - 1e-9)));
  EXPECT_LT(plan.cost_2d, 3.0);
}

TEST(HandChecked, ConvexPolygonsCostTheirWidth) {
  // Rectangle: sweep across the short side.
  EXPECT_NEAR(best_cost(testing::from_points({{0, 0}, {10, 0}, {10, 4}, {0, 4}}), "exact", 2.0), 4.0 / 4.0, 1e-9);
  EXPECT_NEAR(best_cost(testing::from_points({{0, 0}, {10, 0}, {10, 4}, {0, 4}}), "choice-set", 2.0), 1.0, 1e-9);
  // 3-4-5 triangle: width = the altitude onto the hypotenuse, 12/5.
  EXPECT_NEAR(best_cost(testing::from_points({{0, 0}, {4, 0}, {0, 3}})), 2.4 / 2, 1e-9);
  // Regular hexagon of circumradius 1: width √3 (between opposite edges).
  EXPECT_NEAR(best_cost(testing::regular_polygon(6, 1.0)), std::sqrt(3.0) / 2, 1e-9);
}

TEST(HandChecked, LShapePaysTheDiagonalAtTheCorner) {
  // Corridors of width 1: the line must pivot about the reflex corner through the outer corner.
  BridgedPolygon l = testing::from_points({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}});
  EXPECT_NEAR(best_cost(l, "exact"), std::sqrt(2.0) / 2, 1e-9);
  EXPECT_NEAR(best_cost(l), std::sqrt(2.0) / 2, 1e-9);
}

TEST(HandChecked, CombIsSweptToothByTooth) {
  // Two teeth of width 1 on a base of height 1: down one tooth, along the base, up the other,
  // pivoting at each inner corner (√2), never spanning the 3 m base.
  BridgedPolygon comb = testing::from_points({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  EXPECT_NEAR(best_cost(comb, "exact"), std::sqrt(2.0) / 2, 1e-9);
  EXPECT_NEAR(best_cost(comb), std::sqrt(2.0) / 2, 1e-9);
}

TEST(Bridges, AdaptedCostAddsHalfReachedBridges) {
  BridgedPolygon p = testing::square_with_bridged_hole(10, 4);
  for (const char* method : {"choice-set", "exact"}) {
    SweepOptions o;
    o.method = method;
    o.sensor_range = 1.0;
    o.motion = false;
    SweepPlan plan = plan_sweep(p, o);
    EXPECT_GE(plan.cost_adapted, plan.cost_2d - 1e-12);
    // The bridge (3 m, 1.5 UAVs) is half reached at some step: one side is reached before the other.
    bool saw_guard = false;
    for (const auto& e : plan.events) {
      EXPECT_GE(e.adapted_step_cost, e.step_cost - 1e-12);
      if (e.adapted_step_cost - e.step_cost > 1.5 - 1e-9) saw_guard = true;
    }
    EXPECT_TRUE(saw_guard) << method;
    EXPECT_EQ(plan.team_estimate_adapted, static_cast<int>(std::ceil(plan.cost_adapted - 1e-9)));
  }
}

TEST(Given, ReevaluatesAnyOrderAndRejectsBadOnes) {
  BridgedPolygon l = testing::from_points({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}});
  SweepOptions o;
  o.method = "given";
  o.sensor_range = 1.0;
  o.given_root = 1;
  o.given_order = {0, 2, 3, 5, 4};
  SweepPlan plan = plan_sweep(l, o);
  EXPECT_NEAR(plan.cost_2d, std::sqrt(2.0) / 2, 1e-9);  // the order derived by hand
  ASSERT_EQ(plan.events.size(), 5u);
  EXPECT_NEAR(plan.events[1].step_cost, 0.5, 1e-9);  // split onto e2 at corner (4,1): line 1 m
  o.given_order = {0, 2, 3, 5};
  EXPECT_THROW(plan_sweep(l, o), Error);
  o.given_order = {0, 2, 3, 5, 5};
  EXPECT_THROW(plan_sweep(l, o), Error);
  o.given_order = {0, 2, 3, 5, 1};
  EXPECT_THROW(plan_sweep(l, o), Error);
}

TEST(Errors, ClearMessages) {
  SweepOptions o;
  BridgedPolygon two;
  two.vertices = {{0, 0}, {1, 0}};
  EXPECT_THROW(plan_sweep(two, o), Error);
  o.method = "exact";
  try {
    plan_sweep(testing::regular_polygon(57, 10), o);
    FAIL() << "exact accepted 57 edges";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "exact method handles at most 20 edges, polygon has 57; use --method choice-set");
  }
  o.method = "fastest";
  EXPECT_THROW(plan_sweep(testing::regular_polygon(5, 1), o), Error);
}

}  // namespace
}  // namespace gs::sweep
