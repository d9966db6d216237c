// flight.gif: the mission as an animation — contamination, UAVs, footprints and trails.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "render/gif.h"
#include "render/legend.h"
#include "render/moment.h"
#include "render/render.h"

namespace gs::render {

namespace {

// Palette: the exact colours of markers and text, then a median cut of the map as it appears
// under each overlay.
std::vector<Colour> animation_palette(const cv::Mat& background, const View& view, const Tracks& tracks) {
  std::vector<Colour> reserved = {colour::background, colour::outline, colour::text, colour::muted_text,
                                  colour::panel_frame};
  const size_t uavs = std::min<size_t>(tracks.paths.size(), 24);
  for (size_t i = 0; i < uavs; ++i) reserved.push_back(palette(tracks.uav[i]));
  std::vector<Colour> samples;
  const cv::Rect r = view.rect;
  for (int y = 0; y < background.rows; y += 2)
    for (int x = (y / 2) % 2; x < background.cols; x += 2) {
      const Colour p = background.at<Colour>(y, x);
      samples.push_back(p);
      if (!r.contains({x, y})) continue;
      const Colour dirty = mix(p, colour::contaminated, 0.4), clear = mix(p, colour::cleared, 0.4);
      samples.push_back(dirty);
      samples.push_back(clear);
      if ((x + y) % 3 == 0)
        for (size_t i = 0; i < uavs; ++i) {
          samples.push_back(mix(clear, palette(tracks.uav[i]), 0.12));
          samples.push_back(mix(dirty, palette(tracks.uav[i]), 0.12));
        }
    }
  std::vector<Colour> out = reserved;
  for (const Colour& c : gif::median_cut(samples, 256 - static_cast<int>(reserved.size()))) out.push_back(c);
  return out;
}

}  // namespace

std::string render_animation(const Scene& scene, const RenderOptions& options, const visibility::DetectionSets& sets,
                             int* frames_out) {
  const Terrain25D& t = *scene.terrain;
  const Tracks tracks = scene_tracks(scene);
  const double duration = tracks.end - tracks.start;
  const int max_frames = std::clamp(options.animation_max_frames, 1, 300);
  // One frame per 0.1 s of mission at most, and one left for holding the end.
  const int frames =
      duration > 0 ? std::clamp(static_cast<int>(duration / 0.1) + 1, 1, std::max(1, max_frames - 1)) : 1;
  const std::vector<double> times = snapshot_times(tracks, frames);

  CanvasSpec spec;
  spec.max_side = std::clamp(options.animation_max_side, 300, 800);
  spec.legend_width = 190;
  spec.title = "Flight: " + scene.caption();
  spec.subtitle = "from the " + tracks.source() + ", " + format_time(duration);
  Canvas canvas = make_canvas(t, spec);
  const View& view = canvas.panels.front();
  draw_cells(canvas.image, view, base_map(t), 0.4, true);
  frame_panel(canvas.image, view, "");
  const int clock_h = 48;
  const cv::Rect clock(canvas.legend.x, canvas.legend.y, canvas.legend.width, clock_h);
  Legend legend;
  legend.swatch(mix(muted(colour::ground_mid, 0.4), colour::contaminated, 0.4), "contaminated");
  legend.swatch(mix(muted(colour::ground_mid, 0.4), colour::cleared, 0.4), "clear");
  const size_t listed = std::min<size_t>(tracks.paths.size(), 8);
  for (size_t i = 0; i < listed; ++i)
    legend.marker(Marker::disc, palette(tracks.uav[i]), "UAV " + std::to_string(tracks.uav[i]));
  if (tracks.paths.size() > listed) legend.note("... " + std::to_string(tracks.paths.size()) + " UAVs");
  legend.line(colour::muted_text, "last " + format_time(options.tail_seconds) + " of path");
  legend.line(palette(0), "seen now: D(p)");
  legend.draw(canvas.image, {canvas.legend.x, canvas.legend.y + clock_h, canvas.legend.width,
                             canvas.legend.height - clock_h}, view);
  const cv::Mat background = canvas.image;

  const gif::Quantizer quantizer(animation_palette(background, view, tracks));
  gif::Encoder encoder(background.cols, background.rows, quantizer.palette());
  const int radius = std::clamp(view.rect.width / 90, 3, 6);
  const int delay = std::clamp(options.animation_delay_cs, 2, 500);
  cv::Mat last;
  replay_at_times(sets, tracks, times, [&](double time, const visibility::ContaminationReplay& replay) {
    cv::Mat frame = background.clone();
    const Moment m = capture(replay, tracks, time);
    draw_moment(frame, view, m, tracks, time - options.tail_seconds, radius);
    draw_text(frame, "t = " + format_time(time - tracks.start), {clock.x + 6, clock.y + 18}, 0.55, colour::text, 1);
    char cleared[64];
    std::snprintf(cleared, sizeof cleared, "%.1f%% of E clear", 100 * m.cleared_fraction());
    draw_text(frame, cleared, {clock.x + 6, clock.y + 38}, 0.45, colour::text);
    last = quantizer.apply(frame);
    encoder.add_frame(last, delay);
    report_progress(options.progress, static_cast<size_t>(encoder.frames()), times.size());
  });
  if (!last.empty()) encoder.add_frame(last, 200);  // hold the end for two seconds
  if (frames_out) *frames_out = encoder.frames();
  return encoder.finish();
}

}  // namespace gs::render
