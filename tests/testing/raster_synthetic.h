#pragma once
// Seeded synthetic inputs for the gs-polygonize and gs-simplify tests.
#include <cstdint>

#include "core/formats.h"
#include "core/raster.h"

namespace gs::testing {

// A cols × rows terrain: wall outside a random union of disks (the blob), free inside, with
// `holes` random obstacle disks and rectangles inside it. Deterministic for a seed.
Grid<Terrain> random_blob_terrain(uint32_t seed, int cols, int rows, int holes);

// A polygon with holes in world metres: a star-shaped noisy outer ring around (0, 0) of mean
// radius `radius` with `n` vertices, and up to `holes` noisy circular holes that keep clear of
// each other and of the outer ring. Valid (CCW outer, CW holes, no contacts).
PolygonWithHoles random_polygon(uint32_t seed, double radius, int n, int holes);

}  // namespace gs::testing
