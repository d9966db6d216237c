#include "render/flight_frames.h"

#include <algorithm>
#include <cstdio>

#include "render/legend.h"
#include "render/moment.h"

namespace gs::render {

FlightFrames make_flight_frames(const Scene& scene, const RenderOptions& options, int max_side,
                                const std::string& pace) {
  FlightFrames f;
  f.tracks = scene_tracks(scene);
  f.pace = pace;
  const Terrain25D& t = *scene.terrain;
  const double duration = f.tracks.end - f.tracks.start;
  CanvasSpec spec;
  spec.max_side = max_side;
  spec.legend_width = 190;
  spec.title = "Flight: " + scene.caption();
  spec.subtitle = "from the " + f.tracks.source() + ", " + format_time(duration);
  Canvas canvas = make_canvas(t, spec);
  f.view = canvas.panels.front();
  draw_cells(canvas.image, f.view, base_map(t), 0.4, true);
  frame_panel(canvas.image, f.view, "");
  const int clock_h = pace.empty() ? 48 : 66;
  f.clock = cv::Rect(canvas.legend.x, canvas.legend.y, canvas.legend.width, clock_h);
  Legend legend;
  legend.swatch(mix(muted(colour::ground_mid, 0.4), colour::contaminated, 0.4), "contaminated");
  legend.swatch(mix(muted(colour::ground_mid, 0.4), colour::cleared, 0.4), "clear");
  const Tracks& tracks = f.tracks;
  const size_t listed = std::min<size_t>(tracks.paths.size(), 8);
  for (size_t i = 0; i < listed; ++i)
    legend.marker(Marker::disc, palette(tracks.uav[i]), "UAV " + std::to_string(tracks.uav[i]));
  if (tracks.paths.size() > listed)
    legend.note("... " + std::to_string(tracks.paths.size()) + " UAVs, colours as in trajectories.png");
  legend.line(colour::muted_text, "last " + format_time(options.tail_seconds) + " of path");
  legend.line(palette(0), "seen now: D(p)");
  legend.draw(canvas.image, {canvas.legend.x, canvas.legend.y + clock_h, canvas.legend.width,
                             canvas.legend.height - clock_h}, f.view);
  f.background = canvas.image;
  f.radius = std::clamp(f.view.rect.width / 90, 3, 6);
  return f;
}

cv::Mat draw_flight_frame(const FlightFrames& f, const visibility::ContaminationReplay& replay, double time,
                          const RenderOptions& options) {
  cv::Mat frame = f.background.clone();
  const Moment m = capture(replay, f.tracks, time);
  draw_moment(frame, f.view, m, f.tracks, time - options.tail_seconds, f.radius);
  const cv::Rect& clock = f.clock;
  draw_text(frame, "t = " + format_time(time - f.tracks.start), {clock.x + 6, clock.y + 18}, 0.55, colour::text, 1);
  char cleared[64];
  std::snprintf(cleared, sizeof cleared, "%.1f%% of E clear", 100 * m.cleared_fraction());
  draw_text(frame, cleared, {clock.x + 6, clock.y + 38}, 0.45, colour::text);
  if (!f.pace.empty()) draw_text(frame, f.pace, {clock.x + 6, clock.y + 56}, 0.4, colour::muted_text);
  return frame;
}

}  // namespace gs::render
