// gs-mission/2 as every tool reads it (--mission, or the map's own).
#include "core/map_io.h"
#include "core/error.h"
#include "input_file.h"

GS_FUZZ_READER("mission.json", gs::read_mission_file(path))
