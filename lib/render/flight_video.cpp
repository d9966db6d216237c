// flight.mp4: the animation of flight.gif as an H.264 video, at a pace a person can follow.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "render/flight_frames.h"
#include "render/legend.h"
#include "render/moment.h"
#include "render/render.h"
#include "render/video.h"

namespace gs::render {

VideoPace video_pace(double duration, const RenderOptions& options) {
  // Round paces a viewer can take in ("2 min of mission per second"), the slowest that keeps the
  // video within the wanted length.
  static const std::array<double, 15> paces = {1, 2, 5, 10, 15, 20, 30, 60, 120, 180, 300, 600, 1200, 1800, 3600};
  const double longest = std::max(1.0, options.video_max_seconds);
  VideoPace p;
  p.mission_seconds_per_second = paces.back();
  for (double s : paces)
    if (duration / s <= longest) {
      p.mission_seconds_per_second = s;
      break;
    }
  p.fps = std::clamp(options.video_fps, 1, 60);
  const double video_seconds = std::max(0.0, duration) / p.mission_seconds_per_second;
  p.frames = static_cast<int>(std::ceil(video_seconds * p.fps)) + 1;
  p.hold_frames = p.fps * 2;
  const double s = p.mission_seconds_per_second;
  p.label = (s < 60 ? format_number(s) + " s" : format_number(s / 60) + " min") + " of mission per second";
  return p;
}

int render_video(const Scene& scene, const RenderOptions& options, const visibility::DetectionSets& sets,
                 const std::string& path, const std::string& label) {
  const Tracks tracks = scene_tracks(scene);
  const VideoPace pace = video_pace(tracks.end - tracks.start, options);
  const FlightFrames f =
      make_flight_frames(scene, options, std::clamp(options.video_max_side, 300, 1920), pace.label);
  // Mission time of frame k: start + k × pace / fps, the last one at the end exactly.
  std::vector<double> times;
  for (int k = 0; k < pace.frames; ++k)
    times.push_back(std::min(f.tracks.end, f.tracks.start + k * pace.mission_seconds_per_second / pace.fps));
  VideoEncoder encoder(path, label, f.background.size(), pace.fps);
  cv::Mat last;
  replay_at_times(sets, f.tracks, times, [&](double time, const visibility::ContaminationReplay& replay) {
    last = draw_flight_frame(f, replay, time, options);
    encoder.add_frame(last);
  });
  for (int k = 0; k < pace.hold_frames && !last.empty(); ++k) encoder.add_frame(last);  // hold the end
  encoder.finish();
  return encoder.frames();
}

}  // namespace gs::render
