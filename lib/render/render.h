#pragma once
// gs-render: pictures of each stage's output over the map (docs/render.md).
//
// Every picture is built from a Scene, the in-memory form of whatever files were given, and comes
// back as a Picture: the image plus the View of each of its panels, so that a caller (or a test)
// can tell where a world point was drawn. Nothing here writes files except write_pictures.
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/formats.h"
#include "core/mission.h"
#include "core/progress.h"
#include "core/raster.h"
#include "render/canvas.h"

namespace gs::visibility {
class DetectionSets;
}

namespace gs::render {

struct Scene {
  const Terrain25D* terrain = nullptr;  // required
  std::string map_name;
  Mission mission;                      // sensor model for footprints
  const PolygonWithHoles* polygon = nullptr;
  const SimplePolygon* simple = nullptr;
  const SweepPlan* sweep = nullptr;
  const PoseSet* poses = nullptr;
  const Plan* plan = nullptr;
  const std::vector<FlightSample>* flight = nullptr;  // flight log rows, any order
  const FlightSummary* summary = nullptr;             // flight.json of gs-fly: Table I in the report

  // Team size from the plan, else the poses, else the flight log, else the sweep's estimate;
  // 0 when unknown.
  int team_size() const;
  // "corridor · 3 UAVs" (the parts that are known).
  std::string caption() const;
};

struct RenderOptions {
  int max_side = 1200;             // longest side of a still picture
  int sweep_panels = 9;            // small multiples in sweep.png (6–12 read well)
  int pose_panels = 6;             // steps shown in poses.png
  int contamination_frames = 9;    // snapshots in contamination.png
  int animation_max_side = 800;    // longest side of a flight.gif frame
  int animation_max_frames = 300;
  int animation_delay_cs = 10;     // hundredths of a second between GIF frames
  double tail_seconds = 30;        // trajectory tail length in the animation
  int report_max_frames = 300;     // time steps of report.html's slider
  // flight.mp4 (write_pictures writes it when `video` is set and the scene has motion).
  bool video = false;
  int video_max_side = 960;        // longest side of a video frame
  int video_fps = 15;
  double video_max_seconds = 100;  // the pace is the slowest round one that keeps the video this short
  // An SVG beside each picture that is mostly lines and symbols (map, sweep, poses, trajectories).
  bool svg = true;
  // write_pictures tells it how far it has got: each still picture, then each animation frame
  // (core/progress.h). No effect on the pictures.
  ProgressSink progress;
};

// How the video plays the mission.
struct VideoPace {
  double mission_seconds_per_second = 1;
  int fps = 15;
  int frames = 1;       // frames over the mission, first and last instant included
  int hold_frames = 0;  // the last frame repeated after them
  std::string label;    // "2 min of mission per second"
};
VideoPace video_pace(double mission_seconds, const RenderOptions& options);

struct Picture {
  cv::Mat image;             // CV_8UC3 (BGR)
  std::vector<View> panels;  // where each panel's map is drawn
  std::vector<int> panel_steps;     // the step (0-based) or frame each panel shows, when relevant
  std::vector<double> panel_times;  // seconds, for time snapshots
};

// Steps 0..count−1 picked evenly, first and last included, at most `wanted`.
std::vector<int> pick_steps(int count, int wanted);

// map.png: hill-shaded terrain, E tinted, classes; the polygon's rings and holes and the simplified
// rings with their bridges when given.
Picture render_map(const Scene& scene, const RenderOptions& options);
// sweep.png: requires scene.sweep. One panel per chosen step: the lines of that step, the earlier
// lines faintly, all coloured by step; cleared space shaded green when it can be derived.
Picture render_sweep(const Scene& scene, const RenderOptions& options);
// poses.png: requires scene.poses. Poses of a few steps with their detection footprints D(p).
Picture render_poses(const Scene& scene, const RenderOptions& options, const visibility::DetectionSets& sets);
// trajectories.png: requires scene.plan or scene.flight. One colour per UAV.
Picture render_trajectories(const Scene& scene, const RenderOptions& options);
// contamination.png: requires scene.plan or scene.flight. Snapshots of cleared / contaminated
// space over time.
Picture render_contamination(const Scene& scene, const RenderOptions& options,
                             const visibility::DetectionSets& sets);
// trajectories-per-uav.png: requires scene.plan or scene.flight. Small multiples, one panel per
// UAV (a few UAVs per panel on teams of more than 48), the others' paths in grey.
Picture render_trajectory_panels(const Scene& scene, const RenderOptions& options);
// flight.gif: requires scene.plan or scene.flight. The encoded GIF89a file.
std::string render_animation(const Scene& scene, const RenderOptions& options,
                             const visibility::DetectionSets& sets, int* frames_out = nullptr);

// flight.mp4: requires scene.plan or scene.flight. Encodes the animation at video_pace into `path`
// through ffmpeg (render/video.h); errors name `label`. Returns the number of frames.
int render_video(const Scene& scene, const RenderOptions& options, const visibility::DetectionSets& sets,
                 const std::string& path, const std::string& label);

// Draws every picture the scene's inputs allow, then, only when all of them succeeded, writes them
// into `folder` (created if missing), calling `log(line)` once per file. Returns the paths written.
std::vector<std::string> write_pictures(const Scene& scene, const RenderOptions& options, bool animation,
                                        const std::string& folder,
                                        const std::function<void(const std::string&)>& log);

}  // namespace gs::render
