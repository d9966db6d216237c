#pragma once
// The shared Freiburg map read with GDAL directly (tests and benchmarks of gs-polygonize and
// gs-simplify), and the parameters its authors used (see ../shared/maps/freiburg/README.md).
#include <filesystem>
#include <optional>

#include <opencv2/core.hpp>

#include "core/mission.h"
#include "core/raster.h"

namespace gs::testing {

struct FreiburgMap {
  Grid<float> height;  // metres: grey level × 0.05
  cv::Mat mask;        // CV_8UC4, RGBA
  GeoTransform geo;    // 0.15 m cells, origin from the GeoTIFF
};

// Reads elevation.tif and mask.tif from `dir`; throws gs::Error when a file cannot be read.
FreiburgMap read_freiburg(const std::filesystem::path& dir);

// MapSpec with the authors' parameters: walls from the mask only, grow 1, border 2,
// start (10, 10).
MapSpec freiburg_spec();
// Mission with alpha 10 cells², epsilon 10 cells, minimum hole 40 cells².
Mission freiburg_mission();

}  // namespace gs::testing
