// The alpha-shape polygon of E on synthetic rasters.
#include <gtest/gtest.h>

#include <cmath>

#include "core/terrain.h"
#include "polygonize/polygonize.h"
#include "testing/raster_checks.h"
#include "testing/raster_synthetic.h"

namespace gs::polygonize {
namespace {

using testing::ring_area;

GeoTransform geo(double res = 0.5) {
  GeoTransform g;
  g.origin_x = 1000;
  g.origin_y = 2000;
  g.resolution = res;
  return g;
}

void expect_valid(const PolygonWithHoles& p) {
  EXPECT_GT(ring_area(p.outer), 0) << "outer must be counter-clockwise";
  EXPECT_EQ(testing::ring_problem(p.outer), "");
  for (size_t h = 0; h < p.holes.size(); ++h) {
    EXPECT_LT(ring_area(p.holes[h]), 0) << "hole " << h << " must be clockwise";
    EXPECT_EQ(testing::ring_problem(p.holes[h]), "") << "hole " << h;
    EXPECT_EQ(testing::rings_problem(p.outer, p.holes[h]), "") << "hole " << h;
    for (size_t g = h + 1; g < p.holes.size(); ++g)
      EXPECT_EQ(testing::rings_problem(p.holes[g], p.holes[h]), "") << h << " " << g;
  }
}

TEST(Polygonize, RectangleIsItsCellCentres) {
  Grid<uint8_t> e(30, 20, 0);
  for (int r = 5; r < 15; ++r)
    for (int c = 3; c < 23; ++c) e.at(c, r) = 1;
  const GeoTransform g = geo(0.5);
  PolygonizeStats st;
  const auto p = polygonize(e, g, 10, &st);
  expect_valid(p);
  EXPECT_TRUE(p.holes.empty());
  // Centres span 19 × 9 cells.
  EXPECT_NEAR(ring_area(p.outer), 19 * 9 * 0.25, 1e-9);
  EXPECT_NEAR(st.area_cells, 19 * 9, 1e-9);
  EXPECT_EQ(st.free_cells, 200u);
  EXPECT_EQ(st.e_cells_outside, 0u);
  EXPECT_EQ(st.other_cells_inside, 0u);
  // Vertices are cell centres through the one cell ↔ world mapping.
  for (const Point2& v : p.outer) {
    const Cell c = g.cell_of(v);
    EXPECT_EQ(g.cell_centre(c), v);
    EXPECT_EQ(e[c], 1);
  }
}

TEST(Polygonize, LargeObstacleBecomesHoleSmallOneIsFilled) {
  Grid<uint8_t> e(60, 60, 0);
  for (int r = 2; r < 58; ++r)
    for (int c = 2; c < 58; ++c) e.at(c, r) = 1;
  for (int r = 20; r < 35; ++r)
    for (int c = 15; c < 30; ++c) e.at(c, r) = 0;  // 15 × 15: a hole for α = 10
  e.at(45, 45) = 0;                                 // one cell: filled over
  PolygonizeStats st;
  const auto p = polygonize(e, geo(1), 10, &st);
  expect_valid(p);
  ASSERT_EQ(p.holes.size(), 1u);
  // Hole through the centres of the free cells around the obstacle, 16 × 16, less a right
  // triangle with legs of 3 cells at each corner (Delaunay triangles of circumradius < √α).
  EXPECT_NEAR(-ring_area(p.holes[0]), 16 * 16 - 4 * 4.5, 1e-9);
  EXPECT_EQ(st.other_cells_inside, 1u + 4 * 2);  // the single cell, two per corner
  EXPECT_EQ(st.e_cells_outside, 0u);
}

TEST(Polygonize, NonFreePointSetGivesTheSameTopology) {
  Grid<uint8_t> e(60, 60, 0);
  for (int r = 2; r < 58; ++r)
    for (int c = 2; c < 58; ++c) e.at(c, r) = 1;
  for (int r = 20; r < 35; ++r)
    for (int c = 15; c < 30; ++c) e.at(c, r) = 0;
  PolygonizeOptions o;
  o.points = PointSet::non_free_cells;
  PolygonizeStats st;
  const auto p = polygonize(e, geo(1), 10, o, &st);
  expect_valid(p);
  ASSERT_EQ(p.holes.size(), 1u);
  // Through the obstacle cells next to E: outer 57 × 57 less the corner triangles, hole 14 × 14
  // (its corners are convex for the obstacle points).
  EXPECT_NEAR(ring_area(p.outer), 57 * 57 - 4 * 4.5, 1e-9);
  EXPECT_NEAR(-ring_area(p.holes[0]), 14 * 14, 1e-9);
  EXPECT_EQ(st.e_cells_outside, 4u * 2);
  EXPECT_EQ(st.other_cells_inside, 0u);
}

TEST(Polygonize, PinchesAreSplitIntoRingsThatDoNotTouch) {
  // Cluttered blobs make the alpha shape touch itself at single vertices for various α.
  size_t pinches = 0;
  for (uint32_t seed = 1; seed <= 12; ++seed)
    for (double alpha : {0.6, 5.0, 10.0, 20.0})
      for (PointSet ps : {PointSet::free_cells, PointSet::non_free_cells}) {
        const auto e = reachable_free_space(testing::random_blob_terrain(seed, 120, 90, 25), std::nullopt);
        PolygonizeOptions o;
        o.points = ps;
        PolygonizeStats st;
        const auto p = polygonize(e, geo(1), alpha, o, &st);
        SCOPED_TRACE("seed " + std::to_string(seed) + " alpha " + std::to_string(alpha));
        expect_valid(p);
        pinches += st.pinches_split;
      }
  EXPECT_GT(pinches, 0u);
}

TEST(Polygonize, Errors) {
  Grid<uint8_t> empty(10, 10, 0);
  EXPECT_THROW(polygonize(empty, geo(), 10), Error);
  Grid<uint8_t> line(10, 10, 0);
  for (int c = 0; c < 10; ++c) line.at(c, 4) = 1;
  EXPECT_THROW(polygonize(line, geo(), 10), Error);  // collinear: no triangle
  Grid<uint8_t> ok(10, 10, 1);
  EXPECT_THROW(polygonize(ok, geo(), 0.1), Error);
}

class RandomBlobs : public ::testing::TestWithParam<uint32_t> {};

TEST_P(RandomBlobs, RingsAreValidAndMatchE) {
  const auto terrain = testing::random_blob_terrain(GetParam(), 120, 90, 10);
  const auto e = reachable_free_space(terrain, std::nullopt);
  for (PointSet ps : {PointSet::free_cells, PointSet::non_free_cells}) {
    PolygonizeOptions o;
    o.points = ps;
    PolygonizeStats st;
    const GeoTransform g = geo(0.25);
    const auto p = polygonize(e, g, 10, o, &st);
    expect_valid(p);
    double area = ring_area(p.outer);
    for (const Ring& h : p.holes) area += ring_area(h);
    EXPECT_NEAR(area / (g.resolution * g.resolution), st.area_cells, 1e-6);
    // Area within a few per cent of |E| (the ring runs through cell centres: half a cell off).
    EXPECT_NEAR(st.area_cells, static_cast<double>(st.free_cells), 0.08 * st.free_cells);
    // Cells misclassified by the polygon: a small fraction of E.
    EXPECT_LT(st.e_cells_outside + st.other_cells_inside, st.free_cells / 10 + 1);
    if (ps == PointSet::free_cells) {
      EXPECT_EQ(st.e_cells_outside, st.pinches_split > 0 ? st.e_cells_outside : 0u);
      EXPECT_LT(st.area_cells, static_cast<double>(st.free_cells) + st.other_cells_inside + 1);
    }
  }
}

TEST_P(RandomBlobs, ThinnedInteriorGivesTheSamePolygon) {
  const auto e = reachable_free_space(testing::random_blob_terrain(GetParam() + 100, 160, 120, 12), std::nullopt);
  for (double alpha : {2.0, 10.0, 30.0})
    for (PointSet ps : {PointSet::free_cells, PointSet::non_free_cells}) {
      PolygonizeOptions thin, dense;
      thin.points = dense.points = ps;
      dense.thin_interior = false;
      PolygonizeStats st_thin, st_dense;
      const auto a = polygonize(e, geo(1), alpha, thin, &st_thin);
      const auto b = polygonize(e, geo(1), alpha, dense, &st_dense);
      EXPECT_LE(st_thin.input_points, st_dense.input_points);
      if (alpha == 10.0) {
        EXPECT_LT(st_thin.input_points, st_dense.input_points);
      }
      EXPECT_EQ(a.outer, b.outer) << "alpha " << alpha;
      EXPECT_EQ(a.holes, b.holes) << "alpha " << alpha;
    }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomBlobs, ::testing::Values(1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u));

}  // namespace
}  // namespace gs::polygonize
