#pragma once
// gs-fly: flies a plan with simulated quadrotors under synchronised execution (DESIGN §6). See
// docs/flight.md.
#include <iosfwd>
#include <string>
#include <vector>

#include "core/formats.h"
#include "core/mission.h"
#include "core/motion.h"
#include "core/progress.h"
#include "core/raster.h"
#include "fly/quadrotor.h"

namespace gs::fly {

// How far above the mission's max_speed and max_acceleration the flown state may go, as a fraction
// of each (docs/flight.md, "Limits"; measured there: 0.6 % and 11.5 % at worst). The tests hold
// every flight to them.
inline constexpr double kSpeedTolerance = 0.02;
inline constexpr double kAccelerationTolerance = 0.15;

struct FlyOptions {
  double physics_rate = 400;        // Hz, fixed integration and control step; ≥ 200
  double log_rate = 10;             // Hz; physics_rate must be an integer multiple of it
  double position_tolerance = kProtocolTolerance;  // m: a waypoint is reached within this distance...
  double speed_tolerance = 0.3;     // m/s: ...and below this speed
  QuadrotorParams quad;
  // The controller keeps the mission's max_speed on the flown state too
  // (QuadrotorParams::speed_limit), not only on the reference.
  bool keep_limits = true;
  // Failure limits: a step fails (gs::Error) when it takes longer than
  // step_time_factor × its longest planned transfer + step_time_margin, and a UAV counts as
  // diverged when it is further than divergence_distance from its reference or its state is not
  // finite.
  double step_time_factor = 3.0;
  double step_time_margin = 60.0;   // s
  double divergence_distance = 20.0;  // m
  // Told the steps reached so far (core/progress.h); no effect on the flight.
  ProgressSink progress;
};

struct FlightResult {
  std::vector<FlightSample> samples;  // sorted by time, then UAV
  FlightSummary summary;
  // Diagnostics for tests and tools.
  std::vector<double> step_start;            // per step: when its transfers began
  std::vector<std::vector<double>> arrival;  // [uav][step]: when the UAV reached the waypoint
  double max_tracking_error = 0;             // m, largest distance to the reference trajectory
  double min_rotor_thrust = 0, max_rotor_thrust = 0;  // N, extremes of the applied thrusts
  long long physics_steps = 0;
};

// Flies `plan` over `terrain`. Each UAV starts hovering at its launch position (Plan::launch) or,
// when there is none, at its first waypoint. For every step s, each UAV follows the reference
// transfer (core/motion.h, with the mission's speed, acceleration and clearance) from its
// step-(s−1) waypoint to its step-s waypoint; it has reached the step when that reference has
// ended and it is within the position and speed tolerances of the waypoint. Step s+1 starts, for
// all UAVs at once, in the physics step in which the last UAV reaches step s; until then the
// UAVs that have arrived hover and count as waiting. The mission ends when every UAV has reached
// the last step. Deterministic: the same input gives bit-identical results.
//
// Throws gs::Error on an inconsistent plan, invalid options, a diverging UAV or a step that does
// not finish within its time limit.
FlightResult fly_plan(const Plan& plan, const Terrain25D& terrain, const Mission& mission,
                      const FlyOptions& options = {});

// Flight log: header "t,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting", one row per sample,
// numbers in the shortest form that reads back to the same double (std::to_chars; independent
// of the locale), waiting as 0 or 1.

}  // namespace gs::fly
