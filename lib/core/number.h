#pragma once
// Numbers in messages and log lines: the shortest text that reads back to the same double, as the
// JSON outputs write them, independent of the locale ("5000", "305.29", "1e-07", not "5000.000000").
#include <string>

namespace gs {

std::string shortest(double v);

// A computed coordinate in a message (a cell centre: origin + (col + 0.5) * size), in metres to
// the micrometre, so that the float noise of the sum does not print ("2.3", not
// "2.3000000000000003"). Data files keep full precision.
std::string metres(double v);

}  // namespace gs
