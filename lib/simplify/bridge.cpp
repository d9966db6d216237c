// Greedy bridging of holes into one weakly simple polygon, and the simplify() entry point.
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "simplify/segments.h"
#include "simplify/simplify.h"

namespace gs::simplify {
namespace {

// Closest point to p on segment ab, and its parameter t in [0, 1].
std::pair<Point2, double> closest_on(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return {Point2(a.x() + t * dx, a.y() + t * dy), t};
}

double dist2(const Point2& a, const Point2& b) { return CGAL::to_double(CGAL::squared_distance(a, b)); }

// Smallest squared distance between the boundaries of two rings (attained at a vertex of one).
double ring_dist2(const Ring& r, const Ring& s) {
  double best = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    const Ring& u = pass == 0 ? r : s;
    const Ring& v = pass == 0 ? s : r;
    for (const Point2& p : u)
      for (size_t j = 0; j < v.size(); ++j)
        best = std::min(best, dist2(p, closest_on(p, v[j], v[(j + 1) % v.size()]).first));
  }
  return best;
}

// A place on a ring: vertex `i` (t == 0) or a point inside edge i → i+1 (0 < t < 1).
struct Spot {
  size_t i = 0;
  double t = 0;
  Point2 p;
};

struct Candidate {
  double d2;
  size_t ring;  // index into the real rings of the boundary (outer or a bridged hole)
  Spot on_boundary, on_hole;
};

// Angle of the direction a → b.
double angle(const Point2& a, const Point2& b) { return std::atan2(b.y() - a.y(), b.x() - a.x()); }

// Whether direction d (an angle) from vertex v lies in its left-hand wedge prev → v → next.
bool in_wedge(const Point2& prev, const Point2& v, const Point2& next, double d) {
  const double a_next = angle(v, next);
  double wedge = angle(v, prev) - a_next, rel = d - a_next;
  while (wedge <= 0) wedge += 2 * M_PI;
  while (rel < 0) rel += 2 * M_PI;
  while (rel >= 2 * M_PI) rel -= 2 * M_PI;
  return rel > 0 && rel < wedge;
}

constexpr double kSnap = 1e-9;  // parameter below which a point on an edge is its vertex

}  // namespace

SimplePolygon bridge(const PolygonWithHoles& polygon) {
  SimplePolygon out;
  out.simplified.outer = polygon.outer;
  // The boundary being built: vertices, the ring each came from, artificial flag of the edge
  // leaving each vertex.
  std::vector<Point2> bv(polygon.outer.begin(), polygon.outer.end());
  std::vector<char> bart(bv.size(), 0);
  std::vector<Ring> joined{polygon.outer};  // real rings already in the boundary
  std::vector<Segment2> all;                // every real edge and bridge, for crossing tests
  auto add_ring_edges = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) all.emplace_back(r[i], r[(i + 1) % r.size()]);
  };
  add_ring_edges(polygon.outer);
  for (const Ring& h : polygon.holes) add_ring_edges(h);

  std::vector<size_t> todo(polygon.holes.size());
  for (size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  std::vector<double> d2(polygon.holes.size());
  for (size_t h = 0; h < d2.size(); ++h) d2[h] = ring_dist2(polygon.holes[h], polygon.outer);

  while (!todo.empty()) {
    const auto it = std::min_element(todo.begin(), todo.end(), [&](size_t a, size_t b) { return d2[a] < d2[b]; });
    const size_t h = *it;
    todo.erase(it);
    const Ring& hole = polygon.holes[h];
    // Candidates: each hole vertex to its closest point on each edge of each joined ring, and
    // each joined vertex to its closest point on each hole edge.
    std::vector<Candidate> cands;
    for (size_t r = 0; r < joined.size(); ++r) {
      const Ring& b = joined[r];
      for (size_t i = 0; i < hole.size(); ++i)
        for (size_t j = 0; j < b.size(); ++j) {
          auto [q, t] = closest_on(hole[i], b[j], b[(j + 1) % b.size()]);
          Spot sb{j, t, q};
          if (t >= 1 - kSnap) sb = {(j + 1) % b.size(), 0, b[(j + 1) % b.size()]};
          else if (t <= kSnap) sb = {j, 0, b[j]};
          cands.push_back({dist2(hole[i], q), r, sb, {i, 0, hole[i]}});
        }
      for (size_t j = 0; j < b.size(); ++j)
        for (size_t i = 0; i < hole.size(); ++i) {
          auto [q, t] = closest_on(b[j], hole[i], hole[(i + 1) % hole.size()]);
          if (t <= kSnap || t >= 1 - kSnap) continue;  // vertex–vertex: listed above
          cands.push_back({dist2(b[j], q), r, {j, 0, b[j]}, {i, t, q}});
        }
    }
    // Shortest first; a heap, since the shortest usually crosses nothing.
    auto longer = [](const Candidate& a, const Candidate& b) { return a.d2 > b.d2; };
    std::make_heap(cands.begin(), cands.end(), longer);
    const detail::SegmentGrid grid(all);
    std::optional<Candidate> chosen;
    while (!cands.empty()) {
      std::pop_heap(cands.begin(), cands.end(), longer);
      const Candidate c = cands.back();
      cands.pop_back();
      if (c.d2 <= 0) continue;
      const Segment2 s(c.on_boundary.p, c.on_hole.p);
      const double tol2 = 1e-18 + 1e-12 * c.d2;
      bool ok = true;
      grid.for_each_near(s, [&](size_t k) {
        if (!ok || !CGAL::do_intersect(s, all[k])) return;
        // Touching the edges at the bridge's own end points is how a bridge attaches.
        const auto x = CGAL::intersection(s, all[k]);
        if (const Point2* p = boost::get<Point2>(&*x)) {
          if (dist2(*p, s.source()) <= tol2 || dist2(*p, s.target()) <= tol2) return;
        }
        ok = false;
      });
      if (ok) {
        chosen = c;
        break;
      }
    }
    if (!chosen) throw Error("cannot bridge hole " + std::to_string(h) + ": every segment crosses a ring");

    // Where the bridge leaves the boundary: an occurrence of the joined vertex whose wedge holds
    // the bridge direction, or a new vertex inside the joined edge.
    Ring& jr = joined[chosen->ring];
    const Point2 from = chosen->on_boundary.p, to = chosen->on_hole.p;
    size_t at = bv.size();
    if (chosen->on_boundary.t == 0) {
      const double dir = angle(from, to);
      for (size_t k = 0; k < bv.size() && at == bv.size(); ++k)
        if (bv[k] == from && in_wedge(bv[(k + bv.size() - 1) % bv.size()], bv[k], bv[(k + 1) % bv.size()], dir)) at = k;
      for (size_t k = 0; k < bv.size() && at == bv.size(); ++k)
        if (bv[k] == from) at = k;
    } else {
      const Point2& a = jr[chosen->on_boundary.i];
      const Point2& b = jr[(chosen->on_boundary.i + 1) % jr.size()];
      for (size_t k = 0; k < bv.size() && at == bv.size(); ++k)
        if (bv[k] == a && bv[(k + 1) % bv.size()] == b && !bart[k]) at = k;
      if (at == bv.size()) throw Error("internal: bridge edge not on the boundary");
      jr.insert(jr.begin() + static_cast<long>(chosen->on_boundary.i) + 1, from);
      bv.insert(bv.begin() + static_cast<long>(at) + 1, from);
      bart.insert(bart.begin() + static_cast<long>(at) + 1, 0);
      at = at + 1;
    }
    if (at == bv.size()) throw Error("internal: bridge vertex not on the boundary");
    // The hole, starting at the bridge's end (a new vertex when it lies inside a hole edge).
    Ring hr;
    const size_t hi = chosen->on_hole.i;
    if (chosen->on_hole.t == 0) {
      for (size_t k = 0; k < hole.size(); ++k) hr.push_back(hole[(hi + k) % hole.size()]);
    } else {
      hr.push_back(to);
      for (size_t k = 1; k <= hole.size(); ++k) hr.push_back(hole[(hi + k) % hole.size()]);
    }
    std::vector<Point2> ins;
    std::vector<char> iart;
    for (const Point2& p : hr) ins.push_back(p), iart.push_back(0);
    ins.push_back(to), iart.push_back(1);      // back along the bridge
    ins.push_back(from), iart.push_back(bart[at]);
    bart[at] = 1;                              // out along the bridge
    bv.insert(bv.begin() + static_cast<long>(at) + 1, ins.begin(), ins.end());
    bart.insert(bart.begin() + static_cast<long>(at) + 1, iart.begin(), iart.end());

    const int k = static_cast<int>(out.simplified.holes.size());
    out.simplified.holes.push_back(hole);
    out.bridges.push_back({k, from, to});
    all.emplace_back(from, to);
    joined.push_back(hr);
    for (size_t g : todo) d2[g] = std::min(d2[g], ring_dist2(polygon.holes[g], hole));
  }
  out.bridged.vertices = std::move(bv);
  out.bridged.artificial.assign(bart.begin(), bart.end());
  return out;
}

SimplePolygon simplify(const PolygonWithHoles& polygon, double epsilon_m, double min_hole_area_m2,
                       SimplifyStats* stats) {
  validate(polygon);
  SimplifyStats st;
  const PolygonWithHoles rings = simplify_rings(polygon, epsilon_m, min_hole_area_m2, &st);
  try {
    validate(rings);
  } catch (const Error& e) {
    throw Error(std::string("internal: simplified polygon is invalid: ") + e.what());
  }
  SimplePolygon out = bridge(rings);
  st.bridges = out.bridges.size();
  st.bridged_vertices = out.bridged.size();
  if (stats) *stats = st;
  return out;
}

}  // namespace gs::simplify
