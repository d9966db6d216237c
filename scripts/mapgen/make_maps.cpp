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

#include "canvas.h"

namespace {

using namespace gs_mapgen;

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
    write_text(out / "corridor" / "mission.json", mission_json(4.2, 6.0, 0.2));
  }
  {
    std::mt19937 rng(20130506);
    corridor(true, rng).write(out / "corridor-grooves");
    write_text(out / "corridor-grooves" / "map.json",
               map_json("corridor-grooves", "The corridor with 0.6 m wide, 1 m deep grooves across it", 0.2, true, 40, 40));
    write_text(out / "corridor-grooves" / "mission.json", mission_json(4.2, 6.0, 0.2));
  }
  {
    std::mt19937 rng(4242);
    town(rng).write(out / "town");
    write_text(out / "town" / "map.json",
               map_json("town", "An artificial town: blocks of several heights, streets, closed courtyards", 0.25, false, 8, 8));
    write_text(out / "town" / "mission.json", mission_json(4.2, 6.0, 0.25));
  }
  return 0;
}
