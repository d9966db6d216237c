#pragma once
// map.json (gs-map/2) and mission files (gs-mission/2), and the mission options every tool shares.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/json_io.h"
#include "core/limits.h"
#include "core/mission.h"

namespace gs {

// Paths inside the map are resolved against the map file's folder.
MapSpec read_map_spec(const std::filesystem::path& map_json);
Mission read_mission_file(const std::filesystem::path& path, Mission base = {});

// A mission parameter as tools expose it: "--sensor-range" ⇄ Mission::sensor_range.
struct MissionParameter {
  const char* key;  // JSON member and flag name with '_' → '-'
  double Mission::*member;
  const char* unit;
  const char* description;
};
const std::vector<MissionParameter>& mission_parameters();

// --mission FILE plus one flag per named parameter. Precedence, lowest first: built-in defaults,
// the map's own mission file, --mission, flags. --help says so for every flag, with the built-in
// default and its unit; `reads_map` is false for the tools that read no map (gs-simplify,
// gs-sweep: their flags default to --mission, then the built-in value).
struct MissionOptions {
  std::string mission_file;
  std::map<std::string, double> flags;
};
void add_mission_options(CLI::App& app, MissionOptions& options, const std::vector<std::string>& keys,
                         bool reads_map = true);
Mission resolve_mission(const MissionOptions& options, const MapSpec* map);

// The mission parameters each stage reads: "polygonize", "simplify", "sweep", "cover", "assign",
// "fly", "verify", "render". The one list tools and Makefile.pipeline (through gs-params) use.
const std::vector<std::string>& stage_parameter_keys(const std::string& stage);

// Lengths and areas of the inputs in whole or fractional cells at `resolution` metres per cell.
// A value within 1e-9 of a whole number of cells is that number (decimal inputs, binary doubles).
double cells_from_area(double area_m2, double resolution);
int cells_at_least(double length_m, double resolution);  // rounded up
double alpha_in_cells(const Mission& m, double resolution);

// Refuses, with one line that names the parameter, values of the parameters in `keys` that
// cannot work at the map's resolution (docs/formats.md, Limits): every tool that reads a map
// calls it before it starts its work, and gs-params --map before the first stage.
void check_mission_for_map(const Mission& m, double resolution, const std::vector<std::string>& keys);

Json mission_to_json(const Mission& m, const std::vector<std::string>& keys);
// The files a resolved mission came from, for an output's "inputs": the map's mission file, then
// --mission unless it is that same file.
std::vector<std::filesystem::path> mission_sources(const MissionOptions& options, const MapSpec* map);

}  // namespace gs
