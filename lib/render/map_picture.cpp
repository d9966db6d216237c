// map.png: the terrain and, when given, the polygon and its simplification.
#include <cstdio>

#include "render/legend.h"
#include "render/render.h"

namespace gs::render {

namespace {
std::string count(size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }
}  // namespace

Picture render_map(const Scene& scene, const RenderOptions& options) {
  const Terrain25D& t = *scene.terrain;
  size_t in_e = 0;
  for (uint8_t v : t.reachable.data) in_e += v != 0;
  char sub[200];
  std::snprintf(sub, sizeof sub, "%d x %d cells of %s m   free space E: %zu cells (%.0f m2)", t.height.cols,
                t.height.rows, format_number(t.geo.resolution).c_str(), in_e,
                in_e * t.geo.resolution * t.geo.resolution);
  CanvasSpec spec;
  spec.max_side = options.max_side;
  spec.title = "Map: " + scene.caption();
  spec.subtitle = sub;
  Canvas canvas = make_canvas(t, spec);
  const View& view = canvas.panels.front();
  cv::Mat& img = canvas.image;
  draw_cells(img, view, base_map(t));

  Legend legend;
  legend.heading("Terrain");
  const ClassCounts n = count_classes(t);
  legend.swatch(colour::ground_mid, "free space E (tinted by height)");
  if (n.vegetation) legend.swatch(colour::vegetation, "vegetation");
  if (n.obstacle) legend.swatch(colour::obstacle, "obstacle");
  if (n.wall) legend.swatch(colour::wall, "wall");
  if (n.outside) legend.swatch(colour::outside, "traversable, not in E");
  const auto [lo, hi] = ground_range(t);
  legend.ramp(ground_ramp, "ground height of E", format_number(lo) + " m", format_number(hi) + " m");
  legend.note("hill-shaded, light from the north-west");

  if (scene.polygon) {
    legend.heading("Polygon");
    draw_polyline(img, view, scene.polygon->outer, colour::polygon_outer, 2, true);
    for (const Ring& h : scene.polygon->holes) draw_polyline(img, view, h, colour::polygon_hole, 2, true);
    legend.line(colour::polygon_outer, "outer ring (" + count(scene.polygon->outer.size(), "vertex", "vertices") + ")");
    legend.line(colour::polygon_hole, count(scene.polygon->holes.size(), "hole", "holes"));
  }
  if (scene.simple) {
    const PolygonWithHoles& s = scene.simple->simplified;
    legend.heading("Simplified");
    auto ring = [&](const Ring& r) {
      draw_polyline(img, view, r, colour::simple_ring, 2, true);
      for (const Point2& p : r) draw_marker(img, view, p.x(), p.y(), Marker::disc, colour::simple_ring, 2);
    };
    ring(s.outer);
    for (const Ring& h : s.holes) ring(h);
    for (const Bridge& b : scene.simple->bridges)
      draw_polyline(img, view, {b.from, b.to}, colour::bridge, 3);
    size_t vertices = s.outer.size();
    for (const Ring& h : s.holes) vertices += h.size();
    legend.line(colour::simple_ring,
                "rings (" + count(vertices, "vertex", "vertices") + ", " + count(s.holes.size(), "hole", "holes") + " kept)");
    legend.line(colour::bridge, count(scene.simple->bridges.size(), "bridge", "bridges") + " (artificial edges)", 3);
  }
  legend.draw(img, canvas.legend, view);
  Picture out;
  out.image = std::move(canvas.image);
  out.panels = std::move(canvas.panels);
  return out;
}

}  // namespace gs::render
