#pragma once
// The flight log CSV written by gs-fly and read by gs-verify and gs-render:
//   t,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting
// one row per UAV per sample; seconds, metres, metres per second, radians; waiting is 0 or 1.
// Numbers are written in the shortest form that reads back to the same double, locale-free.
#include <iosfwd>
#include <string>
#include <vector>

#include "core/formats.h"
#include "core/progress.h"

namespace gs {

inline constexpr const char* kFlightLogHeader = "t,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting";

std::string flight_log_csv(const std::vector<FlightSample>& samples);
// Throws gs::Error("<name>: line N: ...") on a bad header or row. `progress` is told the bytes read
// of `size` (a long flight's log is large: Freiburg's, 750 MB, takes longer to read than to replay).
std::vector<FlightSample> parse_flight_log(std::istream& in, const std::string& name,
                                           const ProgressSink& progress = {}, size_t size = 0);
std::vector<FlightSample> read_flight_log(const std::string& path, const ProgressSink& progress = {});

// Samples grouped by UAV, each in time order: trajectories[uav][k].
std::vector<std::vector<FlightSample>> trajectories(const std::vector<FlightSample>& samples);

}  // namespace gs
