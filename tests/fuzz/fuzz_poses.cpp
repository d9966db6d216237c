// gs-poses/1 as gs-assign and gs-render read it.
#include "core/formats_io.h"
#include "core/error.h"
#include "input_file.h"

GS_FUZZ_READER("poses.json", gs::read_poses_file(path))
