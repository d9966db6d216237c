// The strips gs-cover must see beside and between lines: the band, what line ends and whole lines
// passed over between two steps (cover/cover.h), and the distances through E they are measured in.
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>
#include <utility>

#include "cover/cover.h"
#include "cover/distance.h"

namespace gs::cover {

DistanceField distances_through_e(const Terrain25D& terrain, const std::vector<Cell>& from, double limit) {
  const Grid<uint8_t>& e = terrain.reachable;
  const double res = terrain.geo.resolution;
  const int reach = static_cast<int>(std::ceil(limit / res)) + 1;
  DistanceField f;
  if (from.empty()) return f;
  int c0 = from[0].col, c1 = c0, r0 = from[0].row, r1 = r0;
  for (const Cell& c : from) {
    c0 = std::min(c0, c.col), c1 = std::max(c1, c.col);
    r0 = std::min(r0, c.row), r1 = std::max(r1, c.row);
  }
  f.c0 = std::max(0, c0 - reach), f.r0 = std::max(0, r0 - reach);
  c1 = std::min(e.cols - 1, c1 + reach), r1 = std::min(e.rows - 1, r1 + reach);
  f.w = std::max(0, c1 - f.c0 + 1), f.h = std::max(0, r1 - f.r0 + 1);
  f.d.assign(static_cast<size_t>(f.w) * f.h, std::numeric_limits<double>::infinity());
  f.source.assign(f.d.size(), -1);
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (size_t i = 0; i < from.size(); ++i) {
    const Cell& c = from[i];
    if (c.col < f.c0 || c.col > c1 || c.row < f.r0 || c.row > r1 || !e[c]) continue;
    const size_t k = static_cast<size_t>(c.row - f.r0) * f.w + (c.col - f.c0);
    if (f.d[k] == 0) continue;
    f.d[k] = 0;
    f.source[k] = static_cast<int>(i);
    queue.push({0.0, k});
  }
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    if (d > f.d[k]) continue;
    const int c = static_cast<int>(k % f.w) + f.c0, r = static_cast<int>(k / f.w) + f.r0;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int nc = c + dc, nr = r + dr;
        if ((!dc && !dr) || nc < f.c0 || nc > c1 || nr < f.r0 || nr > r1 || !e.at(nc, nr)) continue;
        const double nd = d + res * ((dc && dr) ? std::sqrt(2.0) : 1.0);
        const size_t nk = static_cast<size_t>(nr - f.r0) * f.w + (nc - f.c0);
        if (nd > limit + 1e-9 || nd >= f.d[nk]) continue;
        f.d[nk] = nd;
        f.source[nk] = f.source[k];
        queue.push({nd, nk});
      }
  }
  return f;
}

std::vector<Cell> cells_of(const std::vector<LineCell>& line) {
  std::vector<Cell> out;
  out.reserve(line.size());
  for (const LineCell& lc : line) out.push_back(lc.cell);
  return out;
}

std::vector<Cell> cells_near(const std::vector<Cell>& cells, const std::vector<Cell>& around, int margin) {
  std::vector<Cell> out;
  if (around.empty()) return out;
  int c0 = around[0].col, c1 = c0, r0 = around[0].row, r1 = r0;
  for (const Cell& c : around) {
    c0 = std::min(c0, c.col), c1 = std::max(c1, c.col);
    r0 = std::min(r0, c.row), r1 = std::max(r1, c.row);
  }
  for (const Cell& c : cells)
    if (c.col >= c0 - margin && c.col <= c1 + margin && c.row >= r0 - margin && c.row <= r1 + margin) out.push_back(c);
  return out;
}

std::vector<LineCell> band_cells(const std::vector<LineCell>& cells, const Terrain25D& terrain, double width) {
  std::vector<LineCell> out;
  if (!(width > 0) || cells.empty()) return out;
  const std::vector<Cell> line = cells_of(cells);
  const DistanceField f = distances_through_e(terrain, line, width);
  std::vector<uint8_t> on_line(f.d.size(), 0);
  for (const Cell& c : line) on_line[static_cast<size_t>(c.row - f.r0) * f.w + (c.col - f.c0)] = 1;
  for (size_t k = 0; k < f.d.size(); ++k)
    if (f.d[k] > 0 && f.d[k] < std::numeric_limits<double>::infinity() && !on_line[k])
      out.push_back({f.cell(k), cells[static_cast<size_t>(f.source[k])].arc});
  std::stable_sort(out.begin(), out.end(), [](const LineCell& a, const LineCell& b) { return a.arc < b.arc; });
  return out;
}


std::vector<Cell> swept_by_ends(const std::vector<LineCell>& cells, const std::vector<Cell>& previous,
                                const Terrain25D& terrain, double limit) {
  std::vector<Cell> out;
  if (cells.empty() || previous.empty() || !(limit > 0)) return out;
  const double slack = 2 * terrain.geo.resolution;
  std::set<std::pair<int, int>> listed;
  for (const LineCell& lc : cells) listed.insert({lc.cell.col, lc.cell.row});
  for (const Cell& end : {cells.front().cell, cells.back().cell}) {
    Cell nearest = previous.front();
    long best = std::numeric_limits<long>::max();
    for (const Cell& p : previous) {
      const long dc = p.col - end.col, dr = p.row - end.row, d2 = dc * dc + dr * dr;
      if (d2 < best) best = d2, nearest = p;
    }
    if (best == 0) continue;  // the end has not moved off the previous lines
    const DistanceField from_end = distances_through_e(terrain, {end}, limit + slack);
    const double apart = from_end.at(nearest);
    if (!(apart <= limit)) continue;
    const DistanceField from_old = distances_through_e(terrain, {nearest}, apart + slack);
    for (int y = 0; y < from_old.h; ++y)
      for (int x = 0; x < from_old.w; ++x) {
        const Cell c{x + from_old.c0, y + from_old.r0};
        if (from_old.d[static_cast<size_t>(y) * from_old.w + x] + from_end.at(c) <= apart + slack + 1e-9 &&
            listed.insert({c.col, c.row}).second)
          out.push_back(c);
      }
  }
  return out;
}

std::vector<Cell> swept_by_line(const std::vector<LineCell>& cells, const std::vector<Cell>& previous,
                                const Terrain25D& terrain, double limit, std::vector<double>* from_old) {
  std::vector<Cell> out;
  if (from_old) from_old->clear();
  if (cells.empty() || previous.empty() || !(limit > 0)) return out;
  const double slack = 2 * terrain.geo.resolution;
  const std::vector<Cell> line = cells_of(cells);
  // A line that has not moved (a guard, most lines of a step) swept nothing: skip the searches.
  std::set<std::pair<int, int>> old_cells;
  for (const Cell& c : previous) old_cells.insert({c.col, c.row});
  if (std::all_of(line.begin(), line.end(), [&](const Cell& c) { return old_cells.count({c.col, c.row}) > 0; }))
    return out;
  // Only the old cells that can be within the limit of the strip: the step's other lines may lie
  // across the map, and a field spanning them all would cost a map-sized box per line.
  const int reach = static_cast<int>(std::ceil((limit + slack) / terrain.geo.resolution)) + 1;
  const DistanceField to_old = distances_through_e(terrain, cells_near(previous, line, 2 * reach), limit + slack);
  std::vector<double> moved(line.size());
  double farthest = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    moved[i] = to_old.at(line[i]);
    if (moved[i] <= limit) farthest = std::max(farthest, moved[i]);
  }
  if (!(farthest > 0)) return out;
  // The strip lies within the farthest move (plus the slack) of the line.
  const DistanceField to_line = distances_through_e(terrain, line, farthest + slack);
  for (size_t k = 0; k < to_line.d.size(); ++k) {
    const double d = to_line.d[k];
    if (!(d > 0) || d == std::numeric_limits<double>::infinity()) continue;
    const double apart = moved[static_cast<size_t>(to_line.source[k])];
    // Unmoved, nothing swept; farther than the limit, that part of the line is new (a split).
    if (!(apart > 0 && apart <= limit)) continue;
    const Cell c = to_line.cell(k);
    const double old = to_old.at(c);
    if (d + old <= apart + slack + 1e-9) {
      out.push_back(c);
      if (from_old) from_old->push_back(old);
    }
  }
  return out;
}

}  // namespace gs::cover
