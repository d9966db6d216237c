// gs-simplify on the Freiburg polygon: time and peak memory of RDP and bridging, vertex and hole
// counts before and after. The polygon is gs-polygonize's on Freiburg, or a gs-polygon/1 file
// given as argv[1].
#include <sys/resource.h>

#include <chrono>
#include <cstdio>

#include "simplify/simplify.h"
#include "testing/raster_freiburg.h"
#include "core/formats_io.h"
#include "core/terrain.h"
#include "polygonize/polygonize.h"
#include "testing/bench_clock.h"
#include "testing/paths.h"

using namespace gs;

using testing::peak_mb;
using testing::timed;

int main(int argc, char** argv) {
  const Mission m = testing::freiburg_mission();
  std::optional<PolygonWithHoles> polygon;
  if (argc > 1) {
    polygon = read_polygon_file(argv[1]);
  } else {
    if (testing::freiburg_dir().empty()) {
      std::fprintf(stderr, "bench_simplify: ../shared/maps/freiburg not present\n");
      return 1;
    }
    const LoadedMap map = load_map(testing::source_dir() / "maps" / "freiburg" / "map.json");
    polygon = polygonize::polygonize(map.terrain.reachable, map.terrain.geo,
                                     alpha_in_cells(m, map.terrain.geo.resolution));
  }
  const double res = 0.15, eps = m.epsilon, min_hole = m.min_hole_area;
  double mb_before = peak_mb();
  PolygonWithHoles rings;
  SimplePolygon out;
  simplify::SimplifyStats st;
  const double t_val = timed([&] { simplify::validate(*polygon); });
  const double t_rdp = timed([&] { rings = simplify::simplify_rings(*polygon, eps, min_hole, &st); });
  const double t_bridge = timed([&] { out = simplify::bridge(rings); });
  // The whole stage as gs-simplify runs it (validation of input and output included).
  const double t_all = timed([&] { out = simplify::simplify(*polygon, eps, min_hole, &st); });
  std::printf("epsilon %.2f m (%.0f cells), minimum hole %.3f m² (%.0f cells²)\n", eps, eps / res,
              min_hole, min_hole / (res * res));
  std::printf("before             outer %zu vertices, %zu holes, %zu vertices in all\n",
              polygon->outer.size(), st.holes_before, st.vertices_before);
  std::printf("after RDP          outer %zu vertices, %zu holes with %zu vertices, %zu in all; "
              "%zu holes dropped, %zu vertices put back for topology\n",
              st.outer_vertices_after, st.holes_after, st.hole_vertices_after, st.vertices_after,
              st.dropped_holes, st.refinements);
  std::printf("bridged            %zu vertices, %zu bridges\n", st.bridged_vertices, st.bridges);
  std::printf("reference          outer 37, 25 holes with 112 vertices (149 in all), bridged 207\n");
  std::printf("validate input     %8.4f s\n", t_val);
  std::printf("RDP (topology)     %8.4f s\n", t_rdp);
  std::printf("bridging           %8.4f s\n", t_bridge);
  std::printf("simplify() total   %8.4f s\n", t_all);
  std::printf("peak memory        %8.1f MB (getrusage max RSS; %.1f MB after reading)\n", peak_mb(), mb_before);
  return 0;
}
