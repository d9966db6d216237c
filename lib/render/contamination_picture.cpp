// contamination.png: snapshots of the contamination replay (DESIGN §7) over the mission.
#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "render/legend.h"
#include "render/moment.h"
#include "render/render.h"

namespace gs::render {

Picture render_contamination(const Scene& scene, const RenderOptions& options, const visibility::DetectionSets& sets) {
  const Terrain25D& t = *scene.terrain;
  const Tracks tracks = scene_tracks(scene);
  const std::vector<double> times = snapshot_times(tracks, std::max(1, options.contamination_frames));
  std::vector<Moment> moments;
  size_t samples = 0;
  replay_at_times(sets, tracks, times, [&](double time, const visibility::ContaminationReplay& replay) {
    moments.push_back(capture(replay, tracks, time));
    samples = replay.samples();
  });
  if (moments.empty()) throw Error("render: nothing to replay");

  const Moment& last = moments.back();
  char sub[240];
  if (last.contaminated_cells == 0)
    std::snprintf(sub, sizeof sub, "replay of the %s, %zu samples; at the end every one of the %zu cells of E is clear",
                  tracks.source().c_str(), samples, last.free_cells);
  else
    std::snprintf(sub, sizeof sub, "replay of the %s, %zu samples; at the end %zu of %zu cells of E are contaminated",
                  tracks.source().c_str(), samples, last.contaminated_cells, last.free_cells);
  CanvasSpec spec;
  spec.max_side = options.max_side;
  spec.panels = static_cast<int>(moments.size());
  spec.panel_labels = true;
  spec.title = "Contamination over time: " + scene.caption();
  spec.subtitle = sub;
  Canvas canvas = make_canvas(t, spec);
  const cv::Mat base = base_map(t);
  const int radius = std::clamp(static_cast<int>(canvas.panels.front().rect.width / 80), 3, 6);
  Picture out;
  for (size_t k = 0; k < moments.size(); ++k) {
    const View& view = canvas.panels[k];
    draw_cells(canvas.image, view, base, 0.4, true);
    draw_moment(canvas.image, view, moments[k], tracks, tracks.start, radius);
    char label[120];
    std::snprintf(label, sizeof label, "t = %s: %.1f%% cleared", format_time(moments[k].t).c_str(),
                  100 * moments[k].cleared_fraction());
    frame_panel(canvas.image, view, label);
    out.panel_times.push_back(moments[k].t);
  }

  Legend legend;
  legend.heading("Free space E");
  legend.swatch(mix(muted(colour::ground_mid, 0.4), colour::contaminated, 0.4), "contaminated");
  legend.swatch(mix(muted(colour::ground_mid, 0.4), colour::cleared, 0.4), "clear");
  legend.heading("UAVs");
  const size_t listed = std::min<size_t>(tracks.paths.size(), 8);
  for (size_t i = 0; i < listed; ++i)
    legend.marker(Marker::disc, palette(tracks.uav[i]), "UAV " + std::to_string(tracks.uav[i]));
  if (tracks.paths.size() > listed) legend.note("... " + std::to_string(tracks.paths.size()) + " UAVs in all");
  legend.line(colour::muted_text, "path so far");
  legend.line(palette(0), "seen now: footprint D(p)");
  legend.note("a cell is clear once seen and stays clear until an unseen path joins it to contaminated space");
  legend.draw(canvas.image, canvas.legend, canvas.panels.front());

  out.image = std::move(canvas.image);
  out.panels = std::move(canvas.panels);
  return out;
}

}  // namespace gs::render
