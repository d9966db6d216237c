#include "visibility/contamination.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/number.h"

namespace gs::visibility {

Point2 position_at(const Trajectory& tr, double t) {
  if (tr.empty()) throw Error("contamination: empty trajectory");
  if (t <= tr.front().t) return {tr.front().x, tr.front().y};
  if (t >= tr.back().t) return {tr.back().x, tr.back().y};
  auto it = std::upper_bound(tr.begin(), tr.end(), t,
                             [](double v, const TrajectoryPoint& p) { return v < p.t; });
  const TrajectoryPoint& b = *it;
  const TrajectoryPoint& a = *(it - 1);
  const double u = (t - a.t) / (b.t - a.t);
  return {a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u};
}

namespace {

void check_trajectories(const std::vector<Trajectory>& trajectories) {
  if (trajectories.empty()) throw Error("contamination: no UAV trajectories to replay");
  for (size_t i = 0; i < trajectories.size(); ++i) {
    const Trajectory& tr = trajectories[i];
    const std::string who = "UAV " + std::to_string(i);
    if (tr.empty()) throw Error("contamination", who + " has no samples");
    for (size_t k = 0; k < tr.size(); ++k) {
      if (!std::isfinite(tr[k].t) || !std::isfinite(tr[k].x) || !std::isfinite(tr[k].y))
        throw Error("contamination", who + ", sample " + std::to_string(k) + ": not a finite number");
      if (k > 0 && !(tr[k].t > tr[k - 1].t))
        throw Error("contamination", who + ", sample " + std::to_string(k) + ": time " +
                                         shortest(tr[k].t) + " s does not follow " +
                                         shortest(tr[k - 1].t) + " s");
    }
  }
}

// Position of one UAV at keyframe time t, moving a cursor forward through its samples.
Point2 advance(const Trajectory& tr, size_t& cursor, double t) {
  while (cursor + 1 < tr.size() && tr[cursor + 1].t <= t) ++cursor;
  const TrajectoryPoint& a = tr[cursor];
  if (t <= a.t || cursor + 1 == tr.size()) return {a.x, a.y};
  const TrajectoryPoint& b = tr[cursor + 1];
  const double u = (t - a.t) / (b.t - a.t);
  return {a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u};
}

}  // namespace

size_t for_each_sample(const std::vector<Trajectory>& trajectories, double resolution,
                       const std::function<void(double, const std::vector<Point2>&)>& f,
                       size_t max_samples) {
  check_trajectories(trajectories);
  if (!(resolution > 0)) throw Error("contamination: resolution must be positive");
  std::vector<double> keys;
  for (const auto& tr : trajectories)
    for (const auto& p : tr) keys.push_back(p.t);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  const size_t n = trajectories.size();
  std::vector<size_t> cursor(n, 0);
  std::vector<Point2> from(n), to(n), at(n);
  for (size_t i = 0; i < n; ++i) from[i] = advance(trajectories[i], cursor[i], keys.front());
  size_t count = 0;
  auto emit = [&](double t, const std::vector<Point2>& positions) {
    if (++count > max_samples)
      throw Error("contamination", "more than " + std::to_string(max_samples) +
                                       " samples: a UAV jumps too far between log samples");
    f(t, positions);
  };
  const double step_limit = resolution / (1 + 1e-9);
  for (size_t k = 0; k + 1 < keys.size(); ++k) {
    const double ta = keys[k], tb = keys[k + 1];
    double longest = 0;
    for (size_t i = 0; i < n; ++i) {
      to[i] = advance(trajectories[i], cursor[i], tb);
      longest = std::max({longest, std::abs(to[i].x() - from[i].x()), std::abs(to[i].y() - from[i].y())});
    }
    const double parts = std::max(1.0, std::ceil(longest / step_limit));
    if (parts > static_cast<double>(max_samples))
      throw Error("contamination", "a UAV moves " + shortest(longest) + " m between t=" +
                                       shortest(ta) + " s and t=" + shortest(tb) + " s");
    const size_t m = static_cast<size_t>(parts);
    for (size_t j = 0; j < m; ++j) {
      const double u = static_cast<double>(j) / static_cast<double>(m);
      for (size_t i = 0; i < n; ++i)
        at[i] = Point2(from[i].x() + (to[i].x() - from[i].x()) * u, from[i].y() + (to[i].y() - from[i].y()) * u);
      emit(j == 0 ? ta : ta + (tb - ta) * u, j == 0 ? from : at);
    }
    std::swap(from, to);
  }
  emit(keys.back(), from);
  return count;
}

ContaminationReplay::ContaminationReplay(const DetectionSets& sets, size_t uavs)
    : sets_(sets), reachable_(sets.terrain().reachable) {
  const Terrain25D& t = sets.terrain();
  if (reachable_.cols != t.height.cols || reachable_.rows != t.height.rows || reachable_.size() == 0)
    throw Error("contamination: the terrain has no reachable free space E of the raster's size");
  if (uavs == 0) throw Error("contamination: a replay needs at least one UAV");
  if (uavs > std::numeric_limits<uint16_t>::max())
    throw Error("contamination: more than 65535 UAVs");
  contaminated_ = Grid<uint8_t>(reachable_.cols, reachable_.rows, 0);
  for (size_t k = 0; k < reachable_.size(); ++k)
    if (reachable_.data[k]) {
      contaminated_.data[k] = 1;
      ++free_cells_;
    }
  contaminated_count_ = free_cells_;
  coverage_ = Grid<uint16_t>(reachable_.cols, reachable_.rows, 0);
  footprint_.assign(uavs, nullptr);
  next_.assign(uavs, nullptr);
  cells_.assign(uavs, Cell{});
  previous_cells_.assign(uavs, Cell{});
}

void ContaminationReplay::step(double t, const std::vector<Point2>& positions) {
  if (positions.size() != footprint_.size())
    throw Error("contamination: " + std::to_string(positions.size()) + " positions for a team of " +
                std::to_string(footprint_.size()));
  for (size_t i = 0; i < positions.size(); ++i) next_[i] = &sets_.at_position(positions[i].x(), positions[i].y());
  leaks_.clear();
  newly_.clear();
  lost_.clear();
  const int cols = coverage_.cols;
  uint16_t* cov = coverage_.data.data();
  uint8_t* cont = contaminated_.data.data();
  const bool first = samples_ == 0;
  // Subtract the footprints that moved, then add their replacements (a UAV that moved back and
  // forth within one sample nets out; a cell covered by another UAV never reaches 0).
  if (!first)
    for (size_t i = 0; i < footprint_.size(); ++i) {
      if (next_[i] == footprint_[i]) continue;
      footprint_[i]->for_each([&](Cell c) {
        const uint32_t k = static_cast<uint32_t>(c.row) * cols + c.col;
        if (--cov[k] == 0) lost_.push_back(k);
      });
    }
  for (size_t i = 0; i < footprint_.size(); ++i) {
    if (!first && next_[i] == footprint_[i]) continue;
    next_[i]->for_each([&](Cell c) {
      const size_t k = static_cast<size_t>(c.row) * cols + c.col;
      if (cov[k]++ == 0 && cont[k]) {
        cont[k] = 0;
        --contaminated_count_;
      }
    });
  }
  if (!first) previous_cells_ = cells_;
  for (size_t i = 0; i < footprint_.size(); ++i) {
    footprint_[i] = next_[i];
    cells_[i] = next_[i]->centre();
  }
  if (first) previous_cells_ = cells_;
  // Contamination enters clear space only through cells that have just lost coverage.
  const int rows = coverage_.rows;
  const uint8_t* reach = reachable_.data.data();
  for (uint32_t k : lost_) {
    if (cov[k] != 0 || !reach[k] || cont[k]) continue;
    const int c = static_cast<int>(k % cols), r = static_cast<int>(k / cols);
    bool touches = false;
    for (int dr = -1; dr <= 1 && !touches; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int nc = c + dc, nr = r + dr;
        if ((dc || dr) && nc >= 0 && nr >= 0 && nc < cols && nr < rows &&
            cont[static_cast<size_t>(nr) * cols + nc]) {
          touches = true;
          break;
        }
      }
    if (touches) flood(k);
  }
  time_ = t;
  ++samples_;
}

void ContaminationReplay::flood(uint32_t seed) {
  const int cols = coverage_.cols, rows = coverage_.rows;
  const uint16_t* cov = coverage_.data.data();
  const uint8_t* reach = reachable_.data.data();
  uint8_t* cont = contaminated_.data.data();
  const size_t before = newly_.size();
  stack_.clear();
  stack_.push_back(seed);
  cont[seed] = 1;
  newly_.push_back(seed);
  while (!stack_.empty()) {
    const uint32_t k = stack_.back();
    stack_.pop_back();
    const int c = static_cast<int>(k % cols), r = static_cast<int>(k / cols);
    for (int dr = -1; dr <= 1; ++dr) {
      const int nr = r + dr;
      if (nr < 0 || nr >= rows) continue;
      for (int dc = -1; dc <= 1; ++dc) {
        const int nc = c + dc;
        if ((!dc && !dr) || nc < 0 || nc >= cols) continue;
        const uint32_t n = static_cast<uint32_t>(nr) * cols + nc;
        if (reach[n] && !cont[n] && cov[n] == 0) {
          cont[n] = 1;
          newly_.push_back(n);
          stack_.push_back(n);
        }
      }
    }
  }
  const size_t added = newly_.size() - before;
  contaminated_count_ += added;
  leaks_.push_back({Cell{static_cast<int>(seed % cols), static_cast<int>(seed / cols)}, added});
}

ReplayResult replay_contamination(const DetectionSets& sets, const std::vector<Trajectory>& trajectories,
                                  const ReplayOptions& options) {
  const Terrain25D& terrain = sets.terrain();
  const double res = terrain.geo.resolution;
  // Precomputing the detection sets takes about as long as the replay on Freiburg (gs-verify of
  // its flight log), so each gets half the bar.
  const double replay_from = options.precompute ? 0.5 : 0;
  if (options.precompute) {
    // First pass: the cells the UAVs visit, so their detection sets are computed in parallel.
    Grid<uint8_t> seen(terrain.height.cols, terrain.height.rows, 0);
    std::vector<Cell> cells;
    for_each_sample(
        trajectories, res,
        [&](double, const std::vector<Point2>& ps) {
          for (const Point2& p : ps) {
            const Cell c = terrain.geo.cell_of(p);
            if (!seen.inside(c))
              throw Error("contamination: UAV position (" + shortest(p.x()) + ", " +
                          shortest(p.y()) + ") is outside the elevation raster");
            if (!seen[c]) {
              seen[c] = 1;
              cells.push_back(c);
            }
          }
        },
        options.max_samples);
    sets.precompute(cells, options.threads, progress_part(options.progress, 0, replay_from));
  }
  // The replay's progress is the mission time replayed, in milliseconds; told every 256 samples
  // (a long flight has millions).
  const ProgressSink replay_progress = progress_part(options.progress, replay_from, 1);
  double first = std::numeric_limits<double>::infinity(), last = -first;
  for (const Trajectory& tr : trajectories)
    if (!tr.empty()) {
      first = std::min(first, tr.front().t);
      last = std::max(last, tr.back().t);
    }
  const size_t span_ms = last > first ? static_cast<size_t>(std::ceil((last - first) * 1000)) : 0;
  ReplayResult result;
  ContaminationReplay engine(sets, trajectories.size());
  result.free_cells = engine.free_cells();
  for_each_sample(
      trajectories, res,
      [&](double t, const std::vector<Point2>& ps) {
        engine.step(t, ps);
        result.times.push_back(t);
        result.contaminated.push_back(static_cast<uint32_t>(engine.contaminated_cells()));
        result.recontaminated.push_back(static_cast<uint32_t>(engine.newly_contaminated().size()));
        if (options.snapshot_every > 0 && (engine.samples() - 1) % options.snapshot_every == 0)
          result.snapshots.push_back({engine.samples() - 1, t, engine.contaminated()});
        if (options.on_sample) options.on_sample(engine);
        if (replay_progress && engine.samples() % 256 == 0)
          report_progress(replay_progress, static_cast<size_t>((t - first) * 1000), span_ms);
      },
      options.max_samples);
  report_progress(options.progress, 1, 1);
  if (options.snapshot_every > 0 && (result.snapshots.empty() || result.snapshots.back().sample + 1 != engine.samples()))
    result.snapshots.push_back({engine.samples() - 1, engine.time(), engine.contaminated()});
  result.final_contaminated = engine.contaminated();
  return result;
}

}  // namespace gs::visibility
