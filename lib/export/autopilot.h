#pragma once
// Autopilot missions from a UAV's mission items: QGroundControl's .plan (JSON, plan file version 1,
// mission version 2) and the plain-text MAVLink waypoint list "QGC WPL 110" that QGroundControl,
// Mission Planner and MAVProxy read.
//
// Altitudes are relative to the home point (MAV_FRAME_GLOBAL_RELATIVE_ALT, frame 3): the map's
// height at the ground under the UAV's start. A map's heights have an unknown datum (the bundled
// maps' are arbitrary, a DSM's may be ellipsoidal or above sea level), but differences of heights
// are exact, so a waypoint at world z flies at z − home ground above the take-off point, which is
// where the plan put it relative to the terrain. plannedHomePosition carries the home ground as
// its altitude so that a reader can go back to world z.
#include <string>
#include <vector>

#include "core/json_io.h"
#include "export/georeference.h"
#include "export/schedule.h"

namespace gs::exporter {

enum class Firmware { px4, ardupilot };

struct AutopilotOptions {
  Firmware firmware = Firmware::px4;
  double speed = 1;              // m/s: DO_CHANGE_SPEED after take-off, and QGC's planning speeds
  double acceptance_radius = 0;  // metres, each waypoint's param2
};

// MAVLink command numbers (common.xml) used here.
inline constexpr int kMavCmdNavWaypoint = 16;
inline constexpr int kMavCmdNavLand = 21;
inline constexpr int kMavCmdNavTakeoff = 22;
inline constexpr int kMavCmdDoChangeSpeed = 178;
inline constexpr int kMavFrameGlobal = 0;
inline constexpr int kMavFrameMission = 2;
inline constexpr int kMavFrameGlobalRelativeAlt = 3;

Json qgc_plan(const UavMission& mission, const Georeference& geo, const AutopilotOptions& options);
std::string wpl_110(const UavMission& mission, const Georeference& geo, const AutopilotOptions& options);

// <dir>/<prefix>-uavNN.plan and .waypoints for every UAV, each atomically; NN is the UAV's index
// as everywhere else (plan.json, the layers), from 0, zero-padded to two digits or more so that
// the files sort in order. Returns the paths.
std::vector<std::string> write_missions(const std::string& dir, const std::string& prefix,
                                        const std::vector<UavMission>& missions, const Georeference& geo,
                                        const AutopilotOptions& options);

}  // namespace gs::exporter
