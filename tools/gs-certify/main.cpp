// gs-certify: team plan + map → the transition certificate: a proof, step by step, that the plan
// keeps the guarantee for every timing its execution protocol admits (docs/certificate.md). Exit 1
// (after writing certificate.json) when a transition or the discrete plan fails.
#include "certify/certificate.h"
#include "certify/report_json.h"
#include "core/cli.h"
#include "core/error.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/output.h"
#include "core/terrain.h"

int main(int argc, char** argv) {
  struct {
    std::string input, map, output;
    gs::certify::CertifyOptions certify;
    size_t max_cells = gs::kDefaultMaxCells;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string>& keys = gs::stage_parameter_keys("certify");
  return gs::run_tool(
      argc, argv,
      {"gs-certify", "Prove, transition by transition, that a team plan keeps every cleared cell clear for "
                     "every timing of its waves (each UAV within --tolerance of its reference).",
       "gs-certify plan.json --map maps/corridor/map.json -o certificate.json"},
      [&](CLI::App& app) {
        app.add_option("plan", opt.input, "Team plan (gs-plan/1)")->required();
        app.add_option("--map", opt.map, "Map description (gs-map/2)")->required();
        gs::add_output_option(app, opt.output, "Certificate (gs-certificate/1)");
        app.add_option("--tolerance", opt.certify.tolerance,
                       "Metres a UAV may stray from its reference segment or waypoint")
            ->check(gs::non_negative_number())
            ->capture_default_str();
        app.add_option("--threads", opt.certify.threads, "Worker threads (0: one per core)")
            ->check(gs::non_negative_number())
            ->capture_default_str();
        gs::add_max_cells_option(app, opt.max_cells);
        gs::add_mission_options(app, opt.mission, keys);
      },
      [&](gs::ToolContext& ctx) {
        gs::LoadedMap map = gs::load_map(opt.map, opt.max_cells);
        gs::Mission mission = gs::resolve_mission(opt.mission, map, keys);
        const gs::Plan plan = gs::read_plan_file(opt.input);
        gs::check_document_map(opt.input, "plan", map);
        gs::visibility::DetectionSets sets(map.terrain, mission);
        gs::Progress progress = ctx.progress("certifying");
        opt.certify.progress = progress.sink();
        const gs::certify::CertificateReport report = gs::certify::certify_plan(sets, plan, opt.certify);
        progress.finish();
        std::vector<gs::InputRef> inputs = gs::collect_inputs({opt.input}, &map, opt.mission);
        gs::Json params = gs::mission_to_json(mission, keys);
        params["tolerance"] = opt.certify.tolerance;
        gs::Json doc = gs::make_document("certificate", ctx.tool(), params, inputs);
        gs::append_body(doc, gs::certify::certificate_body(report, map.terrain.geo));
        gs::write_file_atomically(opt.output, gs::dump_json(doc));
        const std::string summary = gs::certify::certificate_summary(report, map.terrain.geo);
        if (!report.certificate) throw gs::Error(opt.input, "not certified: " + summary);
        ctx.log(summary);
      });
}
