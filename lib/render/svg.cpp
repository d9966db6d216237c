#include "render/svg.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <utility>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/error.h"

namespace gs::render::svg {

namespace {

thread_local Recording* current = nullptr;

// Shortest fixed form with at most two decimals, independent of the locale: pictures are pixels,
// a hundredth of one is below what any viewer shows.
void number(std::string& out, double v) {
  char buf[32];
  const double rounded = std::round(v * 100) / 100;
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, rounded == 0 ? 0.0 : rounded, std::chars_format::fixed, 2);
  if (ec != std::errc()) throw Error("render: svg: number out of range");
  std::string_view s(buf, static_cast<size_t>(end - buf));
  while (s.back() == '0') s.remove_suffix(1);
  if (s.back() == '.') s.remove_suffix(1);
  out += s;
}

void attribute(std::string& out, const char* name, double v) {
  out += ' ';
  out += name;
  out += "=\"";
  number(out, v);
  out += '"';
}

std::string hex(Colour c) {
  static const char digits[] = "0123456789abcdef";
  std::string s = "#";
  for (int k : {2, 1, 0}) {  // stored B, G, R
    s += digits[c[k] >> 4];
    s += digits[c[k] & 15];
  }
  return s;
}

void paint(std::string& out, const Colour* fill, const Colour* stroke, double width) {
  out += " fill=\"" + (fill ? hex(*fill) : std::string("none")) + "\"";
  if (stroke && width > 0) {
    out += " stroke=\"" + hex(*stroke) + "\"";
    attribute(out, "stroke-width", width);
  }
}

void points(std::string& out, const std::vector<cv::Point2d>& pts) {
  out += " points=\"";
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i) out += ' ';
    number(out, pts[i].x);
    out += ',';
    number(out, pts[i].y);
  }
  out += '"';
}

// Douglas–Peucker: the points of `pts` that keep the line within `tolerance` pixels of every
// dropped one. A flight log has a sample every 0.1 s, far below a pixel: without this Freiburg's
// trajectories alone would take 100 MB.
std::vector<cv::Point2d> simplified(const std::vector<cv::Point2d>& pts, double tolerance) {
  if (pts.size() < 3) return pts;
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<size_t, size_t>> todo = {{0, pts.size() - 1}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    const cv::Point2d d = pts[b] - pts[a];
    const double len = std::hypot(d.x, d.y);
    double worst = -1;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i) {
      const cv::Point2d q = pts[i] - pts[a];
      const double dist = len > 0 ? std::abs(d.x * q.y - d.y * q.x) / len : std::hypot(q.x, q.y);
      if (dist > worst) worst = dist, at = i;
    }
    if (worst > tolerance) {
      keep[at] = 1;
      todo.push_back({a, at});
      todo.push_back({at, b});
    }
  }
  std::vector<cv::Point2d> out;
  for (size_t i = 0; i < pts.size(); ++i)
    if (keep[i]) out.push_back(pts[i]);
  return out;
}

}  // namespace

Recording::Recording() : outer_(current) { current = this; }
Recording::~Recording() { current = outer_; }

Recording* active() { return current; }

Recording* recording_for(const cv::Mat& image) {
  return current && current->targets(image) ? current : nullptr;
}

void Recording::attach(const cv::Mat& image) {
  if (attached_) return;
  attached_ = true;
  target_ = image.data;
  background_ = cv::Mat(image.size(), image.type(), scalar(colour::background));
}

void Recording::polyline(const std::vector<cv::Point2d>& pts, Colour stroke, double width, bool closed,
                         const std::string& dash) {
  if (pts.size() < 2) return;
  body_ += closed ? "<polygon" : "<polyline";
  // A fifth of a pixel: invisible at 1:1 and still close when zoomed in five times.
  points(body_, simplified(pts, 0.2));
  paint(body_, nullptr, &stroke, width);
  // Round joins and caps, as OpenCV's anti-aliased thick lines have.
  body_ += " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
  if (!dash.empty()) body_ += " stroke-dasharray=\"" + dash + "\"";
  body_ += "/>\n";
}

void Recording::polygon(const std::vector<cv::Point2d>& pts, Colour fill, const Colour* stroke, double width) {
  if (pts.size() < 3) return;
  body_ += "<polygon";
  points(body_, pts);
  paint(body_, &fill, stroke, width);
  body_ += "/>\n";
}

void Recording::circle(cv::Point2d c, double r, const Colour* fill, const Colour* stroke, double width) {
  body_ += "<circle";
  attribute(body_, "cx", c.x);
  attribute(body_, "cy", c.y);
  attribute(body_, "r", r);
  paint(body_, fill, stroke, width);
  body_ += "/>\n";
}

void Recording::rect(cv::Rect2d box, const Colour* fill, const Colour* stroke, double width) {
  body_ += "<rect";
  attribute(body_, "x", box.x);
  attribute(body_, "y", box.y);
  attribute(body_, "width", box.width);
  attribute(body_, "height", box.height);
  paint(body_, fill, stroke, width);
  body_ += "/>\n";
}

void Recording::text(cv::Point2d origin, const std::string& text, double size, Colour colour, int thickness,
                     double length) {
  if (text.empty()) return;
  body_ += "<text";
  attribute(body_, "x", origin.x);
  attribute(body_, "y", origin.y);
  // Hershey simplex capitals are about 22 px tall at scale 1; sans-serif capitals 0.72 em.
  attribute(body_, "font-size", 30.5 * size);
  if (length > 0) {
    attribute(body_, "textLength", length);
    body_ += " lengthAdjust=\"spacingAndGlyphs\"";
  }
  // A thick stroke is how the raster pictures draw halos and bold titles.
  const Colour* stroke = thickness > 1 ? &colour : nullptr;
  paint(body_, &colour, stroke, thickness - 1);
  if (stroke) body_ += " stroke-linejoin=\"round\"";
  body_ += ">" + escape_markup(text) + "</text>\n";
}

std::string Recording::document(const cv::Mat& image) const {
  if (!targets(image)) throw Error("render: svg: the picture was not recorded");
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"";
  attribute(out, "width", image.cols);
  attribute(out, "height", image.rows);
  out += " viewBox=\"0 0 " + std::to_string(image.cols) + " " + std::to_string(image.rows) + "\"";
  // Labels keep their runs of spaces, as the raster layout has them.
  out += " font-family=\"Helvetica, Arial, sans-serif\" xml:space=\"preserve\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"" + hex(colour::background) + "\"/>\n";
  const cv::Rect r = raster_ & cv::Rect(0, 0, background_.cols, background_.rows);
  if (r.area() > 0) {
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", background_(r), png, {cv::IMWRITE_PNG_COMPRESSION, 9}))
      throw Error("render: svg: cannot encode the background");
    out += "<image";
    attribute(out, "x", r.x);
    attribute(out, "y", r.y);
    attribute(out, "width", r.width);
    attribute(out, "height", r.height);
    // Cells are squares of pixels: a viewer that zooms must not blur them.
    out += " style=\"image-rendering:pixelated\" href=\"data:image/png;base64," + base64(png) + "\"/>\n";
  }
  out += body_;
  out += "</svg>\n";
  return out;
}

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = bytes[i] << 16 | bytes[i + 1] << 8 | bytes[i + 2];
    for (int s : {18, 12, 6, 0}) out += table[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = bytes[i] << 16 | (two ? bytes[i + 1] << 8 : 0);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += two ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string escape_markup(std::string_view text) {
  std::string out;
  for (char ch : text) switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  return out;
}

}  // namespace gs::render::svg
