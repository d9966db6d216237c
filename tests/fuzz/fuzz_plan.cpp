// gs-plan/1 as gs-fly, gs-verify and gs-render read it.
#include "core/formats_io.h"
#include "core/error.h"
#include "input_file.h"

GS_FUZZ_READER("plan.json", gs::read_plan_file(path))
