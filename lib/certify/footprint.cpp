// The cells a UAV may be in and what it sees from all of them (certificate.h, "What a UAV
// guarantees to see").
#include <algorithm>
#include <cmath>

#include "certify/certificate.h"

namespace gs::certify {
namespace {

// Distance from the axis-aligned box [x0, x1] × [y0, y1] to the segment a→b (0 when they meet).
double box_segment_distance(double x0, double x1, double y0, double y1, const Point2& a, const Point2& b) {
  // The segment meets the box: clip it (Liang–Barsky) and see whether anything is left.
  double lo = 0, hi = 1;
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  auto clip = [&](double p, double q) {
    if (p == 0) return q >= 0;
    const double r = q / p;
    if (p < 0) lo = std::max(lo, r);
    else hi = std::min(hi, r);
    return lo <= hi;
  };
  if (clip(-dx, a.x() - x0) && clip(dx, x1 - a.x()) && clip(-dy, a.y() - y0) && clip(dy, y1 - a.y()))
    return 0;
  // Apart: the nearest pair has an end of the segment or a corner of the box in it.
  auto point_box = [&](const Point2& p) {
    const double ex = std::max({x0 - p.x(), 0.0, p.x() - x1});
    const double ey = std::max({y0 - p.y(), 0.0, p.y() - y1});
    return std::hypot(ex, ey);
  };
  const double len2 = dx * dx + dy * dy;
  auto point_segment = [&](double px, double py) {
    double s = len2 > 0 ? ((px - a.x()) * dx + (py - a.y()) * dy) / len2 : 0;
    s = std::clamp(s, 0.0, 1.0);
    return std::hypot(px - (a.x() + s * dx), py - (a.y() + s * dy));
  };
  return std::min({point_box(a), point_box(b), point_segment(x0, y0), point_segment(x0, y1),
                   point_segment(x1, y0), point_segment(x1, y1)});
}

}  // namespace

std::vector<Cell> tube_cells(const GeoTransform& geo, int cols, int rows, const Point2& a, const Point2& b,
                             double tolerance) {
  const double res = geo.resolution;
  const double xmin = std::min(a.x(), b.x()) - tolerance, xmax = std::max(a.x(), b.x()) + tolerance;
  const double ymin = std::min(a.y(), b.y()) - tolerance, ymax = std::max(a.y(), b.y()) + tolerance;
  // One cell more on every side: a point on a cell boundary touches the cell before it too.
  const int c0 = std::max(0, static_cast<int>(std::floor((xmin - geo.origin_x) / res)) - 1);
  const int c1 = std::min(cols - 1, static_cast<int>(std::floor((xmax - geo.origin_x) / res)) + 1);
  const int r0 = std::max(0, static_cast<int>(std::floor((geo.origin_y - ymax) / res)) - 1);
  const int r1 = std::min(rows - 1, static_cast<int>(std::floor((geo.origin_y - ymin) / res)) + 1);
  std::vector<Cell> out;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const double x0 = geo.origin_x + c * res, y1 = geo.origin_y - r * res;
      if (box_segment_distance(x0, x0 + res, y1 - res, y1, a, b) <= tolerance) out.push_back({c, r});
    }
  return out;
}

std::vector<uint32_t> seen_from_all(const visibility::DetectionSets& sets, const std::vector<Cell>& cells) {
  std::vector<uint32_t> out;
  if (cells.empty()) return out;
  const int cols = sets.terrain().height.cols;
  // The sets of the tube's two extreme cells first: their lens is most of what is cut away.
  std::vector<const visibility::DetectionSet*> order;
  order.reserve(cells.size());
  for (const Cell& c : cells) order.push_back(&sets.at(c));
  if (order.size() > 2) std::swap(order[1], order.back());
  std::vector<Cell> candidates = order[0]->cells();
  for (size_t k = 1; k < order.size() && !candidates.empty(); ++k) {
    const visibility::DetectionSet& d = *order[k];
    std::erase_if(candidates, [&](const Cell& x) { return !d.contains(x); });
  }
  out.reserve(candidates.size());
  for (const Cell& x : candidates) out.push_back(static_cast<uint32_t>(x.row) * cols + x.col);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace gs::certify
