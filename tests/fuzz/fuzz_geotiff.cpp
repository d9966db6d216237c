// GeoTIFF through GDAL, as an elevation raster and as a class mask. The seeds are GeoTIFFs; what
// the fuzzer makes of them may look like any format GDAL knows, as a user's file may.
#include "input_file.h"
#include "testing/read_rasters.h"

GS_FUZZ_READER("elevation.tif", gs::testing::read_as_elevation_and_mask(path))
