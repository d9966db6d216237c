#include "fly/quadrotor.h"

#include <algorithm>
#include <cmath>

namespace gs::fly {

namespace {

// State as 13 numbers for the integrator: position, velocity, quaternion (w, x, y, z), body rates.
using Vec13 = std::array<double, 13>;

struct Wrench {
  double thrust;
  double tx, ty, tz;
};

struct Constants {
  double inv_mass, drag, gravity, angular_drag;
  double jx, jy, jz, ijx, ijy, ijz;
};

// ẋ for thrust along the body z axis, linear drag, gravity, and Euler's equations for the body
// rates. The quaternion is used unnormalised inside a step (it stays unit to first order); the
// step renormalises it.
inline void derivative(const Constants& c, const Vec13& x, const Wrench& w, Vec13& d) {
  const double qw = x[6], qx = x[7], qy = x[8], qz = x[9];
  const double wx = x[10], wy = x[11], wz = x[12];
  // Body z axis in the world frame: third column of the rotation matrix.
  const double b3x = 2 * (qx * qz + qw * qy);
  const double b3y = 2 * (qy * qz - qw * qx);
  const double b3z = 1 - 2 * (qx * qx + qy * qy);
  const double f = w.thrust * c.inv_mass, k = c.drag * c.inv_mass;
  d[0] = x[3];
  d[1] = x[4];
  d[2] = x[5];
  d[3] = b3x * f - k * x[3];
  d[4] = b3y * f - k * x[4];
  d[5] = b3z * f - k * x[5] - c.gravity;
  d[6] = -0.5 * (qx * wx + qy * wy + qz * wz);
  d[7] = 0.5 * (qw * wx + qy * wz - qz * wy);
  d[8] = 0.5 * (qw * wy - qx * wz + qz * wx);
  d[9] = 0.5 * (qw * wz + qx * wy - qy * wx);
  // J ω̇ = τ − ω × Jω − c ω  (principal axes)
  d[10] = (w.tx - (wy * c.jz * wz - wz * c.jy * wy) - c.angular_drag * wx) * c.ijx;
  d[11] = (w.ty - (wz * c.jx * wx - wx * c.jz * wz) - c.angular_drag * wy) * c.ijy;
  d[12] = (w.tz - (wx * c.jy * wy - wy * c.jx * wx) - c.angular_drag * wz) * c.ijz;
}

inline void axpy(Vec13& out, const Vec13& x, double h, const Vec13& k) {
  for (int i = 0; i < 13; ++i) out[i] = x[i] + h * k[i];
}

}  // namespace

QuadrotorModel::QuadrotorModel(const QuadrotorParams& params)
    : p_(params),
      inv_mass_(1.0 / params.mass),
      inv_inertia_(params.inertia.cwiseInverse()),
      tan_tilt_(std::tan(params.max_tilt)),
      inv_2l_(1.0 / (2 * params.arm_length)),
      inv_4k_(1.0 / (4 * params.yaw_moment_coefficient)) {}

Eigen::Vector3d euler_angles(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {roll, pitch, yaw};
}

namespace {

// The mixer with 1/(2L) and 1/(4κ) given.
RotorThrusts mix_with(double lo, double hi, double inv_2l, double inv_4k, double thrust,
                      const Eigen::Vector3d& tau) {
  const double base = std::clamp(thrust, 4 * lo, 4 * hi) / 4;
  // Roll acts on rotors 1/3, pitch on 0/2, symmetrically about `base`.
  const double margin = std::min(base - lo, hi - base);
  const double dx = std::clamp(tau.x() * inv_2l, -margin, margin);
  const double dy = std::clamp(tau.y() * inv_2l, -margin, margin);
  RotorThrusts f{base - dy, base + dx, base + dy, base - dx};
  // Yaw adds dz to rotors 0/2 and removes it from 1/3, within what the limits leave.
  const double up = std::min({hi - f[0], hi - f[2], f[1] - lo, f[3] - lo});
  const double down = std::min({f[0] - lo, f[2] - lo, hi - f[1], hi - f[3]});
  const double dz = std::clamp(tau.z() * inv_4k, -std::max(down, 0.0), std::max(up, 0.0));
  f[0] += dz;
  f[2] += dz;
  f[1] -= dz;
  f[3] -= dz;
  for (double& v : f) v = std::clamp(v, lo, hi);  // guards rounding only
  return f;
}

}  // namespace

namespace {
// `command` shortened to at most `limit` by cutting its part along `path` first (the direction the
// reference moves in): the part across the path is what keeps the UAV on its segment. Without a
// path direction (the reference at rest) the whole command is scaled.
Eigen::Vector3d within_limit(const Eigen::Vector3d& command, const Eigen::Vector3d& path, double limit) {
  const double norm = command.norm();
  if (!(norm > limit)) return command;
  const double path_norm = path.norm();
  if (!(path_norm > 0)) return command * (limit / norm);
  const Eigen::Vector3d along_unit = path / path_norm;
  const double along = command.dot(along_unit);
  const Eigen::Vector3d across = command - along * along_unit;
  const double across_norm = across.norm();
  if (across_norm >= limit) return across * (limit / across_norm);
  return across + std::copysign(std::sqrt(limit * limit - across_norm * across_norm), along) * along_unit;
}
}  // namespace

RotorThrusts mix(const QuadrotorParams& p, double thrust, const Eigen::Vector3d& tau) {
  return mix_with(p.rotor_min_thrust, p.rotor_max_thrust, 1.0 / (2 * p.arm_length),
                  1.0 / (4 * p.yaw_moment_coefficient), thrust, tau);
}

RotorThrusts QuadrotorModel::control(const QuadState& s, const MotionState& ref, double yaw) const {
  const auto& p = p_;
  const double g = p.gravity;
  // Position loop → velocity command.
  Eigen::Vector3d correction = p.position_gain.cwiseProduct(ref.position - s.position);
  const double horizontal = correction.head<2>().norm();
  if (horizontal > p.max_correction_speed) correction.head<2>() *= p.max_correction_speed / horizontal;
  correction.z() = std::clamp(correction.z(), -p.max_correction_speed, p.max_correction_speed);
  const Eigen::Vector3d path = ref.velocity.squaredNorm() > 0 ? ref.velocity : ref.acceleration;
  const Eigen::Vector3d v_cmd = within_limit(ref.velocity + correction, path, p.speed_limit);
  // Velocity loop → acceleration command (with feed-forward and drag compensation).
  Eigen::Vector3d a_cmd = ref.acceleration + p.velocity_gain.cwiseProduct(v_cmd - s.velocity) +
                          (p.linear_drag * inv_mass_) * s.velocity;
  a_cmd.z() = std::clamp(a_cmd.z(), -p.max_descent_acceleration, p.max_climb_acceleration);
  const double lift = a_cmd.z() + g;  // > 0 while max_descent_acceleration < g
  const double max_horizontal = std::max(lift, 0.0) * tan_tilt_;
  const double ah = a_cmd.head<2>().norm();
  if (ah > max_horizontal) a_cmd.head<2>() *= max_horizontal / ah;
  Eigen::Vector3d force = p.mass * (a_cmd + Eigen::Vector3d(0, 0, g));
  if (force.z() < 1e-6) force.z() = 1e-6;
  // Collective thrust: the force's component along the current body z axis.
  const Eigen::Quaterniond& q = s.attitude;
  const Eigen::Vector3d b3(2 * (q.x() * q.z() + q.w() * q.y()), 2 * (q.y() * q.z() - q.w() * q.x()),
                           1 - 2 * (q.x() * q.x() + q.y() * q.y()));
  const double thrust = force.dot(b3);
  // Desired attitude: heading `yaw`, then the shortest tilt that takes the body z axis onto the
  // force direction: q_d = q_yaw ⊗ q_tilt.
  Eigen::Vector3d v = force.normalized();
  double cy = 1, sy = 0;  // cos and sin of yaw/2
  if (yaw != 0) {
    cy = std::cos(0.5 * yaw);
    sy = std::sin(0.5 * yaw);
    // Express the force direction in the heading frame: v ← R_z(−yaw) v.
    const double c = cy * cy - sy * sy, sn = 2 * sy * cy;
    v = Eigen::Vector3d(c * v.x() + sn * v.y(), -sn * v.x() + c * v.y(), v.z());
  }
  const double tilt_norm = std::sqrt(2 * (1 + v.z()));
  const Eigen::Quaterniond tilt((1 + v.z()) / tilt_norm, -v.y() / tilt_norm, v.x() / tilt_norm, 0);
  const Eigen::Quaterniond qd = Eigen::Quaterniond(cy, 0, 0, sy) * tilt;
  // Attitude loop → body rate command, from the error quaternion q⁻¹ q_d (shortest way round).
  Eigen::Quaterniond qe = q.conjugate() * qd;
  if (qe.w() < 0) qe.coeffs() = -qe.coeffs();
  Eigen::Vector3d rate_cmd = 2.0 * p.attitude_gain.cwiseProduct(qe.vec());
  rate_cmd.x() = std::clamp(rate_cmd.x(), -p.max_tilt_rate, p.max_tilt_rate);
  rate_cmd.y() = std::clamp(rate_cmd.y(), -p.max_tilt_rate, p.max_tilt_rate);
  rate_cmd.z() = std::clamp(rate_cmd.z(), -p.max_yaw_rate, p.max_yaw_rate);
  // Rate loop → body torque, cancelling the gyroscopic term.
  const Eigen::Vector3d Jw = p.inertia.cwiseProduct(s.rates);
  const Eigen::Vector3d tau =
      p.inertia.cwiseProduct(p.rate_gain.cwiseProduct(rate_cmd - s.rates)) + s.rates.cross(Jw);
  return mix_with(p.rotor_min_thrust, p.rotor_max_thrust, inv_2l_, inv_4k_, thrust, tau);
}

void QuadrotorModel::step(QuadState& state, const RotorThrusts& f, double dt) const {
  const auto& p = p_;
  const double L = p.arm_length, k = p.yaw_moment_coefficient;
  const Wrench w{f[0] + f[1] + f[2] + f[3], L * (f[1] - f[3]), L * (f[2] - f[0]),
                 k * (f[0] - f[1] + f[2] - f[3])};
  const Constants c{inv_mass_,    p.linear_drag,  p.gravity,      p.angular_drag,
                    p.inertia.x(), p.inertia.y(), p.inertia.z(), inv_inertia_.x(),
                    inv_inertia_.y(), inv_inertia_.z()};
  const Vec13 x{state.position.x(), state.position.y(), state.position.z(),
                state.velocity.x(), state.velocity.y(), state.velocity.z(),
                state.attitude.w(), state.attitude.x(), state.attitude.y(), state.attitude.z(),
                state.rates.x(),    state.rates.y(),    state.rates.z()};
  Vec13 k1, k2, k3, k4, tmp;
  derivative(c, x, w, k1);
  axpy(tmp, x, 0.5 * dt, k1);
  derivative(c, tmp, w, k2);
  axpy(tmp, x, 0.5 * dt, k2);
  derivative(c, tmp, w, k3);
  axpy(tmp, x, dt, k3);
  derivative(c, tmp, w, k4);
  const double h = dt / 6.0;
  for (int i = 0; i < 13; ++i) tmp[i] = x[i] + h * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  state.position = {tmp[0], tmp[1], tmp[2]};
  state.velocity = {tmp[3], tmp[4], tmp[5]};
  state.attitude = Eigen::Quaterniond(tmp[6], tmp[7], tmp[8], tmp[9]).normalized();
  state.rates = {tmp[10], tmp[11], tmp[12]};
}

RotorThrusts control(const QuadrotorParams& p, const QuadState& state, const MotionState& reference,
                     double yaw) {
  return QuadrotorModel(p).control(state, reference, yaw);
}

void rk4_step(const QuadrotorParams& p, QuadState& state, const RotorThrusts& thrusts, double dt) {
  QuadrotorModel(p).step(state, thrusts, dt);
}

QuadState hover_at(const Eigen::Vector3d& position) {
  QuadState s;
  s.position = position;
  return s;
}

}  // namespace gs::fly
