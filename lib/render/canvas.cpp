#include "render/canvas.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "render/svg.h"

namespace gs::render {

// ---- View ------------------------------------------------------------------------------------

cv::Point2d View::pixel(double x, double y) const {
  // Raster coordinates: the centre of cell (c, r) is at (c + 0.5, r + 0.5).
  const Point2 c00 = geo.cell_centre(0, 0);
  const double u = (x - c00.x()) / geo.resolution + 0.5;
  const double v = (c00.y() - y) / geo.resolution + 0.5;
  return {rect.x + u * scale, rect.y + v * scale};
}

cv::Point View::pixel_index(double x, double y) const {
  const cv::Point2d p = pixel(x, y);
  return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
}

cv::Point View::fixed(double x, double y) const {
  const cv::Point2d p = pixel(x, y);
  constexpr double one = 1 << kShift;
  auto clampi = [](double v) { return static_cast<int>(std::clamp(v, -1e8, 1e8)); };
  return {clampi(std::lround((p.x - 0.5) * one)), clampi(std::lround((p.y - 0.5) * one))};
}

int View::col_at(int px) const {
  return std::clamp(static_cast<int>(std::floor((px - rect.x + 0.5) / scale)), 0, cols - 1);
}

int View::row_at(int py) const {
  return std::clamp(static_cast<int>(std::floor((py - rect.y + 0.5) / scale)), 0, rows - 1);
}

// ---- Layout ----------------------------------------------------------------------------------

Canvas make_canvas(const Terrain25D& terrain, const CanvasSpec& spec) {
  const int cols = terrain.height.cols, rows = terrain.height.rows;
  if (cols <= 0 || rows <= 0) throw Error("render: the map has no cells");
  const int n = std::max(1, spec.panels);
  constexpr int margin = 12, gap = 10;
  const int title_h = spec.subtitle.empty() ? 38 : 56;
  const int label_h = spec.panel_labels ? 22 : 0;
  const int legend_w = spec.legend_width;
  const int min_legend_h = 420;

  int best_gc = 1;
  double best_s = 0;
  for (int gc = 1; gc <= n; ++gc) {
    const int gr = (n + gc - 1) / gc;
    const double avail_w = spec.max_side - 2 * margin - legend_w - gc * gap;
    const double avail_h = spec.max_side - title_h - margin - gr * label_h - (gr - 1) * gap;
    const double s = std::min(avail_w / (gc * cols), avail_h / (gr * rows));
    if (s > best_s * 1.0001) best_s = s, best_gc = gc;
  }
  if (best_s <= 0) throw Error("render: picture too small for " + std::to_string(n) + " panels");
  const int gc = best_gc, gr = (n + gc - 1) / gc;
  const int pw = std::max(1, static_cast<int>(std::floor(cols * best_s)));
  const int ph = std::max(1, static_cast<int>(std::floor(rows * best_s)));

  Canvas canvas;
  const int content_h = title_h + gr * (label_h + ph) + (gr - 1) * gap + margin;
  const int width = margin + gc * pw + gc * gap + legend_w + margin;
  const int height = std::max(content_h, std::min(spec.max_side, title_h + min_legend_h + margin));
  canvas.image = cv::Mat(height, width, CV_8UC3, scalar(colour::background));
  for (int k = 0; k < n; ++k) {
    View v;
    v.geo = terrain.geo;
    v.cols = cols;
    v.rows = rows;
    v.scale = best_s;
    const int gx = k % gc, gy = k / gc;
    v.rect = cv::Rect(margin + gx * (pw + gap), title_h + gy * (label_h + ph + gap) + label_h, pw, ph);
    canvas.panels.push_back(v);
  }
  const int legend_x = margin + gc * pw + gc * gap;
  canvas.legend = cv::Rect(legend_x, title_h, legend_w, height - title_h - margin);

  if (svg::Recording* rec = svg::active()) rec->attach(canvas.image);
  draw_text(canvas.image, spec.title, {margin, 28}, 0.75, colour::text, 2);
  if (!spec.subtitle.empty()) draw_text(canvas.image, spec.subtitle, {margin, 48}, 0.45, colour::muted_text);
  return canvas;
}

// ---- Base map --------------------------------------------------------------------------------

Grid<float> hillshade(const Grid<float>& height, double resolution, double azimuth_deg, double altitude_deg) {
  const int cols = height.cols, rows = height.rows;
  Grid<float> out(cols, rows, 0.0f);
  const double az = azimuth_deg * CV_PI / 180, alt = altitude_deg * CV_PI / 180;
  // Unit vector toward the light: east, north, up.
  const double le = std::sin(az) * std::cos(alt), ln = std::cos(az) * std::cos(alt), lu = std::sin(alt);
  auto h = [&](int c, int r) {
    return static_cast<double>(height.at(std::clamp(c, 0, cols - 1), std::clamp(r, 0, rows - 1)));
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      // dz/dx east: right column minus left column; dz/dy north: row above minus row below.
      const double gx = ((h(c + 1, r - 1) + 2 * h(c + 1, r) + h(c + 1, r + 1)) -
                         (h(c - 1, r - 1) + 2 * h(c - 1, r) + h(c - 1, r + 1))) / (8 * resolution);
      const double gy = ((h(c - 1, r - 1) + 2 * h(c, r - 1) + h(c + 1, r - 1)) -
                         (h(c - 1, r + 1) + 2 * h(c, r + 1) + h(c + 1, r + 1))) / (8 * resolution);
      // Surface normal (−gx, −gy, 1), normalised.
      const double norm = std::sqrt(gx * gx + gy * gy + 1);
      const double lit = (-gx * le - gy * ln + lu) / norm;
      out.at(c, r) = static_cast<float>(std::clamp(lit, 0.0, 1.0));
    }
  return out;
}

std::pair<double, double> ground_range(const Terrain25D& t) {
  std::vector<float> hs;
  const bool have_e = std::any_of(t.reachable.data.begin(), t.reachable.data.end(), [](uint8_t v) { return v; });
  for (size_t i = 0; i < t.height.size(); ++i) {
    const bool use = have_e ? (i < t.reachable.size() && t.reachable.data[i]) : traversable(t.terrain.data[i]);
    if (use && std::isfinite(t.height.data[i])) hs.push_back(t.height.data[i]);
  }
  if (hs.empty()) return {0, 1};
  std::sort(hs.begin(), hs.end());
  double lo = hs[hs.size() * 2 / 100], hi = hs[std::min(hs.size() - 1, hs.size() * 98 / 100)];
  // At least a metre, so that centimetre noise on flat ground does not look like relief.
  if (hi - lo < 1.0) {
    const double mid = (lo + hi) / 2;
    lo = mid - 0.5;
    hi = mid + 0.5;
  }
  return {lo, hi};
}

ClassCounts count_classes(const Terrain25D& t) {
  ClassCounts n;
  for (int r = 0; r < t.terrain.rows; ++r)
    for (int c = 0; c < t.terrain.cols; ++c) {
      const bool in_e = t.reachable.inside(c, r) && t.reachable.at(c, r);
      switch (t.terrain.at(c, r)) {
        case Terrain::wall: ++n.wall; break;
        case Terrain::obstacle: ++n.obstacle; break;
        case Terrain::vegetation: ++n.vegetation; break;
        case Terrain::free: ++(in_e ? n.in_e : n.outside); break;
      }
    }
  return n;
}

Colour class_colour(const Terrain25D& t, int col, int row) {
  switch (t.terrain.at(col, row)) {
    case Terrain::wall: return colour::wall;
    case Terrain::obstacle: return colour::obstacle;
    case Terrain::vegetation: return colour::vegetation;
    case Terrain::free: break;
  }
  const bool in_e = t.reachable.inside(col, row) && t.reachable.at(col, row);
  if (!in_e) return colour::outside;
  const auto [lo, hi] = ground_range(t);
  return ground_ramp((t.height.at(col, row) - lo) / (hi - lo));
}

cv::Mat base_map(const Terrain25D& t) {
  const int cols = t.height.cols, rows = t.height.rows;
  const Grid<float> lit = hillshade(t.height, t.geo.resolution);
  const auto [lo, hi] = ground_range(t);
  const double flat = std::sin(45 * CV_PI / 180);
  cv::Mat out(rows, cols, CV_8UC3);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Terrain kind = t.terrain.at(c, r);
      Colour base;
      if (kind == Terrain::wall) {
        base = colour::wall;
      } else if (kind == Terrain::obstacle) {
        base = colour::obstacle;
      } else {
        const bool in_e = t.reachable.inside(c, r) && t.reachable.at(c, r);
        if (kind == Terrain::vegetation)
          base = colour::vegetation;
        else if (in_e)
          base = ground_ramp((t.height.at(c, r) - lo) / (hi - lo));
        else
          base = colour::outside;
        // A flat cell keeps its colour; slopes facing the light brighten, others darken.
        base = shade(base, 0.55 + 0.45 * std::clamp(lit.at(c, r) / flat, 0.0, 1.3));
      }
      out.at<Colour>(r, c) = base;
    }
  return out;
}

void draw_cells(cv::Mat& image, const View& view, const cv::Mat& cells, double fade, bool grey) {
  if (svg::Recording* rec = svg::recording_for(image)) {
    draw_cells(rec->background(), view, cells, fade, grey);
    rec->touched(view.rect);
  }
  const cv::Rect r = view.rect & cv::Rect(0, 0, image.cols, image.rows);
  std::vector<int> col_of(static_cast<size_t>(r.width));
  for (int x = 0; x < r.width; ++x) col_of[static_cast<size_t>(x)] = view.col_at(r.x + x);
  const Colour white = colour::background;
  for (int y = 0; y < r.height; ++y) {
    const int row = view.row_at(r.y + y);
    const Colour* src = cells.ptr<Colour>(row);
    Colour* dst = image.ptr<Colour>(r.y + y) + r.x;
    for (int x = 0; x < r.width; ++x) {
      const Colour c = src[col_of[static_cast<size_t>(x)]];
      dst[x] = grey ? muted(c, fade) : fade > 0 ? mix(c, white, fade) : c;
    }
  }
}

// ---- Overlays --------------------------------------------------------------------------------

void tint_cells(cv::Mat& image, const View& view, const cv::Mat& mask, Colour colour, double alpha,
                int outline_thickness) {
  if (mask.empty()) return;
  CV_Assert(mask.type() == CV_8U && mask.rows == view.rows && mask.cols == view.cols);
  if (svg::Recording* rec = svg::recording_for(image)) {
    tint_cells(rec->background(), view, mask, colour, alpha, outline_thickness);
    rec->touched(view.rect);
  }
  const cv::Rect cells = cv::boundingRect(mask);
  if (cells.area() == 0) return;
  // Pixels of the panel that show those cells.
  const int x0 = view.rect.x + static_cast<int>(std::floor(cells.x * view.scale)) - 1;
  const int y0 = view.rect.y + static_cast<int>(std::floor(cells.y * view.scale)) - 1;
  const int x1 = view.rect.x + static_cast<int>(std::ceil((cells.x + cells.width) * view.scale)) + 1;
  const int y1 = view.rect.y + static_cast<int>(std::ceil((cells.y + cells.height) * view.scale)) + 1;
  const cv::Rect px = cv::Rect(x0, y0, x1 - x0, y1 - y0) & view.rect & cv::Rect(0, 0, image.cols, image.rows);
  if (px.area() == 0) return;
  cv::Mat local(px.height, px.width, CV_8U, cv::Scalar(0));
  for (int y = 0; y < px.height; ++y) {
    const uint8_t* m = mask.ptr<uint8_t>(view.row_at(px.y + y));
    Colour* dst = image.ptr<Colour>(px.y + y) + px.x;
    uint8_t* l = local.ptr<uint8_t>(y);
    for (int x = 0; x < px.width; ++x)
      if (m[view.col_at(px.x + x)]) {
        l[x] = 255;
        dst[x] = mix(dst[x], colour, alpha);
      }
  }
  if (outline_thickness > 0) {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(local, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, px.tl());
    cv::drawContours(image, contours, -1, scalar(colour), outline_thickness, cv::LINE_8);
  }
}

void draw_polyline(cv::Mat& image, const View& view, const std::vector<Point2>& points, Colour colour,
                   int thickness, bool closed) {
  if (points.empty()) return;
  if (svg::Recording* rec = svg::recording_for(image)) {
    std::vector<cv::Point2d> px;
    for (const Point2& p : points) px.push_back(view.pixel(p));
    if (px.size() == 1)
      rec->circle(px[0], std::max(1, thickness), &colour, nullptr, 0);
    else
      rec->polyline(px, colour, thickness, closed);
  }
  std::vector<cv::Point> pts;
  pts.reserve(points.size());
  for (const Point2& p : points) pts.push_back(view.fixed(p));
  if (pts.size() == 1) {
    cv::circle(image, pts[0], std::max(1, thickness) << View::kShift, scalar(colour), cv::FILLED, cv::LINE_AA,
               View::kShift);
    return;
  }
  cv::polylines(image, pts, closed, scalar(colour), thickness, cv::LINE_AA, View::kShift);
}

void draw_dashed(cv::Mat& image, const View& view, const std::vector<Point2>& points, Colour colour,
                 int thickness, double dash, double gap, bool closed) {
  std::vector<cv::Point2d> pts;
  for (const Point2& p : points) pts.push_back(view.pixel(p));
  if (closed && pts.size() > 2) pts.push_back(pts.front());
  if (svg::Recording* rec = svg::recording_for(image)) {
    std::string dashes;
    for (double v : {dash, gap}) dashes += (dashes.empty() ? "" : " ") + std::to_string(static_cast<int>(std::lround(v)));
    rec->polyline(pts, colour, thickness, false, dashes);
  }
  double phase = 0;  // distance into the current dash+gap period
  const double period = dash + gap;
  constexpr double one = 1 << View::kShift;
  auto fx = [&](cv::Point2d p) {
    return cv::Point(static_cast<int>(std::lround((p.x - 0.5) * one)), static_cast<int>(std::lround((p.y - 0.5) * one)));
  };
  for (size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i - 1], d = pts[i] - pts[i - 1];
    const double len = std::hypot(d.x, d.y);
    double s = 0;
    while (s < len) {
      const double in_period = std::fmod(phase + s, period);
      const double run = in_period < dash ? dash - in_period : period - in_period;
      const double e = std::min(len, s + run);
      if (in_period < dash)
        cv::line(image, fx(a + d * (s / len)), fx(a + d * (e / len)), scalar(colour), thickness, cv::LINE_AA,
                 View::kShift);
      s = e;
    }
    phase = std::fmod(phase + len, period);
  }
}

namespace {

// The SVG form of draw_marker's shapes.
void record_marker(svg::Recording& rec, cv::Point2d c, Marker marker, Colour colour, double r) {
  const Colour edge = colour::outline;
  switch (marker) {
    case Marker::disc: rec.circle(c, r, &colour, &edge, 1); break;
    case Marker::ring: rec.circle(c, r, nullptr, &colour, 2); break;
    case Marker::square: rec.rect({c.x - r, c.y - r, 2 * r, 2 * r}, &colour, &edge, 1); break;
    case Marker::cross:
      rec.polyline({{c.x - r, c.y - r}, {c.x + r, c.y + r}}, colour, 2, false);
      rec.polyline({{c.x - r, c.y + r}, {c.x + r, c.y - r}}, colour, 2, false);
      break;
    case Marker::triangle:
      rec.polygon({{c.x, c.y - r}, {c.x + r, c.y + r * 0.75}, {c.x - r, c.y + r * 0.75}}, colour, &edge, 1);
      break;
  }
}

// Integer picture coordinates are pixel centres for OpenCV, corners in SVG.
cv::Point2d centre_of(cv::Point p) { return {p.x + 0.5, p.y + 0.5}; }

}  // namespace

void draw_marker(cv::Mat& image, const View& view, double x, double y, Marker marker, Colour colour, int radius) {
  if (svg::Recording* rec = svg::recording_for(image)) record_marker(*rec, view.pixel(x, y), marker, colour, radius);
  const cv::Point c = view.fixed(x, y);
  const int r = radius << View::kShift;
  const cv::Scalar fill = scalar(colour), edge = scalar(colour::outline);
  switch (marker) {
    case Marker::disc:
      cv::circle(image, c, r, fill, cv::FILLED, cv::LINE_AA, View::kShift);
      cv::circle(image, c, r, edge, 1, cv::LINE_AA, View::kShift);
      break;
    case Marker::ring:
      cv::circle(image, c, r, fill, 2, cv::LINE_AA, View::kShift);
      break;
    case Marker::square: {
      const cv::Rect box(c.x - r, c.y - r, 2 * r, 2 * r);
      cv::rectangle(image, box, fill, cv::FILLED, cv::LINE_8, View::kShift);
      cv::rectangle(image, box, edge, 1, cv::LINE_8, View::kShift);
      break;
    }
    case Marker::cross:
      cv::line(image, c + cv::Point(-r, -r), c + cv::Point(r, r), fill, 2, cv::LINE_AA, View::kShift);
      cv::line(image, c + cv::Point(-r, r), c + cv::Point(r, -r), fill, 2, cv::LINE_AA, View::kShift);
      break;
    case Marker::triangle: {
      const std::vector<cv::Point> tri = {c + cv::Point(0, -r), c + cv::Point(r, r * 3 / 4),
                                          c + cv::Point(-r, r * 3 / 4)};
      cv::fillConvexPoly(image, tri, fill, cv::LINE_AA, View::kShift);
      cv::polylines(image, tri, true, edge, 1, cv::LINE_AA, View::kShift);
      break;
    }
  }
}

void frame_panel(cv::Mat& image, const View& view, const std::string& caption) {
  const cv::Rect& r = view.rect;
  stroke_rect(image, cv::Rect(r.x - 1, r.y - 1, r.width + 2, r.height + 2), colour::panel_frame, 1);
  if (caption.empty()) return;
  // Shrunk to the panel's width (down to a size still legible), so that neighbouring panels'
  // captions do not run into each other.
  constexpr double kSize = 0.45, kSmallest = 0.3;
  const int width = text_width(caption, kSize);
  const double size = width > r.width ? std::max(kSmallest, kSize * r.width / width) : kSize;
  draw_text(image, caption, {view.rect.x, view.rect.y - 7}, size, colour::text);
}

void draw_text(cv::Mat& image, const std::string& text, cv::Point origin, double size, Colour colour,
               int thickness) {
  if (svg::Recording* rec = svg::recording_for(image))
    rec->text(cv::Point2d(origin.x, origin.y + 0.5), text, size, colour, thickness, text_width(text, size, 1));
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, size, scalar(colour), thickness, cv::LINE_AA);
}

int text_width(const std::string& text, double size, int thickness) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, size, thickness, &baseline).width;
}

}  // namespace gs::render

namespace gs::render {

void draw_segment(cv::Mat& image, cv::Point a, cv::Point b, Colour colour, int thickness) {
  if (svg::Recording* rec = svg::recording_for(image)) rec->polyline({centre_of(a), centre_of(b)}, colour, thickness, false);
  cv::line(image, a, b, scalar(colour), thickness, cv::LINE_AA);
}

void fill_rect(cv::Mat& image, const cv::Rect& r, Colour colour) {
  if (svg::Recording* rec = svg::recording_for(image)) rec->rect(cv::Rect2d(r), &colour, nullptr, 0);
  cv::rectangle(image, r, scalar(colour), cv::FILLED);
}

void stroke_rect(cv::Mat& image, const cv::Rect& r, Colour colour, int thickness) {
  // OpenCV strokes the pixels on the rectangle's border, inside it.
  if (svg::Recording* rec = svg::recording_for(image))
    rec->rect({r.x + thickness / 2.0, r.y + thickness / 2.0, r.width - 1.0 * thickness, r.height - 1.0 * thickness},
              nullptr, &colour, thickness);
  cv::rectangle(image, r, scalar(colour), thickness);
}

void fill_polygon(cv::Mat& image, const std::vector<cv::Point>& points, Colour colour) {
  if (svg::Recording* rec = svg::recording_for(image)) {
    std::vector<cv::Point2d> px;
    for (const cv::Point& p : points) px.push_back(centre_of(p));
    rec->polygon(px, colour, nullptr, 0);
  }
  cv::fillConvexPoly(image, points, scalar(colour), cv::LINE_AA);
}

void stroke_polygon(cv::Mat& image, const std::vector<cv::Point>& points, Colour colour, int thickness) {
  if (svg::Recording* rec = svg::recording_for(image)) {
    std::vector<cv::Point2d> px;
    for (const cv::Point& p : points) px.push_back(centre_of(p));
    rec->polyline(px, colour, thickness, true);
  }
  cv::polylines(image, points, true, scalar(colour), thickness, cv::LINE_AA);
}

}  // namespace gs::render
