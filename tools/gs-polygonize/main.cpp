// gs-polygonize: elevation map → reachable free space → alpha-shape polygon with holes.
#include "core/cli.h"
#include "core/crs.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/output.h"
#include "core/raster_io.h"
#include "core/terrain.h"
#include "polygonize/polygonize.h"

namespace {
constexpr uint8_t kNoData = 255;  // free.tif's value for cells without elevation data
}  // namespace

int main(int argc, char** argv) {
  struct {
    std::string map, output, free_space;
    size_t max_cells = gs::kDefaultMaxCells;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string>& keys = gs::stage_parameter_keys("polygonize");
  return gs::run_tool(
      argc, argv,
      {"gs-polygonize", "Classify an elevation map, find the free space reachable from the start and "
                        "trace it as a polygon with holes (alpha shape).",
       "gs-polygonize maps/corridor/map.json -o polygon.json --free-space free.tif"},
      [&](CLI::App& app) {
        app.add_option("map", opt.map, "Map description (gs-map/2)")->required();
        gs::add_output_option(app, opt.output, "Polygon file (gs-polygon/1)");
        app.add_option("--free-space", opt.free_space,
                       "Also write the free-space raster (GeoTIFF: 0 not traversable, 1 traversable but "
                       "unreachable, 2 reachable, 255 no elevation data = NoData; named and coloured classes)");
        gs::add_max_cells_option(app, opt.max_cells);
        gs::add_mission_options(app, opt.mission, keys);
      },
      [&](gs::ToolContext& ctx) {
        gs::LoadedMap map = gs::load_map(opt.map, opt.max_cells);
        gs::Mission mission = gs::resolve_mission(opt.mission, map, keys);
        gs::polygonize::PolygonizeStats stats;
        gs::PolygonWithHoles polygon =
            gs::polygonize::polygonize(map.terrain.reachable, map.terrain.geo,
                                       gs::alpha_in_cells(mission, map.terrain.geo.resolution), &stats);
        stats.no_data_cells = map.no_data_cells;
        std::vector<gs::InputRef> inputs = gs::collect_inputs({}, &map, opt.mission);
        gs::Json params = gs::mission_to_json(mission, keys);
        params["map"] = map.spec.name;
        params["resolution"] = map.terrain.geo.resolution;
        params["origin"] = {map.terrain.geo.origin_x, map.terrain.geo.origin_y};
        params["crs"] = map.terrain.geo.crs;
        gs::Json doc = gs::make_document("polygon", ctx.tool(), params, inputs);
        gs::append_body(doc, gs::polygon_body(polygon));
        doc["stats"] = gs::polygonize::stats_json(stats);
        if (!opt.free_space.empty()) {
          gs::Grid<uint8_t> raster(map.terrain.terrain.cols, map.terrain.terrain.rows, 0);
          for (size_t i = 0; i < raster.size(); ++i)
            raster.data[i] = map.terrain.reachable.data[i] ? 2 : gs::traversable(map.terrain.terrain.data[i]) ? 1 : 0;
          // Cells without elevation data are walls to every stage; here they keep their own value.
          for (size_t i = 0; i < map.no_data.size(); ++i)
            if (map.no_data.data[i]) raster.data[i] = kNoData;
          gs::write_geotiff_u8(opt.free_space, raster, gs::output_georeference(map.spec, map.terrain.geo),
                               {"free space (DESIGN section 3)",
                                kNoData,
                                {{0, "not traversable", 90, 90, 90},
                                 {1, "traversable, unreachable", 200, 170, 90},
                                 {2, "reachable free space (E)", 120, 200, 120},
                                 {kNoData, "no elevation data", 0, 0, 0}}});
        }
        gs::write_file_atomically(opt.output, gs::dump_json(doc));
        ctx.log(std::to_string(polygon.outer.size()) + " outer vertices, " + std::to_string(polygon.holes.size()) +
                " holes");
      });
}
