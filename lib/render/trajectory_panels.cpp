// trajectories-per-uav.png: small multiples, one panel per UAV (or per few UAVs on a very large
// team), so that each path can be followed on its own however many UAVs there are.
#include <algorithm>
#include <cmath>

#include "render/legend.h"
#include "render/render.h"
#include "render/tracks.h"

namespace gs::render {

namespace {

// More panels than this would be too small to read at the picture's size; UAVs then share panels.
constexpr size_t kMostPanels = 48;
// The other UAVs' paths: context only, lighter than any UAV colour and the panel frames.
const Colour kOthers = rgb(200, 200, 200);

}  // namespace

Picture render_trajectory_panels(const Scene& scene, const RenderOptions& options) {
  const PlannedAndFlown tracks = planned_and_flown(scene, "trajectories-per-uav.png");
  const Tracks &planned = tracks.planned, &ends = tracks.shown();
  const bool flown = tracks.flown;
  const Terrain25D& t = *scene.terrain;
  const size_t n = ends.paths.size();
  const size_t per_panel = (n + kMostPanels - 1) / kMostPanels;
  const size_t panels = (n + per_panel - 1) / per_panel;

  CanvasSpec spec;
  spec.panels = static_cast<int>(panels);
  spec.panel_labels = true;
  spec.legend_width = 200;
  // Many panels need a bigger picture to stay legible; never below the still size.
  spec.max_side = std::max(options.max_side, panels > 12 ? options.max_side * 3 / 2 : options.max_side);
  spec.title = "Trajectories per UAV: " + scene.caption();
  spec.subtitle = std::string(flown ? "flown path" : "planned path") +
                  (scene.plan ? " with its waypoints (one per step)" : "") + "; the other UAVs' paths in grey";
  Canvas canvas = make_canvas(t, spec);
  cv::Mat& img = canvas.image;
  const cv::Mat base = base_map(t);
  const int dot = std::clamp(static_cast<int>(canvas.panels.front().rect.width / 110), 1, 3);

  // The planned waypoints of each UAV, by UAV id.
  auto waypoints_of = [&](int uav) -> const visibility::Trajectory* {
    for (size_t i = 0; i < planned.paths.size(); ++i)
      if (planned.uav[i] == uav) return &planned.paths[i];
    return nullptr;
  };
  for (size_t k = 0; k < panels; ++k) {
    const View& view = canvas.panels[k];
    draw_cells(img, view, base, 0.55);
    const size_t first = k * per_panel, last = std::min(n, first + per_panel);
    for (size_t i = 0; i < n; ++i)
      if (i < first || i >= last) draw_polyline(img, view, points_of(ends.paths[i]), kOthers, 1);
    std::string caption;
    for (size_t i = first; i < last; ++i) {
      const Colour c = palette(ends.uav[i]);
      draw_polyline(img, view, points_of(ends.paths[i]), colour::background, 4);
      draw_polyline(img, view, points_of(ends.paths[i]), c, 2);
      if (const visibility::Trajectory* w = waypoints_of(ends.uav[i]))
        for (const auto& q : *w) draw_marker(img, view, q.x, q.y, Marker::disc, c, dot);
      draw_marker(img, view, ends.paths[i].front().x, ends.paths[i].front().y, Marker::ring, c, 5);
      draw_marker(img, view, ends.paths[i].back().x, ends.paths[i].back().y, Marker::square, c, 4);
      caption += (caption.empty() ? "UAV " : ", ") + std::to_string(ends.uav[i]);
    }
    if (last - first == 1) caption += ": " + format_number(path_length(ends.paths[first]), 4) + " m";
    frame_panel(img, view, "");
    // Colour swatches before the caption tie the panel to the UAVs' colours in the other pictures.
    const cv::Rect& r = view.rect;
    int x = r.x;
    for (size_t i = first; i < last; ++i, x += 14) fill_rect(img, {x, r.y - 17, 11, 11}, palette(ends.uav[i]));
    const double size = std::clamp(0.45 * (r.x + r.width - x - 3) / std::max(1, text_width(caption, 0.45)), 0.3, 0.45);
    draw_text(img, caption, {x + 3, r.y - 7}, size, colour::text);
  }

  Legend legend;
  legend.heading("Symbols");
  legend.line(colour::muted_text, flown ? "flown path (flight log)" : "planned path");
  if (scene.plan) legend.marker(Marker::disc, colour::muted_text, "waypoint (one per step)");
  legend.marker(Marker::ring, colour::muted_text, "start");
  legend.marker(Marker::square, colour::muted_text, "end");
  legend.line(kOthers, "the other UAVs", 1);
  legend.note("Colours as in trajectories.png and the animation.");
  legend.draw(img, canvas.legend, canvas.panels.front());

  Picture out;
  out.image = std::move(canvas.image);
  out.panels = std::move(canvas.panels);
  return out;
}

}  // namespace gs::render
