#include "simplify/simplify.h"

namespace gs::simplify {

Json stats_json(const SimplifyStats& s) {
  Json j;
  j["vertices_before"] = s.vertices_before;
  j["holes_before"] = s.holes_before;
  j["dropped_holes"] = s.dropped_holes;
  j["vertices_after"] = s.vertices_after;
  j["outer_vertices_after"] = s.outer_vertices_after;
  j["hole_vertices_after"] = s.hole_vertices_after;
  j["holes_after"] = s.holes_after;
  j["refinements"] = s.refinements;
  j["bridges"] = s.bridges;
  j["bridged_vertices"] = s.bridged_vertices;
  return j;
}

}  // namespace gs::simplify
