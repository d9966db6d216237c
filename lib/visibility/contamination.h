#pragma once
// Contamination replay on the grid of E (DESIGN §7), shared by gs-verify (the proof) and gs-render
// (the pictures of contamination over time).
//
// ---- The replay --------------------------------------------------------------------------------
// State: one flag per cell of E (Terrain25D::reachable), "contaminated" or "clear"; every cell of
// E starts contaminated. At each sample, with the UAVs at world positions p_1..p_n:
//   1. covered = D(p_1) ∪ .. ∪ D(p_n)  (DetectionSets::at_position: the cell containing p_i);
//   2. every covered cell of E becomes clear;
//   3. every cell of E that is not covered and is 8-connected, through uncovered cells of E, to a
//      contaminated cell becomes contaminated.
// After a sample every 8-connected component of uncovered E cells is therefore either wholly
// contaminated or wholly clear, and every covered cell is clear.
//
// ---- Computation (incremental) -----------------------------------------------------------------
// A per-cell counter holds how many UAVs cover the cell. Only UAVs whose cell changed touch it:
// first the old footprints are subtracted (cells reaching 0 are "lost" candidates), then the new
// ones added (a cell rising from 0 is cleared). Step 3 needs no full flood: before the sample no
// contaminated uncovered cell touched a clear uncovered one (components are uniform), and clearing
// cells creates no such contact, so contamination can enter clear space only through a cell that
// has just lost coverage. Every lost cell with a contaminated 8-neighbour is a seed; a flood from
// it through clear uncovered cells of E contaminates exactly what step 3 would. The cost per sample
// is the size of the footprints that moved plus the area that becomes contaminated.
//
// ---- Samples -----------------------------------------------------------------------------------
// for_each_sample() turns per-UAV trajectories into replay samples: the keyframes are the union of
// all trajectory times; a UAV's position at any time is linear between its own samples and held
// before its first and after its last. Between two consecutive keyframes the interval is split into
// n equal sub-steps, n the smallest count such that no UAV moves more than resolution/(1+1e-9) along
// either axis per sub-step, so no UAV's cell changes by more than one row or column per sample.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/geometry.h"
#include "core/raster.h"
#include "visibility/detection.h"

namespace gs::visibility {

struct TrajectoryPoint {
  double t = 0;  // seconds
  double x = 0;  // world metres
  double y = 0;
};
// One UAV's time-stamped positions, strictly increasing in time.
using Trajectory = std::vector<TrajectoryPoint>;

// Linear between samples, held before the first and after the last. `t` non-empty.
Point2 position_at(const Trajectory& trajectory, double t);

// Calls f(t, positions) for every replay sample (positions: one per trajectory, in order) as
// described above and returns the number of samples. Throws gs::Error when there is no trajectory,
// one is empty, a time is not finite or a UAV's times do not strictly increase, or the samples
// would exceed `max_samples`.
size_t for_each_sample(const std::vector<Trajectory>& trajectories, double resolution,
                       const std::function<void(double t, const std::vector<Point2>& positions)>& f,
                       size_t max_samples = 200'000'000);

// Where contamination entered clear space during one sample: the seed is a cell that had just lost
// coverage and touched a contaminated cell; `cells` is how many cells the flood from it contaminated.
struct Leak {
  Cell seed;
  size_t cells = 0;
};

// The incremental engine. Feed it samples in time order with step().
class ContaminationReplay {
 public:
  // Uses sets.terrain().reachable as E; `uavs` is the team size (every step() gives that many
  // positions). Throws gs::Error when E is missing or has the wrong size.
  ContaminationReplay(const DetectionSets& sets, size_t uavs);

  // One sample at time t with the UAVs at these world positions. Throws gs::Error on a wrong count
  // or a position outside the raster.
  void step(double t, const std::vector<Point2>& positions);

  size_t samples() const { return samples_; }  // steps taken so far
  double time() const { return time_; }        // of the last step
  const DetectionSets& sets() const { return sets_; }
  size_t uavs() const { return footprint_.size(); }

  // 1 = contaminated; cells outside E are always 0.
  const Grid<uint8_t>& contaminated() const { return contaminated_; }
  // How many UAVs cover each cell now (every traversable cell, also outside E).
  const Grid<uint16_t>& coverage() const { return coverage_; }
  size_t contaminated_cells() const { return contaminated_count_; }
  size_t free_cells() const { return free_cells_; }  // |E|

  // Cells the UAVs are in now and were in at the previous sample (equal at the first).
  const std::vector<Cell>& uav_cells() const { return cells_; }
  const std::vector<Cell>& previous_uav_cells() const { return previous_cells_; }
  const DetectionSet& footprint(size_t uav) const { return *footprint_[uav]; }

  // Of the last step: where contamination entered, and every cell it contaminated (row-major
  // indices, in flood order). Both empty when nothing was recontaminated.
  const std::vector<Leak>& leaks() const { return leaks_; }
  const std::vector<uint32_t>& newly_contaminated() const { return newly_; }

 private:
  void flood(uint32_t seed);

  const DetectionSets& sets_;
  const Grid<uint8_t>& reachable_;
  Grid<uint8_t> contaminated_;
  Grid<uint16_t> coverage_;
  size_t contaminated_count_ = 0;
  size_t free_cells_ = 0;
  size_t samples_ = 0;
  double time_ = 0;
  std::vector<const DetectionSet*> footprint_;
  std::vector<const DetectionSet*> next_;
  std::vector<Cell> cells_, previous_cells_;
  std::vector<uint32_t> lost_;
  std::vector<uint32_t> stack_;
  std::vector<Leak> leaks_;
  std::vector<uint32_t> newly_;
};

struct ContaminationSnapshot {
  size_t sample = 0;
  double t = 0;
  Grid<uint8_t> contaminated;
};

struct ReplayOptions {
  int threads = 0;         // threads that precompute the detection sets (0: one per core)
  bool precompute = true;  // compute every visited cell's D in parallel before replaying
  // Copy the contaminated grid every k samples, and always at the last one (0: never).
  size_t snapshot_every = 0;
  // Called after every sample, with the engine in its state after that sample.
  std::function<void(const ContaminationReplay&)> on_sample;
  size_t max_samples = 200'000'000;
  // Told how far the replay has got (core/progress.h): the detection sets precomputed, then the
  // mission time replayed. No effect on the replay.
  ProgressSink progress;
};

struct ReplayResult {
  std::vector<double> times;           // per sample, seconds
  std::vector<uint32_t> contaminated;  // per sample, cells of E contaminated after it
  std::vector<uint32_t> recontaminated;  // per sample, cells that turned from clear to contaminated
  std::vector<ContaminationSnapshot> snapshots;
  Grid<uint8_t> final_contaminated;
  size_t free_cells = 0;
};

// The whole replay of `trajectories` (one per UAV) over sets.terrain().
ReplayResult replay_contamination(const DetectionSets& sets, const std::vector<Trajectory>& trajectories,
                                  const ReplayOptions& options = {});

}  // namespace gs::visibility
