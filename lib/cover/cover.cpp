#include "cover/cover.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/parallel.h"
#include "cover/distance.h"
#include "cover/invariant.h"
#include "core/motion.h"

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

CoverOptions with_mission(CoverOptions options, const Mission& mission, double resolution) {
  options.line.margin = mission.cover_margin;
  options.line.band = mission.cover_band;
  options.swept_ends = 2 * mission.delta();
  options.swept_line = 2 * mission.delta();
  options.unseen_cells = true;
  options.choose = true;
  options.line_advance = mission.delta();
  // Douglas–Peucker moves the boundary by at most epsilon: one cell more covers the rest.
  options.extension = mission.epsilon + resolution;
  return options;
}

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

std::vector<LineCell> extend_into_free_space(const std::vector<LineCell>& cells, const Polyline& line,
                                             const Terrain25D& terrain, double max_metres) {
  if (cells.empty() || line.size() < 2 || zero_length(line) || !(max_metres > 0)) return cells;
  const GeoTransform& geo = terrain.geo;
  const double res = geo.resolution;
  auto in_e = [&](const Cell& c) { return terrain.reachable.inside(c) && terrain.reachable[c] != 0; };
  // The cells of the ray from `end` away from `inner` (the nearest distinct vertex), in order,
  // as long as they are in E.
  auto ray = [&](const Point2& end, const Point2& inner) {
    std::vector<LineCell> out;
    const double dx = end.x() - inner.x(), dy = end.y() - inner.y(), len = std::hypot(dx, dy);
    const Point2 far(end.x() + dx / len * max_metres, end.y() + dy / len * max_metres);
    const double ax = (end.x() - geo.origin_x) / res, ay = (geo.origin_y - end.y()) / res;
    const double bx = (far.x() - geo.origin_x) / res, by = (geo.origin_y - far.y()) / res;
    std::vector<LineCell> seg;
    traverse(ax, ay, bx, by, 0.0, max_metres, seg);
    for (const LineCell& lc : seg) {
      if (!in_e(lc.cell)) break;
      out.push_back(lc);
    }
    return out;
  };
  auto distinct = [&](auto first, auto last, const Point2& from) {
    for (auto it = first; it != last; ++it)
      if (!(*it == from)) return *it;
    return from;
  };
  const Point2 head = line.front(), tail = line.back();
  std::vector<LineCell> before = ray(head, distinct(line.begin() + 1, line.end(), head));
  std::vector<LineCell> after = ray(tail, distinct(line.rbegin() + 1, line.rend(), tail));
  if (before.empty() && after.empty()) return cells;
  // Arc lengths stay increasing along the list: the head's extension gets negative ones.
  std::vector<LineCell> out;
  out.reserve(before.size() + cells.size() + after.size());
  for (auto it = before.rbegin(); it != before.rend(); ++it) out.push_back({it->cell, -it->arc});
  for (const LineCell& lc : cells)
    if (out.empty() || !(lc.cell == out.back().cell)) out.push_back(lc);
  const double end_arc = cells.back().arc;
  for (const LineCell& lc : after)
    if (!(lc.cell == out.back().cell)) out.push_back({lc.cell, end_arc + lc.arc});
  return out;
}

namespace {

// Whether the UAV at `from`, with detection set d, sees `c` within reach (squared, in cells²).
bool sees_within(const visibility::DetectionSet& d, double reach2, const Cell& from, const Cell& c) {
  const double dc = c.col - from.col, dr = c.row - from.row;
  return dc * dc + dr * dr <= reach2 && d.contains(c);
}

// The whole sensor range, squared, in cells²: what counts for cells that must be seen once.
double full_reach2(const visibility::DetectionSets& sets) {
  return std::pow(sets.sensor().sensor_range / sets.terrain().geo.resolution, 2) + 1e-9;
}

// Set cover of `unseen` at the full sensor range (cover/set_cover.h: greedy, or exact from the
// greedy start), adding to `poses`. Candidates are the line's cells and the unseen cells
// themselves, in that order (the greedy rule's ties go to the first).
void cover_the_rest(const visibility::DetectionSets& sets, const std::vector<LineCell>& cells,
                    std::vector<Cell> unseen, std::vector<Cell>& poses, const SetCoverSettings& settings,
                    SetCoverTally* tally) {
  if (unseen.empty()) return;
  const double full2 = full_reach2(sets);
  std::vector<Cell> candidates;
  std::set<std::pair<int, int>> listed;
  for (const LineCell& lc : cells)
    if (listed.insert({lc.cell.col, lc.cell.row}).second) candidates.push_back(lc.cell);
  for (const Cell& c : unseen)
    if (listed.insert({c.col, c.row}).second) candidates.push_back(c);
  std::vector<std::vector<uint32_t>> covers(candidates.size());
  for (size_t k = 0; k < candidates.size(); ++k) {
    const visibility::DetectionSet& d = sets.at(candidates[k]);
    for (size_t u = 0; u < unseen.size(); ++u)
      if (sees_within(d, full2, candidates[k], unseen[u])) covers[k].push_back(static_cast<uint32_t>(u));
  }
  const SetCoverSolution solution = minimum_set_cover(covers, unseen.size(), settings);
  if (tally) add_to(*tally, solution);
  std::vector<uint8_t> seen(unseen.size(), 0);
  for (size_t k : solution.chosen) {
    for (uint32_t u : covers[k]) seen[u] = 1;
    if (std::find(poses.begin(), poses.end(), candidates[k]) == poses.end()) poses.push_back(candidates[k]);
  }
  for (size_t u = 0; u < unseen.size(); ++u)
    if (!seen[u])  // an unseen cell is its own candidate and sees itself
      throw Error("cover: no candidate pose sees cell (" + std::to_string(unseen[u].col) + ", " +
                  std::to_string(unseen[u].row) + ")");
}

}  // namespace

std::vector<Cell> cover_line(const visibility::DetectionSets& sets, const std::vector<LineCell>& cells,
                             const LineCoverParameters& parameters, const std::vector<Cell>& also,
                             size_t* line_poses, const SetCoverSettings& set_cover, SetCoverTally* tally) {
  const Terrain25D& terrain = sets.terrain();
  const double range = sets.sensor().sensor_range;
  const double reach = std::max(0.0, range - parameters.margin) / terrain.geo.resolution;
  const double reach2 = reach * reach + 1e-9;
  auto sees = [&](const visibility::DetectionSet& d, const Cell& from, const Cell& c) {
    return sees_within(d, reach2, from, c);
  };
  // The cells beside the line need to be seen once, not to hold a barrier while the UAVs move:
  // the whole sensor range counts for them, not range − margin.
  const double full2 = full_reach2(sets);
  auto sees_once = [&](const visibility::DetectionSet& d, const Cell& from, const Cell& c) {
    return sees_within(d, full2, from, c);
  };

  // 1. The line's free cells, walked in order along it.
  std::vector<LineCell> needs;
  for (const LineCell& lc : cells)
    if (traversable(terrain.terrain[lc.cell])) needs.push_back(lc);
  const size_t m = needs.size();
  std::vector<uint8_t> covered(m, 0);
  auto next_start = [&](size_t k) {
    while (k < m && covered[k]) ++k;
    return k;
  };
  std::vector<Cell> poses;
  size_t s = next_start(0);
  while (s < m) {
    // Candidates: the line cells from s to s_range after it, then s itself (seen from straight
    // above, whatever hides it from the line).
    std::vector<Cell> candidates;
    for (const LineCell& lc : cells)
      if (lc.arc >= needs[s].arc && lc.arc <= needs[s].arc + range) candidates.push_back(lc.cell);
    candidates.push_back(needs[s].cell);
    size_t best_end = s;
    Cell best{};
    for (const Cell& c : candidates) {
      const visibility::DetectionSet& d = sets.at(c);
      size_t e = s;
      while (e < m && (covered[e] || sees(d, c, needs[e].cell))) ++e;
      if (e > best_end) {
        best_end = e;
        best = c;
      }
    }
    if (best_end == s)  // the cell itself is always a candidate that sees it: a broken invariant
      throw Error("cover: no candidate pose sees cell (" + std::to_string(needs[s].cell.col) + ", " +
                  std::to_string(needs[s].cell.row) + ")");
    const visibility::DetectionSet& d = sets.at(best);
    poses.push_back(best);
    for (size_t k = best_end; k < m; ++k)
      if (!covered[k] && sees(d, best, needs[k].cell)) covered[k] = 1;
    s = next_start(best_end);
  }

  if (line_poses) *line_poses = poses.size();
  // 2. The cells beside the line (the band, `also`) that those poses leave unseen: greedy set
  // cover. Candidates are the line's cells and the unseen cells themselves; each round takes the
  // one that sees most of what is left (ties: the first in that order).
  std::vector<Cell> beside;
  {
    std::set<std::pair<int, int>> listed;
    for (const LineCell& lc : cells) listed.insert({lc.cell.col, lc.cell.row});
    for (const LineCell& lc : band_cells(cells, terrain, parameters.band))
      if (listed.insert({lc.cell.col, lc.cell.row}).second) beside.push_back(lc.cell);
    for (const Cell& c : also)
      if (listed.insert({c.col, c.row}).second) beside.push_back(c);
  }
  std::vector<Cell> unseen;
  for (const Cell& c : beside) {
    if (!traversable(terrain.terrain[c])) continue;
    bool seen = false;
    for (const Cell& p : poses) seen = seen || sees_once(sets.at(p), p, c);
    if (!seen) unseen.push_back(c);
  }
  cover_the_rest(sets, cells, std::move(unseen), poses, set_cover, tally);
  return poses;
}

std::vector<Cell> cover_line(const visibility::DetectionSets& sets, const std::vector<LineCell>& cells) {
  return cover_line(sets, cells, LineCoverParameters{}, {});
}

namespace {

// Runs fn(t) for every step on `threads` threads, advancing `done` after each; rethrows the error a
// single thread would have met first.
template <class Fn>
void for_each_step(size_t steps, int threads, ProgressCounter& done, const Fn& fn) {
  parallel_for(steps, threads, [&](size_t t) {
    fn(t);
    done.advance();
  });
}

}  // namespace

namespace {

// The line of a step (among those that get poses) whose cells lie nearest to `c` (the first of
// equals): the line a pose placed for the whole step is recorded with.
size_t nearest_line(const std::vector<std::vector<LineCell>>& lines, const std::vector<char>& posed, const Cell& c) {
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t l = 0; l < lines.size(); ++l) {
    if (!posed.empty() && !posed[l]) continue;
    for (const LineCell& lc : lines[l]) {
      const double d = std::hypot(lc.cell.col - c.col, lc.cell.row - c.row);
      if (d < best) {
        best = d;
        nearest = l;
      }
    }
  }
  return nearest;
}

PoseSet cover_once(const visibility::DetectionSets& sets, const SweepPlan& sweep, const CoverOptions& options,
                   SetCoverTally& tally) {
  const Terrain25D& terrain = sets.terrain();
  if (!(sets.sensor().sensor_range > 0))
    throw Error("cover: the sensor range must be > 0, got " + fmt(sets.sensor().sensor_range));
  const size_t steps = sweep.steps.size();
  const int threads = worker_threads(options.threads);
  // One bar over the passes, each weighted by its share of the time on Freiburg: rasterising is
  // quick, covering the lines and what they passed over take most of it, the cells no pose sees
  // (one pass over E against every line cell) the rest.
  const bool swept_pass = options.swept_line > 0;
  const double w_lines = 0.02, w_cover = swept_pass ? 0.33 : 0.9, w_swept = swept_pass ? 0.57 : 0;
  const double w_unseen = options.unseen_cells ? 0.08 : 0;
  const double w_total = w_lines + w_cover + w_swept + w_unseen;
  const ProgressSink lines_progress = progress_part(options.progress, 0, w_lines / w_total);
  const ProgressSink cover_progress = progress_part(options.progress, w_lines / w_total, (w_lines + w_cover) / w_total);
  const ProgressSink swept_progress =
      progress_part(options.progress, (w_lines + w_cover) / w_total, (w_lines + w_cover + w_swept) / w_total);
  const ProgressSink unseen_progress = progress_part(options.progress, (w_total - w_unseen) / w_total, 1);
  ProgressCounter lines_done(lines_progress, steps), cover_done(cover_progress, steps),
      swept_done(swept_progress, steps);
  // Every line as cells, continued into E at its ends, and whether it gets poses: zero-length lines
  // guard nothing (their gap is empty, cost 0) and get none, unless the step has nothing else
  // (L(1), the root: the team gathers there).
  std::vector<std::vector<std::vector<LineCell>>> lines(steps);
  std::vector<std::vector<char>> posed(steps);
  std::vector<std::vector<Cell>> core(steps);  // the line cells before the extension into E
  for_each_step(steps, threads, lines_done, [&](size_t t) {
    const SweepStep& step = sweep.steps[t];
    const bool all_zero = std::all_of(step.lines.begin(), step.lines.end(),
                                      [](const SweepLine& l) { return zero_length(l.points); });
    lines[t].resize(step.lines.size());
    posed[t].resize(step.lines.size());
    for (size_t l = 0; l < step.lines.size(); ++l) {
      auto cells = rasterize_line(step.lines[l].points, terrain.geo, terrain.height.cols, terrain.height.rows,
                                  "sweep step " + std::to_string(t) + ", line " + std::to_string(l));
      posed[t][l] = all_zero || !zero_length(step.lines[l].points);
      for (const LineCell& lc : cells) core[t].push_back(lc.cell);
      lines[t][l] = extend_into_free_space(cells, step.lines[l].points, terrain, options.extension);
    }
  });
  // Every line cell of step t (for what the lines of step t + 1 passed over since).
  auto cells_of_step = [&](size_t t) {
    std::vector<Cell> out;
    for (const auto& line : lines[t])
      for (const LineCell& lc : line) out.push_back(lc.cell);
    return out;
  };
  PoseSet result;
  result.steps.resize(steps);
  std::vector<std::vector<Cell>> chosen(steps);
  std::vector<SetCoverTally> step_tally(steps);  // each step's, summed in step order at the end
  // A cell chosen twice in a step is one pose, recorded with the rule that placed it first.
  auto add_pose = [&](size_t t, const Cell& c, size_t l, const char* rule) {
    if (std::find(chosen[t].begin(), chosen[t].end(), c) != chosen[t].end()) return;
    chosen[t].push_back(c);
    const Point2 centre = terrain.geo.cell_centre(c);
    result.steps[t].poses.push_back(
        {{centre.x(), centre.y(), static_cast<double>(terrain.height[c]) + sets.sensor().flight_height},
         static_cast<int>(l),
         rule});
  };
  // 1. Each line with its band and what its ends passed over.
  for_each_step(steps, threads, cover_done, [&](size_t t) {
    const std::vector<Cell> previous =
        options.swept_ends > 0 && t > 0 ? cells_of_step(t - 1) : std::vector<Cell>{};
    for (size_t l = 0; l < lines[t].size(); ++l) {
      const auto& cells = lines[t][l];
      if (!posed[t][l]) continue;
      size_t on_line = 0;
      const std::vector<Cell> placed =
          cover_line(sets, cells, options.line, swept_by_ends(cells, previous, terrain, options.swept_ends), &on_line,
                     options.set_cover, &step_tally[t]);
      for (size_t k = 0; k < placed.size(); ++k) add_pose(t, placed[k], l, k < on_line ? "line" : "beside");
    }
  });
  // 3. What each line passed over since the step before and the step's poses leave unseen, except
  // cells within the cover margin of the old line that its poses saw with that margin to spare (a
  // pose that drifted by the margin would still see them): the old line was the barrier, so what
  // lies that close to it was clear and stays behind the moving line while the footprints move on.
  // Anything farther, or seen only from nearly straight above, may lose its footprint during the
  // transfer before the new line's poses arrive, and is recontaminated from ahead.
  if (options.swept_line > 0) {
    std::vector<std::vector<std::pair<Cell, size_t>>> extra(steps);
    const double full2 = full_reach2(sets);
    const double beside_old = std::max(options.line.margin, 1.5 * terrain.geo.resolution);
    // The drift in whole cells, rounded down so that it is no more than the margin along the axes
    // (diagonal drifts are rounded to the nearest whole cell: at one cell, √2 cells).
    const int drift = std::max(1, static_cast<int>(std::floor(options.line.margin / terrain.geo.resolution + 1e-9)));
    for_each_step(steps, threads, swept_done, [&](size_t t) {
      if (t == 0) return;
      const std::vector<Cell> previous = cells_of_step(t - 1);
      auto seen_by = [&](const std::vector<Cell>& poses, const Cell& c) {
        for (const Cell& p : poses)
          if (sees_within(sets.at(p), full2, p, c)) return true;
        return false;
      };
      auto seen_to_spare_by = [&](const std::vector<Cell>& poses, const Cell& c) {
        for (const Cell& p : poses)
          if (sees_within(sets.at(p), full2, p, c) && seen_despite_drift(sets, p, c, drift)) return true;
        return false;
      };
      // Greedy covers each line's cells on their own (the older versions' rule); the exact search
      // covers the whole step's at once: a pose on one line may see what another line passed over
      // (the lines of a step meet at split points and bridge ends).
      std::vector<std::vector<Cell>> unseen(lines[t].size());
      std::set<std::pair<int, int>> listed;
      for (size_t l = 0; l < lines[t].size(); ++l) {
        if (!posed[t][l]) continue;
        std::vector<double> from_old;
        const std::vector<Cell> swept = swept_by_line(lines[t][l], previous, terrain, options.swept_line, &from_old);
        for (size_t k = 0; k < swept.size(); ++k) {
          const Cell& c = swept[k];
          if (!traversable(terrain.terrain[c]) || seen_by(chosen[t], c)) continue;
          if (from_old[k] <= beside_old && seen_to_spare_by(chosen[t - 1], c)) continue;
          if (!options.set_cover.exact || listed.insert({c.col, c.row}).second) unseen[l].push_back(c);
        }
      }
      if (options.set_cover.exact) {
        std::vector<Cell> all;
        std::vector<LineCell> step_cells;
        for (size_t l = 0; l < lines[t].size(); ++l) {
          if (!posed[t][l]) continue;
          all.insert(all.end(), unseen[l].begin(), unseen[l].end());
          step_cells.insert(step_cells.end(), lines[t][l].begin(), lines[t][l].end());
        }
        std::vector<Cell> more;
        cover_the_rest(sets, step_cells, std::move(all), more, options.set_cover, &step_tally[t]);
        for (const Cell& c : more) extra[t].push_back({c, nearest_line(lines[t], posed[t], c)});
      } else {
        for (size_t l = 0; l < lines[t].size(); ++l) {
          std::vector<Cell> more;
          cover_the_rest(sets, lines[t][l], std::move(unseen[l]), more, options.set_cover, &step_tally[t]);
          for (const Cell& c : more) extra[t].push_back({c, l});
        }
      }
    });
    for (size_t t = 0; t < steps; ++t)
      for (const auto& [c, l] : extra[t]) add_pose(t, c, l, "swept");
  }
  // 4. Cells of E that no pose of any step sees: cells that no line passes (between the simplified
  // polygon's edge and the real wall, beside a bridge). Never seen, they stay contaminated and
  // flood whatever clears around them. Each is seen at the last step whose lines pass closest to
  // it (by then, as a rule, the line is passing it or has just passed).
  if (options.unseen_cells) {
    Grid<uint8_t> seen(terrain.height.cols, terrain.height.rows, 0);
    for (size_t t = 0; t < steps; ++t)
      for (const Cell& p : chosen[t]) sets.at(p).for_each([&](Cell c) { seen.at(c.col, c.row) = 1; });
    std::map<std::pair<size_t, size_t>, std::vector<Cell>> orphans;  // (step, line) -> cells
    for (int r = 0; r < terrain.height.rows; ++r) {
      report_progress(unseen_progress, static_cast<size_t>(r), static_cast<size_t>(terrain.height.rows) + 1);
      for (int c = 0; c < terrain.height.cols; ++c) {
        const Cell x{c, r};
        if (seen[x] || !terrain.reachable.inside(x) || !terrain.reachable[x] || !traversable(terrain.terrain[x])) continue;
        double best = std::numeric_limits<double>::infinity();
        std::pair<size_t, size_t> at{0, 0};
        for (size_t t = 0; t < steps; ++t)
          for (size_t l = 0; l < lines[t].size(); ++l) {
            if (!posed[t][l]) continue;
            for (const LineCell& lc : lines[t][l]) {
              const double d = std::hypot(lc.cell.col - c, lc.cell.row - r);
              if (d <= best + 0.5) {  // ties (within half a cell) go to the later step
                if (d < best) best = d;
                at = {t, l};
              }
            }
          }
        if (best < std::numeric_limits<double>::infinity()) orphans[at].push_back(x);
      }
    }
    for (auto& [where, cells] : orphans) {
      std::vector<Cell> more;
      cover_the_rest(sets, lines[where.first][where.second], std::move(cells), more, options.set_cover, &tally);
      for (const Cell& c : more) add_pose(where.first, c, where.second, "unseen");
    }
  }
  // 5. The invariant (cover/invariant.h): what the lines have cleared stays clear in the
  // discrete model; the doors where contamination would get back behind the lines are seen.
  if (options.invariant) {
    std::vector<std::vector<Cell>> barrier(steps);
    for (size_t t = 0; t < steps; ++t) barrier[t] = cells_of_step(t);
    ClearedParameters parameters;
    const double res = terrain.geo.resolution, range_cells = sets.sensor().sensor_range / res;
    parameters.advance_cells = static_cast<int>(std::ceil(options.line_advance / res - 1e-9)) + 2;
    parameters.pocket_cells = static_cast<size_t>(std::ceil(3.14159265358979 * range_cells * range_cells));
    const Grid<int32_t> cleared = first_cleared_step(terrain, barrier, core, parameters);
    std::vector<std::vector<Cell>> work = chosen;
    hold_invariant(sets, cleared, barrier, work, kProtocolTolerance, {}, options.set_cover, &tally);
    for (size_t t = 0; t < steps; ++t) {
      for (size_t i = chosen[t].size(); i < work[t].size(); ++i) {
        add_pose(t, work[t][i], nearest_line(lines[t], {}, work[t][i]), "door");
      }
    }
  }
  for (const PoseStep& s : result.steps)
    result.team_size = std::max(result.team_size, static_cast<int>(s.poses.size()));
  for (const SetCoverTally& s : step_tally) add_to(tally, s);
  report_progress(options.progress, 1, 1);
  return result;
}

// The cells of E the discrete plan of `poses` leaves contaminated at its last step.
size_t cells_left(const visibility::DetectionSets& sets, const PoseSet& poses) {
  const Terrain25D& terrain = sets.terrain();
  std::vector<std::vector<Cell>> cells(poses.steps.size());
  for (size_t t = 0; t < poses.steps.size(); ++t)
    for (const Pose& p : poses.steps[t].poses) cells[t].push_back(terrain.geo.cell_of(p.position.x, p.position.y));
  return cover::cells_left(sets, cells, kProtocolTolerance);
}

bool same_poses(const std::vector<PoseStep>& a, const std::vector<PoseStep>& b) {
  if (a.size() != b.size()) return false;
  for (size_t t = 0; t < a.size(); ++t) {
    if (a[t].poses.size() != b[t].poses.size()) return false;
    for (size_t i = 0; i < a[t].poses.size(); ++i) {
      const Pose &p = a[t].poses[i], &q = b[t].poses[i];
      if (!(p.position == q.position) || p.line != q.line || p.rule != q.rule) return false;
    }
  }
  return true;
}

}  // namespace

PoseSet cover_sweep(const visibility::DetectionSets& sets, const SweepPlan& sweep, const CoverOptions& options) {
  if (!options.choose) {
    SetCoverTally tally;
    return cover_once(sets, sweep, options, tally);
  }
  // The covers (cover.h): the passes, and the line cover held by the invariant alone, each with
  // greedy set covers and, unless greedy alone is asked for, with exact ones ("-exact"; left out
  // where they place the very same poses).
  // The covers are independent of one another: they run side by side, `options.threads` at a time
  // (the invariant's repair goes step after step, so one cover alone keeps one core busy).
  struct Task {
    bool exact, held;
  };
  std::vector<Task> tasks{{false, true}, {false, false}};
  if (options.set_cover.exact) tasks.insert(tasks.end(), {{true, true}, {true, false}});
  struct Placed {
    CoverCandidate candidate;
    PoseSet poses;
  };
  std::vector<Placed> all(tasks.size());
  // One bar: each cover's share of the work, summed (each advances on its own).
  ConcurrentParts bar(options.progress, tasks.size());
  parallel_for(tasks.size(), options.threads, [&](size_t k) {
    const Task& task = tasks[k];
    CoverOptions o = options;
    o.set_cover.exact = task.exact;
    o.invariant = task.held;
    if (task.held) {
      o.swept_ends = o.swept_line = 0;
      o.unseen_cells = false;
    }
    o.progress = bar.part(k);
    SetCoverTally tally;
    PoseSet poses = cover_once(sets, sweep, o, tally);
    const std::string method = std::string(task.held ? "invariant" : "passes") + (task.exact ? "-exact" : "");
    all[k] = {{method, poses.team_size, task.held ? 0 : cells_left(sets, poses), tally, {}}, std::move(poses)};
  });
  // An exact cover that placed the very same poses as its greedy one is left out.
  std::vector<char> keep(tasks.size(), 1);
  for (size_t k = 0; k < tasks.size(); ++k)
    if (tasks[k].exact) keep[k] = !same_poses(all[k - 2].poses.steps, all[k].poses.steps);
  std::vector<Placed> placed;
  for (size_t k = 0; k < tasks.size(); ++k)
    if (keep[k]) placed.push_back(std::move(all[k]));
  // The file's steps: the candidate with the fewest UAVs among those whose discrete plan clears E
  // (the invariant's do by construction); ties go to the first (the invariant's, greedy before
  // exact). The others go with them, for gs-assign.
  size_t kept = 0;
  for (size_t k = 1; k < placed.size(); ++k) {
    const CoverCandidate &c = placed[k].candidate, &best = placed[kept].candidate;
    if (c.cells_left == 0 && c.team_size < best.team_size) kept = k;
  }
  PoseSet out = std::move(placed[kept].poses);
  out.method = placed[kept].candidate.method;
  for (size_t k = 0; k < placed.size(); ++k) {
    if (k != kept) placed[k].candidate.steps = std::move(placed[k].poses.steps);
    out.candidates.push_back(std::move(placed[k].candidate));
  }
  out.set_cover = options.set_cover.exact ? "exact" : "greedy";
  out.set_cover_node_limit = options.set_cover.exact ? options.set_cover.node_limit : 0;
  report_progress(options.progress, 1, 1);
  return out;
}

PoseSet cover_sweep(const Terrain25D& terrain, const SweepPlan& sweep, const Mission& mission,
                    const CoverOptions& options) {
  visibility::DetectionSets sets(terrain, mission);
  return cover_sweep(sets, sweep, with_mission(options, mission, terrain.geo.resolution));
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

bool seen_despite_drift(const visibility::DetectionSets& sets, const Cell& from, const Cell& c, int drift) {
  const Terrain25D& terrain = sets.terrain();
  const double reach2 = full_reach2(sets);
  const int diagonal = static_cast<int>(std::lround(drift / std::sqrt(2.0)));
  const int offsets[8][2] = {{drift, 0},         {-drift, 0},        {0, drift},          {0, -drift},
                             {diagonal, diagonal}, {diagonal, -diagonal}, {-diagonal, diagonal}, {-diagonal, -diagonal}};
  for (const auto& [dc, dr] : offsets) {
    const Cell q{from.col + dc, from.row + dr};
    if (!terrain.height.inside(q)) continue;
    if (terrain.reachable.size() > 0 && !terrain.reachable[q]) continue;
    const double ec = c.col - q.col, er = c.row - q.row;
    if (ec * ec + er * er > reach2 || !visibility::detects(terrain, sets.sensor(), q, c)) return false;
  }
  return true;
}

}  // namespace gs::cover
