// Topology-preserving Ramer–Douglas–Peucker over all rings of a polygon with holes.
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "simplify/segments.h"
#include "simplify/simplify.h"

namespace gs::simplify {
namespace {

double seg_dist2(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x() + t * dx - p.x(), ey = a.y() + t * dy - p.y();
  return ex * ex + ey * ey;
}

// One ring being simplified: `keep` marks the original vertices still present.
struct RingState {
  const Ring* pts = nullptr;
  std::vector<char> keep;
  size_t n() const { return pts->size(); }
  size_t next_kept(size_t i) const {
    for (size_t j = (i + 1) % n();; j = (j + 1) % n())
      if (keep[j]) return j;
  }
  // The farthest original vertex strictly between kept a and b (cyclic), or n() if none.
  std::pair<size_t, double> farthest(size_t a, size_t b) const {
    size_t best = n();
    double d2 = -1;
    for (size_t j = (a + 1) % n(); j != b; j = (j + 1) % n()) {
      const double d = seg_dist2((*pts)[j], (*pts)[a], (*pts)[b]);
      if (d > d2) d2 = d, best = j;
    }
    return {best, d2};
  }
  size_t chain_length(size_t a, size_t b) const { return (b + n() - a) % n(); }
  void rdp(size_t a, size_t b, double eps2) {
    std::vector<std::pair<size_t, size_t>> stack{{a, b}};
    while (!stack.empty()) {
      const auto [s, t] = stack.back();
      stack.pop_back();
      const auto [m, d2] = farthest(s, t);
      if (m == n() || d2 <= eps2) continue;
      keep[m] = 1;
      stack.emplace_back(s, m);
      stack.emplace_back(m, t);
    }
  }
  bool refine(size_t a) {
    const size_t b = next_kept(a);
    const auto [m, d2] = farthest(a, b);
    if (m == n()) return false;
    keep[m] = 1;
    return true;
  }
  Ring current() const {
    Ring r;
    for (size_t i = 0; i < n(); ++i)
      if (keep[i]) r.push_back((*pts)[i]);
    return r;
  }
  // Parity of point p in the closed chain a..b (original vertices) closed by b → a.
  bool chain_contains(size_t a, size_t b, const Point2& p) const {
    bool in = false;
    auto edge = [&](const Point2& u, const Point2& v) {
      if ((u.y() > p.y()) != (v.y() > p.y()) &&
          p.x() < u.x() + (p.y() - u.y()) * (v.x() - u.x()) / (v.y() - u.y()))
        in = !in;
    };
    for (size_t j = a; j != b; j = (j + 1) % n()) edge((*pts)[j], (*pts)[(j + 1) % n()]);
    edge((*pts)[b], (*pts)[a]);
    return in;
  }
};


struct Seg {
  size_t ring, a, b;
};

}  // namespace

PolygonWithHoles simplify_rings(const PolygonWithHoles& polygon, double epsilon_m,
                                double min_hole_area_m2, SimplifyStats* stats) {
  if (!(epsilon_m >= 0) || !std::isfinite(epsilon_m)) throw Error("epsilon must be >= 0");
  if (!(min_hole_area_m2 >= 0)) throw Error("minimum hole area must be >= 0");
  SimplifyStats st;
  st.holes_before = polygon.holes.size();
  st.vertices_before = polygon.outer.size();
  std::vector<const Ring*> src{&polygon.outer};
  for (const Ring& h : polygon.holes) {
    st.vertices_before += h.size();
    if (std::abs(signed_area(h)) < min_hole_area_m2) {
      ++st.dropped_holes;
      continue;
    }
    src.push_back(&h);
  }
  const double eps2 = epsilon_m * epsilon_m;
  std::vector<RingState> rs(src.size());
  std::vector<double> area0(src.size());
  for (size_t k = 0; k < src.size(); ++k) {
    RingState& r = rs[k];
    r.pts = src[k];
    r.keep.assign(r.n(), 0);
    area0[k] = signed_area(*src[k]);
    // Anchors: the lowest-leftmost vertex and the vertex farthest from it.
    size_t i0 = 0;
    for (size_t i = 1; i < r.n(); ++i)
      if ((*r.pts)[i] < (*r.pts)[i0]) i0 = i;
    size_t i1 = (i0 + 1) % r.n();
    for (size_t i = 0; i < r.n(); ++i)
      if (CGAL::squared_distance((*r.pts)[i], (*r.pts)[i0]) >
          CGAL::squared_distance((*r.pts)[i1], (*r.pts)[i0]))
        i1 = i;
    r.keep[i0] = r.keep[i1] = 1;
    r.rdp(i0, i1, eps2);
    r.rdp(i1, i0, eps2);
    if (std::count(r.keep.begin(), r.keep.end(), 1) < 3)
      r.refine(r.chain_length(i0, i1) >= r.chain_length(i1, i0) ? i0 : i1);
  }

  for (;;) {
    std::vector<Seg> segs;
    std::vector<Segment2> geom;
    for (size_t k = 0; k < rs.size(); ++k)
      for (size_t i = 0; i < rs[k].n(); ++i)
        if (rs[k].keep[i]) {
          const size_t j = rs[k].next_kept(i);
          segs.push_back({k, i, j});
          geom.emplace_back((*rs[k].pts)[i], (*rs[k].pts)[j]);
        }
    std::set<std::pair<size_t, size_t>> fix;  // (ring, first kept vertex of the segment)
    const detail::SegmentGrid grid(geom);
    grid.for_each_candidate_pair([&](size_t x, size_t y) {
      const Seg& s = segs[x];
      const Seg& t = segs[y];
      bool conflict;
      if (s.ring == t.ring && s.b == t.a)
        conflict = detail::folds_back(geom[x].source(), geom[x].target(), geom[y].target());
      else if (s.ring == t.ring && t.b == s.a)
        conflict = detail::folds_back(geom[y].source(), geom[y].target(), geom[x].target());
      else
        conflict = CGAL::do_intersect(geom[x], geom[y]);
      if (conflict) fix.insert({s.ring, s.a}), fix.insert({t.ring, t.a});
    });
    // A ring must keep its orientation and a non-zero area.
    for (size_t k = 0; k < rs.size(); ++k) {
      const double a = signed_area(rs[k].current());
      if (a == 0 || (a > 0) != (area0[k] > 0)) {
        size_t best = 0, len = 0;
        for (const Seg& s : segs)
          if (s.ring == k && rs[k].chain_length(s.a, s.b) > len) len = rs[k].chain_length(s.a, s.b), best = s.a;
        fix.insert({k, best});
      }
    }
    if (fix.empty()) {
      // No crossings: one vertex per hole decides its side of every other simplified ring.
      std::vector<Ring> cur;
      for (const RingState& r : rs) cur.push_back(r.current());
      for (size_t h = 1; h < rs.size(); ++h) {
        const Point2& p = cur[h][0];
        for (size_t g = 0; g < rs.size(); ++g) {
          if (g == h) continue;
          const auto side = CGAL::bounded_side_2(cur[g].begin(), cur[g].end(), p, Kernel());
          const bool inside = side == CGAL::ON_BOUNDED_SIDE;
          if (inside == (g == 0)) continue;  // inside the outer ring, outside other holes
          for (const Seg& s : segs)
            if (s.ring == g && rs[g].chain_contains(s.a, s.b, p)) fix.insert({g, s.a});
        }
      }
    }
    if (fix.empty()) break;
    size_t done = 0;
    for (const auto& [k, a] : fix) done += rs[k].refine(a) ? 1 : 0;
    if (done == 0) throw Error("internal: simplification cannot restore the rings' topology");
    st.refinements += done;
  }

  PolygonWithHoles out;
  out.outer = rs[0].current();
  for (size_t k = 1; k < rs.size(); ++k) out.holes.push_back(rs[k].current());
  st.outer_vertices_after = out.outer.size();
  for (const Ring& h : out.holes) st.hole_vertices_after += h.size();
  st.vertices_after = st.outer_vertices_after + st.hole_vertices_after;
  st.holes_after = out.holes.size();
  if (stats) {
    st.bridges = stats->bridges;
    st.bridged_vertices = stats->bridged_vertices;
    *stats = st;
  }
  return out;
}

}  // namespace gs::simplify
