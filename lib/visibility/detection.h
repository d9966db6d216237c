#pragma once
// Line of sight and detection sets on a 2.5D map (DESIGN §5, §7). Shared by gs-cover, gs-verify
// and gs-render, so every stage agrees on exactly which cells a UAV sees.
//
// ---- Definition --------------------------------------------------------------------------------
// A UAV "at cell p" flies at eye height  z_e = h(p) + h_r  above the centre of p. A target at cell
// p' is detected iff all of
//   (1) p' is inside the raster and traversable (Terrain::free or Terrain::vegetation);
//   (2) the horizontal distance between the cell centres is within the sensor range, evaluated in
//       cells as  dc² + dr² ≤ (s_range / resolution)² + 1e-9  (dc, dr: column and row offsets;
//       the 1e-9 makes a range that is a whole number of cells, such as 4.2 m / 0.15 m = 28,
//       include the cells at exactly that distance despite rounding);
//   (3) the target's top  z_t = h(p') + h_t  is visible: no intermediate cell of the Bresenham
//       ray from p to p' rises above the sight line.
// The Bresenham ray from p to p' (n = max(|dc|, |dr|) steps) is the cells q_0 = p, q_1 .. q_n = p'
// where q_i advances i cells along the major axis (the one with the larger |offset|) and
//   minor_i = sign · floor((2 i |minor| + n) / (2 n))
// cells along the minor axis (the exact line rounded to the nearest cell, ties away from the axis;
// the ray set is symmetric under the 8 reflections/rotations of the grid). Only the intermediate
// cells q_1 .. q_{n-1} are tested — both endpoints are excluded: the UAV hovers above its own cell,
// and a target's own cell never hides it (a target standing in vegetation is seen from above over
// its own shrub). Cell q_i blocks iff
//   B(q_i) > z_e + (z_t - z_e) * i / n        (evaluated in double, in exactly this order:
//                                             ((z_t - z_e) * i) / n, then added to z_e)
// where the blocking height B(q) = h(q) + (terrain(q) == vegetation ? shrub_height : 0). Walls and
// obstacles block by their height h(q) like any other cell. Heights are read as float and widened
// to double; z_e = double(h(p)) + h_r, z_t = double(h(p')) + h_t. A target at p itself (n = 0) is
// detected whenever p is traversable. The UAV cell p may be any raster cell, also a wall.
//
// A UAV at an arbitrary world position (x, y) — e.g. between two poses in a flight replay — is
// treated as being at the cell containing (x, y) (GeoTransform::cell_of), flying at that cell's
// h + h_r, whatever its actual altitude; a position outside the raster is an error.
//
// ---- Computation -------------------------------------------------------------------------------
// All cells share one RayTable: the Bresenham rays to every offset in range, merged into a trie
// (rays with a common prefix of cells share nodes) stored in preorder. D(p) walks the trie once,
// keeping the maximum slope (B(q_i) - z_e) / i of the cells passed; a target is visible iff that
// maximum is below its own slope (z_t - z_e) / n. When the two slopes are within a tiny band
// (1e-9 relative) the documented formula above is evaluated on the ray instead, so the result is
// bit-for-bit the formula's. Cost per cell: one visit per trie node (about 4 × the number of
// targets for a range of 28 cells; see RayTable::nodes), i.e. O(R²)·small factor.
// Results are memoised per cell (DetectionSets::at), thread-safe and lock-free.
#include <atomic>
#include <bit>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/mission.h"
#include "core/progress.h"
#include "core/raster.h"

namespace gs::visibility {

// The three mission parameters that fix what a UAV sees.
struct SensorModel {
  double flight_height = 6.0;  // h_r, metres above the ground under the UAV
  double sensor_range = 4.2;   // s_range, horizontal metres
  double target_height = 0.2;  // h_t, metres
  static SensorModel from(const Mission& mission) {
    return {mission.flight_height, mission.sensor_range, mission.target_height};
  }
};

// The Bresenham ray from `from` to `to` as defined above, both endpoints included (n + 1 cells).
std::vector<Cell> bresenham_ray(Cell from, Cell to);

// Condition (3) alone for one pair: true iff no intermediate cell of the ray blocks the sight line
// from the UAV above `uav` to the target top above `target`. Both cells must be inside the raster.
// O(n); the reference the fast path agrees with.
bool line_of_sight(const Terrain25D& terrain, const SensorModel& sensor, Cell uav, Cell target);

// Conditions (1)–(3): is a target at `target` detected by a UAV at `uav`? O(n).
bool detects(const Terrain25D& terrain, const SensorModel& sensor, Cell uav, Cell target);

// The offsets in range and the trie of their rays, for one range in cells. Independent of the
// terrain; shared by all detection sets computed with it.
struct RayTable {
  int radius = 0;            // R: largest |offset| along an axis
  double range_cells2 = 0;   // (s_range / resolution)² + 1e-9
  // Targets in range, sorted by (dr, dc) so that set bits enumerate cells in row-major order.
  std::vector<int16_t> target_dc, target_dr;
  // (dr + R) * (2R + 1) + (dc + R) → target index, or -1 when out of range.
  std::vector<int32_t> lookup;
  // Trie nodes in preorder; node 0 is the UAV's own cell (depth 0).
  std::vector<int16_t> node_dc, node_dr;
  std::vector<uint8_t> node_depth;       // i: the step of the ray this cell is at
  std::vector<int32_t> node_target;      // target whose ray ends here, or -1
  std::vector<int32_t> node_subtree_end; // one past the last node of this node's subtree
  int max_depth = 0;

  RayTable(double sensor_range, double resolution);
  size_t targets() const { return target_dc.size(); }
  size_t nodes() const { return node_dc.size(); }
  int32_t target_index(int dc, int dr) const {
    if (dc < -radius || dc > radius || dr < -radius || dr > radius) return -1;
    return lookup[static_cast<size_t>(dr + radius) * (2 * radius + 1) + (dc + radius)];
  }
};

// D(p): the traversable cells a UAV at `centre` detects. Stored as one bit per target of the
// shared RayTable (about 310 bytes for a range of 28 cells).
class DetectionSet {
 public:
  DetectionSet() = default;
  DetectionSet(std::shared_ptr<const RayTable> table, Cell centre);

  Cell centre() const { return centre_; }
  size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }

  bool contains(Cell c) const {
    if (!table_) return false;
    int32_t t = table_->target_index(c.col - centre_.col, c.row - centre_.row);
    return t >= 0 && ((bits_[static_cast<size_t>(t) >> 6] >> (t & 63)) & 1u);
  }
  // Calls f(Cell) for every cell of the set, in increasing row-major order.
  template <class F>
  void for_each(F&& f) const {
    for (size_t w = 0; w < bits_.size(); ++w) {
      uint64_t word = bits_[w];
      while (word) {
        size_t t = w * 64 + static_cast<size_t>(std::countr_zero(word));
        word &= word - 1;
        f(Cell{centre_.col + table_->target_dc[t], centre_.row + table_->target_dr[t]});
      }
    }
  }
  std::vector<Cell> cells() const;
  // Row-major indices (row * cols + col) into a grid of `cols` columns, sorted ascending.
  std::vector<uint32_t> indices(int cols) const;
  // grid[c] = value for every cell c of the set (the grid must have the terrain's size).
  template <class T>
  void mark(Grid<T>& grid, T value) const {
    for_each([&](Cell c) { grid.at(c.col, c.row) = value; });
  }
  // counts[c] += 1 for every cell of the set, saturating at 65535.
  void add_to(Grid<uint16_t>& counts) const;

  friend bool operator==(const DetectionSet& a, const DetectionSet& b) {
    return a.centre_ == b.centre_ && a.bits_ == b.bits_;
  }

 private:
  friend class DetectionSets;
  std::shared_ptr<const RayTable> table_;
  Cell centre_;
  std::vector<uint64_t> bits_;
  uint32_t count_ = 0;
};

// Detection sets of one terrain and sensor, memoised per UAV cell. The terrain must outlive this
// object; it is not copied. All const members are safe to call from many threads at once.
class DetectionSets {
 public:
  DetectionSets(const Terrain25D& terrain, const SensorModel& sensor);
  DetectionSets(const Terrain25D& terrain, const Mission& mission)
      : DetectionSets(terrain, SensorModel::from(mission)) {}
  ~DetectionSets();
  DetectionSets(const DetectionSets&) = delete;
  DetectionSets& operator=(const DetectionSets&) = delete;

  // D(uav), computed on first use and kept; the reference stays valid for this object's lifetime.
  // Throws gs::Error when `uav` is outside the raster.
  const DetectionSet& at(Cell uav) const;
  // D of the cell containing world position (x, y) (see the header comment). Throws gs::Error
  // when the position is outside the raster.
  const DetectionSet& at_position(double x, double y) const;
  // D(uav) without memoising it.
  DetectionSet compute(Cell uav) const;
  // Fills the cache for `cells` on `threads` threads (0 = hardware concurrency).
  // `progress` is told the cells done (from the worker threads).
  void precompute(const std::vector<Cell>& cells, int threads = 0, const ProgressSink& progress = {}) const;

  const Terrain25D& terrain() const { return terrain_; }
  const SensorModel& sensor() const { return sensor_; }
  const RayTable& table() const { return *table_; }
  size_t cached() const { return cached_.load(std::memory_order_relaxed); }

 private:
  template <bool kChecked>
  void fill(Cell uav, DetectionSet& out) const;

  struct CellData {
    double block;  // B(q)
    double top;    // z_t = h(q) + h_t when a target may be at q, NaN when not traversable
  };
  struct Node {
    int32_t offset;       // row-major index offset from the UAV cell
    int32_t target;       // RayTable target index or -1
    int32_t depth;        // i
    int32_t subtree_end;  // one past the subtree, in preorder
  };

  const Terrain25D& terrain_;
  SensorModel sensor_;
  std::shared_ptr<const RayTable> table_;
  std::vector<CellData> cells_;     // per raster cell
  std::vector<Node> nodes_;         // the trie in preorder, offsets for this raster's width
  std::vector<double> inverse_;     // 1 / i for i = 0 .. max depth
  double eps_ = 0;                  // slope band inside which the exact formula decides
  std::unique_ptr<std::atomic<DetectionSet*>[]> slots_;
  mutable std::atomic<size_t> cached_{0};
};

}  // namespace gs::visibility
