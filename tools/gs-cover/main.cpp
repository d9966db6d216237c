// gs-cover: sweep lines + elevation → UAV poses whose 2.5D detection sets cover every line.
#include "core/cli.h"
#include "core/crs.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/output.h"
#include "core/raster_io.h"
#include "core/terrain.h"
#include "cover/cover.h"

int main(int argc, char** argv) {
  struct {
    std::string input, map, output, coverage;
    int threads = 0;
    std::string set_cover = "exact";
    size_t set_cover_nodes = gs::cover::SetCoverSettings{}.node_limit;
    size_t max_cells = gs::kDefaultMaxCells;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string>& keys = gs::stage_parameter_keys("cover");
  return gs::run_tool(
      argc, argv,
      {"gs-cover", "Place UAV poses so that at every step their detection sets cover every sweep line.",
       "gs-cover sweep.json --map maps/corridor/map.json -o poses.json --coverage coverage.tif"},
      [&](CLI::App& app) {
        app.add_option("sweep", opt.input, "Sweep schedule (gs-sweep/1)")->required();
        app.add_option("--map", opt.map, "Map description (gs-map/2)")->required();
        gs::add_output_option(app, opt.output, "UAV poses per step (gs-poses/1)");
        app.add_option("--coverage", opt.coverage,
                       "Also write a GeoTIFF counting how many poses see each cell over the mission");
        app.add_option("--threads", opt.threads, "Worker threads (0: one per core)")
            ->check(gs::non_negative_number())
            ->capture_default_str();
        app.add_option("--set-cover", opt.set_cover,
                       "How the cells that must be seen once are covered: exact (fewest poses, proven within "
                       "the node limit, from the greedy start) or greedy (older versions' rule)")
            ->check(CLI::IsMember({"exact", "greedy"}))
            ->capture_default_str();
        app.add_option("--set-cover-nodes", opt.set_cover_nodes,
                       "Search nodes per set-cover instance before the best cover found is kept unproven")
            ->check(gs::positive_number())
            ->capture_default_str();
        gs::add_max_cells_option(app, opt.max_cells);
        gs::add_mission_options(app, opt.mission, keys);
      },
      [&](gs::ToolContext& ctx) {
        gs::SweepPlan sweep = gs::read_sweep_file(opt.input);
        gs::LoadedMap map = gs::load_map(opt.map, opt.max_cells);
        gs::Mission mission = gs::resolve_mission(opt.mission, map, keys);
        gs::cover::CoverOptions options;
        options.threads = opt.threads;
        options.set_cover = {opt.set_cover == "exact", opt.set_cover_nodes};
        gs::Progress progress = ctx.progress("covering the lines");
        options.progress = progress.sink();
        gs::PoseSet poses = gs::cover::cover_sweep(map.terrain, sweep, mission, options);
        progress.finish();
        std::vector<gs::InputRef> inputs = gs::collect_inputs({opt.input}, &map, opt.mission);
        gs::Json doc = gs::make_document("poses", ctx.tool(), gs::mission_to_json(mission, keys), inputs);
        gs::append_body(doc, gs::poses_body(poses));
        if (!opt.coverage.empty()) {
          // Cells without elevation data are NoData (65535; the counts saturate there, far above
          // any real plan's: Freiburg's most seen cell counts fewer than 100 poses).
          gs::Grid<uint16_t> counts = gs::cover::coverage_counts(map.terrain, poses, mission);
          for (size_t i = 0; i < map.no_data.size(); ++i)
            if (map.no_data.data[i]) counts.data[i] = 65535;
          gs::write_geotiff_u16(opt.coverage, counts, gs::output_georeference(map.spec, map.terrain.geo),
                                {"poses over all steps whose detection set contains the cell", 65535, {}});
        }
        gs::write_file_atomically(opt.output, gs::dump_json(doc));
        ctx.log("team size " + std::to_string(poses.team_size) + " over " + std::to_string(poses.steps.size()) +
                " steps");
        for (const gs::CoverCandidate& c : poses.candidates)
          ctx.log("set cover (" + c.method + "): " + std::to_string(c.set_cover.instances) + " instances, " +
                  std::to_string(c.set_cover.optimal) + " proven minimum, " + std::to_string(c.set_cover.poses) +
                  " poses where greedy takes " + std::to_string(c.set_cover.greedy_poses));
      });
}
