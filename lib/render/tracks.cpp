#include "render/tracks.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/flight_log.h"

namespace gs::render {

namespace {

void finish(Tracks& tracks) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : tracks.paths) {
    lo = std::min(lo, p.front().t);
    hi = std::max(hi, p.back().t);
  }
  if (tracks.paths.empty()) throw Error("render: no UAV has a position to draw");
  tracks.start = lo;
  tracks.end = std::max(hi, lo);
}

}  // namespace

double path_length(const visibility::Trajectory& p) {
  double d = 0;
  for (size_t k = 1; k < p.size(); ++k) d += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
  return d;
}

std::vector<Point2> points_of(const visibility::Trajectory& p) {
  std::vector<Point2> out;
  out.reserve(p.size());
  for (const auto& q : p) out.emplace_back(q.x, q.y);
  return out;
}

Tracks tracks_from_flight(const std::vector<FlightSample>& samples) {
  Tracks tracks;
  tracks.from_flight = true;
  std::vector<std::vector<FlightSample>> per_uav = trajectories(samples);
  for (size_t i = 0; i < per_uav.size(); ++i) {
    auto& rows = per_uav[i];
    std::stable_sort(rows.begin(), rows.end(), [](const FlightSample& a, const FlightSample& b) { return a.t < b.t; });
    visibility::Trajectory path;
    for (const FlightSample& s : rows)
      if (std::isfinite(s.t) && (path.empty() || s.t > path.back().t))
        path.push_back({s.t, s.position.x, s.position.y});
    if (path.empty()) continue;
    tracks.paths.push_back(std::move(path));
    tracks.uav.push_back(static_cast<int>(i));
  }
  finish(tracks);
  return tracks;
}

Tracks tracks_from_plan(const Plan& plan) {
  Tracks tracks;
  for (size_t i = 0; i < plan.uavs.size(); ++i) {
    const UavPlan& u = plan.uavs[i];
    visibility::Trajectory path;
    auto add = [&](double t, const Point3& p) {
      if (!path.empty() && t <= path.back().t) {
        t = path.back().t;
        path.pop_back();
      }
      path.push_back({t, p.x, p.y});
    };
    if (i < plan.launch.size()) add(0, plan.launch[i]);
    for (size_t k = 0; k < u.waypoints.size(); ++k)
      add(k < u.planned_arrival.size() ? u.planned_arrival[k] : 0, u.waypoints[k]);
    if (path.empty()) continue;
    tracks.paths.push_back(std::move(path));
    tracks.uav.push_back(static_cast<int>(i));
  }
  finish(tracks);
  return tracks;
}

Tracks scene_tracks(const Scene& scene) {
  if (scene.flight && !scene.flight->empty()) return tracks_from_flight(*scene.flight);
  if (scene.plan) return tracks_from_plan(*scene.plan);
  throw Error("render: motion pictures need --plan or --flight-log");
}

PlannedAndFlown planned_and_flown(const Scene& scene, const std::string& picture) {
  PlannedAndFlown out;
  out.flown = scene.flight && !scene.flight->empty();
  if (!scene.plan && !out.flown) throw Error("render: " + picture + " needs --plan or --flight-log");
  if (scene.plan) out.planned = tracks_from_plan(*scene.plan);
  if (out.flown) out.flight = tracks_from_flight(*scene.flight);
  return out;
}

std::vector<double> snapshot_times(const Tracks& tracks, int count) {
  std::vector<double> out;
  if (count <= 0) return out;
  if (count == 1) return {tracks.end};
  for (int i = 0; i < count; ++i) out.push_back(tracks.start + (tracks.end - tracks.start) * i / (count - 1));
  return out;
}

void replay_at_times(const visibility::DetectionSets& sets, const Tracks& tracks, const std::vector<double>& times,
                     const std::function<void(double, const visibility::ContaminationReplay&)>& at) {
  // The detection sets of the cells the tracks pass through, computed on every core up front.
  std::vector<Cell> cells;
  const Terrain25D& terrain = sets.terrain();
  for (const auto& path : tracks.paths)
    for (const auto& p : path) {
      const Cell c = terrain.geo.cell_of(p.x, p.y);
      if (terrain.height.inside(c)) cells.push_back(c);
    }
  sets.precompute(cells);

  visibility::ContaminationReplay replay(sets, tracks.paths.size());
  size_t next = 0;
  visibility::for_each_sample(tracks.paths, terrain.geo.resolution, [&](double t, const std::vector<Point2>& pos) {
    while (next < times.size() && replay.samples() > 0 && times[next] < t) at(times[next++], replay);
    replay.step(t, pos);
  });
  while (next < times.size()) at(times[next++], replay);
}

}  // namespace gs::render
