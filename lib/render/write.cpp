// write_pictures: every picture the inputs allow, into one folder.
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/output.h"
#include "core/raster_io.h"
#include "render/render.h"
#include "render/svg.h"
#include "render/tracks.h"
#include "visibility/detection.h"

namespace gs::render {

std::vector<std::string> write_pictures(const Scene& scene, const RenderOptions& options, bool animation,
                                        const std::string& folder,
                                        const std::function<void(const std::string&)>& log) {
  if (!scene.terrain) throw Error("render: no map");
  const bool motion = scene.plan || (scene.flight && !scene.flight->empty());
  if (animation && !motion) throw Error("render: the animation needs a plan or a flight log");
  // Everything is drawn first, so that bad data (a UAV off the map, say) leaves no partial output.
  struct Still {
    std::string name;
    Picture picture;
    std::string svg;  // its vector form, when it has one
  };
  std::vector<Still> stills;
  // Pictures of lines and symbols also get an SVG, recorded while they are drawn (render/svg.h).
  // The stills take about as long as the animation's frames on Freiburg (both replay the flight).
  const size_t still_count = 1 + (scene.sweep ? 1 : 0) + (scene.poses ? 1 : 0) + (motion ? 3 : 0);
  const ProgressSink stills_progress = progress_part(options.progress, 0, animation ? 0.5 : 1);
  auto add = [&](std::string name, bool vector, const std::function<Picture()>& draw) {
    Still s{std::move(name), {}, {}};
    if (vector && options.svg) {
      const svg::Recording recording;
      s.picture = draw();
      s.svg = recording.document(s.picture.image);
    } else {
      s.picture = draw();
    }
    stills.push_back(std::move(s));
    report_progress(stills_progress, stills.size(), still_count);
  };
  add("map.png", true, [&] { return render_map(scene, options); });
  if (scene.sweep) add("sweep.png", true, [&] { return render_sweep(scene, options); });
  std::unique_ptr<visibility::DetectionSets> sets;
  if (scene.poses || motion) sets = std::make_unique<visibility::DetectionSets>(*scene.terrain, scene.mission);
  if (scene.poses) add("poses.png", true, [&] { return render_poses(scene, options, *sets); });
  if (motion) {
    add("trajectories.png", true, [&] { return render_trajectories(scene, options); });
    add("trajectories-per-uav.png", true, [&] { return render_trajectory_panels(scene, options); });
    add("contamination.png", false, [&] { return render_contamination(scene, options, *sets); });
  }
  int frames = 0;
  RenderOptions animation_options = options;
  animation_options.progress = progress_part(options.progress, 0.5, 1);
  const std::string gif = animation ? render_animation(scene, animation_options, *sets, &frames) : std::string();

  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error(folder, "cannot create the output folder: " + ec.message());
  // The video streams into its temporary file; it replaces flight.mp4 only with the others.
  const bool video = options.video && motion;
  const std::filesystem::path mp4 = std::filesystem::path(folder) / "flight.mp4";
  std::unique_ptr<AtomicFile> video_file;
  int video_frames = 0;
  if (video) {
    video_file = std::make_unique<AtomicFile>(mp4);
    video_frames = render_video(scene, options, *sets, video_file->temporary().string(), mp4.string());
  }
  std::vector<std::string> written;
  auto note = [&](const std::string& name, const std::string& what) {
    written.push_back((std::filesystem::path(folder) / name).string());
    if (log) log("wrote " + written.back() + " (" + what + ")");
  };
  for (const Still& s : stills) {
    write_png((std::filesystem::path(folder) / s.name).string(), s.picture.image);
    const Picture& p = s.picture;
    note(s.name, std::to_string(p.image.cols) + " x " + std::to_string(p.image.rows) + " px, " +
                     std::to_string(p.panels.size()) + (p.panels.size() == 1 ? " panel" : " panels"));
    if (s.svg.empty()) continue;
    const std::string name = std::filesystem::path(s.name).replace_extension(".svg").string();
    write_file_atomically((std::filesystem::path(folder) / name).string(), s.svg);
    note(name, std::to_string(s.svg.size() / 1024) + " KiB");
  }
  if (animation) {
    write_file_atomically((std::filesystem::path(folder) / "flight.gif").string(), gif);
    note("flight.gif", std::to_string(frames) + " frames, " + std::to_string(gif.size() / 1024) + " KiB");
  }
  if (video) {
    video_file->commit();
    const Tracks tracks = scene_tracks(scene);
    const VideoPace pace = video_pace(tracks.end - tracks.start, options);
    note("flight.mp4", std::to_string(video_frames) + " frames at " + std::to_string(pace.fps) + " fps, " +
                           pace.label + ", " + std::to_string(std::filesystem::file_size(mp4) / 1024) + " KiB");
  }
  return written;
}

}  // namespace gs::render
