#pragma once
// A map as every stage sees it: heights in metres, each cell classified (DESIGN §3) and marked
// reachable or not. Classification lives here, not in gs-polygonize, because gs-cover, gs-fly,
// gs-verify and gs-render need the very same classes.
#include <filesystem>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "core/document.h"
#include "core/map_io.h"
#include "core/mission.h"
#include "core/raster.h"

namespace gs {

// DESIGN §3 classification.
// - Height rule (spec.height_classification): maxΔ = largest |Δh| to a cell of the 5×5 window,
//   avgΔ = mean |Δh| to the other cells of the 3×3 window (cells off the raster are ignored);
//   maxΔ > wall_height → wall; else avgΔ > flat_height or maxΔ > 1.5·flat_height → obstacle.
// - Mask (CV_8UC3 / CV_8UC4, same size as `height`; channel order RGB or BGR: both rules are
//   symmetric in R and B): green (R < 120, G > 200, B < 120) → vegetation when
//   spec.mask_vegetation; otherwise wall unless R, G and B are all > spec.mask_wall_threshold;
//   other cells keep their height class.
// - Non-finite heights (no data) are walls, whatever the rule and the mask say; the height rule
//   leaves them out of a neighbour's windows as it does cells off the raster.
// - Non-traversable cells are then grown by spec.grow_obstacles cells (8-neighbourhood, a grown
//   cell takes the strongest class around it), and finally spec.border cells around the image
//   become wall.
Grid<Terrain> classify(const Grid<float>& height, const cv::Mat* mask_rgb, const MapSpec& spec);

// E: traversable cells 8-connected to `start`, or the largest such component without a start.
// Returns 1 for cells of E, 0 elsewhere.
Grid<uint8_t> reachable_free_space(const Grid<Terrain>& terrain, std::optional<Cell> start);

struct LoadedMap {
  MapSpec spec;
  Terrain25D terrain;
  std::vector<InputRef> inputs;  // map.json, elevation, mask
  // Cells without data (NaN, or the GeoTIFF band's NoData value): walls, given the map's highest
  // height in terrain.height so that sight and transfers treat them conservatively.
  size_t no_data_cells = 0;
  Grid<uint8_t> no_data;  // 1 for those cells; empty when there are none
};

// Reads map.json, its rasters, classifies and finds E. Throws gs::Error on any bad input.
// No-data cells become walls (see LoadedMap::no_data_cells); other non-finite heights are refused.
LoadedMap load_map(const std::filesystem::path& map_json, size_t max_cells = 0 /* 0: default */);

struct StageOutputPaths;

// Refuses (check_made_from_map) a gs-<kind> document at `path` that was made from another map.
void check_document_map(const std::string& path, const std::string& kind, const LoadedMap& map);
// The same for those of gs-render's and gs-export's inputs that were made from a map (poses, plan).
void check_stage_outputs_map(const StageOutputPaths& paths, const LoadedMap& map);

// The mission a tool runs with (resolve_mission: defaults, the map's mission, --mission, flags),
// checked against the map's resolution for the parameters in `keys` (check_mission_for_map), so
// that a value that cannot work is refused before the tool starts its work.
Mission resolve_mission(const MissionOptions& options, const LoadedMap& map, const std::vector<std::string>& keys);

// Throws gs::Error("<what> (x, y) lies outside the elevation raster, which spans x a to b, y c
// to d") unless world point (x, y) is finite and inside the raster of `terrain`.
void require_on_raster(const Terrain25D& terrain, double x, double y, const std::string& what);

// What an output lists as its "inputs": the given files, then the map's files, then the mission
// files the parameters came from.
std::vector<InputRef> collect_inputs(const std::vector<std::string>& files, const LoadedMap* map,
                                     const MissionOptions& mission);

}  // namespace gs
