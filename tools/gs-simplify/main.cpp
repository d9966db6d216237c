// gs-simplify: polygon with holes → Douglas–Peucker → holes bridged into one weakly simple polygon.
#include "core/cli.h"
#include "core/formats_io.h"
#include "core/limits.h"
#include "core/map_io.h"
#include "core/output.h"
#include "core/terrain.h"
#include "simplify/simplify.h"

int main(int argc, char** argv) {
  struct {
    std::string input, output;
    size_t max_vertices = gs::kDefaultMaxPolygonVertices;
    gs::MissionOptions mission;
  } opt;
  const std::vector<std::string>& keys = gs::stage_parameter_keys("simplify");
  return gs::run_tool(
      argc, argv,
      {"gs-simplify", "Simplify a polygon with holes (Douglas-Peucker, topology kept), drop small holes "
                      "and bridge the rest into one simply connected polygon.",
       "gs-simplify polygon.json -o simple.json --epsilon 10"},
      [&](CLI::App& app) {
        app.add_option("polygon", opt.input, "Polygon file (gs-polygon/1)")->required();
        gs::add_output_option(app, opt.output, "Simplified, bridged polygon (gs-simple/1)");
        gs::add_max_vertices_option(app, opt.max_vertices, "polygons");
        gs::add_mission_options(app, opt.mission, keys, false);
      },
      [&](gs::ToolContext& ctx) {
        gs::Json doc = gs::read_document(opt.input, "polygon");
        gs::JsonView root(doc, opt.input);
        const double resolution = root["parameters"]["resolution"].positive();
        gs::PolygonWithHoles polygon = gs::read_polygon_file(opt.input);
        size_t vertices = polygon.outer.size();
        for (const auto& h : polygon.holes) vertices += h.size();
        gs::check_vertex_limit(opt.input, vertices, opt.max_vertices);
        try {
          gs::simplify::validate(polygon);
        } catch (const gs::Error& e) {
          throw gs::Error(opt.input, e.what());
        }
        gs::Mission mission = gs::resolve_mission(opt.mission, nullptr);
        gs::simplify::SimplifyStats stats;
        gs::SimplePolygon simple = gs::simplify::simplify(polygon, mission.epsilon, mission.min_hole_area, &stats);
        std::vector<gs::InputRef> inputs = gs::collect_inputs({opt.input}, nullptr, opt.mission);
        gs::Json params = gs::mission_to_json(mission, keys);
        params["resolution"] = resolution;
        params["crs"] = root["parameters"].has("crs") ? root["parameters"]["crs"].string() : "";
        gs::Json out = gs::make_document("simple", ctx.tool(), params, inputs);
        gs::append_body(out, gs::simple_body(simple));
        out["stats"] = gs::simplify::stats_json(stats);
        gs::write_file_atomically(opt.output, gs::dump_json(out));
        ctx.log(std::to_string(simple.bridged.size()) + " vertices after bridging " +
                std::to_string(simple.bridges.size()) + " holes");
      });
}
