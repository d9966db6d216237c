#pragma once
// What the seeded map generators share (gs-make-maps: the bundled maps; gs-make-terrain: maps
// unlike them, for the tests): a canvas of heights and classes in metres, and the JSON they write.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace gs_mapgen {

namespace fs = std::filesystem;

// Heights are stored in centimetres in a 16-bit PNG (map.json: scale 0.01); the floor sits at
// 10 m so that grooves can go below it.
inline constexpr double kFloor = 10.0;
inline constexpr double kScale = 0.01;

struct MapCanvas {
  int cols, rows;
  double resolution;
  cv::Mat height;  // metres, CV_64F
  cv::Mat mask;    // BGR: white free, red wall, green vegetation; empty when unused

  MapCanvas(int c, int r, double res, bool with_mask)
      : cols(c), rows(r), resolution(res), height(r, c, CV_64F, cv::Scalar(kFloor)) {
    if (with_mask) mask = cv::Mat(r, c, CV_8UC3, cv::Scalar(255, 255, 255));
  }
  // Axis-aligned box in metres from the top-left corner: x east, y south.
  void box(double x0, double y0, double x1, double y1, double h, const cv::Scalar* colour = nullptr) {
    int c0 = std::max(0, int(std::lround(x0 / resolution))), c1 = std::min(cols, int(std::lround(x1 / resolution)));
    int r0 = std::max(0, int(std::lround(y0 / resolution))), r1 = std::min(rows, int(std::lround(y1 / resolution)));
    for (int r = r0; r < r1; ++r)
      for (int c = c0; c < c1; ++c) {
        height.at<double>(r, c) = h;
        if (colour && !mask.empty()) mask.at<cv::Vec3b>(r, c) = cv::Vec3b((*colour)[0], (*colour)[1], (*colour)[2]);
      }
  }
  // The cells whose centres lie within `radius` metres of (cx, cy): f(col, row).
  template <class F>
  void each_in_disc(double cx, double cy, double radius, F&& f) {
    const int c0 = std::max(0, int(std::floor((cx - radius) / resolution))),
              c1 = std::min(cols - 1, int(std::ceil((cx + radius) / resolution)));
    const int r0 = std::max(0, int(std::floor((cy - radius) / resolution))),
              r1 = std::min(rows - 1, int(std::ceil((cy + radius) / resolution)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (std::hypot((c + 0.5) * resolution - cx, (r + 0.5) * resolution - cy) <= radius) f(c, r);
  }
  // A disc of one class in the mask.
  void disc(double cx, double cy, double radius, const cv::Scalar& colour) {
    each_in_disc(cx, cy, radius, [&](int c, int r) {
      mask.at<cv::Vec3b>(r, c) = cv::Vec3b(colour[0], colour[1], colour[2]);
    });
  }
  void raise_disc(double cx, double cy, double radius, double dh) {
    each_in_disc(cx, cy, radius, [&](int c, int r) { height.at<double>(r, c) += dh; });
  }
  void noise(std::mt19937& rng, double amplitude) {
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) height.at<double>(r, c) += u(rng);
  }
  void write(const fs::path& dir) const {
    fs::create_directories(dir);
    cv::Mat png(rows, cols, CV_16U);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c)
        png.at<uint16_t>(r, c) = static_cast<uint16_t>(std::lround(height.at<double>(r, c) / kScale));
    cv::imwrite((dir / "elevation.png").string(), png);
    if (!mask.empty()) cv::imwrite((dir / "mask.png").string(), mask);
  }
};

inline const cv::Scalar kRed(0, 0, 255), kGreen(0, 200 + 55, 0);

// A number as JSON would print it, shortest first: 0.15, 2, 1.5.
inline std::string shortest_text(double v) {
  char buf[64];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// A length or area computed from a resolution, as a person writes it: 10 · 0.2² is 0.4, not the
// 0.4000000000000001 that binary arithmetic gives.
inline std::string decimal_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return shortest_text(std::strtod(buf, nullptr));
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The bundled maps' mission: alpha 10 cells², epsilon 4 cells and holes under 40 cells² dropped,
// written in metres at the map's resolution.
inline std::string mission_json(double sensor_range, double flight_height, double res) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\n  \"schema\": \"gs-mission/2\",\n  \"flight_height\": %g,\n  \"sensor_range\": %g,\n"
                "  \"target_height\": 0.2,\n  \"alpha\": %s,\n  \"epsilon\": %s,\n  \"min_hole_area\": %s,\n"
                "  \"max_speed\": 1.0,\n  \"max_acceleration\": 1.0,\n  \"clearance\": 1.0\n}\n",
                flight_height, sensor_range, decimal_text(10 * res * res).c_str(), decimal_text(4 * res).c_str(),
                decimal_text(40 * res * res).c_str());
  return buf;
}

inline std::string map_json(const std::string& name, const std::string& description, double res, bool mask,
                     int start_col, int start_row) {
  std::string s = "{\n  \"schema\": \"gs-map/2\",\n  \"name\": \"" + name + "\",\n  \"description\": \"" +
                  description + "\",\n  \"elevation\": {\"file\": \"elevation.png\", \"scale\": 0.01, \"offset\": -10},\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "  \"resolution\": %g,\n  \"origin\": [0, 0],\n", res);
  s += buf;
  if (mask) {
    s += "  \"classification\": {\"height_rule\": false, \"grow\": " + decimal_text(res) + ", \"border\": " +
         decimal_text(2 * res) + "},\n";
    s += "  \"mask\": {\"file\": \"mask.png\", \"wall_threshold\": 100, \"vegetation\": true, \"shrub_height\": 0.5},\n";
  } else {
    s += "  \"classification\": {\"height_rule\": true, \"wall_height\": 1.0, \"flat_height\": 0.3, \"grow\": " +
         decimal_text(res) + ", \"border\": " + decimal_text(2 * res) + "},\n";
  }
  std::snprintf(buf, sizeof buf, "  \"start\": {\"col\": %d, \"row\": %d},\n", start_col, start_row);
  s += buf;
  s += "  \"mission\": \"mission.json\"\n}\n";
  return s;
}

}  // namespace gs_mapgen
