#pragma once
// Synthetic 2.5D terrains for tests and benchmarks. Every generator is deterministic for a seed.
#include <cstdint>

#include "core/raster.h"

namespace gs::testing {

// A flat, all-free terrain of cols × rows cells at `height` metres. World (0, 0) is the south-west
// (bottom-left) corner: x ∈ [0, cols·res], y ∈ [0, rows·res].
Terrain25D flat_terrain(int cols, int rows, double resolution = 0.15, float height = 0.0f);

// Sets cells [c0, c1] × [r0, r1] (inclusive, clipped to the raster) to `height` and `kind`.
void paint_block(Terrain25D& terrain, int c0, int r0, int c1, int r1, float height, Terrain kind);

struct RandomTerrainOptions {
  double resolution = 0.15;
  int hills = 6;              // smooth Gaussian bumps
  double hill_height = 3.0;   // metres, largest bump amplitude
  int buildings = 6;          // rectangular wall blocks
  double building_height = 8.0;
  int vegetation = 4;         // rectangular vegetation patches
  double shrub_height = 0.8;
  double noise = 0.3;         // uniform per-cell noise amplitude, metres
  double quantum = 0.0;       // > 0: heights rounded to multiples (0.05 mimics 8-bit maps; ties!)
};
// Hills plus noise, buildings as walls, vegetation patches; free elsewhere.
Terrain25D random_terrain(uint64_t seed, int cols, int rows, const RandomTerrainOptions& options = {});

// The paper's "corridor with grooves": a horizontal corridor `width` cells wide between walls of
// `wall_height`, crossed by `grooves` vertical trenches `groove_width` cells wide and
// `groove_depth` metres deep, evenly spaced. Trenches are free cells (targets may hide there).
struct CorridorOptions {
  int length = 200;
  int width = 40;
  int grooves = 3;
  int groove_width = 2;
  double groove_depth = 2.0;
  double wall_height = 5.0;
  double resolution = 0.15;
};
Terrain25D corridor_with_grooves(const CorridorOptions& options = {});

}  // namespace gs::testing
