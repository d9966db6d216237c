#pragma once
// A raster file read both ways the tools read rasters: as elevation (then its errors are only
// noted) and as a class mask. Shared by the raster fuzz harnesses and their regression test.
// Header only, core only: the fuzz harnesses do not link the test library.
#include <string>

#include "core/error.h"
#include "core/raster_io.h"

namespace gs::testing {

inline void read_as_elevation_and_mask(const std::string& path) {
  try {
    RasterInfo info;
    read_height_raster(path, &info);
  } catch (const Error&) {
  }
  read_rgb_raster(path);
}

}  // namespace gs::testing
