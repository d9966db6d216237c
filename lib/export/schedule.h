#pragma once
// The plan's execution protocol as a time-triggered schedule, and each UAV's flight as the list of
// mission items an autopilot flies (take-off, waypoints with hold times, landing).
//
// The protocol (docs/certificate.md): step t starts once every UAV has arrived at its step t−1
// waypoint; its transfers run in waves by departure phase, wave p leaving once every UAV of a
// lower phase has arrived. With the plan's planned arrivals a(i, t) (gs-assign's motion model) the
// earliest departure of UAV i into step t is therefore
//     S(0) = 0,  S(t) = max(S(t−1), max_j a(j, t−1)),
//     d(i, t) = max(S(t), max { a(j, t) : phase(j, t) < phase(i, t) }),
// exactly the departures gs-assign planned with (a UAV that holds arrives at its departure).
// A UAV that leaves at d(i, t) and is never later than a(i, t) keeps the protocol; docs/export.md
// lists what else the operator must ensure.
#include <string>
#include <vector>

#include "core/formats.h"
#include "core/mission.h"
#include "core/raster.h"

namespace gs::exporter {

struct ScheduledStep {
  Point3 waypoint;
  double depart = 0;   // earliest departure from the previous waypoint (or the start), seconds
  double arrive = 0;   // planned arrival, seconds
  int wave = 0;        // departure phase
  bool moves = false;  // the transfer has a length (else the UAV holds through the step)
  // UAVs of earlier waves of this step that move: their arrival is what the departure waits for,
  // beside the end of the step before (every UAV's arrival there).
  std::vector<int> waits_for;
};

struct UavSchedule {
  Point3 start;  // where it hovers at mission time 0 (its launch position or step-0 waypoint)
  std::vector<ScheduledStep> steps;
};

struct Schedule {
  std::vector<double> step_start;  // S(t)
  std::vector<UavSchedule> uavs;
  double mission_time = 0;  // every UAV's last arrival
};

// Throws gs::Error("<name>: …") when the plan's per-UAV lists do not all have one entry per step or
// an arrival is not finite.
Schedule schedule_of(const Plan& plan, const std::string& name = "plan.json");
// The schedule an autopilot flies: an autopilot's mission stops at its waypoints, so a smooth plan
// (core/trajectory.h) is timed stop-and-go first, as gs-assign --trajectory stop-and-go would
// (its mission time is the plan's trajectory.stop_and_go_time); a stop-and-go plan as it is.
Schedule flown_schedule_of(const Plan& plan, const Terrain25D& terrain, const Mission& mission,
                           const std::string& name = "plan.json");

enum class ItemKind { takeoff, waypoint, land };

// One mission item in world coordinates.
struct FlightItem {
  ItemKind kind = ItemKind::waypoint;
  Point3 position;  // world metres; a landing's z is the home ground
  double hold = 0;  // seconds to hover after arriving (waypoints)
  int step = -1;    // the plan step whose waypoint this is; -1 for the start, a climb or descent
                    // point of a transfer, take-off, return and landing
  // Planned mission time of arrival, seconds: the plan's at its waypoints, the solo motion model's
  // leg times scaled to the planned transfer at climb and descent points (a lockstep group shares
  // its legs' timing, core/motion.h), and after the mission end on the way back; 0 at take-off.
  double arrive = 0;
};

struct UavMission {
  Point3 home;  // under the start: the ground there is the take-off point and altitude datum
  std::vector<FlightItem> items;
};

// Take-off from the ground under the start to the start; the start waypoint holding until the
// first departure; for every step whose transfer has a length, the motion model's legs
// (core/motion.h: a climb point above the previous waypoint and a point above the next one when
// the cruise altitude is higher, then the waypoint, holding until its next departure); steps in
// which the UAV holds lengthen the hold instead. Then the way back at cruise altitude and a
// landing at the home point.
UavMission mission_of(const UavSchedule& uav, const Terrain25D& terrain, const Mission& mission);
// mission_of for every UAV, after checking that its waypoints and start lie on the map (a
// waypoint off it has no terrain to fly over): gs::Error("<plan_name>: UAV i: a waypoint (x, y)
// lies outside the elevation raster, …").
std::vector<UavMission> missions_of(const Schedule& schedule, const Terrain25D& terrain, const Mission& mission,
                                    const std::string& plan_name);

}  // namespace gs::exporter
