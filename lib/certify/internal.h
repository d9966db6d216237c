#pragma once
// Helpers shared by the files of the certify module; not part of its interface.
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/motion.h"
#include "core/parallel.h"

namespace gs::certify::detail {

inline double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  return distance_from_reference(p.x(), p.y(), a.x(), a.y(), b.x(), b.y());  // core/motion.h
}

// Calls f(j) for the row-major index j of each of the up to eight neighbours of cell i in a
// cols × rows grid; stops early when f returns true, and returns whether it did.
template <class F>
bool any_neighbour(uint32_t i, int cols, int rows, F&& f) {
  const int c = static_cast<int>(i % static_cast<uint32_t>(cols)), r = static_cast<int>(i / static_cast<uint32_t>(cols));
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      const int nc = c + dc, nr = r + dr;
      if ((dc || dr) && nc >= 0 && nr >= 0 && nc < cols && nr < rows &&
          f(static_cast<uint32_t>(nr) * static_cast<uint32_t>(cols) + static_cast<uint32_t>(nc)))
        return true;
    }
  return false;
}

}  // namespace gs::certify::detail
