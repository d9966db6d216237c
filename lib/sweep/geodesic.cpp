#include "sweep/geodesic.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"

namespace gs::sweep {
namespace {

int orientation(const Point2& a, const Point2& b, const Point2& c) {
  return static_cast<int>(CGAL::orientation(a, b, c));
}

}  // namespace

Geodesic::Geodesic(std::vector<Point2> vertices) : v_(std::move(vertices)) {
  const int n = size();
  if (n < 3) throw Error("sweep needs a polygon with at least 3 edges, got " + std::to_string(n));
  double area2 = 0;
  for (int i = 0; i < n; ++i) {
    const Point2 &a = v_[i], &b = v_[(i + 1) % n];
    if (a == b) throw Error("edge " + std::to_string(i) + " has zero length");
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  if (area2 == 0) throw Error("polygon has zero area");
  orient_ = area2 > 0 ? 1 : -1;
  box_.resize(4 * n);
  for (int i = 0; i < n; ++i) {
    const Point2 &a = v_[i], &b = v_[(i + 1) % n];
    box_[4 * i] = std::min(a.x(), b.x());
    box_[4 * i + 1] = std::min(a.y(), b.y());
    box_[4 * i + 2] = std::max(a.x(), b.x());
    box_[4 * i + 3] = std::max(a.y(), b.y());
  }
  std::map<std::pair<double, double>, std::vector<int>> at;
  for (int i = 0; i < n; ++i) at[{v_[i].x(), v_[i].y()}].push_back(i);
  twins_.resize(n);
  for (auto& [p, list] : at) {
    for (int k : list) twins_[k] = list;
    corner_at_[p] = list.front();
  }
  twin_edge_.assign(n, -1);
  for (int e = 0; e < n; ++e)
    for (int k : twins_[(e + 1) % n])
      if (v_[(k + 1) % n] == v_[e]) twin_edge_[e] = k;
  for (int k = 0; k < n; ++k) {
    const Point2 &u = vertex(k - 1), &v = v_[k], &w = vertex(k + 1);
    int turn = orientation(u, v, w) * orient_;
    bool spike = turn == 0 && (u.x() - v.x()) * (w.x() - v.x()) + (u.y() - v.y()) * (w.y() - v.y()) > 0;
    if (turn < 0 || spike) reflex_.push_back(k);
  }
  build_reflex_graph();
  build_edge_fields();
}

double Geodesic::edge_length(int e) const { return distance_between(vertex(e), vertex(e + 1)); }

Point2 Geodesic::edge_point(int e, double t) const {
  const Point2 &a = vertex(e), &b = vertex(e + 1);
  if (t <= 0) return a;
  if (t >= 1) return b;
  return Point2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
}

Site Geodesic::edge_site(int e, double t) const {
  if (t <= 0) return corner_site(e);
  if (t >= 1) return corner_site(e + 1);
  Point2 p = edge_point(e, t);
  // Rounding can put the constructed point exactly on a corner; the corner then owns it.
  if (p == vertex(e)) return corner_site(e);
  if (p == vertex(e + 1)) return corner_site(e + 1);
  return Site{p, -1, wrap(e)};
}

double Geodesic::foot(int e, const Point2& p) const {
  const Point2 &a = vertex(e), &b = vertex(e + 1);
  double dx = b.x() - a.x(), dy = b.y() - a.y();
  double t = ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / (dx * dx + dy * dy);
  return std::clamp(t, 0.0, 1.0);
}

// The interior wedge of corner k: for a convex corner the intersection of the inner half-planes
// of its two edges, for a reflex corner their union. Both boundaries count as inside.
bool Geodesic::in_wedge(int k, const Point2& t) const {
  const Point2 &u = vertex(k - 1), &v = v_[k], &w = vertex(k + 1);
  int turn = orientation(u, v, w) * orient_;
  int out = orientation(v, w, t) * orient_;  // t on the inner side of edge k
  int in = orientation(u, v, t) * orient_;   // t on the inner side of edge k−1
  if (turn > 0) return out >= 0 && in >= 0;
  if (turn < 0) return out >= 0 || in >= 0;
  bool straight = (u.x() - v.x()) * (w.x() - v.x()) + (u.y() - v.y()) * (w.y() - v.y()) < 0;
  return straight ? out >= 0 : true;  // a slit tip sees all around
}

bool Geodesic::side_ok(const Site& s, const Site& other) const {
  const Point2& t = other.p;
  // A constructed point of one of the corner's own edges bounds its wedge; rounding must not
  // put it outside.
  if (s.corner >= 0 && other.edge >= 0 && (other.edge == s.corner || other.edge == wrap(s.corner - 1)))
    return true;
  if (s.corner >= 0) return in_wedge(s.corner, t);
  if (s.edge < 0) {
    // A free point that happens to be a corner (a moving line's pivot) may leave only into one
    // of the wedges there.
    auto it = corner_at_.find({s.p.x(), s.p.y()});
    if (it != corner_at_.end()) {
      for (int c : twins_[it->second])
        if (in_wedge(c, t)) return true;
      return false;
    }
  }
  if (s.edge >= 0) return orientation(vertex(s.edge), vertex(s.edge + 1), t) * orient_ >= 0;
  return true;
}

// A segment may graze a corner only if both of its directions stay within one wedge at that
// point; two wedges at the same point are the two sides of a bridge, which must not be crossed.
bool Geodesic::passes_through_ok(int k, const Point2& a, const Point2& b) const {
  for (int c : twins_[k])
    if (in_wedge(c, a) && in_wedge(c, b)) return true;
  return false;
}

// The edge of `corner` that the segment from the corner towards t runs along (t on that edge's
// ray from the corner), or -1.
int Geodesic::edge_along(int corner, const Point2& t) const {
  const Point2& c = vertex(corner);
  for (int e : {corner, wrap(corner - 1)}) {
    const Point2& other = e == corner ? vertex(corner + 1) : vertex(corner - 1);
    if (orientation(c, other, t) == 0 && (other.x() - c.x()) * (t.x() - c.x()) + (other.y() - c.y()) * (t.y() - c.y()) > 0)
      return e;
  }
  return -1;
}

bool Geodesic::visible(const Site& a, const Site& b) const {
  // Equal coordinates: the same owner, or a free point (a moving line's pivot) lying there. Two
  // owners at one position are the two sides of a bridge, which a path must not cross.
  if (a.p == b.p)
    return (a.corner == b.corner && a.edge == b.edge) || (a.corner < 0 && a.edge < 0) ||
           (b.corner < 0 && b.edge < 0);
  if (!side_ok(a, b) || !side_ok(b, a)) return false;
  // Two corners joined along the boundary: along one edge, seen from its own side. Along a bridge
  // the two ends may each lie on one of its two faces (the wedges' edges coincide); such a segment
  // changes face, i.e. crosses the bridge.
  if (a.corner >= 0 && b.corner >= 0) {
    const int ea = edge_along(a.corner, b.p), eb = edge_along(b.corner, a.p);
    if (ea >= 0 && eb >= 0 && ea != eb && twin_edge_[ea] == eb) return false;
  }
  const double xmin = std::min(a.p.x(), b.p.x()), xmax = std::max(a.p.x(), b.p.x());
  const double ymin = std::min(a.p.y(), b.p.y()), ymax = std::max(a.p.y(), b.p.y());
  const int n = size();
  for (int e = 0; e < n; ++e) {
    const double* bx = &box_[4 * e];
    if (bx[0] > xmax || bx[2] < xmin || bx[1] > ymax || bx[3] < ymin) continue;
    // A constructed point of an edge is only within rounding of it: never test it against its
    // own edge (or that edge's bridge twin), it would "cross" it half the time.
    if (e == a.edge || e == b.edge || (a.edge >= 0 && e == twin_edge_[a.edge]) ||
        (b.edge >= 0 && e == twin_edge_[b.edge]))
      continue;
    const Point2 &c = v_[e], &d = v_[e + 1 == n ? 0 : e + 1];
    int o1 = orientation(a.p, b.p, c), o2 = orientation(a.p, b.p, d);
    if (o1 * o2 < 0) {
      int o3 = orientation(c, d, a.p), o4 = orientation(c, d, b.p);
      if (o3 * o4 < 0) return false;
    }
    // Corner c lies on the segment: check it once, as the start of edge e.
    if (o1 == 0 && c != a.p && c != b.p && CGAL::collinear_are_strictly_ordered_along_line(a.p, c, b.p) &&
        !passes_through_ok(e, a.p, b.p))
      return false;
  }
  return true;
}

void Geodesic::build_reflex_graph() {
  const size_t r = reflex_.size();
  rr_.assign(r * r, kInfinity);
  for (size_t i = 0; i < r; ++i) {
    rr_[i * r + i] = 0;
    for (size_t j = i + 1; j < r; ++j) {
      if (visible(corner_site(reflex_[i]), corner_site(reflex_[j]))) {
        double d = distance_between(v_[reflex_[i]], v_[reflex_[j]]);
        rr_[i * r + j] = rr_[j * r + i] = d;
      }
    }
  }
}

void Geodesic::build_edge_fields() {
  const int n = size();
  const size_t r = reflex_.size();
  init_.assign(n * r, kInfinity);
  g_.assign(n * r, kInfinity);
  pred_.assign(n * r, -1);
  for (int a = 0; a < n; ++a) {
    for (size_t i = 0; i < r; ++i) {
      const Point2& p = v_[reflex_[i]];
      Site f = edge_site(a, foot(a, p));
      if (visible(corner_site(reflex_[i]), f)) init_[a * r + i] = distance_between(p, f.p);
    }
    // Dense Dijkstra: the reflex graph is small and often dense.
    // Through data(): a convex polygon has no reflex corners (r = 0), and &g_[0] of an empty
    // vector is undefined behaviour (UBSan: reference binding to null pointer).
    double* g = g_.data() + a * r;
    int* pred = pred_.data() + a * r;
    std::copy(init_.data() + a * r, init_.data() + a * r + r, g);
    std::vector<char> done(r, 0);
    for (size_t it = 0; it < r; ++it) {
      size_t best = r;
      for (size_t i = 0; i < r; ++i)
        if (!done[i] && g[i] < kInfinity && (best == r || g[i] < g[best])) best = i;
      if (best == r) break;
      done[best] = 1;
      for (size_t j = 0; j < r; ++j) {
        double w = rr_[best * r + j];
        if (!done[j] && w < kInfinity && g[best] + w < g[j]) {
          g[j] = g[best] + w;
          pred[j] = static_cast<int>(best);
        }
      }
    }
  }
  edge_dist_.assign(n * n, kInfinity);
  for (int a = 0; a < n; ++a) {
    for (int b = a; b < n; ++b) {
      double best = a == b ? 0 : kInfinity;
      for (size_t i = 0; i < r; ++i) best = std::min(best, g_[a * r + i] + init_[b * r + i]);
      // Straight legs between the two edges: one end is an end corner of either edge.
      for (int side = 0; side < 2 && a != b; ++side) {
        int from = side == 0 ? a : b, to = side == 0 ? b : a;
        for (int k = from; k <= from + 1; ++k) {
          const Point2& p = vertex(k);
          Site f = edge_site(to, foot(to, p));
          double d = distance_between(p, f.p);
          if (d < best && visible(corner_site(k), f)) best = d;
        }
      }
      if (!(best < kInfinity))
        throw Error("edges " + std::to_string(a) + " and " + std::to_string(b) +
                    " see no path between them: the polygon is not simple (or weakly simple)");
      edge_dist_[a * n + b] = edge_dist_[b * n + a] = best;
    }
  }
}

double Geodesic::source_value(int a, const Source& s, const Point2& p) const {
  if (s.kind == Source::point) return s.weight + distance_between(vertex(s.id), p);
  return distance_between(p, edge_point(a, foot(a, p)));
}

Site Geodesic::source_site(int a, const Source& s, const Point2& p) const {
  if (s.kind == Source::point) return corner_site(s.id);
  return edge_site(a, foot(a, p));
}

void Geodesic::distances_to(const Site& s, std::vector<double>& d, std::vector<Source>& src,
                            std::vector<char>* reflex_visible) const {
  const int n = size();
  const size_t r = reflex_.size();
  std::vector<char> vis(r);
  std::vector<double> leg(r);
  for (size_t i = 0; i < r; ++i) {
    vis[i] = visible(corner_site(reflex_[i]), s);
    leg[i] = distance_between(v_[reflex_[i]], s.p);
  }
  d.assign(n, kInfinity);
  src.assign(n, Source{});
  for (int a = 0; a < n; ++a) {
    double best = kInfinity;
    Source bs;
    const double* g = g_.data() + a * r;
    for (size_t i = 0; i < r; ++i)
      if (vis[i] && g[i] + leg[i] < best) {
        best = g[i] + leg[i];
        bs = Source{Source::point, reflex_[i], g[i]};
      }
    double t = foot(a, s.p);
    Site f = edge_site(a, t);
    double direct = distance_between(f.p, s.p);
    if (direct < best && visible(f, s)) {
      best = direct;
      if (f.corner >= 0) bs = Source{Source::point, f.corner, 0.0};
      else bs = Source{Source::line, a, 0.0};
    }
    d[a] = best;
    src[a] = bs;
  }
  if (reflex_visible) *reflex_visible = std::move(vis);
}

Polyline Geodesic::chain_from(int a, int ri) const {
  const size_t r = reflex_.size();
  std::vector<int> chain;
  for (int i = ri; i >= 0; i = pred_[a * r + i]) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  Polyline out;
  const Point2& first = v_[reflex_[chain.front()]];
  out.push_back(edge_point(a, foot(a, first)));
  for (int i : chain)
    if (v_[reflex_[i]] != out.back()) out.push_back(v_[reflex_[i]]);
  return out;
}

Polyline Geodesic::path_to(int a, const Site& s) const {
  // distances_to() for the one edge a: the last leg starts at a visible reflex corner or at the
  // perpendicular foot on e_a.
  a = wrap(a);
  // A point of e_a itself (a constructed one is only within rounding of its edge).
  if (s.edge == a || s.corner == a || s.corner == wrap(a + 1)) return {s.p};
  const size_t r = reflex_.size();
  const double* g = g_.data() + a * r;
  double best = kInfinity;
  int via = -1;  // index into reflex_, or -1: straight from e_a
  for (size_t i = 0; i < r; ++i) {
    const double d = g[i] + distance_between(v_[reflex_[i]], s.p);
    if (d < best && visible(corner_site(reflex_[i]), s)) {
      best = d;
      via = static_cast<int>(i);
    }
  }
  Site f = edge_site(a, foot(a, s.p));
  Polyline out;
  if (distance_between(f.p, s.p) < best && visible(f, s)) {
    out.push_back(f.p);
  } else if (via >= 0) {
    if (g[via] == 0) out.push_back(v_[reflex_[via]]);
    else out = chain_from(a, via);
  } else {
    return {};
  }
  if (out.back() != s.p) out.push_back(s.p);
  return out;
}

Site Geodesic::locate(const Point2& p) const {
  if (corner_at_.count({p.x(), p.y()})) return Site{p};  // side_ok() knows its wedges
  const int n = size();
  const double eps = 1e-9 * std::max({1.0, std::abs(p.x()), std::abs(p.y())});
  int found = -1;
  for (int e = 0; e < n; ++e) {
    const double* bx = &box_[4 * e];
    if (p.x() < bx[0] - eps || p.x() > bx[2] + eps || p.y() < bx[1] - eps || p.y() > bx[3] + eps) continue;
    const Point2 q = edge_point(e, foot(e, p));
    if (distance_between(p, q) > eps) continue;
    if (found >= 0) return Site{p};  // on a bridge (or at a corner): no single owner
    found = e;
  }
  if (found < 0) return Site{p};
  return edge_site(found, foot(found, p));
}

Polyline Geodesic::path_between_points(const Site& s, const Site& t) const {
  if (visible(s, t)) return s.p == t.p ? Polyline{s.p} : Polyline{s.p, t.p};
  const size_t r = reflex_.size();
  std::vector<double> d(r, kInfinity);
  std::vector<int> pred(r, -1);
  std::vector<char> done(r, 0);
  for (size_t i = 0; i < r; ++i)
    if (visible(corner_site(reflex_[i]), s)) d[i] = distance_between(v_[reflex_[i]], s.p);
  for (size_t it = 0; it < r; ++it) {
    size_t u = r;
    for (size_t i = 0; i < r; ++i)
      if (!done[i] && d[i] < kInfinity && (u == r || d[i] < d[u])) u = i;
    if (u == r) break;
    done[u] = 1;
    for (size_t w = 0; w < r; ++w) {
      const double len = rr_[u * r + w];
      if (!done[w] && len < kInfinity && d[u] + len < d[w]) {
        d[w] = d[u] + len;
        pred[w] = static_cast<int>(u);
      }
    }
  }
  int last = -1;
  double best = kInfinity;
  for (size_t i = 0; i < r; ++i) {
    const double total = d[i] + distance_between(v_[reflex_[i]], t.p);
    if (total < best && visible(corner_site(reflex_[i]), t)) {
      best = total;
      last = static_cast<int>(i);
    }
  }
  if (last < 0) return {};
  Polyline out{t.p};
  for (int i = last; i >= 0; i = pred[i])
    if (v_[reflex_[i]] != out.back()) out.push_back(v_[reflex_[i]]);
  if (out.back() != s.p) out.push_back(s.p);
  std::reverse(out.begin(), out.end());
  return out;
}

Polyline Geodesic::path_between(int a, int b) const {
  const int n = size();
  a = wrap(a);
  b = wrap(b);
  const size_t r = reflex_.size();
  double target = edge_dist_[a * n + b];
  // Rebuild the argmin of the same candidates edge_distance() minimised.
  for (int side = 0; side < 2; ++side) {
    int from = side == 0 ? a : b, to = side == 0 ? b : a;
    for (int k = from; k <= from + 1; ++k) {
      const Point2& p = vertex(k);
      Site f = edge_site(to, foot(to, p));
      if (distance_between(p, f.p) <= target && visible(corner_site(k), f)) {
        Polyline out{p};
        if (f.p != p) out.push_back(f.p);
        if (side == 1) std::reverse(out.begin(), out.end());
        return out;
      }
    }
  }
  size_t best = r;
  double bv = kInfinity;
  for (size_t i = 0; i < r; ++i)
    if (g_[a * r + i] + init_[b * r + i] < bv) {
      bv = g_[a * r + i] + init_[b * r + i];
      best = i;
    }
  if (best == r) return {vertex(a)};
  Polyline out = chain_from(a, static_cast<int>(best));
  Point2 f = edge_point(b, foot(b, v_[reflex_[best]]));
  if (f != out.back()) out.push_back(f);
  return out;
}

}  // namespace gs::sweep
