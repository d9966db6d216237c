// The flight log CSV as gs-verify and gs-render read it, grouped per UAV as they use it.
#include "core/flight_log.h"
#include "core/error.h"
#include "input_file.h"

GS_FUZZ_READER("flight.csv", gs::trajectories(gs::read_flight_log(path)))
