// gs-sweep: bridged polygon → least-cost order of sweep-line splits and the moving lines L(1..T).
#include <cmath>

#include "core/cli.h"
#include "core/error.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/number.h"
#include "core/output.h"
#include "core/terrain.h"
#include "sweep/sweep.h"

namespace {

// A schedule of the user's own: {"root": r, "order": [edge, ...]} (a gs-sweep/1 file works too).
void read_given_order(const std::string& path, gs::sweep::SweepOptions& options) {
  gs::Json doc = gs::read_json_file(path);
  gs::JsonView root(doc, path);
  options.given_root = static_cast<int>(root["root"].integer_in(0, 1 << 30));
  auto order = root["order"];
  for (size_t i = 0; i < order.array_size(); ++i)
    options.given_order.push_back(static_cast<int>(order[i].integer_in(0, 1 << 30)));
}

}  // namespace

int main(int argc, char** argv) {
  struct {
    std::string input, output, order_file;
    std::string method = "choice-set";
    std::string schedule = "sequential";
    double parallel_budget = 0;
    size_t exact_max_edges = 20;
    size_t max_vertices = gs::kDefaultMaxSweepVertices;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string>& keys = gs::stage_parameter_keys("sweep");
  return gs::run_tool(
      argc, argv,
      {"gs-sweep", "Find the order of sweep-line splits of least UAV cost in a bridged polygon and "
                   "discretise the lines' motion.",
       "gs-sweep simple.json -o sweep.json --sensor-range 4.2"},
      [&](CLI::App& app) {
        app.add_option("simple", opt.input, "Bridged polygon (gs-simple/1)")->required();
        gs::add_output_option(app, opt.output, "Sweep schedule (gs-sweep/1)");
        app.add_option("--method", opt.method, "choice-set (the paper's algorithm), exact (optimal, small "
                                               "polygons) or given (cost the order in --order)")
            ->check(CLI::IsMember({"choice-set", "exact", "given"}))
            ->capture_default_str();
        app.add_option("--order", opt.order_file, "With --method given: JSON {\"root\": r, \"order\": [...]}")
            ->check(CLI::ExistingFile);
        app.add_option("--schedule", opt.schedule,
                       "sequential (one split event at a time) or parallel (events in separate gaps side by "
                       "side, docs/sweep.md)")
            ->check(CLI::IsMember({"sequential", "parallel"}))
            ->capture_default_str();
        app.add_option("--parallel-budget", opt.parallel_budget,
                       "With --schedule parallel: most UAV cost the steps may have at once; 0: the sequential "
                       "sweep's adapted cost")
            ->check(CLI::Range(0.0, 1e9))
            ->capture_default_str();
        app.add_option("--exact-max-edges", opt.exact_max_edges, "Largest polygon the exact method accepts")
            ->capture_default_str();
        gs::add_max_vertices_option(app, opt.max_vertices, "bridged polygons");
        gs::add_mission_options(app, opt.mission, keys, false);
      },
      [&](gs::ToolContext& ctx) {
        if ((opt.method == "given") != !opt.order_file.empty())
          throw gs::UsageError("--order goes with --method given, and --method given needs --order");
        gs::SimplePolygon simple = gs::read_simple_file(opt.input);
        gs::check_vertex_limit(opt.input, simple.bridged.size(), opt.max_vertices);
        try {
          gs::sweep::check_polygon(simple.bridged);
        } catch (const gs::Error& e) {
          throw gs::Error(opt.input, e.what());
        }
        gs::Mission mission = gs::resolve_mission(opt.mission, nullptr);
        gs::sweep::SweepOptions options;
        options.method = opt.method;
        options.sensor_range = mission.sensor_range;
        options.delta = mission.delta();
        options.exact_max_edges = opt.exact_max_edges;
        options.schedule = opt.schedule;
        options.parallel_budget = opt.parallel_budget;
        std::vector<std::string> files = {opt.input};
        if (!opt.order_file.empty()) {
          read_given_order(opt.order_file, options);
          files.push_back(opt.order_file);
        }
        std::vector<gs::InputRef> inputs = gs::collect_inputs(files, nullptr, opt.mission);
        gs::Progress progress = ctx.progress("planning the sweep");
        options.progress = progress.sink();
        gs::SweepPlan plan = gs::sweep::plan_sweep(simple.bridged, options);
        progress.finish();
        gs::Json params = gs::mission_to_json(mission, keys);
        params["method"] = opt.method;
        params["delta"] = options.delta;
        params["schedule"] = opt.schedule;
        if (opt.schedule == "parallel") params["parallel_budget"] = opt.parallel_budget;
        gs::Json doc = gs::make_document("sweep", ctx.tool(), params, inputs);
        gs::append_body(doc, gs::sweep_body(plan));
        gs::write_file_atomically(opt.output, gs::dump_json(doc));
        for (const auto& j : plan.jumps)
          ctx.log("split " + std::to_string(j.split) + " (edge " + std::to_string(j.edge) + "): the lines' family jumps by " +
                  gs::shortest(std::round(j.size * 100) / 100) + " m (a discontinuity of the geodesics); carried across it in " +
                  std::to_string(j.steps) + " blended steps");
        ctx.log("cost " + gs::shortest(plan.cost_2d) + " (2D), " + gs::shortest(plan.cost_adapted) +
                " with bridges; " + std::to_string(plan.steps.size()) + " steps (" + plan.schedule +
                ", lines at most " + gs::shortest(std::round(plan.peak_line_cost * 1000) / 1000) + ")");
      });
}
