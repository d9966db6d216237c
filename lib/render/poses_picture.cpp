// poses.png: the UAV poses of a few steps with their detection footprints D(p).
#include <algorithm>

#include "core/error.h"
#include "render/legend.h"
#include "render/render.h"
#include "visibility/detection.h"

namespace gs::render {

Picture render_poses(const Scene& scene, const RenderOptions& options, const visibility::DetectionSets& sets) {
  if (!scene.poses) throw Error("render: poses.png needs --poses");
  const Terrain25D& t = *scene.terrain;
  const PoseSet& poses = *scene.poses;
  const std::vector<int> steps = pick_steps(static_cast<int>(poses.steps.size()), options.pose_panels);
  if (steps.empty()) throw Error("render: the poses file has no steps");
  const bool lines = scene.sweep && scene.sweep->steps.size() == poses.steps.size();

  CanvasSpec spec;
  spec.max_side = options.max_side;
  spec.panels = static_cast<int>(steps.size());
  spec.panel_labels = true;
  spec.title = "Poses and detection footprints: " + scene.caption();
  spec.subtitle = std::to_string(poses.steps.size()) + " steps, " + std::to_string(steps.size()) +
                  " shown   sensor range " + format_number(sets.sensor().sensor_range) + " m, flight height " +
                  format_number(sets.sensor().flight_height) + " m, target height " +
                  format_number(sets.sensor().target_height) + " m";
  Canvas canvas = make_canvas(t, spec);
  const cv::Mat base = base_map(t);
  cv::Mat mask(t.height.rows, t.height.cols, CV_8U, cv::Scalar(0));
  size_t most = 0;

  for (size_t k = 0; k < steps.size(); ++k) {
    const View& view = canvas.panels[k];
    const int step = steps[k];
    const PoseStep& ps = poses.steps[static_cast<size_t>(step)];
    most = std::max(most, ps.poses.size());
    draw_cells(canvas.image, view, base, 0.45);
    for (size_t i = 0; i < ps.poses.size(); ++i) {
      const Point3& p = ps.poses[i].position;
      if (!t.height.inside(t.geo.cell_of(p.x, p.y))) continue;  // drawn as a marker only
      const visibility::DetectionSet& d = sets.at_position(p.x, p.y);
      d.for_each([&](Cell c) { mask.at<uint8_t>(c.row, c.col) = 255; });
      tint_cells(canvas.image, view, mask, palette(static_cast<int>(i)), 0.35, 1);
      d.for_each([&](Cell c) { mask.at<uint8_t>(c.row, c.col) = 0; });
    }
    if (lines)
      for (const SweepLine& l : scene.sweep->steps[static_cast<size_t>(step)].lines)
        draw_polyline(canvas.image, view, l.points, colour::current_line, 2);
    for (size_t i = 0; i < ps.poses.size(); ++i)
      draw_marker(canvas.image, view, ps.poses[i].position.x, ps.poses[i].position.y, Marker::disc,
                  palette(static_cast<int>(i)), 5);
    frame_panel(canvas.image, view,
                "step " + std::to_string(step + 1) + "/" + std::to_string(poses.steps.size()) + ": " +
                    std::to_string(ps.poses.size()) + " poses");
  }

  Legend legend;
  legend.heading("Poses");
  const size_t listed = std::min<size_t>(most, 8);
  for (size_t i = 0; i < listed; ++i)
    legend.marker(Marker::disc, palette(static_cast<int>(i)), "pose " + std::to_string(i + 1) + " of the step");
  if (most > listed) legend.note("... up to " + std::to_string(most) + " poses per step");
  legend.swatch(mix(colour::background, palette(0), 0.35), "detection footprint D(p), pose colour");
  if (lines) legend.line(colour::current_line, "sweep lines of the step");
  legend.heading("Map");
  const ClassCounts n = count_classes(t);
  legend.swatch(mix(colour::ground_mid, colour::background, 0.45), "free space E");
  if (n.wall) legend.swatch(mix(colour::wall, colour::background, 0.45), "wall");
  if (n.obstacle) legend.swatch(mix(colour::obstacle, colour::background, 0.45), "obstacle");
  if (n.vegetation) legend.swatch(mix(colour::vegetation, colour::background, 0.45), "vegetation");
  if (n.outside) legend.swatch(mix(colour::outside, colour::background, 0.45), "traversable, not in E");
  legend.draw(canvas.image, canvas.legend, canvas.panels.front());

  Picture out;
  out.image = std::move(canvas.image);
  out.panels = std::move(canvas.panels);
  out.panel_steps = steps;
  return out;
}

}  // namespace gs::render
