// The split oracle c(o | i,j) against an independent minimisation of the true geodesic cost along
// e_o: dense samples of Geodesic::distances_to, then golden-section refinement around every
// sample that could neighbour the minimum. Nothing here uses the oracle's sources or intervals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sweep_test_util.h"
#include "testing/sweep_polygons.h"

namespace gs::sweep {
namespace {

// Geodesic distances from every edge to the points of e_o at `samples` + 1 even parameters.
struct EdgeTable {
  int o = 0, samples = 0;
  std::vector<std::vector<double>> dist;  // [k][edge]
};

EdgeTable sample_edge(const Geodesic& g, int o, int samples) {
  EdgeTable tab{o, samples, {}};
  std::vector<Source> unused;
  for (int k = 0; k <= samples; ++k) {
    tab.dist.emplace_back();
    g.distances_to(g.edge_site(o, static_cast<double>(k) / samples), tab.dist.back(), unused);
  }
  return tab;
}

struct Brute {
  double sampled = kInfinity;  // best sample: an upper bound within 2·spacing of the minimum
  double refined = kInfinity;  // best after refinement: an upper bound, usually exact
  double t = 0;
};

// min over e_o of g_i + g_j in metres. The sum is 2-Lipschitz along the edge, so the minimiser
// lies within one spacing of a sample whose value is at most `sampled` + spacing·|e_o|; each such
// bracket is refined (golden section: the sum is convex on each piece between source switches,
// and a bracket this narrow rarely holds a switch; a miss only weakens the bound).
Brute brute_split(const Geodesic& g, const EdgeTable& tab, int i, int j) {
  const int m = tab.samples;
  auto sum = [&](int k) { return tab.dist[k][i] + tab.dist[k][j]; };
  auto f = [&](double t) {
    std::vector<double> d;
    std::vector<Source> s;
    g.distances_to(g.edge_site(tab.o, t), d, s);
    return d[i] + d[j];
  };
  Brute b;
  for (int k = 0; k <= m; ++k)
    if (sum(k) < b.sampled) {
      b.sampled = sum(k);
      b.t = static_cast<double>(k) / m;
    }
  b.refined = b.sampled;
  const double h = 1.0 / m, slack = 2 * h * g.edge_length(tab.o);
  std::vector<int> near;
  for (int k = 0; k <= m; ++k)
    if (sum(k) <= b.sampled + slack) near.push_back(k);
  std::sort(near.begin(), near.end(), [&](int x, int y) { return sum(x) < sum(y); });
  if (near.size() > 6) near.resize(6);
  const double phi = (std::sqrt(5.0) - 1) / 2;
  for (int k : near) {
    double lo = std::max(0.0, (k - 1) * h), hi = std::min(1.0, (k + 1) * h);
    double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 60 && hi - lo > 1e-14; ++it) {
      if (f1 <= f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - phi * (hi - lo), f1 = f(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + phi * (hi - lo), f2 = f(x2);
      }
    }
    for (auto [t, v] : {std::pair{x1, f1}, std::pair{x2, f2}})
      if (v < b.refined) {
        b.refined = v;
        b.t = t;
      }
  }
  return b;
}

double scale_of(const BridgedPolygon& p) {
  double xmin = kInfinity, xmax = -kInfinity, ymin = kInfinity, ymax = -kInfinity;
  for (const Point2& v : p.vertices) {
    xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x());
    ymin = std::min(ymin, v.y()), ymax = std::max(ymax, v.y());
  }
  return std::hypot(xmax - xmin, ymax - ymin);
}

// No two edges that are not neighbours meet (jitter can fold a random polygon over itself).
bool is_simple(const BridgedPolygon& p) {
  const size_t n = p.vertices.size();
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 2; b < n; ++b) {
      if (a == 0 && b == n - 1) continue;
      if (CGAL::do_intersect(Segment2(p.vertices[a], p.vertices[a + 1]), Segment2(p.vertices[b], p.vertices[(b + 1) % n])))
        return false;
    }
  return true;
}

double smallest_angle_degrees(const BridgedPolygon& p) {
  const int n = static_cast<int>(p.vertices.size());
  double smallest = 360;
  for (int k = 0; k < n; ++k) {
    const Point2 &u = p.vertices[(k + n - 1) % n], &v = p.vertices[k], &w = p.vertices[(k + 1) % n];
    double a = std::atan2(u.y() - v.y(), u.x() - v.x()) - std::atan2(w.y() - v.y(), w.x() - v.x());
    a = std::abs(std::remainder(a, 2 * M_PI)) * 180 / M_PI;
    smallest = std::min(smallest, a);
  }
  return smallest;
}

// Issue #17: the minimum across the last edge lies 0.08 m from its 39° corner, inside the edge;
// the oracle used to answer 0.302785 at a corner.
TEST(SplitOracle, AcuteCornerMinimumInsideTheEdge) {
  BridgedPolygon p = testing::from_points({{4.161589, 2.742342}, {3.935427, 2.541022}, {2.104577, 3.722086},
                                           {0.831055, 8.768640}, {-6.867214, 5.227606}, {-3.547907, 2.996278},
                                           {0.702865, -8.086426}, {2.800027, -8.703935}, {3.138275, -3.569600}});
  test::Model m(p, 0.5);  // 2·s_range = 1: costs in metres
  const int o = 8, i = 1, j = 0;
  EdgeTable tab = sample_edge(*m.geo, o, 2000);
  Brute b = brute_split(*m.geo, tab, i, j);
  Point2 at;
  double t = -1;
  const double oracle = m.costs->split(o, i, j, &at, &t);
  std::printf("c(%d|%d,%d): oracle %.9f at t = %.6f (%.6f, %.6f); reference %.9f at t = %.6f\n", o, i, j, oracle,
              t, at.x(), at.y(), b.refined, b.t);
  // The reference is the reported true minimum, found here independently of the oracle.
  EXPECT_NEAR(b.refined, 0.296423, 5e-7);
  EXPECT_NEAR(oracle, b.refined, 1e-9);
  EXPECT_NEAR(at.x(), 4.148854, 1e-5);
  EXPECT_NEAR(at.y(), 2.663788, 1e-5);
}

// Random polygons (CGAL's random_polygon_2, jittered off the integer grid, and stars), kept only
// when still simple and with a corner sharper than 45°, where a minimum close to the corner is
// likely.
TEST(SplitOracle, NeverAboveBruteForceOnAcutePolygons) {
  std::mt19937 gen(17);
  int polygons = 0, checked = 0;
  double worst_above = -kInfinity, worst_below = -kInfinity;
  for (std::uint32_t seed = 1; polygons < 24 && seed < 400; ++seed) {
    const int n = 7 + static_cast<int>(seed % 6);
    BridgedPolygon p = seed % 3 == 0 ? testing::star_polygon(n, seed)
                                     : testing::jitter(testing::random_polygon(n, seed, 20), 0.3, seed);
    if (!is_simple(p) || smallest_angle_degrees(p) > 45) continue;
    ++polygons;
    test::Model m(p, 0.5);
    const Geodesic& g = *m.geo;
    const int size = g.size();
    const double tol = 1e-9 * std::max(1.0, scale_of(p));
    std::uniform_int_distribution<int> pick(0, size - 1);
    for (int o = 0; o < size; ++o) {
      EdgeTable tab = sample_edge(g, o, 600);
      for (int trial = 0; trial < 8; ++trial) {
        int i = pick(gen), j = pick(gen);
        if (i == o || j == o) continue;
        Brute b = brute_split(g, tab, i, j);
        const double oracle = m.costs->split(o, i, j);
        const double reference = std::max(b.refined, m.costs->block(i, j));
        EXPECT_LE(oracle, reference + tol) << "seed " << seed << " o=" << o << " i=" << i << " j=" << j;
        // Every answer is a real path, so not below the minimum, which is within 2-Lipschitz
        // reach of the best sample.
        EXPECT_GE(oracle, b.sampled - g.edge_length(o) / tab.samples - tol)
            << "seed " << seed << " o=" << o << " i=" << i << " j=" << j;
        worst_above = std::max(worst_above, oracle - reference);
        worst_below = std::max(worst_below, reference - oracle);
        ++checked;
      }
    }
  }
  EXPECT_EQ(polygons, 24);
  std::printf("%d polygons, %d triples: oracle − refined brute force in [%.3g, %.3g] m\n", polygons, checked,
              -worst_below, worst_above);
}

}  // namespace
}  // namespace gs::sweep
