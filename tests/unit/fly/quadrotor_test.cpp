// Tests of the rigid-body model and controller alone.
#include "fly/quadrotor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using gs::fly::QuadrotorParams;
using gs::fly::QuadState;

constexpr double kDt = 1.0 / 400;

gs::MotionState hold(const Eigen::Vector3d& p) {
  gs::MotionState r;
  r.position = p;
  return r;
}

TEST(Quadrotor, HoverIsAnEquilibrium) {
  const QuadrotorParams p;
  QuadState s = gs::fly::hover_at({3, 4, 10});
  const auto ref = hold({3, 4, 10});
  for (int i = 0; i < 400 * 20; ++i) gs::fly::rk4_step(p, s, gs::fly::control(p, s, ref), kDt);
  EXPECT_LT((s.position - Eigen::Vector3d(3, 4, 10)).norm(), 1e-6);
  EXPECT_LT(s.velocity.norm(), 1e-6);
}

// Hover holds position: from a push (0.5 m/s sideways, 0.3 m/s down) and a 10° tilt the UAV stays
// within 0.5 m of the hover point and is back within 1 cm after 6 s.
TEST(Quadrotor, HoverRecoversFromADisturbance) {
  const QuadrotorParams p;
  QuadState s = gs::fly::hover_at({0, 0, 10});
  s.velocity = {0.5, 0.0, -0.3};
  s.attitude = Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX()) *
               Eigen::AngleAxisd(-5 * M_PI / 180, Eigen::Vector3d::UnitY());
  s.rates = {0.3, -0.2, 0.1};
  const auto ref = hold({0, 0, 10});
  double worst = 0;
  for (int i = 0; i < 400 * 6; ++i) {
    gs::fly::rk4_step(p, s, gs::fly::control(p, s, ref), kDt);
    worst = std::max(worst, (s.position - ref.position).norm());
  }
  EXPECT_LT(worst, 0.5);
  EXPECT_LT((s.position - ref.position).norm(), 0.01);
  EXPECT_LT(s.velocity.norm(), 0.01);
  EXPECT_LT(std::abs(gs::fly::euler_angles(s.attitude).x()), 1e-3);
}

struct StepResponse {
  double overshoot = 0;  // m beyond the target along the step
  double settle = 0;     // s until the error stays below 5 cm
};

StepResponse step_response(const Eigen::Vector3d& step, double duration = 12.0) {
  const QuadrotorParams p;
  QuadState s = gs::fly::hover_at({0, 0, 10});
  const auto ref = hold(Eigen::Vector3d(0, 0, 10) + step);
  const Eigen::Vector3d dir = step.normalized();
  StepResponse r;
  const int n = static_cast<int>(duration * 400);
  for (int i = 1; i <= n; ++i) {
    gs::fly::rk4_step(p, s, gs::fly::control(p, s, ref), kDt);
    const Eigen::Vector3d e = s.position - ref.position;
    r.overshoot = std::max(r.overshoot, e.dot(dir));
    if (e.norm() > 0.05) r.settle = i * kDt;
  }
  return r;
}

// Stated bounds (docs/flight.md): a 1 m step settles within 5 cm in under 4 s, overshooting by
// less than 10 cm horizontally and 5 cm vertically.
TEST(Quadrotor, OneMetreStepResponse) {
  const auto x = step_response({1, 0, 0});
  EXPECT_LT(x.settle, 4.0);
  EXPECT_LT(x.overshoot, 0.10);
  const auto y = step_response({0, -1, 0});
  EXPECT_LT(y.settle, 4.0);
  EXPECT_LT(y.overshoot, 0.10);
  const auto z = step_response({0, 0, 1});
  EXPECT_LT(z.settle, 3.0);
  EXPECT_LT(z.overshoot, 0.05);
  // Not trivially settled: the response takes time.
  EXPECT_GT(x.settle, 1.0);
}

TEST(Quadrotor, RotorLimitsAreRespectedUnderSaturation) {
  const QuadrotorParams p;
  QuadState s = gs::fly::hover_at({0, 0, 10});
  // A 30 m step up and sideways and a yaw demand saturate the rotors.
  const auto ref = hold({30, -20, 40});
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 400 * 10; ++i) {
    const auto f = gs::fly::control(p, s, ref, 1.5);
    for (double v : f) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    gs::fly::rk4_step(p, s, f, kDt);
  }
  EXPECT_GE(lo, p.rotor_min_thrust);
  EXPECT_LE(hi, p.rotor_max_thrust);
  EXPECT_DOUBLE_EQ(hi, p.rotor_max_thrust) << "the manoeuvre should saturate a rotor";
  // And it still gets there.
  for (int i = 0; i < 400 * 40; ++i) gs::fly::rk4_step(p, s, gs::fly::control(p, s, ref, 1.5), kDt);
  EXPECT_LT((s.position - ref.position).norm(), 0.05);
  EXPECT_NEAR(gs::fly::euler_angles(s.attitude).z(), 1.5, 0.01);
}

TEST(Quadrotor, MixerReproducesFeasibleWrenchesAndClipsInfeasibleOnes) {
  const QuadrotorParams p;
  const double weight = p.mass * p.gravity;
  const Eigen::Vector3d tau(0.2, -0.3, 0.02);
  const auto f = gs::fly::mix(p, weight, tau);
  const double L = p.arm_length, k = p.yaw_moment_coefficient;
  EXPECT_NEAR(f[0] + f[1] + f[2] + f[3], weight, 1e-12);
  EXPECT_NEAR(L * (f[1] - f[3]), tau.x(), 1e-12);
  EXPECT_NEAR(L * (f[2] - f[0]), tau.y(), 1e-12);
  EXPECT_NEAR(k * (f[0] - f[1] + f[2] - f[3]), tau.z(), 1e-12);
  const auto g = gs::fly::mix(p, 100.0, Eigen::Vector3d(50, -50, 5));
  for (double v : g) {
    EXPECT_GE(v, p.rotor_min_thrust);
    EXPECT_LE(v, p.rotor_max_thrust);
  }
}

TEST(Quadrotor, FreeFallWithoutThrustFollowsGravityAndDrag) {
  QuadrotorParams p;
  p.linear_drag = 0;
  QuadState s = gs::fly::hover_at({0, 0, 100});
  for (int i = 0; i < 400; ++i) gs::fly::rk4_step(p, s, {0, 0, 0, 0}, kDt);
  EXPECT_NEAR(s.position.z(), 100 - 0.5 * p.gravity, 1e-9);
  EXPECT_NEAR(s.velocity.z(), -p.gravity, 1e-9);
}

TEST(Quadrotor, EulerAngles) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX());
  const auto e = gs::fly::euler_angles(q);
  EXPECT_NEAR(e.x(), 0.1, 1e-12);
  EXPECT_NEAR(e.y(), -0.2, 1e-12);
  EXPECT_NEAR(e.z(), 0.4, 1e-12);
}

}  // namespace
