#include "visibility/detection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <unordered_map>

#include "core/error.h"
#include "core/limits.h"
#include "core/number.h"

namespace gs::visibility {
namespace {

// Cell i (0 ≤ i ≤ n) of the Bresenham ray from the origin to offset (dc, dr).
inline void ray_step(int dc, int dr, int i, int& out_dc, int& out_dr) {
  int adc = std::abs(dc), adr = std::abs(dr);
  int n = std::max(adc, adr);
  int sc = dc < 0 ? -1 : 1, sr = dr < 0 ? -1 : 1;
  if (n == 0) {
    out_dc = out_dr = 0;
    return;
  }
  if (adc >= adr) {
    out_dc = sc * i;
    out_dr = sr * static_cast<int>((2LL * i * adr + n) / (2LL * n));
  } else {
    out_dr = sr * i;
    out_dc = sc * static_cast<int>((2LL * i * adc + n) / (2LL * n));
  }
}

inline double blocking_height(const Terrain25D& t, int col, int row) {
  double b = static_cast<double>(t.height.at(col, row));
  if (t.terrain.at(col, row) == Terrain::vegetation) b += t.shrub_height;
  return b;
}

void check_terrain(const Terrain25D& t) {
  if (t.height.cols <= 0 || t.height.rows <= 0)
    throw Error("visibility: the elevation raster is empty");
  if (t.terrain.cols != t.height.cols || t.terrain.rows != t.height.rows)
    throw Error("visibility: terrain classes (" + std::to_string(t.terrain.cols) + "x" +
                std::to_string(t.terrain.rows) + ") and heights (" + std::to_string(t.height.cols) +
                "x" + std::to_string(t.height.rows) + ") differ in size");
  if (!(t.geo.resolution > 0)) throw Error("visibility: raster resolution must be > 0");
}

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  unsigned hc = std::thread::hardware_concurrency();
  return hc == 0 ? 1 : static_cast<int>(hc);
}

}  // namespace

std::vector<Cell> bresenham_ray(Cell from, Cell to) {
  int dc = to.col - from.col, dr = to.row - from.row;
  int n = std::max(std::abs(dc), std::abs(dr));
  std::vector<Cell> ray;
  ray.reserve(static_cast<size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    int oc, orr;
    ray_step(dc, dr, i, oc, orr);
    ray.push_back({from.col + oc, from.row + orr});
  }
  return ray;
}

bool line_of_sight(const Terrain25D& terrain, const SensorModel& sensor, Cell uav, Cell target) {
  int dc = target.col - uav.col, dr = target.row - uav.row;
  int n = std::max(std::abs(dc), std::abs(dr));
  if (n <= 1) return true;
  double ze = static_cast<double>(terrain.height[uav]) + sensor.flight_height;
  double zt = static_cast<double>(terrain.height[target]) + sensor.target_height;
  for (int i = 1; i < n; ++i) {
    int oc, orr;
    ray_step(dc, dr, i, oc, orr);
    double b = blocking_height(terrain, uav.col + oc, uav.row + orr);
    if (b > ze + (zt - ze) * i / n) return false;
  }
  return true;
}

bool detects(const Terrain25D& terrain, const SensorModel& sensor, Cell uav, Cell target) {
  if (!terrain.height.inside(uav) || !terrain.height.inside(target)) return false;
  if (!traversable(terrain.terrain[target])) return false;
  double r = sensor.sensor_range / terrain.geo.resolution;
  double dc = target.col - uav.col, dr = target.row - uav.row;
  if (dc * dc + dr * dr > r * r + 1e-9) return false;
  return line_of_sight(terrain, sensor, uav, target);
}

// ---- RayTable ----------------------------------------------------------------------------------

RayTable::RayTable(double sensor_range, double resolution) {
  if (!(resolution > 0)) throw Error("visibility: raster resolution must be > 0");
  if (!(sensor_range >= 0) || !std::isfinite(sensor_range))
    throw Error("visibility: sensor range must be a finite number ≥ 0, got " +
                shortest(sensor_range) + " m");
  double r = sensor_range / resolution;
  if (r > kMaxSensorRangeCells)
    throw Error("visibility: sensor range of " + shortest(r) + " cells is beyond the supported " +
                shortest(kMaxSensorRangeCells) + " cells");
  range_cells2 = r * r + 1e-9;
  radius = static_cast<int>(std::floor(std::sqrt(range_cells2)));
  const int side = 2 * radius + 1;
  lookup.assign(static_cast<size_t>(side) * side, -1);
  for (int dr = -radius; dr <= radius; ++dr)
    for (int dc = -radius; dc <= radius; ++dc)
      if (static_cast<double>(dc) * dc + static_cast<double>(dr) * dr <= range_cells2) {
        lookup[static_cast<size_t>(dr + radius) * side + (dc + radius)] =
            static_cast<int32_t>(target_dc.size());
        target_dc.push_back(static_cast<int16_t>(dc));
        target_dr.push_back(static_cast<int16_t>(dr));
      }

  // Build the trie: node = a distinct prefix q_0..q_i of some ray.
  struct Node {
    int dc, dr, depth, target;
    std::vector<int> children;
  };
  std::vector<Node> trie;
  trie.push_back({0, 0, 0, -1, {}});
  std::unordered_map<uint64_t, int> child_of;  // (parent, offset) → child
  auto key = [side, this](int parent, int dc, int dr) {
    return (static_cast<uint64_t>(parent) << 20) |
           static_cast<uint64_t>((dr + radius) * side + (dc + radius));
  };
  for (size_t t = 0; t < target_dc.size(); ++t) {
    int dc = target_dc[t], dr = target_dr[t];
    int n = std::max(std::abs(dc), std::abs(dr));
    int node = 0;
    for (int i = 1; i <= n; ++i) {
      int oc, orr;
      ray_step(dc, dr, i, oc, orr);
      auto [it, fresh] = child_of.try_emplace(key(node, oc, orr), static_cast<int>(trie.size()));
      if (fresh) {
        trie.push_back({oc, orr, i, -1, {}});
        trie[node].children.push_back(it->second);
      }
      node = it->second;
    }
    trie[node].target = static_cast<int>(t);
  }

  // Flatten in preorder.
  const size_t count = trie.size();
  node_dc.reserve(count);
  node_dr.reserve(count);
  node_depth.reserve(count);
  node_target.reserve(count);
  node_subtree_end.assign(count, 0);
  struct Frame {
    int node;
    size_t pos;
    size_t next_child;
  };
  std::vector<Frame> frames;
  auto enter = [&](int n) {
    size_t pos = node_dc.size();
    node_dc.push_back(static_cast<int16_t>(trie[n].dc));
    node_dr.push_back(static_cast<int16_t>(trie[n].dr));
    node_depth.push_back(static_cast<uint8_t>(trie[n].depth));
    node_target.push_back(trie[n].target);
    max_depth = std::max(max_depth, trie[n].depth);
    frames.push_back({n, pos, 0});
  };
  enter(0);
  while (!frames.empty()) {
    Frame& f = frames.back();
    const auto& ch = trie[f.node].children;
    if (f.next_child < ch.size()) {
      int c = ch[f.next_child++];
      enter(c);
    } else {
      node_subtree_end[f.pos] = static_cast<int32_t>(node_dc.size());
      frames.pop_back();
    }
  }
}

// ---- DetectionSet ------------------------------------------------------------------------------

DetectionSet::DetectionSet(std::shared_ptr<const RayTable> table, Cell centre)
    : table_(std::move(table)), centre_(centre), bits_((table_->targets() + 63) / 64, 0) {}

std::vector<Cell> DetectionSet::cells() const {
  std::vector<Cell> out;
  out.reserve(count_);
  for_each([&](Cell c) { out.push_back(c); });
  return out;
}

std::vector<uint32_t> DetectionSet::indices(int cols) const {
  std::vector<uint32_t> out;
  out.reserve(count_);
  for_each([&](Cell c) {
    out.push_back(static_cast<uint32_t>(static_cast<size_t>(c.row) * cols + c.col));
  });
  return out;
}

void DetectionSet::add_to(Grid<uint16_t>& counts) const {
  for_each([&](Cell c) {
    uint16_t& v = counts.at(c.col, c.row);
    if (v != 0xFFFF) ++v;
  });
}

// ---- DetectionSets -----------------------------------------------------------------------------

DetectionSets::DetectionSets(const Terrain25D& terrain, const SensorModel& sensor)
    : terrain_(terrain), sensor_(sensor) {
  check_terrain(terrain);
  for (double v : {sensor.flight_height, sensor.target_height, terrain.shrub_height})
    if (!std::isfinite(v)) throw Error("visibility: sensor heights must be finite");
  table_ = std::make_shared<RayTable>(sensor.sensor_range, terrain.geo.resolution);
  const size_t cells = terrain.height.size();
  cells_.resize(cells);
  double zmax = 0;
  for (int r = 0; r < terrain.height.rows; ++r)
    for (int c = 0; c < terrain.height.cols; ++c) {
      size_t i = terrain.height.index(c, r);
      float h = terrain.height.data[i];
      if (!std::isfinite(h))
        throw Error("visibility: height of cell (" + std::to_string(c) + ", " +
                    std::to_string(r) + ") is not a finite number");
      cells_[i].block = blocking_height(terrain, c, r);
      cells_[i].top = traversable(terrain.terrain.data[i])
                          ? static_cast<double>(h) + sensor.target_height
                          : std::numeric_limits<double>::quiet_NaN();
      zmax = std::max(zmax, std::abs(static_cast<double>(h)));
    }
  zmax += std::abs(sensor.flight_height) + std::abs(sensor.target_height) +
          std::abs(terrain.shrub_height);
  // Rounding of either slope form is a few ulps of zmax; this band is a million times wider.
  eps_ = 1e-9 * (1.0 + zmax);
  const RayTable& t = *table_;
  if (static_cast<double>(t.radius) * (terrain.height.cols + 1) > 2e9)
    throw Error("visibility: raster too wide for the sensor range");
  nodes_.resize(t.nodes());
  for (size_t k = 0; k < t.nodes(); ++k)
    nodes_[k] = {static_cast<int32_t>(t.node_dr[k] * terrain.height.cols + t.node_dc[k]),
                 t.node_target[k], t.node_depth[k], t.node_subtree_end[k]};
  inverse_.assign(static_cast<size_t>(t.max_depth) + 1, 0.0);
  for (int d = 1; d <= t.max_depth; ++d) inverse_[d] = 1.0 / d;
  slots_ = std::make_unique<std::atomic<DetectionSet*>[]>(cells);
  for (size_t i = 0; i < cells; ++i) slots_[i].store(nullptr, std::memory_order_relaxed);
}

DetectionSets::~DetectionSets() {
  const size_t cells = terrain_.height.size();
  for (size_t i = 0; i < cells; ++i) delete slots_[i].load(std::memory_order_relaxed);
}

template <bool kChecked>
void DetectionSets::fill(Cell uav, DetectionSet& out) const {
  const RayTable& t = *table_;
  const int cols = terrain_.height.cols, rows = terrain_.height.rows;
  const CellData* at = cells_.data() + terrain_.height.index(uav.col, uav.row);
  const double ze = static_cast<double>(terrain_.height[uav]) + sensor_.flight_height;
  const double eps = eps_;
  const double* inv = inverse_.data();
  const Node* nodes = nodes_.data();
  const size_t count_nodes = nodes_.size();

  // Along the current trie path: the max slope over depths 1..d, and each depth's B.
  constexpr int kMaxDepth = 256;  // RayTable limits the radius to 250 cells
  double max_slope[kMaxDepth], block[kMaxDepth];
  max_slope[0] = -std::numeric_limits<double>::infinity();

  uint64_t* bits = out.bits_.data();
  uint32_t count = 0;
  for (size_t k = 0; k < count_nodes; ++k) {
    const Node& node = nodes[k];
    const int d = node.depth;
    if constexpr (kChecked) {
      int c = uav.col + t.node_dc[k], r = uav.row + t.node_dr[k];
      if (c < 0 || r < 0 || c >= cols || r >= rows) {
        // Every target below lies beyond this cell, so outside the raster as well.
        k = static_cast<size_t>(node.subtree_end) - 1;
        continue;
      }
    }
    const CellData& q = at[node.offset];
    if (node.target >= 0 && q.top == q.top) {  // a target cell, traversable (top not NaN)
      bool visible;
      if (d == 0) {
        visible = true;
      } else {
        const double zt = q.top;
        const double tau = (zt - ze) * inv[d];
        const double m = max_slope[d - 1];
        if (m < tau - eps) {
          visible = true;
        } else if (m > tau + eps) {
          visible = false;
        } else {  // too close to call from the slopes: the documented formula decides
          visible = true;
          for (int i = 1; i < d; ++i)
            if (block[i] > ze + (zt - ze) * i / d) {
              visible = false;
              break;
            }
        }
      }
      if (visible) {
        bits[static_cast<size_t>(node.target) >> 6] |= uint64_t{1} << (node.target & 63);
        ++count;
      }
    }
    if (d > 0) {
      block[d] = q.block;
      max_slope[d] = std::max(max_slope[d - 1], (q.block - ze) * inv[d]);
    }
  }
  out.count_ = count;
}

DetectionSet DetectionSets::compute(Cell uav) const {
  if (!terrain_.height.inside(uav))
    throw Error("visibility: UAV cell (" + std::to_string(uav.col) + ", " +
                std::to_string(uav.row) + ") is outside the " +
                std::to_string(terrain_.height.cols) + "x" +
                std::to_string(terrain_.height.rows) + " raster");
  DetectionSet out(table_, uav);
  const int R = table_->radius;
  bool interior = uav.col - R >= 0 && uav.row - R >= 0 && uav.col + R < terrain_.height.cols &&
                  uav.row + R < terrain_.height.rows;
  if (interior)
    fill<false>(uav, out);
  else
    fill<true>(uav, out);
  return out;
}

const DetectionSet& DetectionSets::at(Cell uav) const {
  if (!terrain_.height.inside(uav)) compute(uav);  // throws the error message
  std::atomic<DetectionSet*>& slot = slots_[terrain_.height.index(uav.col, uav.row)];
  DetectionSet* have = slot.load(std::memory_order_acquire);
  if (have) return *have;
  auto fresh = std::make_unique<DetectionSet>(compute(uav));
  DetectionSet* expected = nullptr;
  if (slot.compare_exchange_strong(expected, fresh.get(), std::memory_order_acq_rel,
                                   std::memory_order_acquire)) {
    cached_.fetch_add(1, std::memory_order_relaxed);
    return *fresh.release();
  }
  return *expected;  // another thread won; both computed the same set
}

const DetectionSet& DetectionSets::at_position(double x, double y) const {
  Cell c = terrain_.geo.cell_of(x, y);
  if (!terrain_.height.inside(c))
    throw Error("visibility: UAV position (" + shortest(x) + ", " + shortest(y) +
                ") is outside the elevation raster");
  return at(c);
}

void DetectionSets::precompute(const std::vector<Cell>& cells, int threads, const ProgressSink& progress) const {
  for (const Cell& c : cells)
    if (!terrain_.height.inside(c)) compute(c);  // throws
  const int n = std::min<int>(resolve_threads(threads), static_cast<int>(std::max<size_t>(1, cells.size())));
  std::atomic<size_t> next{0};
  ProgressCounter done(progress, cells.size());
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(64)) < cells.size();) {
      const size_t end = std::min(cells.size(), i + 64);
      for (size_t j = i; j < end; ++j) at(cells[j]);
      done.advance(end - i);
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
}

}  // namespace gs::visibility
