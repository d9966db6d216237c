#pragma once
// Rasters and the one mapping between raster cells and world coordinates.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace gs {

struct Cell {
  int col = 0, row = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

// Georeferencing of a north-up raster: `origin_x, origin_y` are the world coordinates of the
// top-left corner of cell (0, 0); rows grow southwards. A cell's world position is its centre.
struct GeoTransform {
  double origin_x = 0;
  double origin_y = 0;
  double resolution = 1;  // metres per cell, > 0
  std::string crs;        // WKT or "EPSG:n"; empty when unknown

  Point2 cell_centre(int col, int row) const {
    return {origin_x + (col + 0.5) * resolution, origin_y - (row + 0.5) * resolution};
  }
  Point2 cell_centre(Cell c) const { return cell_centre(c.col, c.row); }
  // The cell containing world point p (may be outside the raster).
  Cell cell_of(double x, double y) const {
    return {static_cast<int>(std::floor((x - origin_x) / resolution)),
            static_cast<int>(std::floor((origin_y - y) / resolution))};
  }
  Cell cell_of(const Point2& p) const { return cell_of(p.x(), p.y()); }
};

template <class T>
struct Grid {
  int cols = 0, rows = 0;
  std::vector<T> data;  // row-major

  Grid() = default;
  Grid(int c, int r, T fill = T{}) : cols(c), rows(r), data(static_cast<size_t>(c) * r, fill) {}

  bool inside(int c, int r) const { return c >= 0 && r >= 0 && c < cols && r < rows; }
  bool inside(Cell c) const { return inside(c.col, c.row); }
  size_t index(int c, int r) const { return static_cast<size_t>(r) * cols + c; }
  T& at(int c, int r) { return data[index(c, r)]; }
  const T& at(int c, int r) const { return data[index(c, r)]; }
  T& operator[](Cell c) { return at(c.col, c.row); }
  const T& operator[](Cell c) const { return at(c.col, c.row); }
  size_t size() const { return data.size(); }
};

// What a ground target may do in a cell.
enum class Terrain : uint8_t {
  free = 0,        // traversable, does not block sight beyond its height
  vegetation = 1,  // traversable, blocks sight up to the shrub height above the ground
  obstacle = 2,    // not traversable
  wall = 3,        // not traversable
};

inline bool traversable(Terrain t) { return t == Terrain::free || t == Terrain::vegetation; }

// Everything later stages need of a map: heights, classes and georeferencing.
struct Terrain25D {
  Grid<float> height;         // metres
  Grid<Terrain> terrain;      // classification
  Grid<uint8_t> reachable;    // 1 for the cells of E: traversable and connected to the start
  GeoTransform geo;
  double shrub_height = 0.0;  // metres that vegetation adds to what blocks sight
};

}  // namespace gs
