#pragma once
// Synthetic scenes for the gs-verify tests and benchmark: terrains with E set, and line-sweep plans
// and flight logs built by hand. Deterministic.
#include <vector>

#include "core/formats.h"
#include "core/raster.h"

namespace gs::testing {

// A flat, all-free field of cols × rows cells; world x ∈ [0, cols·res], y ∈ [0, rows·res]; E = all.
Terrain25D verify_open_field(int cols, int rows, double resolution);

// A horizontal corridor: `width` free rows between a wall row at the top and one at the bottom
// (walls `wall_height` metres high), `length` columns; E = the free rows.
Terrain25D verify_corridor(int length, int width, double resolution, double wall_height = 3.0);

// E = traversable cells 8-connected to `start` (or the largest component when start.col < 0).
void verify_set_reachable(Terrain25D& terrain, Cell start = Cell{-1, -1});

// A line of UAVs across y ∈ [y_low, y_high] (UAV j at the centre of the j-th of `uavs` equal
// strips), stepping along x from x_start to x_end by `step` metres per plan step at `speed` m/s.
struct LineSweep {
  int uavs = 3;
  double y_low = 0, y_high = 10;
  double x_start = 0, x_end = 10;
  double step = 0.5;   // metres per plan step
  double speed = 1.0;  // m/s
  double z = 6.0;
};
Plan line_sweep_plan(const LineSweep& sweep);

// The plan flown without dynamics and logged at `rate` Hz: step k starts when every UAV has reached
// its step k-1 waypoint; each UAV flies straight at constant speed and arrives at its planned time.
std::vector<FlightSample> flight_log_of(const Plan& plan, double rate);

}  // namespace gs::testing
