// gs-sweep/1 as gs-cover and gs-render read it.
#include "core/formats_io.h"
#include "core/error.h"
#include "input_file.h"

GS_FUZZ_READER("sweep.json", gs::read_sweep_file(path))
