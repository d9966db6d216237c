#include "testing/raster_synthetic.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace gs::testing {

Grid<Terrain> random_blob_terrain(uint32_t seed, int cols, int rows, int holes) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Grid<Terrain> t(cols, rows, Terrain::wall);
  const double m = std::min(cols, rows);
  // The blob: a chain of overlapping disks so it stays connected.
  double x = cols / 2.0, y = rows / 2.0;
  for (int k = 0; k < 8; ++k) {
    const double r = m * (0.15 + 0.12 * u(rng));
    for (int row = 0; row < rows; ++row)
      for (int col = 0; col < cols; ++col)
        if (std::hypot(col - x, row - y) <= r) t.at(col, row) = Terrain::free;
    x = std::clamp(x + (u(rng) - 0.5) * r * 1.6, m * 0.25, cols - m * 0.25);
    y = std::clamp(y + (u(rng) - 0.5) * r * 1.6, m * 0.25, rows - m * 0.25);
  }
  for (int h = 0; h < holes; ++h) {
    const double cx = cols * (0.1 + 0.8 * u(rng)), cy = rows * (0.1 + 0.8 * u(rng));
    const double r = 2 + m * 0.05 * u(rng);
    const bool disk = u(rng) < 0.5;
    for (int row = 0; row < rows; ++row)
      for (int col = 0; col < cols; ++col) {
        const bool in = disk ? std::hypot(col - cx, row - cy) <= r
                             : std::abs(col - cx) <= r && std::abs(row - cy) <= r * 0.6;
        if (in && t.at(col, row) == Terrain::free) t.at(col, row) = Terrain::obstacle;
      }
  }
  return t;
}

namespace {

Ring noisy_circle(std::mt19937& rng, double cx, double cy, double r, int n, double noise, bool ccw) {
  std::uniform_real_distribution<double> u(-1, 1);
  const int k = 3 + static_cast<int>(rng() % 5);
  const double phase = u(rng) * M_PI;
  Ring ring;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const double rr = r * (1 + 0.15 * std::sin(k * a + phase) + noise * u(rng));
    ring.emplace_back(cx + rr * std::cos(a), cy + rr * std::sin(a));
  }
  if (!ccw) std::reverse(ring.begin(), ring.end());
  return ring;
}

}  // namespace

PolygonWithHoles random_polygon(uint32_t seed, double radius, int n, int holes) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  PolygonWithHoles p;
  // Radius stays within radius · [1 − 0.15 − 0.05, 1 + 0.2]: holes stay inside 0.75 · radius.
  p.outer = noisy_circle(rng, 0, 0, radius, n, 0.05, true);
  struct Disk {
    double x, y, r;
  };
  std::vector<Disk> placed;
  for (int tries = 0; tries < holes * 50 && static_cast<int>(placed.size()) < holes; ++tries) {
    const double r = radius * (0.03 + 0.07 * u(rng));
    const double a = 2 * M_PI * u(rng), d = (0.7 * radius - 1.25 * r) * std::sqrt(u(rng));
    const Disk c{d * std::cos(a), d * std::sin(a), r};
    bool clear = d + 1.25 * c.r < 0.7 * radius;
    for (const Disk& o : placed) clear = clear && std::hypot(c.x - o.x, c.y - o.y) > 1.25 * (c.r + o.r) + radius * 0.01;
    if (!clear) continue;
    placed.push_back(c);
    p.holes.push_back(noisy_circle(rng, c.x, c.y, c.r, std::max(8, n / 8), 0.05, false));
  }
  return p;
}

}  // namespace gs::testing
