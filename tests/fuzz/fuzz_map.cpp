// gs-map/2 as every tool that takes --map reads it (the rasters it names are not opened: the
// raster harnesses cover those).
#include "core/error.h"
#include "core/map_io.h"
#include "input_file.h"

GS_FUZZ_READER("map.json", gs::read_map_spec(path))
