#include "sweep/motion.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace gs::sweep {
namespace {

double dist(const Point2& a, const Point2& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

double point_segment(const Point2& p, const Point2& a, const Point2& b) {
  double dx = b.x() - a.x(), dy = b.y() - a.y(), l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? std::clamp(((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x() - a.x() - t * dx, p.y() - a.y() - t * dy);
}

double point_polyline(const Point2& p, const Polyline& l) {
  if (l.size() == 1) return dist(p, l[0]);
  double best = kInfinity;
  for (size_t i = 0; i + 1 < l.size(); ++i) best = std::min(best, point_segment(p, l[i], l[i + 1]));
  return best;
}

double directed(const Polyline& a, const Polyline& b, double spacing) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, point_polyline(a[i], b));
    if (i + 1 == a.size()) break;
    int m = static_cast<int>(std::ceil(dist(a[i], a[i + 1]) / spacing));
    for (int k = 1; k < m; ++k) {
      double t = static_cast<double>(k) / m;
      Point2 p(a[i].x() + t * (a[i + 1].x() - a[i].x()), a[i].y() + t * (a[i + 1].y() - a[i].y()));
      worst = std::max(worst, point_polyline(p, b));
    }
  }
  return worst;
}

Polyline join(Polyline first, const Polyline& second_reversed) {
  for (auto it = second_reversed.rbegin(); it != second_reversed.rend(); ++it)
    if (first.empty() || *it != first.back()) first.push_back(*it);
  return first;
}

// Samples a continuous family of lines at parameters 0 = t_0 < … < t_m = 1 such that neighbours
// are within delta; halving until they are (the family is continuous, so this ends).
std::vector<std::pair<double, Polyline>> discretise(const std::function<Polyline(double)>& line, double delta) {
  std::vector<std::pair<double, Polyline>> out{{0.0, line(0)}};
  double t = 0, dt = 0.25;
  const double spacing = delta / 8;
  while (t < 1) {
    double next = std::min(1.0, t + dt);
    Polyline l = line(next);
    // A family that jumps (a geodesic switching sides of a reflex corner) would otherwise halve
    // forever; below 1e-4 of the move the jump is accepted and shows up in the invariant tests.
    if (hausdorff(out.back().second, l, spacing) > delta && next - t > 1e-4) {
      dt *= 0.5;
      continue;
    }
    out.push_back({next, std::move(l)});
    t = next;
    dt = std::min(dt * 2, 0.25);
  }
  return out;
}

}  // namespace

double hausdorff(const Polyline& a, const Polyline& b, double spacing) {
  return std::max(directed(a, b, spacing), directed(b, a, spacing));
}

double polyline_length(const Polyline& l) {
  double s = 0;
  for (size_t i = 0; i + 1 < l.size(); ++i) s += dist(l[i], l[i + 1]);
  return s;
}

std::vector<SweepStep> sweep_motion(const CostModel& costs, int root, const std::vector<SplitEvent>& events,
                                    double delta) {
  const Geodesic& geo = costs.geodesic();
  std::vector<SweepStep> steps;
  // Waiting lines, one per non-empty gap, keyed by the gap's first edge.
  std::map<int, Polyline> waiting;
  auto emit = [&](int event, const std::vector<Polyline>& moving) {
    SweepStep s;
    s.event = event;
    for (const auto& [gap, l] : waiting) s.lines.push_back({l, costs.cost_of_length(polyline_length(l))});
    for (const auto& l : moving) s.lines.push_back({l, costs.cost_of_length(polyline_length(l))});
    steps.push_back(std::move(s));
  };
  for (size_t ei = 0; ei < events.size(); ++ei) {
    const SplitEvent& e = events[ei];
    const int a = e.left, b = e.right, o = e.edge;
    double tp = geo.foot(o, e.split_point);
    Site ps = geo.edge_site(o, tp);
    Polyline start;
    if (a == b) {
      // The root's zero-length line sits where the geodesic to the split point leaves e_root.
      start = {geo.path_to(root, ps).front()};
    } else {
      start = waiting.at(a);
      waiting.erase(a);
    }
    // q(t) runs from the point of the old line nearest to p (that p sees) straight to p; if p sees
    // none of it, q follows the geodesic from e_a to p instead.
    Polyline track;
    {
      Point2 best = start.front();
      double bd = kInfinity;
      const int samples = 64;
      // The ends of the old line lie on e_a and e_b; a free point there could see out of P, so
      // only its inner points are candidates (a one-point root line has none: geodesic track).
      for (size_t i = 0; i + 1 < start.size(); ++i) {
        const Point2& u = start[i];
        const Point2& w = start[i + 1];
        for (int k = i == 0 ? 1 : 0; k <= (i + 2 == start.size() ? samples - 1 : samples); ++k) {
          double t = static_cast<double>(k) / samples;
          Point2 q(u.x() + t * (w.x() - u.x()), u.y() + t * (w.y() - u.y()));
          double d = dist(q, ps.p);
          if (d < bd && geo.visible(Site{q}, ps)) {
            bd = d;
            best = q;
          }
        }
      }
      track = bd < kInfinity ? Polyline{best, ps.p} : geo.path_to(a, ps);
    }
    const double track_len = polyline_length(track);
    auto q_at = [&](double t) {
      double want = t * track_len;
      for (size_t i = 0; i + 1 < track.size(); ++i) {
        double l = dist(track[i], track[i + 1]);
        if (want <= l || i + 2 == track.size()) {
          double s = l > 0 ? std::min(1.0, want / l) : 0;
          return Point2(track[i].x() + s * (track[i + 1].x() - track[i].x()),
                        track[i].y() + s * (track[i + 1].y() - track[i].y()));
        }
        want -= l;
      }
      return track.back();
    };
    auto pushing = [&](double t) {
      if (t >= 1) return join(geo.path_to(a, ps), geo.path_to(b, ps));
      if (t <= 0) return start;
      Site q{q_at(t)};
      return join(geo.path_to(a, q), geo.path_to(b, q));
    };
    auto moving = discretise(pushing, delta);
    for (size_t k = 1; k < moving.size(); ++k) emit(static_cast<int>(ei), {moving[k].second});
    // Relaxation: the end on e_o slides along e_o to where the shortest lines touch it.
    auto relax_target = [&](int from) {
      Polyline l = geo.path_between(from, o);
      return geo.foot(o, l.back());  // path_between runs from e_from to e_o
    };
    const bool left_gap = geo.wrap(a + 1) != o, right_gap = geo.wrap(o + 1) != b;
    const double ta = relax_target(a), tb = relax_target(b);
    auto relaxing = [&](double t) {
      Polyline la = geo.path_to(a, geo.edge_site(o, tp + t * (ta - tp)));
      Polyline lb = geo.path_to(b, geo.edge_site(o, tp + t * (tb - tp)));
      // Both halves as one polyline through e_o keeps the Hausdorff test over the whole move.
      return join(la, lb);
    };
    auto relax = discretise(relaxing, delta);
    for (size_t k = 1; k < relax.size(); ++k) {
      std::vector<Polyline> halves;
      const double t = relax[k].first;
      if (left_gap) halves.push_back(geo.path_to(a, geo.edge_site(o, tp + t * (ta - tp))));
      if (right_gap) {
        Polyline lb = geo.path_to(b, geo.edge_site(o, tp + t * (tb - tp)));
        std::reverse(lb.begin(), lb.end());
        halves.push_back(lb);
      }
      emit(static_cast<int>(ei), halves);
    }
    if (left_gap) waiting[a] = geo.path_between(a, o);
    if (right_gap) waiting[o] = geo.path_between(o, b);
  }
  emit(-1, {});
  return steps;
}

}  // namespace gs::sweep
