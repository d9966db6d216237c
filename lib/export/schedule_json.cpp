#include "export/schedule_json.h"

namespace gs::exporter {

Json schedule_body(const Schedule& schedule, const std::vector<UavMission>& missions, const Georeference& geo,
                   double tolerance) {
  Json body = Json::object();
  body["crs"] = geo.description();
  body["tolerance"] = tolerance;
  body["mission_time"] = schedule.mission_time;
  body["step_start"] = schedule.step_start;
  Json uavs = Json::array();
  for (size_t i = 0; i < schedule.uavs.size(); ++i) {
    const UavSchedule& u = schedule.uavs[i];
    const Point3& home = missions[i].home;
    const LatLon home_ll = geo.to_wgs84(home.x, home.y);
    Json steps = Json::array();
    for (const ScheduledStep& s : u.steps) {
      const LatLon ll = geo.to_wgs84(s.waypoint.x, s.waypoint.y);
      Json j = Json::object();
      j["position"] = {s.waypoint.x, s.waypoint.y, s.waypoint.z};
      j["lat"] = ll.lat;
      j["lon"] = ll.lon;
      j["alt"] = s.waypoint.z - home.z;
      j["moves"] = s.moves;
      j["depart"] = s.depart;
      j["arrive"] = s.arrive;
      j["wave"] = s.wave;
      j["waits_for"] = s.waits_for;
      steps.push_back(j);
    }
    Json uav = Json::object();
    uav["home"] = {{"position", {home.x, home.y, home.z}}, {"lat", home_ll.lat}, {"lon", home_ll.lon}};
    uav["start"] = {u.start.x, u.start.y, u.start.z};
    uav["steps"] = steps;
    uavs.push_back(uav);
  }
  body["uavs"] = uavs;
  return body;
}

}  // namespace gs::exporter
