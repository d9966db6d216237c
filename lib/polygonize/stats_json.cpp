#include "polygonize/polygonize.h"

namespace gs::polygonize {

Json stats_json(const PolygonizeStats& s) {
  Json j;
  j["free_cells"] = s.free_cells;
  j["no_data_cells"] = s.no_data_cells;
  j["vertices"] = s.vertices;
  j["holes"] = s.holes;
  j["area_cells"] = s.area_cells;
  j["input_points"] = s.input_points;
  j["regions"] = s.regions;
  j["pinches_split"] = s.pinches_split;
  j["e_cells_outside"] = s.e_cells_outside;
  j["other_cells_inside"] = s.other_cells_inside;
  return j;
}

}  // namespace gs::polygonize
