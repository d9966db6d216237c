// gs-simplify on the Freiburg polygon, computed here with gs-polygonize's library.
#include <gtest/gtest.h>

#include <cstdio>

#include "simplify/simplify.h"
#include "testing/raster_checks.h"
#include "testing/raster_freiburg.h"
#include "core/terrain.h"
#include "polygonize/polygonize.h"
#include "testing/paths.h"

namespace gs::simplify {
namespace {

TEST(Freiburg, SimplifyAndBridge) {
  if (testing::freiburg_dir().empty()) GTEST_SKIP() << "../shared/maps/freiburg not present";
  const LoadedMap map = load_map(testing::source_dir() / "maps" / "freiburg" / "map.json");
  const Mission m = testing::freiburg_mission();
  const auto polygon = std::optional(polygonize::polygonize(map.terrain.reachable, map.terrain.geo,
                                                                      alpha_in_cells(m, map.terrain.geo.resolution)));
  SimplifyStats st;
  const auto out = simplify(*polygon, m.epsilon, m.min_hole_area, &st);
  std::printf("Freiburg simplified: outer %zu vertices, %zu holes with %zu vertices (%zu in all), "
              "%zu holes dropped, %zu refinements, bridged %zu vertices (reference: 37 + 25 "
              "holes/112 = 149, bridged 207)\n",
              st.outer_vertices_after, st.holes_after, st.hole_vertices_after, st.vertices_after,
              st.dropped_holes, st.refinements, st.bridged_vertices);
  EXPECT_GE(st.outer_vertices_after, 25u);
  EXPECT_LE(st.outer_vertices_after, 60u);
  // The reference keeps 25 holes; this polygon of E keeps the 42 holes of at least 76 cells²
  // that the alpha shape leaves open (docs/polygons.md explains the difference).
  EXPECT_GE(st.holes_after, 20u);
  EXPECT_LE(st.holes_after, 50u);
  EXPECT_GE(st.hole_vertices_after, 80u);
  EXPECT_LE(st.hole_vertices_after, 250u);
  // Each bridge adds two vertices, three when it lands inside an edge.
  EXPECT_GE(st.bridged_vertices, st.vertices_after + 2 * st.holes_after);
  EXPECT_LE(st.bridged_vertices, st.vertices_after + 3 * st.holes_after);
  EXPECT_EQ(out.bridges.size(), st.holes_after);
  EXPECT_EQ(testing::weakly_simple_problem(out.bridged), "");
  double area = testing::ring_area(out.simplified.outer);
  for (const Ring& h : out.simplified.holes) area += testing::ring_area(h);
  EXPECT_NEAR(testing::bridged_area(out.bridged), area, 1e-6 * area);
  for (const Point2& v : polygon->outer)
    EXPECT_LE(testing::point_ring_distance(v, out.simplified.outer), m.epsilon + 1e-9);
}

}  // namespace
}  // namespace gs::simplify
