// gs-assign: poses per step → which UAV flies to which pose (Hungarian method on travel time).
#include <cmath>

#include "assign/assign.h"
#include "core/cli.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/number.h"
#include "core/output.h"
#include "core/terrain.h"

int main(int argc, char** argv) {
  struct {
    std::string input, map, output;
    size_t max_cells = gs::kDefaultMaxCells;
    gs::MissionOptions mission;
    bool no_certify = false;
    std::string trajectory = "smooth";
    std::string fly_ahead = "best";
    int threads = 0;
  } opt;
  const std::vector<std::string>& keys = gs::stage_parameter_keys("assign");
  return gs::run_tool(
      argc, argv,
      {"gs-assign", "Assign UAVs to the poses of each step, minimising total travel time (Hungarian "
                    "method), certify each transition for every timing of its departure phases (splitting "
                    "them where it leaks) and time the synchronised plan.",
       "gs-assign poses.json --map maps/corridor/map.json -o plan.json"},
      [&](CLI::App& app) {
        app.add_option("poses", opt.input, "UAV poses per step (gs-poses/1)")->required();
        app.add_option("--map", opt.map, "Map description (gs-map/2): terrain for the clearance")->required();
        gs::add_output_option(app, opt.output, "Team plan (gs-plan/1)");
        app.add_flag("--no-certify", opt.no_certify,
                     "Keep the heuristic departure phases unchecked (the plan then carries no certificate)");
        app.add_option("--trajectory", opt.trajectory,
                       "How the UAVs fly (docs/flight.md): smooth (through the waypoints wherever the "
                       "protocol needs no hold) or stop-and-go (a stop at every waypoint)")
            ->check(CLI::IsMember({"smooth", "stop-and-go"}))
            ->capture_default_str();
        app.add_option("--fly-ahead", opt.fly_ahead,
                       "How UAVs without a pose fly to their next one (docs/flight.md): direct, spread, "
                       "free (on their own clock, outside the protocol's waves), or best (each way on the "
                       "kept cover; the one the certificate ranks first, then the shortest mission)")
            ->check(CLI::IsMember({"best", "direct", "spread", "free"}))
            ->capture_default_str();
        app.add_option("--threads", opt.threads,
                       "Worker threads (0: one per core): the candidate plans, and the certificate's footprints")
            ->capture_default_str();
        gs::add_max_cells_option(app, opt.max_cells);
        gs::add_mission_options(app, opt.mission, keys);
      },
      [&](gs::ToolContext& ctx) {
        gs::PoseSet poses = gs::read_poses_file(opt.input);
        gs::LoadedMap map = gs::load_map(opt.map, opt.max_cells);
        gs::check_document_map(opt.input, "poses", map);
        gs::Mission mission = gs::resolve_mission(opt.mission, map, keys);
        gs::Progress progress = ctx.progress(opt.no_certify ? "assigning" : "assigning and certifying");
        std::vector<std::string> tried;
        gs::Plan plan = gs::assign::assign_best_cover(poses, map.terrain, mission, [&] {
          gs::assign::AssignOptions o;
          o.certify = !opt.no_certify;
          o.trajectory = gs::trajectory_mode(opt.trajectory);
          o.compare_fly_ahead = opt.fly_ahead == "best";
          if (opt.fly_ahead == "spread") o.fly_ahead = gs::assign::FlyAhead::spread;
          if (opt.fly_ahead == "free") o.fly_ahead = gs::assign::FlyAhead::free;
          o.threads = opt.threads;
          o.certificate.threads = opt.threads;
          o.progress = progress.sink();
          return o;
        }(), &tried);
        progress.finish();
        std::vector<gs::InputRef> inputs = gs::collect_inputs({opt.input}, &map, opt.mission);
        gs::Json doc = gs::make_document("plan", ctx.tool(), gs::mission_to_json(mission, keys), inputs);
        gs::append_body(doc, gs::plan_body(plan));
        gs::write_file_atomically(opt.output, gs::dump_json(doc));
        std::string line = std::to_string(plan.team_size) + " UAVs, planned mission time " +
                           gs::shortest(std::round(plan.planned_mission_time * 10) / 10) + " s (" +
                           plan.trajectory.mode;
        if (plan.trajectory.mode == "smooth")
          line += ": " + std::to_string(plan.trajectory.flown_through) + " step boundaries flown through, " +
                  std::to_string(plan.trajectory.slowed) + " of them slowed, " +
                  std::to_string(plan.trajectory.stopped) + " stopped at";
        line += ")";
        if (const auto& c = plan.certificate)
          line += "; " + std::to_string(c->certified) + " of " + std::to_string(c->transitions) +
                  " transitions certified (" + std::to_string(c->repaired) + " by splitting their departure phases)";
        if (tried.size() > 1) {
          line += "; covers planned: ";
          for (size_t k = 0; k < tried.size(); ++k) line += (k ? "; " : "") + tried[k];
          line += "; kept " + plan.cover;
          if (!plan.fly_ahead.empty()) line += " (fly-ahead " + plan.fly_ahead + ")";
        }
        ctx.log(line);
      });
}
