// trajectories.png: each UAV's planned waypoints and, when given, its flown path.
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/legend.h"
#include "render/render.h"
#include "render/tracks.h"

namespace gs::render {

namespace {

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

}  // namespace

Picture render_trajectories(const Scene& scene, const RenderOptions& options) {
  const bool flown = scene.flight && !scene.flight->empty();
  if (!scene.plan && !flown) throw Error("render: trajectories.png needs --plan or --flight-log");
  const Terrain25D& t = *scene.terrain;
  Tracks planned, flight;
  if (scene.plan) planned = tracks_from_plan(*scene.plan);
  if (flown) flight = tracks_from_flight(*scene.flight);

  CanvasSpec spec;
  spec.max_side = options.max_side;
  spec.title = "Trajectories: " + scene.caption();
  if (scene.plan)
    spec.subtitle = "planned: mission " + format_number(scene.plan->planned_mission_time, 4) + " s, " +
                    format_number(scene.plan->planned_total_distance, 4) + " m in all";
  if (flown)
    spec.subtitle += std::string(spec.subtitle.empty() ? "" : "   ") + "flown: mission " +
                     format_number(flight.end - flight.start, 4) + " s";
  Canvas canvas = make_canvas(t, spec);
  const View& view = canvas.panels.front();
  cv::Mat& img = canvas.image;
  draw_cells(img, view, base_map(t), 0.5);

  // Planned paths underneath (dashed when the flown ones are drawn too), then the flown paths.
  for (size_t i = 0; i < planned.paths.size(); ++i) {
    const Colour c = palette(planned.uav[i]);
    const std::vector<Point2> pts = points_of(planned.paths[i]);
    if (flown)
      draw_dashed(img, view, pts, c, 1);
    else
      draw_polyline(img, view, pts, c, 2);
  }
  for (size_t i = 0; i < flight.paths.size(); ++i)
    draw_polyline(img, view, points_of(flight.paths[i]), palette(flight.uav[i]), 2);
  for (size_t i = 0; i < planned.paths.size(); ++i)
    for (const auto& q : planned.paths[i]) draw_marker(img, view, q.x, q.y, Marker::disc, palette(planned.uav[i]), 3);
  const Tracks& ends = flown ? flight : planned;
  for (size_t i = 0; i < ends.paths.size(); ++i) {
    const Colour c = palette(ends.uav[i]);
    draw_marker(img, view, ends.paths[i].front().x, ends.paths[i].front().y, Marker::ring, c, 7);
    draw_marker(img, view, ends.paths[i].back().x, ends.paths[i].back().y, Marker::square, c, 5);
  }
  frame_panel(img, view, "");

  Legend legend;
  legend.heading("UAVs");
  const size_t listed = std::min<size_t>(ends.paths.size(), 12);
  for (size_t i = 0; i < listed; ++i) {
    const double d = path_length(ends.paths[i]);
    legend.line(palette(ends.uav[i]), "UAV " + std::to_string(ends.uav[i]) + ": " + format_number(d, 4) + " m" +
                                          (flown ? " flown" : " planned"));
  }
  if (ends.paths.size() > listed) legend.note("... " + std::to_string(ends.paths.size()) + " UAVs in all");
  legend.heading("Symbols");
  if (scene.plan) {
    if (flown)
      legend.dashed(colour::muted_text, "planned path", 1);
    else
      legend.line(colour::muted_text, "planned path");
    legend.marker(Marker::disc, colour::muted_text, "waypoint (one per step)");
  }
  if (flown) legend.line(colour::muted_text, "flown path (flight log)");
  legend.marker(Marker::ring, colour::muted_text, "start");
  legend.marker(Marker::square, colour::muted_text, "end");
  legend.draw(img, canvas.legend, view);

  Picture out;
  out.image = std::move(canvas.image);
  out.panels = std::move(canvas.panels);
  return out;
}

}  // namespace gs::render
