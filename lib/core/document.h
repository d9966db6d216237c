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

// The member names of the envelope, for JsonView::only_keys of a whole document.
#define GS_ENVELOPE_KEYS "schema", "tool", "parameters", "inputs"

}  // namespace gs
