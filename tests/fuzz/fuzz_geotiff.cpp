// GeoTIFF through GDAL, as an elevation raster and as a class mask. The seeds are GeoTIFFs; what
// the fuzzer makes of them may look like any format GDAL knows, as a user's file may.
#include "core/error.h"
#include "core/raster_io.h"
#include "input_file.h"

namespace {
void read_both(const std::string& path) {
  try {
    gs::RasterInfo info;
    gs::read_height_raster(path, &info);
  } catch (const gs::Error&) {
  }
  gs::read_rgb_raster(path);
}
}  // namespace

GS_FUZZ_READER("elevation.tif", read_both(path))
