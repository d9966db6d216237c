// flight.gif: the mission as an animation — contamination, UAVs, footprints and trails.
#include <algorithm>

#include "core/error.h"
#include "render/gif.h"
#include "render/flight_frames.h"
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
  const FlightFrames f = make_flight_frames(scene, options, std::clamp(options.animation_max_side, 300, 800), "");
  const Tracks& tracks = f.tracks;
  const double duration = tracks.end - tracks.start;
  const int max_frames = std::clamp(options.animation_max_frames, 1, 300);
  // One frame per 0.1 s of mission at most, and one left for holding the end.
  const int frames =
      duration > 0 ? std::clamp(static_cast<int>(duration / 0.1) + 1, 1, std::max(1, max_frames - 1)) : 1;
  const std::vector<double> times = snapshot_times(tracks, frames);

  const gif::Quantizer quantizer(animation_palette(f.background, f.view, tracks));
  gif::Encoder encoder(f.background.cols, f.background.rows, quantizer.palette());
  const int delay = std::clamp(options.animation_delay_cs, 2, 500);
  cv::Mat last;
  replay_at_times(sets, tracks, times, [&](double time, const visibility::ContaminationReplay& replay) {
    last = quantizer.apply(draw_flight_frame(f, replay, time, options));
    encoder.add_frame(last, delay);
    report_progress(options.progress, static_cast<size_t>(encoder.frames()), times.size());
  });
  if (!last.empty()) encoder.add_frame(last, 200);  // hold the end for two seconds
  if (frames_out) *frames_out = encoder.frames();
  return encoder.finish();
}

}  // namespace gs::render
