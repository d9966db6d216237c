#pragma once
// Smooth runs: the plan flown through its waypoints without stopping where the execution protocol
// does not need a hold (docs/flight.md, "Smooth runs"; the protocol: docs/certificate.md).
//
// A step boundary is flown through when both steps have a single departure wave. Consecutive
// such steps form a run. In a run every UAV follows one continuous reference: a raw path that is
// piecewise linear in time (constant velocity along each leg, at rest where it holds), filtered
// by two moving averages, the first `window` = max(max_speed / max_acceleration, 1 s) long, the
// second the rise time. An average of positions keeps the raw path's speed bound; the first
// window turns a velocity jump into a ramp of at most max_acceleration whenever the raw
// velocities within one window differ by at most max_acceleration × window (checked); the second
// makes the acceleration continuous (jerk-limited). A single leg from rest to rest at full speed
// becomes exactly the smoothed trapezoid of core/motion.h.
//
// A UAV flies through a waypoint at one speed for half the filters' length on each side, so the
// raw path is straight and uniform over all the averages read there and the filtered path passes
// the waypoint at the reach time. The protocol's step k+1 starts at the run time reach[k], when
// every UAV is within kSmoothReferenceTolerance of its step-k waypoint; between two such instants
// each UAV keeps within it of its step's segment. Both are checked on the filtered paths (every
// 5 ms or 2 mm around each boundary, and at every reach time), with the acceleration bound. Where
// a UAV fails them, its speed through that waypoint is lowered, then it stops there (just in
// time, then for a whole window), and should even that fail every UAV stops there (the run is
// split). A turn holds the step's speed to what the acceleration bound allows through it, and is
// crossed at the fastest speed whose corner cut keeps within the tolerance, or, where that costs
// more, with a stop just long enough for the corner (the cut of the averages over what is left of
// the approach and the departure within the tolerance). A climb
// or descent is never blended with the flight over the ground inside a transfer (the UAV rests
// between them, so it is up before it flies over the wall), and only transfers that are one
// straight leg (the ground under them at least the clearance below both ends) are flown through.
// A run that would not be faster than stopping at every waypoint is flown stop-and-go.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/formats.h"
#include "core/motion.h"
#include "core/raster.h"

namespace gs {

enum class TrajectoryMode { stop_and_go, smooth };
const char* trajectory_name(TrajectoryMode mode);  // "stop-and-go", "smooth"
// Throws gs::Error for any other name.
TrajectoryMode trajectory_mode(const std::string& name);

// How far (horizontally) a smooth reference may stray from the protocol's reference: half the
// protocol's tolerance, the other half left for the controller's tracking error (measured below
// 0.02 m on every bundled map; flight.json's max_reference_deviation holds the sum to it).
inline constexpr double kSmoothReferenceTolerance = 0.5 * kProtocolTolerance;

// A path piecewise linear in time: at `position[0]` until `time[0]`, linear between knots, at the
// last position after the last knot. Times non-decreasing.
struct RawPath {
  std::vector<double> time;
  std::vector<Eigen::Vector3d> position;
};

// A RawPath averaged over a sliding window of `window` seconds and then of `rise` seconds (0: one
// average only). Closed form: the averages of a piecewise linear function are piecewise cubic.
class FilteredPath {
 public:
  FilteredPath() = default;
  FilteredPath(const RawPath& raw, double window, double rise);
  MotionState at(double t) const;
  double end() const;  // at rest from here on

 private:
  struct Knot {
    double t = 0;
    Eigen::Vector3d p, i1, i2;  // position relative to origin_, and its first and second integrals
  };
  // The raw position and its integrals at time t (relative to origin_).
  void integrals(double t, Eigen::Vector3d* p, Eigen::Vector3d* i1, Eigen::Vector3d* i2,
                 Eigen::Vector3d* velocity = nullptr) const;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::vector<Knot> knots_;
  double window_ = 1, rise_ = 0;
};

struct SmoothRun {
  size_t first = 0, last = 0;  // the steps flown as one run, first < last
  // Run time (from the start of step `first`) at which step k = first + j is reached: for k <
  // last the instant the next step starts; for k = last when every UAV is at rest there.
  std::vector<double> reach;
  std::vector<double> arrival;      // per UAV, run time it is at rest at its step-`last` waypoint
  std::vector<FilteredPath> paths;  // per UAV, in run time
};

struct SmoothTrajectory {
  std::vector<SmoothRun> runs;
  std::vector<int> run_of_step;  // index into runs, -1 for a step flown stop-and-go
  size_t flown_through = 0;      // boundaries inside runs
  size_t slowed = 0;             // of those, boundaries the checks had to slow (or stop at)
  size_t split = 0;              // boundaries that qualified but had to stop
  size_t stopped_runs = 0;       // runs flown stop-and-go after all, being no faster smooth
};

// The runs of `plan` (team, waypoints, launch and phases; times are not read). Deterministic.
SmoothTrajectory smooth_trajectory(const Plan& plan, const Terrain25D& terrain, const MotionLimits& limits);

// Rewrites the planned arrivals and planned_mission_time of `plan` as gs-fly flies it: the steps
// of `smooth`'s runs at their reach times, every other step by its departure waves (core/motion.h:
// step_timings). An empty `smooth` times the whole plan stop-and-go.
void time_plan(Plan& plan, const Terrain25D& terrain, const MotionLimits& limits, const SmoothTrajectory& smooth);

// How long a smooth run's reference takes to come to rest once its raw path has stopped (the two
// averages' length). A free flight (core/formats.h: kFreePhase) that begins at an inner step of a
// run leaves this long after the step starts, the UAV then at rest.
double settle_time(const MotionLimits& limits);

// Arrivals of one step flown stop-and-go from `start`: wave by wave in departure phase order,
// the barrier of each phase in lockstep. Returns the step's end (the last arrival, ≥ start).
double wave_arrivals(double start, const std::vector<Transfer>& transfers, const std::vector<int>& phase,
                     const std::vector<char>& lockstep, std::vector<double>* arrival);

}  // namespace gs
