#pragma once
// Helpers shared by the files of the certify module; not part of its interface.
#include <algorithm>
#include <cstdint>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "core/geometry.h"
#include "core/motion.h"

namespace gs::certify::detail {

inline double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  return distance_from_reference(p.x(), p.y(), a.x(), a.y(), b.x(), b.y());  // core/motion.h
}

// Runs f(0) .. f(count - 1) on `threads` threads (0: one per core).
template <class F>
void parallel_for(size_t count, int threads, F&& f) {
  const size_t workers = std::min<size_t>(count, threads > 0 ? static_cast<size_t>(threads)
                                                             : std::max(1u, std::thread::hardware_concurrency()));
  if (workers <= 1) {
    for (size_t i = 0; i < count; ++i) f(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  for (size_t w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (size_t i = next++; i < count; i = next++) f(i);
    });
  for (auto& t : pool) t.join();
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
