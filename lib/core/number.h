#pragma once
// Numbers in messages and log lines: the shortest text that reads back to the same double, as the
// JSON outputs write them, independent of the locale ("5000", "305.29", "1e-07", not "5000.000000").
#include <string>

namespace gs {

std::string shortest(double v);

}  // namespace gs
