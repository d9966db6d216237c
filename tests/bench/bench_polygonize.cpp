// gs-polygonize on the Freiburg map: time and peak memory of each step, polygon figures.
// Usage: bench_polygonize [alpha_cells2] [free|non-free]  (defaults: 10, free)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/terrain.h"
#include "polygonize/polygonize.h"
#include "testing/bench_clock.h"
#include "testing/paths.h"
#include "testing/raster_freiburg.h"

using namespace gs;

using testing::peak_mb;
using testing::timed;

int main(int argc, char** argv) {
  const auto dir = testing::freiburg_dir();
  if (dir.empty()) {
    std::fprintf(stderr, "bench_polygonize: ../shared/maps/freiburg not found\n");
    return 1;
  }
  // In cells² (the authors' 10 by default), as polygonize() takes it.
  const double alpha = argc > 1 ? std::atof(argv[1]) : alpha_in_cells(testing::freiburg_mission(), 0.15);
  polygonize::PolygonizeOptions opt;
  if (argc > 2 && std::string(argv[2]) == "non-free") opt.points = polygonize::PointSet::non_free_cells;
  testing::FreiburgMap map;
  Grid<Terrain> terrain;
  Grid<uint8_t> e;
  PolygonWithHoles p;
  polygonize::PolygonizeStats st;
  const MapSpec spec = testing::freiburg_spec();
  const double t_read = timed([&] { map = testing::read_freiburg(dir); });
  const double t_class = timed([&] { terrain = gs::classify(map.height, &map.mask, spec); });
  const double t_reach = timed([&] { e = gs::reachable_free_space(terrain, spec.start); });
  const double t_poly = timed([&] { p = polygonize::polygonize(e, map.geo, alpha, opt, &st); });
  std::printf("map %d x %d, alpha %.3g cells², point set %s\n", e.cols, e.rows, alpha,
              opt.points == polygonize::PointSet::free_cells ? "free cells (E)" : "non-free cells");
  std::printf("read (GDAL)        %8.3f s\n", t_read);
  std::printf("classify           %8.3f s\n", t_class);
  std::printf("reachable E        %8.3f s   |E| = %zu cells\n", t_reach, st.free_cells);
  std::printf("polygonize         %8.3f s   (alpha shape %.3f s, %zu points, %zu regions)\n", t_poly,
              st.seconds_alpha, st.input_points, st.regions);
  std::printf("polygon            outer %zu vertices, %zu holes, %zu vertices in all, pinches %zu\n",
              p.outer.size(), st.holes, st.vertices, st.pinches_split);
  std::printf("match with E       area %.1f cells² (|E| %zu, %+.3f %%), E cells outside %zu, "
              "other cells inside %zu\n",
              st.area_cells, st.free_cells, 100.0 * (st.area_cells - st.free_cells) / st.free_cells,
              st.e_cells_outside, st.other_cells_inside);
  std::printf("peak memory        %8.1f MB (getrusage max RSS)\n", peak_mb());
  return 0;
}
