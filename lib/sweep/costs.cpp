#include "sweep/costs.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace gs::sweep {
namespace {

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// Roots of c0 + c1·t + c2·t² strictly inside (lo, hi), appended to `out`. A double root (the
// moving leg only touches a vertex) changes nothing on either side and is left out.
void roots_between(double c0, double c1, double c2, double lo, double hi, std::vector<double>& out) {
  auto keep = [&](double t) {
    if (t > lo && t < hi) out.push_back(t);
  };
  if (c2 == 0) {
    if (c1 != 0) keep(-c0 / c1);
    return;
  }
  const double disc = c1 * c1 - 4 * c2 * c0;
  if (disc <= 0) return;
  // The form without cancellation between c1 and the root of the discriminant.
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  keep(q / c2);
  if (q != 0) keep(c0 / q);
}

// Narrows [lo, hi] to where a + b·t ≥ 0; false when nothing is left.
bool clip(double a, double b, double& lo, double& hi) {
  if (b > 0) lo = std::max(lo, -a / b);
  else if (b < 0) hi = std::min(hi, -a / b);
  else if (a < 0) return false;
  return lo <= hi;
}

}  // namespace

CostModel::CostModel(const Geodesic& geodesic, double sensor_range)
    : geo_(geodesic), range_(sensor_range), cache_(geodesic.size()) {
  double area2 = 0;
  for (int k = 0; k < size(); ++k) {
    const Point2 &a = geo_.vertex(k), &b = geo_.vertex(k + 1);
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  orient_ = area2 > 0 ? 1 : -1;
  reflex_.assign(size(), 0);
  for (int c : geo_.reflex()) reflex_[c] = 1;
  // The taut test's directions, fixed per reflex corner and per (edge, corner); (0, 0) where
  // undefined (a corner reached at distance 0, or from its own twin), which disables the test.
  const auto& reflex = geo_.reflex();
  const size_t nr = reflex.size();
  exterior_.assign(2 * nr, 0);
  arrival_.assign(2 * nr * size(), 0);
  auto unit = [](double x, double y, double* out) {
    const double l = std::sqrt(x * x + y * y);
    if (l > 0) out[0] = x / l, out[1] = y / l;
  };
  for (size_t r = 0; r < nr; ++r) {
    const int c = reflex[r];
    const Point2 &cv = geo_.vertex(c), &cp = geo_.vertex(c - 1), &cn = geo_.vertex(c + 1);
    const double lp = distance_between(cv, cp), ln = distance_between(cv, cn);
    unit((cp.x() - cv.x()) / lp + (cn.x() - cv.x()) / ln, (cp.y() - cv.y()) / lp + (cn.y() - cv.y()) / ln,
         &exterior_[2 * r]);
    for (int i = 0; i < size(); ++i) {
      if (!(geo_.edge_to_reflex(i, static_cast<int>(r)) < kInfinity)) continue;
      const int before = geo_.reflex_before(i, static_cast<int>(r));
      const Point2 q = before >= 0 ? geo_.vertex(reflex[before]) : geo_.edge_point(i, geo_.foot(i, cv));
      unit(cv.x() - q.x(), cv.y() - q.y(), &arrival_[2 * (i * nr + r)]);
    }
  }
}

double CostModel::block(int i, int j) const {
  i = geo_.wrap(i);
  j = geo_.wrap(j);
  if (i == j || geo_.wrap(i + 1) == j) return 0;
  return cost_of_length(geo_.edge_distance(i, j));
}

double CostModel::distance_to_edge_point(int i, int o, double t) const {
  std::vector<double> d;
  std::vector<Source> s;
  geo_.distances_to(geo_.edge_site(o, t), d, s);
  return d[geo_.wrap(i)];
}

CostModel::EdgeCache& CostModel::cache(int o) const {
  auto& c = cache_[o];
  if (!c) {
    c = std::make_unique<EdgeCache>();
    c->corner.resize(size());
    c->from.resize(size());
    std::vector<Source> unused;
    geo_.distances_to(geo_.corner_site(o), c->at_start, unused);
    geo_.distances_to(geo_.corner_site(o + 1), c->at_end, unused);
  }
  return *c;
}

// Parameters of e_o in [lo, hi] where the leg from `end` to the point of e_o is visible, as
// closed spans. The leg's ends move linearly with t, so it passes a vertex v where
// cross(A(t) − v, P(t) − v) = 0, a quadratic; between consecutive such parameters (and the ones
// where an end crosses the other end's edge line, which visible()'s side tests read) nothing the
// leg meets changes, so one test per piece decides it. Isolated visible parameters are dropped:
// g is continuous, so they cannot hold a smaller value than their surroundings.
std::vector<CostModel::Span> CostModel::visible_spans(int o, const LegEnd& end, double lo, double hi) const {
  std::vector<Span> out;
  if (!(lo < hi)) return out;
  const Point2 &p0 = geo_.vertex(o), &p1 = geo_.vertex(o + 1);
  const double px = p0.x(), py = p0.y(), dpx = p1.x() - px, dpy = p1.y() - py;
  double ax, ay, dax = 0, day = 0, ex = 0, ey = 0;
  if (end.corner >= 0) {
    ax = geo_.vertex(end.corner).x();
    ay = geo_.vertex(end.corner).y();
  } else {
    const Point2 &e0 = geo_.vertex(end.edge), &e1 = geo_.vertex(end.edge + 1);
    ex = e1.x() - e0.x();
    ey = e1.y() - e0.y();
    ax = e0.x() + end.s0 * ex;
    ay = e0.y() + end.s0 * ey;
    dax = end.s1 * ex;
    day = end.s1 * ey;
  }
  const double xs[4] = {px + lo * dpx, px + hi * dpx, ax + lo * dax, ax + hi * dax};
  const double ys[4] = {py + lo * dpy, py + hi * dpy, ay + lo * day, ay + hi * day};
  const double xmin = *std::min_element(xs, xs + 4), xmax = *std::max_element(xs, xs + 4);
  const double ymin = *std::min_element(ys, ys + 4), ymax = *std::max_element(ys, ys + 4);
  const double pad = 1e-9 * (1 + (xmax - xmin) + (ymax - ymin) + std::abs(xmax) + std::abs(ymax));
  const double len_o = std::hypot(dpx, dpy);
  std::vector<double> cuts{lo, hi};
  for (int k = 0; k < size(); ++k) {
    const Point2& v = geo_.vertex(k);
    // A corner's own edge lines bound its wedge wherever they meet e_o, inside the swept
    // region or not.
    const bool own = end.corner >= 0 && (k == geo_.wrap(end.corner - 1) || k == geo_.wrap(end.corner + 1));
    if (!own && (v.x() < xmin - pad || v.x() > xmax + pad || v.y() < ymin - pad || v.y() > ymax + pad)) continue;
    const double ux = ax - v.x(), uy = ay - v.y(), wx = px - v.x(), wy = py - v.y();
    const size_t first = cuts.size();
    roots_between(cross(ux, uy, wx, wy), cross(ux, uy, dpx, dpy) + cross(dax, day, wx, wy),
                  cross(dax, day, dpx, dpy), lo, hi, cuts);
    if (!own) {
      // Only a vertex between the leg's ends can cut it.
      cuts.erase(std::remove_if(cuts.begin() + first, cuts.end(),
                                [&](double t) {
                                  const double u1 = ux + t * dax, u2 = uy + t * day;
                                  const double w1 = wx + t * dpx, w2 = wy + t * dpy;
                                  return u1 * w1 + u2 * w2 > 1e-9 * (u1 * u1 + u2 * u2 + w1 * w1 + w2 * w2);
                                }),
                 cuts.end());
    }
    // A vertex on the line of e_o (a bridge end, a collinear corner) meets a leg lying along it
    // for a whole range of t, which the quadratic cannot see.
    if (std::abs(cross(dpx, dpy, -wx, -wy)) <= pad * len_o) {
      const double t = ((v.x() - px) * dpx + (v.y() - py) * dpy) / (len_o * len_o);
      if (t > lo && t < hi) cuts.push_back(t);
    }
  }
  if (end.edge >= 0) {
    const Point2& e0 = geo_.vertex(end.edge);
    roots_between(cross(dpx, dpy, ax - px, ay - py), cross(dpx, dpy, dax, day), 0, lo, hi, cuts);
    roots_between(cross(ex, ey, px - e0.x(), py - e0.y()), cross(ex, ey, dpx, dpy), 0, lo, hi, cuts);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
    const Site far = end.corner >= 0 ? geo_.corner_site(end.corner) : geo_.edge_site(end.edge, end.s0 + end.s1 * mid);
    if (!geo_.visible(far, geo_.edge_site(o, mid))) continue;
    if (!out.empty() && out.back().hi == cuts[k]) out.back().hi = cuts[k + 1];
    else out.push_back({cuts[k], cuts[k + 1]});
  }
  return out;
}

const std::vector<CostModel::Span>& CostModel::corner_spans(int o, int c) const {
  c = geo_.wrap(c);
  auto& slot = cache(o).corner[c];
  if (slot) return *slot;
  // From an end of e_o's bridge twin the leg runs along the bridge to the other side: visible()
  // cannot tell (the constructed point is within rounding of both sides), so say it here.
  const int twin = geo_.bridge_twin(o);
  const bool across = twin >= 0 && (c == twin || c == geo_.wrap(twin + 1)) && c != o && c != geo_.wrap(o + 1);
  slot = std::make_unique<std::vector<Span>>(across ? std::vector<Span>{} : visible_spans(o, LegEnd{c}, 0, 1));
  return *slot;
}

const std::vector<CostModel::Candidate>& CostModel::candidates(int o, int i) const {
  auto& slot = cache(o).from[i];
  if (slot) return *slot;
  slot = std::make_unique<std::vector<Candidate>>();
  auto& list = *slot;
  if (i == o) {
    list.push_back({Source{Source::line, i, 0}, {{0, 1}}});
    return list;
  }
  // A source valid on `spans` ∩ (union of the ranges, each given only if non-empty).
  auto add = [&](const Source& s, const std::vector<Span>& spans, std::initializer_list<Span> ranges) {
    Candidate c{s, {}};
    for (const Span& sp : spans)
      for (const Span& r : ranges) {
        const double lo = std::max(sp.lo, r.lo), hi = std::min(sp.hi, r.hi);
        if (r.lo <= r.hi && lo <= hi) c.spans.push_back({lo, hi});
      }
    if (!c.spans.empty()) list.push_back(std::move(c));
  };
  const Point2 &p0 = geo_.vertex(o), &p1 = geo_.vertex(o + 1);
  const double dpx = p1.x() - p0.x(), dpy = p1.y() - p0.y();
  const Point2 &a = geo_.vertex(i), &b = geo_.vertex(i + 1);
  const double ex = b.x() - a.x(), ey = b.y() - a.y(), ee = ex * ex + ey * ey;
  // Unclamped foot parameter on e_i of the point of e_o at t: s0 + s1·t.
  const double s0 = ((p0.x() - a.x()) * ex + (p0.y() - a.y()) * ey) / ee, s1 = (dpx * ex + dpy * ey) / ee;
  // Unclamped signed distance from the line of e_i, positive inside: h0 + h1·t.
  const double el = std::sqrt(ee);
  const double h0 = orient_ * cross(ex, ey, p0.x() - a.x(), p0.y() - a.y()) / el, h1 = orient_ * cross(ex, ey, dpx, dpy) / el;
  // Straight from e_i: perpendicular where the foot is inside e_i, else from an end corner. A
  // reflex end corner also starts the geodesic to points behind the line of e_i (round it; a
  // convex end sees none of them, except rounding across a bridge); in front of it with the foot
  // inside, sliding the start along e_i shortens the leg. The ranges overlap by a hair: an extra
  // candidate is a real path, a gap could lose the minimum.
  constexpr double slack = 1e-9;
  const double tol = slack * (1 + std::abs(h0) + std::abs(h1));
  Span behind{0, 1};
  if (!clip(tol - h0, -h1, behind.lo, behind.hi)) behind = {1, 0};
  Span at_start{0, 1}, at_end{0, 1}, inside{0, 1};
  if (!clip(slack - s0, -s1, at_start.lo, at_start.hi)) at_start = {1, 0};
  if (!clip(s0 - 1 + slack, s1, at_end.lo, at_end.hi)) at_end = {1, 0};
  for (int c : {i, geo_.wrap(i + 1)}) {
    const Span clamped = c == i ? at_start : at_end, round = reflex_[c] ? behind : Span{1, 0};
    if (clamped.lo <= clamped.hi || round.lo <= round.hi)
      add(Source{Source::point, c, 0}, corner_spans(o, c), {clamped, round});
  }
  // The foot stays strictly inside e_i (the end corners cover the rest), so the leg's far end is
  // always e_i's own point, never a corner shared with a bridge's other side; across a bridge
  // the perpendicular has length zero and crosses it.
  if (geo_.bridge_twin(i) != o && clip(s0 - slack, s1, inside.lo, inside.hi) &&
      clip(1 - slack - s0, -s1, inside.lo, inside.hi))
    add(Source{Source::line, i, 0}, visible_spans(o, LegEnd{-1, i, s0, s1}, inside.lo, inside.hi), {{0, 1}});
  // Via a reflex corner c, only where the path turns round c: the last leg between the
  // extension of the leg that arrives at c and c's exterior wedge (else moving the turn off c
  // shortens it, so c is not the last corner of the geodesic there). Ties between geodesics to
  // c do not matter: each is shortest, so each is taut wherever the other is.
  const auto& reflex = geo_.reflex();
  for (size_t r = 0; r < reflex.size(); ++r) {
    const double w = geo_.edge_to_reflex(i, static_cast<int>(r));
    const int c = reflex[r];
    if (!(w < kInfinity) || (w == 0 && (c == i || c == geo_.wrap(i + 1)))) continue;
    const Point2& cv = geo_.vertex(c);
    const double ux = arrival_[2 * (i * reflex.size() + r)], uy = arrival_[2 * (i * reflex.size() + r) + 1];
    const double mx = exterior_[2 * r], my = exterior_[2 * r + 1];
    const double turn = cross(mx, my, ux, uy);
    double lo = 0, hi = 1;
    if (turn != 0) {
      const double sigma = turn > 0 ? 1 : -1;
      const double wx = p0.x() - cv.x(), wy = p0.y() - cv.y();
      const double tol = 1e-9 * (std::abs(wx) + std::abs(wy) + std::abs(dpx) + std::abs(dpy));
      if (!clip(sigma * cross(mx, my, wx, wy) + tol, sigma * cross(mx, my, dpx, dpy), lo, hi) ||
          !clip(sigma * cross(wx, wy, ux, uy) + tol, sigma * cross(dpx, dpy, ux, uy), lo, hi))
        continue;
    }
    add(Source{Source::point, c, w}, corner_spans(o, c), {{lo, hi}});
  }
  return list;
}

double CostModel::split_metres(int o, int i, int j, double* t_out) const {
  const EdgeCache& ec = cache(o);
  double best = ec.at_start[i] + ec.at_start[j], best_t = 0;
  if (ec.at_end[i] + ec.at_end[j] < best) {
    best = ec.at_end[i] + ec.at_end[j];
    best_t = 1;
  }
  const auto& from_i = candidates(o, i);
  const auto& from_j = candidates(o, j);
  const Point2 p0 = geo_.vertex(o), p1 = geo_.vertex(o + 1);
  const double len = distance_between(p0, p1);
  const double dx = (p1.x() - p0.x()) / len, dy = (p1.y() - p0.y()) / len;
  // Position along e_o (t) and signed offset from its line, of a corner.
  auto project = [&](const Point2& q, double& t, double& h) {
    t = ((q.x() - p0.x()) * dx + (q.y() - p0.y()) * dy) / len;
    h = (q.x() - p0.x()) * dy - (q.y() - p0.y()) * dx;
  };
  // Rate of change per unit t of the distance to the line of e_e, on the side the point at
  // `t` is on.
  auto line_slope = [&](int e, double t) {
    const Point2 &a = geo_.vertex(e), &b = geo_.vertex(e + 1);
    const double ex = b.x() - a.x(), ey = b.y() - a.y();
    const Point2 p = geo_.edge_point(o, t);
    const double side = cross(ex, ey, p.x() - a.x(), p.y() - a.y()) >= 0 ? 1 : -1;
    return side * cross(ex, ey, dx * len, dy * len) / std::hypot(ex, ey);
  };
  auto value = [&](int e, const Source& s, double t) { return geo_.source_value(e, s, geo_.edge_point(o, t)); };
  for (const Candidate& a : from_i) {
    for (const Candidate& b : from_j) {
      for (const Span& sa : a.spans) {
        for (const Span& sb : b.spans) {
          const double lo = std::max(sa.lo, sb.lo), hi = std::min(sa.hi, sb.hi);
          if (lo > hi) continue;
          // Both values are convex in t here: the minimum is at an end or where the
          // derivative of the sum vanishes.
          double cand[3] = {lo, hi, lo};
          int nc = 2;
          if (a.source.kind == Source::point && b.source.kind == Source::point) {
            // Mirror one corner across the line of e_o; the straight segment meets the line at
            // the stationary point.
            double ta, ha, tb, hb;
            project(geo_.vertex(a.source.id), ta, ha);
            project(geo_.vertex(b.source.id), tb, hb);
            const double w = std::abs(ha) + std::abs(hb);
            cand[nc++] = std::clamp(w > 0 ? ta + (tb - ta) * std::abs(ha) / w : ta, lo, hi);
          } else if (a.source.kind != b.source.kind && hi > lo) {
            // Perpendicular to a line plus distance to a corner: the line's slope against the
            // hyperbola's derivative.
            const bool a_line = a.source.kind == Source::line;
            const Candidate& pt = a_line ? b : a;
            const double gamma = -line_slope(a_line ? i : j, 0.5 * (lo + hi)) / len;
            double tq, hq;
            project(geo_.vertex(pt.source.id), tq, hq);
            if (std::abs(gamma) < 1) {
              const double x = gamma * std::abs(hq) / std::sqrt(1 - gamma * gamma);
              cand[nc++] = std::clamp(tq + x / len, lo, hi);
            }
          }
          for (int c = 0; c < nc; ++c) {
            const double v = value(i, a.source, cand[c]) + value(j, b.source, cand[c]);
            if (v < best) {
              best = v;
              best_t = cand[c];
            }
          }
        }
      }
    }
  }
  if (t_out) *t_out = best_t;
  return best;
}

double CostModel::split(int o, int i, int j, Point2* where, double* t) const {
  double tt = 0;
  double metres = split_metres(geo_.wrap(o), geo_.wrap(i), geo_.wrap(j), &tt);
  if (where) *where = geo_.edge_point(o, tt);
  if (t) *t = tt;
  // A split line is a path from e_i to e_j, so it can never undercut the blocking line; clamp
  // away rounding so that μ ≥ B always holds exactly.
  double c = cost_of_length(metres);
  return std::max(c, block(i, j));
}

}  // namespace gs::sweep
