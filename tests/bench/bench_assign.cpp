// gs-assign timings: the Hungarian method on random square and rectangular cost matrices, and a
// whole assign_plan over a synthetic pose set. Prints the figures quoted in tests/bench/RESULTS.md.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>

#include "assign/assign.h"
#include "testing/flight_terrain.h"

namespace {

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Median CPU seconds per call of f over `reps` calls (after one warm-up call).
template <class F>
double time_per_call(int reps, F&& f) {
  f();
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    const double c0 = cpu_now();
    f();
    t.push_back(cpu_now() - c0);
  }
  std::nth_element(t.begin(), t.begin() + reps / 2, t.end());
  return t[reps / 2];
}

}  // namespace

int main() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::printf("bench_assign: Hungarian method (CPU time, median)\n");
  double checksum = 0;
  for (auto [rows, cols] : {std::pair{12, 12}, {50, 50}, {200, 200}, {12, 8}, {200, 120}}) {
    Eigen::MatrixXd c(rows, cols);
    for (int r = 0; r < rows; ++r)
      for (int k = 0; k < cols; ++k) c(r, k) = u(rng);
    const int reps = rows <= 12 ? 20001 : (rows <= 50 ? 2001 : 51);
    std::vector<int> a;
    const double t = time_per_call(reps, [&] { a = gs::assign::hungarian(c); });
    checksum += gs::assign::assignment_cost(c, a);
    std::printf("  %3d x %-3d  %10.2f us\n", rows, cols, t * 1e6);
  }

  // A whole plan: 12 UAVs, 2000 steps over a Freiburg-sized map (610 x 1031 cells of 0.15 m).
  const auto terrain = gs::testing::flat_terrain(610, 1031, 0.15);
  const auto poses = gs::testing::random_pose_set(7, 2000, 12, 90.0, 6.0);
  gs::Mission mission;
  gs::assign::AssignOptions options;
  options.certify = false;  // the assignment alone; bench_certify measures the certificate
  gs::Plan plan;
  const double c0 = cpu_now();
  plan = gs::assign::assign_plan(poses, terrain, mission, options);
  const double c1 = cpu_now();
  std::printf("assign_plan: %d UAVs, %zu steps, 610 x 1031 cells: %.3f s CPU (planned mission %.0f s)\n",
              plan.team_size, poses.steps.size(), c1 - c0, plan.planned_mission_time);
  return checksum > 0 ? 0 : 1;
}
