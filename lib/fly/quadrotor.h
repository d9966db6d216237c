#pragma once
// A quadrotor as a rigid body with four rotors, and its cascaded controller. See docs/flight.md.
//
// Frames: world x east, y north, z up; body x forward, y left, z up (along the thrust). Rotors in
// "+" configuration: rotor 0 on +x, 1 on +y, 2 on −x, 3 on −y, each at arm_length from the centre;
// rotors 0 and 2 spin so that their drag torque is +z, rotors 1 and 3 the opposite. Hence
//   thrust T = f0 + f1 + f2 + f3,   τx = L (f1 − f3),   τy = L (f2 − f0),
//   τz = κ (f0 − f1 + f2 − f3).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>

#include "core/motion.h"

namespace gs::fly {

// A typical small quadrotor (about 1.5 kg, 0.5 m motor-to-motor, thrust-to-weight ≈ 2.2) and the
// gains of its controller. Every value can be overridden.
struct QuadrotorParams {
  // Rigid body
  double mass = 1.5;                                    // kg
  Eigen::Vector3d inertia{0.029, 0.029, 0.055};         // kg m², principal axes = body axes
  double arm_length = 0.25;                             // m, centre to rotor axis
  double rotor_min_thrust = 0.3;                        // N per rotor (idle speed)
  double rotor_max_thrust = 8.0;                        // N per rotor
  double yaw_moment_coefficient = 0.016;                // κ, m: rotor drag torque per newton
  double linear_drag = 0.25;                            // N per (m/s), isotropic
  double angular_drag = 0.003;                          // N m per (rad/s)
  double gravity = 9.81;                                // m/s²
  // Cascaded controller: position → velocity → attitude → body rate. Gains in 1/s, per axis
  // (x, y, z for the translational loops; roll, pitch, yaw for the rotational ones).
  Eigen::Vector3d position_gain{1.0, 1.0, 1.5};
  Eigen::Vector3d velocity_gain{3.0, 3.0, 4.0};
  Eigen::Vector3d attitude_gain{8.0, 8.0, 3.0};
  Eigen::Vector3d rate_gain{25.0, 25.0, 10.0};
  double max_correction_speed = 2.0;  // m/s the position loop may add to the reference velocity
  double max_tilt = 0.61;             // rad (35°) between thrust and vertical
  double max_climb_acceleration = 5.0;    // m/s² commanded upwards
  double max_descent_acceleration = 5.0;  // m/s² commanded downwards (< g keeps thrust positive)
  double max_tilt_rate = 4.0;         // rad/s commanded roll/pitch rate
  double max_yaw_rate = 2.0;          // rad/s commanded yaw rate
  // The mission's speed limit, kept by the flown state and not only by the reference (gs-fly sets
  // it from the mission; infinite: none): the position loop may not command a speed above it. What
  // is cut is the part along the reference's direction, so a UAV that lags catches up no faster
  // than allowed while the correction across its path, which keeps it within the protocol's
  // tolerance, stays. (Acceleration is not clipped: a UAV late at the end of a leg needs to brake
  // harder than the reference, or it overshoots the waypoint beyond the tolerance; it is kept by
  // the smooth reference and acceleration_lead instead, docs/flight.md.)
  double speed_limit = std::numeric_limits<double>::infinity();  // m/s
  // How far ahead on the reference gs-fly takes the horizontal acceleration it feeds forward, s:
  // the time the attitude loops take to tilt the thrust (measured in docs/flight.md). Without it
  // the UAV falls about v × 0.14 s behind every change of speed and then overshoots the speed to
  // catch up.
  double acceleration_lead = 0.14;
};

struct QuadState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // world, m/s
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body → world
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();     // body angular velocity, rad/s
};

using RotorThrusts = std::array<double, 4>;  // N, rotors 0..3

// The model and controller of one quadrotor type, with the constants derived from its parameters
// (inverse mass and inertia, tilt limit) computed once. Stateless: one model serves a whole team.
class QuadrotorModel {
 public:
  explicit QuadrotorModel(const QuadrotorParams& params);
  const QuadrotorParams& params() const { return p_; }
  // The cascaded controller: the rotor thrusts that make `state` follow `reference` (position,
  // velocity and acceleration feed-forward) with heading `yaw` (radians from east).
  RotorThrusts control(const QuadState& state, const MotionState& reference, double yaw = 0.0) const;
  // Advances the rigid body by dt with the rotor thrusts held constant (classical RK4; the
  // attitude quaternion is renormalised after the step).
  void step(QuadState& state, const RotorThrusts& thrusts, double dt) const;

 private:
  QuadrotorParams p_;
  double inv_mass_ = 1;
  Eigen::Vector3d inv_inertia_ = Eigen::Vector3d::Ones();
  double tan_tilt_ = 0;
  double inv_2l_ = 1, inv_4k_ = 1;  // mixer: 1/(2 L), 1/(4 κ)
};

// Roll, pitch, yaw (Z-Y-X Tait–Bryan angles, radians) of an attitude.
Eigen::Vector3d euler_angles(const Eigen::Quaterniond& q);

// Rotor thrusts producing collective thrust T and body torque tau as closely as the rotor limits
// allow: collective thrust first, then roll and pitch, then yaw, each clipped to what is left.
// Every returned thrust lies in [rotor_min_thrust, rotor_max_thrust].
RotorThrusts mix(const QuadrotorParams& p, double thrust, const Eigen::Vector3d& tau);

// Convenience forms of QuadrotorModel(p).control(...) and QuadrotorModel(p).step(...).
RotorThrusts control(const QuadrotorParams& p, const QuadState& state, const MotionState& reference,
                     double yaw = 0.0);
void rk4_step(const QuadrotorParams& p, QuadState& state, const RotorThrusts& thrusts, double dt);

// A state hovering at `position`, level, with zero velocity.
QuadState hover_at(const Eigen::Vector3d& position);

}  // namespace gs::fly
