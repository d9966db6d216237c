#pragma once
// UAV motion over time for the pictures that show it (trajectories, contamination, animation):
// from the flight log when given, else from the plan's waypoints at their planned arrival times.
#include <string>
#include <vector>

#include "render/render.h"
#include "visibility/contamination.h"

namespace gs::render {

struct Tracks {
  std::vector<visibility::Trajectory> paths;  // one per UAV, times strictly increasing, non-empty
  std::vector<int> uav;                       // the UAV index of each path (its colour)
  bool from_flight = false;
  double start = 0, end = 0;                  // seconds
  std::string source() const { return from_flight ? "flight log" : "plan (linear between waypoints)"; }
};

// Flight log rows grouped per UAV; rows whose time does not increase are dropped.
Tracks tracks_from_flight(const std::vector<FlightSample>& samples);
// Each UAV at its launch point at t = 0 (when the plan has one), then at waypoint k at
// planned_arrival[k]; a waypoint with the same time as the previous point replaces it.
Tracks tracks_from_plan(const Plan& plan);
// The flight log when the scene has one, else the plan. Throws gs::Error when neither is given or
// no UAV has a position.
Tracks scene_tracks(const Scene& scene);

// The plan's tracks and the flight log's, for the pictures that draw both; throws gs::Error naming
// `picture` when the scene has neither.
struct PlannedAndFlown {
  Tracks planned, flight;  // empty when not given
  bool flown = false;
  const Tracks& shown() const { return flown ? flight : planned; }  // the flight when there is one
};
PlannedAndFlown planned_and_flown(const Scene& scene, const std::string& picture);

// Length of a path in metres, and its points without their times.
double path_length(const visibility::Trajectory& path);
std::vector<Point2> points_of(const visibility::Trajectory& path);

// Times for `count` snapshots evenly from start to end, both included.
std::vector<double> snapshot_times(const Tracks& tracks, int count);

// Replays contamination (visibility::ContaminationReplay) over the tracks and calls
// `at(t, replay)` once for each of the `times` (ascending), with the engine in its state after the
// last sample at or before that time (the first sample for times before it).
void replay_at_times(const visibility::DetectionSets& sets, const Tracks& tracks, const std::vector<double>& times,
                     const std::function<void(double, const visibility::ContaminationReplay&)>& at);

}  // namespace gs::render
