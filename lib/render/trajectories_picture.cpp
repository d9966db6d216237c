// trajectories.png: each UAV's planned waypoints and, when given, its flown path, every UAV in its
// own colour, labelled with its id at its end, and a key that lists every UAV.
#include <algorithm>
#include <cmath>

#include "render/legend.h"
#include "render/render.h"
#include "render/tracks.h"

namespace gs::render {

namespace {

// Above this many UAVs the overview leaves out what clutters it (planned paths under the flown
// ones, one waypoint dot per step): trajectories-per-uav.png shows those per UAV.
constexpr size_t kDetailedTeam = 12;
constexpr int kKeyRow = 17, kKeyColumn = 118, kKeyHeading = 26;
constexpr double kLabelSize = 0.38;

struct KeyEntry {
  Colour colour;
  std::string label;
};

// Columns of the UAV key so that `entries` rows fit in `height` pixels.
int key_columns(size_t entries, int height) {
  const size_t rows = static_cast<size_t>(std::max(1, (height - kKeyHeading) / kKeyRow));
  return static_cast<int>(std::max<size_t>(1, (entries + rows - 1) / rows));
}

// The key, column by column from the top of `area`; returns the height used.
int draw_key(cv::Mat& img, const cv::Rect& area, const std::vector<KeyEntry>& entries, int columns,
             const std::string& heading) {
  const int x0 = area.x + 6;
  draw_text(img, heading, {x0, area.y + 20}, 0.5, colour::text, 1);
  const int rows = static_cast<int>((entries.size() + static_cast<size_t>(columns) - 1) / static_cast<size_t>(columns));
  for (size_t i = 0; i < entries.size(); ++i) {
    const int col = static_cast<int>(i) / rows, row = static_cast<int>(i) % rows;
    const int x = x0 + col * kKeyColumn, y = area.y + kKeyHeading + row * kKeyRow;
    draw_segment(img, {x, y + 8}, {x + 18, y + 8}, entries[i].colour, 4);
    draw_text(img, entries[i].label, {x + 24, y + 12}, 0.4, colour::text);
  }
  return kKeyHeading + rows * kKeyRow + 6;
}

// Places each label at its anchor, moved down past labels already placed so none overlap.
void draw_labels(cv::Mat& img, const View& view, const std::vector<Point2>& anchors,
                 const std::vector<std::string>& texts) {
  std::vector<cv::Rect> placed;
  for (size_t i = 0; i < anchors.size(); ++i) {
    const cv::Point2d p = view.pixel(anchors[i]);
    const int w = text_width(texts[i], kLabelSize, 1) + 4, h = 12;
    cv::Rect box(static_cast<int>(p.x) + 7, static_cast<int>(p.y) - h - 2, w, h);
    box.x = std::min(box.x, view.rect.x + view.rect.width - w);
    for (int tries = 0; tries < 8; ++tries) {
      const bool clash = std::any_of(placed.begin(), placed.end(), [&](const cv::Rect& r) { return (r & box).area() > 0; });
      if (!clash) break;
      box.y += h;
    }
    box.y = std::clamp(box.y, view.rect.y, view.rect.y + view.rect.height - h);
    placed.push_back(box);
    // A white halo under dark text reads on any colour of the map.
    draw_text(img, texts[i], {box.x + 2, box.y + h - 2}, kLabelSize, colour::background, 3);
    draw_text(img, texts[i], {box.x + 2, box.y + h - 2}, kLabelSize, colour::text, 1);
  }
}

}  // namespace

Picture render_trajectories(const Scene& scene, const RenderOptions& options) {
  const PlannedAndFlown tracks = planned_and_flown(scene, "trajectories.png");
  const Tracks &planned = tracks.planned, &flight = tracks.flight, &ends = tracks.shown();
  const bool flown = tracks.flown;
  const Terrain25D& t = *scene.terrain;
  const bool detailed = ends.paths.size() <= kDetailedTeam;

  CanvasSpec spec;
  spec.max_side = options.max_side;
  spec.title = "Trajectories: " + scene.caption();
  if (scene.plan)
    spec.subtitle = "planned: mission " + format_number(scene.plan->planned_mission_time, 4) + " s, " +
                    format_number(scene.plan->planned_total_distance, 4) + " m in all";
  if (flown)
    spec.subtitle += std::string(spec.subtitle.empty() ? "" : "   ") + "flown: mission " +
                     format_number(flight.end - flight.start, 4) + " s";

  std::vector<KeyEntry> key;
  for (size_t i = 0; i < ends.paths.size(); ++i) {
    const std::string length = format_number(path_length(ends.paths[i]), 4) + " m";
    key.push_back({palette(ends.uav[i]), detailed ? "UAV " + std::to_string(ends.uav[i]) + ": " + length +
                                                        (flown ? " flown" : " planned")
                                                  : std::to_string(ends.uav[i]) + ": " + length});
  }
  // The key goes in columns of kKeyColumn pixels; the legend column widens until all of it fits
  // above the symbols (about 150 px) and the scale bar (70 px).
  constexpr int kBelowKey = 240;
  int columns = detailed ? 1 : 2;
  Canvas canvas;
  for (;; ++columns) {
    spec.legend_width = std::max(240, 12 + columns * kKeyColumn);
    canvas = make_canvas(t, spec);
    if (detailed || key_columns(key.size(), canvas.legend.height - kBelowKey) <= columns || columns >= 8) break;
  }
  const View& view = canvas.panels.front();
  cv::Mat& img = canvas.image;
  draw_cells(img, view, base_map(t), 0.5);

  // Planned paths underneath (dashed when the flown ones are drawn too), then the flown paths,
  // each over a white casing so that crossing paths stay apart.
  if (detailed || !flown)
    for (size_t i = 0; i < planned.paths.size(); ++i) {
      const Colour c = palette(planned.uav[i]);
      const std::vector<Point2> pts = points_of(planned.paths[i]);
      if (flown) {
        draw_dashed(img, view, pts, c, 1);
      } else {
        if (!detailed) draw_polyline(img, view, pts, colour::background, 4);
        draw_polyline(img, view, pts, c, 2);
      }
    }
  for (size_t i = 0; i < flight.paths.size(); ++i) {
    const std::vector<Point2> pts = points_of(flight.paths[i]);
    if (!detailed) draw_polyline(img, view, pts, colour::background, 4);
    draw_polyline(img, view, pts, palette(flight.uav[i]), 2);
  }
  if (detailed)
    for (size_t i = 0; i < planned.paths.size(); ++i)
      for (const auto& q : planned.paths[i]) draw_marker(img, view, q.x, q.y, Marker::disc, palette(planned.uav[i]), 3);
  std::vector<Point2> anchors;
  std::vector<std::string> labels;
  for (size_t i = 0; i < ends.paths.size(); ++i) {
    const Colour c = palette(ends.uav[i]);
    draw_marker(img, view, ends.paths[i].front().x, ends.paths[i].front().y, Marker::ring, c, 7);
    draw_marker(img, view, ends.paths[i].back().x, ends.paths[i].back().y, Marker::square, c, 5);
    anchors.emplace_back(ends.paths[i].back().x, ends.paths[i].back().y);
    labels.push_back(std::to_string(ends.uav[i]));
  }
  draw_labels(img, view, anchors, labels);
  frame_panel(img, view, "");

  const std::string heading = detailed ? "UAVs" : std::string("UAVs: ") + (flown ? "flown" : "planned") + " length";
  const int used = draw_key(img, canvas.legend, key, columns, heading);
  Legend legend;
  legend.heading("Symbols");
  if (scene.plan && (detailed || !flown)) {
    if (flown)
      legend.dashed(colour::muted_text, "planned path", 1);
    else
      legend.line(colour::muted_text, "planned path");
    if (detailed) legend.marker(Marker::disc, colour::muted_text, "waypoint (one per step)");
  }
  if (flown) legend.line(colour::muted_text, "flown path (flight log)");
  legend.marker(Marker::ring, colour::muted_text, "start");
  legend.marker(Marker::square, colour::muted_text, "end, labelled with the UAV id");
  if (!detailed) legend.note("each UAV alone, with its waypoints: trajectories-per-uav.png");
  const cv::Rect& area = canvas.legend;
  legend.draw(img, {area.x, area.y + used, area.width, area.height - used}, view);

  Picture out;
  out.image = std::move(canvas.image);
  out.panels = std::move(canvas.panels);
  return out;
}

}  // namespace gs::render
