// Seeded maps unlike the bundled ones, for testing that the guarantee is a property of the
// planner and not of the maps it was tuned on: city blocks with courtyards and narrow passages,
// forest canopy over speckled ground, slopes and terraces; at any resolution, with the mission's
// lengths kept in metres (Freiburg's mission, converted to cells for this resolution).
// Usage: gs-make-terrain KIND SEED OUTPUT_DIR [RESOLUTION]   (KIND: city, forest, terraces;
// RESOLUTION in metres per cell, default 0.15). The same arguments write the same bytes.
#include <cstdint>
#include <iostream>
#include <string>

#include "canvas.h"

namespace {

using namespace gs_mapgen;

// Every feature has a width in metres and at least a few cells: at 2 m per cell a 1.5 m alley
// would vanish into the two-cell border and the one-cell growth of obstacles, and so would its test.
struct Scale {
  double res;
  double at_least(double metres, double cells) const { return std::max(metres, cells * res); }
};

// Side of the square map: a few hundred cells at fine resolutions, 60–100 m at coarse ones, so a
// test over many seeds stays short.
double map_size(double res) { return std::clamp(240 * res, 36.0, 100.0); }

// A plaza in the top-left corner, where the start cell is: the free space is never empty.
double plaza(const Scale& s) { return s.at_least(9, 12); }

// City blocks on a jittered grid, 3–20 m high, streets 2.5–7 m wide. Some blocks are hollow: their
// courtyard is closed (a hole of the free space) or opened by a gate a few metres wide; some are
// cut by an alley. Classified by the height rule, as a DSM without a mask would be.
MapCanvas city(std::mt19937& rng, const Scale& s) {
  const double size = map_size(s.res);
  MapCanvas m(int(size / s.res), int(size / s.res), s.res, false);
  m.noise(rng, 0.02);
  std::uniform_real_distribution<double> street(s.at_least(2.5, 5), s.at_least(7, 7)), block(8, 18),
      storey(3, 20), unit(0, 1);
  double y = plaza(s);
  while (y < size - 8) {
    const double depth = block(rng), gap_y = street(rng);
    double x = unit(rng) < 0.5 ? plaza(s) : street(rng);
    while (x < size - 8) {
      const double width = block(rng), gap_x = street(rng);
      const double x1 = std::min(x + width, size), y1 = std::min(y + depth, size);
      const double h = kFloor + storey(rng);
      if (unit(rng) < 0.85) {
        m.box(x, y, x1, y1, h);
        const double wall = s.at_least(2, 4);
        const double roll = unit(rng);
        if (roll < 0.45 && x1 - x > 3 * wall && y1 - y > 3 * wall) {
          m.box(x + wall, y + wall, x1 - wall, y1 - wall, kFloor + unit(rng) * 0.02);  // courtyard
          if (roll < 0.3) {  // a gate through one side
            const double gate = s.at_least(1.5 + 2 * unit(rng), 4), mid = x + (x1 - x) * (0.3 + 0.4 * unit(rng));
            m.box(mid - gate / 2, y1 - wall - s.res, mid + gate / 2, y1 + s.res, kFloor);
          }
        } else if (roll < 0.65) {  // an alley across the block
          const double alley = s.at_least(1.2 + 2 * unit(rng), 4), mid = y + (y1 - y) * (0.3 + 0.4 * unit(rng));
          m.box(x - s.res, mid - alley / 2, x1 + s.res, mid + alley / 2, kFloor);
        }
      }
      x += width + gap_x;
    }
    y += depth + gap_y;
  }
  return m;
}

// A forest: gently rolling ground, canopies as vegetation (traversable, hiding what is under them
// up to a shrub height of 0.5–1.5 m), trunks and rocks as walls, and speckle: single cells of the
// ground 0.1–1 m lower or higher than their neighbours, as drop-outs of a laser DSM are. Walls and
// vegetation come from the class mask, as on Freiburg.
MapCanvas forest(std::mt19937& rng, const Scale& s, double* shrub_height) {
  const double size = map_size(s.res);
  MapCanvas m(int(size / s.res), int(size / s.res), s.res, true);
  std::uniform_real_distribution<double> unit(0, 1);
  const double kx = 2 * M_PI / (20 + 30 * unit(rng)), ky = 2 * M_PI / (20 + 30 * unit(rng));
  const double amplitude = 0.3 + 1.2 * unit(rng), phase = 6.3 * unit(rng);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c)
      m.height.at<double>(r, c) += amplitude * std::sin(kx * c * s.res + phase) * std::cos(ky * r * s.res);
  *shrub_height = std::round((0.5 + unit(rng)) * 10) / 10;
  const int trees = int(size * size / 60);
  for (int k = 0; k < trees; ++k) {
    const double cx = size * unit(rng), cy = size * unit(rng);
    if (cx < plaza(s) && cy < plaza(s)) continue;
    const double radius = s.at_least(1.5 + 2.5 * unit(rng), 1.5);
    m.disc(cx, cy, radius, kGreen);
    if (unit(rng) < 0.5) m.disc(cx, cy, s.at_least(0.3, 0.6), kRed);  // the trunk
  }
  for (int k = 0; k < trees / 6; ++k) {  // rocks
    const double cx = size * unit(rng), cy = size * unit(rng);
    if (cx < plaza(s) && cy < plaza(s)) continue;
    m.disc(cx, cy, s.at_least(0.5 + 1.5 * unit(rng), 1), kRed);
    m.raise_disc(cx, cy, s.at_least(0.5 + 1.5 * unit(rng), 1), 1 + 2 * unit(rng));
  }
  std::bernoulli_distribution speckle(0.01), down(0.7);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c)
      if (speckle(rng)) m.height.at<double>(r, c) += (down(rng) ? -1 : 1) * (0.1 + 0.9 * unit(rng));
  return m;
}

// A hillside of terraces across a random direction: platforms separated by steps of 0.3–2.5 m
// (walls where higher than the height rule's wall height, a slope where lower), joined by ramps of
// slope 0.08, with a few houses on the platforms. Classified by the height rule.
MapCanvas terraces(std::mt19937& rng, const Scale& s) {
  const double size = map_size(s.res);
  MapCanvas m(int(size / s.res), int(size / s.res), s.res, false);
  std::uniform_real_distribution<double> unit(0, 1);
  const double angle = 0.2 + 1.1 * unit(rng), ux = std::cos(angle), uy = std::sin(angle);
  // Terrace k covers the distances along (ux, uy) from edge[k] to edge[k + 1].
  std::vector<double> edge{-1e9}, rise{0};
  for (double d = plaza(s) + 4 + 6 * unit(rng); d < 1.5 * size; d += 8 + 10 * unit(rng)) {
    edge.push_back(d);
    rise.push_back(rise.back() + 0.3 + 2.2 * unit(rng));
  }
  edge.push_back(1e9);
  // Where each step has its ramp: a band across the terrace direction, 4–8 m wide.
  std::vector<double> ramp_at, ramp_width;
  for (size_t k = 0; k < edge.size(); ++k) {
    ramp_at.push_back(size * (0.15 + 0.7 * unit(rng)));
    ramp_width.push_back(s.at_least(4 + 4 * unit(rng), 5));
  }
  constexpr double kRampSlope = 0.08;
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) {
      const double x = (c + 0.5) * s.res, y = (r + 0.5) * s.res;
      const double along = x * ux + y * uy, across = -x * uy + y * ux;
      size_t k = 1;
      while (along >= edge[k]) ++k;
      double h = rise[k - 1];
      // On a ramp the height climbs to the next terrace before its edge.
      if (k < rise.size() && std::abs(across - ramp_at[k]) < ramp_width[k] / 2) {
        const double climb = rise[k] - rise[k - 1], start = edge[k] - climb / kRampSlope;
        if (along > start) h += (along - start) * kRampSlope;
      }
      m.height.at<double>(r, c) += h;
    }
  m.noise(rng, 0.02);
  const int houses = int(size * size / 900);
  std::uniform_real_distribution<double> side(5, 12), storey(3, 9);
  for (int k = 0; k < houses; ++k) {
    const double x = plaza(s) + (size - plaza(s)) * unit(rng), y = plaza(s) + (size - plaza(s)) * unit(rng);
    const double base = m.height.at<double>(std::min(m.rows - 1, int(y / s.res)), std::min(m.cols - 1, int(x / s.res)));
    m.box(x, y, x + side(rng), y + side(rng), base + storey(rng));
  }
  return m;
}

// Freiburg's mission (maps/freiburg/mission.json), its metres kept: alpha 0.225 m² (10 cells² at
// 0.15 m) but at least 2 cells² (below that the alpha shape of the grid falls apart into single
// cells), epsilon 1.5 m, holes under 0.9 m² dropped.
std::string terrain_mission(double res) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\n  \"schema\": \"gs-mission/2\",\n"
                "  \"description\": \"Freiburg's mission in metres at %g m per cell\",\n"
                "  \"flight_height\": 6,\n  \"sensor_range\": 4.2,\n  \"target_height\": 0.2,\n"
                "  \"alpha\": %.6g,\n  \"epsilon\": %.6g,\n  \"min_hole_area\": %.6g,\n"
                "  \"max_speed\": 1.0,\n  \"max_acceleration\": 1.0,\n  \"clearance\": 1.0\n}\n",
                res, std::max(0.225, 2 * res * res), 1.5, 0.9);
  return buf;
}

std::string terrain_map(const std::string& name, const std::string& description, double res, bool mask,
                        double shrub_height) {
  const int start = int(std::lround(plaza(Scale{res}) / 2 / res));
  char buf[1024];
  std::string classification =
      mask ? "  \"classification\": {\"height_rule\": false, \"grow\": " + decimal_text(res) + ", \"border\": " +
                 decimal_text(2 * res) + "},\n"
             "  \"mask\": {\"file\": \"mask.png\", \"wall_threshold\": 100, \"vegetation\": true, \"shrub_height\": " +
                 shortest_text(shrub_height) + "},\n"
           : "  \"classification\": {\"height_rule\": true, \"wall_height\": 1.0, \"flat_height\": 0.3, \"grow\": " +
                 decimal_text(res) + ", \"border\": " + decimal_text(2 * res) + "},\n";
  std::snprintf(buf, sizeof buf,
                "{\n  \"schema\": \"gs-map/2\",\n  \"name\": \"%s\",\n  \"description\": \"%s\",\n"
                "  \"elevation\": {\"file\": \"elevation.png\", \"scale\": 0.01, \"offset\": -10},\n"
                "  \"resolution\": %g,\n  \"origin\": [0, 0],\n%s"
                "  \"start\": {\"col\": %d, \"row\": %d},\n  \"mission\": \"mission.json\"\n}\n",
                name.c_str(), description.c_str(), res, classification.c_str(), start, start);
  return buf;
}

constexpr const char* kUsage =
    "usage: gs-make-terrain KIND SEED OUTPUT_DIR [RESOLUTION]\n"
    "Writes a seeded map unlike the bundled ones into OUTPUT_DIR (map.json, mission.json, rasters):\n"
    "  city      blocks 3-20 m high, streets, courtyards closed or behind narrow gates, alleys\n"
    "  forest    rolling ground, tree canopy (vegetation), trunks and rocks, 0.1-1 m speckle\n"
    "  terraces  a hillside of platforms, steps of 0.3-2.5 m, ramps, houses\n"
    "SEED: a non-negative integer. RESOLUTION: metres per cell, 0.05 to 5 (default 0.15).\n"
    "The mission is Freiburg's, its lengths kept in metres. Same arguments, same bytes.\n";

int usage_error(const std::string& what) {
  std::cerr << "gs-make-terrain: error: " << what << " (see gs-make-terrain --help)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (argc != 4 && argc != 5) return usage_error("expected KIND SEED OUTPUT_DIR [RESOLUTION]");
  const std::string kind = argv[1], seed_text = argv[2], out = argv[3];
  if (kind != "city" && kind != "forest" && kind != "terraces") return usage_error("unknown KIND " + kind);
  if (seed_text.empty() || seed_text.find_first_not_of("0123456789") != std::string::npos || seed_text.size() > 9)
    return usage_error("SEED must be a non-negative integer, not " + seed_text);
  if (out.empty() || out[0] == '-') return usage_error("OUTPUT_DIR must not start with '-' (use ./" + out + ")");
  double res = 0.15;
  if (argc == 5) {
    char* end = nullptr;
    res = std::strtod(argv[4], &end);
    if (end == argv[4] || *end || !(res >= 0.05 && res <= 5)) return usage_error("RESOLUTION must be 0.05 to 5 metres");
  }
  const uint32_t seed = static_cast<uint32_t>(std::stoul(seed_text));
  std::mt19937 rng(seed * 3u + (kind == "city" ? 0u : kind == "forest" ? 1u : 2u));
  const Scale scale{res};
  double shrub = 0;
  MapCanvas canvas = kind == "city"     ? city(rng, scale)
                     : kind == "forest" ? forest(rng, scale, &shrub)
                                        : terraces(rng, scale);
  const fs::path dir = out;
  canvas.write(dir);
  const std::string name = kind + "-" + seed_text;
  write_text(dir / "map.json", terrain_map(name, "gs-make-terrain " + kind + " " + seed_text + " at " +
                                                     decimal_text(res) + " m per cell",
                                           res, kind == "forest", shrub));
  write_text(dir / "mission.json", terrain_mission(res));
  return 0;
}
