#pragma once
// The one place that fixes the geometry kernel and the plain types the whole library shares.
// Exact predicates with inexact constructions: orientation and intersection tests are exact,
// constructed points (split points, projections) are doubles.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <cmath>
#include <vector>

namespace gs {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Vector2 = Kernel::Vector_2;
using Segment2 = Kernel::Segment_2;
using Polygon2 = CGAL::Polygon_2<Kernel>;

// A ring is a closed chain of vertices; the closing edge (back → front) is implicit.
using Ring = std::vector<Point2>;
// A polyline is open: a sweep line or a path.
using Polyline = std::vector<Point2>;

// World coordinates in metres, x east, y north; z up.
struct Point3 {
  double x = 0, y = 0, z = 0;
  friend bool operator==(const Point3&, const Point3&) = default;
};

inline double distance_between(const Point2& a, const Point2& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// The point a fraction t of the way from a to b (t outside [0, 1] extrapolates).
inline Point2 lerp(const Point2& a, const Point2& b, double t) {
  return Point2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
}

}  // namespace gs
