// Geodesics and the split oracle against brute force built only from the visibility predicate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "sweep_test_util.h"
#include "testing/sweep_polygons.h"

namespace gs::sweep {
namespace {

// All-pairs shortest paths over corners and dense edge samples: an upper bound of the true
// geodesic that converges to it, sharing nothing with Geodesic but visible().
double brute_edge_distance(const Geodesic& g, int a, int b, int per_edge) {
  std::vector<Site> nodes;
  std::vector<int> on;  // edge of each node (corners count for both their edges: -1)
  for (int k = 0; k < g.size(); ++k) {
    nodes.push_back(g.corner_site(k));
    on.push_back(-1 - k);
  }
  for (int e = 0; e < g.size(); ++e)
    for (int s = 1; s < per_edge; ++s) {
      nodes.push_back(g.edge_site(e, static_cast<double>(s) / per_edge));
      on.push_back(e);
    }
  auto belongs = [&](size_t i, int e) {
    if (on[i] >= 0) return on[i] == e;
    int k = -1 - on[i];
    return k == e || k == g.wrap(e + 1);
  };
  const size_t m = nodes.size();
  std::vector<double> d(m, kInfinity);
  std::vector<char> done(m, 0);
  for (size_t i = 0; i < m; ++i)
    if (belongs(i, a)) d[i] = 0;
  for (size_t it = 0; it < m; ++it) {
    size_t u = m;
    for (size_t i = 0; i < m; ++i)
      if (!done[i] && d[i] < kInfinity && (u == m || d[i] < d[u])) u = i;
    if (u == m) break;
    done[u] = 1;
    if (belongs(u, b)) return d[u];
    for (size_t w = 0; w < m; ++w) {
      if (done[w]) continue;
      double len = std::hypot(nodes[u].p.x() - nodes[w].p.x(), nodes[u].p.y() - nodes[w].p.y());
      if (d[u] + len < d[w] && g.visible(nodes[u], nodes[w])) d[w] = d[u] + len;
    }
  }
  return kInfinity;
}

TEST(Geodesic, EdgeDistancesMatchBruteForce) {
  const char* families[] = {"random", "star", "orthogonal", "spiral", "comb"};
  double worst_over = 0, worst_under = 0;
  int pairs = 0;
  for (const char* f : families) {
    for (int seed = 1; seed <= 3; ++seed) {
      BridgedPolygon p = testing::polygon_family(f, 8, 77 * seed);
      Geodesic g(p.vertices);
      const int per_edge = 24;
      double longest = 0;
      for (int e = 0; e < g.size(); ++e) longest = std::max(longest, g.edge_length(e));
      for (int a = 0; a < g.size(); ++a)
        for (int b = a + 2; b < g.size(); ++b) {
          double fast = g.edge_distance(a, b), slow = brute_edge_distance(g, a, b, per_edge);
          // The fast value is a true geodesic: never above the sampled path, and the samples
          // approach it to within one sample spacing at each end.
          EXPECT_LE(fast, slow + 1e-9) << f << " seed " << seed << " edges " << a << "," << b;
          EXPECT_GE(fast, slow - 2 * longest / per_edge - 1e-9) << f << " seed " << seed << " edges " << a << "," << b;
          worst_over = std::max(worst_over, fast - slow);
          worst_under = std::max(worst_under, slow - fast);
          ++pairs;
        }
    }
  }
  std::printf("edge pairs %d: fast − brute in [%.3g, %.3g] m\n", pairs, -worst_under, worst_over);
}

TEST(Geodesic, BridgeIsAWall) {
  // The two sides of a bridge coincide but a path between them must go round the hole.
  BridgedPolygon p = testing::square_with_bridged_hole(10, 4);
  Geodesic g(p.vertices);
  EXPECT_GT(g.edge_distance(1, 7), 3.9);
  // A point on one side of the bridge sees the outer bottom-left corner, the twin side does not.
  Site left = g.edge_site(1, 0.5), right = g.edge_site(7, 0.5);
  EXPECT_TRUE(g.visible(left, g.corner_site(0)));
  EXPECT_FALSE(g.visible(right, g.corner_site(0)));
}

TEST(SplitOracle, AgreesWithDenseSampling) {
  // Stated accuracy: c(o|i,j) is the length of a real path (never below the true minimum) and
  // never above the best of 400 samples on e_o; the samples can only beat the true minimum's
  // resolution by their Lipschitz bound, 2·spacing.
  const char* families[] = {"random", "star", "orthogonal", "spiral", "comb"};
  std::mt19937 gen(5);
  int checked = 0;
  double worst_gain = 0;  // how much better than sampling the oracle is
  for (const char* f : families) {
    for (int seed = 1; seed <= 4; ++seed) {
      BridgedPolygon p = testing::polygon_family(f, 10, 31 * seed + 7);
      test::Model m(p, 0.5);  // 2·s_range = 1: costs in metres
      const int n = m.geo->size();
      std::uniform_int_distribution<int> pick(0, n - 1);
      for (int trial = 0; trial < 12; ++trial) {
        int a = pick(gen), len = std::uniform_int_distribution<int>(2, n)(gen);
        int b = (a + len) % n, o = (a + 1 + std::uniform_int_distribution<int>(0, len - 2)(gen)) % n;
        const int samples = 400;
        double dense = kInfinity;
        for (int k = 0; k <= samples; ++k) {
          double t = static_cast<double>(k) / samples;
          dense = std::min(dense, m.costs->distance_to_edge_point(a, o, t) + m.costs->distance_to_edge_point(b, o, t));
        }
        dense = std::max(dense, m.costs->block(a, b));
        double fast = m.costs->split(o, a, b);
        double spacing = m.geo->edge_length(o) / samples;
        EXPECT_LE(fast, dense + 1e-9) << f << " seed " << seed << " o=" << o << " a=" << a << " b=" << b;
        EXPECT_GE(fast, dense - 2 * spacing - 1e-9) << f << " seed " << seed << " o=" << o << " a=" << a << " b=" << b;
        EXPECT_GE(fast, m.costs->block(a, b) - 1e-12);
        worst_gain = std::max(worst_gain, dense - fast);
        ++checked;
      }
    }
  }
  std::printf("split costs checked %d; oracle below 400-sample minimum by at most %.3g m\n", checked, worst_gain);
}

}  // namespace
}  // namespace gs::sweep
