// gs-verify: flight log or plan + elevation → independent proof of the guarantee by replaying
// contamination on the grid of E. Exit 1 (after writing verify.json) when the guarantee fails.
#include <cmath>
#include <fstream>
#include <optional>

#include "core/cli.h"
#include "core/error.h"
#include "core/flight_log.h"
#include "core/formats_io.h"
#include "core/input.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/number.h"
#include "core/output.h"
#include "core/terrain.h"
#include "verify/verify.h"

namespace {

// A gs-plan/1 JSON or a flight-log CSV: by extension, else by the first non-blank character.
bool is_plan_file(const std::string& path) {
  auto ends = [&](const char* ext) {
    const std::string e = ext;
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".json")) return true;
  if (ends(".csv")) return false;
  std::ifstream in = gs::open_input_file(path);
  char ch = 0;
  while (in.get(ch) && (ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n')) {
  }
  return in && ch == '{';
}

}  // namespace

int main(int argc, char** argv) {
  struct {
    std::string input, map, output;
    int threads = 0;
    size_t max_cells = gs::kDefaultMaxCells;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string> keys = {"flight_height", "sensor_range", "target_height"};
  return gs::run_tool(
      argc, argv,
      {"gs-verify", "Replay contamination on the map's free space for a flight log or a plan and check that "
                    "every cell is clear at the end.",
       "gs-verify flight.csv --map maps/corridor/map.json -o verify.json"},
      [&](CLI::App& app) {
        app.add_option("input", opt.input, "Flight log (CSV from gs-fly) or team plan (gs-plan/1)")->required();
        app.add_option("--map", opt.map, "Map description (gs-map/2)")->required();
        gs::add_output_option(app, opt.output, "Verification report (gs-verify/1)");
        app.add_option("--threads", opt.threads, "Worker threads (0: one per core)")
            ->check(gs::non_negative_number())
            ->capture_default_str();
        gs::add_max_cells_option(app, opt.max_cells);
        gs::add_mission_options(app, opt.mission, keys);
      },
      [&](gs::ToolContext& ctx) {
        gs::LoadedMap map = gs::load_map(opt.map, opt.max_cells);
        gs::Mission mission = gs::resolve_mission(opt.mission, map, gs::stage_parameter_keys("verify"));
        gs::verify::VerifyOptions options;
        options.threads = opt.threads;
        const bool plan_input = is_plan_file(opt.input);
        std::vector<gs::FlightSample> log;
        std::optional<gs::Plan> plan;
        if (plan_input) {
          plan = gs::read_plan_file(opt.input);
          gs::check_document_map(opt.input, "plan", map);
        } else {
          std::vector<gs::InputRef> flown_from;
          gs::Progress reading = ctx.progress("reading the flight log");
          log = gs::read_flight_log(opt.input, &flown_from, reading.sink());
          gs::check_made_from_map(opt.input, flown_from, map.inputs);
        }
        gs::Progress progress = ctx.progress("replaying contamination");
        options.progress = progress.sink();
        gs::verify::VerifyReport report = plan_input ? gs::verify::verify_plan(map.terrain, mission, *plan, options)
                                                     : gs::verify::verify_flight_log(map.terrain, mission, log, options);
        progress.finish();
        std::vector<gs::InputRef> inputs = gs::collect_inputs({opt.input}, &map, opt.mission);
        gs::Json doc = gs::make_document("verify", ctx.tool(), gs::mission_to_json(mission, keys), inputs);
        gs::append_body(doc, gs::verify::verify_body(report));
        gs::write_file_atomically(opt.output, gs::dump_json(doc));
        if (!report.guarantee) throw gs::Error(gs::verify::failure_summary(report));
        ctx.log("guarantee held: " + std::to_string(report.free_cells) + " cells clear after " +
                std::to_string(report.samples) + " samples (" +
                gs::shortest(std::round(report.end_time * 10) / 10) + " s)");
      });
}
