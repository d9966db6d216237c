// report_body: the gs-report/1 data of report.html — map, rings, sweep steps, frames, Table I.
#include "render/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "core/formats_io.h"
#include "render/moment.h"
#include "render/tracks.h"
#include "visibility/detection.h"

namespace gs::render {

namespace {

// Grey levels of the four cell classes of a frame. Far apart, so that the page can classify a
// decoded pixel by the nearest level even if a browser were to alter the values slightly.
constexpr uint8_t kOutside = 0, kClear = 85, kContaminated = 170, kSeen = 255;

std::string png_base64(const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw Error("render: cannot encode a PNG for the report");
  return base64(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

// Positions are shown, not computed with: a millimetre is far below a cell and keeps the page small.
double mm(double v) { return std::round(v * 1000) / 1000; }
Json point(const Point2& p) { return Json::array({mm(p.x()), mm(p.y())}); }
Json points(const std::vector<Point2>& ps) {
  Json out = Json::array();
  for (const Point2& p : ps) out.push_back(point(p));
  return out;
}
Json rings(const PolygonWithHoles& p) {
  Json holes = Json::array();
  for (const Ring& h : p.holes) holes.push_back(points(h));
  return {{"outer", points(p.outer)}, {"holes", holes}};
}

std::string hex(Colour c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[2], c[1], c[0]);
  return buf;
}

// The time by which the plan has every UAV at its step-k waypoint: the line of step k is in place.
std::vector<double> step_times(const Plan& plan) {
  std::vector<double> out(plan.uavs.front().waypoints.size(), 0.0);
  for (const UavPlan& u : plan.uavs)
    for (size_t k = 0; k < out.size() && k < u.planned_arrival.size(); ++k)
      out[k] = std::max(out[k], u.planned_arrival[k]);
  // Steps are executed in order, so a line is never in place before the one of the step before;
  // the running maximum makes that explicit and keeps the times sorted for the frames' search.
  for (size_t k = 1; k < out.size(); ++k) out[k] = std::max(out[k], out[k - 1]);
  return out;
}

Json steps_json(const Scene& scene, const std::vector<double>& times) {
  const Plan& plan = *scene.plan;
  // Lines only when the sweep is the one the plan was made from (same number of steps), as poses.png.
  const bool lines = scene.sweep && scene.sweep->steps.size() == times.size();
  Json out = Json::array();
  for (size_t k = 0; k < times.size(); ++k) {
    Json on_duty = Json::array();
    for (size_t i = 0; i < plan.uavs.size(); ++i)
      if (k < plan.uavs[i].pose.size() && plan.uavs[i].pose[k] >= 0) on_duty.push_back(i);
    Json step = {{"t", times[k]}, {"on_duty", on_duty}};
    if (lines) {
      Json ls = Json::array();
      for (const SweepLine& l : scene.sweep->steps[k].lines) ls.push_back(points(l.points));
      step["lines"] = ls;
    }
    out.push_back(std::move(step));
  }
  return out;
}

// The frame's cells: outside E, clear, contaminated, or clear and seen by a UAV now.
cv::Mat frame_cells(const visibility::ContaminationReplay& replay) {
  const Grid<uint8_t>& dirty = replay.contaminated();
  const Grid<uint8_t>& e = replay.sets().terrain().reachable;
  cv::Mat cells(dirty.rows, dirty.cols, CV_8U, cv::Scalar(kOutside));
  for (int r = 0; r < dirty.rows; ++r)
    for (int c = 0; c < dirty.cols; ++c)
      if (dirty.at(c, r))
        cells.at<uint8_t>(r, c) = kContaminated;
      else if (e.at(c, r))
        cells.at<uint8_t>(r, c) = kClear;
  if (replay.samples() > 0)
    for (size_t i = 0; i < replay.uavs(); ++i)
      replay.footprint(i).for_each([&](Cell c) {
        if (cells.at<uint8_t>(c.row, c.col) == kClear) cells.at<uint8_t>(c.row, c.col) = kSeen;
      });
  return cells;
}

}  // namespace

Json report_body(const Scene& scene, const RenderOptions& options, const visibility::DetectionSets& sets,
                 int* frames_out) {
  if (!scene.terrain) throw Error("render: no map");
  const Terrain25D& t = *scene.terrain;
  const Tracks tracks = scene_tracks(scene);
  Json body;
  body["title"] = scene.caption();
  body["map"] = {{"name", scene.map_name},
                 {"cols", t.height.cols},
                 {"rows", t.height.rows},
                 {"resolution", t.geo.resolution},
                 {"origin", Json::array({t.geo.origin_x, t.geo.origin_y})},
                 {"image", png_base64(base_map(t))}};
  if (scene.polygon) body["polygon"] = rings(*scene.polygon);
  if (scene.simple) {
    Json s = rings(scene.simple->simplified);
    Json bridges = Json::array();
    for (const Bridge& b : scene.simple->bridges) bridges.push_back(Json::array({point(b.from), point(b.to)}));
    s["bridges"] = bridges;
    body["simple"] = s;
  }
  Json uavs = Json::array();
  for (int id : tracks.uav) uavs.push_back({{"uav", id}, {"colour", hex(palette(id))}});
  body["uavs"] = uavs;
  body["motion"] = tracks.from_flight ? "flight log" : "plan";

  std::vector<double> times_of_steps;
  if (scene.plan) {
    times_of_steps = step_times(*scene.plan);
    body["steps"] = steps_json(scene, times_of_steps);
  }

  // Frames as flight.gif spaces them: at most one per 0.1 s of mission, evenly over the whole of it.
  const double duration = tracks.end - tracks.start;
  const int max_frames = std::clamp(options.report_max_frames, 2, 1000);
  const int count = duration > 0 ? std::clamp(static_cast<int>(duration / 0.1) + 1, 2, max_frames) : 1;
  Json frames = Json::array();
  replay_at_times(sets, tracks, snapshot_times(tracks, count),
                  [&](double time, const visibility::ContaminationReplay& replay) {
                    const Moment m = capture(replay, tracks, time);
                    Json positions = Json::array();
                    for (const Point2& p : m.positions) positions.push_back(point(p));
                    // The last step whose line is in place by `time` (-1 before the first).
                    const auto in_place = std::upper_bound(times_of_steps.begin(), times_of_steps.end(), time);
                    frames.push_back({{"t", time},
                                      {"step", static_cast<int>(in_place - times_of_steps.begin()) - 1},
                                      {"cleared", m.cleared_fraction()},
                                      {"positions", positions},
                                      {"cells", png_base64(frame_cells(replay))}});
                  });
  if (frames_out) *frames_out = static_cast<int>(frames.size());
  body["frames"] = frames;
  if (scene.summary) body["table"] = flight_body(*scene.summary);
  return body;
}

}  // namespace gs::render
