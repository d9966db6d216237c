// Choice sets against the exact subset solver, both re-evaluated by the independent evaluator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sweep/choice_set.h"
#include "sweep/evaluate.h"
#include "sweep/exact.h"
#include "sweep_test_util.h"
#include "testing/sweep_polygons.h"

namespace gs::sweep {
namespace {

struct Family {
  const char* name;
  int n_min, n_max, n_step, seeds;
};

TEST(ChoiceSetVsExact, RandomFamilies) {
  const Family families[] = {{"random", 4, 14, 1, 8},    {"star", 4, 14, 1, 6}, {"orthogonal", 4, 14, 2, 10},
                             {"spiral", 4, 14, 2, 8},    {"comb", 4, 12, 4, 15}};
  int instances = 0, losses = 0;
  double worst = 0;
  for (const auto& f : families) {
    for (int n = f.n_min; n <= f.n_max; n += f.n_step) {
      for (int seed = 1; seed <= f.seeds; ++seed) {
        int made = 0;
        BridgedPolygon poly = testing::polygon_family(f.name, n, 1000 * n + seed, &made);
        test::Model m(poly);
        OrderResult ex = solve_exact(*m.costs, 20);
        ChoiceSetResult cs = solve_choice_sets(*m.costs);
        Evaluation ee = evaluate(*m.costs, {}, ex.root, ex.order);
        Evaluation ce = evaluate(*m.costs, {}, cs.best.root, cs.best.order);
        // Each optimiser's claimed value is what its order really costs.
        ASSERT_NEAR(ee.cost_2d, ex.cost, 1e-9) << f.name << " n=" << made << " seed=" << seed;
        ASSERT_NEAR(ce.cost_2d, cs.best.cost, 1e-9) << f.name << " n=" << made << " seed=" << seed;
        // Nothing beats the exact optimum.
        EXPECT_GE(ce.cost_2d, ee.cost_2d - 1e-9);
        double gap = ce.cost_2d - ee.cost_2d;
        worst = std::max(worst, gap);
        if (gap > 1e-9) {
          ++losses;
          std::printf("choice-set loses: %s n=%d seed=%d: %.12f vs exact %.12f\n", f.name, made, seed,
                      ce.cost_2d, ee.cost_2d);
        }
        ++instances;
      }
    }
  }
  std::printf("instances: %d, choice-set above exact: %d, worst gap %.3g\n", instances, losses, worst);
  EXPECT_GE(instances, 300);
  EXPECT_EQ(losses, 0);
}

}  // namespace
}  // namespace gs::sweep
