#include "simplify/segments.h"

#include <algorithm>
#include <cmath>

namespace gs::simplify::detail {

SegmentGrid::SegmentGrid(const std::vector<Segment2>& segments) : segs_(segments) {
  boxes_.reserve(segs_.size());
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300, len = 0;
  for (const Segment2& s : segs_) {
    const Box b{std::min(s.source().x(), s.target().x()), std::min(s.source().y(), s.target().y()),
                std::max(s.source().x(), s.target().x()), std::max(s.source().y(), s.target().y())};
    boxes_.push_back(b);
    x0 = std::min(x0, b.x0), y0 = std::min(y0, b.y0), x1 = std::max(x1, b.x1), y1 = std::max(y1, b.y1);
    len += std::hypot(b.x1 - b.x0, b.y1 - b.y0);
  }
  stamp_.assign(segs_.size(), 0);
  if (segs_.empty()) return;
  const double w = std::max(x1 - x0, 1e-9), h = std::max(y1 - y0, 1e-9);
  // Cells about twice the mean segment length, at most ~4 cells per segment.
  cell_ = std::max(2 * len / segs_.size(), std::sqrt(w * h / (4.0 * segs_.size())));
  cell_ = std::max(cell_, 1e-9);
  ox_ = x0, oy_ = y0;
  nx_ = std::max(1, static_cast<int>(w / cell_) + 1);
  ny_ = std::max(1, static_cast<int>(h / cell_) + 1);
  cells_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (size_t i = 0; i < segs_.size(); ++i) {
    const Box& b = boxes_[i];
    for (int y = cy(b.y0); y <= cy(b.y1); ++y)
      for (int x = cx(b.x0); x <= cx(b.x1); ++x) cells_[static_cast<size_t>(y) * nx_ + x].push_back(i);
  }
}

int SegmentGrid::cx(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - ox_) / cell_)), 0, nx_ - 1);
}
int SegmentGrid::cy(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - oy_) / cell_)), 0, ny_ - 1);
}

void SegmentGrid::for_each_candidate_pair(const std::function<void(size_t, size_t)>& f) const {
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) {
      const auto& c = cells_[static_cast<size_t>(y) * nx_ + x];
      for (size_t a = 0; a < c.size(); ++a)
        for (size_t b = a + 1; b < c.size(); ++b) {
          const Box& p = boxes_[c[a]];
          const Box& q = boxes_[c[b]];
          if (p.x1 < q.x0 || q.x1 < p.x0 || p.y1 < q.y0 || q.y1 < p.y0) continue;
          // Report the pair only in the cell holding the lower-left corner of the overlap.
          if (cx(std::max(p.x0, q.x0)) != x || cy(std::max(p.y0, q.y0)) != y) continue;
          f(std::min(c[a], c[b]), std::max(c[a], c[b]));
        }
    }
}

void SegmentGrid::for_each_near(const Segment2& s, const std::function<void(size_t)>& f) const {
  if (segs_.empty()) return;
  ++query_;
  const double x0 = std::min(s.source().x(), s.target().x()), x1 = std::max(s.source().x(), s.target().x());
  const double y0 = std::min(s.source().y(), s.target().y()), y1 = std::max(s.source().y(), s.target().y());
  for (int y = cy(y0); y <= cy(y1); ++y)
    for (int x = cx(x0); x <= cx(x1); ++x)
      for (size_t i : cells_[static_cast<size_t>(y) * nx_ + x]) {
        if (stamp_[i] == query_) continue;
        stamp_[i] = query_;
        const Box& b = boxes_[i];
        if (b.x1 < x0 || x1 < b.x0 || b.y1 < y0 || y1 < b.y0) continue;
        f(i);
      }
}

}  // namespace gs::simplify::detail
