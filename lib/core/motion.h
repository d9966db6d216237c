#pragma once
// The UAV motion model shared by gs-assign (travel times) and gs-fly (reference trajectories), so
// that what is planned is what the simulated controller is asked to follow. See docs/flight.md.
//
// A transfer from waypoint A to waypoint B flies three straight legs, each with a trapezoidal
// speed profile that starts and ends at rest:
//   1. climb vertically at A from z_A to the cruise altitude z_c,
//   2. fly horizontally at z_c from (x_A, y_A) to (x_B, y_B),
//   3. descend vertically at B from z_c to z_B,
// with z_c = max(z_A, z_B, highest terrain under the horizontal leg + clearance). Legs of zero
// length take no time. When the terrain is low enough the transfer is a single horizontal leg
// followed or preceded by one vertical leg for the difference of z_A and z_B.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/geometry.h"
#include "core/mission.h"
#include "core/raster.h"

namespace gs {

// The execution protocol's tolerance (docs/certificate.md): every UAV keeps within this many
// metres (horizontally) of its reference, the segment it flies or the waypoint it hovers at, and
// a UAV has arrived only within it. gs-fly's arrival test uses it; gs-assign and gs-certify prove
// the plan for every UAV position it allows. Below half a cell of the bundled maps and Freiburg
// (0.075 m at 0.15 m), so a UAV that hovers over a cell centre stays in that cell; gs-fly's
// tracking error stays below it (flight.json: max_reference_deviation).
inline constexpr double kProtocolTolerance = 0.07;

// Horizontal distance from (x, y) to the segment (ax, ay)→(bx, by) (a point when the two ends
// coincide): how far a UAV is from its reference, the measure the protocol's tolerance bounds.
inline double distance_from_reference(double x, double y, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  const double s = len2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(x - (ax + s * dx), y - (ay + s * dy));
}

// Motion along a straight line of length `distance` from rest to rest with |v| ≤ max_speed and
// |a| ≤ max_acceleration: the trapezoid that accelerates and brakes as hard as allowed (a triangle
// when the line is too short to reach max_speed), averaged over a sliding window of `rise_time`
// seconds. The average of the trapezoid's positions over [t − rise_time, t] keeps the distance and
// both limits (an average of speeds ≤ v and of accelerations ≤ a) and makes the acceleration
// continuous: it ramps up and down in rise_time (jerk ≤ 2 max_acceleration / rise_time), which a
// quadrotor, whose acceleration follows its tilt, can track without falling behind and then
// overshooting the speed (docs/flight.md). The leg lasts rise_time longer than the trapezoid.
struct TrapezoidProfile {
  double distance = 0;
  double max_speed = 1;
  double max_acceleration = 1;
  double accel_time = 0;   // duration of the trapezoid's acceleration (and braking) phase
  double cruise_time = 0;  // duration at peak_speed
  double peak_speed = 0;
  double rise_time = 0;    // s, the averaging window (0: the plain trapezoid)

  double duration() const { return distance > 0 ? 2 * accel_time + cruise_time + rise_time : 0; }
  // Distance travelled, speed and signed acceleration at time t (clamped to [0, duration()]).
  double position(double t) const;
  double speed(double t) const;
  double acceleration(double t) const;

 private:
  double trapezoid_position(double t) const;
  double trapezoid_speed(double t) const;
  double trapezoid_integral(double t) const;  // ∫₀ᵗ trapezoid_position
};

// Throws gs::Error unless distance ≥ 0, both limits are positive and finite and rise_time is
// finite and non-negative.
TrapezoidProfile trapezoid(double distance, double max_speed, double max_acceleration, double rise_time = 0);
inline double trapezoid_time(double distance, double max_speed, double max_acceleration, double rise_time = 0) {
  return trapezoid(distance, max_speed, max_acceleration, rise_time).duration();
}

// The time in which a transfer's acceleration builds up and falls off (TrapezoidProfile::rise_time):
// about twice the time the simulated quadrotor's attitude loop takes to tilt to a new
// acceleration (docs/flight.md, measured there), so that the flown speed and acceleration stay
// within the mission's limits. Each leg lasts this much longer than the plain trapezoid.
inline constexpr double kAccelerationRiseTime = 0.15;  // s
// Above 1 m/s² the rise lengthens in proportion, so the jerk stays what it is at 1 m/s²
// (2 / 0.15 ≈ 13 m/s³): the tilt can follow it. At 4 m/s² a 0.15 s rise made the flown speed
// 5 % too high and the UAVs stray 0.15 m from a smooth reference (docs/flight.md, "Limits").
inline double acceleration_rise_time(double max_acceleration) {
  return kAccelerationRiseTime * std::max(1.0, max_acceleration);
}

// Height of the terrain at world point (x, y): the height of the cell containing it, with points
// outside the raster clamped to the nearest border cell. An empty raster has height 0.
double terrain_height_at(const Terrain25D& terrain, double x, double y);
// Highest terrain over every cell the segment a→b passes through (exact grid traversal, border
// clamped as above; cells touched only at a corner count too).
double max_terrain_along(const Terrain25D& terrain, const Point2& a, const Point2& b);
double max_terrain_along(const Terrain25D& terrain, double ax, double ay, double bx, double by);

// Reference state along a transfer.
struct MotionState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

// The transfers of one departure group (the UAVs of a step that leave together, docs/flight.md)
// are flown in lockstep: every UAV climbs; once the slowest climb is over, all fly their
// horizontal legs on one shared progress profile, the trapezoid of the group's longest leg scaled
// to each UAV's own length (so at every moment each UAV is at the same fraction of its leg and
// none exceeds the limits); then all descend. Because the horizontal positions are all the same
// affine blend of start and end, the horizontal distance between any two UAVs of the group never
// exceeds the larger of their distances at the start and at the end: a barrier of footprints that
// overlap before and after the move stays closed during it.
struct GroupTiming {
  double climb = 0;         // longest climb, seconds
  TrapezoidProfile cruise;  // the longest horizontal leg's profile
  double descend = 0;       // longest descent, seconds

  double duration() const { return climb + cruise.duration() + descend; }
};

struct Transfer {
  Point3 from, to;
  double cruise_z = 0;
  TrapezoidProfile climb, cruise, descend;  // the three legs; cruise is horizontal

  double duration() const { return climb.duration() + cruise.duration() + descend.duration(); }
  // Path length: climb + horizontal + descent, metres.
  double distance() const { return climb.distance + cruise.distance + descend.distance; }
  // State at time t since the start of the transfer; before 0 it is `from` at rest, after
  // duration() it is `to` at rest.
  MotionState at(double t) const;

  // The same transfer flown in lockstep with its group (see GroupTiming): it lasts the group's
  // duration, or no time at all when it has zero length (a UAV that holds).
  double duration(const GroupTiming& group) const { return distance() > 0 ? group.duration() : 0; }
  MotionState at(double t, const GroupTiming& group) const;
};

// Timing of a group; the transfers may include zero-length ones (UAVs that hold). A group of one
// is the transfer flown on its own: Transfer::at(t) is at(t, group_timing({this})).
GroupTiming group_timing(const std::vector<const Transfer*>& group);

// The timing each transfer of one step is flown with: the transfers marked `lockstep` that share a
// departure phase form one group; every other transfer flies on its own. gs-assign plans with this
// and gs-fly flies with it, so both agree on every arrival.
std::vector<GroupTiming> step_timings(const std::vector<Transfer>& transfers, const std::vector<int>& phase,
                                      const std::vector<char>& lockstep);

struct MotionLimits {
  double max_speed = 1;
  double max_acceleration = 1;
  double clearance = 1;
  double rise_time = kAccelerationRiseTime;  // s, TrapezoidProfile::rise_time of every leg
  static MotionLimits of(const Mission& m) {
    return {m.max_speed, m.max_acceleration, m.clearance, acceleration_rise_time(m.max_acceleration)};
  }
};

// Plans the transfer a→b over `terrain` (see the top of this file). Throws gs::Error on non-finite
// input or invalid limits.
Transfer plan_transfer(const Point3& a, const Point3& b, const Terrain25D& terrain,
                       const MotionLimits& limits);
inline Transfer plan_transfer(const Point3& a, const Point3& b, const Terrain25D& terrain,
                              const Mission& mission) {
  return plan_transfer(a, b, terrain, MotionLimits::of(mission));
}

}  // namespace gs
