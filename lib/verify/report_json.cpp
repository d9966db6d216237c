// The body of gs-verify/1 (schemas/verify.schema.json).
#include "verify/verify.h"

namespace gs::verify {

namespace {

Json cell_json(Cell c) { return Json::array({c.col, c.row}); }

}  // namespace

Json verify_body(const VerifyReport& r) {
  Json j = Json::object();
  j["source"] = r.source;
  j["guarantee"] = r.guarantee;
  j["uavs"] = r.uavs;
  j["free_cells"] = r.free_cells;
  j["cell_area"] = r.cell_area;
  j["samples"] = r.samples;
  j["start_time"] = r.start_time;
  j["end_time"] = r.end_time;
  j["contaminated_cells"] = r.contaminated_cells;
  j["contaminated_area"] = static_cast<double>(r.contaminated_cells) * r.cell_area;
  j["region_count"] = r.region_count;
  Json regions = Json::array();
  for (const auto& g : r.regions)
    regions.push_back(Json{{"cells", g.cells},
                           {"area", g.area},
                           {"cell", cell_json(g.cell)},
                           {"position", to_json(g.position)},
                           {"min", to_json(g.min)},
                           {"max", to_json(g.max)}});
  j["regions"] = regions;
  j["all_clear_time"] = r.all_clear_time ? Json(*r.all_clear_time) : Json(nullptr);
  auto recontamination = [&](const std::optional<Recontamination>& event) {
    if (!event) return Json(nullptr);
    const Recontamination& f = *event;
    return Json{{"t", f.t},
                {"sample", f.sample},
                {"cell", cell_json(f.cell)},
                {"position", to_json(f.position)},
                {"cells", f.cells},
                {"kind", f.kind},
                {"uavs", f.uavs},
                {"left_by", f.left_by},
                {"distance", f.distance},
                {"cause", f.cause}};
  };
  j["first_recontamination"] = recontamination(r.first_recontamination);
  j["lasting_recontamination"] = recontamination(r.lasting_recontamination);
  j["recontamination_events"] = r.recontamination_events;
  j["recontaminated_cells"] = r.recontaminated_cells;
  Json curve = Json::array();
  for (const auto& p : r.cleared_fraction) curve.push_back(Json::array({p.t, p.cleared}));
  j["cleared_fraction"] = curve;
  j["summary"] = failure_summary(r);
  j["stats"] = Json{{"detection_sets", r.detection_sets}};
  return j;
}

}  // namespace gs::verify
