// check_polygon: what gs-sweep accepts (weakly simple polygons, bridges included) and refuses.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "sweep/sweep.h"
#include "testing/sweep_maps.h"
#include "testing/sweep_polygons.h"

namespace gs::sweep {
namespace {

BridgedPolygon ring(std::initializer_list<std::pair<double, double>> points) {
  std::vector<Point2> v;
  for (auto [x, y] : points) v.emplace_back(x, y);
  return testing::from_points(v);
}

std::string refusal(const BridgedPolygon& p) {
  try {
    check_polygon(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CheckPolygon, AcceptsEveryFamilyMirroredAndRelabelled) {
  for (const char* family : {"random", "star", "orthogonal", "spiral", "comb"})
    for (int n : {4, 8, 12, 24, 40})
      for (std::uint32_t seed = 1; seed <= 3; ++seed) {
        BridgedPolygon p = testing::polygon_family(family, n, seed);
        SCOPED_TRACE(std::string(family) + " n=" + std::to_string(n) + " seed=" + std::to_string(seed));
        EXPECT_EQ(refusal(p), "");
        EXPECT_EQ(refusal(testing::mirror(p)), "");
        EXPECT_EQ(refusal(testing::relabel(p, 3)), "");
      }
  EXPECT_EQ(refusal(testing::square_with_bridged_hole(10, 4)), "");
  EXPECT_EQ(refusal(testing::mirror(testing::square_with_bridged_hole(10, 4))), "");
}

TEST(CheckPolygon, AcceptsTheBundledMapsBridgedPolygons) {
  for (const char* name : {"corridor", "town", "freiburg"}) {
    auto map = testing::sweep_map(name);
    if (!map) continue;  // Freiburg's data not beside the checkout
    SCOPED_TRACE(name);
    EXPECT_EQ(refusal(map->polygon), "");
  }
}

TEST(CheckPolygon, RefusesWhatIsNotWeaklySimple) {
  EXPECT_EQ(refusal(ring({{0, 0}, {10, 0}})), "bridged polygon: 2 vertices (at least 3 needed)");
  EXPECT_EQ(refusal(ring({{0, 0}, {10, 0}, {10, 0}, {10, 10}})),
            "bridged polygon: vertices 1 and 2 coincide (edge 1 has zero length)");
  EXPECT_EQ(refusal(ring({{0, 0}, {10, 0}, {20, 0}})), "bridged polygon: zero area");
  EXPECT_EQ(refusal(ring({{0, 0}, {10, 0}, {0, 6}, {4, 10}})),
            "bridged polygon: edges 1 and 3 intersect (the polygon must be weakly simple)");
  EXPECT_EQ(refusal(ring({{0, 0}, {10, 0}, {10, 10}, {5, 0}, {0, 10}})),
            "bridged polygon: edges 0 and 3 intersect (the polygon must be weakly simple)");
  EXPECT_EQ(refusal(ring({{0, 0}, {10, 0}, {10, 10}, {10, 0}, {0, 10}})),
            "bridged polygon: edges 1 and 2 lie on each other but are not both bridge edges (the polygon "
            "must be weakly simple)");
  EXPECT_EQ(refusal(ring({{2, 5}, {5, 5}, {10, 5}, {10, 10}, {5, 10}, {5, 5}, {5, 2}, {2, 2}})),
            "bridged polygon: it crosses itself at (5, 5), vertices 1 and 5 (the polygon must be weakly simple)");
  EXPECT_EQ(refusal(ring({{0, 0}, {4, 0}, {5, 5}, {6, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 5}, {4, 10}, {0, 10}})),
            "bridged polygon: its interior is pinched to a point at (5, 5), vertices 2 and 7 (lobes meeting at "
            "a corner cannot be swept; only bridges may join there)");
  BridgedPolygon unmarked = testing::square_with_bridged_hole(10, 4);
  unmarked.artificial.assign(unmarked.size(), false);
  EXPECT_NE(refusal(unmarked).find("lie on each other but are not both bridge edges"), std::string::npos);
}

TEST(CheckPolygon, PlanSweepChecksItsInput) {
  SweepOptions options;
  EXPECT_THROW(plan_sweep(ring({{0, 0}, {10, 0}, {0, 6}, {4, 10}}), options), Error);
}

}  // namespace
}  // namespace gs::sweep
