// gs-polygonize on the real Freiburg map with the authors' parameters.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/terrain.h"
#include "polygonize/polygonize.h"
#include "testing/paths.h"
#include "testing/raster_checks.h"
#include "testing/raster_freiburg.h"

namespace gs::polygonize {
namespace {

TEST(Freiburg, ClassifyReachPolygonize) {
  const auto dir = testing::freiburg_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/maps/freiburg not present";
  const auto map = testing::read_freiburg(dir);
  ASSERT_EQ(map.height.cols, 610);
  ASSERT_EQ(map.height.rows, 1031);
  const MapSpec spec = testing::freiburg_spec();
  const Mission mission = testing::freiburg_mission();
  const auto terrain = classify(map.height, &map.mask, spec);
  const auto e = reachable_free_space(terrain, spec.start);
  EXPECT_EQ(terrain.at(0, 0), Terrain::wall);
  EXPECT_EQ(terrain.at(1, 500), Terrain::wall);
  EXPECT_EQ(e.at(10, 10), 1);

  PolygonizeStats st;
  const auto p = polygonize(e, map.geo, alpha_in_cells(mission, map.geo.resolution), &st);
  std::printf("Freiburg: |E| = %zu cells, polygon %zu vertices (outer %zu), %zu holes, area %.1f "
              "cells, E outside %zu, other inside %zu, pinches %zu\n",
              st.free_cells, st.vertices, p.outer.size(), st.holes, st.area_cells,
              st.e_cells_outside, st.other_cells_inside, st.pinches_split);
  // The free space is most of the campus; the polygon follows it within one per cent.
  EXPECT_GT(st.free_cells, 300000u);
  EXPECT_NEAR(st.area_cells, static_cast<double>(st.free_cells), 0.01 * st.free_cells);
  EXPECT_EQ(st.e_cells_outside, 0u);
  EXPECT_LT(st.other_cells_inside, st.free_cells / 1000);
  // 26 polygons in the reference after dropping small holes; before dropping there are more.
  EXPECT_GE(p.holes.size(), 25u);
  EXPECT_LE(p.holes.size(), 80u);
  EXPECT_GT(testing::ring_area(p.outer), 0);
  EXPECT_EQ(testing::ring_problem(p.outer), "");
  for (const Ring& h : p.holes) {
    EXPECT_LT(testing::ring_area(h), 0);
    EXPECT_EQ(testing::ring_problem(h), "");
  }
}

}  // namespace
}  // namespace gs::polygonize
