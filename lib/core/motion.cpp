#include "core/motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/number.h"

namespace gs {

namespace {

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

TrapezoidProfile trapezoid(double distance, double max_speed, double max_acceleration, double rise_time) {
  if (!finite_positive(max_speed))
    throw Error("motion", "max_speed must be positive and finite, got " + shortest(max_speed) + " m/s");
  if (!finite_positive(max_acceleration))
    throw Error("motion", "max_acceleration must be positive and finite, got " +
                              shortest(max_acceleration) + " m/s^2");
  if (!(std::isfinite(distance) && distance >= 0))
    throw Error("motion", "distance must be finite and non-negative, got " + shortest(distance) + " m");
  if (!(std::isfinite(rise_time) && rise_time >= 0))
    throw Error("motion", "rise time must be finite and non-negative, got " + shortest(rise_time) + " s");
  TrapezoidProfile p;
  p.distance = distance;
  p.max_speed = max_speed;
  p.max_acceleration = max_acceleration;
  p.rise_time = rise_time;
  if (distance == 0) return p;
  // Distance needed to reach max_speed and stop again: v²/a.
  if (distance >= max_speed * max_speed / max_acceleration) {
    p.peak_speed = max_speed;
    p.accel_time = max_speed / max_acceleration;
    p.cruise_time = (distance - max_speed * max_speed / max_acceleration) / max_speed;
  } else {
    p.peak_speed = std::sqrt(distance * max_acceleration);
    p.accel_time = p.peak_speed / max_acceleration;
    p.cruise_time = 0;
  }
  return p;
}

double TrapezoidProfile::trapezoid_position(double t) const {
  const double total = 2 * accel_time + cruise_time;
  if (t <= 0) return 0;
  if (t >= total) return distance;
  const double a = max_acceleration;
  if (t < accel_time) return 0.5 * a * t * t;
  if (t < accel_time + cruise_time) return 0.5 * a * accel_time * accel_time + peak_speed * (t - accel_time);
  const double rest = total - t;
  return distance - 0.5 * a * rest * rest;
}

double TrapezoidProfile::trapezoid_speed(double t) const {
  const double total = 2 * accel_time + cruise_time;
  if (t <= 0 || t >= total) return 0;
  if (t < accel_time) return max_acceleration * t;
  if (t < accel_time + cruise_time) return peak_speed;
  return max_acceleration * (total - t);
}

// The trapezoid is symmetric (position(T − u) = distance − position(u)), so its integral over
// [0, T] is distance · T / 2, and the braking part integrates from that end.
double TrapezoidProfile::trapezoid_integral(double t) const {
  const double total = 2 * accel_time + cruise_time, a = max_acceleration;
  if (t <= 0) return 0;
  if (t >= total) return 0.5 * distance * total + distance * (t - total);
  if (t < accel_time) return a * t * t * t / 6;
  if (t < accel_time + cruise_time) {
    const double u = t - accel_time;
    return a * accel_time * accel_time * accel_time / 6 + 0.5 * a * accel_time * accel_time * u +
           0.5 * peak_speed * u * u;
  }
  const double rest = total - t;
  return 0.5 * distance * total - distance * rest + a * rest * rest * rest / 6;
}

double TrapezoidProfile::position(double t) const {
  if (distance == 0 || t <= 0) return 0;
  if (t >= duration()) return distance;
  if (rise_time == 0) return trapezoid_position(t);
  return (trapezoid_integral(t) - trapezoid_integral(t - rise_time)) / rise_time;
}

double TrapezoidProfile::speed(double t) const {
  if (distance == 0 || t <= 0 || t >= duration()) return 0;
  if (rise_time == 0) return trapezoid_speed(t);
  return (trapezoid_position(t) - trapezoid_position(t - rise_time)) / rise_time;
}

double TrapezoidProfile::acceleration(double t) const {
  if (distance == 0 || t < 0 || t >= duration()) return 0;
  if (rise_time == 0) {
    if (t < accel_time) return max_acceleration;
    if (t < accel_time + cruise_time) return 0;
    return -max_acceleration;
  }
  return (trapezoid_speed(t) - trapezoid_speed(t - rise_time)) / rise_time;
}

double terrain_height_at(const Terrain25D& terrain, double x, double y) {
  const auto& h = terrain.height;
  if (h.cols <= 0 || h.rows <= 0) return 0;
  Cell c = terrain.geo.cell_of(x, y);
  c.col = std::clamp(c.col, 0, h.cols - 1);
  c.row = std::clamp(c.row, 0, h.rows - 1);
  return h[c];
}

double max_terrain_along(const Terrain25D& terrain, const Point2& a, const Point2& b) {
  return max_terrain_along(terrain, a.x(), a.y(), b.x(), b.y());
}

double max_terrain_along(const Terrain25D& terrain, double ax, double ay, double bx, double by) {
  const auto& h = terrain.height;
  if (h.cols <= 0 || h.rows <= 0) return 0;
  const auto& g = terrain.geo;
  // Continuous grid coordinates: u grows with columns (east), w with rows (south).
  const double u0 = (ax - g.origin_x) / g.resolution, w0 = (g.origin_y - ay) / g.resolution;
  const double u1 = (bx - g.origin_x) / g.resolution, w1 = (g.origin_y - by) / g.resolution;
  double best = -std::numeric_limits<double>::infinity();
  auto visit = [&](long long col, long long row) {
    const int c = static_cast<int>(std::clamp<long long>(col, 0, h.cols - 1));
    const int r = static_cast<int>(std::clamp<long long>(row, 0, h.rows - 1));
    const double v = h.at(c, r);
    if (v > best) best = v;  // NaN (no data) never wins
  };
  long long col = static_cast<long long>(std::floor(u0)), row = static_cast<long long>(std::floor(w0));
  const long long col_end = static_cast<long long>(std::floor(u1));
  const long long row_end = static_cast<long long>(std::floor(w1));
  const double du = u1 - u0, dw = w1 - w0;
  const int step_c = du > 0 ? 1 : (du < 0 ? -1 : 0);
  const int step_r = dw > 0 ? 1 : (dw < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  // Parameter (0..1 along the segment) of the next column / row boundary, and the step between.
  const double dt_c = step_c != 0 ? 1.0 / std::abs(du) : inf;
  const double dt_r = step_r != 0 ? 1.0 / std::abs(dw) : inf;
  double next_c = step_c > 0 ? (std::floor(u0) + 1 - u0) * dt_c
                  : step_c < 0 ? (u0 - std::floor(u0)) * dt_c
                               : inf;
  double next_r = step_r > 0 ? (std::floor(w0) + 1 - w0) * dt_r
                  : step_r < 0 ? (w0 - std::floor(w0)) * dt_r
                               : inf;
  visit(col, row);
  // The number of boundary crossings is bounded; the guard protects against rounding.
  long long budget = std::llabs(col_end - col) + std::llabs(row_end - row) + 2;
  while ((col != col_end || row != row_end) && budget-- > 0) {
    if (next_c < next_r) {
      if (next_c > 1) break;
      col += step_c;
      next_c += dt_c;
    } else if (next_r < next_c) {
      if (next_r > 1) break;
      row += step_r;
      next_r += dt_r;
    } else {  // through a corner: both neighbours touch the segment, count them
      if (next_c > 1) break;
      visit(col + step_c, row);
      visit(col, row + step_r);
      col += step_c;
      row += step_r;
      next_c += dt_c;
      next_r += dt_r;
    }
    visit(col, row);
  }
  visit(col_end, row_end);
  return best == -std::numeric_limits<double>::infinity() ? 0 : best;
}

// Flown alone, a transfer is a group of one.
MotionState Transfer::at(double t) const { return at(t, group_timing({this})); }

GroupTiming group_timing(const std::vector<const Transfer*>& group) {
  GroupTiming g;
  const Transfer* longest = nullptr;
  for (const Transfer* t : group) {
    g.climb = std::max(g.climb, t->climb.duration());
    g.descend = std::max(g.descend, t->descend.duration());
    if (!longest || t->cruise.distance > longest->cruise.distance) longest = t;
  }
  if (longest) g.cruise = longest->cruise;
  return g;
}

std::vector<GroupTiming> step_timings(const std::vector<Transfer>& transfers, const std::vector<int>& phase,
                                      const std::vector<char>& lockstep) {
  const size_t n = transfers.size();
  if (phase.size() != n || lockstep.size() != n)
    throw Error("motion", "step timings need one phase and one lockstep flag per transfer");
  std::vector<GroupTiming> timing(n);
  int phases = 0;
  for (size_t i = 0; i < n; ++i) {
    if (lockstep[i]) phases = std::max(phases, phase[i] + 1);
    else timing[i] = group_timing({&transfers[i]});
  }
  for (int p = 0; p < phases; ++p) {
    std::vector<const Transfer*> group;
    for (size_t i = 0; i < n; ++i)
      if (lockstep[i] && phase[i] == p) group.push_back(&transfers[i]);
    const GroupTiming shared = group_timing(group);
    for (size_t i = 0; i < n; ++i)
      if (lockstep[i] && phase[i] == p) timing[i] = shared;
  }
  return timing;
}

MotionState Transfer::at(double t, const GroupTiming& group) const {
  MotionState s;
  if (distance() <= 0 || t >= group.duration()) {
    s.position = {to.x, to.y, to.z};
    return s;
  }
  const double t1 = group.climb;
  const double t2 = t1 + group.cruise.duration();
  if (t <= 0) {
    s.position = {from.x, from.y, from.z};
    return s;
  }
  if (t < t1) {  // climbing, then holding at cruise height until the whole group has climbed
    const double tau = std::min(t, climb.duration());
    s.position = {from.x, from.y, from.z + climb.position(tau)};
    s.velocity.z() = climb.speed(tau);
    s.acceleration.z() = climb.acceleration(tau);
    return s;
  }
  if (t < t2) {
    const double tau = t - t1;
    Eigen::Vector2d leg(to.x - from.x, to.y - from.y);
    // The shared profile runs over the group's longest leg; this UAV covers its own leg in the
    // same time, at speeds and accelerations scaled by the ratio of the lengths (≤ 1).
    const double scale = group.cruise.distance > 0 ? 1.0 / group.cruise.distance : 0.0;
    const Eigen::Vector2d xy = Eigen::Vector2d(from.x, from.y) + leg * (group.cruise.position(tau) * scale);
    s.position = {xy.x(), xy.y(), cruise_z};
    s.velocity.head<2>() = leg * (group.cruise.speed(tau) * scale);
    s.acceleration.head<2>() = leg * (group.cruise.acceleration(tau) * scale);
    return s;
  }
  const double tau = t - t2;
  if (tau >= descend.duration()) {  // down, and at rest until the group's end
    s.position = {to.x, to.y, to.z};
    return s;
  }
  s.position = {to.x, to.y, cruise_z - descend.position(tau)};
  s.velocity.z() = -descend.speed(tau);
  s.acceleration.z() = -descend.acceleration(tau);
  return s;
}

Transfer plan_transfer(const Point3& a, const Point3& b, const Terrain25D& terrain,
                       const MotionLimits& limits) {
  for (double v : {a.x, a.y, a.z, b.x, b.y, b.z})
    if (!std::isfinite(v)) throw Error("motion", "transfer endpoint is not finite");
  if (!(std::isfinite(limits.clearance) && limits.clearance >= 0))
    throw Error("motion", "clearance must be finite and non-negative");
  Transfer tr;
  tr.from = a;
  tr.to = b;
  const double horizontal = std::hypot(b.x - a.x, b.y - a.y);
  double cruise = std::max(a.z, b.z);
  if (horizontal > 0) {
    // The horizontal leg passes over every cell the segment touches, including both endpoints'.
    cruise = std::max(cruise, max_terrain_along(terrain, a.x, a.y, b.x, b.y) + limits.clearance);
  }
  tr.cruise_z = cruise;
  tr.climb = trapezoid(cruise - a.z, limits.max_speed, limits.max_acceleration, limits.rise_time);
  tr.cruise = trapezoid(horizontal, limits.max_speed, limits.max_acceleration, limits.rise_time);
  tr.descend = trapezoid(cruise - b.z, limits.max_speed, limits.max_acceleration, limits.rise_time);
  return tr;
}

}  // namespace gs
