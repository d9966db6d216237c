#include "core/terrain.h"

#include <cmath>
#include <deque>

#include "core/error.h"
#include "core/map_io.h"
#include "core/raster_io.h"

namespace gs {
namespace {

Terrain classify_by_height(const Grid<float>& h, int c, int r, const MapSpec& spec) {
  const float centre = h.at(c, r);
  double max_delta = 0, sum3 = 0;
  int count3 = 0;
  for (int dr = -2; dr <= 2; ++dr)
    for (int dc = -2; dc <= 2; ++dc) {
      if (!h.inside(c + dc, r + dr) || (dc == 0 && dr == 0)) continue;
      double d = std::fabs(double(h.at(c + dc, r + dr)) - centre);
      max_delta = std::max(max_delta, d);
      if (std::abs(dc) <= 1 && std::abs(dr) <= 1) {
        sum3 += d;
        ++count3;
      }
    }
  double avg_delta = count3 ? sum3 / count3 : 0;
  if (max_delta > spec.wall_height) return Terrain::wall;
  if (avg_delta > spec.flat_height || max_delta > 1.5 * spec.flat_height) return Terrain::obstacle;
  return Terrain::free;
}

bool is_vegetation_colour(const cv::Vec3b& rgb) { return rgb[0] < 120 && rgb[1] > 200 && rgb[2] < 120; }

}  // namespace

Grid<Terrain> classify(const Grid<float>& height, const cv::Mat* mask_rgb, const MapSpec& spec) {
  Grid<Terrain> out(height.cols, height.rows, Terrain::free);
  for (int r = 0; r < height.rows; ++r)
    for (int c = 0; c < height.cols; ++c) {
      Terrain t = spec.height_classification ? classify_by_height(height, c, r, spec) : Terrain::free;
      if (mask_rgb) {
        const cv::Vec3b rgb = mask_rgb->at<cv::Vec3b>(r, c);
        const int th = spec.mask_wall_threshold;
        if (spec.mask_vegetation && is_vegetation_colour(rgb)) {
          if (traversable(t)) t = Terrain::vegetation;
        } else if (!(rgb[0] > th && rgb[1] > th && rgb[2] > th)) {
          t = Terrain::wall;
        }
      }
      out.at(c, r) = t;
    }
  // Grow what targets cannot cross, so that thin gaps between obstacles do not count as passages.
  if (spec.grow_obstacles > 0) {
    const Grid<Terrain> before = out;
    const int g = spec.grow_obstacles;
    for (int r = 0; r < out.rows; ++r)
      for (int c = 0; c < out.cols; ++c) {
        if (!traversable(before.at(c, r))) continue;
        bool near = false;
        for (int dr = -g; dr <= g && !near; ++dr)
          for (int dc = -g; dc <= g && !near; ++dc)
            near = before.inside(c + dc, r + dr) && !traversable(before.at(c + dc, r + dr));
        if (near) out.at(c, r) = Terrain::obstacle;
      }
  }
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c)
      if (c < spec.border || r < spec.border || c >= out.cols - spec.border || r >= out.rows - spec.border)
        out.at(c, r) = Terrain::wall;
  return out;
}

namespace {

// Labels the 8-connected component of traversable cells containing `seed`; returns its size.
size_t flood(const Grid<Terrain>& terrain, Cell seed, Grid<int>& label, int id) {
  std::deque<Cell> queue{seed};
  label[seed] = id;
  size_t size = 0;
  while (!queue.empty()) {
    Cell cell = queue.front();
    queue.pop_front();
    ++size;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        Cell n{cell.col + dc, cell.row + dr};
        if (!terrain.inside(n) || label[n] != 0 || !traversable(terrain[n])) continue;
        label[n] = id;
        queue.push_back(n);
      }
  }
  return size;
}

const char* terrain_name(Terrain t) {
  switch (t) {
    case Terrain::wall: return "a wall";
    case Terrain::obstacle: return "an obstacle";
    default: return "free space";
  }
}

}  // namespace

Grid<uint8_t> reachable_free_space(const Grid<Terrain>& terrain, std::optional<Cell> start) {
  Grid<int> label(terrain.cols, terrain.rows, 0);
  int keep = 0;
  if (start) {
    const Cell s = *start;
    const std::string name = "start cell (" + std::to_string(s.col) + ", " + std::to_string(s.row) + ")";
    if (!terrain.inside(s))
      throw Error(name + " is off the map (" + std::to_string(terrain.cols) + " x " +
                  std::to_string(terrain.rows) + " cells)");
    if (!traversable(terrain[s])) throw Error(name + " is in " + terrain_name(terrain[s]));
    flood(terrain, s, label, 1);
    keep = 1;
  } else {
    size_t best = 0;
    int next = 0;
    for (int r = 0; r < terrain.rows; ++r)
      for (int c = 0; c < terrain.cols; ++c)
        if (label.at(c, r) == 0 && traversable(terrain.at(c, r))) {
          size_t size = flood(terrain, {c, r}, label, ++next);
          if (size > best) {
            best = size;
            keep = next;
          }
        }
    if (keep == 0) throw Error("no free space: every cell is a wall or an obstacle");
  }
  Grid<uint8_t> out(terrain.cols, terrain.rows, 0);
  for (size_t i = 0; i < out.size(); ++i) out.data[i] = label.data[i] == keep ? 1 : 0;
  return out;
}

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

std::vector<InputRef> collect_inputs(const std::vector<std::string>& files, const LoadedMap* map,
                                     const MissionOptions& mission) {
  std::vector<InputRef> inputs;
  for (const auto& f : files) inputs.push_back(input_ref(f));
  if (map) inputs.insert(inputs.end(), map->inputs.begin(), map->inputs.end());
  for (const auto& f : mission_sources(mission, map ? &map->spec : nullptr)) inputs.push_back(input_ref(f));
  return inputs;
}

}  // namespace gs
