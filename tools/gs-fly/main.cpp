// gs-fly: fly a team plan with simulated quadrotors; flight log CSV and the paper's Table I.
#include "core/cli.h"
#include "core/flight_log.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/number.h"
#include "core/output.h"
#include "core/terrain.h"
#include "fly/fly.h"

int main(int argc, char** argv) {
  struct {
    std::string input, map, output, log;
    gs::fly::FlyOptions fly;
    // 1 mm: far below a cell (0.15 m on Freiburg) and the protocol's 0.07 m tolerance.
    double log_tolerance = 0.001;
    size_t max_cells = gs::kDefaultMaxCells;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string>& keys = gs::stage_parameter_keys("fly");
  return gs::run_tool(
      argc, argv,
      {"gs-fly", "Fly a team plan with simulated quadrotors under synchronised execution; write the "
                 "flight log and the statistics of the paper's Table I.",
       "gs-fly plan.json --map maps/corridor/map.json -o flight.json --log flight.csv"},
      [&](CLI::App& app) {
        app.add_option("plan", opt.input, "Team plan (gs-plan/1)")->required();
        app.add_option("--map", opt.map, "Map description (gs-map/2)")->required();
        gs::add_output_option(app, opt.output, "Flight statistics (gs-flight/1)");
        app.add_option("--log", opt.log, "Flight log CSV, one row per UAV per sample")->required();
        app.add_option("--physics-rate", opt.fly.physics_rate, "Integration and control rate [Hz], >= 200")
            ->check(gs::number_between(200, 100000))
            ->capture_default_str();
        app.add_option("--log-rate", opt.fly.log_rate, "Flight log rate [Hz]")
            ->check(gs::positive_number())
            ->capture_default_str();
        app.add_option("--log-tolerance", opt.log_tolerance,
                       "Leave out of the log the samples that linear interpolation between the kept ones "
                       "gives back within this distance; 0 keeps every sample [m]")
            ->check(gs::non_negative_number())
            ->capture_default_str();
        app.add_option("--position-tolerance", opt.fly.position_tolerance, "Waypoint reached within [m]")
            ->check(gs::positive_number())
            ->capture_default_str();
        app.add_option("--speed-tolerance", opt.fly.speed_tolerance, "... and below [m/s]")
            ->check(gs::positive_number())
            ->capture_default_str();
        gs::add_max_cells_option(app, opt.max_cells);
        gs::add_mission_options(app, opt.mission, keys);
      },
      [&](gs::ToolContext& ctx) {
        gs::Plan plan = gs::read_plan_file(opt.input);
        gs::LoadedMap map = gs::load_map(opt.map, opt.max_cells);
        gs::check_document_map(opt.input, "plan", map);
        gs::Mission mission = gs::resolve_mission(opt.mission, map, keys);
        gs::Progress progress = ctx.progress("flying");
        opt.fly.progress = progress.sink();
        gs::fly::FlightResult flight = gs::fly::fly_plan(plan, map.terrain, mission, opt.fly);
        progress.finish();
        std::vector<gs::InputRef> inputs = gs::collect_inputs({opt.input}, &map, opt.mission);
        gs::Json params = gs::mission_to_json(mission, keys);
        params["physics_rate"] = opt.fly.physics_rate;
        params["log_rate"] = opt.fly.log_rate;
        params["log_tolerance"] = opt.log_tolerance;
        params["position_tolerance"] = opt.fly.position_tolerance;
        params["speed_tolerance"] = opt.fly.speed_tolerance;
        gs::Json doc = gs::make_document("flight", ctx.tool(), params, inputs);
        gs::append_body(doc, gs::flight_body(flight.summary));
        doc["log"] = std::filesystem::path(opt.log).filename().string();
        gs::write_file_atomically(opt.log, gs::flight_log_csv(gs::thin_flight_log(flight.samples, opt.log_tolerance), inputs));
        gs::write_file_atomically(opt.output, gs::dump_json(doc));
        ctx.log(std::to_string(plan.team_size) + " UAVs, mission time " + gs::shortest(flight.summary.mission_time) +
                " s");
      });
}
