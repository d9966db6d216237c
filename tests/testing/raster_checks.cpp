#include "testing/raster_checks.h"

#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>

namespace gs::testing {

double ring_area(const Ring& r) {
  double a = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    const Point2& p = r[i];
    const Point2& q = r[(i + 1) % r.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}

double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, Segment2(a, b))));
}

double point_ring_distance(const Point2& p, const Ring& r) {
  double d = 1e300;
  for (size_t i = 0; i < r.size(); ++i) d = std::min(d, point_segment_distance(p, r[i], r[(i + 1) % r.size()]));
  return d;
}

namespace {
bool box_apart(const Segment2& s, const Segment2& t) {
  return std::max(s.source().x(), s.target().x()) < std::min(t.source().x(), t.target().x()) ||
         std::max(t.source().x(), t.target().x()) < std::min(s.source().x(), s.target().x()) ||
         std::max(s.source().y(), s.target().y()) < std::min(t.source().y(), t.target().y()) ||
         std::max(t.source().y(), t.target().y()) < std::min(s.source().y(), s.target().y());
}
}  // namespace

std::string ring_problem(const Ring& r) {
  const size_t n = r.size();
  if (n < 3) return "fewer than 3 vertices";
  for (size_t i = 0; i < n; ++i)
    if (r[i] == r[(i + 1) % n]) return "duplicate vertex " + std::to_string(i);
  for (size_t i = 0; i < n; ++i) {
    const Segment2 s(r[i], r[(i + 1) % n]);
    for (size_t j = i + 1; j < n; ++j) {
      const Segment2 t(r[j], r[(j + 1) % n]);
      if (box_apart(s, t)) continue;
      const bool next = j == i + 1, prev = i == 0 && j == n - 1;
      if (next || prev) {
        // Adjacent: only the shared vertex may be common.
        const Point2& a = next ? s.source() : t.source();
        const Point2& b = next ? s.target() : t.target();
        const Point2& c = next ? t.target() : s.target();
        if (CGAL::orientation(a, b, c) == CGAL::COLLINEAR && (b - a) * (c - b) < 0)
          return "edges " + std::to_string(i) + " and " + std::to_string(j) + " fold back";
        continue;
      }
      if (CGAL::do_intersect(s, t)) return "edges " + std::to_string(i) + " and " + std::to_string(j) + " meet";
    }
  }
  return {};
}

std::string rings_problem(const Ring& a, const Ring& b) {
  for (size_t i = 0; i < a.size(); ++i) {
    const Segment2 s(a[i], a[(i + 1) % a.size()]);
    for (size_t j = 0; j < b.size(); ++j) {
      const Segment2 t(b[j], b[(j + 1) % b.size()]);
      if (!box_apart(s, t) && CGAL::do_intersect(s, t))
        return "edge " + std::to_string(i) + " meets edge " + std::to_string(j);
    }
  }
  return {};
}

std::string weakly_simple_problem(const BridgedPolygon& p) {
  const size_t n = p.size();
  if (n < 3 || p.artificial.size() != n) return "bad sizes";
  for (size_t i = 0; i < n; ++i)
    if (p.vertices[i] == p.vertices[(i + 1) % n]) return "duplicate vertex " + std::to_string(i);
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = p.vertices[i];
    const Point2& b = p.vertices[(i + 1) % n];
    const Segment2 s(a, b);
    for (size_t j = i + 1; j < n; ++j) {
      const Point2& c = p.vertices[j];
      const Point2& d = p.vertices[(j + 1) % n];
      const Segment2 t(c, d);
      if (box_apart(s, t) || !CGAL::do_intersect(s, t)) continue;
      if (a == d && b == c && p.artificial[i] && p.artificial[j]) continue;  // a bridge
      const auto x = CGAL::intersection(s, t);
      const Point2* q = boost::get<Point2>(&*x);
      if (q && (*q == a || *q == b) && (*q == c || *q == d)) continue;  // shared end point
      return "edges " + std::to_string(i) + " and " + std::to_string(j) + " cross or overlap";
    }
  }
  return {};
}

double bridged_area(const BridgedPolygon& p) { return ring_area(p.vertices); }

}  // namespace gs::testing
