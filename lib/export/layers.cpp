#include "export/layers.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "export/cleared.h"

namespace gs::exporter {

namespace {

std::unique_ptr<OGRLinearRing> ring_of(const Ring& ring) {
  auto r = std::make_unique<OGRLinearRing>();
  for (const Point2& p : ring) r->addPoint(p.x(), p.y());
  r->closeRings();
  return r;
}

std::unique_ptr<OGRGeometry> polygon_of(const PolygonWithHoles& p) {
  auto poly = std::make_unique<OGRPolygon>();
  poly->addRingDirectly(ring_of(p.outer).release());
  for (const Ring& h : p.holes) poly->addRingDirectly(ring_of(h).release());
  return poly;
}

std::unique_ptr<OGRGeometry> line_of(const Polyline& line) {
  auto l = std::make_unique<OGRLineString>();
  for (const Point2& p : line) l->addPoint(p.x(), p.y());
  return l;
}

Layer polygon_layer(const std::string& name, const PolygonWithHoles& p) {
  Layer layer{name, wkbPolygon, {{"holes", OFTInteger64}, {"area", OFTReal}}, {}};
  auto geometry = polygon_of(p);
  const double area = geometry->toPolygon()->get_Area();
  layer.features.push_back({std::move(geometry), {static_cast<long long>(p.holes.size()), area}});
  return layer;
}

Layer bridges_layer(const SimplePolygon& s) {
  Layer layer{"bridges", wkbLineString, {{"hole", OFTInteger64}, {"length", OFTReal}}, {}};
  for (const Bridge& b : s.bridges) {
    auto l = line_of({b.from, b.to});
    const double length = l->toLineString()->get_Length();
    layer.features.push_back({std::move(l), {static_cast<long long>(b.hole), length}});
  }
  return layer;
}

// The mission time at which every UAV holds its step-t waypoint: the start of step t+1 (or the
// mission's end after the last step).
std::optional<double> held_from(const Schedule* schedule, size_t t) {
  if (!schedule) return std::nullopt;
  return t + 1 < schedule->step_start.size() ? schedule->step_start[t + 1] : schedule->mission_time;
}

FieldValue maybe(const std::optional<double>& v) { return v ? FieldValue(*v) : FieldValue(); }

Layer sweep_layer(const SweepPlan& sweep, const Schedule* schedule) {
  Layer layer{"sweep_lines",
              wkbLineString,
              {{"step", OFTInteger64},
               {"line", OFTInteger64},
               {"t", OFTReal},
               {"cost", OFTReal},
               {"guard", OFTInteger64},
               {"event", OFTInteger64}},
              {}};
  for (size_t t = 0; t < sweep.steps.size(); ++t)
    for (size_t k = 0; k < sweep.steps[t].lines.size(); ++k) {
      const SweepLine& line = sweep.steps[t].lines[k];
      // A half line shrunk into a corner (all its vertices one point, costed 0; docs/cover.md) is
      // no line a GIS can draw: OGC requires two distinct points.
      if (std::all_of(line.points.begin(), line.points.end(), [&](const Point2& p) { return p == line.points.front(); }))
        continue;
      layer.features.push_back(
          {line_of(line.points),
           {static_cast<long long>(t), static_cast<long long>(k), maybe(held_from(schedule, t)), line.cost,
            static_cast<long long>(line.guard), static_cast<long long>(sweep.steps[t].event)}});
    }
  return layer;
}

Layer poses_layer(const PoseSet& poses, const Plan* plan, const GeoTransform& geo) {
  Layer layer{"poses",
              wkbPoint25D,
              {{"step", OFTInteger64},
               {"pose", OFTInteger64},
               {"line", OFTInteger64},
               {"uav", OFTInteger64},
               {"col", OFTInteger64},
               {"row", OFTInteger64}},
              {}};
  // Which UAV holds pose j of step t (UavPlan::pose); NULL without a plan.
  for (size_t t = 0; t < poses.steps.size(); ++t)
    for (size_t j = 0; j < poses.steps[t].poses.size(); ++j) {
      const Pose& p = poses.steps[t].poses[j];
      FieldValue uav;
      if (plan)
        for (size_t i = 0; i < plan->uavs.size(); ++i)
          if (t < plan->uavs[i].pose.size() && plan->uavs[i].pose[t] == static_cast<int>(j))
            uav = static_cast<long long>(i);
      const Cell c = geo.cell_of(p.position.x, p.position.y);
      layer.features.push_back({std::make_unique<OGRPoint>(p.position.x, p.position.y, p.position.z),
                                {static_cast<long long>(t), static_cast<long long>(j), static_cast<long long>(p.line),
                                 uav, static_cast<long long>(c.col), static_cast<long long>(c.row)}});
    }
  return layer;
}

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
  return s;
}

Layer waypoints_layer(const Schedule& schedule) {
  Layer layer{"waypoints",
              wkbPoint25D,
              {{"uav", OFTInteger64},
               {"step", OFTInteger64},
               {"depart", OFTReal},
               {"arrive", OFTReal},
               {"wave", OFTInteger64},
               {"moves", OFTInteger64},
               {"waits_for", OFTString}},
              {}};
  for (size_t i = 0; i < schedule.uavs.size(); ++i)
    for (size_t t = 0; t < schedule.uavs[i].steps.size(); ++t) {
      const ScheduledStep& s = schedule.uavs[i].steps[t];
      layer.features.push_back({std::make_unique<OGRPoint>(s.waypoint.x, s.waypoint.y, s.waypoint.z),
                                {static_cast<long long>(i), static_cast<long long>(t), s.depart, s.arrive,
                                 static_cast<long long>(s.wave), static_cast<long long>(s.moves), join(s.waits_for)}});
    }
  return layer;
}

// Each UAV's reference path from its start to its last plan waypoint (the way home is not part of
// the plan), M = planned mission time: a vertex on arrival at every mission item and another when
// its hold ends. Length: the motion model's path, ground track and vertical legs.
Layer trajectories_layer(const std::vector<UavMission>& missions) {
  Layer layer{"trajectories", wkbLineStringZM, {{"uav", OFTInteger64}, {"length", OFTReal}, {"arrival", OFTReal}}, {}};
  for (size_t i = 0; i < missions.size(); ++i) {
    const std::vector<FlightItem>& items = missions[i].items;
    size_t last = 1;  // items[1] is the start
    for (size_t k = 1; k < items.size(); ++k)
      if (items[k].step >= 0) last = k;
    auto line = std::make_unique<OGRLineString>();
    double length = 0;
    for (size_t k = 1; k <= last; ++k) {
      const Point3& p = items[k].position;
      if (k > 1) {
        const Point3& q = items[k - 1].position;
        length += std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
      }
      line->addPoint(p.x, p.y, p.z, items[k].arrive);
      if (items[k].hold > 0 || last == 1) line->addPoint(p.x, p.y, p.z, items[k].arrive + items[k].hold);
    }
    layer.features.push_back({std::move(line), {static_cast<long long>(i), length, items[last].arrive}});
  }
  return layer;
}

}  // namespace

std::vector<Layer> build_layers(const ExportInputs& in) {
  if (!in.terrain || !in.stages) throw Error("export: no map");
  const StageOutputs& st = *in.stages;
  std::vector<Layer> layers;
  if (st.polygon) layers.push_back(polygon_layer("free_space", *st.polygon));
  if (st.simple) {
    layers.push_back(polygon_layer("simplified", st.simple->simplified));
    layers.push_back(bridges_layer(*st.simple));
  }
  const Plan* plan = st.plan ? &*st.plan : nullptr;
  const size_t plan_steps = plan ? plan->uavs.front().waypoints.size() : 0;
  auto same_steps = [&](size_t steps, const std::string& name) {
    if (plan && steps != plan_steps)
      throw Error(name, "has " + std::to_string(steps) + " steps but the plan has " + std::to_string(plan_steps));
  };
  if (st.sweep) {
    same_steps(st.sweep->steps.size(), in.sweep_name);
    layers.push_back(sweep_layer(*st.sweep, in.schedule));
  }
  if (st.poses) {
    same_steps(st.poses->steps.size(), in.poses_name);
    if (st.sweep && st.poses->steps.size() != st.sweep->steps.size())
      throw Error(in.poses_name, "has " + std::to_string(st.poses->steps.size()) + " steps but the sweep has " +
                                     std::to_string(st.sweep->steps.size()));
    layers.push_back(poses_layer(*st.poses, plan, in.terrain->geo));
  }
  if (in.schedule) layers.push_back(waypoints_layer(*in.schedule));
  if (in.missions) layers.push_back(trajectories_layer(*in.missions));
  if (in.schedule && in.mission) {
    const visibility::DetectionSets sets(*in.terrain, *in.mission);
    layers.push_back(cleared_layer(sets, *in.schedule));
  }
  return layers;
}

}  // namespace gs::exporter
