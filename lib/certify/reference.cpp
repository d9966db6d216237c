// wave_bound: one wave by the formula, with whole-grid floods (the oracle of the incremental
// engine in certifier.cpp).
#include <cmath>

#include "certify/certificate.h"
#include "certify/internal.h"

namespace gs::certify {

Grid<uint8_t> wave_bound(const visibility::DetectionSets& sets, const Grid<uint8_t>& contaminated,
                         const std::vector<Point2>& hovering, const std::vector<Leg>& flying, double tolerance) {
  const Terrain25D& terrain = sets.terrain();
  const Grid<uint8_t>& e = terrain.reachable;
  const int cols = e.cols, rows = e.rows;
  Grid<uint8_t> during(cols, rows, 0), after(cols, rows, 0);
  auto mark = [](Grid<uint8_t>& g, const std::vector<uint32_t>& cells) {
    for (uint32_t c : cells) g.data[c] = 1;
  };
  for (const Point2& w : hovering) {
    const auto rest = seen_from_all(sets, tube_cells(terrain.geo, cols, rows, w, w, tolerance));
    mark(during, rest);
    mark(after, rest);
  }
  const double longest_useful = 2 * (sets.sensor().sensor_range + tolerance);
  for (const Leg& leg : flying) {
    if (std::hypot(leg.to.x() - leg.from.x(), leg.to.y() - leg.from.y()) <= longest_useful)
      mark(during, seen_from_all(sets, tube_cells(terrain.geo, cols, rows, leg.from, leg.to, tolerance)));
    mark(after, seen_from_all(sets, tube_cells(terrain.geo, cols, rows, leg.to, leg.to, tolerance)));
  }
  // reach(S, E − cover): every cell of E outside `cover` connected to S through such cells.
  auto reach = [&](const Grid<uint8_t>& seeds, const Grid<uint8_t>& cover) {
    Grid<uint8_t> out(cols, rows, 0);
    std::vector<uint32_t> stack;
    for (size_t i = 0; i < seeds.size(); ++i)
      if (seeds.data[i] && e.data[i] && !cover.data[i]) {
        out.data[i] = 1;
        stack.push_back(static_cast<uint32_t>(i));
      }
    while (!stack.empty()) {
      const uint32_t i = stack.back();
      stack.pop_back();
      detail::any_neighbour(i, cols, rows, [&](uint32_t j) {
        if (!out.data[j] && e.data[j] && !cover.data[j]) {
          out.data[j] = 1;
          stack.push_back(j);
        }
        return false;
      });
    }
    return out;
  };
  return reach(reach(contaminated, during), after);
}

}  // namespace gs::certify
