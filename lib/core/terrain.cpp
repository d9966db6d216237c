#include "core/terrain.h"

#include <cmath>

#include "core/error.h"
#include "core/map_io.h"
#include "core/number.h"
#include "core/raster_io.h"

namespace gs {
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
  Terrain25D& t = m.terrain;
  t.geo = geo;
  t.shrub_height = m.spec.shrub_height;
  t.height = Grid<float>(raw.cols, raw.rows);
  for (size_t i = 0; i < raw.size(); ++i) {
    double h = double(raw.data[i]) * m.spec.height_scale + m.spec.height_offset;
    if (!std::isfinite(h)) {
      int c = static_cast<int>(i % raw.cols), r = static_cast<int>(i / raw.cols);
      throw Error(m.spec.elevation_path, "height at cell (" + std::to_string(c) + ", " + std::to_string(r) +
                                             ") is not a finite number");
    }
    t.height.data[i] = static_cast<float>(h);
  }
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

}  // namespace gs
