// gs-verify on a Freiburg-sized flight: 12 UAVs as a line across the map (x), sweeping it back and
// forth along y at 0.5 m/s for 7000 s, logged at 10 Hz. Synthetic until real plans exist. Two
// flights: "straight", the line keeps its spacing (7.6 m, footprints 8.4 m wide; it leaks only
// where buildings block the view), and "weaving", each UAV weaves ±2 m sideways out of phase with
// its neighbours, which visits as many distinct cells as a real flight of that length and opens
// gaps (heavy recontamination work). Prints wall-clock and CPU time of the whole verification and
// of its two phases (detection sets, replay), and the peak memory.
// Usage: bench_verify [map.json] [threads]
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/map_io.h"
#include "core/terrain.h"
#include "testing/paths.h"
#include "verify/verify.h"

using namespace gs;

namespace {
double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
double last_cpu = 0;  // CPU seconds (all threads) of the last timed() call
template <class F>
double timed(F&& f) {
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  last_cpu = cpu_seconds() - c0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<visibility::Trajectory> sweeping_line(const Terrain25D& t, int uavs, double duration, double rate,
                                                  double speed, double weave_amplitude) {
  const double res = t.geo.resolution;
  const double x0 = t.geo.origin_x, width = t.height.cols * res;
  const double y_top = t.geo.origin_y - 4 * res, y_bottom = t.geo.origin_y - (t.height.rows - 4) * res;
  const double span = y_top - y_bottom;
  std::vector<visibility::Trajectory> out(static_cast<size_t>(uavs));
  const long samples = static_cast<long>(duration * rate) + 1;
  for (long s = 0; s < samples; ++s) {
    const double time = s / rate;
    // Back and forth along y (a triangle wave), the line spanning the full width.
    const double travelled = std::fmod(speed * time, 2 * span);
    const double y = travelled <= span ? y_top - travelled : y_bottom + (travelled - span);
    for (int j = 0; j < uavs; ++j) {
      const double weave = weave_amplitude * std::sin(2 * M_PI * time / 97.0 + j);
      double x = x0 + (j + 0.5) * width / uavs + weave;
      x = std::clamp(x, x0 + res, x0 + width - res);
      out[static_cast<size_t>(j)].push_back({time, x, y});
    }
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path map_json =
      argc > 1 ? std::filesystem::path(argv[1]) : testing::source_dir() / "maps" / "freiburg" / "map.json";
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  LoadedMap map;
  const double t_load = timed([&] { map = load_map(map_json); });
  const Mission mission = resolve_mission({}, &map.spec);
  const Terrain25D& t = map.terrain;
  size_t free_cells = 0;
  for (uint8_t v : t.reachable.data) free_cells += v;
  std::printf("map %s: %d x %d cells of %.2f m, |E| = %zu; sensor range %.1f m, flight height %.1f m\n",
              map.spec.name.c_str(), t.height.cols, t.height.rows, t.geo.resolution, free_cells,
              mission.sensor_range, mission.flight_height);
  std::printf("load map           %8.3f s\n", t_load);
  for (const double weave : {0.0, 2.0}) {
    const auto trajectories = sweeping_line(t, 12, 7000.0, 10.0, 0.5, weave);
    std::printf("\n== %s flight: 12 UAVs, %zu log samples each (7000 s at 10 Hz), threads %d\n",
                weave > 0 ? "weaving" : "straight", trajectories.front().size(), threads);
    const double mb_before = peak_mb();
    verify::VerifyOptions o;
    o.threads = threads;
    verify::VerifyReport r;
    const double t_all = timed([&] { r = verify::verify_trajectories(t, mission, trajectories, o); });
    std::printf("verify_trajectories %7.3f s wall, %7.3f s CPU  (%zu replay samples, %zu detection sets)\n", t_all,
                last_cpu, r.samples, r.detection_sets);
    std::printf("peak RSS            %7.1f MB (%.1f MB before)\n", peak_mb(), mb_before);

    // The two phases separately: detection sets, then the replay on the cached sets.
    visibility::DetectionSets sets(t, mission);
    const double t_sets = timed([&] {
      std::vector<Cell> cells;
      Grid<uint8_t> seen(t.height.cols, t.height.rows, 0);
      visibility::for_each_sample(trajectories, t.geo.resolution, [&](double, const std::vector<Point2>& ps) {
        for (const Point2& p : ps) {
          const Cell c = t.geo.cell_of(p);
          if (!seen[c]) seen[c] = 1, cells.push_back(c);
        }
      });
      sets.precompute(cells, threads);
    });
    const double c_sets = last_cpu;
    visibility::ReplayOptions lazy;
    lazy.precompute = false;
    visibility::ReplayResult rr;
    const double t_replay = timed([&] { rr = visibility::replay_contamination(sets, trajectories, lazy); });
    std::printf("  detection sets    %7.3f s wall, %7.3f s CPU\n", t_sets, c_sets);
    std::printf("  replay            %7.3f s wall, %7.3f s CPU  (%.1f us CPU per sample)\n", t_replay, last_cpu,
                1e6 * last_cpu / rr.times.size());
    // For scale: the literal method (recount coverage, full flood of the grid) on the first samples.
    {
      const size_t probe = 300;
      Grid<uint8_t> cont = t.reachable, covered(t.height.cols, t.height.rows, 0);
      std::vector<uint32_t> stack;
      const int cols = t.height.cols, rows = t.height.rows;
      timed([&] {
        for (size_t k = 0; k < probe; ++k) {
          std::fill(covered.data.begin(), covered.data.end(), 0);
          for (const auto& tr : trajectories) sets.at_position(tr[k].x, tr[k].y).mark(covered, uint8_t{1});
          stack.clear();
          for (size_t i = 0; i < cont.size(); ++i) {
            if (covered.data[i]) cont.data[i] = 0;
            if (cont.data[i]) stack.push_back(static_cast<uint32_t>(i));
          }
          while (!stack.empty()) {
            const uint32_t i = stack.back();
            stack.pop_back();
            const int c = static_cast<int>(i % cols), r = static_cast<int>(i / cols);
            for (int dr = -1; dr <= 1; ++dr)
              for (int dc = -1; dc <= 1; ++dc) {
                const int nc = c + dc, nr = r + dr;
                if (nc < 0 || nr < 0 || nc >= cols || nr >= rows) continue;
                const size_t n = static_cast<size_t>(nr) * cols + nc;
                if (t.reachable.data[n] && !covered.data[n] && !cont.data[n]) cont.data[n] = 1, stack.push_back(static_cast<uint32_t>(n));
              }
          }
        }
      });
      std::printf("  full flood/sample %7.3f ms CPU per sample (first %zu samples; x %zu samples = %.0f s CPU)\n",
                  1e3 * last_cpu / probe, probe, rr.times.size(), last_cpu / probe * rr.times.size());
    }
    std::printf("result: guarantee %s, %zu cells contaminated at the end, %zu recontamination events, %zu cells "
                "recontaminated in all\n",
                r.guarantee ? "held" : "violated", r.contaminated_cells, r.recontamination_events,
                r.recontaminated_cells);
    std::printf("%s\n", verify::failure_summary(r).c_str());
  }
  std::printf("\npeak RSS at end     %7.1f MB\n", peak_mb());
  return 0;
}
