// Time and peak memory of the choice-set sweep on random polygons; prints a table and the fitted
// growth exponent. Not run by ctest; figures go to tests/bench/RESULTS.md ("## gs-sweep").
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "sweep/sweep.h"
#include "testing/sweep_maps.h"
#include "testing/sweep_polygons.h"

namespace {

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports KiB
}

struct Row {
  int edges;
  double seconds, cost, rss;
  size_t max_profiles;
};

// Benchmarks one polygon (motion off).
Row bench_polygon(const gs::BridgedPolygon& polygon, double sensor_range = 4.2) {
  gs::sweep::SweepOptions o;
  o.sensor_range = sensor_range;
  o.delta = sensor_range / 2;
  o.motion = false;
  auto t0 = std::chrono::steady_clock::now();
  gs::SweepPlan plan = gs::sweep::plan_sweep(polygon, o);
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  size_t mp = 0;
  for (const auto& st : plan.profile_stats) mp = std::max(mp, st.max_profiles);
  return {static_cast<int>(polygon.size()), s, plan.cost_2d, peak_rss_mb(), mp};
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{25, 50, 100, 200, 400};
  if (argc > 1) {
    sizes.clear();
    for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  }
  std::printf("%8s %12s %10s %14s %12s\n", "edges", "seconds", "cost", "max profiles", "peak RSS MB");
  std::vector<Row> rows;
  for (int n : sizes) {
    // Random polygons on a 4n × 4n grid of metres: corridors of a few metres like a real map.
    gs::BridgedPolygon p = gs::testing::random_polygon(n, 2024 + n, 4.0 * n);
    Row r = bench_polygon(p);
    rows.push_back(r);
    std::printf("%8d %12.3f %10.3f %14zu %12.1f\n", r.edges, r.seconds, r.cost, r.max_profiles, r.rss);
    std::fflush(stdout);
  }
  // Least-squares slope of log time against log edges.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (const Row& r : rows) {
    if (r.seconds <= 0) continue;
    double x = std::log(r.edges), y = std::log(r.seconds);
    sx += x; sy += y; sxx += x * x; sxy += x * y; ++m;
  }
  if (m >= 2) std::printf("fitted growth exponent: time ~ n^%.2f\n", (m * sxy - sx * sy) / (m * sxx - sx * sx));
  // The bundled maps' simplified polygons (load_map + polygonize + simplify, as the tools do),
  // with the motion on: its step count T and its share of the time.
  for (const char* name : {"corridor", "town", "freiburg"}) {
    auto map = gs::testing::sweep_map(name);
    if (!map) {
      std::printf("%s: map data not present, skipped\n", name);
      continue;
    }
    Row r = bench_polygon(map->polygon, map->sensor_range);
    gs::sweep::SweepOptions o;
    o.sensor_range = map->sensor_range;
    o.delta = map->delta;
    auto t0 = std::chrono::steady_clock::now();
    gs::SweepPlan plan = gs::sweep::plan_sweep(map->polygon, o);
    double with_motion = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %d edges, cost %.3f, %.3f s without motion, %.3f s with motion, T = %zu steps, peak RSS %.1f MB\n",
                name, r.edges, r.cost, r.seconds, with_motion, plan.steps.size(), peak_rss_mb());
    // The same with the split events in parallel (default budget): the schedule itself is a
    // list scheduler over the events' precomputed configurations.
    o.schedule = "parallel";
    t0 = std::chrono::steady_clock::now();
    gs::SweepPlan parallel = gs::sweep::plan_sweep(map->polygon, o);
    double with_parallel = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s parallel: %.3f s with motion, T = %zu steps, lines' peak %.2f UAVs (sequential %.2f)\n", name,
                with_parallel, parallel.steps.size(), parallel.peak_line_cost, plan.peak_line_cost);
    std::fflush(stdout);
  }
  return 0;
}
