// PNG (8 or 16 bits, grey or colour) through OpenCV, as an elevation raster and as a class mask.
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

GS_FUZZ_READER("elevation.png", read_both(path))
