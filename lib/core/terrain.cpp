#include "core/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/formats_io.h"
#include "core/map_io.h"
#include "core/number.h"
#include "core/raster_io.h"

namespace gs {
namespace {

// After classification no-data cells are walls; the stages after it (sight, transfer heights)
// need a number there. The highest height on the map is the safe one: it hides what any known
// ground could hide, and a transfer over it climbs above every known obstacle.
void fill_no_data(Grid<float>& height) {
  float top = -std::numeric_limits<float>::infinity();
  for (float h : height.data)
    if (std::isfinite(h)) top = std::max(top, h);
  for (float& h : height.data)
    if (!std::isfinite(h)) h = top;
}

}  // namespace

LoadedMap load_map(const std::filesystem::path& map_json, size_t max_cells) {
  if (max_cells == 0) max_cells = kDefaultMaxCells;
  LoadedMap m;
  m.spec = read_map_spec(map_json);
  m.inputs.push_back(input_ref(map_json));
  RasterInfo info;
  Grid<float> raw = read_height_raster(m.spec.elevation_path, &info, max_cells);
  m.inputs.push_back(input_ref(m.spec.elevation_path));
  GeoTransform geo = info.geo;
  if (m.spec.resolution) geo.resolution = *m.spec.resolution;
  else if (!info.has_geotransform)
    throw Error(map_json.string(), "/resolution: required, since " +
                                       std::filesystem::path(m.spec.elevation_path).filename().string() +
                                       " carries no georeferencing");
  if (m.spec.origin) {
    geo.origin_x = m.spec.origin->first;
    geo.origin_y = m.spec.origin->second;
  }
  if (!m.spec.crs.empty()) geo.crs = m.spec.crs;
  m.spec.grow_obstacles = cells_at_least(m.spec.grow_m, geo.resolution);
  m.spec.border = cells_at_least(m.spec.border_m, geo.resolution);
  Terrain25D& t = m.terrain;
  t.geo = geo;
  t.shrub_height = m.spec.shrub_height;
  t.height = Grid<float>(raw.cols, raw.rows);
  for (size_t i = 0; i < raw.size(); ++i) {
    // NaN is how the reader marks no data (a NaN cell or the band's NoData value).
    if (std::isnan(raw.data[i])) {
      t.height.data[i] = raw.data[i];
      if (m.no_data.size() == 0) m.no_data = Grid<uint8_t>(raw.cols, raw.rows, 0);
      m.no_data.data[i] = 1;
      ++m.no_data_cells;
      continue;
    }
    double h = double(raw.data[i]) * m.spec.height_scale + m.spec.height_offset;
    if (!std::isfinite(h)) {
      int c = static_cast<int>(i % raw.cols), r = static_cast<int>(i / raw.cols);
      throw Error(m.spec.elevation_path, "height at cell (" + std::to_string(c) + ", " + std::to_string(r) +
                                             ") is not a finite number");
    }
    t.height.data[i] = static_cast<float>(h);
  }
  if (m.no_data_cells == raw.size())
    throw Error(m.spec.elevation_path, "no cell has data (every height is NaN or the band's NoData value)");
  cv::Mat mask;
  if (!m.spec.mask_path.empty()) {
    mask = read_rgb_raster(m.spec.mask_path, max_cells);
    m.inputs.push_back(input_ref(m.spec.mask_path));
    if (mask.cols != raw.cols || mask.rows != raw.rows)
      throw Error(m.spec.mask_path, "mask is " + std::to_string(mask.cols) + " x " + std::to_string(mask.rows) +
                                        " cells, elevation is " + std::to_string(raw.cols) + " x " +
                                        std::to_string(raw.rows));
  }
  t.terrain = classify(t.height, mask.empty() ? nullptr : &mask, m.spec);
  fill_no_data(t.height);
  t.reachable = reachable_free_space(t.terrain, m.spec.start);
  return m;
}

void require_on_raster(const Terrain25D& terrain, const double x, const double y, const std::string& what) {
  const GeoTransform& g = terrain.geo;
  const double x0 = g.origin_x, x1 = g.origin_x + terrain.height.cols * g.resolution;
  const double y1 = g.origin_y, y0 = g.origin_y - terrain.height.rows * g.resolution;
  if (std::isfinite(x) && std::isfinite(y) && x >= x0 && x < x1 && y > y0 && y <= y1) return;
  throw Error(what + " (" + shortest(x) + ", " + shortest(y) + ") lies outside the elevation raster, which spans x " +
              shortest(x0) + " to " + shortest(x1) + ", y " + shortest(y0) + " to " + shortest(y1));
}

std::vector<InputRef> collect_inputs(const std::vector<std::string>& files, const LoadedMap* map,
                                     const MissionOptions& mission) {
  std::vector<InputRef> inputs;
  for (const auto& f : files) inputs.push_back(input_ref(f));
  if (map) inputs.insert(inputs.end(), map->inputs.begin(), map->inputs.end());
  for (const auto& f : mission_sources(mission, map ? &map->spec : nullptr)) inputs.push_back(input_ref(f));
  return inputs;
}

void check_document_map(const std::string& path, const std::string& kind, const LoadedMap& map) {
  const Json doc = read_document(path, kind);
  check_made_from_map(path, recorded_inputs(JsonView(doc, path)), map.inputs);
}

void check_stage_outputs_map(const StageOutputPaths& paths, const LoadedMap& map) {
  if (!paths.poses.empty()) check_document_map(paths.poses, "poses", map);
  if (!paths.plan.empty()) check_document_map(paths.plan, "plan", map);
}

Mission resolve_mission(const MissionOptions& options, const LoadedMap& map, const std::vector<std::string>& keys) {
  Mission m = resolve_mission(options, &map.spec);
  check_mission_for_map(m, map.terrain.geo.resolution, keys);
  return m;
}

}  // namespace gs
