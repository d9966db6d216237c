// DESIGN §3 classification and the reachable free space E.
#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

#include "core/error.h"
#include "core/terrain.h"

namespace gs {
namespace {

// Height rule for one cell: maxΔ over the 5×5 window, avgΔ over the other cells of the 3×3 one.
Terrain height_class(const Grid<float>& h, int c, int r, const MapSpec& spec) {
  const double h0 = h.at(c, r);
  double max_d = 0, sum_d = 0;
  int n3 = 0;
  for (int dr = -2; dr <= 2; ++dr) {
    for (int dc = -2; dc <= 2; ++dc) {
      // A no-data neighbour is left out like one off the raster: its height is unknown, not a cliff.
      if (!h.inside(c + dc, r + dr) || (dc == 0 && dr == 0) || !std::isfinite(h.at(c + dc, r + dr))) continue;
      const double d = std::abs(h.at(c + dc, r + dr) - h0);
      max_d = std::max(max_d, d);
      if (std::abs(dc) <= 1 && std::abs(dr) <= 1) {
        sum_d += d;
        ++n3;
      }
    }
  }
  if (max_d > spec.wall_height) return Terrain::wall;
  const double avg_d = n3 > 0 ? sum_d / n3 : 0.0;
  if (avg_d > spec.flat_height || max_d > 1.5 * spec.flat_height) return Terrain::obstacle;
  return Terrain::free;
}

void apply_mask(const cv::Mat& mask, const MapSpec& spec, Grid<Terrain>& t) {
  if (mask.type() != CV_8UC3 && mask.type() != CV_8UC4)
    throw Error("class mask must be 8-bit RGB or RGBA");
  if (mask.cols != t.cols || mask.rows != t.rows)
    throw Error("class mask is " + std::to_string(mask.cols) + " x " + std::to_string(mask.rows) +
                " but the elevation raster is " + std::to_string(t.cols) + " x " +
                std::to_string(t.rows));
  const int ch = mask.channels();
  const int thr = spec.mask_wall_threshold;
  for (int r = 0; r < t.rows; ++r) {
    const uint8_t* row = mask.ptr<uint8_t>(r);
    for (int c = 0; c < t.cols; ++c) {
      const int a = row[c * ch], g = row[c * ch + 1], b = row[c * ch + 2];
      if (spec.mask_vegetation && a < 120 && g > 200 && b < 120)
        t.at(c, r) = Terrain::vegetation;
      else if (!(a > thr && g > thr && b > thr))
        t.at(c, r) = Terrain::wall;
    }
  }
}

// Grows non-traversable cells by `k` cells (square window); a grown cell takes the strongest
// non-traversable class within reach. Separable max filter: O(cells · k).
void grow(Grid<Terrain>& t, int k) {
  if (k <= 0) return;
  auto blocked = [](Terrain x) { return traversable(x) ? uint8_t{0} : static_cast<uint8_t>(x); };
  Grid<uint8_t> a(t.cols, t.rows), b(t.cols, t.rows);
  for (size_t i = 0; i < t.size(); ++i) a.data[i] = blocked(t.data[i]);
  for (int r = 0; r < t.rows; ++r)
    for (int c = 0; c < t.cols; ++c) {
      uint8_t m = 0;
      for (int d = std::max(0, c - k); d <= std::min(t.cols - 1, c + k); ++d) m = std::max(m, a.at(d, r));
      b.at(c, r) = m;
    }
  for (int r = 0; r < t.rows; ++r)
    for (int c = 0; c < t.cols; ++c) {
      uint8_t m = 0;
      for (int d = std::max(0, r - k); d <= std::min(t.rows - 1, r + k); ++d) m = std::max(m, b.at(c, d));
      if (m != 0 && traversable(t.at(c, r))) t.at(c, r) = static_cast<Terrain>(m);
    }
}

}  // namespace

Grid<Terrain> classify(const Grid<float>& height, const cv::Mat* mask_rgb, const MapSpec& spec) {
  if (height.cols <= 0 || height.rows <= 0) throw Error("elevation raster is empty");
  if (height.size() != static_cast<size_t>(height.cols) * height.rows)
    throw Error("elevation raster data does not match its size");
  Grid<Terrain> t(height.cols, height.rows, Terrain::free);
  if (spec.height_classification) {
    for (int r = 0; r < t.rows; ++r)
      for (int c = 0; c < t.cols; ++c) {
        if (std::isfinite(height.at(c, r))) t.at(c, r) = height_class(height, c, r, spec);
      }
  }
  if (mask_rgb != nullptr && !mask_rgb->empty()) apply_mask(*mask_rgb, spec, t);
  // No data is a wall whatever the height rule or the mask say: nothing is known to be there.
  for (size_t i = 0; i < t.size(); ++i)
    if (!std::isfinite(height.data[i])) t.data[i] = Terrain::wall;
  if (spec.grow_obstacles < 0) throw Error("grow_obstacles must be >= 0");
  if (spec.border < 0) throw Error("border must be >= 0");
  grow(t, spec.grow_obstacles);
  for (int r = 0; r < t.rows; ++r)
    for (int c = 0; c < t.cols; ++c)
      if (r < spec.border || c < spec.border || r >= t.rows - spec.border ||
          c >= t.cols - spec.border)
        t.at(c, r) = Terrain::wall;
  return t;
}

Grid<uint8_t> reachable_free_space(const Grid<Terrain>& terrain, std::optional<Cell> start) {
  Grid<uint8_t> label(terrain.cols, terrain.rows, 0);  // 0 unvisited, 1 kept, 2 other component
  auto flood = [&](Cell s, uint8_t mark) {
    size_t n = 0;
    std::deque<Cell> q{s};
    label[s] = mark;
    while (!q.empty()) {
      const Cell c = q.front();
      q.pop_front();
      ++n;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const Cell d{c.col + dc, c.row + dr};
          if (!terrain.inside(d) || label[d] != 0 || !traversable(terrain[d])) continue;
          label[d] = mark;
          q.push_back(d);
        }
    }
    return n;
  };
  if (start) {
    const std::string where =
        "start cell (" + std::to_string(start->col) + ", " + std::to_string(start->row) + ")";
    if (!terrain.inside(*start))
      throw Error(where + " is off the map (" + std::to_string(terrain.cols) + " x " +
                  std::to_string(terrain.rows) + ")");
    if (terrain[*start] == Terrain::wall) throw Error(where + " is in a wall");
    if (terrain[*start] == Terrain::obstacle) throw Error(where + " is in an obstacle");
    flood(*start, 1);
    return label;
  }
  // Largest component: label all components with 2, remember the largest seed, relabel it.
  size_t best = 0;
  std::optional<Cell> best_seed;
  for (int r = 0; r < terrain.rows; ++r)
    for (int c = 0; c < terrain.cols; ++c)
      if (label.at(c, r) == 0 && traversable(terrain.at(c, r))) {
        const size_t n = flood({c, r}, 2);
        if (n > best) best = n, best_seed = Cell{c, r};
      }
  if (!best_seed) throw Error("no free space: every cell is a wall or an obstacle");
  std::fill(label.data.begin(), label.data.end(), 0);
  flood(*best_seed, 1);
  return label;
}

}  // namespace gs
