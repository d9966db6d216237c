// PNG (8 or 16 bits, grey or colour) through OpenCV, as an elevation raster and as a class mask.
#include "input_file.h"
#include "testing/read_rasters.h"

GS_FUZZ_READER("elevation.png", gs::testing::read_as_elevation_and_mask(path))
