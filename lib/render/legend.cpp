#include "render/legend.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace gs::render {

Legend::Entry& Legend::add(Kind kind, Colour c, std::string label) {
  Entry& e = entries_.emplace_back();
  e.kind = kind;
  e.colour = c;
  e.label = std::move(label);
  return e;
}

Legend& Legend::heading(std::string text) {
  add(Kind::heading, colour::text, std::move(text));
  return *this;
}
Legend& Legend::swatch(Colour c, std::string label) {
  add(Kind::swatch, c, std::move(label));
  return *this;
}
Legend& Legend::line(Colour c, std::string label, int thickness) {
  add(Kind::line, c, std::move(label)).thickness = thickness;
  return *this;
}
Legend& Legend::dashed(Colour c, std::string label, int thickness) {
  add(Kind::dashed, c, std::move(label)).thickness = thickness;
  return *this;
}
Legend& Legend::marker(Marker m, Colour c, std::string label) {
  add(Kind::marker, c, std::move(label)).shape = m;
  return *this;
}
Legend& Legend::note(std::string text) {
  add(Kind::note, colour::muted_text, std::move(text));
  return *this;
}
Legend& Legend::ramp(std::function<Colour(double)> colours, std::string label, std::string low, std::string high) {
  Entry& e = add(Kind::ramp, colour::text, std::move(label));
  e.low = std::move(low);
  e.high = std::move(high);
  e.colours = std::move(colours);
  return *this;
}

namespace {

// Splits `text` into lines no wider than `width` pixels at `size`.
std::vector<std::string> wrap(const std::string& text, int width, double size) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word, current;
  while (words >> word) {
    const std::string candidate = current.empty() ? word : current + " " + word;
    if (!current.empty() && text_width(candidate, size) > width) {
      lines.push_back(current);
      current = word;
    } else {
      current = candidate;
    }
  }
  if (!current.empty()) lines.push_back(current);
  return lines;
}

}  // namespace

void Legend::draw(cv::Mat& image, const cv::Rect& area, const View& view) const {
  constexpr double size = 0.45;
  const int x = area.x + 6, symbol_w = 26, text_x = x + symbol_w + 8;
  const int bottom_reserved = 70;  // scale bar and north arrow
  int y = area.y + 8;
  const int limit = area.y + area.height - bottom_reserved;
  for (const Entry& e : entries_) {
    if (y + 16 > limit) {
      draw_text(image, "...", {x, y + 12}, size, colour::muted_text);
      break;
    }
    const cv::Point mid(x + symbol_w / 2, y + 8);
    switch (e.kind) {
      case Kind::heading:
        y += 4;
        draw_text(image, e.label, {x, y + 12}, 0.5, colour::text, 1);
        y += 22;
        continue;
      case Kind::note: {
        for (const std::string& l : wrap(e.label, area.width - 12, 0.4)) {
          draw_text(image, l, {x, y + 11}, 0.4, colour::muted_text);
          y += 16;
        }
        y += 2;
        continue;
      }
      case Kind::swatch:
        fill_rect(image, cv::Rect(x + 4, y + 1, symbol_w - 8, 14), e.colour);
        stroke_rect(image, cv::Rect(x + 4, y + 1, symbol_w - 8, 14), colour::panel_frame, 1);
        break;
      case Kind::line:
        draw_segment(image, {x, mid.y}, {x + symbol_w, mid.y}, e.colour, e.thickness);
        break;
      case Kind::dashed:
        for (int dx = 0; dx < symbol_w; dx += 10)
          draw_segment(image, {x + dx, mid.y}, {x + std::min(symbol_w, dx + 6), mid.y}, e.colour, e.thickness);
        break;
      case Kind::marker: {
        // Draw the marker in a one-pixel-per-metre view centred on the symbol.
        View v;
        v.geo.resolution = 1;
        v.geo.origin_x = -mid.x - 0.5;
        v.geo.origin_y = mid.y + 0.5;
        v.cols = v.rows = 1;
        v.scale = 1;
        draw_marker(image, v, 0, 0, e.shape, e.colour, 5);
        break;
      }
      case Kind::ramp: {
        draw_text(image, e.label, {x, y + 12}, size, colour::text);
        y += 18;
        const int w = area.width - 16;
        for (int i = 0; i < w; ++i) fill_rect(image, {x + i, y, 1, 13}, e.colours(static_cast<double>(i) / (w - 1)));
        stroke_rect(image, cv::Rect(x, y, w, 13), colour::panel_frame, 1);
        draw_text(image, e.low, {x, y + 28}, 0.4, colour::muted_text);
        draw_text(image, e.high, {x + w - text_width(e.high, 0.4), y + 28}, 0.4, colour::muted_text);
        y += 38;
        continue;
      }
    }
    const std::vector<std::string> lines = wrap(e.label, area.x + area.width - text_x - 4, size);
    for (size_t i = 0; i < lines.size(); ++i) draw_text(image, lines[i], {text_x, y + 13 + 16 * static_cast<int>(i)}, size, colour::text);
    y += 20 + 16 * static_cast<int>(lines.size() > 1 ? lines.size() - 1 : 0);
  }
  const int base_y = area.y + area.height - 14;
  draw_scale_bar(image, {x, base_y}, view, area.width - 70);
  draw_north_arrow(image, {area.x + area.width - 22, base_y - 40}, 34);
}

double scale_bar_metres(const View& view, int max_pixels) {
  const double per_metre = view.pixels(1.0);
  if (!(per_metre > 0)) return 1;
  double best = 0;
  for (int k = -3; k <= 6; ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      const double len = m * std::pow(10.0, k);
      if (len * per_metre <= max_pixels && len > best) best = len;
    }
  return best > 0 ? best : 1e-3;
}

int draw_scale_bar(cv::Mat& image, cv::Point origin, const View& view, int max_pixels) {
  const double metres = scale_bar_metres(view, max_pixels);
  const int w = std::max(1, static_cast<int>(std::lround(view.pixels(metres))));
  constexpr int h = 7, parts = 4;
  for (int i = 0; i < parts; ++i) {
    const int a = origin.x + w * i / parts, b = origin.x + w * (i + 1) / parts;
    const cv::Rect seg(a, origin.y - h, b - a, h);
    fill_rect(image, seg, i % 2 ? colour::background : colour::text);
  }
  stroke_rect(image, cv::Rect(origin.x, origin.y - h, w, h), colour::text, 1);
  draw_text(image, "0", {origin.x - 3, origin.y - h - 5}, 0.4, colour::text);
  const std::string label = format_number(metres) + " m";
  draw_text(image, label, {origin.x + w - text_width(label, 0.4) / 2, origin.y - h - 5}, 0.4, colour::text);
  return w;
}

void draw_north_arrow(cv::Mat& image, cv::Point tip, int length) {
  const std::vector<cv::Point> left = {tip, {tip.x - length / 4, tip.y + length}, {tip.x, tip.y + length * 3 / 4}};
  const std::vector<cv::Point> right = {tip, {tip.x + length / 4, tip.y + length}, {tip.x, tip.y + length * 3 / 4}};
  fill_polygon(image, left, colour::text);
  fill_polygon(image, right, colour::background);
  stroke_polygon(image, right, colour::text, 1);
  draw_text(image, "N", {tip.x - text_width("N", 0.5, 1) / 2, tip.y - 6}, 0.5, colour::text, 1);
}

std::string format_number(double v, int significant) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

}  // namespace gs::render
