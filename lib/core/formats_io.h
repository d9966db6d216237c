#pragma once
// JSON bodies of the exchanged files (the members after the envelope of core/document.h), written
// and read. Readers check every member they use and reject unknown ones, with a JSON pointer in
// the message; the JSON Schemas in schemas/ say the same in a form other programs can use.
#include <optional>
#include <string>

#include "core/document.h"
#include "core/formats.h"

namespace gs {

// Appends the members of `body` to `doc` (an envelope from make_document).
void append_body(Json& doc, const Json& body);

Json polygon_body(const PolygonWithHoles& p);
PolygonWithHoles read_polygon_body(const JsonView& root);  // root of a gs-polygon/1 document

Json simple_body(const SimplePolygon& s);
SimplePolygon read_simple_body(const JsonView& root);

Json sweep_body(const SweepPlan& s);
SweepPlan read_sweep_body(const JsonView& root);

Json poses_body(const PoseSet& p);
PoseSet read_poses_body(const JsonView& root);

Json plan_body(const Plan& p);
Plan read_plan_body(const JsonView& root);

Json flight_body(const FlightSummary& f);
FlightSummary read_flight_body(const JsonView& root);

// Parses a file and checks its envelope (schema gs-<kind>/1); the body is read by the caller.
Json read_document(const std::string& path, const std::string& kind);

// Reads a whole file of the given kind: parse, envelope check, body.
PolygonWithHoles read_polygon_file(const std::string& path);
SimplePolygon read_simple_file(const std::string& path);
SweepPlan read_sweep_file(const std::string& path);
PoseSet read_poses_file(const std::string& path);
Plan read_plan_file(const std::string& path);
FlightSummary read_flight_file(const std::string& path);  // gs-flight/1 (flight.json)

// The stage outputs a tool that takes any of them reads (gs-render, gs-export): each read when
// its path is not empty.
struct StageOutputPaths {
  std::string polygon, simple, sweep, poses, plan;
};
struct StageOutputs {
  std::optional<PolygonWithHoles> polygon;
  std::optional<SimplePolygon> simple;
  std::optional<SweepPlan> sweep;
  std::optional<PoseSet> poses;
  std::optional<Plan> plan;
};
StageOutputs read_stage_outputs(const StageOutputPaths& paths);

}  // namespace gs
