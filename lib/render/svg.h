#pragma once
// The vector (SVG) form of a picture, recorded while the raster one is drawn.
//
// Every picture is drawn once, through the primitives of canvas.h. While an svg::Recording is
// alive on the calling thread, the first canvas made afterwards (make_canvas) is its target: each
// vector primitive drawn on that image (polylines, markers, text, legend symbols) is also written
// as an SVG element in picture pixels, and each cell raster (draw_cells, tint_cells) is applied to
// a separate background image instead. The document is that background, embedded as a PNG and
// cropped to where cells were drawn, under the vector elements in drawing order. So the raster
// and the vector picture cannot drift apart, and no picture needs a second drawing routine. The
// one difference: rasters drawn after vectors still end up underneath them (no picture does that
// where it matters).
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "render/style.h"

namespace gs::render::svg {

class Recording {
 public:
  Recording();
  ~Recording();
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

  // The SVG document of `image`, which must be the recorded canvas's image. Throws gs::Error when
  // nothing was recorded.
  std::string document(const cv::Mat& image) const;

  // ---- For the primitives of canvas.cpp -------------------------------------------------------
  // Makes `image` the target (only the first call after construction has an effect).
  void attach(const cv::Mat& image);
  bool targets(const cv::Mat& image) const { return attached_ && image.data == target_; }
  // The background the cell rasters go to, and the rectangle they touched.
  cv::Mat& background() { return background_; }
  void touched(const cv::Rect& r) { raster_ |= r; }

  // Coordinates are continuous picture pixels ((0, 0) the top-left corner of the top-left pixel).
  // A stroke of `width` 0 means none; `dash` is an SVG dash array or empty.
  void polyline(const std::vector<cv::Point2d>& points, Colour stroke, double width, bool closed,
                const std::string& dash = "");
  void polygon(const std::vector<cv::Point2d>& points, Colour fill, const Colour* stroke, double width);
  void circle(cv::Point2d centre, double radius, const Colour* fill, const Colour* stroke, double width);
  void rect(cv::Rect2d box, const Colour* fill, const Colour* stroke, double width);
  // Text with its baseline-left at `origin`, `size` in OpenCV font scale, stretched to `length`
  // pixels so that it takes the room the raster layout gave it.
  void text(cv::Point2d origin, const std::string& text, double size, Colour colour, int thickness, double length);

 private:
  std::string body_;
  const unsigned char* target_ = nullptr;
  bool attached_ = false;
  cv::Mat background_;
  cv::Rect raster_;
  Recording* outer_ = nullptr;
};

// The recording whose target `image` is, or nullptr.
Recording* recording_for(const cv::Mat& image);
// The recording active on this thread (attached or not), or nullptr.
Recording* active();

// Base64 (RFC 4648, with padding).
std::string base64(const std::vector<unsigned char>& bytes);

// Text for an XML or HTML element or attribute value: &, <, > and " as entities (the SVG's
// legend text, report.html's title).
std::string escape_markup(std::string_view text);

}  // namespace gs::render::svg
