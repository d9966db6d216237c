#pragma once
// The legend column of every picture: entries, colour ramps, a scale bar in metres and a north
// arrow.
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/canvas.h"

namespace gs::render {

class Legend {
 public:
  Legend& heading(std::string text);
  Legend& swatch(Colour colour, std::string label);       // filled square
  Legend& line(Colour colour, std::string label, int thickness = 2);
  Legend& dashed(Colour colour, std::string label, int thickness = 2);
  Legend& marker(Marker marker, Colour colour, std::string label);
  Legend& note(std::string text);                          // muted small text, wrapped
  // A horizontal colour bar from f = 0 (left, labelled `low`) to f = 1 (right, `high`).
  Legend& ramp(std::function<Colour(double)> colours, std::string label, std::string low, std::string high);

  // Draws the entries from the top of `area` and, at its bottom, a scale bar for `view`'s scale
  // and a north arrow.
  void draw(cv::Mat& image, const cv::Rect& area, const View& view) const;

 private:
  enum class Kind { heading, swatch, line, dashed, marker, note, ramp };
  struct Entry {
    Kind kind = Kind::note;
    Colour colour;
    std::string label, low, high;
    int thickness = 2;
    Marker shape = Marker::disc;
    std::function<Colour(double)> colours;
  };
  Entry& add(Kind kind, Colour colour, std::string label);
  std::vector<Entry> entries_;
};

// The scale bar's length in metres: the largest 1, 2 or 5 × 10^k whose bar fits in `max_pixels`.
double scale_bar_metres(const View& view, int max_pixels);
// Draws a scale bar with its left end at `origin` (bottom-left of the bar); returns its width.
int draw_scale_bar(cv::Mat& image, cv::Point origin, const View& view, int max_pixels);
void draw_north_arrow(cv::Mat& image, cv::Point tip, int length);

// "12.5 m", "3 s": short number formatting for labels.
std::string format_number(double v, int significant = 3);

}  // namespace gs::render
