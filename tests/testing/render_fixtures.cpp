#include "testing/render_fixtures.h"

#include <algorithm>
#include <cmath>

#include "core/document.h"
#include "core/flight_log.h"
#include "core/formats_io.h"
#include "core/output.h"
#include "core/terrain.h"

namespace gs::testing {

RenderRoom render_room(int cols, int rows, double res) {
  RenderRoom room;
  Terrain25D& t = room.terrain;
  t.height = Grid<float>(cols, rows, 0.0f);
  t.terrain = Grid<Terrain>(cols, rows, Terrain::free);
  t.geo.origin_x = 0;
  t.geo.origin_y = rows * res;
  t.geo.resolution = res;
  const int b = 2, c0 = cols / 4, c1 = 3 * cols / 4 - 1, r0 = rows / 3, r1 = 2 * rows / 3 - 1;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const bool border = c < b || r < b || c >= cols - b || r >= rows - b;
      const bool block = c >= c0 && c <= c1 && r >= r0 && r <= r1;
      if (border || block) {
        t.terrain.at(c, r) = Terrain::wall;
        t.height.at(c, r) = 3.0f;
      } else {
        // A gentle slope rising to the east, so the hillshade and the height tint have something to show.
        t.height.at(c, r) = static_cast<float>(0.02 * c);
      }
    }
  t.reachable = reachable_free_space(t.terrain, Cell{b, b});
  room.wall_cell = {(c0 + c1) / 2, (r0 + r1) / 2};
  room.free_cell = {b + 3, b + 3};

  // Rings along the cell edges: x = col · res, y = origin_y − row · res.
  auto x = [&](int col) { return col * res; };
  auto y = [&](int row) { return t.geo.origin_y - row * res; };
  const Point2 sw(x(b), y(rows - b)), se(x(cols - b), y(rows - b)), ne(x(cols - b), y(b)), nw(x(b), y(b));
  const Point2 hsw(x(c0), y(r1 + 1)), hse(x(c1 + 1), y(r1 + 1)), hne(x(c1 + 1), y(r0)), hnw(x(c0), y(r0));
  room.polygon.outer = {sw, se, ne, nw};      // counter-clockwise
  room.polygon.holes = {{hsw, hnw, hne, hse}};  // clockwise
  room.simple.simplified = room.polygon;
  const double mid = x((c0 + c1 + 1) / 2);
  const Point2 from(mid, sw.y()), to(mid, hsw.y());
  room.simple.bridges = {{0, from, to}};
  room.simple.bridged.vertices = {sw, from, to, hsw, hnw, hne, hse, to, from, se, ne, nw};
  room.simple.bridged.artificial.assign(room.simple.bridged.vertices.size(), false);
  room.simple.bridged.artificial[1] = room.simple.bridged.artificial[7] = true;
  return room;
}

RenderMission column_sweep(const Terrain25D& t, double sensor_range, double flight_height, int stride,
                           double speed) {
  RenderMission m;
  const int cols = t.reachable.cols, rows = t.reachable.rows;
  const double res = t.geo.resolution;
  int first = cols, last = -1;
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
      if (t.reachable.at(c, r)) first = std::min(first, c), last = std::max(last, c);
  m.sweep.method = "given";
  for (int c = first; c <= last; c += std::max(1, stride)) {
    SweepStep step;
    PoseStep poses;
    for (int r = 0; r < rows;) {
      if (!t.reachable.at(c, r)) {
        ++r;
        continue;
      }
      int end = r;
      while (end + 1 < rows && t.reachable.at(c, end + 1)) ++end;
      const Point2 top = t.geo.cell_centre(c, r), bottom = t.geo.cell_centre(c, end);
      const double y0 = bottom.y() - res / 2, y1 = top.y() + res / 2, len = y1 - y0;
      SweepLine line;
      line.points = {Point2(top.x(), y0), Point2(top.x(), y1)};
      line.cost = len / (2 * sensor_range);
      const int k = std::max(1, static_cast<int>(std::ceil(len / (1.6 * sensor_range))));
      for (int i = 0; i < k; ++i) {
        const double py = y0 + (i + 0.5) * len / k;
        const Cell cell = t.geo.cell_of(top.x(), py);
        const Point2 centre = t.geo.cell_centre(cell);
        poses.poses.push_back({{centre.x(), centre.y(), t.height[cell] + flight_height},
                               static_cast<int>(step.lines.size()), {}});
      }
      step.lines.push_back(line);
      r = end + 1;
    }
    std::stable_sort(poses.poses.begin(), poses.poses.end(),
                     [](const Pose& a, const Pose& b) { return a.position.y < b.position.y; });
    m.sweep.steps.push_back(step);
    m.poses.steps.push_back(poses);
    m.poses.team_size = std::max(m.poses.team_size, static_cast<int>(poses.poses.size()));
  }
  double cost = 0;
  for (const SweepStep& s : m.sweep.steps) {
    double c = 0;
    for (const SweepLine& l : s.lines) c += l.cost;
    cost = std::max(cost, c);
  }
  m.sweep.cost_2d = m.sweep.cost_adapted = cost;
  m.sweep.team_estimate_2d = m.sweep.team_estimate_adapted = static_cast<int>(std::ceil(cost - 1e-9));

  // Plan: UAV k → pose k of each step, holding otherwise.
  const int n = m.poses.team_size;
  m.plan.team_size = n;
  m.plan.uavs.resize(static_cast<size_t>(n));
  double time = 0, total = 0;
  for (size_t s = 0; s < m.poses.steps.size(); ++s) {
    const auto& ps = m.poses.steps[s].poses;
    double slowest = 0;
    for (int k = 0; k < n; ++k) {
      UavPlan& u = m.plan.uavs[static_cast<size_t>(k)];
      Point3 p = k < static_cast<int>(ps.size()) ? ps[static_cast<size_t>(k)].position
                 : u.waypoints.empty()           ? ps.back().position
                                                 : u.waypoints.back();
      if (!u.waypoints.empty()) {
        const double d = std::hypot(p.x - u.waypoints.back().x, p.y - u.waypoints.back().y);
        total += d;
        slowest = std::max(slowest, d / speed);
      }
      u.waypoints.push_back(p);
      u.pose.push_back(k < static_cast<int>(ps.size()) ? k : -1);
    }
    if (s > 0) time += slowest + 1.0;
    for (auto& u : m.plan.uavs) u.planned_arrival.push_back(time);
  }
  m.plan.planned_mission_time = time;
  m.plan.planned_total_distance = total;

  // Flight log: the same motion sampled at 10 Hz.
  const int samples = static_cast<int>(std::floor(time * 10)) + 1;
  for (int i = 0; i < samples; ++i) {
    const double ts = i / 10.0;
    for (int k = 0; k < n; ++k) {
      const UavPlan& u = m.plan.uavs[static_cast<size_t>(k)];
      size_t s = 0;
      while (s + 1 < u.planned_arrival.size() && u.planned_arrival[s + 1] <= ts) ++s;
      Point3 p = u.waypoints[s], v{};
      bool waiting = true;
      if (s + 1 < u.waypoints.size()) {
        const double span = u.planned_arrival[s + 1] - u.planned_arrival[s];
        const double f = span > 0 ? (ts - u.planned_arrival[s]) / span : 1.0;
        const Point3& a = u.waypoints[s];
        const Point3& b = u.waypoints[s + 1];
        p = {a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f, a.z + (b.z - a.z) * f};
        if (span > 0) v = {(b.x - a.x) / span, (b.y - a.y) / span, (b.z - a.z) / span};
        waiting = a == b;
      }
      FlightSample fs;
      fs.t = ts;
      fs.uav = k;
      fs.step = static_cast<int>(s);
      fs.position = p;
      fs.velocity = v;
      fs.waiting = waiting;
      m.flight.push_back(fs);
    }
  }
  return m;
}

void write_render_inputs(const std::filesystem::path& folder, const RenderMission& m, const RenderRoom* room) {
  std::filesystem::create_directories(folder);
  auto write = [&](const std::string& kind, const Json& body) {
    Json doc = make_document(kind, "render-fixture", Json::object(), {});
    append_body(doc, body);
    write_file_atomically((folder / (kind + ".json")).string(), dump_json(doc));
  };
  if (room) {
    write("polygon", polygon_body(room->polygon));
    write("simple", simple_body(room->simple));
  }
  write("sweep", sweep_body(m.sweep));
  write("poses", poses_body(m.poses));
  write("plan", plan_body(m.plan));
  write_file_atomically((folder / "flight.csv").string(), flight_log_csv(m.flight));
}

}  // namespace gs::testing
