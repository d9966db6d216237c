#include "export/autopilot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "core/number.h"
#include "core/output.h"

namespace gs::exporter {

namespace {

// One MAVLink mission item: command, frame, the seven params (NaN for "unset", the yaw), and
// whether it carries a position.
struct Item {
  int command = kMavCmdNavWaypoint;
  int frame = kMavFrameGlobalRelativeAlt;
  std::array<double, 7> params{};
  bool positional = true;
};

constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

std::vector<Item> items_of(const UavMission& m, const Georeference& geo, const AutopilotOptions& o) {
  std::vector<Item> items;
  for (size_t k = 0; k < m.items.size(); ++k) {
    const FlightItem& f = m.items[k];
    const LatLon ll = geo.to_wgs84(f.position.x, f.position.y);
    const double alt = f.position.z - m.home.z;
    Item item;
    switch (f.kind) {
      case ItemKind::takeoff:
        item.command = kMavCmdNavTakeoff;
        item.params = {0, 0, 0, kUnset, ll.lat, ll.lon, alt};
        break;
      case ItemKind::waypoint:
        item.params = {f.hold, o.acceptance_radius, 0, kUnset, ll.lat, ll.lon, alt};
        break;
      case ItemKind::land:
        item.command = kMavCmdNavLand;
        item.params = {0, 0, 0, kUnset, ll.lat, ll.lon, 0};
        break;
    }
    items.push_back(item);
    // The plan's timing assumes the mission's speed: set it right after take-off (ground speed).
    if (f.kind == ItemKind::takeoff)
      items.push_back({kMavCmdDoChangeSpeed, kMavFrameMission, {1, o.speed, -1, 0, 0, 0, 0}, false});
  }
  return items;
}

Json param_json(double v) { return std::isnan(v) ? Json(nullptr) : Json(v); }

}  // namespace

Json qgc_plan(const UavMission& m, const Georeference& geo, const AutopilotOptions& o) {
  // Keys in QGroundControl's own (alphabetical) order, so a file saved again by QGC diffs cleanly.
  Json items = Json::array();
  int jump = 1;
  for (const Item& it : items_of(m, geo, o)) {
    Json j = Json::object();
    if (it.positional) {
      j["AMSLAltAboveTerrain"] = nullptr;
      j["Altitude"] = it.params[6];
      j["AltitudeMode"] = 1;  // relative to home
    }
    j["autoContinue"] = true;
    j["command"] = it.command;
    j["doJumpId"] = jump++;
    j["frame"] = it.frame;
    j["params"] = Json::array();
    for (double p : it.params) j["params"].push_back(param_json(p));
    j["type"] = "SimpleItem";
    items.push_back(j);
  }
  const LatLon home = geo.to_wgs84(m.home.x, m.home.y);
  Json plan = Json::object();
  plan["fileType"] = "Plan";
  plan["geoFence"] = {{"circles", Json::array()}, {"polygons", Json::array()}, {"version", 2}};
  plan["groundStation"] = "gsearch";
  Json mission = Json::object();
  mission["cruiseSpeed"] = o.speed;
  mission["firmwareType"] = o.firmware == Firmware::px4 ? 12 : 3;  // MAV_AUTOPILOT_PX4, _ARDUPILOTMEGA
  mission["globalPlanAltitudeMode"] = 1;
  mission["hoverSpeed"] = o.speed;
  mission["items"] = items;
  mission["plannedHomePosition"] = {home.lat, home.lon, m.home.z};
  mission["vehicleType"] = 2;  // MAV_TYPE_QUADROTOR
  mission["version"] = 2;
  plan["mission"] = mission;
  plan["rallyPoints"] = {{"points", Json::array()}, {"version", 2}};
  plan["version"] = 1;
  return plan;
}

std::string wpl_110(const UavMission& m, const Georeference& geo, const AutopilotOptions& o) {
  // Item 0 is the home position (absolute frame), as Mission Planner and ArduPilot number it; an
  // unset yaw is written 0, which a text reader parses where it may not parse "nan".
  std::string out = "QGC WPL 110\n";
  auto line = [&](int index, bool current, const Item& it) {
    out += std::to_string(index) + "\t" + (current ? "1" : "0") + "\t" + std::to_string(it.frame) + "\t" +
           std::to_string(it.command);
    for (double p : it.params) out += "\t" + shortest(std::isnan(p) ? 0.0 : p);
    out += "\t1\n";
  };
  const LatLon home = geo.to_wgs84(m.home.x, m.home.y);
  line(0, true, {kMavCmdNavWaypoint, kMavFrameGlobal, {0, 0, 0, 0, home.lat, home.lon, m.home.z}, true});
  int index = 1;
  for (const Item& it : items_of(m, geo, o)) line(index++, false, it);
  return out;
}

std::vector<std::string> write_missions(const std::string& dir, const std::string& prefix,
                                        const std::vector<UavMission>& missions, const Georeference& geo,
                                        const AutopilotOptions& options) {
  std::vector<std::string> paths;
  const size_t digits = std::max<size_t>(2, std::to_string(missions.empty() ? 0 : missions.size() - 1).size());
  for (size_t i = 0; i < missions.size(); ++i) {
    std::string id = std::to_string(i);
    id = prefix + "-uav" + std::string(digits - id.size(), '0') + id;
    const std::string plan = (std::filesystem::path(dir) / (id + ".plan")).string();
    const std::string wpl = (std::filesystem::path(dir) / (id + ".waypoints")).string();
    write_file_atomically(plan, dump_json(qgc_plan(missions[i], geo, options)));
    write_file_atomically(wpl, wpl_110(missions[i], geo, options));
    paths.push_back(plan);
    paths.push_back(wpl);
  }
  return paths;
}

}  // namespace gs::exporter
