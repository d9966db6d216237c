// Detection sets per second on the Freiburg map at its published parameters (h_r 6.0 m,
// s_range 4.2 m, h_t 0.2 m, 0.15 m cells), single- and multi-threaded. Prints figures; not a test.
#include <sys/resource.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>

#include "testing/terrain_freiburg.h"
#include "testing/terrain_synthetic.h"
#include "visibility/detection.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double cpu_seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

}  // namespace

int main() {
  using namespace gs;
  std::optional<Terrain25D> loaded = testing::load_freiburg();
  const char* source = "Freiburg elevation.tif + mask.tif";
  if (!loaded) {
    source = "synthetic random terrain (Freiburg map not found)";
    testing::RandomTerrainOptions o;
    o.buildings = 200;
    o.quantum = 0.05;
    loaded = testing::random_terrain(1, 610, 1031, o);
  }
  const Terrain25D& t = *loaded;
  const visibility::SensorModel sensor = visibility::SensorModel::from(testing::freiburg_sensing());
  std::printf("terrain: %s, %d x %d cells of %.2f m\n", source, t.height.cols, t.height.rows,
              t.geo.resolution);
  std::printf("sensor: h_r %.1f m, s_range %.1f m, h_t %.2f m\n", sensor.flight_height,
              sensor.sensor_range, sensor.target_height);

  auto t0 = std::chrono::steady_clock::now();
  visibility::DetectionSets sets(t, sensor);
  std::printf("setup (ray table + per-cell arrays): %.3f s\n", seconds_since(t0));
  const auto& table = sets.table();
  size_t ray_cells = 0;
  for (size_t k = 0; k < table.targets(); ++k)
    ray_cells += std::max(std::abs(table.target_dc[k]), std::abs(table.target_dr[k]));
  std::printf("ray table: radius %d cells, %zu targets, %zu trie nodes (%.2f per target; "
              "per-target rays would walk %zu cells)\n",
              table.radius, table.targets(), table.nodes(),
              static_cast<double>(table.nodes()) / table.targets(), ray_cells);

  // Every free cell of the map, in a shuffled order (no cache locality advantage).
  std::vector<Cell> cells;
  for (int r = 0; r < t.height.rows; ++r)
    for (int c = 0; c < t.height.cols; ++c)
      if (traversable(t.terrain.at(c, r))) cells.push_back({c, r});
  std::mt19937_64 rng(7);
  std::shuffle(cells.begin(), cells.end(), rng);
  const size_t sample = std::min<size_t>(cells.size(), 60000);
  std::vector<Cell> work(cells.begin(), cells.begin() + static_cast<long>(sample));

  // Single thread, uncached.
  t0 = std::chrono::steady_clock::now();
  double c0 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
  size_t total = 0;
  for (const Cell& c : work) total += sets.compute(c).size();
  double single = seconds_since(t0), single_cpu = cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - c0;
  std::printf("single thread: %zu sets in %.2f s wall = %.0f sets/s; %.2f s CPU = %.0f sets per "
              "CPU-second (mean |D| %.0f cells)\n",
              sample, single, sample / single, single_cpu, sample / single_cpu,
              static_cast<double>(total) / sample);

  // Baseline: the O(R) per-pair predicate for every target (the O(R^3) per-cell method).
  const size_t slow = 300;
  t0 = std::chrono::steady_clock::now();
  size_t slow_total = 0;
  for (size_t i = 0; i < slow; ++i) {
    const Cell p = work[i];
    for (size_t k = 0; k < table.targets(); ++k)
      slow_total += visibility::detects(t, sensor, p, {p.col + table.target_dc[k], p.row + table.target_dr[k]});
  }
  double slow_time = seconds_since(t0);
  (void)slow_total;
  std::printf("baseline, per-pair rays: %.0f sets/s (%.1fx slower)\n", slow / slow_time,
              (sample / single) / (slow / slow_time));

  // Memoised, in parallel.
  for (int threads : {1, 2, static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))}) {
    visibility::DetectionSets fresh(t, sensor);
    t0 = std::chrono::steady_clock::now();
    double p0 = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
    fresh.precompute(work, threads);
    double dt = seconds_since(t0), cpu = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID) - p0;
    std::printf("precompute (memoised) on %d thread(s): %.2f s wall = %.0f sets/s (%.2f s CPU)\n",
                threads, dt, sample / dt, cpu);
  }
  const size_t all = t.height.size();
  std::printf("whole map (%zu cells) at the single-thread rate: %.1f s\n", all,
              all / (sample / single));
  std::printf("memory: %zu bytes of bits per set; peak RSS %ld MiB\n",
              (table.targets() + 63) / 64 * 8, peak_rss_kib() / 1024);
  std::printf("hardware threads: %u\n", std::thread::hardware_concurrency());
  return 0;
}
