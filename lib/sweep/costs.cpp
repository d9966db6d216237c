#include "sweep/costs.h"

#include <algorithm>
#include <cmath>

namespace gs::sweep {
CostModel::CostModel(const Geodesic& geodesic, double sensor_range, int samples_per_edge)
    : geo_(geodesic), range_(sensor_range), samples_per_edge_(std::max(2, samples_per_edge)),
      cache_(geodesic.size()) {}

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

// Bisection between a sample that sees the source and its neighbour that does not: the visible
// part of e_o is one interval, so its end lies between them.
CostModel::Interval CostModel::interval(int o, int i, const Source& s, const EdgeSamples& es,
                                        const std::vector<char>& seen) const {
  auto valid = [&](double t) {
    Site site = geo_.edge_site(o, t);
    if (s.kind == Source::line) {
      double f = geo_.foot(i, site.p);
      if (f <= 0 || f >= 1) return false;
    }
    return geo_.visible(geo_.source_site(i, s, site.p), site);
  };
  const int m = static_cast<int>(es.t.size());
  int first = -1, last = -1;
  for (int k = 0; k < m; ++k)
    if (seen[k]) {
      if (first < 0) first = k;
      last = k;
    }
  Interval iv;
  if (first < 0) return iv;
  auto refine = [&](double in, double out) {
    for (int it = 0; it < 40 && std::abs(in - out) > 1e-12; ++it) {
      double mid = 0.5 * (in + out);
      (valid(mid) ? in : out) = mid;
    }
    return in;
  };
  iv.lo = first == 0 ? 0.0 : refine(es.t[first], es.t[first - 1]);
  iv.hi = last == m - 1 ? 1.0 : refine(es.t[last], es.t[last + 1]);
  return iv;
}

const CostModel::EdgeSamples& CostModel::samples(int o) const {
  o = geo_.wrap(o);
  if (cache_[o]) return *cache_[o];
  auto es = std::make_unique<EdgeSamples>();
  const int n = size();
  const int m = samples_per_edge_;
  es->t.resize(m + 1);
  for (int k = 0; k <= m; ++k) es->t[k] = static_cast<double>(k) / m;
  es->dist.assign((m + 1) * n, kInfinity);
  std::vector<std::vector<Source>> src(m + 1);
  std::vector<std::vector<char>> reflex_seen(m + 1);
  for (int k = 0; k <= m; ++k) {
    std::vector<double> d;
    geo_.distances_to(geo_.edge_site(o, es->t[k]), d, src[k], &reflex_seen[k]);
    std::copy(d.begin(), d.end(), es->dist.begin() + k * n);
  }
  es->sources.resize(n);
  const auto& reflex = geo_.reflex();
  for (int i = 0; i < n; ++i) {
    std::vector<Source> distinct;
    for (int k = 0; k <= m; ++k)
      if (es->dist[k * n + i] < kInfinity &&
          std::find(distinct.begin(), distinct.end(), src[k][i]) == distinct.end())
        distinct.push_back(src[k][i]);
    for (const Source& s : distinct) {
      // Which samples can use this source: for reflex corners the visibility computed above,
      // for the others a fresh test.
      std::vector<char> seen(m + 1, 0);
      auto r = std::find(reflex.begin(), reflex.end(), s.id);
      for (int k = 0; k <= m; ++k) {
        Site site = geo_.edge_site(o, es->t[k]);
        bool ok;
        if (s.kind == Source::point && r != reflex.end()) {
          ok = reflex_seen[k][r - reflex.begin()];
        } else {
          ok = true;
          if (s.kind == Source::line) {
            double f = geo_.foot(i, site.p);
            ok = f > 0 && f < 1;
          }
          ok = ok && geo_.visible(geo_.source_site(i, s, site.p), site);
        }
        seen[k] = ok;
      }
      es->sources[i].push_back({s, interval(o, i, s, *es, seen)});
    }
  }
  cache_[o] = std::move(es);
  return *cache_[o];
}

double CostModel::split_metres(int o, int i, int j, double* t_out) const {
  const EdgeSamples& es = samples(o);
  const int n = size();
  const int m = static_cast<int>(es.t.size());
  double best = kInfinity, best_t = 0;
  for (int k = 0; k < m; ++k) {
    double v = es.dist[k * n + i] + es.dist[k * n + j];
    if (v < best) {
      best = v;
      best_t = es.t[k];
    }
  }
  const Point2 p0 = geo_.vertex(o), p1 = geo_.vertex(o + 1);
  const double len = distance_between(p0, p1);
  const double dx = (p1.x() - p0.x()) / len, dy = (p1.y() - p0.y()) / len;
  // Position along e_o (t) and signed offset from its line, of a corner.
  auto project = [&](const Point2& q, double& t, double& h) {
    t = ((q.x() - p0.x()) * dx + (q.y() - p0.y()) * dy) / len;
    h = (q.x() - p0.x()) * dy - (q.y() - p0.y()) * dx;
  };
  auto value = [&](int e, const Source& s, double t) {
    return geo_.source_value(e, s, geo_.edge_point(o, t));
  };
  for (const auto& a : es.sources[i]) {
    for (const auto& b : es.sources[j]) {
      double lo = std::max(a.valid.lo, b.valid.lo), hi = std::min(a.valid.hi, b.valid.hi);
      if (lo > hi) continue;
      double cand[3] = {lo, hi, lo};
      int nc = 2;
      if (a.source.kind == Source::point && b.source.kind == Source::point) {
        // Mirror one corner across the line of e_o; the straight segment meets the line at the
        // stationary point.
        double ta, ha, tb, hb;
        project(geo_.vertex(a.source.id), ta, ha);
        project(geo_.vertex(b.source.id), tb, hb);
        double w = std::abs(ha) + std::abs(hb);
        cand[nc++] = std::clamp(w > 0 ? ta + (tb - ta) * std::abs(ha) / w : ta, lo, hi);
      } else if (a.source.kind != b.source.kind) {
        // Perpendicular to a line plus distance to a corner: slope of the affine part against
        // the hyperbola's derivative.
        const bool a_line = a.source.kind == Source::line;
        const auto& line = a_line ? a : b;
        const auto& pt = a_line ? b : a;
        const int le = a_line ? i : j;
        double slope = (value(le, line.source, hi) - value(le, line.source, lo)) / std::max(hi - lo, 1e-300);
        double tq, hq;
        project(geo_.vertex(pt.source.id), tq, hq);
        double gamma = -slope / len;
        if (std::abs(gamma) < 1 && hi > lo) {
          double x = gamma * std::abs(hq) / std::sqrt(1 - gamma * gamma);
          cand[nc++] = std::clamp(tq + x / len, lo, hi);
        }
      }
      for (int c = 0; c < nc; ++c) {
        double v = value(i, a.source, cand[c]) + value(j, b.source, cand[c]);
        if (v < best) {
          best = v;
          best_t = cand[c];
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
