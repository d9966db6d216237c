#pragma once
// Internal to gs_simplify: a uniform-grid index over segments for pairwise intersection tests.
#include <cstddef>
#include <functional>
#include <vector>

#include "core/geometry.h"

namespace gs::simplify::detail {

// Two consecutive edges a→b→c that fold back onto each other overlap without crossing, which a
// plain intersection test between neighbours (they share b) cannot see.
inline bool folds_back(const Point2& a, const Point2& b, const Point2& c) {
  return CGAL::orientation(a, b, c) == CGAL::COLLINEAR && (b - a) * (c - b) < 0;
}

class SegmentGrid {
 public:
  explicit SegmentGrid(const std::vector<Segment2>& segments);
  // Calls f(i, j), i < j, once for every pair of segments whose bounding boxes overlap.
  void for_each_candidate_pair(const std::function<void(size_t, size_t)>& f) const;
  // Calls f(i) for every segment whose bounding box may overlap `s` (each at most once).
  void for_each_near(const Segment2& s, const std::function<void(size_t)>& f) const;

 private:
  struct Box {
    double x0, y0, x1, y1;
  };
  int cx(double x) const;
  int cy(double y) const;
  const std::vector<Segment2>& segs_;
  std::vector<Box> boxes_;
  double ox_ = 0, oy_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<size_t>> cells_;
  mutable std::vector<size_t> stamp_;
  mutable size_t query_ = 0;
};

}  // namespace gs::simplify::detail
