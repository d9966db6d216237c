// gs-fly throughput: simulated seconds per wall-clock second for a team of 12 quadrotors flying a
// synthetic plan (random short hops, as in a sweep) over flat terrain. Prints the figures quoted in
// tests/bench/RESULTS.md. Usage: bench_fly [steps=60] [physics_rate=400]
#include <chrono>
#include <cstdio>
#include <ctime>
#include <algorithm>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

#include "core/flight_log.h"
#include "core/trajectory.h"
#include "fly/fly.h"
#include "testing/flight_terrain.h"

int main(int argc, char** argv) {
  const char* usage = "usage: bench_fly [steps=60 (at least 2)] [physics_rate=400 (Hz, at least 200)]\n";
  // A number or nothing: a typo must not run a different benchmark than the one asked for.
  auto number = [&](int i, double fallback, double least) {
    if (argc <= i) return fallback;
    char* end = nullptr;
    const double v = std::strtod(argv[i], &end);
    if (end == argv[i] || *end != '\0' || !(v >= least)) {
      std::fputs(usage, stderr);
      std::exit(std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h" ? 0 : 2);
    }
    return v;
  };
  if (argc > 3) {
    std::fputs(usage, stderr);
    return 2;
  }
  const int team = 12;
  const int steps = static_cast<int>(number(1, 60, 2));
  const double physics_rate = number(2, 0, 200);
  const auto terrain = gs::testing::flat_terrain(400, 400, 0.25);  // 100 m × 100 m
  gs::Mission mission;
  mission.max_speed = 1.0;
  mission.max_acceleration = 1.0;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> hop(-6.0, 6.0);
  std::vector<std::vector<gs::Point3>> w(team);
  for (int i = 0; i < team; ++i) {
    gs::Point3 p{10.0 + 6.0 * i, 50.0, 6.0};
    for (int s = 0; s < steps; ++s) {
      if (s > 0 && (rng() % 4) != 0) {  // three in four UAVs move in a step, the others hold
        p.x = std::clamp(p.x + hop(rng), 5.0, 95.0);
        p.y = std::clamp(p.y + hop(rng), 5.0, 95.0);
      }
      w[i].push_back(p);
    }
  }
  const auto plan = gs::testing::plan_from_waypoints(w, terrain, mission);
  gs::fly::FlyOptions options;
  if (physics_rate > 0) options.physics_rate = physics_rate;
  // Wall time and this thread's CPU time: on a shared machine the wall clock also counts the time
  // the scheduler gives to other processes.
  auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  };
  double best_wall = 1e300, best_cpu = 1e300;
  gs::fly::FlightResult result;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_now();
    result = gs::fly::fly_plan(plan, terrain, mission, options);
    const double c1 = cpu_now();
    const auto t1 = std::chrono::steady_clock::now();
    best_wall = std::min(best_wall, std::chrono::duration<double>(t1 - t0).count());
    best_cpu = std::min(best_cpu, c1 - c0);
  }
  std::ostringstream csv;
  const auto c0 = std::chrono::steady_clock::now();
  csv << gs::flight_log_csv(result.samples);
  const auto c1 = std::chrono::steady_clock::now();
  std::istringstream in(csv.str());
  const auto back = gs::parse_flight_log(in, "flight.csv");
  const auto c2 = std::chrono::steady_clock::now();

  const double sim = result.summary.mission_time;
  std::printf("bench_fly: %d UAVs, %d steps, physics %.0f Hz (RK4), log %.0f Hz\n", team, steps,
              options.physics_rate, options.log_rate);
  std::printf("  simulated mission time   %.1f s (planned %.1f s)\n", sim, plan.planned_mission_time);
  std::printf("  physics steps            %lld (x %d UAVs)\n", result.physics_steps, team);
  std::printf("  wall time (best of 3)    %.3f s\n", best_wall);
  std::printf("  CPU time (best of 3)     %.3f s\n", best_cpu);
  std::printf("  real-time factor         %.0fx wall, %.0fx CPU (simulated s per s, whole team)\n",
              sim / best_wall, sim / best_cpu);
  std::printf("  per UAV physics step     %.0f ns wall, %.0f ns CPU\n",
              best_wall / (result.physics_steps * team) * 1e9, best_cpu / (result.physics_steps * team) * 1e9);
  std::printf("  max tracking error       %.3f m\n", result.max_tracking_error);
  std::printf("  samples                  %zu; CSV write %.3f s (%.1f MB), read %.3f s\n",
              result.samples.size(), std::chrono::duration<double>(c1 - c0).count(),
              csv.str().size() / 1e6, std::chrono::duration<double>(c2 - c1).count());
  // The same plan timed and flown through its waypoints (core/trajectory.h).
  gs::Plan smooth_plan = plan;
  const auto p0 = std::chrono::steady_clock::now();
  const gs::SmoothTrajectory smooth = gs::smooth_trajectory(plan, terrain, gs::MotionLimits::of(mission));
  const auto p1 = std::chrono::steady_clock::now();
  gs::time_plan(smooth_plan, terrain, gs::MotionLimits::of(mission), smooth);
  smooth_plan.trajectory.mode = gs::trajectory_name(gs::TrajectoryMode::smooth);
  const auto f0 = std::chrono::steady_clock::now();
  const gs::fly::FlightResult flown = gs::fly::fly_plan(smooth_plan, terrain, mission, options);
  const auto f1 = std::chrono::steady_clock::now();
  std::printf("  smooth: planned in %.3f s (%zu boundaries through, %zu slowed, %zu stopped, %zu runs left "
              "stop-and-go as no faster); mission %.1f s "
              "(planned %.1f s), flown in %.3f s wall, deviation %.3f m, speed %.4f m/s, acceleration %.4f m/s^2\n",
              std::chrono::duration<double>(p1 - p0).count(), smooth.flown_through, smooth.slowed, smooth.split,
              smooth.stopped_runs,
              flown.summary.mission_time, smooth_plan.planned_mission_time,
              std::chrono::duration<double>(f1 - f0).count(), flown.summary.max_reference_deviation,
              flown.summary.max_flown_speed, flown.summary.max_flown_acceleration);
  return back.size() == result.samples.size() ? 0 : 1;
}
