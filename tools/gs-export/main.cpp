// gs-export: map + any stage's outputs → GIS layers (GeoPackage, RFC 7946 GeoJSON) in the map's
// CRS, and per UAV an autopilot mission (QGroundControl .plan, MAVLink QGC WPL 110) with the plan's
// time-triggered schedule (gs-schedule/1). docs/export.md.
#include <filesystem>
#include <optional>

#include "core/cli.h"
#include "core/error.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/motion.h"
#include "core/number.h"
#include "core/output.h"
#include "core/terrain.h"
#include "export/autopilot.h"
#include "export/layers.h"
#include "export/schedule_json.h"

int main(int argc, char** argv) {
  struct {
    std::string map, output, geojson, missions, origin, prefix;
    gs::StageOutputPaths inputs;
    std::string firmware = "px4";
    size_t max_cells = gs::kDefaultMaxCells;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string>& keys = gs::stage_parameter_keys("export");
  return gs::run_tool(
      argc, argv,
      {"gs-export",
       "Write the map's stages as GIS layers (GeoPackage, GeoJSON) and each UAV's flight as an "
       "autopilot mission (QGroundControl .plan, QGC WPL 110) with its time-triggered schedule.",
       "gs-export --map maps/corridor/map.json --polygon polygon.json --simple simple.json --sweep sweep.json "
       "--poses poses.json --plan plan.json -o corridor.gpkg --geojson . --missions ."},
      [&](CLI::App& app) {
        app.add_option("--map", opt.map, "Map description (gs-map/2)")->required();
        app.add_option("--polygon", opt.inputs.polygon, "Free-space polygon (gs-polygon/1) → layer free_space");
        app.add_option("--simple", opt.inputs.simple, "Simplified polygon (gs-simple/1) → layers simplified, bridges");
        app.add_option("--sweep", opt.inputs.sweep, "Sweep schedule (gs-sweep/1) → layer sweep_lines");
        app.add_option("--poses", opt.inputs.poses, "UAV poses (gs-poses/1) → layer poses");
        app.add_option("--plan", opt.inputs.plan,
                       "Team plan (gs-plan/1) → layers waypoints, trajectories, cleared; the missions");
        app.add_option("-o,--output", opt.output, "GeoPackage to write (one layer per kind)");
        app.add_option("--geojson", opt.geojson, "Folder for one RFC 7946 GeoJSON file per layer (created if missing)");
        app.add_option("--missions", opt.missions,
                       "Folder for <prefix>-uavNN.plan, <prefix>-uavNN.waypoints and <prefix>.schedule.json "
                       "(needs --plan; created if missing)");
        app.add_option("--prefix", opt.prefix, "File name prefix (default: the map's name)");
        app.add_option("--origin", opt.origin,
                       "LAT,LON: WGS 84 position of world (0, 0) for a map without a CRS (overrides map.json's "
                       "geographic_origin); default: map.json's geographic_origin");
        app.add_option("--firmware", opt.firmware, "Autopilot of the .plan files")
            ->check(CLI::IsMember({"px4", "ardupilot"}))
            ->capture_default_str();
        gs::add_max_cells_option(app, opt.max_cells);
        gs::add_mission_options(app, opt.mission, keys);
      },
      [&](gs::ToolContext& ctx) {
        if (opt.output.empty() && opt.geojson.empty() && opt.missions.empty())
          throw gs::UsageError("nothing to write: give -o FILE.gpkg, --geojson DIR or --missions DIR");
        if (!opt.missions.empty() && opt.inputs.plan.empty()) throw gs::UsageError("--missions needs --plan");
        gs::LoadedMap map = gs::load_map(opt.map, opt.max_cells);
        const gs::Mission mission = gs::resolve_mission(opt.mission, map, keys);
        std::optional<gs::MapSpec::GeographicOrigin> origin = map.spec.geographic_origin;
        if (!opt.origin.empty()) origin = gs::exporter::parse_origin(opt.origin);
        const gs::exporter::Georeference geo(map.terrain.geo, origin,
                                             std::filesystem::path(opt.map).filename().string());
        const gs::StageOutputs stages = gs::read_stage_outputs(opt.inputs);
        gs::check_stage_outputs_map(opt.inputs, map);
        const std::string& plan_name = opt.inputs.plan;
        std::optional<gs::exporter::Schedule> schedule;
        std::vector<gs::exporter::UavMission> missions;
        if (stages.plan) {
          schedule = gs::exporter::flown_schedule_of(*stages.plan, map.terrain, mission, plan_name);
          missions = gs::exporter::missions_of(*schedule, map.terrain, mission, plan_name);
        }
        const std::string prefix = opt.prefix.empty() ? map.spec.name : opt.prefix;

        // Everything is computed before the first file is written: a failure leaves old outputs as they were.
        std::vector<gs::exporter::Layer> layers;
        if (!opt.output.empty() || !opt.geojson.empty()) {
          gs::exporter::ExportInputs in;
          in.terrain = &map.terrain;
          in.stages = &stages;
          in.schedule = schedule ? &*schedule : nullptr;
          in.missions = stages.plan ? &missions : nullptr;
          in.mission = &mission;
          in.sweep_name = opt.inputs.sweep;
          in.poses_name = opt.inputs.poses;
          layers = gs::exporter::build_layers(in);
        }
        if (!opt.missions.empty()) {
          std::filesystem::create_directories(opt.missions);
          gs::exporter::AutopilotOptions ap;
          ap.firmware = opt.firmware == "px4" ? gs::exporter::Firmware::px4 : gs::exporter::Firmware::ardupilot;
          ap.speed = mission.max_speed;
          ap.acceptance_radius = gs::kProtocolTolerance;
          gs::exporter::write_missions(opt.missions, prefix, missions, geo, ap);
          std::vector<gs::InputRef> inputs = gs::collect_inputs({plan_name}, &map, opt.mission);
          gs::Json params = gs::mission_to_json(mission, keys);
          params["firmware"] = opt.firmware;
          gs::Json doc = gs::make_document("schedule", ctx.tool(), params, inputs);
          gs::append_body(doc, gs::exporter::schedule_body(*schedule, missions, geo, gs::kProtocolTolerance));
          gs::write_file_atomically((std::filesystem::path(opt.missions) / (prefix + ".schedule.json")).string(),
                                    gs::dump_json(doc));
          ctx.log(std::to_string(missions.size()) + " missions, mission time " + gs::shortest(schedule->mission_time) +
                  " s");
        }
        if (!opt.geojson.empty()) {
          std::filesystem::create_directories(opt.geojson);
          gs::exporter::write_geojson(opt.geojson, prefix, layers, geo);
        }
        // Last of all: Makefile.pipeline takes the GeoPackage for the mark that the export is complete.
        if (!opt.output.empty()) {
          gs::exporter::write_geopackage(opt.output, layers, geo);
          ctx.log(std::to_string(layers.size()) + " layers in " + geo.description());
        }
      });
}
