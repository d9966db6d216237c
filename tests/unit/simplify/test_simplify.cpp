// Topology-preserving RDP and bridging on hand-made and seeded random polygons.
#include <gtest/gtest.h>

#include <cmath>

#include "simplify/simplify.h"
#include "testing/raster_checks.h"
#include "testing/raster_synthetic.h"

namespace gs::simplify {
namespace {

using testing::ring_area;

double polygon_area(const PolygonWithHoles& p) {
  double a = ring_area(p.outer);
  for (const Ring& h : p.holes) a += ring_area(h);
  return a;
}

// Every check of the brief on one input and its result.
void check(const PolygonWithHoles& in, const SimplePolygon& out, double eps, double min_hole) {
  const PolygonWithHoles& s = out.simplified;
  EXPECT_GT(ring_area(s.outer), 0);
  EXPECT_EQ(testing::ring_problem(s.outer), "");
  for (size_t h = 0; h < s.holes.size(); ++h) {
    EXPECT_LT(ring_area(s.holes[h]), 0);
    EXPECT_EQ(testing::ring_problem(s.holes[h]), "") << "hole " << h;
    EXPECT_EQ(testing::rings_problem(s.outer, s.holes[h]), "") << "hole " << h;
    for (size_t g = h + 1; g < s.holes.size(); ++g)
      EXPECT_EQ(testing::rings_problem(s.holes[g], s.holes[h]), "") << h << " " << g;
  }
  EXPECT_NO_THROW(validate(s));
  // Every original vertex within ε of the simplified version of its ring.
  for (const Point2& v : in.outer) EXPECT_LE(testing::point_ring_distance(v, s.outer), eps + 1e-9);
  size_t kept = 0;
  for (const Ring& h : in.holes) {
    if (std::abs(ring_area(h)) < min_hole) continue;
    ++kept;
    // The simplified hole is the one whose vertices are a subset of h.
    const Ring* match = nullptr;
    for (const Ring& t : s.holes)
      if (std::find(h.begin(), h.end(), t[0]) != h.end()) match = &t;
    ASSERT_NE(match, nullptr);
    for (const Point2& v : h) EXPECT_LE(testing::point_ring_distance(v, *match), eps + 1e-9);
  }
  EXPECT_EQ(s.holes.size(), kept);
  // Bridged polygon: weakly simple, area = outer − kept holes, one bridge per hole.
  ASSERT_EQ(out.bridges.size(), s.holes.size());
  for (size_t k = 0; k < out.bridges.size(); ++k) EXPECT_EQ(out.bridges[k].hole, static_cast<int>(k));
  EXPECT_EQ(testing::weakly_simple_problem(out.bridged), "");
  EXPECT_NEAR(testing::bridged_area(out.bridged), polygon_area(s), 1e-6 * std::abs(polygon_area(s)));
  size_t artificial = 0;
  for (bool a : out.bridged.artificial) artificial += a;
  EXPECT_EQ(artificial, 2 * out.bridges.size());
  EXPECT_GE(out.bridged.size(), s.outer.size() + 2 * s.holes.size());
  size_t total = s.outer.size();
  for (const Ring& h : s.holes) total += h.size();
  EXPECT_LE(out.bridged.size(), total + 4 * s.holes.size());
}

TEST(Simplify, NoisyRingLosesVerticesWithinEpsilon) {
  const PolygonWithHoles p = testing::random_polygon(11, 100, 600, 0);
  SimplifyStats st;
  // Radial noise is ±5 % of the radius: ε = 12 removes it.
  const auto out = simplify(p, 12.0, 0, &st);
  check(p, out, 12.0, 0);
  EXPECT_LT(out.simplified.outer.size(), 100u);
  EXPECT_EQ(st.vertices_before, 600u);
  EXPECT_EQ(st.outer_vertices_after, out.simplified.outer.size());
  EXPECT_EQ(st.bridged_vertices, out.bridged.size());
}

TEST(Simplify, ZeroEpsilonKeepsNonCollinearVertices) {
  const PolygonWithHoles p = testing::random_polygon(3, 50, 200, 3);
  const auto out = simplify(p, 0, 0);
  EXPECT_EQ(out.simplified.outer, p.outer);
  check(p, out, 0, 0);
}

// Outer square whose top bulges up by 3 at x = 50; a hole sits in the bulge above y = 100.
// Plain RDP with ε = 5 straightens the top and leaves the hole outside.
TEST(Simplify, HoleInBulgeKeepsTheBulge) {
  PolygonWithHoles p;
  p.outer = {{0, 0}, {100, 0}, {100, 100}, {50, 103}, {0, 100}};
  p.holes = {Ring{{49, 101}, {49, 101.5}, {51, 101.5}, {51, 101}}};  // clockwise
  SimplifyStats st;
  const auto out = simplify(p, 5, 0, &st);
  check(p, out, 5, 0);
  EXPECT_EQ(out.simplified.outer.size(), 5u);
  EXPECT_GE(st.refinements, 1u);
}

TEST(Simplify, CrossingIsResimplified) {
  // Zig-zag top edge within ε; a hole straddles the straight line RDP would draw.
  PolygonWithHoles p;
  p.outer = {{0, 0}, {100, 0}, {100, 100}, {75, 102}, {50, 104}, {25, 102}, {0, 100}};
  p.holes = {Ring{{40, 99}, {40, 103}, {60, 103}, {60, 99}}};
  SimplifyStats st;
  const auto out = simplify(p, 6, 0, &st);
  check(p, out, 6, 0);
  EXPECT_GE(st.refinements, 1u);
}

TEST(Simplify, SmallHolesDroppedBigKept) {
  PolygonWithHoles p;
  p.outer = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  p.holes = {Ring{{10, 10}, {10, 12}, {12, 12}, {12, 10}},    // area 4
             Ring{{50, 50}, {50, 60}, {60, 60}, {60, 50}}};   // area 100
  SimplifyStats st;
  const auto out = simplify(p, 1, 5, &st);
  check(p, out, 1, 5);
  EXPECT_EQ(st.dropped_holes, 1u);
  EXPECT_EQ(st.holes_after, 1u);
  EXPECT_EQ(out.simplified.holes[0][0], Point2(50, 50));
}

TEST(Simplify, BridgesClosestHoleFirst) {
  PolygonWithHoles p;
  p.outer = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  p.holes = {Ring{{40, 40}, {40, 60}, {60, 60}, {60, 40}},   // 40 from the outer ring
             Ring{{5, 70}, {5, 80}, {15, 80}, {15, 70}},     // 5 from it
             Ring{{70, 45}, {70, 55}, {80, 55}, {80, 45}}};  // 20 from outer, 10 from hole 0
  SimplifyStats st;
  const auto out = simplify(p, 0.5, 0, &st);
  check(p, out, 0.5, 0);
  ASSERT_EQ(out.bridges.size(), 3u);
  EXPECT_EQ(out.simplified.holes[0], p.holes[1]);
  EXPECT_NEAR(std::sqrt(CGAL::to_double(CGAL::squared_distance(out.bridges[0].from, out.bridges[0].to))), 5, 1e-9);
  // Next: hole 2 (20 to the outer ring) before hole 0 (40 to the outer ring, 10 to hole 2).
  EXPECT_EQ(out.simplified.holes[1], p.holes[2]);
  EXPECT_EQ(out.simplified.holes[2], p.holes[0]);
  EXPECT_NEAR(std::sqrt(CGAL::to_double(CGAL::squared_distance(out.bridges[2].from, out.bridges[2].to))), 10, 1e-9);
  EXPECT_EQ(st.bridges, 3u);
}

TEST(Simplify, BridgeAvoidsOtherHoles) {
  // Hole A far right behind a long wall-like hole B: A's shortest way out is around B.
  PolygonWithHoles p;
  p.outer = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  p.holes = {Ring{{10, 20}, {10, 80}, {12, 80}, {12, 20}},    // B: 10 from the left side
             Ring{{14, 45}, {14, 55}, {16, 55}, {16, 45}}};   // A: 14 from the left, 2 from B
  const auto out = simplify(p, 0.1, 0, nullptr);
  check(p, out, 0.1, 0);
}

TEST(Simplify, RejectsBadInput) {
  PolygonWithHoles p;
  p.outer = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_THROW(simplify(p, 1, 0), Error);
  p.outer = {{0, 0}, {1, 0}, {1, 1}};
  EXPECT_THROW(simplify(p, -1, 0), Error);
}

class RandomPolygons : public ::testing::TestWithParam<uint32_t> {};

TEST_P(RandomPolygons, AllProperties) {
  const uint32_t seed = GetParam();
  const PolygonWithHoles p = testing::random_polygon(seed, 100, 300 + 37 * (seed % 7), 3 + seed % 9);
  ASSERT_NO_THROW(validate(p));
  for (double eps : {0.5, 3.0, 12.0}) {
    SCOPED_TRACE("epsilon " + std::to_string(eps));
    const double min_hole = 40.0 * (seed % 3);
    SimplifyStats st;
    const auto out = simplify(p, eps, min_hole, &st);
    check(p, out, eps, min_hole);
    EXPECT_EQ(st.holes_before, p.holes.size());
    EXPECT_EQ(st.holes_after + st.dropped_holes, p.holes.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomPolygons, ::testing::Range(1u, 21u));

}  // namespace
}  // namespace gs::simplify
