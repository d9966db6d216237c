// Validation of a polygon with holes (gs-polygon/1 semantics, DESIGN §3).
#include <CGAL/intersections.h>

#include <cmath>
#include <string>

#include "simplify/segments.h"
#include "simplify/simplify.h"

namespace gs::simplify {

double signed_area(const Ring& r) {
  double a = 0;
  for (size_t i = 0, n = r.size(); i < n; ++i) {
    const Point2& p = r[i];
    const Point2& q = r[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}

namespace {

std::string ring_name(size_t k) { return k == 0 ? "outer ring" : "hole " + std::to_string(k - 1); }

// Exactly: every vertex on the line through the first two (they differ: checked before).
bool all_collinear(const Ring& r) {
  for (size_t i = 2; i < r.size(); ++i)
    if (!CGAL::collinear(r[0], r[1], r[i])) return false;
  return true;
}

}  // namespace

void validate(const PolygonWithHoles& polygon) {
  std::vector<const Ring*> rings{&polygon.outer};
  for (const Ring& h : polygon.holes) rings.push_back(&h);
  for (size_t k = 0; k < rings.size(); ++k) {
    const Ring& r = *rings[k];
    if (r.size() < 3)
      throw Error(ring_name(k) + " has " + std::to_string(r.size()) + " vertices (at least 3 needed)");
    for (size_t i = 0; i < r.size(); ++i) {
      if (!std::isfinite(r[i].x()) || !std::isfinite(r[i].y()))
        throw Error(ring_name(k) + ": vertex " + std::to_string(i) + " is not finite");
      const size_t j = (i + 1) % r.size();
      if (r[i] == r[j])
        throw Error(ring_name(k) + ": vertices " + std::to_string(i) + " and " + std::to_string(j) +
                    " coincide");
    }
    // A ring of area zero is either flat (all vertices on one line) or crosses itself, like a
    // symmetric bow tie: the edge test below names the crossing; flat ones are said here.
    if (signed_area(r) == 0 && all_collinear(r)) throw Error(ring_name(k) + " has zero area");
  }
  // Every edge of every ring against every other.
  std::vector<Segment2> segs;
  std::vector<std::pair<size_t, size_t>> owner;  // (ring, edge)
  for (size_t k = 0; k < rings.size(); ++k)
    for (size_t i = 0, n = rings[k]->size(); i < n; ++i) {
      segs.emplace_back((*rings[k])[i], (*rings[k])[(i + 1) % n]);
      owner.emplace_back(k, i);
    }
  const detail::SegmentGrid grid(segs);
  grid.for_each_candidate_pair([&](size_t a, size_t b) {
    const auto [ka, ia] = owner[a];
    const auto [kb, ib] = owner[b];
    if (ka == kb) {
      const size_t n = rings[ka]->size();
      const Ring& r = *rings[ka];
      bool conflict;
      if ((ia + 1) % n == ib) conflict = detail::folds_back(r[ia], r[ib], r[(ib + 1) % n]);
      else if ((ib + 1) % n == ia) conflict = detail::folds_back(r[ib], r[ia], r[(ia + 1) % n]);
      else conflict = CGAL::do_intersect(segs[a], segs[b]);
      if (conflict)
        throw Error(ring_name(ka) + " intersects itself (edges " + std::to_string(ia) + " and " +
                    std::to_string(ib) + ")");
      return;
    }
    if (CGAL::do_intersect(segs[a], segs[b]))
      throw Error(ring_name(ka) + " and " + ring_name(kb) + " intersect (edges " +
                  std::to_string(ia) + " and " + std::to_string(ib) + ")");
  });
  // Left: rings that cross nothing and still sum to zero in floating point.
  for (size_t k = 0; k < rings.size(); ++k)
    if (signed_area(*rings[k]) == 0) throw Error(ring_name(k) + " has zero area");
  if (signed_area(polygon.outer) < 0) throw Error("outer ring is clockwise (must be counter-clockwise)");
  for (size_t h = 0; h < polygon.holes.size(); ++h)
    if (signed_area(polygon.holes[h]) > 0)
      throw Error("hole " + std::to_string(h) + " is counter-clockwise (must be clockwise)");
  // Nesting: rings do not meet, so one vertex per hole decides its side of every other ring.
  struct Bbox {
    double x0, y0, x1, y1;
  };
  auto bbox = [](const Ring& r) {
    Bbox b{r[0].x(), r[0].y(), r[0].x(), r[0].y()};
    for (const Point2& p : r)
      b.x0 = std::min(b.x0, p.x()), b.y0 = std::min(b.y0, p.y()), b.x1 = std::max(b.x1, p.x()),
      b.y1 = std::max(b.y1, p.y());
    return b;
  };
  std::vector<Bbox> boxes;
  for (const Ring& h : polygon.holes) boxes.push_back(bbox(h));
  for (size_t h = 0; h < polygon.holes.size(); ++h) {
    const Point2& p = polygon.holes[h][0];
    if (CGAL::bounded_side_2(polygon.outer.begin(), polygon.outer.end(), p, Kernel()) !=
        CGAL::ON_BOUNDED_SIDE)
      throw Error("hole " + std::to_string(h) + " is outside the outer ring");
    for (size_t g = 0; g < polygon.holes.size(); ++g) {
      if (g == h) continue;
      const Bbox& b = boxes[g];
      if (p.x() < b.x0 || p.x() > b.x1 || p.y() < b.y0 || p.y() > b.y1) continue;
      if (CGAL::bounded_side_2(polygon.holes[g].begin(), polygon.holes[g].end(), p, Kernel()) ==
          CGAL::ON_BOUNDED_SIDE)
        throw Error("hole " + std::to_string(h) + " lies inside hole " + std::to_string(g));
    }
  }
}

}  // namespace gs::simplify
