#pragma once
// Where a map is drawn in a picture and how world data lands on it. Every world → pixel mapping of
// gs-render goes through View, which inverts GeoTransform (core/raster.h): raster cell (c, r) is the
// square of pixels [x0 + c·s, x0 + (c+1)·s) × [y0 + r·s, y0 + (r+1)·s) of its panel, north up, x east.
// Every drawing function here also records its shape while an svg::Recording targets the image
// (render/svg.h), so a picture drawn through them has its SVG form for free.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/formats.h"
#include "core/raster.h"
#include "render/style.h"

namespace gs::render {

struct View {
  GeoTransform geo;
  int cols = 0, rows = 0;  // raster size
  double scale = 1;        // pixels per cell
  cv::Rect rect;           // the panel's pixels in the picture

  // Continuous picture coordinates of world point (x, y): the pixel containing it is
  // (floor(u), floor(v)).
  cv::Point2d pixel(double x, double y) const;
  cv::Point2d pixel(const Point2& p) const { return pixel(p.x(), p.y()); }
  // The pixel containing world point (x, y).
  cv::Point pixel_index(double x, double y) const;
  // Fixed-point coordinates (kShift fractional bits) for OpenCV's drawing functions, whose integer
  // coordinates are pixel centres.
  static constexpr int kShift = 4;
  cv::Point fixed(double x, double y) const;
  cv::Point fixed(const Point2& p) const { return fixed(p.x(), p.y()); }
  // Raster cell shown at picture pixel (px, py) of the panel, clamped to the raster.
  int col_at(int px) const;
  int row_at(int py) const;
  double pixels(double metres) const { return metres / geo.resolution * scale; }
};

struct CanvasSpec {
  int panels = 1;
  int max_side = 1200;     // longest side of the whole picture, pixels
  int legend_width = 240;  // right-hand column for the legend, scale bar and north arrow
  bool panel_labels = false;  // a caption strip above each panel
  std::string title, subtitle;
};

struct Canvas {
  cv::Mat image;             // CV_8UC3, white, title drawn
  std::vector<View> panels;  // in reading order
  cv::Rect legend;           // free area for draw_legend
};

// Lays out `spec.panels` equal panels of the raster in a grid (the grid that shows them largest),
// a title bar on top and the legend column on the right; draws the title.
Canvas make_canvas(const Terrain25D& terrain, const CanvasSpec& spec);

// ---- Base map --------------------------------------------------------------------------------

// Lambertian hillshade n·L ∈ [0, 1] per cell, light from `azimuth_deg` (clockwise from north) at
// `altitude_deg` above the horizon; gradients by central differences weighted 1-2-1 (Sobel), edges
// replicated. A flat cell gets sin(altitude).
Grid<float> hillshade(const Grid<float>& height, double resolution, double azimuth_deg = 315,
                      double altitude_deg = 45);

// Heights of E's cells (all traversable cells when E is empty), 2nd and 98th percentile widened to at
// least 1 m around their middle: the range
// the elevation tint spans.
std::pair<double, double> ground_range(const Terrain25D& terrain);

// How many cells of each kind the base map shows, so legends list only what is there.
struct ClassCounts {
  size_t in_e = 0, vegetation = 0, obstacle = 0, wall = 0, outside = 0;  // outside: traversable, not in E
};
ClassCounts count_classes(const Terrain25D& terrain);

// One colour per cell (rows × cols, CV_8UC3): walls and obstacles flat, E tinted by elevation,
// vegetation green and other traversable cells grey, the last three hill-shaded.
cv::Mat base_map(const Terrain25D& terrain);
// The colour base_map gives cell (c, r) before shading, i.e. the class colour or elevation tint.
Colour class_colour(const Terrain25D& terrain, int col, int row);

// Draws per-cell colours (rows × cols, CV_8UC3) into the panel, nearest-neighbour. `fade` ∈ [0, 1]
// mixes toward white so that overlays stand out: each pixel is mix(colour, white, fade), or with
// `grey` muted(colour, fade).
void draw_cells(cv::Mat& image, const View& view, const cv::Mat& cells, double fade = 0, bool grey = false);

// ---- Overlays --------------------------------------------------------------------------------

// Blends `colour` at opacity `alpha` over every pixel of the cells where mask (rows × cols, CV_8U)
// is non-zero; `outline_thickness` > 0 also draws the mask's contour in the colour.
void tint_cells(cv::Mat& image, const View& view, const cv::Mat& mask, Colour colour, double alpha,
                int outline_thickness = 0);

void draw_polyline(cv::Mat& image, const View& view, const std::vector<Point2>& points, Colour colour,
                   int thickness, bool closed = false);
// Dashes of `dash` pixels with gaps of `gap` pixels along the polyline.
void draw_dashed(cv::Mat& image, const View& view, const std::vector<Point2>& points, Colour colour,
                 int thickness, double dash = 8, double gap = 6, bool closed = false);

enum class Marker { disc, square, ring, cross, triangle };
// A marker of radius `radius` pixels centred at world (x, y), filled with `colour`, edged in
// colour::outline (disc, square, triangle).
void draw_marker(cv::Mat& image, const View& view, double x, double y, Marker marker, Colour colour,
                 int radius);

// A thin frame around the panel and, when given, a caption in the strip above it.
void frame_panel(cv::Mat& image, const View& view, const std::string& caption);

// Pixel-space shapes for annotation (legends, keys, frames); integer points are pixel centres.
void draw_segment(cv::Mat& image, cv::Point a, cv::Point b, Colour colour, int thickness);
void fill_rect(cv::Mat& image, const cv::Rect& rect, Colour colour);
void stroke_rect(cv::Mat& image, const cv::Rect& rect, Colour colour, int thickness = 1);
// A convex polygon, filled or outlined.
void fill_polygon(cv::Mat& image, const std::vector<cv::Point>& points, Colour colour);
void stroke_polygon(cv::Mat& image, const std::vector<cv::Point>& points, Colour colour, int thickness = 1);

// Hershey simplex text with its baseline-left corner at `origin`.
void draw_text(cv::Mat& image, const std::string& text, cv::Point origin, double size, Colour colour,
               int thickness = 1);
// Text width in pixels.
int text_width(const std::string& text, double size, int thickness = 1);

}  // namespace gs::render
