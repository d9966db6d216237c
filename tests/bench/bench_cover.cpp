// cover_sweep on a synthetic sweep over a Freiburg-sized terrain: time, team size and peak memory.
// Prints figures; not a test.
#include <sys/resource.h>

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "core/terrain.h"
#include "cover/cover.h"
#include "testing/terrain_freiburg.h"
#include "testing/terrain_synthetic.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// A sweep from north to south: at each step a zig-zag front across the whole width, split into
// three lines, moved south by δ = s_range / 2 between steps.
gs::SweepPlan synthetic_sweep(const gs::Terrain25D& t, double delta) {
  gs::SweepPlan plan;
  plan.method = "given";
  const double res = t.geo.resolution;
  const double x0 = t.geo.origin_x + 0.5 * res, x1 = t.geo.origin_x + (t.height.cols - 0.5) * res;
  const double top = t.geo.origin_y - 0.5 * res, bottom = t.geo.origin_y - (t.height.rows - 0.5) * res;
  const double amplitude = 4 * delta;
  for (double y = top - amplitude; y > bottom + amplitude; y -= delta) {
    gs::SweepStep step;
    const int pieces = 3, zigs = 4;  // zig-zag vertices per piece
    for (int p = 0; p < pieces; ++p) {
      gs::Polyline line;
      for (int k = 0; k <= zigs; ++k) {
        double f = (p * zigs + k) / double(pieces * zigs);
        line.push_back({x0 + f * (x1 - x0), y + ((p * zigs + k) % 2 ? amplitude : -amplitude)});
      }
      step.lines.push_back({line, 0});
    }
    plan.steps.push_back(step);
  }
  return plan;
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
  // E, as load_map computes it (the largest component: no start cell here), so that the cover's
  // strips and its pass over unseen cells run as in the pipeline.
  loaded->reachable = reachable_free_space(loaded->terrain, std::nullopt);
  const Terrain25D& t = *loaded;
  const Mission mission = testing::freiburg_sensing();
  const SweepPlan plan = synthetic_sweep(t, mission.delta());
  size_t lines = 0;
  double length = 0;
  for (const auto& s : plan.steps)
    for (const auto& l : s.lines) {
      ++lines;
      for (size_t i = 1; i < l.points.size(); ++i)
        length += std::hypot(l.points[i].x() - l.points[i - 1].x(), l.points[i].y() - l.points[i - 1].y());
    }
  std::printf("terrain: %s, %d x %d cells of %.2f m\n", source, t.height.cols, t.height.rows,
              t.geo.resolution);
  std::printf("synthetic sweep: %zu steps, %zu lines, %.0f m of lines in all\n", plan.steps.size(),
              lines, length);
  std::printf("peak RSS before covering: %ld MiB\n", peak_rss_kib() / 1024);

  PoseSet reference;
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int threads : {1, 2, hw}) {
    auto t0 = std::chrono::steady_clock::now();
    double c0 = cpu_seconds();
    visibility::DetectionSets sets(t, mission);  // fresh: every run computes its own sets
    // The pipeline's options (margin, line extension, what the line ends and whole lines pass
    // over) but for the pass over unseen cells, timed on its own below: these fronts leave the
    // map's top and bottom edges unswept, which no real sweep does.
    cover::CoverOptions on_threads;
    on_threads.threads = threads;
    cover::CoverOptions options = cover::with_mission(on_threads, mission, t.geo.resolution);
    options.unseen_cells = false;
    PoseSet poses = cover::cover_sweep(sets, plan, options);
    double dt = seconds_since(t0), cpu = cpu_seconds() - c0;
    size_t total = 0;
    for (const auto& s : poses.steps) total += s.poses.size();
    bool same = threads == 1 || (poses.team_size == reference.team_size &&
                                 poses.steps.size() == reference.steps.size());
    if (threads != 1)
      for (size_t s = 0; same && s < poses.steps.size(); ++s) {
        same = poses.steps[s].poses.size() == reference.steps[s].poses.size();
        for (size_t i = 0; same && i < poses.steps[s].poses.size(); ++i)
          same = poses.steps[s].poses[i].position == reference.steps[s].poses[i].position;
      }
    std::printf("cover_sweep, %d thread(s): %.2f s wall, %.2f s CPU, %zu detection sets, team size "
                "%d, %zu poses%s; peak RSS %ld MiB\n",
                threads, dt, cpu, sets.cached(), poses.team_size, total,
                same ? "" : " (DIFFERS from 1 thread!)", peak_rss_kib() / 1024);
    if (threads == 1) reference = std::move(poses);
  }
  // The pipeline's whole cover (both candidates, the pass over unseen cells), with the set covers
  // solved greedily and exactly: what the exact search costs and saves.
  for (bool exact : {false, true}) {
    auto t0 = std::chrono::steady_clock::now();
    visibility::DetectionSets sets(t, mission);
    cover::CoverOptions on_threads;
    on_threads.threads = hw;
    on_threads.set_cover.exact = exact;
    PoseSet poses = cover::cover_sweep(sets, plan, cover::with_mission(on_threads, mission, t.geo.resolution));
    size_t total = 0;
    for (const auto& s : poses.steps) total += s.poses.size();
    std::printf("whole cover, %s set cover, %d thread(s): %.2f s wall, team size %d (%s), %zu poses\n",
                exact ? "exact" : "greedy", hw, seconds_since(t0), poses.team_size, poses.method.c_str(), total);
    for (const CoverCandidate& c : poses.candidates)
      std::printf("  %s: team %d; %zu set-cover instances, %zu proven minimum, %zu poses (greedy %zu)\n",
                  c.method.c_str(), c.team_size, c.set_cover.instances, c.set_cover.optimal, c.set_cover.poses,
                  c.set_cover.greedy_poses);
  }
  auto t0 = std::chrono::steady_clock::now();
  auto counts = cover::coverage_counts(t, reference, mission);
  size_t seen = 0, free_cells = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    seen += counts.data[i] > 0;
    free_cells += traversable(t.terrain.data[i]);
  }
  std::printf("coverage_counts: %.2f s; %zu of %zu free cells seen at least once\n",
              seconds_since(t0), seen, free_cells);
  std::printf("hardware threads: %d\n", hw);
  return 0;
}
