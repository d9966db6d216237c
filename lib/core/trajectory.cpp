#include "core/trajectory.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "core/error.h"
#include "core/timeline.h"

namespace gs {

const char* trajectory_name(TrajectoryMode mode) {
  return mode == TrajectoryMode::smooth ? "smooth" : "stop-and-go";
}

TrajectoryMode trajectory_mode(const std::string& name) {
  if (name == "smooth") return TrajectoryMode::smooth;
  if (name == "stop-and-go") return TrajectoryMode::stop_and_go;
  throw Error("trajectory", "unknown trajectory \"" + name + "\" (smooth or stop-and-go)");
}

// ---- FilteredPath ------------------------------------------------------------------------------

FilteredPath::FilteredPath(const RawPath& raw, double window, double rise) : window_(window), rise_(rise) {
  if (raw.time.size() != raw.position.size() || raw.time.empty())
    throw Error("trajectory", "a raw path needs one position per knot, and at least one knot");
  if (!(window > 0 && std::isfinite(window) && rise >= 0 && std::isfinite(rise)))
    throw Error("trajectory", "the averaging windows must be finite, the first positive");
  origin_ = raw.position.front();
  for (size_t j = 0; j < raw.time.size(); ++j) {
    const Eigen::Vector3d p = raw.position[j] - origin_;
    if (!knots_.empty()) {
      const Knot& k = knots_.back();
      const double h = raw.time[j] - k.t;
      if (!(h >= 0)) throw Error("trajectory", "raw path times must not decrease");
      if (h == 0) {
        if ((p - k.p).norm() > 1e-12) throw Error("trajectory", "a raw path cannot jump");
        continue;
      }
      Knot next;
      next.t = raw.time[j];
      next.p = p;
      next.i1 = k.i1 + (k.p + p) * (0.5 * h);
      next.i2 = k.i2 + k.i1 * h + (2 * k.p + p) * (h * h / 6);
      knots_.push_back(next);
    } else {
      Knot first;
      first.t = raw.time[j];
      first.p = p;
      first.i1 = first.i2 = Eigen::Vector3d::Zero();
      knots_.push_back(first);
    }
  }
}

void FilteredPath::integrals(double t, Eigen::Vector3d* p, Eigen::Vector3d* i1, Eigen::Vector3d* i2,
                             Eigen::Vector3d* velocity) const {
  if (t <= knots_.front().t) {
    *p = *i1 = *i2 = Eigen::Vector3d::Zero();
    if (velocity) *velocity = Eigen::Vector3d::Zero();
    return;
  }
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t, [](double v, const Knot& k) { return v < k.t; });
  const Knot& a = *(it - 1);
  const double h = t - a.t;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (it != knots_.end()) v = (it->p - a.p) / (it->t - a.t);
  *p = a.p + v * h;
  *i1 = a.i1 + a.p * h + v * (0.5 * h * h);
  *i2 = a.i2 + a.i1 * h + a.p * (0.5 * h * h) + v * (h * h * h / 6);
  if (velocity) *velocity = v;
}

double FilteredPath::end() const { return knots_.empty() ? 0 : knots_.back().t + window_ + rise_; }

MotionState FilteredPath::at(double t) const {
  MotionState s;
  if (knots_.empty()) return s;
  if (t <= knots_.front().t) {
    s.position = origin_;
    return s;
  }
  if (t >= end()) {
    s.position = origin_ + knots_.back().p;
    return s;
  }
  Eigen::Vector3d p[4], i1[4], i2[4];
  if (rise_ > 0) {
    // Two box averages: (1/(w r)) Σ ± I2 at t, t − w, t − r, t − w − r.
    const double at_times[4] = {t, t - window_, t - rise_, t - window_ - rise_};
    const double sign[4] = {1, -1, -1, 1};
    Eigen::Vector3d pos = Eigen::Vector3d::Zero(), vel = pos, acc = pos;
    for (int k = 0; k < 4; ++k) {
      integrals(at_times[k], &p[k], &i1[k], &i2[k]);
      pos += sign[k] * i2[k];
      vel += sign[k] * i1[k];
      acc += sign[k] * p[k];
    }
    const double scale = 1 / (window_ * rise_);
    s.position = origin_ + pos * scale;
    s.velocity = vel * scale;
    s.acceleration = acc * scale;
    return s;
  }
  // One average: its acceleration is a difference of raw velocities.
  Eigen::Vector3d v0, v1;
  integrals(t, &p[0], &i1[0], &i2[0], &v0);
  integrals(t - window_, &p[1], &i1[1], &i2[1], &v1);
  s.position = origin_ + (i1[0] - i1[1]) / window_;
  s.velocity = (p[0] - p[1]) / window_;
  s.acceleration = (v0 - v1) / window_;
  return s;
}

// ---- Smooth runs ---------------------------------------------------------------------------------

namespace {

// A transfer's legs in flying order: climb, horizontal, descent (only those of non-zero length).
struct Legs {
  std::vector<Eigen::Vector3d> displacement;
  std::vector<char> vertical;
  double length = 0;
  bool moves() const { return !displacement.empty(); }
  bool starts_horizontal() const { return moves() && !vertical.front(); }
  bool ends_horizontal() const { return moves() && !vertical.back(); }
};

// When the terrain under the whole segment is at least the clearance below both ends, any height
// between the two ends is safe: the transfer is one straight leg, and its small changes of height
// (poses follow the ground) do not make the UAV stop. Otherwise it climbs before it flies over
// the obstacle and descends after it, with rests between (never blended).
Legs legs_of(const Transfer& t, const Terrain25D& terrain, const MotionLimits& limits) {
  Legs l;
  const double horizontal = std::hypot(t.to.x - t.from.x, t.to.y - t.from.y);
  if (horizontal > 0 && max_terrain_along(terrain, t.from.x, t.from.y, t.to.x, t.to.y) + limits.clearance <=
                            std::min(t.from.z, t.to.z)) {
    const Eigen::Vector3d d(t.to.x - t.from.x, t.to.y - t.from.y, t.to.z - t.from.z);
    l.displacement.push_back(d);
    l.vertical.push_back(0);
    l.length = d.norm();
    return l;
  }
  auto add = [&](const Eigen::Vector3d& d, bool vertical) {
    const double len = d.norm();
    if (len <= 0) return;
    l.displacement.push_back(d);
    l.vertical.push_back(vertical ? 1 : 0);
    l.length += len;
  };
  add({0, 0, t.climb.distance}, true);
  add({t.to.x - t.from.x, t.to.y - t.from.y, 0}, false);
  add({0, 0, -t.descend.distance}, true);
  return l;
}

constexpr double kMinimumWindow = 1.0;  // s

// How many times the crossing speeds and the step durations are recomputed from each other.
constexpr int kDurationRounds = 200;
// The share of the tolerance a turn's corner cut may take (the rest: the speed changes around it).
constexpr double kCornerMargin = 0.9;

struct Problem {
  Problem(const Plan& p, const MotionLimits& l) : plan(p), limits(l) {}
  const Plan& plan;
  MotionLimits limits;
  size_t n = 0, steps = 0;
  double window = 1, rise = 0, half = 0;  // half: (window + rise) / 2, the filters' delay
  double stop_offset = 0;                 // how early a UAV stops (and late it starts) at a boundary
  // How far the averages cut a corner crossed at 1 m/s, per unit of |d' − d| (d, d' the two unit
  // directions): the cut is this × speed × 2 sin(angle / 2) from the waypoint at the reach time.
  double corner_cut = 0;
  // A UAV's filtered displacement `x` seconds after a raw start from rest at max_speed, for x =
  // 0, dx, 2 dx, ... up to 2 half: how early a stop at a turn may be (turn_offset).
  std::vector<double> start_table;
  double start_dx = 0;

  // The latest a UAV may arrive at (and the earliest leave) a waypoint it stops at, where its
  // legs turn by `chord` = |d' − d|: the averages read the approach and the departure for half
  // - offset seconds on each side, and the cut this leaves, start_displacement × chord, must
  // stay within kCornerMargin of the tolerance (a straight stop: stop_offset).
  // The fastest crossing of a turn by `chord` whose cut keeps within kCornerMargin of the tolerance.
  double corner_speed(double chord) const {
    const double cut = corner_cut * chord;
    return cut > 0 ? std::min(limits.max_speed, kCornerMargin * kSmoothReferenceTolerance / cut) : limits.max_speed;
  }
  double turn_offset(double chord) const {
    const double allowed = kCornerMargin * kSmoothReferenceTolerance / std::max(chord, 1e-12);
    size_t j = 0;
    while (j + 1 < start_table.size() && start_table[j + 1] <= allowed) ++j;
    return std::max(0.0, half - static_cast<double>(j) * start_dx);
  }
  std::vector<std::vector<Legs>> legs;    // [step][uav]
  std::vector<std::vector<Transfer>> transfers;  // [step][uav], as stop-and-go flight flies them
  std::vector<std::vector<Point3>> from;  // [step][uav]
  std::vector<std::vector<char>> free;    // [step][uav]: free in that step (no legs in the run)

  const Point3& to(size_t k, size_t i) const { return plan.uavs[i].waypoints[k]; }
  // Whether UAV i can fly through the waypoint between steps k and k+1: one straight leg on each
  // side (a climb or descent there must not be blended with the flight over the ground).
  bool can_flow(size_t k, size_t i) const {
    const Legs &a = legs[k][i], &b = legs[k + 1][i];
    return a.displacement.size() == 1 && b.displacement.size() == 1 && !a.vertical[0] && !b.vertical[0];
  }
};

// The filtered displacement after x seconds of a raw start from rest at `speed`.
double start_displacement(double x, double speed, double window, double rise) {
  RawPath raw;
  raw.time = {0, 100};
  raw.position = {Eigen::Vector3d::Zero(), Eigen::Vector3d(speed * 100, 0, 0)};
  return FilteredPath(raw, window, rise).at(x).position.x();
}

// What a run may change where it fails the checks, per boundary and UAV: the speed through the
// waypoint (a factor on it), or a stop there.
struct Crossing {
  double factor = 1;
  bool stop = false;  // it stops at the waypoint, just in time (stop_offset, or `offset`)
  bool hold = false;  // it stops and rests a whole averaging window (a turn back needs that)
  double offset = -1;  // a stop's own offset where a turn chose it (Problem::turn_offset), else -1
};

// A UAV that leaves the run for a free flight after its first step and is back before its last: the
// boundary after its free flight's last step (the first such UAV's), where the run must stop.
std::optional<size_t> comes_back(const Problem& pb, size_t first, size_t last) {
  for (size_t i = 0; i < pb.n; ++i)
    for (size_t k = first + 1; k < last; ++k) {
      if (!pb.free[k][i] || pb.free[k - 1][i]) continue;
      size_t g = k;
      while (g < last && pb.free[g + 1][i]) ++g;
      if (g < last) return g;
    }
  return std::nullopt;
}

struct Violation {
  size_t boundary = 0, uav = 0;
};

struct Built {
  SmoothRun run;
  std::vector<Violation> violations;
};

// A run's raw paths and their checks. A UAV that flies through the waypoint between steps k and
// k+1 does so at one speed u for `half` seconds on each side, so that its raw path is straight and
// uniform over the whole window the averages read there, and the filtered path is at the waypoint
// at the reach time (exactly, where the two legs are collinear). Between those stretches it flies
// the rest of the step's leg at the speed that leaves it there on time.
Built build_run(const Problem& pb, size_t first, size_t last, const std::vector<std::vector<Crossing>>& crossing) {
  const size_t n = pb.n, steps = last - first + 1;
  const double v = pb.limits.max_speed, a = pb.limits.max_acceleration, D = pb.half, c = pb.stop_offset;
  const double settle = 2 * D;  // a rest this long keeps the averages from blending two legs
  auto flows = [&](size_t k, size_t i) { return k >= first && k < last && pb.can_flow(k, i) && !crossing[k][i].stop; };
  auto moves = [&](size_t k, size_t i) { return pb.legs[k][i].moves(); };
  auto offset = [&](size_t k, size_t i) {
    const Crossing& x = crossing[k][i];
    return flows(k, i) || x.hold ? D : x.offset >= 0 ? x.offset : c;
  };
  auto in_time = [&](size_t k, size_t i) { return k > first ? offset(k - 1, i) : 0.0; };
  auto out_time = [&](size_t k, size_t i) { return k < last ? offset(k, i) : 0.0; };
  auto dwells = [&](size_t k, size_t i) { return settle * static_cast<double>(pb.legs[k][i].displacement.size() - 1); };
  // Step durations at full speed with stops everywhere first; the crossing speeds from them (at
  // most the faster of the two steps' mean speeds, so that a UAV that sets either step's length
  // flies through at that step's pace, and each stretch at most half of either leg); then each
  // step long enough for its slowest UAV with those crossings. A UAV whose leg is short for its
  // step crosses faster than its mean and flies the middle of its leg slower (the acceleration
  // check below bounds the difference).
  std::vector<double> duration(steps, 0.0);
  for (size_t k = first; k <= last; ++k)
    for (size_t i = 0; i < n; ++i)
      if (moves(k, i))
        duration[k - first] = std::max(duration[k - first], pb.legs[k][i].length / v + in_time(k, i) +
                                                                out_time(k, i) + dwells(k, i));
  std::vector<std::vector<double>> speed(steps, std::vector<double>(n, 0.0));  // through the step's end
  auto direction = [&](size_t k, size_t i) {
    const Eigen::Vector3d& d = pb.legs[k][i].displacement.front();
    return Eigen::Vector3d(d / d.norm());
  };
  // A turn crossed at u is cut by corner_cut × u × |d' − d| at the reach time: the fastest u that
  // keeps that within the tolerance (less a margin for the speed changes around it) is where the
  // crossing starts; the checks below slow it further where they must.
  auto corner_speed = [&](size_t k, size_t i) {
    return pb.corner_speed((direction(k + 1, i) - direction(k, i)).head<2>().norm());
  };
  auto crossing_speeds = [&] {
    for (size_t k = first; k < last; ++k)
      for (size_t i = 0; i < n; ++i) {
        if (!flows(k, i)) continue;
        const double la = pb.legs[k][i].length, lb = pb.legs[k + 1][i].length;
        const double da = duration[k - first], db = duration[k + 1 - first];
        speed[k - first][i] =
            crossing[k][i].factor * std::min({la / settle, lb / settle, std::max(la / da, lb / db), corner_speed(k, i), v});
      }
  };
  auto in_distance = [&](size_t k, size_t i) { return k > first && flows(k - 1, i) ? speed[k - 1 - first][i] * D : 0.0; };
  auto out_distance = [&](size_t k, size_t i) { return k < last && flows(k, i) ? speed[k - first][i] * D : 0.0; };
  // Through a turn the velocity changes direction: the raw velocity before the waypoint's
  // stretch and the one after it are less than a window apart, so they may differ by at most
  // a × window. The step's own speed is held to the largest V with |V d − u d'| ≤ a × window (u
  // the crossing speed, d and d' the two directions): slightly below max_speed at a right angle
  // crossed slowly, half of it for a turn back at half speed.
  const double reach = a * pb.window * (1 - 1e-9);
  auto turn_cap = [&](double u, const Eigen::Vector3d& d, const Eigen::Vector3d& d2) {
    const double cosine = std::clamp(d.dot(d2), -1.0, 1.0);
    return std::max(0.0, u * cosine + std::sqrt(std::max(0.0, reach * reach - u * u * (1 - cosine * cosine))));
  };
  // A stop shorter than a window at a turn: the velocities before and after it are less than a
  // window apart, V d and V' d' differ by at most a × window when both are within a × window / |d − d'|.
  auto stop_cap = [&](size_t k, size_t i) {
    const Crossing& x = crossing[k][i];
    if (!x.stop || x.hold || !pb.can_flow(k, i)) return v;
    return reach / std::max((direction(k + 1, i) - direction(k, i)).norm(), 1e-12);
  };
  auto cruise = [&](size_t k, size_t i) {
    double cap = v;
    if (k > first && flows(k - 1, i)) cap = std::min(cap, turn_cap(speed[k - 1 - first][i], direction(k, i), direction(k - 1, i)));
    if (k < last && flows(k, i)) cap = std::min(cap, turn_cap(speed[k - first][i], direction(k, i), direction(k + 1, i)));
    if (k > first) cap = std::min(cap, stop_cap(k - 1, i));
    if (k < last) cap = std::min(cap, stop_cap(k, i));
    return cap;
  };
  // The crossing speeds depend on the durations and the durations on the crossing speeds: from the
  // padded durations above (a stop at every waypoint) towards their fixed point, where a straight
  // line of equal legs is flown at one speed and its steps take length / max_speed. Durations only
  // shrink from round to round (a shorter step raises its mean speed, so its crossings, so it
  // shortens the steps around), and each round's durations fit its crossing speeds.
  for (int round = 0; round < kDurationRounds; ++round) {
    crossing_speeds();
    bool changed = false;
    for (size_t k = first; k <= last; ++k) {
      double need = 0;
      for (size_t i = 0; i < n; ++i)
        if (moves(k, i)) {
          const double middle = pb.legs[k][i].length - in_distance(k, i) - out_distance(k, i);
          const double cap = std::max(cruise(k, i), 0.05 * v);
          need = std::max(need, in_time(k, i) + out_time(k, i) + dwells(k, i) + (middle > 0 ? middle / cap : 0.0));
        }
      changed = changed || std::abs(need - duration[k - first]) > 1e-12;
      duration[k - first] = need;
    }
    if (!changed) break;
  }
  std::vector<double> T(steps);  // raw boundary times: T[j] ends step first + j
  for (size_t j = 0; j < steps; ++j) T[j] = (j ? T[j - 1] : 0.0) + duration[j];
  auto step_start = [&](size_t k) { return k == first ? 0.0 : T[k - 1 - first]; };

  Built out;
  SmoothRun& run = out.run;
  run.first = first;
  run.last = last;
  run.paths.resize(n);
  run.arrival.resize(n);
  run.reach.resize(steps);
  for (size_t j = 0; j + 1 < steps; ++j) run.reach[j] = T[j] + D;
  run.reach.back() = T.back() + settle;
  std::vector<std::vector<char>> bad(steps, std::vector<char>(n, 0));
  auto blame = [&](double t, size_t i) {  // the boundary nearest to run time t
    size_t best = 0;
    for (size_t j = 1; j + 1 < steps; ++j)
      if (std::abs(T[j] - t) < std::abs(T[best] - t)) best = j;
    bad[best][i] = 1;
  };
  for (size_t i = 0; i < n; ++i) {
    RawPath raw;
    // A UAV free as the run starts rests, in the run, where its free flight ends: it is there before
    // the step that needs it starts (gs-fly flies it its own way until then).
    Point3 origin = pb.from[first][i];
    if (pb.free[first][i]) {
      size_t g = first;
      while (g + 1 < pb.steps && pb.free[g + 1][i]) ++g;
      origin = pb.to(g, i);
    }
    Eigen::Vector3d at(origin.x, origin.y, origin.z);
    raw.time.push_back(0);
    raw.position.push_back(at);
    struct Piece {  // [t0, t1) at constant velocity, for the acceleration check
      double t0, t1;
      Eigen::Vector3d velocity;
    };
    std::vector<Piece> pieces;
    auto knot = [&](double t, const Eigen::Vector3d& p) {
      if (t > raw.time.back()) {
        pieces.push_back({raw.time.back(), t, (p - raw.position.back()) / (t - raw.time.back())});
        raw.time.push_back(t);
        raw.position.push_back(p);
      }
      at = p;
    };
    for (size_t k = first; k <= last; ++k) {
      if (!moves(k, i)) continue;
      const Legs& l = pb.legs[k][i];
      const Point3& wp = pb.to(k, i);
      const Eigen::Vector3d w(wp.x, wp.y, wp.z);
      const Eigen::Vector3d unit = l.displacement.front() / l.displacement.front().norm();  // one leg when it flows
      double t = step_start(k);
      if (k > first && flows(k - 1, i)) {
        t += D;
        knot(t, at + unit * in_distance(k, i));
      } else {
        t += in_time(k, i);
        knot(t, at);
      }
      const double end = T[k - first] - out_time(k, i);
      const double middle = l.length - in_distance(k, i) - out_distance(k, i);
      const double moving = end - t - dwells(k, i);
      const double u = moving > 0 ? middle / moving : 0;
      if (u > (l.displacement.size() == 1 ? std::max(cruise(k, i), 0.05 * v) : v) * (1 + 1e-9)) blame(t, i);
      if (l.displacement.size() == 1) {
        knot(end, w - unit * out_distance(k, i));
      } else {
        for (size_t j = 0; j < l.displacement.size(); ++j) {
          if (j > 0) knot(t += settle, at);
          t += u > 0 ? l.displacement[j].norm() / u : 0;
          knot(j + 1 == l.displacement.size() ? end : t, at + l.displacement[j]);
        }
      }
      if (k < last && flows(k, i)) knot(T[k - first], w);
      // The waypoint itself, exactly (the legs add up to it up to rounding).
      raw.position.back() = w;
      at = w;
    }
    run.paths[i] = FilteredPath(raw, pb.window, pb.rise);
    run.arrival[i] = std::min(run.paths[i].end(), run.reach.back());

    // Acceleration: the first average's acceleration is (V(t) − V(t − window)) / window, so every
    // two raw velocities less than a window apart must differ by at most a × window.
    pieces.insert(pieces.begin(), Piece{-1e300, raw.time.front(), Eigen::Vector3d::Zero()});
    pieces.push_back(Piece{raw.time.back(), 1e300, Eigen::Vector3d::Zero()});
    const double allowed = a * pb.window * (1 + 1e-9) + 1e-12;
    for (size_t j = 0; j < pieces.size(); ++j)
      for (size_t m = j + 1; m < pieces.size() && pieces[m].t0 < pieces[j].t1 + pb.window; ++m)
        if (pieces[m].t1 > pieces[j].t0 + pb.window && (pieces[m].velocity - pieces[j].velocity).norm() > allowed)
          blame(pieces[m].t0, i);
  }

  // The protocol: within the tolerance of the step's segment between reach times, and of the
  // waypoint at each. The averages blend two steps only within `settle` after a boundary.
  const double tolerance = kSmoothReferenceTolerance;
  const double dt = std::min(0.005, 0.002 / v);
  auto protocol_step = [&](double t) {
    size_t j = 0;
    while (j + 1 < steps && t >= run.reach[j]) ++j;
    return first + j;
  };
  const int samples = static_cast<int>(std::ceil(settle / dt));
  for (size_t b = first; b < last; ++b)
    for (size_t i = 0; i < n; ++i) {
      if (!moves(b, i) && !moves(b + 1, i)) continue;
      const Point3& w = pb.to(b, i);
      const Eigen::Vector3d at_reach = run.paths[i].at(run.reach[b - first]).position;
      bool fails = std::hypot(at_reach.x() - w.x, at_reach.y() - w.y) > tolerance;
      for (int s = 0; s <= samples && !fails; ++s) {
        const double t = T[b - first] - D + (settle + D) * s / samples;
        const size_t k = protocol_step(t);
        const Point3 &p0 = pb.from[k][i], &p1 = pb.to(k, i);
        const Eigen::Vector3d p = run.paths[i].at(t).position;
        fails = distance_from_reference(p.x(), p.y(), p0.x, p0.y, p1.x, p1.y) > tolerance;
      }
      if (fails) bad[b - first][i] = 1;
    }
  for (size_t j = 0; j + 1 < steps; ++j)
    for (size_t i = 0; i < n; ++i)
      if (bad[j][i]) out.violations.push_back({first + j, i});
  return out;
}

}  // namespace

double settle_time(const MotionLimits& limits) {
  return std::max(limits.max_speed / limits.max_acceleration, kMinimumWindow) + limits.rise_time;
}

SmoothTrajectory smooth_trajectory(const Plan& plan, const Terrain25D& terrain, const MotionLimits& limits) {
  Problem pb(plan, limits);
  pb.n = plan.uavs.size();
  pb.steps = pb.n == 0 ? 0 : plan.uavs.front().waypoints.size();
  // At least a second: a shorter window turns the velocity faster than the simulated quadrotor's
  // tilt follows, and it overshoots the speed limit (at 0.25 m/s on town: 0.2605 m/s flown with a
  // 0.25 s window, 0.2552 with 0.5 s, 0.2526 with 1 s; docs/flight.md).
  pb.window = std::max(limits.max_speed / limits.max_acceleration, kMinimumWindow);
  pb.rise = limits.rise_time;
  pb.half = 0.5 * (pb.window + pb.rise);
  if (!(std::isfinite(pb.window) && pb.window > 0))
    throw Error("trajectory", "max_speed and max_acceleration must be positive and finite");
  {
    // A UAV that starts at a boundary leaves x seconds before the next step starts, where x is
    // how long the averages take to move it 80 % of the tolerance (stopping mirrors it).
    const double target = 0.8 * kSmoothReferenceTolerance;
    double lo = 0, hi = 2 * pb.half;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (start_displacement(mid, limits.max_speed, pb.window, pb.rise) < target ? lo : hi) = mid;
    }
    pb.stop_offset = std::max(0.0, pb.half - lo);
    // A right angle crossed at 1 m/s, read at the reach time (the filters' delay after the corner).
    RawPath corner;
    const double arm = 4 * pb.half + 1;
    corner.time = {0, arm, 2 * arm};
    corner.position = {Eigen::Vector3d(-arm, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(0, arm, 0)};
    pb.corner_cut = FilteredPath(corner, pb.window, pb.rise).at(arm + pb.half).position.head<2>().norm() / std::sqrt(2.0);
    constexpr int kTableSteps = 1000;
    pb.start_dx = 2 * pb.half / kTableSteps;
    RawPath start;
    start.time = {0, 100};
    start.position = {Eigen::Vector3d::Zero(), Eigen::Vector3d(limits.max_speed * 100, 0, 0)};
    const FilteredPath from_rest(start, pb.window, pb.rise);
    for (int j = 0; j <= kTableSteps; ++j) pb.start_table.push_back(from_rest.at(j * pb.start_dx).position.x());
  }
  SmoothTrajectory out;
  out.run_of_step.assign(pb.steps, -1);
  if (pb.steps < 2) return out;
  pb.legs.assign(pb.steps, std::vector<Legs>(pb.n));
  pb.transfers.assign(pb.steps, std::vector<Transfer>(pb.n));
  pb.from.assign(pb.steps, std::vector<Point3>(pb.n));
  pb.free.assign(pb.steps, std::vector<char>(pb.n, 0));
  std::vector<char> single(pb.steps, 1);
  for (size_t k = 0; k < pb.steps; ++k)
    for (size_t i = 0; i < pb.n; ++i) {
      const UavPlan& u = plan.uavs[i];
      pb.from[k][i] = k > 0 ? u.waypoints[k - 1] : (plan.launch.empty() ? u.waypoints[0] : plan.launch[i]);
      pb.free[k][i] = !u.phase.empty() && u.phase[k] == kFreePhase;
      // A free UAV has no part in the run's steps (its free flight is its own, free_flights()).
      pb.transfers[k][i] = plan_transfer(pb.from[k][i], pb.free[k][i] ? pb.from[k][i] : u.waypoints[k], terrain, limits);
      pb.legs[k][i] = legs_of(pb.transfers[k][i], terrain, limits);
      if (!u.phase.empty() && u.phase[k] > 0) single[k] = 0;
    }
  // Boundaries between single-wave steps are flown through. Where a UAV fails a check there, its
  // speed through that waypoint is lowered, then it stops there; should even that fail, every
  // UAV stops (the run is split).
  std::vector<char> through(pb.steps - 1);
  // A run does not begin with a step in which nobody moves (the first step, without launch
  // positions): it would only delay that step's arrival by the filters' delay.
  auto anyone_moves = [&](size_t k) {
    return std::any_of(pb.legs[k].begin(), pb.legs[k].end(), [](const Legs& l) { return l.moves(); });
  };
  for (size_t k = 0; k + 1 < pb.steps; ++k)
    through[k] = single[k] && single[k + 1] && (anyone_moves(k) || (k > 0 && through[k - 1]));
  std::vector<std::vector<Crossing>> crossing(pb.steps, std::vector<Crossing>(pb.n));
  // At a turn, a stop just long enough for the corner can cost less than crossing it slowly: the
  // slow crossing loses half × (1 − u / max_speed) on each side (u: the corner's speed), the stop
  // its offset (where the stop's cap on the speed costs nothing, |d' − d| × max_speed within a
  // × window). The cheaper one is where the crossing starts.
  for (size_t k = 0; k + 1 < pb.steps; ++k)
    for (size_t i = 0; i < pb.n; ++i) {
      if (!pb.can_flow(k, i) || !pb.legs[k][i].moves() || !pb.legs[k + 1][i].moves()) continue;
      const Eigen::Vector3d& da = pb.legs[k][i].displacement.front();
      const Eigen::Vector3d& db = pb.legs[k + 1][i].displacement.front();
      const double chord = (db / db.norm() - da / da.norm()).norm();
      if (chord * limits.max_speed > limits.max_acceleration * pb.window) continue;
      const double corner = pb.corner_speed(chord);
      const double offset = pb.turn_offset(chord);
      if (offset < pb.half * (1 - corner / limits.max_speed)) {
        crossing[k][i].stop = true;
        crossing[k][i].offset = offset;
      }
    }
  constexpr double kSlowdown = 0.6, kSlowest = 0.05;
  std::map<std::pair<size_t, size_t>, SmoothRun> done;
  // Free flights end before the step that needs them starts; inside a run that cannot wait, with
  // the filters' length to spare (the UAV settles on its waypoint), or the run stops there.
  const double free_margin = 2 * pb.half;
  for (;;) {
  for (bool again = true; again;) {
    again = false;
    for (size_t k = 0; k + 1 < pb.steps;) {
      if (!through[k]) {
        ++k;
        continue;
      }
      size_t last = k + 1;
      while (last + 1 < pb.steps && through[last]) ++last;
      // A UAV that leaves the run for a free flight and comes back within it would have to jump in
      // the run's path: the run stops where the free flight ends.
      if (const std::optional<size_t> b = comes_back(pb, k, last)) {
        through[*b] = 0;
        ++out.split;
        again = true;
        k = last + 1;
        continue;
      }
      if (!done.count({k, last})) {
        Built b = build_run(pb, k, last, crossing);
        if (b.violations.empty()) {
          done.emplace(std::make_pair(k, last), std::move(b.run));
        } else {
          again = true;
          for (const Violation& v : b.violations) {
            Crossing& x = crossing[v.boundary][v.uav];
            const bool flowing = !x.stop && pb.can_flow(v.boundary, v.uav);
            if (flowing && x.factor > kSlowest) x.factor *= kSlowdown;
            else if (flowing) x.stop = true;
            else if (!x.hold) x.stop = x.hold = true;
            else if (through[v.boundary]) {
              through[v.boundary] = 0;
              ++out.split;
            }
          }
        }
      }
      k = last + 1;
    }
  }
  // A run that would take longer than stopping at every waypoint (short moves under a long
  // averaging window: max_speed² / max_acceleration far above the moves) is flown stop-and-go.
  auto stop_and_go = [&](size_t first, size_t last) {
    double time = 0;
    std::vector<double> arrival;
    const std::vector<int> phase(pb.n, 0);
    for (size_t k = first; k <= last; ++k) {
      std::vector<char> lockstep(pb.n);
      for (size_t i = 0; i < pb.n; ++i) {
        const auto& pose = plan.uavs[i].pose;
        lockstep[i] = k > 0 && pose.size() == pb.steps && flies_in_lockstep(pose[k - 1], pose[k]);
      }
      time = wave_arrivals(time, pb.transfers[k], phase, lockstep, &arrival);
    }
    return time;
  };
  SmoothTrajectory result;
  result.split = out.split;
  result.run_of_step.assign(pb.steps, -1);
  for (auto& [range, run] : done) {
    bool current = true;  // not split since it was built
    for (size_t k = range.first; k < range.second; ++k) current = current && through[k];
    if (!current || (range.second + 1 < pb.steps && through[range.second]) ||
        (range.first > 0 && through[range.first - 1]))
      continue;
    if (run.reach.back() >= stop_and_go(range.first, range.second)) {
      result.stopped_runs += 1;
      continue;
    }
    for (size_t k = range.first; k <= range.second; ++k) result.run_of_step[k] = static_cast<int>(result.runs.size());
    for (size_t k = range.first; k < range.second; ++k) {
      bool slowed = false;
      for (size_t i = 0; i < pb.n; ++i) {
        const Crossing& x = crossing[k][i];  // a stop a turn chose is not a slowdown the checks asked for
        slowed = slowed || x.factor < 1 || (x.stop && x.offset < 0) || x.hold;
      }
      result.slowed += slowed;
    }
    result.flown_through += range.second - range.first;
    result.runs.push_back(run);
  }
  const std::vector<size_t> late = timeline_of(plan, terrain, limits, result, free_margin).late;
  if (late.empty()) return result;
  for (size_t b : late)
    if (through[b]) {
      through[b] = 0;
      ++out.split;
    }
  }
}

}  // namespace gs
