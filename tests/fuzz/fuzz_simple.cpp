// gs-simple/1 as gs-sweep and gs-render read it.
#include "core/formats_io.h"
#include "core/error.h"
#include "input_file.h"

GS_FUZZ_READER("simple.json", gs::read_simple_file(path))
