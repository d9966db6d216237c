// The transition certificate (gs-certify) on Freiburg. With a plan (bench_certify PLAN MAP), that
// plan; without, a synthetic sweep: 12 UAVs as a line across the map (7 m apart), stepping 1 m
// along y per step over 800 steps, every UAV in one wave. Prints the wall-clock time of the
// detection sets' set-up, the certificate on 1 and 2 threads, its cost per transition, and the
// peak memory. Figures: tests/bench/RESULTS.md.
#include <cstdio>
#include <filesystem>

#include "certify/certificate.h"
#include "core/formats_io.h"
#include "core/map_io.h"
#include "core/terrain.h"
#include "testing/bench_clock.h"
#include "testing/paths.h"

using namespace gs;

namespace {

Plan synthetic_sweep(const Terrain25D& t) {
  Plan plan;
  const int uavs = 12, steps = 800;
  plan.team_size = uavs;
  plan.uavs.resize(uavs);
  const double x0 = t.geo.origin_x, y_top = t.geo.origin_y;
  for (int k = 0; k < steps; ++k)
    for (int j = 0; j < uavs; ++j) {
      UavPlan& u = plan.uavs[static_cast<size_t>(j)];
      u.waypoints.push_back({x0 + 3.5 + 7.0 * j, y_top - 2.0 - 1.0 * (k % 150), 6.0});
      u.planned_arrival.push_back(k);
      u.pose.push_back(j);
      u.phase.push_back(0);
    }
  return plan;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path map_json =
      argc > 2 ? std::filesystem::path(argv[2]) : testing::source_dir() / "maps" / "freiburg" / "map.json";
  if (!std::filesystem::exists(map_json)) {
    std::printf("bench_certify: %s not found\n", map_json.c_str());
    return 0;
  }
  LoadedMap map;
  const double t_load = testing::timed([&] { map = load_map(map_json.string()); });
  const Mission mission = resolve_mission(MissionOptions{}, &map.spec);
  const Plan plan = argc > 1 ? read_plan_file(argv[1]) : synthetic_sweep(map.terrain);
  std::printf("map %s: %d x %d cells, loaded in %.2f s; plan: %s, %zu UAVs, %zu steps\n", map.spec.name.c_str(),
              map.terrain.height.cols, map.terrain.height.rows, t_load, argc > 1 ? argv[1] : "synthetic sweep",
              plan.uavs.size(), plan.uavs.front().waypoints.size());
  for (int threads : {1, 2}) {
    visibility::DetectionSets sets(map.terrain, mission);
    certify::CertifyOptions options;
    options.threads = threads;
    certify::CertificateReport report;
    const double t = testing::timed([&] { report = certify::certify_plan(sets, plan, options); });
    std::printf("threads %d: %.2f s wall, %.2f ms per transition (%d transitions, %d waves, %zu detection sets); %s\n",
                threads, t, 1000 * t / std::max(1, report.transitions), report.transitions, report.waves,
                sets.cached(), certify::certificate_summary(report, map.terrain.geo).substr(0, 120).c_str());
  }
  std::printf("peak RSS %.0f MB\n", testing::peak_mb());
  return 0;
}
