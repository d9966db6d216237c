#include "cover/cover.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <thread>

#include "core/error.h"

namespace gs::cover {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string prefix(const std::string& where) { return where.empty() ? "" : where + ": "; }

// A line of zero length: every vertex equals the first (see cover.h, "Zero-length lines").
bool zero_length(const Polyline& line) {
  if (line.empty()) return false;  // rasterize_line reports it
  for (const Point2& p : line)
    if (!(p.x() == line.front().x() && p.y() == line.front().y())) return false;
  return true;
}

// Appends the cells segment a → b passes through (grid coordinates: x = column, y = row, both
// continuous), without its first cell, which the caller already has.
void traverse(double ax, double ay, double bx, double by, double arc0, double length,
              std::vector<LineCell>& out) {
  int c = static_cast<int>(std::floor(ax)), r = static_cast<int>(std::floor(ay));
  const int ec = static_cast<int>(std::floor(bx)), er = static_cast<int>(std::floor(by));
  const double dx = bx - ax, dy = by - ay;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  // Parameter t ∈ [0, 1] of the next column / row boundary, and the t-distance between them.
  double tx = dx == 0 ? inf : ((sx > 0 ? c + 1 - ax : ax - c) / std::abs(dx));
  double ty = dy == 0 ? inf : ((sy > 0 ? r + 1 - ay : ay - r) / std::abs(dy));
  const double step_x = dx == 0 ? inf : 1.0 / std::abs(dx);
  const double step_y = dy == 0 ? inf : 1.0 / std::abs(dy);
  int steps = std::abs(ec - c) + std::abs(er - r);
  while (steps-- > 0) {
    // Never step past the end cell's column or row, whatever rounding says.
    bool x_first = (c != ec) && (r == er || tx <= ty);
    double t;
    if (x_first) {
      t = tx;
      c += sx;
      tx += step_x;
    } else {
      t = ty;
      r += sy;
      ty += step_y;
    }
    out.push_back({{c, r}, arc0 + std::clamp(t, 0.0, 1.0) * length});
  }
}

}  // namespace

std::vector<LineCell> rasterize_line(const Polyline& line, const GeoTransform& geo, int cols,
                                     int rows, const std::string& where) {
  if (line.empty()) throw Error(prefix(where) + "the sweep line has no vertex");
  const double res = geo.resolution;
  if (!(res > 0)) throw Error(prefix(where) + "raster resolution must be > 0");
  for (size_t i = 0; i < line.size(); ++i) {
    const double x = line[i].x(), y = line[i].y();
    Cell c = geo.cell_of(x, y);
    if (!std::isfinite(x) || !std::isfinite(y) || c.col < 0 || c.row < 0 || c.col >= cols ||
        c.row >= rows)
      throw Error(prefix(where) + "vertex " + std::to_string(i) + " (" + fmt(x) + ", " + fmt(y) +
                  ") of the sweep line lies outside the elevation raster, which spans x " +
                  fmt(geo.origin_x) + " to " + fmt(geo.origin_x + cols * res) + ", y " +
                  fmt(geo.origin_y - rows * res) + " to " + fmt(geo.origin_y));
  }
  std::vector<LineCell> out;
  out.push_back({geo.cell_of(line[0].x(), line[0].y()), 0.0});
  double arc = 0;
  std::vector<LineCell> seg;
  for (size_t i = 1; i < line.size(); ++i) {
    const double ax = (line[i - 1].x() - geo.origin_x) / res, ay = (geo.origin_y - line[i - 1].y()) / res;
    const double bx = (line[i].x() - geo.origin_x) / res, by = (geo.origin_y - line[i].y()) / res;
    const double length = std::hypot(line[i].x() - line[i - 1].x(), line[i].y() - line[i - 1].y());
    seg.clear();
    traverse(ax, ay, bx, by, arc, length, seg);
    for (const LineCell& lc : seg)
      if (!(lc.cell == out.back().cell)) out.push_back(lc);
    arc += length;
  }
  return out;
}

std::vector<Cell> cover_line(const visibility::DetectionSets& sets,
                             const std::vector<LineCell>& cells) {
  const Terrain25D& terrain = sets.terrain();
  const double range = sets.sensor().sensor_range;
  const size_t m = cells.size();
  std::vector<uint8_t> need(m), covered(m, 0);
  for (size_t k = 0; k < m; ++k) need[k] = traversable(terrain.terrain[cells[k].cell]) ? 1 : 0;
  auto next_start = [&](size_t k) {
    while (k < m && (!need[k] || covered[k])) ++k;
    return k;
  };
  std::vector<Cell> poses;
  size_t s = next_start(0);
  while (s < m) {
    size_t best_end = s, best = m;
    for (size_t j = s; j < m && cells[j].arc - cells[s].arc <= range; ++j) {
      const visibility::DetectionSet& d = sets.at(cells[j].cell);
      size_t e = s;
      while (e < m && (!need[e] || covered[e] || d.contains(cells[e].cell))) ++e;
      if (e > best_end) {
        best_end = e;
        best = j;
      }
    }
    if (best == m)  // cannot happen: cell s sees itself; guard against a broken invariant
      throw Error("cover: no candidate pose sees line cell (" + std::to_string(cells[s].cell.col) +
                  ", " + std::to_string(cells[s].cell.row) + ")");
    const visibility::DetectionSet& d = sets.at(cells[best].cell);
    poses.push_back(cells[best].cell);
    for (size_t k = best_end; k < m; ++k)
      if (!covered[k] && d.contains(cells[k].cell)) covered[k] = 1;
    s = next_start(best_end);
  }
  return poses;
}

PoseSet cover_sweep(const visibility::DetectionSets& sets, const SweepPlan& sweep,
                    const CoverOptions& options) {
  const Terrain25D& terrain = sets.terrain();
  if (!(sets.sensor().sensor_range > 0))
    throw Error("cover: the sensor range must be > 0, got " + fmt(sets.sensor().sensor_range));
  const size_t steps = sweep.steps.size();
  PoseSet result;
  result.steps.resize(steps);
  std::vector<std::exception_ptr> errors(steps);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t t; (t = next.fetch_add(1)) < steps;) {
      try {
        PoseStep& out = result.steps[t];
        const SweepStep& step = sweep.steps[t];
        std::vector<Cell> chosen;
        // Zero-length lines guard nothing (their gap is empty, cost 0) and get no pose, unless
        // the step has nothing else (L(1), the root: the team gathers there).
        const bool all_zero = std::all_of(step.lines.begin(), step.lines.end(),
                                          [](const SweepLine& l) { return zero_length(l.points); });
        for (size_t l = 0; l < step.lines.size(); ++l) {
          auto cells = rasterize_line(step.lines[l].points, terrain.geo, terrain.height.cols,
                                      terrain.height.rows,
                                      "sweep step " + std::to_string(t) + ", line " + std::to_string(l));
          if (!all_zero && zero_length(step.lines[l].points)) continue;
          for (const Cell& c : cover_line(sets, cells)) {
            if (std::find(chosen.begin(), chosen.end(), c) != chosen.end()) continue;
            chosen.push_back(c);
            Point2 centre = terrain.geo.cell_centre(c);
            out.poses.push_back(
                {{centre.x(), centre.y(),
                  static_cast<double>(terrain.height[c]) + sets.sensor().flight_height},
                 static_cast<int>(l)});
          }
        }
      } catch (...) {
        errors[t] = std::current_exception();
      }
    }
  };
  int threads = options.threads > 0 ? options.threads
                                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<size_t>(static_cast<size_t>(threads), std::max<size_t>(steps, 1)));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  // The error a single thread would have met first.
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  for (const PoseStep& s : result.steps)
    result.team_size = std::max(result.team_size, static_cast<int>(s.poses.size()));
  return result;
}

PoseSet cover_sweep(const Terrain25D& terrain, const SweepPlan& sweep, const Mission& mission,
                    const CoverOptions& options) {
  visibility::DetectionSets sets(terrain, mission);
  return cover_sweep(sets, sweep, options);
}

Grid<uint16_t> coverage_counts(const visibility::DetectionSets& sets, const PoseSet& poses) {
  const Terrain25D& terrain = sets.terrain();
  Grid<uint16_t> counts(terrain.height.cols, terrain.height.rows, 0);
  for (size_t t = 0; t < poses.steps.size(); ++t)
    for (size_t i = 0; i < poses.steps[t].poses.size(); ++i) {
      const Point3& p = poses.steps[t].poses[i].position;
      Cell c = terrain.geo.cell_of(p.x, p.y);
      if (!terrain.height.inside(c))
        throw Error("coverage: pose " + std::to_string(i) + " of step " + std::to_string(t) + " (" +
                    fmt(p.x) + ", " + fmt(p.y) + ") lies outside the elevation raster");
      sets.at(c).add_to(counts);
    }
  return counts;
}

Grid<uint16_t> coverage_counts(const Terrain25D& terrain, const PoseSet& poses,
                               const Mission& mission) {
  visibility::DetectionSets sets(terrain, mission);
  return coverage_counts(sets, poses);
}

}  // namespace gs::cover
