// gs-polygon/1 as gs-simplify and gs-render read it.
#include "core/formats_io.h"
#include "core/error.h"
#include "input_file.h"

GS_FUZZ_READER("polygon.json", gs::read_polygon_file(path))
