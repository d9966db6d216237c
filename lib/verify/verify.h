#pragma once
// gs-verify: an independent proof of the search guarantee by replaying contamination on the grid
// of E (DESIGN §7; the replay itself is visibility/contamination.h). See docs/verify.md.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/formats.h"
#include "core/json_io.h"
#include "core/mission.h"
#include "core/raster.h"
#include "visibility/contamination.h"

namespace gs::verify {

struct VerifyOptions {
  int threads = 0;                   // detection-set precomputation (0: one per core)
  size_t max_fraction_points = 1000; // cleared fraction over time is subsampled to at most this
  size_t max_regions = 20;           // contaminated regions listed at the end, largest first
  // How near the source of a recontamination a footprint must be to be named as its cause (see
  // Recontamination); metres, 0 = 2 × sensor range.
  double gap_distance = 0;
  // Called after every replay sample (e.g. by gs-render to draw contamination over time).
  std::function<void(const visibility::ContaminationReplay&)> on_sample;
  // Told how far the replay has got (core/progress.h); no effect on the report.
  ProgressSink progress;
};

// How contamination first got back into cleared space. The entry cell is where it came in (the
// seed of the largest leak at that sample: a cell that had just lost coverage); the source is an
// old contaminated cell next to it. With each UAV's footprint cell nearest to the source, `kind`:
//   "gap"       — the nearest footprint, uavs[0], and another, uavs[1], are both within
//                 gap_distance of the source and on opposite sides of it (the directions to them
//                 make an angle of 90° or more): contamination passed between them;
//   "behind"    — only uavs[0] is near on that side and it covered the entry cell at the sample
//                 before: it moved on and left the cell open behind it;
//   "beside"    — only uavs[0] is near, but another UAV left the entry cell: contamination came
//                 along the edge of uavs[0]'s footprint;
//   "unguarded" — no footprint within gap_distance of the source; uavs[0] is the nearest UAV.
struct Recontamination {
  double t = 0;        // seconds
  size_t sample = 0;   // replay sample index
  Cell cell;           // where it entered: a cell that had just lost coverage
  Point2 position;     // that cell's centre, world metres
  size_t cells = 0;    // cells recontaminated at that sample (all entry points)
  std::string kind;
  std::vector<int> uavs;      // the UAVs the cause names (ids as in the input, from 0)
  std::vector<int> left_by;   // UAVs whose footprint held the cell at the sample before
  double distance = 0;        // metres from the cell to the nearest footprint named
  std::string cause;          // "gap between UAV 2 and UAV 5", "behind UAV 3", ...
};

struct ContaminatedRegion {
  size_t cells = 0;
  double area = 0;            // m²
  Cell cell;                  // the region's cell nearest to its centroid
  Point2 position;            // centre of that cell
  Point2 min, max;            // bounding box of the region's cell centres, world metres
};

struct FractionPoint {
  double t = 0;         // seconds
  double cleared = 0;   // fraction of E not contaminated, 0..1
};

struct VerifyReport {
  std::string source;         // "plan", "flight-log" or "trajectories"
  int uavs = 0;
  size_t free_cells = 0;      // |E|
  double cell_area = 0;       // m²
  size_t samples = 0;
  double start_time = 0, end_time = 0;  // seconds
  bool guarantee = false;     // no cell of E contaminated after the last sample
  size_t contaminated_cells = 0;        // at the end
  std::vector<ContaminatedRegion> regions;  // at the end, largest first (at most max_regions)
  size_t region_count = 0;                  // all of them
  std::optional<double> all_clear_time;     // first sample with nothing contaminated
  std::optional<Recontamination> first_recontamination;
  // When the guarantee fails: the earliest sample at which a cell became contaminated again and
  // stayed so to the end: where the contamination that defeated the plan entered (the first
  // recontamination is often harmless: a footprint ahead of the line that let go of cells the line
  // has yet to reach). Unset when the guarantee holds or nothing that ends contaminated was ever
  // clear.
  std::optional<Recontamination> lasting_recontamination;
  size_t recontamination_events = 0;  // samples at which some clear cell became contaminated
  size_t recontaminated_cells = 0;    // summed over those samples
  std::vector<FractionPoint> cleared_fraction;
  size_t detection_sets = 0;          // distinct UAV cells whose D was computed
};

// The replay of one trajectory per UAV (index = UAV id).
VerifyReport verify_trajectories(const Terrain25D& terrain, const Mission& mission,
                                 const std::vector<visibility::Trajectory>& trajectories,
                                 const VerifyOptions& options = {});

// Flight-log rows (any order) grouped per UAV; every UAV id from 0 to the largest must have rows.
std::vector<visibility::Trajectory> flight_log_trajectories(const std::vector<FlightSample>& samples);
VerifyReport verify_flight_log(const Terrain25D& terrain, const Mission& mission,
                               const std::vector<FlightSample>& samples, const VerifyOptions& options = {});

// A plan flown as the replay assumes (docs/verify.md): step k starts when the last UAV has reached
// its step-(k-1) waypoint, T(k-1) = max over UAVs of planned_arrival[k-1] (T(-1) = 0, from the
// launch positions or, without them, from the step-0 waypoints); each UAV then flies a straight
// line at constant speed to its step-k waypoint, arriving at max(planned_arrival[k], T(k-1)), and
// waits there. Throws gs::Error on a plan that moves a UAV in no time.
std::vector<visibility::Trajectory> plan_trajectories(const Plan& plan);
VerifyReport verify_plan(const Terrain25D& terrain, const Mission& mission, const Plan& plan,
                         const VerifyOptions& options = {});

// One line for the user when the guarantee failed: "guarantee violated: N cells contaminated at the
// end; first recontamination at t=41.3 s, cell (120, 88), gap between UAV 2 and UAV 5".
std::string failure_summary(const VerifyReport& report);

// The body of a gs-verify/1 document (schemas/verify.schema.json).
Json verify_body(const VerifyReport& report);

}  // namespace gs::verify
