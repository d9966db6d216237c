// gs-params: prints the mission parameters one stage would use, resolved from the map's mission,
// --mission and flags. Makefile.pipeline keeps one such file per stage so that changing a
// parameter reruns exactly the stages that read it. With --map it also checks every parameter
// against the map's resolution, so that a value no stage could work with stops the make before
// the first stage; --map-files lists map.json and its rasters, for the make's dependencies (the
// mission is tracked per stage through the parameter files).
#include <iostream>

#include "core/cli.h"
#include "core/error.h"
#include "core/map_io.h"
#include "core/raster_io.h"
#include "core/terrain.h"

namespace {

// The map's cell size: map.json's "resolution", else the elevation GeoTIFF's header.
std::optional<double> map_resolution(const gs::MapSpec& spec) {
  if (spec.resolution) return spec.resolution;
  const gs::RasterInfo info = gs::read_height_raster_info(spec.elevation_path);
  if (info.has_geotransform) return info.geo.resolution;
  return std::nullopt;  // gs-polygonize says that map.json needs "resolution"
}

}  // namespace

int main(int argc, char** argv) {
  struct {
    std::string stage, map;
    bool map_files = false;
    gs::MissionOptions mission;
  } opt;
  return gs::run_tool(
      argc, argv,
      {"gs-params", "Print the mission parameters a stage would use (JSON on standard output).",
       "gs-params sweep --map maps/corridor/map.json --mission maps/corridor/mission.json"},
      [&](CLI::App& app) {
        app.add_option("stage", opt.stage, "polygonize, simplify, sweep, cover, assign, certify, fly, verify, render or export");
        app.add_option("--map", opt.map, "Map description (gs-map/2), for its default mission and its resolution");
        app.add_flag("--map-files", opt.map_files,
                     "Print map.json and the rasters it names (elevation, mask), one per line, instead");
        std::vector<std::string> all;
        for (const auto& p : gs::mission_parameters()) all.push_back(p.key);
        gs::add_mission_options(app, opt.mission, all);
      },
      [&](gs::ToolContext&) {
        if (opt.map_files) {
          if (opt.map.empty()) throw gs::UsageError("--map-files needs --map");
          const gs::MapSpec spec = gs::read_map_spec(opt.map);
          std::cout << opt.map << "\n" << spec.elevation_path << "\n";
          if (!spec.mask_path.empty()) std::cout << spec.mask_path << "\n";
          return;
        }
        if (opt.stage.empty()) throw gs::UsageError("stage is required (or --map-files)");
        const auto& keys = gs::stage_parameter_keys(opt.stage);
        std::optional<gs::MapSpec> spec;
        if (!opt.map.empty()) spec = gs::read_map_spec(opt.map);
        gs::Mission mission = gs::resolve_mission(opt.mission, spec ? &*spec : nullptr);
        if (spec)
          if (auto resolution = map_resolution(*spec)) {
            std::vector<std::string> all;
            for (const auto& p : gs::mission_parameters()) all.push_back(p.key);
            gs::check_mission_for_map(mission, *resolution, all);
          }
        std::cout << gs::dump_json(gs::mission_to_json(mission, keys));
      });
}
