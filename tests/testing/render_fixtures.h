#pragma once
// Synthetic inputs for the gs-render tests: a walled room with one hole (terrain, polygon,
// bridged polygon) and, for any terrain with E, a simple west-to-east sweep with its poses, plan
// and flight log. Deterministic; geometry known exactly so tests can look up pixels.
#include <filesystem>
#include <vector>

#include "core/formats.h"
#include "core/raster.h"

namespace gs::testing {

struct RenderRoom {
  Terrain25D terrain;        // walled border, one wall block inside; E = the rest
  PolygonWithHoles polygon;  // the free area's outer rectangle and the block as a hole
  SimplePolygon simple;      // the same rectangles and one bridge from the outer bottom edge
  Cell wall_cell;            // a cell inside the block
  Cell free_cell;            // a cell of E
};

// cols × rows cells of `resolution` metres; border 2 cells; the block spans the middle
// cols/4..3·cols/4 × rows/3..2·rows/3 (rounded down). cols, rows ≥ 24.
RenderRoom render_room(int cols = 80, int rows = 60, double resolution = 0.25);

struct RenderMission {
  SweepPlan sweep;
  PoseSet poses;
  Plan plan;
  std::vector<FlightSample> flight;  // 10 Hz, every UAV at every sample
};

// Every `stride` columns from the westmost column of E to the eastmost, one step whose lines are
// the maximal north–south runs of E in that column (south end first). Poses evenly along each line,
// at most 1.6 · sensor_range apart, listed from south to north; UAV k takes the k-th pose of the
// step and holds where it is when the step has fewer poses. Arrival times at `speed` m/s plus one
// second per step; the flight log samples the linear motion between waypoints.
RenderMission column_sweep(const Terrain25D& terrain, double sensor_range, double flight_height, int stride,
                           double speed = 1.0);

// Writes polygon.json, simple.json (when the room is given), sweep.json, poses.json, plan.json
// and flight.csv into `folder`, in the formats the gs-render tool reads.
void write_render_inputs(const std::filesystem::path& folder, const RenderMission& mission,
                         const RenderRoom* room = nullptr);

}  // namespace gs::testing
