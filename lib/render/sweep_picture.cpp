// sweep.png: the sweep lines L(t) at chosen steps, coloured by step, cleared space shaded.
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/legend.h"
#include "render/render.h"
#include "render/sweep_regions.h"

namespace gs::render {

namespace {

double step_fraction(int step, int count) { return count > 1 ? static_cast<double>(step) / (count - 1) : 1.0; }

}  // namespace

Picture render_sweep(const Scene& scene, const RenderOptions& options) {
  if (!scene.sweep) throw Error("render: sweep.png needs --sweep");
  const Terrain25D& t = *scene.terrain;
  const SweepPlan& sweep = *scene.sweep;
  const int count = static_cast<int>(sweep.steps.size());
  const std::vector<int> steps = pick_steps(count, options.sweep_panels);
  if (steps.empty()) throw Error("render: the sweep has no steps");

  CanvasSpec spec;
  spec.max_side = options.max_side;
  spec.panels = static_cast<int>(steps.size());
  spec.panel_labels = true;
  spec.title = "Sweep: " + scene.caption();
  spec.subtitle = sweep.method + " sweep, " + std::to_string(sweep.events.size()) + " splits, " +
                  std::to_string(count) + " steps   cost " + format_number(sweep.cost_2d, 4) + " (2D), " +
                  format_number(sweep.cost_adapted, 4) + " with bridge guards";
  Canvas canvas = make_canvas(t, spec);
  const cv::Mat base = base_map(t);
  SweepRegions regions(scene, scene.mission.delta());

  // Earlier lines are drawn for at most this many steps per panel, evenly thinned.
  const int trail_every = std::max(1, count / 60);
  for (size_t k = 0; k < steps.size(); ++k) {
    const View& view = canvas.panels[k];
    const int step = steps[k];
    const SweepStep& st = sweep.steps[static_cast<size_t>(step)];
    draw_cells(canvas.image, view, base, 0.4, true);
    const SweepRegions::State state = regions.at(step);
    tint_cells(canvas.image, view, state.contaminated, colour::contaminated, 0.22);
    tint_cells(canvas.image, view, state.cleared, colour::cleared, 0.5);
    if (scene.simple) {
      draw_polyline(canvas.image, view, scene.simple->simplified.outer, colour::muted_text, 1, true);
      for (const Ring& h : scene.simple->simplified.holes) draw_polyline(canvas.image, view, h, colour::muted_text, 1, true);
      for (const Bridge& b : scene.simple->bridges) draw_dashed(canvas.image, view, {b.from, b.to}, colour::bridge, 2);
    }
    for (int s = 0; s < step; s += trail_every)
      for (const SweepLine& l : sweep.steps[static_cast<size_t>(s)].lines)
        draw_polyline(canvas.image, view, l.points, ramp(step_fraction(s, count)), 1);
    double cost = 0;
    for (const SweepLine& l : st.lines) {
      cost += l.cost;
      draw_polyline(canvas.image, view, l.points, colour::outline, 5);
      draw_polyline(canvas.image, view, l.points, ramp(step_fraction(step, count)), 3);
    }
    if (st.event >= 0 && st.event < static_cast<int>(sweep.events.size())) {
      const Point2& p = sweep.events[static_cast<size_t>(st.event)].split_point;
      draw_marker(canvas.image, view, p.x(), p.y(), Marker::cross, colour::contaminated, 5);
    }
    frame_panel(canvas.image, view,
                "step " + std::to_string(step + 1) + "/" + std::to_string(count) + ": " +
                    std::to_string(st.lines.size()) + (st.lines.size() == 1 ? " line" : " lines") + ", cost " +
                    format_number(cost, 3));
  }

  Legend legend;
  legend.heading("Sweep lines");
  legend.ramp(ramp, "step", "1", std::to_string(count));
  legend.line(ramp(0.5), "lines of the step shown", 3);
  legend.line(ramp(0.2), "earlier lines", 1);
  legend.marker(Marker::cross, colour::contaminated, "split point of the step's event");
  if (regions.available()) {
    legend.swatch(mix(muted(colour::ground_mid, 0.4), colour::cleared, 0.5), "cleared (swept over)");
    legend.swatch(mix(muted(colour::ground_mid, 0.4), colour::contaminated, 0.22), "contaminated");
    legend.note(std::string("regions of ") + regions.domain_name() +
                " cut by the lines; bridges count as walls as in the 2D sweep");
  }
  if (scene.simple) {
    legend.line(colour::muted_text, "simplified polygon", 1);
    if (!scene.simple->bridges.empty()) legend.dashed(colour::bridge, "bridge", 2);
  }
  legend.note("cost: sum of |l| / (2 sensor range) over the lines");
  legend.draw(canvas.image, canvas.legend, canvas.panels.front());

  Picture out;
  out.image = std::move(canvas.image);
  out.panels = std::move(canvas.panels);
  out.panel_steps = steps;
  return out;
}

}  // namespace gs::render
