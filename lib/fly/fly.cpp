#include "fly/fly.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/motion.h"
#include "core/terrain.h"
#include "core/trajectory.h"

namespace gs::fly {

namespace {

Eigen::Vector3d vec(const Point3& p) { return {p.x, p.y, p.z}; }
Point3 point(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

void validate(const Plan& plan, const FlyOptions& o) {
  if (!(std::isfinite(o.physics_rate) && o.physics_rate >= 200))
    throw Error("fly", "physics_rate must be at least 200 Hz, got " + num(o.physics_rate));
  if (!(std::isfinite(o.log_rate) && o.log_rate > 0 && o.log_rate <= o.physics_rate))
    throw Error("fly", "log_rate must be positive and at most physics_rate, got " + num(o.log_rate));
  const double ratio = o.physics_rate / o.log_rate;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
    throw Error("fly", "physics_rate must be an integer multiple of log_rate");
  if (!(o.position_tolerance > 0 && o.speed_tolerance > 0))
    throw Error("fly", "position and speed tolerances must be positive");
  if (!(o.step_time_factor > 0 && o.step_time_margin >= 0 && o.divergence_distance > 0))
    throw Error("fly", "step time limits and divergence distance must be positive");
  const auto& q = o.quad;
  if (!(q.mass > 0 && q.inertia.minCoeff() > 0 && q.arm_length > 0 && q.rotor_min_thrust >= 0 &&
        q.rotor_max_thrust > q.rotor_min_thrust && q.yaw_moment_coefficient > 0 && q.gravity > 0))
    throw Error("fly", "quadrotor parameters must be positive, with max thrust above min thrust");
  if (4 * q.rotor_max_thrust <= q.mass * q.gravity)
    throw Error("fly", "the rotors cannot lift the quadrotor (4 × max thrust ≤ weight)");
  if (plan.team_size <= 0 || plan.uavs.size() != static_cast<size_t>(plan.team_size))
    throw Error("plan", "team_size " + std::to_string(plan.team_size) + " but " +
                            std::to_string(plan.uavs.size()) + " UAVs");
  const size_t steps = plan.uavs.front().waypoints.size();
  if (steps == 0) throw Error("plan", "no steps");
  for (size_t i = 0; i < plan.uavs.size(); ++i) {
    if (plan.uavs[i].waypoints.size() != steps)
      throw Error("plan", "UAV " + std::to_string(i) + " has " +
                              std::to_string(plan.uavs[i].waypoints.size()) + " waypoints, UAV 0 has " +
                              std::to_string(steps));
    for (const auto& w : plan.uavs[i].waypoints)
      if (!(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z)))
        throw Error("plan", "UAV " + std::to_string(i) + " has a non-finite waypoint");
  }
  if (!plan.launch.empty() && plan.launch.size() != plan.uavs.size())
    throw Error("plan", "launch has " + std::to_string(plan.launch.size()) + " positions for " +
                            std::to_string(plan.uavs.size()) + " UAVs");
}

struct Uav {
  QuadState state;
  Transfer transfer;
  GroupTiming group;  // how its transfer is timed (core/motion.h: step_timings)
  double transfer_start = 0;  // +inf while it waits for its departure phase
  int phase = 0;
  // Free in this step (core/formats.h: kFreePhase): it flies `transfer` from `transfer_start` on its
  // own clock, outside the waves; `gates`: the next step waits for it (it is needed there).
  bool free = false;
  bool gates = false;
  size_t free_last = 0;  // the last step of its free flight
  bool reached = false;
  double distance = 0;
  double waiting = 0;
};

}  // namespace

FlightResult fly_plan(const Plan& plan, const Terrain25D& terrain, const Mission& mission,
                      const FlyOptions& opt) {
  validate(plan, opt);
  // A waypoint off the map has no terrain to fly over (and one far off would take forever).
  for (size_t i = 0; i < plan.uavs.size(); ++i) {
    const auto& w = plan.uavs[i].waypoints;
    for (size_t k = 0; k < w.size(); ++k)
      require_on_raster(terrain, w[k].x, w[k].y, "plan: UAV " + std::to_string(i) + ", step " + std::to_string(k));
  }
  for (size_t i = 0; i < plan.launch.size(); ++i)
    require_on_raster(terrain, plan.launch[i].x, plan.launch[i].y, "plan: launch position of UAV " + std::to_string(i));
  const size_t n = plan.uavs.size();
  const size_t steps = plan.uavs.front().waypoints.size();
  const MotionLimits limits = MotionLimits::of(mission);
  const double dt = 1.0 / opt.physics_rate;
  const long long log_every = std::llround(opt.physics_rate / opt.log_rate);
  QuadrotorParams quad = opt.quad;
  if (opt.keep_limits) quad.speed_limit = std::min(quad.speed_limit, limits.max_speed);
  const QuadrotorModel model(quad);

  FlightResult result;
  result.step_start.assign(steps, 0.0);
  result.arrival.assign(n, std::vector<double>(steps, 0.0));
  result.min_rotor_thrust = std::numeric_limits<double>::infinity();
  result.max_rotor_thrust = -std::numeric_limits<double>::infinity();
  result.samples.reserve(n * 1024);
  double min_clearance = std::numeric_limits<double>::infinity();
  double min_separation = std::numeric_limits<double>::infinity();  // squared until the end
  double max_deviation = 0, max_speed2 = 0, max_acceleration2 = 0;

  std::vector<Uav> uavs(n);
  std::vector<Eigen::Vector3d> positions(n);  // compact copy for the separation check
  size_t step = 0;
  // Smooth runs (core/trajectory.h): their steps follow one continuous reference per UAV from the
  // run's start, and each inner step ends at its planned reach time, not on arrivals.
  SmoothTrajectory smooth;
  if (plan.trajectory.mode == trajectory_name(TrajectoryMode::smooth)) smooth = smooth_trajectory(plan, terrain, limits);
  const SmoothRun* run = nullptr;
  double run_start = 0;
  double deadline = 0;
  const double waiting_phase = std::numeric_limits<double>::infinity();
  // Departure phases (Plan: UavPlan::phase): a UAV leaves once every UAV of a lower phase in the
  // step has arrived. Returns whether some UAV left.
  auto release = [&](double t) {
    int lowest_open = std::numeric_limits<int>::max();
    for (const Uav& u : uavs)
      if (!u.reached && !u.free) lowest_open = std::min(lowest_open, u.phase);
    bool any = false;
    for (Uav& u : uavs)
      if (u.transfer_start == waiting_phase && u.phase <= lowest_open) {
        u.transfer_start = t;
        deadline = std::max(deadline, t + opt.step_time_factor * u.transfer.duration(u.group) + opt.step_time_margin);
        any = true;
      }
    return any;
  };
  auto begin_step = [&](double t) {
    const int r = smooth.run_of_step.empty() ? -1 : smooth.run_of_step[step];
    run = r >= 0 ? &smooth.runs[static_cast<size_t>(r)] : nullptr;
    if (run && step == run->first) run_start = t;
    auto phase_of = [&](size_t i, size_t k) { return plan.uavs[i].phase.empty() ? 0 : plan.uavs[i].phase[k]; };
    for (size_t i = 0; i < n; ++i) {
      Uav& u = uavs[i];
      const Point3 from = step == 0 ? (plan.launch.empty() ? plan.uavs[i].waypoints[0] : plan.launch[i])
                                    : plan.uavs[i].waypoints[step - 1];
      const bool was_free = step > 0 && u.free;
      u.phase = phase_of(i, step);
      u.free = u.phase == kFreePhase;
      if (u.free) {
        // A free flight leaves as its first step starts, for the waypoint of its last.
        size_t last = step;
        while (last + 1 < steps && phase_of(i, last + 1) == kFreePhase) ++last;
        if (!was_free) {
          u.transfer = plan_transfer(from, plan.uavs[i].waypoints[last], terrain, limits);
          // Inside a run the UAV is near its waypoint, not yet at rest (core/trajectory.h).
          u.transfer_start = t + (run && step > run->first ? settle_time(limits) : 0.0);
        }
        u.gates = last == step;
        u.free_last = last;
        u.reached = !u.gates;
        if (u.reached) result.arrival[i][step] = u.transfer_start + u.transfer.duration();
        continue;
      }
      u.transfer = plan_transfer(from, plan.uavs[i].waypoints[step], terrain, limits);
      u.transfer_start = waiting_phase;
      u.reached = false;
    }
    // The barrier's UAVs of one departure phase fly their transfers in lockstep, as planned.
    std::vector<Transfer> transfers(n);
    std::vector<int> phases(n);
    std::vector<char> lockstep(n, 0);
    for (size_t i = 0; i < n; ++i) {
      transfers[i] = uavs[i].transfer;
      phases[i] = uavs[i].phase;
      const auto& pose = plan.uavs[i].pose;
      lockstep[i] = step > 0 && pose.size() == steps && flies_in_lockstep(pose[step - 1], pose[step]);
    }
    const std::vector<GroupTiming> timing = step_timings(transfers, phases, lockstep);
    for (size_t i = 0; i < n; ++i)
      uavs[i].group = uavs[i].free ? group_timing({&uavs[i].transfer}) : timing[i];
    result.step_start[step] = t;
    report_progress(opt.progress, step, steps);
    // The free flights still on their way that this step's end waits for.
    double free_deadline = 0;
    for (const Uav& u : uavs)
      if (u.free && u.gates)
        free_deadline = std::max(free_deadline, u.transfer_start + opt.step_time_factor * u.transfer.duration() +
                                                    opt.step_time_margin);
    if (run) {
      for (Uav& u : uavs)
        if (!u.free) u.transfer_start = run_start;
      deadline = std::max(free_deadline, run_start + opt.step_time_factor * run->reach.back() + opt.step_time_margin);
      return;
    }
    deadline = std::max(t, free_deadline);
    release(t);
  };
  for (size_t i = 0; i < n; ++i)
    uavs[i].state = hover_at(vec(plan.launch.empty() ? plan.uavs[i].waypoints[0] : plan.launch[i]));
  begin_step(0.0);

  // Waiting: arrived and held by the others (a free flight on its way is not waiting).
  auto waits = [](const Uav& u, double t) { return u.reached && (!u.free || t >= u.transfer_start + u.transfer.duration()); };
  auto log = [&](double t, bool finished) {
    for (size_t i = 0; i < n; ++i) {
      const auto& s = uavs[i].state;
      FlightSample f;
      f.t = t;
      f.uav = static_cast<int>(i);
      f.step = static_cast<int>(step);
      f.position = point(s.position);
      f.velocity = point(s.velocity);
      const Eigen::Vector3d rpy = euler_angles(s.attitude);
      f.roll = rpy.x();
      f.pitch = rpy.y();
      f.yaw = rpy.z();
      f.waiting = waits(uavs[i], t) && !finished;
      result.samples.push_back(f);
    }
  };

  const double tol2 = opt.position_tolerance * opt.position_tolerance;
  const double speed2 = opt.speed_tolerance * opt.speed_tolerance;
  for (long long tick = 0;; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    // Arrivals, and the start of the next step once everybody is there. A UAV that holds has a
    // transfer of zero length and may arrive in the same physics step, hence the loop.
    bool finished = false;
    for (;;) {
      bool all = true;
      for (size_t i = 0; i < n; ++i) {
        Uav& u = uavs[i];
        const Eigen::Vector3d target = vec(plan.uavs[i].waypoints[step]);
        if (!u.reached && u.free) {
          // The flight that gates this step's end: arrived once at rest on its waypoint, or, at an
          // inner boundary of a run (which cannot wait; planned with time to spare), at its time.
          if (run && step < run->last) {
            if (t >= run_start + run->reach[step - run->first]) {
              u.reached = true;
              result.arrival[i][step] = t;
              max_deviation = std::max(max_deviation, (u.state.position - target).head<2>().norm());
            }
          } else if (t >= u.transfer_start + u.transfer.duration() && (u.state.position - target).squaredNorm() <= tol2 &&
                     u.state.velocity.squaredNorm() <= speed2) {
            u.reached = true;
            result.arrival[i][step] = t;
          }
        } else if (!u.reached && run && step < run->last) {
          // An inner step of a run ends at its reach time, every UAV then within the tolerance
          // of its waypoint (the protocol's arrival, recorded with the deviation).
          if (t >= run_start + run->reach[step - run->first]) {
            u.reached = true;
            result.arrival[i][step] = t;
            max_deviation = std::max(max_deviation, (u.state.position - target).head<2>().norm());
          }
        } else if (!u.reached && t >= (run ? run_start + run->arrival[i] : u.transfer_start + u.transfer.duration(u.group))) {
          if ((u.state.position - target).squaredNorm() <= tol2 && u.state.velocity.squaredNorm() <= speed2) {
            u.reached = true;
            result.arrival[i][step] = t;
          }
        }
        all = all && u.reached;
      }
      if (!all) {
        if (release(t)) continue;  // a phase left: it may hold and arrive at once
        break;
      }
      if (step + 1 == steps) {
        finished = true;
        break;
      }
      ++step;
      begin_step(t);
    }

    // Statistics of the state at time t.
    {
      double clearance = min_clearance, separation2 = min_separation;
      for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d& p = uavs[i].state.position;
        positions[i] = p;
        clearance = std::min(clearance, p.z() - terrain_height_at(terrain, p.x(), p.y()));
        // The protocol's tolerance is horizontal distance to the reference segment.
        const Transfer& tr = uavs[i].transfer;
        max_deviation = std::max(max_deviation, distance_from_reference(p.x(), p.y(), tr.from.x, tr.from.y, tr.to.x, tr.to.y));
      }
      for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
          separation2 = std::min(separation2, (positions[i] - positions[j]).squaredNorm());
      min_clearance = clearance;
      min_separation = separation2;
    }
    if (finished || tick % log_every == 0) log(t, finished);
    if (finished) {
      result.summary.mission_time = t;
      break;
    }
    if (t > deadline) {
      for (size_t i = 0; i < n; ++i)
        if (!uavs[i].reached) {
          const Eigen::Vector3d target = vec(plan.uavs[i].waypoints[step]);
          throw Error("fly", "step " + std::to_string(step) + ": UAV " + std::to_string(i) +
                                 " did not reach its waypoint by t = " + num(t) + " s (" +
                                 num((uavs[i].state.position - target).norm()) + " m away at " +
                                 num(uavs[i].state.velocity.norm()) + " m/s)");
        }
    }

    // Control and integration over [t, t + dt).
    for (size_t i = 0; i < n; ++i) {
      Uav& u = uavs[i];
      // A free flight that ends inside a run (it was free as the run began: core/trajectory.h
      // splits the others): once it has arrived the UAV follows the run's path,
      // at rest on the same waypoint until its next leg (which the plan starts no earlier than the
      // filters' length after the arrival; core/trajectory.h), so the switch is seamless even
      // where that leg begins before the protocol's step does.
      const bool rejoined =
          u.free && run && u.free_last < run->last && t >= u.transfer_start + u.transfer.duration();
      auto reference = [&](double at) {
        if (u.free && !rejoined) return u.transfer.at(at - u.transfer_start);
        return run ? run->paths[i].at(at - run_start) : u.transfer.at(at - u.transfer_start, u.group);
      };
      MotionState ref = reference(t);
      // The horizontal acceleration is fed forward from acceleration_lead seconds ahead: the
      // quadrotor accelerates sideways only once it has tilted, and that takes about this long.
      if (quad.acceleration_lead > 0) ref.acceleration.head<2>() = reference(t + quad.acceleration_lead).acceleration.head<2>();
      const double error = (ref.position - u.state.position).norm();
      if (!(error <= opt.divergence_distance))  // also catches NaN
        throw Error("fly", "UAV " + std::to_string(i) + " diverged at t = " + num(t) + " s (" +
                               num(error) + " m from its reference in step " + std::to_string(step) + ")");
      result.max_tracking_error = std::max(result.max_tracking_error, error);
      const RotorThrusts f = model.control(u.state, ref);
      for (double v : f) {
        result.min_rotor_thrust = std::min(result.min_rotor_thrust, v);
        result.max_rotor_thrust = std::max(result.max_rotor_thrust, v);
      }
      const Eigen::Vector3d before = u.state.position, velocity_before = u.state.velocity;
      model.step(u.state, f, dt);
      u.distance += (u.state.position - before).norm();
      max_speed2 = std::max(max_speed2, u.state.velocity.squaredNorm());
      max_acceleration2 = std::max(max_acceleration2, (u.state.velocity - velocity_before).squaredNorm() / (dt * dt));
      if (waits(u, t)) u.waiting += dt;
    }
    ++result.physics_steps;
  }

  auto& summary = result.summary;
  summary.uavs.resize(n);
  for (size_t i = 0; i < n; ++i) {
    auto& st = summary.uavs[i];
    st.total_distance = uavs[i].distance;
    st.total_waiting = uavs[i].waiting;
    const double moving = summary.mission_time - uavs[i].waiting;
    st.average_velocity = moving > 0 ? uavs[i].distance / moving : 0.0;
  }
  summary.min_terrain_clearance = min_clearance;
  summary.min_separation = std::sqrt(min_separation);
  summary.max_reference_deviation = max_deviation;
  summary.max_flown_speed = std::sqrt(max_speed2);
  summary.max_flown_acceleration = std::sqrt(max_acceleration2);
  if (result.physics_steps == 0) result.min_rotor_thrust = result.max_rotor_thrust = 0;
  report_progress(opt.progress, steps, steps);
  return result;
}

}  // namespace gs::fly
