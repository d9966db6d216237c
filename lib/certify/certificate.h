#pragma once
// The transition certificate: a proof, step by step, that a team plan keeps the search guarantee
// for every timing the execution protocol admits, not only for the one schedule gs-fly simulates.
// docs/certificate.md states the protocol and the argument; this header states what is computed.
//
// ---- The protocol ------------------------------------------------------------------------------
// A step's transfers run in waves, one per departure phase (UavPlan::phase). Wave p starts once
// every UAV of the waves before it has arrived; during wave p the UAVs of phase p fly from their
// previous waypoint to their new one, in any way and at any pace (they may stop, go back along
// the segment, or arrive at different times), while every other UAV hovers: the earlier phases at
// their new waypoints, the later ones at their previous waypoints. Step t+1 starts when every UAV
// has arrived at its step-t waypoint. A UAV free in a step (phase kFreePhase, core/formats.h) is
// in none of its waves: it flies on its own clock, and the certificate counts nothing it sees
// (it leaves the cover as the step starts; once no longer free it hovers at its waypoint from the
// start of the step, having arrived there before). Throughout, a UAV keeps within `tolerance` metres
// (horizontally) of its reference: the segment between its two waypoints while it flies, its
// waypoint while it hovers. Altitude is free (gs-verify's model sees from the cell under the UAV).
//
// ---- What a UAV guarantees to see --------------------------------------------------------------
// The cells a UAV may be in are those whose square lies within `tolerance` of its reference (the
// tube of a segment, the disc of a waypoint). What it sees at every moment, however it flies, is
// the intersection of the detection sets of those cells (visibility/detection.h, the same reading
// gs-verify replays): rest(w) while hovering at w, along(a→b) while flying. A leg longer than
// 2 (s_range + tolerance) guarantees nothing (the ends' sets are disjoint), and is not computed.
//
// ---- The certificate of one transition ---------------------------------------------------------
// State: the contaminated cells K of E (Terrain25D::reachable), 8-connected contamination as in
// gs-verify. The ideal state of step t is the discrete model's: K(0) = E − R(0) with R(t) the union
// of rest(w) over every UAV's step-t waypoint (or its launch position), and
// K(t+1) = reach(K(t) − R(t+1), E − R(t+1)): the UAVs jump to their new waypoints and
// contamination floods every uncovered cell connected to it. A wave with guaranteed cover
// G = ∪ rest(hovering) ∪ ∪ along(flying) and cover F at its end maps K to
//     W(K) = reach(Z − F, E − F),   Z = reach(K − G, E − G),
// and for every timing of the wave the contamination after it is inside W(K) when it was inside
// K before (no cell of G is ever uncovered, so contamination can only travel through E − G). The
// transition into step t+1 is certified iff the waves applied in order to K(t) give a subset of
// K(t+1). W is monotone in K, so the certified transitions compose: whatever the timing, the
// contamination at every step is inside the ideal state, and at the end inside K(T).
// The plan is certified iff every transition is and K(T) is empty (the discrete plan itself
// clears all of E).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/formats.h"
#include "core/motion.h"
#include "core/raster.h"
#include "visibility/detection.h"

namespace gs::certify {

inline constexpr double kDefaultTolerance = kProtocolTolerance;  // core/motion.h

struct CertifyOptions {
  double tolerance = kDefaultTolerance;  // metres, ≥ 0
  int threads = 0;                       // footprint intersections (0: one per core)
  size_t max_failures = 50;              // failed transitions listed in full (all are counted)
  // certify_plan tells it the steps checked so far (core/progress.h); no effect on the report.
  ProgressSink progress;
};

// A failed transition: contamination that the ideal state of `step` does not have.
struct TransitionFailure {
  int step = 0;           // the step the transition leads into (its waypoints), from 0
  int wave = 0;           // the wave during which the first leaked cell was reached
  size_t cells = 0;       // cells contaminated beyond the ideal state at the end of the step
  Cell cell;              // the leaked cell first reached (lowest row-major index among them)
  Point2 position;        // its centre, world metres
  std::vector<int> uavs;  // the two flying UAVs of that wave nearest to it (one if only one flew)
  // Where the leak got in: on the way the contamination took to the first leaked cell it reached,
  // the first cell, one that lost its cover next to the contamination of the ideal state. A UAV
  // hovering above it through the transition keeps that way shut.
  Cell door;
  Point2 door_position;
};

struct CertificateReport {
  double tolerance = 0;
  int uavs = 0;
  int steps = 0;                 // plan steps
  int transitions = 0;           // steps entered by a move of some UAV
  int certified = 0;             // transitions certified
  int waves = 0;                 // waves in all transitions
  size_t free_cells = 0;         // |E|
  size_t ideal_final_cells = 0;  // |K(T)|: cells the discrete plan leaves contaminated
  std::optional<Cell> ideal_final_cell;  // one of them (lowest row-major index)
  size_t failed_cells = 0;       // leaked cells summed over the failed transitions
  std::vector<TransitionFailure> failures;  // the first max_failures, in step order
  int failure_count = 0;                    // all of them
  bool certificate = false;      // every transition certified and K(T) empty
};

// Cells whose square lies within `tolerance` metres of the segment a→b (a == b: of the point),
// inside the cols × rows raster, in row-major order.
std::vector<Cell> tube_cells(const GeoTransform& geo, int cols, int rows, const Point2& a, const Point2& b,
                             double tolerance);

// The cells every one of `cells`' detection sets contains (row-major indices, ascending). Empty
// when `cells` is.
std::vector<uint32_t> seen_from_all(const visibility::DetectionSets& sets, const std::vector<Cell>& cells);

// One wave by the formula above, directly (whole-grid floods): `contaminated` is K (cells outside
// E are ignored), `hovering` the waypoints of the UAVs that hover, `flying` the segments of those
// that fly. Returns W(K). The reference certify_plan's incremental engine is tested against.
struct Leg {
  Point2 from, to;
};
Grid<uint8_t> wave_bound(const visibility::DetectionSets& sets, const Grid<uint8_t>& contaminated,
                         const std::vector<Point2>& hovering, const std::vector<Leg>& flying, double tolerance);

// The certificate computed one transition at a time, for a planner that repairs as it goes
// (gs-assign): check() tries the transition to a set of waypoints with given departure phases
// from the current ideal state and changes nothing; advance() then moves the ideal state there.
// The footprints of a transition are computed once, on the first check() for those waypoints, so
// trying other phases for the same waypoints costs only the floods.
class Certifier {
 public:
  // The UAVs hover at `start` (their first waypoints or launch positions). Throws gs::Error on a
  // terrain without E, a negative tolerance or a start off the raster.
  Certifier(const visibility::DetectionSets& sets, const std::vector<Point2>& start, const CertifyOptions& options);
  ~Certifier();
  Certifier(const Certifier&) = delete;
  Certifier& operator=(const Certifier&) = delete;

  // The transition from the current waypoints to `targets` (one per UAV), UAV i leaving in wave
  // phases[i] (kFreePhase: free in the step entered, see the top of this file); nullopt when
  // certified. `step` is only copied into the failure.
  std::optional<TransitionFailure> check(const std::vector<Point2>& targets, const std::vector<int>& phases,
                                         int step = 0);
  // Moves the ideal state to `targets`; only whether each phase is kFreePhase is read.
  void advance(const std::vector<Point2>& targets, const std::vector<int>& phases);

  // Whether UAV `uav` is in the cover now (it is not free). A free UAV's waypoint may be moved: it
  // is where it will be once no longer free (relocate throws gs::Error for a present UAV or a
  // point off the map).
  bool present(size_t uav) const;
  void relocate(size_t uav, const Point2& to);

  // Whether UAV `uav`, hovering at its current waypoint, is guaranteed to see `cell`; and
  // whether it will be, hovering at its target of the transition last checked.
  bool sees_now(size_t uav, Cell cell) const;
  bool sees_after(size_t uav, Cell cell) const;

  size_t free_cells() const;
  // Cells of E the ideal state has contaminated now, and the first of them in row-major order.
  size_t ideal_cells(std::optional<Cell>* first = nullptr) const;
  int waves_checked() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Certifies `plan` on sets.terrain() (see the top of this file). Throws gs::Error on a plan whose
// UAVs have different step counts, a waypoint off the raster, a negative tolerance, or a terrain
// without E.
CertificateReport certify_plan(const visibility::DetectionSets& sets, const Plan& plan,
                               const CertifyOptions& options = {});

// One line: "certified: 117 of 117 transitions, ..." or the first failure's step, wave and cell.
std::string certificate_summary(const CertificateReport& report, const GeoTransform& geo);

}  // namespace gs::certify
