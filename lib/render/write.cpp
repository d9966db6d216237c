// write_pictures: every picture the inputs allow, into one folder.
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/output.h"
#include "core/raster_io.h"
#include "render/render.h"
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
  };
  std::vector<Still> stills;
  // The stills take about as long as the animation's frames on Freiburg (both replay the flight).
  const size_t still_count = 1 + (scene.sweep ? 1 : 0) + (scene.poses ? 1 : 0) + (motion ? 2 : 0);
  const ProgressSink stills_progress = progress_part(options.progress, 0, animation ? 0.5 : 1);
  auto add = [&](const char* name, Picture picture) {
    stills.push_back({name, std::move(picture)});
    report_progress(stills_progress, stills.size(), still_count);
  };
  add("map.png", render_map(scene, options));
  if (scene.sweep) add("sweep.png", render_sweep(scene, options));
  std::unique_ptr<visibility::DetectionSets> sets;
  if (scene.poses || motion) sets = std::make_unique<visibility::DetectionSets>(*scene.terrain, scene.mission);
  if (scene.poses) add("poses.png", render_poses(scene, options, *sets));
  if (motion) {
    add("trajectories.png", render_trajectories(scene, options));
    add("contamination.png", render_contamination(scene, options, *sets));
  }
  int frames = 0;
  RenderOptions animation_options = options;
  animation_options.progress = progress_part(options.progress, 0.5, 1);
  const std::string gif = animation ? render_animation(scene, animation_options, *sets, &frames) : std::string();

  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error(folder, "cannot create the output folder: " + ec.message());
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
  }
  if (animation) {
    write_file_atomically((std::filesystem::path(folder) / "flight.gif").string(), gif);
    note("flight.gif", std::to_string(frames) + " frames, " + std::to_string(gif.size() / 1024) + " KiB");
  }
  return written;
}

}  // namespace gs::render
