#pragma once
// gs-simplify: topology-preserving Ramer–Douglas–Peucker, small holes dropped, holes bridged into
// one weakly simple polygon (DESIGN §3). Choices where DESIGN is silent: docs/polygons.md.
#include <cstddef>
#include <vector>

#include "core/error.h"
#include "core/formats.h"
#include "core/json_io.h"

namespace gs::simplify {

// Throws gs::Error with a one-line message unless: every ring has ≥ 3 vertices with finite
// coordinates and no two consecutive ones equal; no ring has zero area; the outer ring is
// counter-clockwise and holes clockwise; no ring intersects itself or another ring (not even by
// touching); every hole lies inside the outer ring and outside every other hole.
void validate(const PolygonWithHoles& polygon);

struct SimplifyStats {
  size_t vertices_before = 0;   // outer + holes of the input
  size_t holes_before = 0;
  size_t dropped_holes = 0;     // area below the minimum
  size_t vertices_after = 0;    // outer + kept holes after RDP
  size_t outer_vertices_after = 0;
  size_t hole_vertices_after = 0;
  size_t holes_after = 0;
  size_t refinements = 0;       // vertices put back to keep the rings simple and apart
  size_t bridges = 0;
  size_t bridged_vertices = 0;  // size of the bridged polygon
};

// RDP per ring with tolerance `epsilon_m`, keeping every ring simple, the rings apart and every
// hole on its side of every other ring (a segment that would break this gets the farthest vertex
// of its chain back, i.e. that part is re-simplified with a smaller ε). Holes whose area is
// below `min_hole_area_m2` (measured before simplification) are dropped first. Kept holes are
// bridged greedily: the hole closest to the boundary built so far (the outer ring at first)
// joins it by the shortest segment that crosses no ring or bridge. The input is validated.
SimplePolygon simplify(const PolygonWithHoles& polygon, double epsilon_m, double min_hole_area_m2,
                       SimplifyStats* stats = nullptr);

// The two stages of simplify() on their own (the polygon must be valid).
PolygonWithHoles simplify_rings(const PolygonWithHoles& polygon, double epsilon_m,
                                double min_hole_area_m2, SimplifyStats* stats = nullptr);
// Bridges `polygon`'s holes; reorders them into bridging order (bridges[k].hole == k).
SimplePolygon bridge(const PolygonWithHoles& polygon);

// The informative "stats" object of a gs-simple/1 document.
Json stats_json(const SimplifyStats& s);

// Signed area of a ring (positive when counter-clockwise).
double signed_area(const Ring& ring);

}  // namespace gs::simplify
