// gs-render: a map and any stage's outputs → PNG pictures, and a GIF animation of the flight.
#include <optional>

#include "core/cli.h"
#include "core/error.h"
#include "core/flight_log.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/terrain.h"
#include "render/render.h"

int main(int argc, char** argv) {
  struct {
    std::string map, flight, output;
    gs::StageOutputPaths inputs;
    int contamination_frames = 9;
    bool animation = false;
    size_t max_cells = gs::kDefaultMaxCells;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string> keys = {"flight_height", "sensor_range", "target_height"};
  return gs::run_tool(
      argc, argv,
      {"gs-render", "Draw the map and whatever stage outputs are given as pictures a person can read.",
       "gs-render --map maps/corridor/map.json --simple simple.json --sweep sweep.json --poses poses.json "
       "--plan plan.json --flight-log flight.csv --animation -o pictures"},
      [&](CLI::App& app) {
        app.add_option("--map", opt.map, "Map description (gs-map/1)")->required();
        app.add_option("--polygon", opt.inputs.polygon, "Free-space polygon (gs-polygon/1): rings drawn on map.png");
        app.add_option("--simple", opt.inputs.simple, "Simplified, bridged polygon (gs-simple/1): rings and bridges on map.png");
        app.add_option("--sweep", opt.inputs.sweep, "Sweep schedule (gs-sweep/1) → sweep.png");
        app.add_option("--poses", opt.inputs.poses, "UAV poses (gs-poses/1) → poses.png");
        app.add_option("--plan", opt.inputs.plan, "Team plan (gs-plan/1) → trajectories.png, contamination.png");
        app.add_option("--flight-log", opt.flight, "Flight log CSV of gs-fly → trajectories.png, contamination.png");
        app.add_option("--contamination-frames", opt.contamination_frames, "Snapshots in contamination.png")
            ->check(CLI::Range(1, 36))
            ->capture_default_str();
        app.add_flag("--animation", opt.animation, "Also write flight.gif (needs --plan or --flight-log)");
        app.add_option("-o,--output", opt.output, "Folder for the pictures (created if missing)")->required();
        gs::add_max_cells_option(app, opt.max_cells);
        gs::add_mission_options(app, opt.mission, keys);
      },
      [&](gs::ToolContext& ctx) {
        if (opt.animation && opt.inputs.plan.empty() && opt.flight.empty())
          throw gs::UsageError("--animation needs --plan or --flight-log");
        gs::LoadedMap map = gs::load_map(opt.map, opt.max_cells);
        const gs::StageOutputs in = gs::read_stage_outputs(opt.inputs);
        std::optional<std::vector<gs::FlightSample>> flight;
        if (!opt.flight.empty()) {
          gs::Progress reading = ctx.progress("reading the flight log");
          flight = gs::read_flight_log(opt.flight, reading.sink());
          if (flight->empty()) throw gs::Error(opt.flight, "the flight log has no samples");
        }

        gs::render::Scene scene;
        scene.terrain = &map.terrain;
        scene.map_name = map.spec.name;
        scene.mission = gs::resolve_mission(opt.mission, &map.spec);
        scene.polygon = in.polygon ? &*in.polygon : nullptr;
        scene.simple = in.simple ? &*in.simple : nullptr;
        scene.sweep = in.sweep ? &*in.sweep : nullptr;
        scene.poses = in.poses ? &*in.poses : nullptr;
        scene.plan = in.plan ? &*in.plan : nullptr;
        scene.flight = flight ? &*flight : nullptr;
        gs::render::RenderOptions options;
        options.contamination_frames = opt.contamination_frames;
        gs::Progress progress = ctx.progress(opt.animation ? "drawing pictures and the animation" : "drawing pictures");
        options.progress = progress.sink();
        // The pictures' "wrote ..." lines come after the drawing, so the bar is gone by then.
        gs::render::write_pictures(scene, options, opt.animation, opt.output, [&](const std::string& line) {
          progress.finish();
          ctx.log(line);
        });
      });
}
