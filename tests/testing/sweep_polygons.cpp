#include "testing/sweep_polygons.h"

#include <CGAL/point_generators_2.h>
#include <CGAL/random_polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <random>

namespace gs::testing {

BridgedPolygon from_points(const std::vector<Point2>& ring) {
  BridgedPolygon p;
  p.vertices = ring;
  double area2 = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Point2 &a = ring[i], &b = ring[(i + 1) % ring.size()];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  if (area2 < 0) std::reverse(p.vertices.begin(), p.vertices.end());
  p.artificial.assign(p.vertices.size(), false);
  return p;
}

BridgedPolygon random_polygon(int n, std::uint32_t seed, double size) {
  CGAL::Random rnd(static_cast<unsigned>(seed));
  std::vector<Point2> pts;
  // Integer grid coordinates make exact collinearities possible, which is the point: the
  // generator then exercises the degenerate predicates too. Duplicates are removed.
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> coord(0, static_cast<int>(size));
  while (static_cast<int>(pts.size()) < n) {
    Point2 q(coord(gen), coord(gen));
    if (std::find(pts.begin(), pts.end(), q) == pts.end()) pts.push_back(q);
  }
  std::vector<Point2> ring;
  CGAL::random_polygon_2(pts.size(), std::back_inserter(ring), pts.begin());
  // random_polygon_2 guarantees a simple polygon; collinear triples may still leave a straight
  // vertex, which the sweep must handle.
  return from_points(ring);
}

BridgedPolygon orthogonal_polygon(int n, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> h(1, 6);
  int cols = std::max(1, (n - 2) / 2);
  std::vector<int> height(cols);
  for (int c = 0; c < cols; ++c) {
    do height[c] = h(gen);
    while (c > 0 && height[c] == height[c - 1]);
  }
  std::vector<Point2> ring{{0, 0}, {static_cast<double>(cols), 0}};
  for (int c = cols - 1; c >= 0; --c) {
    ring.emplace_back(c + 1, height[c]);
    ring.emplace_back(c, height[c]);
  }
  return from_points(ring);
}

BridgedPolygon comb_polygon(int n, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> h(2, 6);
  int teeth = std::max(1, n / 4);
  std::vector<Point2> ring{{0, 0}, {2.0 * teeth - 1, 0}};
  for (int j = teeth - 1; j >= 0; --j) {
    double hj = h(gen);
    ring.emplace_back(2.0 * j + 1, hj);
    ring.emplace_back(2.0 * j, hj);
    if (j > 0) {
      ring.emplace_back(2.0 * j, 1);
      ring.emplace_back(2.0 * j - 1, 1);
    }
  }
  return from_points(ring);
}

BridgedPolygon spiral_polygon(int n, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.6, 1.0);
  int m = std::max(2, n / 2);
  // At most 60° between samples keeps the chords of the two walls from crossing.
  double turns = (m - 1) / 6.0 * u(gen);
  double pitch = 2.0, width = 1.2 * u(gen);
  std::vector<Point2> outer, inner;
  for (int k = 0; k < m; ++k) {
    double th = 2 * std::numbers::pi * turns * k / (m - 1);
    double r = 1.0 + pitch * th / (2 * std::numbers::pi);
    outer.emplace_back((r + width) * std::cos(th), (r + width) * std::sin(th));
    inner.emplace_back(r * std::cos(th), r * std::sin(th));
  }
  std::vector<Point2> ring = outer;
  ring.insert(ring.end(), inner.rbegin(), inner.rend());
  return from_points(ring);
}

BridgedPolygon star_polygon(int n, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> r(2, 10), a(0, 2 * std::numbers::pi);
  std::vector<double> ang(n);
  for (auto& x : ang) x = a(gen);
  std::sort(ang.begin(), ang.end());
  std::vector<Point2> ring;
  for (double x : ang) {
    double rr = r(gen);
    ring.emplace_back(rr * std::cos(x), rr * std::sin(x));
  }
  return from_points(ring);
}

BridgedPolygon regular_polygon(int n, double radius) {
  std::vector<Point2> ring;
  for (int k = 0; k < n; ++k) {
    double th = 2 * std::numbers::pi * k / n;
    ring.emplace_back(radius * std::cos(th), radius * std::sin(th));
  }
  return from_points(ring);
}

BridgedPolygon square_with_bridged_hole(double s, double h) {
  const double lo = (s - h) / 2, hi = (s + h) / 2;
  // Outer ring counter-clockwise from (0,0); at the middle of the bottom edge a bridge goes up
  // to the hole's bottom edge, around the hole clockwise, and back down.
  BridgedPolygon p;
  p.vertices = {{0, 0},        {s / 2, 0},  {s / 2, lo}, {lo, lo}, {lo, hi}, {hi, hi},
                {hi, lo},      {s / 2, lo}, {s / 2, 0},  {s, 0},   {s, s},   {0, s}};
  p.artificial.assign(p.vertices.size(), false);
  p.artificial[1] = true;  // (s/2,0) → (s/2,lo)
  p.artificial[7] = true;  // (s/2,lo) → (s/2,0)
  return p;
}

BridgedPolygon polygon_family(const std::string& family, int n, std::uint32_t seed, int* made) {
  BridgedPolygon p;
  if (family == "random") p = random_polygon(n, seed);
  else if (family == "orthogonal") p = orthogonal_polygon(n, seed);
  else if (family == "comb") p = comb_polygon(n, seed);
  else if (family == "spiral") p = spiral_polygon(n, seed);
  else p = star_polygon(n, seed);
  if (made) *made = static_cast<int>(p.size());
  return p;
}

BridgedPolygon relabel(const BridgedPolygon& p, int shift) {
  BridgedPolygon q = p;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    q.vertices[((i + shift) % n + n) % n] = p.vertices[i];
    if (!p.artificial.empty()) q.artificial[((i + shift) % n + n) % n] = p.artificial[i];
  }
  return q;
}

BridgedPolygon mirror(const BridgedPolygon& p) {
  BridgedPolygon q = p;
  for (auto& v : q.vertices) v = Point2(-v.x(), v.y());
  return q;
}

BridgedPolygon jitter(const BridgedPolygon& p, double amount, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  BridgedPolygon q = p;
  for (auto& v : q.vertices) v = Point2(v.x() + u(gen), v.y() + u(gen));
  return q;
}

BridgedPolygon translate(const BridgedPolygon& p, double dx, double dy) {
  BridgedPolygon q = p;
  for (auto& v : q.vertices) v = Point2(v.x() + dx, v.y() + dy);
  return q;
}

}  // namespace gs::testing
