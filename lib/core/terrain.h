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

// Height rule and mask override of DESIGN §3, obstacles grown, border as wall.
// `mask_rgb` is CV_8UC3 in R, G, B order, or null.
Grid<Terrain> classify(const Grid<float>& height, const cv::Mat* mask_rgb, const MapSpec& spec);

// E: traversable cells 8-connected to `start` (the largest component when absent).
Grid<uint8_t> reachable_free_space(const Grid<Terrain>& terrain, std::optional<Cell> start);

struct LoadedMap {
  MapSpec spec;
  Terrain25D terrain;
  std::vector<InputRef> inputs;  // map.json, elevation, mask
};

// Reads map.json, its rasters, classifies and finds E. Throws gs::Error on any bad input.
LoadedMap load_map(const std::filesystem::path& map_json, size_t max_cells = 0 /* 0: default */);

// What an output lists as its "inputs": the given files, then the map's files, then the mission
// files the parameters came from.
std::vector<InputRef> collect_inputs(const std::vector<std::string>& files, const LoadedMap* map,
                                     const MissionOptions& mission);

}  // namespace gs
