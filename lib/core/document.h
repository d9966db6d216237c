#pragma once
// The envelope every gsearch JSON file carries: its schema and major version, the tool that made
// it, the parameters used and the inputs it came from (file name + SHA-256).
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"

namespace gs {

struct InputRef {
  std::string name;    // file name, without folders: outputs must not depend on where a run was
  std::string sha256;
};

InputRef input_ref(const std::filesystem::path& path);

inline constexpr int kSchemaMajor = 1;

// {"schema": "gs-<kind>/1", "tool": {"name", "version"}, "parameters", "inputs"}; the caller
// appends the body.
Json make_document(const std::string& kind, const std::string& tool, const Json& parameters,
                   const std::vector<InputRef>& inputs);

// Checks that `doc` is an object whose /schema is gs-<kind>/<kSchemaMajor> with an envelope of
// the right shape, and returns the root view. `name` is the file name for errors.
JsonView open_document(const Json& doc, const std::string& name, const std::string& kind);

// The inputs a document records (open_document has checked their shape).
std::vector<InputRef> recorded_inputs(const JsonView& root);

// Refuses, in one line that names `file`, a document or flight log made from another map: each of
// the map's own files (map.json, elevation, mask: `map_inputs`) must be among the `recorded`
// inputs with the same hash. A file that records no inputs at all (a log from a real flight, a
// plan made by another program) is not checked.
// `what` names the source in the message ("map", or "plan" for a log checked against a plan).
void check_made_from_map(const std::string& file, const std::vector<InputRef>& recorded,
                         const std::vector<InputRef>& map_inputs, const std::string& what = "map");

// The member names of the envelope, for JsonView::only_keys of a whole document.
#define GS_ENVELOPE_KEYS "schema", "tool", "parameters", "inputs"

}  // namespace gs
