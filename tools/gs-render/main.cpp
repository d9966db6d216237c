// gs-render: a map and any stage's outputs → PNG (and SVG) pictures, the flight as a GIF
// animation and an MP4 video, and the interactive mission report (one self-contained HTML page).
#include <optional>

#include "core/cli.h"
#include "core/error.h"
#include "core/flight_log.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/output.h"
#include "core/terrain.h"
#include "render/render.h"
#include "render/report.h"
#include "visibility/detection.h"

int main(int argc, char** argv) {
  struct {
    std::string map, flight, summary, output, html;
    gs::StageOutputPaths inputs;
    int contamination_frames = 9;
    bool animation = false, video = false;
    size_t max_cells = gs::kDefaultMaxCells;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string> keys = {"flight_height", "sensor_range", "target_height"};
  return gs::run_tool(
      argc, argv,
      {"gs-render", "Draw the map and whatever stage outputs are given as pictures a person can read.",
       "gs-render --map maps/corridor/map.json --simple simple.json --sweep sweep.json --poses poses.json "
       "--plan plan.json --flight-log flight.csv --flight flight.json --animation --video -o pictures --html report.html"},
      [&](CLI::App& app) {
        app.add_option("--map", opt.map, "Map description (gs-map/2)")->required();
        app.add_option("--polygon", opt.inputs.polygon, "Free-space polygon (gs-polygon/1): rings drawn on map.png");
        app.add_option("--simple", opt.inputs.simple, "Simplified, bridged polygon (gs-simple/1): rings and bridges on map.png");
        app.add_option("--sweep", opt.inputs.sweep, "Sweep schedule (gs-sweep/1) → sweep.png");
        app.add_option("--poses", opt.inputs.poses, "UAV poses (gs-poses/1) → poses.png");
        app.add_option("--plan", opt.inputs.plan, "Team plan (gs-plan/1) → trajectories.png, contamination.png");
        app.add_option("--flight-log", opt.flight, "Flight log CSV of gs-fly → trajectories.png, contamination.png");
        app.add_option("--flight", opt.summary, "Flight statistics (gs-flight/1, flight.json): Table I in the report");
        app.add_option("--contamination-frames", opt.contamination_frames, "Snapshots in contamination.png")
            ->check(CLI::Range(1, 36))
            ->capture_default_str();
        app.add_flag("--animation", opt.animation, "Also write flight.gif (needs --plan or --flight-log)");
        app.add_flag("--video", opt.video,
                     "Also write flight.mp4, the animation as H.264 video through ffmpeg (needs --plan or --flight-log)");
        app.add_option("-o,--output", opt.output, "Folder for the pictures (created if missing)");
        app.add_option("--html", opt.html,
                       "Write the interactive mission report, one self-contained HTML file (needs --plan or "
                       "--flight-log; '-' for standard output)");
        gs::add_max_cells_option(app, opt.max_cells);
        gs::add_mission_options(app, opt.mission, keys);
      },
      [&](gs::ToolContext& ctx) {
        if (opt.output.empty() && opt.html.empty())
          throw gs::UsageError("nothing to write: give -o OUTDIR for the pictures or --html FILE for the report");
        if (opt.animation && opt.output.empty()) throw gs::UsageError("--animation needs -o OUTDIR");
        if (opt.animation && opt.inputs.plan.empty() && opt.flight.empty())
          throw gs::UsageError("--animation needs --plan or --flight-log");
        if (!opt.html.empty() && opt.inputs.plan.empty() && opt.flight.empty())
          throw gs::UsageError("--html needs --plan or --flight-log");
        // Only the report has a table to put flight.json in; silently ignoring it would mislead.
        if (!opt.summary.empty() && opt.html.empty())
          throw gs::UsageError("--flight is for the report: it needs --html");
        if (opt.video && opt.inputs.plan.empty() && opt.flight.empty())
          throw gs::UsageError("--video needs --plan or --flight-log");
        gs::LoadedMap map = gs::load_map(opt.map, opt.max_cells);
        const gs::StageOutputs in = gs::read_stage_outputs(opt.inputs);
        gs::check_stage_outputs_map(opt.inputs, map);
        std::optional<std::vector<gs::FlightSample>> flight;
        if (!opt.flight.empty()) {
          std::vector<gs::InputRef> flown_from;
          gs::Progress reading = ctx.progress("reading the flight log");
          flight = gs::read_flight_log(opt.flight, &flown_from, reading.sink());
          gs::check_made_from_map(opt.flight, flown_from, map.inputs);
          if (!opt.inputs.plan.empty()) gs::check_made_from_map(opt.flight, flown_from, {gs::input_ref(opt.inputs.plan)}, "plan");
          if (flight->empty()) throw gs::Error(opt.flight, "the flight log has no samples");
        }
        std::optional<gs::FlightSummary> summary;
        if (!opt.summary.empty()) summary = gs::read_flight_file(opt.summary);

        gs::render::Scene scene;
        scene.terrain = &map.terrain;
        scene.map_name = map.spec.name;
        scene.mission = gs::resolve_mission(opt.mission, map, gs::stage_parameter_keys("render"));
        scene.polygon = in.polygon ? &*in.polygon : nullptr;
        scene.simple = in.simple ? &*in.simple : nullptr;
        scene.sweep = in.sweep ? &*in.sweep : nullptr;
        scene.poses = in.poses ? &*in.poses : nullptr;
        scene.plan = in.plan ? &*in.plan : nullptr;
        scene.flight = flight ? &*flight : nullptr;
        scene.summary = summary ? &*summary : nullptr;
        gs::render::RenderOptions options;
        options.contamination_frames = opt.contamination_frames;
        // The report is made before any picture is written, so that bad data leaves no output.
        std::string page;
        int frames = 0;
        if (!opt.html.empty()) {
          const gs::visibility::DetectionSets sets(map.terrain, scene.mission);
          std::vector<std::string> files;
          for (const std::string* f : {&opt.inputs.polygon, &opt.inputs.simple, &opt.inputs.sweep, &opt.inputs.poses,
                                       &opt.inputs.plan, &opt.flight, &opt.summary})
            if (!f->empty()) files.push_back(*f);
          gs::Json doc = gs::make_document("report", ctx.tool(), gs::mission_to_json(scene.mission, keys),
                                           gs::collect_inputs(files, &map, opt.mission));
          gs::append_body(doc, gs::render::report_body(scene, options, sets, &frames));
          page = gs::render::report_html(doc, "Mission report: " + scene.caption());
        }
        options.video = opt.video;
        if (!opt.output.empty()) {
          gs::Progress progress =
              ctx.progress(opt.animation ? "drawing pictures and the animation" : "drawing pictures");
          options.progress = progress.sink();
          // The pictures' "wrote ..." lines come after the drawing, so the bar is gone by then.
          gs::render::write_pictures(scene, options, opt.animation, opt.output, [&](const std::string& line) {
            progress.finish();
            ctx.log(line);
          });
        }
        if (!opt.html.empty()) {
          gs::write_file_atomically(opt.html, page);
          ctx.log("wrote " + opt.html + " (" + std::to_string(frames) + " frames, " +
                  std::to_string(page.size() / 1024) + " KiB)");
        }
      });
}
