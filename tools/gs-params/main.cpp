// gs-params: prints the mission parameters one stage would use, resolved from the map's mission,
// --mission and flags. Makefile.pipeline keeps one such file per stage so that changing a
// parameter reruns exactly the stages that read it.
#include <iostream>

#include "core/cli.h"
#include "core/map_io.h"
#include "core/terrain.h"

int main(int argc, char** argv) {
  struct {
    std::string stage, map;
    gs::MissionOptions mission;
  } opt;
  return gs::run_tool(
      argc, argv,
      {"gs-params", "Print the mission parameters a stage would use (JSON on standard output).",
       "gs-params sweep --map maps/corridor/map.json --mission maps/corridor/mission.json"},
      [&](CLI::App& app) {
        app.add_option("stage", opt.stage, "polygonize, simplify, sweep, cover, assign, certify, fly, verify, render or export")
            ->required();
        app.add_option("--map", opt.map, "Map description (gs-map/1), for its default mission");
        std::vector<std::string> all;
        for (const auto& p : gs::mission_parameters()) all.push_back(p.key);
        gs::add_mission_options(app, opt.mission, all);
      },
      [&](gs::ToolContext&) {
        const auto& keys = gs::stage_parameter_keys(opt.stage);
        std::optional<gs::MapSpec> spec;
        if (!opt.map.empty()) spec = gs::read_map_spec(opt.map);
        gs::Mission mission = gs::resolve_mission(opt.mission, spec ? &*spec : nullptr);
        std::cout << gs::dump_json(gs::mission_to_json(mission, keys));
      });
}
