#include "core/map_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/cli.h"
#include "core/error.h"
#include "core/number.h"

namespace gs {
namespace {

std::string flag_name(const char* key) {
  std::string s = key;
  for (auto& c : s)
    if (c == '_') c = '-';
  return s;
}

std::filesystem::path resolve(const std::filesystem::path& base_dir, const std::string& p) {
  std::filesystem::path path(p);
  return path.is_absolute() ? path : (base_dir / path).lexically_normal();
}

}  // namespace

const std::vector<MissionParameter>& mission_parameters() {
  static const std::vector<MissionParameter> table = {
      {"flight_height", &Mission::flight_height, "m", "UAV height above the ground (h_r)"},
      {"sensor_range", &Mission::sensor_range, "m", "horizontal detection range (s_range)"},
      {"target_height", &Mission::target_height, "m", "height of a target's top (h_t)"},
      {"alpha", &Mission::alpha, "m^2", "alpha-shape parameter, a squared radius"},
      {"epsilon", &Mission::epsilon, "m", "Douglas-Peucker tolerance"},
      {"min_hole_area", &Mission::min_hole_area, "m^2", "smaller holes are dropped"},
      {"line_step", &Mission::line_step, "m", "max distance between consecutive lines; 0 = s_range/2"},
      {"cover_margin", &Mission::cover_margin, "m", "poses cover cells within s_range minus this"},
      {"cover_band", &Mission::cover_band, "m", "half-width of the band beside a line that must be seen too"},
      {"max_speed", &Mission::max_speed, "m/s", "UAV maximum speed"},
      {"max_acceleration", &Mission::max_acceleration, "m/s^2", "UAV maximum acceleration"},
      {"clearance", &Mission::clearance, "m", "minimum height above terrain in transfers"},
  };
  return table;
}

Mission read_mission_file(const std::filesystem::path& path, Mission base) {
  Json doc = read_json_file(path);
  JsonView root(doc, path.string());
  root.expect_object();
  std::string schema = root["schema"].string();
  if (schema == "gs-mission/1")
    root["schema"].fail("gs-mission/1 gave alpha, epsilon and min_hole_area in cells; gs-mission/2 takes m², m "
                        "and m²: multiply epsilon by the cell size and the two areas by its square "
                        "(scripts/upgrade-map MAP.json converts a map and its mission)");
  if (schema != "gs-mission/2") root["schema"].fail("expected \"gs-mission/2\", found \"" + schema + "\"");
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() == "schema" || it.key() == "description") continue;
    const MissionParameter* found = nullptr;
    for (const auto& p : mission_parameters())
      if (it.key() == p.key) found = &p;
    if (!found) root[it.key()].fail("unknown mission parameter");
    JsonView v = root[it.key()];
    base.*(found->member) = (it.key() == "line_step" || it.key() == "cover_margin" ||
        it.key() == "cover_band") ? v.non_negative() : v.positive();
  }
  return base;
}

MapSpec read_map_spec(const std::filesystem::path& map_json) {
  Json doc = read_json_file(map_json);
  JsonView root(doc, map_json.string());
  root.only_keys({"schema", "name", "description", "elevation", "resolution", "origin", "crs",
                  "geographic_origin", "classification", "mask", "start", "mission"});
  std::string schema = root["schema"].string();
  if (schema == "gs-map/1")
    root["schema"].fail("gs-map/1 gave classification grow and border in cells; gs-map/2 takes metres: multiply "
                        "them by the cell size (scripts/upgrade-map MAP.json converts a map and its mission)");
  if (schema != "gs-map/2") root["schema"].fail("expected \"gs-map/2\", found \"" + schema + "\"");
  const auto dir = map_json.parent_path();
  MapSpec spec;
  spec.name = root["name"].string();
  auto elevation = root["elevation"];
  elevation.only_keys({"file", "scale", "offset"});
  spec.elevation_path = resolve(dir, elevation["file"].string()).string();
  if (auto s = elevation.optional("scale")) spec.height_scale = s->positive();
  if (auto o = elevation.optional("offset")) spec.height_offset = o->number();
  if (auto r = root.optional("resolution")) spec.resolution = r->positive();
  if (auto o = root.optional("origin")) {
    Point2 p = o->point2();
    spec.origin = std::make_pair(p.x(), p.y());
  }
  if (auto c = root.optional("crs")) spec.crs = c->string();
  if (auto g = root.optional("geographic_origin")) {
    g->only_keys({"lat", "lon"});
    const double lat = (*g)["lat"].number(), lon = (*g)["lon"].number();
    if (lat < -90 || lat > 90) (*g)["lat"].fail("must be between -90 and 90 (degrees)");
    if (lon < -180 || lon > 180) (*g)["lon"].fail("must be between -180 and 180 (degrees)");
    // A map with a CRS is already on the earth; two placements could disagree.
    if (!spec.crs.empty()) g->fail("is for maps without a CRS, but the map has \"crs\"");
    spec.geographic_origin = MapSpec::GeographicOrigin{lat, lon};
  }
  if (auto cls = root.optional("classification")) {
    cls->only_keys({"height_rule", "wall_height", "flat_height", "grow", "border"});
    if (auto v = cls->optional("height_rule")) spec.height_classification = v->boolean();
    if (auto v = cls->optional("wall_height")) spec.wall_height = v->positive();
    if (auto v = cls->optional("flat_height")) spec.flat_height = v->positive();
    if (auto v = cls->optional("grow")) spec.grow_m = v->non_negative();
    if (auto v = cls->optional("border")) spec.border_m = v->non_negative();
  }
  if (auto mask = root.optional("mask")) {
    mask->only_keys({"file", "wall_threshold", "vegetation", "shrub_height"});
    spec.mask_path = resolve(dir, (*mask)["file"].string()).string();
    if (auto v = mask->optional("wall_threshold")) spec.mask_wall_threshold = static_cast<int>(v->integer_in(0, 255));
    if (auto v = mask->optional("vegetation")) spec.mask_vegetation = v->boolean();
    if (auto v = mask->optional("shrub_height")) spec.shrub_height = v->non_negative();
  }
  if (!spec.height_classification && spec.mask_path.empty())
    root["classification"]["height_rule"].fail("is false but the map has no mask: nothing would be a wall");
  if (auto start = root.optional("start")) {
    start->only_keys({"col", "row"});
    spec.start = Cell{static_cast<int>((*start)["col"].integer_in(-1000000000, 1000000000)),
                      static_cast<int>((*start)["row"].integer_in(-1000000000, 1000000000))};
  }
  if (auto m = root.optional("mission")) spec.mission_path = resolve(dir, m->string()).string();
  return spec;
}

void add_mission_options(CLI::App& app, MissionOptions& options, const std::vector<std::string>& keys,
                         bool reads_map) {
  app.add_option("--mission", options.mission_file,
                 reads_map ? "Mission parameters file (gs-mission/2); default: the map's \"mission\", if any"
                           : "Mission parameters file (gs-mission/2); default: none (built-in values)")
      ->check(CLI::ExistingFile);
  const Mission built_in;
  for (const auto& p : mission_parameters()) {
    bool wanted = false;
    for (const auto& k : keys) wanted = wanted || k == p.key;
    if (!wanted) continue;
    std::string key = p.key;
    auto* opt = app.add_option_function<double>(
        "--" + flag_name(p.key), [&options, key](const double& v) { options.flags[key] = v; },
        std::string(p.description) + " [" + p.unit + "]; default: --mission, else " +
            (reads_map ? "the map's mission file, else " : "") + shortest(built_in.*(p.member)) + " " + p.unit);
    const bool may_be_zero = key == "line_step" || key == "cover_margin" || key == "cover_band";
    opt->check(may_be_zero ? non_negative_number() : positive_number());
  }
}

Mission resolve_mission(const MissionOptions& options, const MapSpec* map) {
  Mission m;
  if (map && !map->mission_path.empty()) m = read_mission_file(map->mission_path, m);
  if (!options.mission_file.empty()) m = read_mission_file(options.mission_file, m);
  for (const auto& [key, value] : options.flags)
    for (const auto& p : mission_parameters())
      if (key == p.key) m.*(p.member) = value;
  return m;
}

std::vector<std::filesystem::path> mission_sources(const MissionOptions& options, const MapSpec* map) {
  std::vector<std::filesystem::path> files;
  if (map && !map->mission_path.empty()) files.emplace_back(map->mission_path);
  // --mission naming the map's own mission file (as Makefile.pipeline does) is one input, not two.
  auto same_file = [](const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec) && !ec;
  };
  if (!options.mission_file.empty() && !(!files.empty() && same_file(files.front(), options.mission_file)))
    files.emplace_back(options.mission_file);
  return files;
}

const std::vector<std::string>& stage_parameter_keys(const std::string& stage) {
  static const std::map<std::string, std::vector<std::string>> table = {
      {"polygonize", {"alpha"}},
      {"simplify", {"epsilon", "min_hole_area"}},
      {"sweep", {"sensor_range", "line_step"}},
      {"cover", {"flight_height", "sensor_range", "target_height", "epsilon", "cover_margin", "cover_band"}},
      // gs-assign certifies each transition, so it sees as gs-verify does.
      {"assign", {"flight_height", "sensor_range", "target_height", "max_speed", "max_acceleration", "clearance"}},
      {"certify", {"flight_height", "sensor_range", "target_height"}},
      {"fly", {"max_speed", "max_acceleration", "clearance"}},
      {"verify", {"flight_height", "sensor_range", "target_height"}},
      {"render", {"flight_height", "sensor_range", "target_height"}},
      // gs-export: the motion model (climb points, leg times) and the cleared region's sight.
      {"export", {"flight_height", "sensor_range", "target_height", "max_speed", "max_acceleration", "clearance"}},
  };
  auto it = table.find(stage);
  if (it == table.end()) throw UsageError("unknown stage \"" + stage + "\"");
  return it->second;
}

Json mission_to_json(const Mission& m, const std::vector<std::string>& keys) {
  Json j = Json::object();
  for (const auto& p : mission_parameters())
    for (const auto& k : keys)
      if (k == p.key) j[p.key] = m.*(p.member);
  return j;
}

double cells_from_area(double area_m2, double resolution) {
  const double cells = area_m2 / (resolution * resolution);
  // The inputs are decimal: 0.4 m² at 0.2 m is meant as 10 cells², not as the 9.999999999999998
  // that binary division gives, which would flip the alpha shape's ties.
  const double whole = std::round(cells);
  return std::abs(cells - whole) <= 1e-9 * std::max(1.0, whole) ? whole : cells;
}

int cells_at_least(double length_m, double resolution) {
  const double cells = length_m / resolution;
  const double whole = std::round(cells);
  if (std::abs(cells - whole) <= 1e-9 * std::max(1.0, whole)) return static_cast<int>(whole);
  return static_cast<int>(std::ceil(cells));
}

double alpha_in_cells(const Mission& m, double resolution) { return cells_from_area(m.alpha, resolution); }

void check_mission_for_map(const Mission& m, double resolution, const std::vector<std::string>& keys) {
  auto reads = [&](const char* key) { return std::find(keys.begin(), keys.end(), key) != keys.end(); };
  const std::string at = " at " + shortest(resolution) + " m per cell";
  // Cell counts in the messages to three decimals ("266.667 cells", not 266.66666666666669), and
  // lengths computed from the resolution to six digits (0.02 m², not 0.020000000000000004).
  auto cells_text = [](double v) { return shortest(std::round(v * 1000) / 1000); };
  auto derived = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return shortest(std::strtod(buf, nullptr));
  };
  if (reads("alpha") && !(alpha_in_cells(m, resolution) > 0.5))
    throw Error("alpha", shortest(m.alpha) + " m² is " + cells_text(alpha_in_cells(m, resolution)) + " cells²" + at +
                             "; the alpha shape needs more than 0.5 cells² (" +
                             derived(0.5 * resolution * resolution) + " m²)");
  if (reads("sensor_range")) {
    const double cells = m.sensor_range / resolution;
    if (cells > kMaxSensorRangeCells)
      throw Error("sensor_range", shortest(m.sensor_range) + " m is " + cells_text(cells) + " cells" + at +
                                      "; the sensor model reaches at most " + shortest(kMaxSensorRangeCells) +
                                      " cells (" + derived(kMaxSensorRangeCells * resolution) + " m)");
    if (cells < 1)
      throw Error("sensor_range", shortest(m.sensor_range) + " m is less than one cell" + at +
                                      "; a pose would see only its own cell");
  }
  if (reads("cover_margin") && reads("sensor_range") && !(m.cover_margin < m.sensor_range))
    throw Error("cover_margin", shortest(m.cover_margin) + " m leaves nothing of sensor_range " +
                                    shortest(m.sensor_range) + " m: it must be smaller");
  if (reads("target_height") && reads("flight_height") && !(m.target_height < m.flight_height))
    throw Error("target_height", shortest(m.target_height) + " m is not below flight_height " +
                                     shortest(m.flight_height) + " m");
}

}  // namespace gs
