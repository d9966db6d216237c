#include "testing/terrain_reference.h"

#include <cstdlib>

namespace gs::testing {

void reference_ray(Cell a, Cell b, std::vector<Cell>& ray) {
  const int dc = b.col - a.col, dr = b.row - a.row;
  const int adc = std::abs(dc), adr = std::abs(dr);
  const int sc = dc < 0 ? -1 : 1, sr = dr < 0 ? -1 : 1;
  const bool x_major = adc >= adr;
  const int n = x_major ? adc : adr, m = x_major ? adr : adc;
  ray.clear();
  ray.push_back(a);
  long acc = n;  // 2n · (fractional part + 1/2) of the minor coordinate
  int minor = 0;
  for (int i = 1; i <= n; ++i) {
    acc += 2L * m;
    while (acc >= 2L * n) {
      ++minor;
      acc -= 2L * n;
    }
    ray.push_back(x_major ? Cell{a.col + sc * i, a.row + sr * minor}
                          : Cell{a.col + sc * minor, a.row + sr * i});
  }
}

std::vector<Cell> reference_ray(Cell a, Cell b) {
  std::vector<Cell> ray;
  reference_ray(a, b, ray);
  return ray;
}

bool reference_detects(const Terrain25D& t, double flight_height, double sensor_range,
                       double target_height, Cell p, Cell q, std::vector<Cell>& ray) {
  if (!t.height.inside(q) || !traversable(t.terrain[q])) return false;
  const double rc = sensor_range / t.geo.resolution;
  const double dc = q.col - p.col, dr = q.row - p.row;
  if (dc * dc + dr * dr > rc * rc + 1e-9) return false;
  reference_ray(p, q, ray);
  const int n = static_cast<int>(ray.size()) - 1;
  const double ze = static_cast<double>(t.height[p]) + flight_height;
  const double zt = static_cast<double>(t.height[q]) + target_height;
  for (int i = 1; i < n; ++i) {
    const Cell c = ray[i];
    double block = t.height[c];
    if (t.terrain[c] == Terrain::vegetation) block += t.shrub_height;
    if (block > ze + (zt - ze) * i / n) return false;
  }
  return true;
}

}  // namespace gs::testing
