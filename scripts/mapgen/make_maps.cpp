// Generates the bundled maps (maps/corridor, maps/corridor-grooves, maps/town) from a fixed seed:
// running it again reproduces the committed files byte for byte. Usage: gs-make-maps OUTPUT_DIR
// (--help: usage, exit 0; anything else starting with '-': exit 2)
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace {

namespace fs = std::filesystem;

// Heights are stored in centimetres in a 16-bit PNG (map.json: scale 0.01); the floor sits at
// 10 m so that grooves can go below it.
constexpr double kFloor = 10.0;
constexpr double kScale = 0.01;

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

const cv::Scalar kRed(0, 0, 255), kGreen(0, 200 + 55, 0);

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string mission_json(double sensor_range, double flight_height) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\n  \"schema\": \"gs-mission/1\",\n  \"flight_height\": %g,\n  \"sensor_range\": %g,\n"
                "  \"target_height\": 0.2,\n  \"alpha\": 10,\n  \"epsilon\": 4,\n  \"min_hole_area\": 40,\n"
                "  \"max_speed\": 1.0,\n  \"max_acceleration\": 1.0,\n  \"clearance\": 1.0\n}\n",
                flight_height, sensor_range);
  return buf;
}

// A corridor 10 m wide around a 20 m square block, closed at one place by a wall so that the free
// space is simply connected: a "C" shaped corridor, as in the paper's simple corridor.
MapCanvas corridor(bool grooves, std::mt19937& rng) {
  const double res = 0.2, size = 44.0;
  MapCanvas m(int(size / res), int(size / res), res, true);
  m.noise(rng, 0.02);
  m.box(0, 0, size, 2, kFloor + 3, &kRed);            // outer walls
  m.box(0, size - 2, size, size, kFloor + 3, &kRed);
  m.box(0, 0, 2, size, kFloor + 3, &kRed);
  m.box(size - 2, 0, size, size, kFloor + 3, &kRed);
  m.box(12, 12, 32, 32, kFloor + 4, &kRed);           // central block
  m.box(20, 32, 21, size, kFloor + 3, &kRed);         // the wall that cuts the ring
  if (grooves) {
    // Trenches 0.6 m wide and 1 m deep across the corridor: a target inside is hidden from UAVs
    // that are not nearly above it.
    for (double x = 5; x < 40; x += 5) {
      if (x > 11 && x < 33) continue;
      m.box(x, 2, x + 0.6, 12, kFloor - 1.0);
      m.box(x, 32, x + 0.6, 42, kFloor - 1.0);
    }
    for (double y = 5; y < 40; y += 5) {
      if (y > 11 && y < 33) continue;
      m.box(2, y, 12, y + 0.6, kFloor - 1.0);
      m.box(32, y, 42, y + 0.6, kFloor - 1.0);
    }
  }
  return m;
}

// City blocks of several heights between streets; some blocks are hollow with a closed courtyard,
// which no target can reach and which therefore becomes a hole. A few trees (vegetation).
MapCanvas town(std::mt19937& rng) {
  const double res = 0.25, size = 100.0;
  MapCanvas m(int(size / res), int(size / res), res, false);
  m.noise(rng, 0.02);
  std::uniform_real_distribution<double> storey(4.0, 15.0), jitter(-1.0, 1.0);
  std::bernoulli_distribution hollow(0.35), skip(0.12);
  const double street = 8.0, block = 16.0, margin = 6.0;
  for (int by = 0; by < 4; ++by)
    for (int bx = 0; bx < 4; ++bx) {
      if (skip(rng)) continue;  // a square
      double x0 = margin + bx * (block + street) + jitter(rng), y0 = margin + by * (block + street) + jitter(rng);
      double x1 = x0 + block + jitter(rng), y1 = y0 + block + jitter(rng);
      double h = kFloor + storey(rng);
      m.box(x0, y0, x1, y1, h);
      if (hollow(rng)) m.box(x0 + 4, y0 + 4, x1 - 4, y1 - 4, kFloor + jitter(rng) * 0.05);
    }
  return m;
}

std::string map_json(const std::string& name, const std::string& description, double res, bool mask,
                     int start_col, int start_row) {
  std::string s = "{\n  \"schema\": \"gs-map/1\",\n  \"name\": \"" + name + "\",\n  \"description\": \"" +
                  description + "\",\n  \"elevation\": {\"file\": \"elevation.png\", \"scale\": 0.01, \"offset\": -10},\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "  \"resolution\": %g,\n  \"origin\": [0, 0],\n", res);
  s += buf;
  if (mask) {
    s += "  \"classification\": {\"height_rule\": false, \"grow\": 1, \"border\": 2},\n";
    s += "  \"mask\": {\"file\": \"mask.png\", \"wall_threshold\": 100, \"vegetation\": true, \"shrub_height\": 0.5},\n";
  } else {
    s += "  \"classification\": {\"height_rule\": true, \"wall_height\": 1.0, \"flat_height\": 0.3, \"grow\": 1, \"border\": 2},\n";
  }
  std::snprintf(buf, sizeof buf, "  \"start\": {\"col\": %d, \"row\": %d},\n", start_col, start_row);
  s += buf;
  s += "  \"mission\": \"mission.json\"\n}\n";
  return s;
}

}  // namespace

constexpr const char* kUsage =
    "usage: gs-make-maps OUTPUT_DIR\n"
    "Writes the bundled maps corridor, corridor-grooves and town (map.json, mission.json and rasters)\n"
    "into OUTPUT_DIR, the same bytes on every run (scripts/generate-maps: gs-make-maps maps).\n";

int main(int argc, char** argv) {
  const std::string arg = argc == 2 ? argv[1] : "";
  if (arg == "-h" || arg == "--help") {
    std::cout << kUsage;
    return 0;
  }
  // Anything that looks like an option is a mistake, not a folder to fill with maps; a folder
  // that really starts with '-' can be given as ./-name.
  if (argc != 2 || arg.empty() || arg[0] == '-') {
    std::cerr << "gs-make-maps: error: "
              << (argc != 2 ? "expected one OUTPUT_DIR" : "unknown option " + arg) << " (see gs-make-maps --help)\n";
    return 2;
  }
  const fs::path out = arg;
  {
    std::mt19937 rng(20130506);
    corridor(false, rng).write(out / "corridor");
    write_text(out / "corridor" / "map.json",
               map_json("corridor", "A C-shaped corridor 10 m wide around a 20 m square block", 0.2, true, 25, 25));
    write_text(out / "corridor" / "mission.json", mission_json(4.2, 6.0));
  }
  {
    std::mt19937 rng(20130506);
    corridor(true, rng).write(out / "corridor-grooves");
    write_text(out / "corridor-grooves" / "map.json",
               map_json("corridor-grooves", "The corridor with 0.6 m wide, 1 m deep grooves across it", 0.2, true, 40, 40));
    write_text(out / "corridor-grooves" / "mission.json", mission_json(4.2, 6.0));
  }
  {
    std::mt19937 rng(4242);
    town(rng).write(out / "town");
    write_text(out / "town" / "map.json",
               map_json("town", "An artificial town: blocks of several heights, streets, closed courtyards", 0.25, false, 8, 8));
    write_text(out / "town" / "mission.json", mission_json(4.2, 6.0));
  }
  return 0;
}
