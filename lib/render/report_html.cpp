// report_html: the page around the gs-report/1 document — template, style and script compiled in
// from lib/render/report/ (cmake/embed.cmake), the data as a JSON script element.
#include <algorithm>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"
#include "render/report.h"
#include "render/svg.h"

// Generated at build time from lib/render/report/report.{html,css,js}.
namespace gs::render::assets {
extern const char report_html[], report_css[], report_js[];
extern const std::size_t report_html_size, report_css_size, report_js_size;
}  // namespace gs::render::assets

namespace gs::render {

namespace {

std::string_view asset(const char* bytes, std::size_t size) { return {bytes, size}; }

// JSON inside <script>: a "<" could end the element ("</script>") or open a comment, and can only
// occur inside a JSON string, where \u003c means the same character.
std::string script_safe_json(const Json& document) {
  const std::string text = document.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

// The template with each marker replaced by its value. The markers are located in the template
// alone, before anything is put in, so a value that happens to contain a marker (a map's name)
// stays as it is. The template is ours: a missing or repeated marker is a build mistake, reported
// rather than producing a broken page.
std::string fill(std::string_view page, const std::vector<std::pair<std::string_view, std::string_view>>& values) {
  std::vector<std::pair<size_t, size_t>> at;  // position in the template, index into values
  for (size_t i = 0; i < values.size(); ++i) {
    const size_t p = page.find(values[i].first);
    if (p == std::string_view::npos || page.find(values[i].first, p + 1) != std::string_view::npos)
      throw Error("render: report template: marker " + std::string(values[i].first) + " must occur exactly once");
    at.emplace_back(p, i);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  size_t from = 0;
  for (const auto& [p, i] : at) {
    out.append(page.substr(from, p - from));
    out.append(values[i].second);
    from = p + values[i].first.size();
  }
  out.append(page.substr(from));
  return out;
}

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += digits[v >> 18];
    out += digits[(v >> 12) & 63];
    out += digits[(v >> 6) & 63];
    out += digits[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       (two ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0);
    out += digits[v >> 18];
    out += digits[(v >> 12) & 63];
    out += two ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string report_html(const Json& document, const std::string& title) {
  const std::string data = script_safe_json(document), heading = svg::escape_markup(title);
  return fill(asset(assets::report_html, assets::report_html_size),
              {{"@TITLE@", heading},
               {"@STYLE@", asset(assets::report_css, assets::report_css_size)},
               {"@SCRIPT@", asset(assets::report_js, assets::report_js_size)},
               {"@DATA@", data}});
}

}  // namespace gs::render
