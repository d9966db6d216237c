#include "cover/invariant.h"

#include <algorithm>
#include <deque>
#include <string>
#include <unordered_map>

#include "certify/certificate.h"
#include "core/error.h"
#include "core/number.h"

namespace gs::cover {
namespace {

constexpr int kFour[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
constexpr int kEight[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

// What a UAV hovering at a pose cell sees whatever it does within the tolerance (certify's
// rest(w)), computed once per cell.
class RestSets {
 public:
  RestSets(const visibility::DetectionSets& sets, double tolerance) : sets_(sets), tolerance_(tolerance) {}
  const std::vector<uint32_t>& at(const Cell& c) {
    const Terrain25D& terrain = sets_.terrain();
    const uint32_t key = static_cast<uint32_t>(c.row) * static_cast<uint32_t>(terrain.height.cols) +
                         static_cast<uint32_t>(c.col);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    const Point2 centre = terrain.geo.cell_centre(c);
    auto cells = certify::tube_cells(terrain.geo, terrain.height.cols, terrain.height.rows, centre, centre, tolerance_);
    return cache_.emplace(key, certify::seen_from_all(sets_, cells)).first->second;
  }

 private:
  const visibility::DetectionSets& sets_;
  double tolerance_;
  std::unordered_map<uint32_t, std::vector<uint32_t>> cache_;
};

struct GridShape {
  int cols = 0, rows = 0;
  size_t index(int c, int r) const { return static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c); }
  bool inside(int c, int r) const { return c >= 0 && r >= 0 && c < cols && r < rows; }
  // Whether pred(j) holds for a neighbour j of cell index i inside the grid (at `offsets`, in
  // order; stops at the first). each_neighbour visits them all.
  template <size_t N, class Pred>
  bool any_neighbour(size_t i, const int (&offsets)[N][2], Pred&& pred) const {
    const int c = static_cast<int>(i % static_cast<size_t>(cols)), r = static_cast<int>(i / static_cast<size_t>(cols));
    for (const auto& [dc, dr] : offsets)
      if (inside(c + dc, r + dr) && pred(index(c + dc, r + dr))) return true;
    return false;
  }
  template <size_t N, class Fn>
  void each_neighbour(size_t i, const int (&offsets)[N][2], Fn&& fn) const {
    any_neighbour(i, offsets, [&](size_t j) {
      fn(j);
      return false;
    });
  }
};

// reach(K − R, E − R): every cell of E outside R 8-connected through E − R to a cell of K − R.
std::vector<uint8_t> flood(const GridShape& g, const std::vector<uint8_t>& in_e, const std::vector<uint8_t>& k,
                           const std::vector<uint8_t>& r) {
  std::vector<uint8_t> out(k.size(), 0);
  std::deque<size_t> queue;
  for (size_t i = 0; i < k.size(); ++i)
    if (k[i] && in_e[i] && !r[i]) {
      out[i] = 1;
      queue.push_back(i);
    }
  while (!queue.empty()) {
    const size_t i = queue.front();
    queue.pop_front();
    g.each_neighbour(i, kEight, [&](size_t j) {
      if (out[j] || !in_e[j] || r[j]) return;
      out[j] = 1;
      queue.push_back(j);
    });
  }
  return out;
}

std::vector<uint8_t> cover_of(const GridShape& g, RestSets& rest, const std::vector<Cell>& poses) {
  std::vector<uint8_t> r(static_cast<size_t>(g.cols) * static_cast<size_t>(g.rows), 0);
  for (const Cell& p : poses)
    for (uint32_t i : rest.at(p)) r[i] = 1;
  return r;
}

std::vector<uint8_t> e_mask(const Terrain25D& terrain) {
  const GridShape g{terrain.height.cols, terrain.height.rows};
  std::vector<uint8_t> in_e(static_cast<size_t>(g.cols) * static_cast<size_t>(g.rows), 0);
  if (terrain.reachable.size() == 0) return in_e;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) in_e[g.index(c, r)] = terrain.reachable.at(c, r) ? 1 : 0;
  return in_e;
}

}  // namespace

Grid<int32_t> first_cleared_step(const Terrain25D& terrain, const std::vector<std::vector<Cell>>& barrier,
                                 const std::vector<std::vector<Cell>>& core, const ClearedParameters& parameters) {
  const GridShape g{terrain.height.cols, terrain.height.rows};
  const std::vector<uint8_t> in_e = e_mask(terrain);
  Grid<int32_t> cleared(g.cols, g.rows, kNeverCleared);
  std::vector<uint8_t> on_line(in_e.size(), 0);
  std::vector<int32_t> near_line(in_e.size(), -1);  // 8-step distance from the step's core line cells
  std::vector<int32_t> near_old(in_e.size(), -1);   // ... and from the step before's
  std::vector<size_t> old_cells;
  std::vector<size_t> near_cells, queue, pocket, large_parts;
  std::vector<uint8_t> in_pocket(in_e.size(), 0);
  const int32_t reach = std::max(0, parameters.advance_cells);
  const int steps = static_cast<int>(barrier.size());
  for (int t = 0; t < steps; ++t) {
    const size_t ts = static_cast<size_t>(t);
    if (t == steps - 1) {  // the lines have closed: everything is behind them
      for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c)
          if (in_e[g.index(c, r)] && cleared.at(c, r) == kNeverCleared) cleared.at(c, r) = t;
      break;
    }
    for (const Cell& x : barrier[ts])
      if (g.inside(x.col, x.row) && in_e[g.index(x.col, x.row)]) on_line[g.index(x.col, x.row)] = 1;
    // How far each cell lies from the lines, up to how far they may have advanced since the step
    // before: what lies farther and was not cleared before, the lines did not pass over.
    auto mark_near = [&](const std::vector<Cell>& from, std::vector<int32_t>& near, std::vector<size_t>& cells) {
      cells.clear();
      for (const Cell& x : from)
        if (g.inside(x.col, x.row) && in_e[g.index(x.col, x.row)] && near[g.index(x.col, x.row)] < 0) {
          near[g.index(x.col, x.row)] = 0;
          cells.push_back(g.index(x.col, x.row));
        }
      for (size_t q = 0; q < cells.size(); ++q) {
        const size_t i = cells[q];
        if (near[i] >= reach) continue;
        g.each_neighbour(i, kEight, [&](size_t j) {
          if (!in_e[j] || near[j] >= 0) return;
          near[j] = near[i] + 1;
          cells.push_back(j);
        });
      }
    };
    mark_near(core[ts], near_line, near_cells);
    // ... and from the lines of the step before: what they passed over lies between the two.
    if (t > 0) mark_near(core[ts - 1], near_old, old_cells);
    auto between = [&](size_t i) { return near_line[i] >= 0 && (t == 0 || near_old[i] >= 0); };
    auto open = [&](size_t i) {
      return in_e[i] && !on_line[i] && cleared.data[i] == kNeverCleared;
    };
    auto behind_before = [&](size_t j) { return !on_line[j] && cleared.data[j] < t; };
    // What the lines passed over: open cells near them, 4-connected to what was behind them.
    queue.clear();
    for (size_t i : near_cells)
      if (open(i) && between(i) && g.any_neighbour(i, kFour, behind_before)) {
        cleared.data[i] = t;
        queue.push_back(i);
      }
    for (size_t q = 0; q < queue.size(); ++q)
      g.each_neighbour(queue[q], kFour, [&](size_t j) {
        if (!open(j) || !between(j)) return;
        cleared.data[j] = t;
        queue.push_back(j);
      });
    // Pockets: open parts no larger than one footprint enclosed by what is now behind the lines
    // (a recess of E beyond the polygon whose mouth the lines have passed) join it. A larger part
    // next to the cleared region is not a pocket but a way around the lines (a passage the
    // polygon does not have): it stays ahead, and the cells beside it are doors.
    const size_t newly = queue.size();
    for (size_t q = 0; q < newly; ++q)
      g.each_neighbour(queue[q], kFour, [&](size_t seed) {
        if (!open(seed) || in_pocket[seed]) return;
        pocket.assign(1, seed);
        in_pocket[seed] = 1;
        bool small = true;
        for (size_t p = 0; p < pocket.size() && small; ++p)
          small = !g.any_neighbour(pocket[p], kFour, [&](size_t j) {
            if (!open(j) || in_pocket[j]) return false;
            in_pocket[j] = 1;
            pocket.push_back(j);
            return pocket.size() > parameters.pocket_cells;
          });
        if (small)
          for (size_t i : pocket) cleared.data[i] = t;
        // in_pocket stays set for the rest of the step: a large part is explored once.
        for (size_t i : pocket)
          if (small) in_pocket[i] = 0;
        if (!small) large_parts.insert(large_parts.end(), pocket.begin(), pocket.end());
      });
    for (size_t i : large_parts) in_pocket[i] = 0;
    large_parts.clear();
    for (size_t i : near_cells) near_line[i] = -1;
    for (size_t i : old_cells) near_old[i] = -1;
    old_cells.clear();
    for (const Cell& x : barrier[ts])
      if (g.inside(x.col, x.row)) on_line[g.index(x.col, x.row)] = 0;
    for (const Cell& x : core[ts])
      if (g.inside(x.col, x.row) && in_e[g.index(x.col, x.row)]) {
        int32_t& v = cleared.at(x.col, x.row);
        v = std::min(v, t);
      }
  }
  return cleared;
}

namespace {

// The discrete model one step after the other, incrementally: a step's floods start only at the
// cells that lost their cover (every other clear cell next to contamination was covered before and
// still is, or it would have been contaminated already).
class IdealModel {
 public:
  IdealModel(const GridShape& g, const std::vector<uint8_t>& in_e, RestSets& rest)
      : g_(g), in_e_(in_e), rest_(rest), contaminated_(in_e), covered_(in_e.size(), 0), next_(in_e.size(), 0) {}

  const std::vector<uint8_t>& contaminated() const { return contaminated_; }
  std::vector<uint8_t>& contaminated() { return contaminated_; }

  // Moves to the poses of the next step; `flooded` receives the clear cells contaminated anew.
  // The cover stays the previous step's until commit().
  void move_to(const std::vector<Cell>& poses, std::vector<size_t>& flooded) {
    for (size_t i : next_cells_) next_[i] = 0;
    next_cells_.clear();
    for (const Cell& p : poses)
      for (uint32_t i : rest_.at(p))
        if (!next_[i]) {
          next_[i] = 1;
          next_cells_.push_back(i);
        }
    for (size_t i : next_cells_) contaminated_[i] = 0;
    flooded.clear();
    for (size_t i : cells_) {
      if (next_[i] || contaminated_[i] || !in_e_[i] || !next_to_contamination(i)) continue;
      contaminated_[i] = 1;
      flooded.push_back(i);
      for (size_t q = flooded.size() - 1; q < flooded.size(); ++q)
        g_.each_neighbour(flooded[q], kEight, [&](size_t j) {
          if (contaminated_[j] || !in_e_[j] || next_[j]) return;
          contaminated_[j] = 1;
          flooded.push_back(j);
        });
    }
  }
  void commit() {
    for (size_t i : cells_) covered_[i] = 0;
    cells_ = next_cells_;
    for (size_t i : cells_) covered_[i] = 1;
  }

 private:
  bool next_to_contamination(size_t i) const {
    return g_.any_neighbour(i, kEight, [&](size_t j) { return contaminated_[j] != 0; });
  }

  GridShape g_;
  const std::vector<uint8_t>& in_e_;
  RestSets& rest_;
  std::vector<uint8_t> contaminated_, covered_, next_;
  std::vector<size_t> cells_, next_cells_;  // the cover of the step, and of the step being tried
};

}  // namespace

std::vector<RepairStep> hold_invariant(const visibility::DetectionSets& sets, const Grid<int32_t>& cleared,
                                       const std::vector<std::vector<Cell>>& candidates,
                                       std::vector<std::vector<Cell>>& poses, double tolerance,
                                       const ProgressSink& progress, const SetCoverSettings& set_cover,
                                       SetCoverTally* tally) {
  const Terrain25D& terrain = sets.terrain();
  const GridShape g{terrain.height.cols, terrain.height.rows};
  const std::vector<uint8_t> in_e = e_mask(terrain);
  RestSets rest(sets, tolerance);
  IdealModel model(g, in_e, rest);
  // The cells that join S at each step.
  std::vector<std::vector<size_t>> joining(poses.size());
  for (size_t i = 0; i < cleared.data.size(); ++i) {
    const int32_t t = cleared.data[i];
    if (t != kNeverCleared && static_cast<size_t>(t) < poses.size()) joining[static_cast<size_t>(t)].push_back(i);
  }
  std::vector<RepairStep> report(poses.size());
  std::vector<uint8_t> in_doors(in_e.size(), 0), before;
  std::vector<uint32_t> door_index(in_e.size(), 0);  // a door's place in its step's list
  std::vector<size_t> flooded;
  auto cell_at = [&](size_t i) {
    return Cell{static_cast<int>(i % static_cast<size_t>(g.cols)), static_cast<int>(i / static_cast<size_t>(g.cols))};
  };
  for (size_t t = 0; t < poses.size(); ++t) {
    report_progress(progress, t, poses.size());
    const int32_t step = static_cast<int32_t>(t);
    auto behind = [&](size_t i) { return cleared.data[i] <= step; };
    before = model.contaminated();
    model.move_to(poses[t], flooded);
    // K(t) ∩ S(t) lies in what joins S now (K(t − 1) ∩ S(t − 1) is empty) and what was flooded.
    auto doors_now = [&] {
      std::vector<size_t> doors;
      const auto& k = model.contaminated();
      auto consider = [&](size_t i) {
        if (!k[i] || !behind(i) || in_doors[i]) return;
        const bool door = before[i] != 0 || g.any_neighbour(i, kEight, [&](size_t j) { return k[j] && !behind(j); });
        if (door) {
          in_doors[i] = 1;
          doors.push_back(i);
        }
      };
      for (size_t i : joining[t]) consider(i);
      for (size_t i : flooded) consider(i);
      return doors;
    };
    std::vector<size_t> doors = doors_now();
    report[t].doors = doors.size();
    if (!doors.empty()) {
      // Set cover of the doors; candidates: the doors, then the step's own (the greedy rule's
      // ties go to the first).
      std::vector<Cell> pool;
      for (size_t i : doors) pool.push_back(cell_at(i));
      for (const Cell& c : candidates[t]) pool.push_back(c);
      std::vector<std::vector<uint32_t>> covers(pool.size());
      for (size_t d = 0; d < doors.size(); ++d) door_index[doors[d]] = static_cast<uint32_t>(d);
      for (size_t p = 0; p < pool.size(); ++p)
        for (uint32_t i : rest.at(pool[p]))
          if (in_doors[i]) covers[p].push_back(door_index[i]);
      const SetCoverSolution solution = minimum_set_cover(covers, doors.size(), set_cover);
      if (tally) add_to(*tally, solution);
      for (size_t p : solution.chosen)
        if (std::find(poses[t].begin(), poses[t].end(), pool[p]) == poses[t].end()) {
          poses[t].push_back(pool[p]);
          ++report[t].poses;
        }
      for (size_t i : doors) in_doors[i] = 0;
      model.contaminated() = before;
      model.move_to(poses[t], flooded);
      const std::vector<size_t> left_over = doors_now();
      for (size_t i : left_over) in_doors[i] = 0;
      if (!left_over.empty()) {
        const Cell x = cell_at(left_over.front());
        const Point2 at = terrain.geo.cell_centre(x);
        throw Error("cover: step " + std::to_string(t) + ": no pose keeps cell (" + std::to_string(x.col) + ", " +
                    std::to_string(x.row) + ") at (" + metres(at.x()) + ", " + metres(at.y()) +
                    ") clear behind the lines: nothing that hovers near it sees it");
      }
    }
    model.commit();
  }
  report_progress(progress, 1, 1);
  return report;
}

size_t cells_left(const visibility::DetectionSets& sets, const std::vector<std::vector<Cell>>& poses, double tolerance) {
  const Terrain25D& terrain = sets.terrain();
  const GridShape g{terrain.height.cols, terrain.height.rows};
  const std::vector<uint8_t> in_e = e_mask(terrain);
  RestSets rest(sets, tolerance);
  IdealModel model(g, in_e, rest);
  std::vector<size_t> flooded;
  for (const auto& step : poses) {
    model.move_to(step, flooded);
    model.commit();
  }
  return static_cast<size_t>(std::count(model.contaminated().begin(), model.contaminated().end(), uint8_t{1}));
}

std::vector<IdealStep> ideal_states(const visibility::DetectionSets& sets, const Grid<int32_t>& cleared,
                                    const std::vector<std::vector<Cell>>& poses, double tolerance) {
  const Terrain25D& terrain = sets.terrain();
  const GridShape g{terrain.height.cols, terrain.height.rows};
  const std::vector<uint8_t> in_e = e_mask(terrain);
  RestSets rest(sets, tolerance);
  std::vector<uint8_t> k = in_e;
  std::vector<IdealStep> out(poses.size());
  for (size_t t = 0; t < poses.size(); ++t) {
    k = flood(g, in_e, k, cover_of(g, rest, poses[t]));
    for (size_t i = 0; i < k.size(); ++i) {
      if (!k[i]) continue;
      ++out[t].contaminated;
      if (cleared.data[i] <= static_cast<int32_t>(t)) ++out[t].leaked;
    }
  }
  return out;
}

}  // namespace gs::cover
