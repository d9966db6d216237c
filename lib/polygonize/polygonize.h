#pragma once
// gs-polygonize: the alpha-shape polygon of the reachable free space E (classification and E
// itself are in core/terrain.h) (DESIGN §3). Choices where DESIGN is silent: docs/polygons.md.
#include <cstddef>
#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

#include "core/error.h"
#include "core/formats.h"
#include "core/json_io.h"
#include "core/mission.h"
#include "core/raster.h"

namespace gs::polygonize {


// Which cell centres the alpha shape is built from.
enum class PointSet {
  free_cells,      // the centres of E; the polygon is the largest alpha-shape component
  non_free_cells,  // the centres of every cell outside E (the authors' way); the polygon is the
                   // largest bounded region the alpha shape leaves uncovered
};

struct PolygonizeOptions {
  PointSet points = PointSet::free_cells;
  // Far from the boundary of E (more than 2√α + 2 cells), use only a lattice of the cells whose
  // triangles are certainly in the alpha shape: same polygon, far fewer points.
  bool thin_interior = true;
};

struct PolygonizeStats {
  size_t free_cells = 0;        // |E|
  size_t no_data_cells = 0;     // cells of the map without data (walls); set by the caller, who read the map
  size_t vertices = 0;          // outer + holes
  size_t holes = 0;
  double area_cells = 0;        // polygon area (outer − holes) in cells²
  size_t input_points = 0;      // points given to the alpha shape
  size_t regions = 0;           // candidate regions (components) found; the largest is kept
  size_t pinches_split = 0;     // vertices where the region touched itself, split apart
  size_t e_cells_outside = 0;   // cells of E whose centre is outside the closed polygon
  size_t other_cells_inside = 0;  // cells not in E whose centre is strictly inside the polygon
  double seconds_alpha = 0;     // time spent building the alpha shape
};

// Alpha shape (CGAL Alpha_shape_2, regularized; `alpha_cells2` is CGAL's α, a squared radius in
// cells²) of cell centres, its boundary extracted as rings: outer counter-clockwise, holes
// clockwise, none self-intersecting and no two rings touching (where the alpha shape touches
// itself at a single cell centre, each side gets its own copy of that vertex, nudged a small
// fraction of a cell into its own side). World coordinates via GeoTransform::cell_centre.
PolygonWithHoles polygonize(const Grid<uint8_t>& free_space, const GeoTransform& geo,
                            double alpha_cells2, PolygonizeStats* stats = nullptr);
PolygonWithHoles polygonize(const Grid<uint8_t>& free_space, const GeoTransform& geo,
                            double alpha_cells2, const PolygonizeOptions& options,
                            PolygonizeStats* stats = nullptr);

// The informative "stats" object of a gs-polygon/1 document.
Json stats_json(const PolygonizeStats& s);

// Rasterizes `polygon` on the grid of `geo` (cols × rows) and compares it with `free_space`:
// fills stats->e_cells_outside / other_cells_inside. Used by polygonize and by tests.
void compare_with_free_space(const PolygonWithHoles& polygon, const Grid<uint8_t>& free_space,
                             const GeoTransform& geo, PolygonizeStats& stats);

}  // namespace gs::polygonize
