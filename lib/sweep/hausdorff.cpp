#include "sweep/hausdorff.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs::sweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double point_segment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y(), l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x() - a.x() - t * dx, p.y() - a.y() - t * dy);
}

bool zero_length(const Polyline& l) {
  for (size_t i = 1; i < l.size(); ++i)
    if (l[i] != l[0]) return false;
  return true;
}

// Distances from p to each segment (or point) of B, in a fixed order.
void per_target(const Point2& p, const std::vector<const Polyline*>& b, std::vector<double>& out) {
  out.clear();
  for (const Polyline* l : b) {
    if (l->size() == 1) out.push_back(std::hypot(p.x() - (*l)[0].x(), p.y() - (*l)[0].y()));
    for (size_t i = 0; i + 1 < l->size(); ++i) out.push_back(point_segment(p, (*l)[i], (*l)[i + 1]));
  }
}

// Branch and bound of f = d(·, B) = min_j f_j over the segment u–w; updates the running bounds.
// On an interval I with end values f(x0), f(x1) two bounds hold: f is 1-Lipschitz, so
// max_I f ≤ (f(x0) + f(x1) + |I|) / 2; and each f_j (distance to one segment) is convex along I,
// so max_I f ≤ max_I f_j = max(f_j(x0), f_j(x1)) for every j. The second is exact where one
// segment is nearest throughout (parallel lines), the first where the nearest segment changes.
void segment_bound(const Point2& u, const Point2& w, const std::vector<const Polyline*>& b, double tolerance,
                   DistanceBound& out) {
  const double length = std::hypot(w.x() - u.x(), w.y() - u.y());
  struct End { double t; std::vector<double> f; double min; };
  auto end_at = [&](double t) {
    End e{t, {}, kInf};
    per_target(lerp(u, w, t), b, e.f);
    for (double v : e.f) e.min = std::min(e.min, v);
    out.lower = std::max(out.lower, e.min);
    return e;
  };
  std::vector<std::pair<End, End>> stack;
  stack.emplace_back(end_at(0), end_at(1));
  while (!stack.empty()) {
    auto [e0, e1] = std::move(stack.back());
    stack.pop_back();
    const double span = (e1.t - e0.t) * length;
    double bound = 0.5 * (e0.min + e1.min + span);
    for (size_t j = 0; j < e0.f.size(); ++j) bound = std::min(bound, std::max(e0.f[j], e1.f[j]));
    // Bounds within tolerance of the best value seen are settled; the last split is at rounding
    // level.
    if (bound <= out.lower + tolerance || span < 1e-12) {
      out.upper = std::max(out.upper, bound);
      continue;
    }
    End mid = end_at(0.5 * (e0.t + e1.t));
    stack.emplace_back(e0, mid);
    stack.emplace_back(std::move(mid), std::move(e1));
  }
}

}  // namespace

double point_to_lines(const Point2& p, const std::vector<const Polyline*>& lines) {
  double best = kInf;
  for (const Polyline* l : lines) {
    if (l->size() == 1) best = std::min(best, std::hypot(p.x() - (*l)[0].x(), p.y() - (*l)[0].y()));
    for (size_t i = 0; i + 1 < l->size(); ++i) best = std::min(best, point_segment(p, (*l)[i], (*l)[i + 1]));
  }
  return best;
}

DistanceBound directed_hausdorff(const Polyline& a, const std::vector<const Polyline*>& b, double tolerance) {
  DistanceBound out;
  if (a.empty()) return out;
  if (b.empty()) return {kInf, kInf};
  if (a.size() == 1) {
    out.lower = out.upper = point_to_lines(a[0], b);
    return out;
  }
  for (size_t i = 0; i + 1 < a.size(); ++i) segment_bound(a[i], a[i + 1], b, tolerance, out);
  out.upper = std::max(out.upper, out.lower);
  return out;
}

DistanceBound hausdorff_bound(const Polyline& a, const Polyline& b, double tolerance) {
  DistanceBound ab = directed_hausdorff(a, {&b}, tolerance), ba = directed_hausdorff(b, {&a}, tolerance);
  return {std::max(ab.lower, ba.lower), std::max(ab.upper, ba.upper)};
}

DistanceBound configuration_distance(const std::vector<Polyline>& before, const std::vector<Polyline>& after,
                                     double tolerance) {
  std::vector<const Polyline*> all_before, all_after;
  for (const auto& l : before) all_before.push_back(&l);
  for (const auto& l : after) all_after.push_back(&l);
  DistanceBound out;
  auto side = [&](const std::vector<Polyline>& from, const std::vector<const Polyline*>& to) {
    for (const auto& l : from) {
      if (zero_length(l)) continue;
      DistanceBound d = directed_hausdorff(l, to, tolerance);
      out.lower = std::max(out.lower, d.lower);
      out.upper = std::max(out.upper, d.upper);
    }
  };
  side(before, all_after);
  side(after, all_before);
  return out;
}

}  // namespace gs::sweep
