#pragma once
// The flight log CSV written by gs-fly and read by gs-verify and gs-render:
//   # gs-flight-log/1 inputs: [{"name": "plan.json", "sha256": "…"}, {"name": "map.json", …}, …]
//   t,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting
// The first line, the log's provenance (the plan and the map it was flown from), is optional when
// reading: a log from a real flight has none.
// one row per UAV per sample; seconds, metres, metres per second, radians; waiting is 0 or 1.
// Numbers are written in the shortest form that reads back to the same double, locale-free.
#include <iosfwd>
#include <string>
#include <vector>

#include "core/document.h"
#include "core/formats.h"
#include "core/progress.h"

namespace gs {

inline constexpr const char* kFlightLogHeader = "t,uav,step,x,y,z,vx,vy,vz,roll,pitch,yaw,waiting";

inline constexpr const char* kFlightLogProvenance = "# gs-flight-log/1 inputs: ";

// With `inputs`, the provenance line first.
std::string flight_log_csv(const std::vector<FlightSample>& samples, const std::vector<InputRef>& inputs = {});
// Throws gs::Error("<name>: line N: ...") on a bad header or row. `inputs` receives what the
// provenance line records (nothing without one). `progress` is told the bytes read of `size` (a
// long flight's log is large: reading it can take longer than replaying it).
std::vector<FlightSample> parse_flight_log(std::istream& in, const std::string& name,
                                           std::vector<InputRef>* inputs = nullptr,
                                           const ProgressSink& progress = {}, size_t size = 0);
std::vector<FlightSample> read_flight_log(const std::string& path, std::vector<InputRef>* inputs = nullptr,
                                          const ProgressSink& progress = {});

// The samples a log needs to give back every UAV's position within `tolerance` metres at every
// sample time, by the linear interpolation gs-verify and gs-render apply between a UAV's samples:
// a UAV's first and last sample, those where its step or waiting flag changes and the one before,
// and otherwise a sample wherever leaving it out would put a dropped sample's position more than
// `tolerance` off the line between the kept ones (at most `max_gap` samples apart). A UAV holding
// still, most of a mission, then costs two rows, not one per sample. `samples` must be sorted
// by time; the result keeps their order. tolerance 0 keeps everything.
std::vector<FlightSample> thin_flight_log(const std::vector<FlightSample>& samples, double tolerance,
                                          size_t max_gap = 64);

// Samples grouped by UAV, each in time order: trajectories[uav][k].
std::vector<std::vector<FlightSample>> trajectories(const std::vector<FlightSample>& samples);

}  // namespace gs
