#include "core/document.h"

#include "core/error.h"
#include "core/sha256.h"
#include "core/version.h"

namespace gs {

InputRef input_ref(const std::filesystem::path& path) {
  return {path.filename().string(), sha256_file(path)};
}

Json make_document(const std::string& kind, const std::string& tool, const Json& parameters,
                   const std::vector<InputRef>& inputs) {
  Json doc;
  doc["schema"] = "gs-" + kind + "/" + std::to_string(kSchemaMajor);
  doc["tool"] = {{"name", tool}, {"version", kVersion}};
  doc["parameters"] = parameters.is_null() ? Json::object() : parameters;
  Json list = Json::array();
  for (const auto& in : inputs) list.push_back({{"name", in.name}, {"sha256", in.sha256}});
  doc["inputs"] = list;
  return doc;
}

JsonView open_document(const Json& doc, const std::string& name, const std::string& kind) {
  JsonView root(doc, name);
  root.expect_object();
  std::string expected = "gs-" + kind + "/" + std::to_string(kSchemaMajor);
  std::string schema = root["schema"].string();
  if (schema != expected) {
    std::string prefix = "gs-" + kind + "/";
    if (schema.rfind(prefix, 0) == 0)
      root["schema"].fail("unsupported version \"" + schema + "\"; this gsearch reads " + expected);
    root["schema"].fail("expected a " + expected + " document, found \"" + schema + "\"");
  }
  auto tool = root["tool"];
  tool.only_keys({"name", "version"});
  tool["name"].string();
  tool["version"].string();
  root["parameters"].expect_object();
  auto inputs = root["inputs"];
  for (size_t i = 0; i < inputs.array_size(); ++i) {
    inputs[i].only_keys({"name", "sha256"});
    inputs[i]["name"].string();
    inputs[i]["sha256"].string();
  }
  return root;
}

std::vector<InputRef> recorded_inputs(const JsonView& root) {
  std::vector<InputRef> out;
  auto inputs = root["inputs"];
  for (size_t i = 0; i < inputs.array_size(); ++i) out.push_back({inputs[i]["name"].string(), inputs[i]["sha256"].string()});
  return out;
}

void check_made_from_map(const std::string& file, const std::vector<InputRef>& recorded,
                         const std::vector<InputRef>& map_inputs, const std::string& what) {
  if (recorded.empty()) return;
  auto short_hash = [](const std::string& h) { return "sha256 " + h.substr(0, 12) + "…"; };
  for (const InputRef& mine : map_inputs) {
    bool found = false;
    const InputRef* same_name = nullptr;
    for (const InputRef& r : recorded) {
      found = found || r.sha256 == mine.sha256;
      if (r.name == mine.name) same_name = &r;
    }
    if (found) continue;
    if (same_name)
      throw Error(file, "was made from another " + what + ": its " + mine.name + " has " +
                            short_hash(same_name->sha256) + ", this " + what + "'s has " + short_hash(mine.sha256) +
                            " (give the " + what + " it was made from)");
    throw Error(file, "was made from another " + what + ": this " + what + "'s " + mine.name + " (" +
                          short_hash(mine.sha256) + ") is not among its inputs (give the " + what +
                          " it was made from)");
  }
}

}  // namespace gs
