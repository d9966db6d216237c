#include "testing/terrain_synthetic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace gs::testing {

Terrain25D flat_terrain(int cols, int rows, double resolution, float height) {
  Terrain25D t;
  t.height = Grid<float>(cols, rows, height);
  t.terrain = Grid<Terrain>(cols, rows, Terrain::free);
  t.geo.origin_x = 0;
  t.geo.origin_y = rows * resolution;
  t.geo.resolution = resolution;
  return t;
}

void paint_block(Terrain25D& terrain, int c0, int r0, int c1, int r1, float height, Terrain kind) {
  c0 = std::max(c0, 0);
  r0 = std::max(r0, 0);
  c1 = std::min(c1, terrain.height.cols - 1);
  r1 = std::min(r1, terrain.height.rows - 1);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      terrain.height.at(c, r) = height;
      terrain.terrain.at(c, r) = kind;
    }
}

Terrain25D random_terrain(uint64_t seed, int cols, int rows, const RandomTerrainOptions& o) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Terrain25D t = flat_terrain(cols, rows, o.resolution);
  t.shrub_height = o.shrub_height;

  struct Hill {
    double c, r, sigma, amp;
  };
  std::vector<Hill> hills;
  for (int i = 0; i < o.hills; ++i)
    hills.push_back({u01(rng) * cols, u01(rng) * rows, 3.0 + u01(rng) * std::max(cols, rows) / 4.0,
                     (u01(rng) * 2 - 0.5) * o.hill_height});
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      double h = 0;
      for (const Hill& hl : hills) {
        double dc = c - hl.c, dr = r - hl.r;
        h += hl.amp * std::exp(-(dc * dc + dr * dr) / (2 * hl.sigma * hl.sigma));
      }
      h += o.noise * u01(rng);
      t.height.at(c, r) = static_cast<float>(h);
    }
  auto block = [&](double max_size) {
    int w = 1 + static_cast<int>(u01(rng) * max_size), hgt = 1 + static_cast<int>(u01(rng) * max_size);
    int c0 = static_cast<int>(u01(rng) * cols), r0 = static_cast<int>(u01(rng) * rows);
    return std::array<int, 4>{c0, r0, c0 + w - 1, r0 + hgt - 1};
  };
  for (int i = 0; i < o.vegetation; ++i) {
    auto b = block(std::max(cols, rows) / 5.0);
    for (int r = std::max(0, b[1]); r <= std::min(rows - 1, b[3]); ++r)
      for (int c = std::max(0, b[0]); c <= std::min(cols - 1, b[2]); ++c)
        t.terrain.at(c, r) = Terrain::vegetation;
  }
  for (int i = 0; i < o.buildings; ++i) {
    auto b = block(std::max(cols, rows) / 6.0);
    float base = t.height.at(std::clamp(b[0], 0, cols - 1), std::clamp(b[1], 0, rows - 1));
    float h = base + static_cast<float>(1.0 + u01(rng) * o.building_height);
    bool thin = u01(rng) < 0.5;  // half of them are one-cell walls, the rest solid blocks
    if (thin) {
      if (u01(rng) < 0.5)
        paint_block(t, b[0], b[1], b[2], b[1], h, Terrain::wall);
      else
        paint_block(t, b[0], b[1], b[0], b[3], h, Terrain::wall);
    } else {
      paint_block(t, b[0], b[1], b[2], b[3], h, Terrain::obstacle);
    }
  }
  if (o.quantum > 0)
    for (float& h : t.height.data)
      h = static_cast<float>(std::round(h / o.quantum) * o.quantum);
  return t;
}

Terrain25D corridor_with_grooves(const CorridorOptions& o) {
  const int rows = o.width + 2;
  Terrain25D t = flat_terrain(o.length, rows, o.resolution);
  paint_block(t, 0, 0, o.length - 1, 0, static_cast<float>(o.wall_height), Terrain::wall);
  paint_block(t, 0, rows - 1, o.length - 1, rows - 1, static_cast<float>(o.wall_height),
              Terrain::wall);
  for (int g = 0; g < o.grooves; ++g) {
    int c0 = (g + 1) * o.length / (o.grooves + 1) - o.groove_width / 2;
    paint_block(t, c0, 1, c0 + o.groove_width - 1, rows - 2, static_cast<float>(-o.groove_depth),
                Terrain::free);
  }
  return t;
}

}  // namespace gs::testing
