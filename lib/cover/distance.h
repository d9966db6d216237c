#pragma once
// Distances through E for gs-cover's strips beside and between lines (internal to lib/cover).
#include <limits>
#include <vector>

#include "core/raster.h"

namespace gs::cover {

// Distances (metres) over a box of cells; `source[k]` is the index of the nearest source, -1 for
// none. Cells outside the box are at infinity.
struct DistanceField {
  int c0 = 0, r0 = 0, w = 0, h = 0;
  std::vector<double> d;
  std::vector<int> source;
  double at(const Cell& c) const {
    const int x = c.col - c0, y = c.row - r0;
    if (x < 0 || y < 0 || x >= w || y >= h) return std::numeric_limits<double>::infinity();
    return d[static_cast<size_t>(y) * w + x];
  }
  Cell cell(size_t k) const { return Cell{static_cast<int>(k % w) + c0, static_cast<int>(k / w) + r0}; }
};

// Distances through E (8-neighbour steps, metres) from the nearest of `from`, up to `limit`, in
// the box around them that the limit allows; `source[k]` is the index in `from` of the nearest
// (the first listed on ties). Sources outside E are none (a wall is not beside anything).
DistanceField distances_through_e(const Terrain25D& terrain, const std::vector<Cell>& from, double limit);

struct LineCell;
// The cells of a rasterised line, without their arc lengths.
std::vector<Cell> cells_of(const std::vector<LineCell>& line);

// The cells of `cells` inside the bounding box of `around` grown by `margin` cells on every side.
// A source farther than that from every cell of `around` cannot be within margin × resolution of
// any of them through E, so distance fields near `around` need only these (and stay small boxes).
std::vector<Cell> cells_near(const std::vector<Cell>& cells, const std::vector<Cell>& around, int margin);

}  // namespace gs::cover
