// The body of gs-certificate/1 (schemas/certificate.schema.json).
#include "certify/certificate.h"
#include "core/number.h"
#include "certify/report_json.h"

namespace gs::certify {


std::string certificate_summary(const CertificateReport& r, const GeoTransform& geo) {
  std::string s = "certified " + std::to_string(r.certified) + " of " + std::to_string(r.transitions) +
                  " transitions (tolerance " + shortest(r.tolerance) + " m)";
  if (!r.failures.empty()) {
    const TransitionFailure& f = r.failures.front();
    s += "; first failure: step " + std::to_string(f.step) + ", wave " + std::to_string(f.wave) + ", " +
         std::to_string(f.cells) + " cells beyond the ideal state, first at cell (" + std::to_string(f.cell.col) +
         ", " + std::to_string(f.cell.row) + ") = (" + metres(f.position.x()) + ", " +
         metres(f.position.y()) + ")";
    if (!f.uavs.empty()) {
      s += " near UAV " + std::to_string(f.uavs[0]);
      if (f.uavs.size() > 1) s += " and UAV " + std::to_string(f.uavs[1]);
    }
  }
  if (r.ideal_final_cells > 0) {
    const Point2 p = geo.cell_centre(*r.ideal_final_cell);
    s += "; the discrete plan leaves " + std::to_string(r.ideal_final_cells) + " cells contaminated, first at (" +
         metres(p.x()) + ", " + metres(p.y()) + ")";
  }
  return s;
}

Json certificate_body(const CertificateReport& r, const GeoTransform& geo) {
  auto cell_json = [](Cell c) { return Json::array({c.col, c.row}); };
  Json j = Json::object();
  j["certificate"] = r.certificate;
  j["tolerance"] = r.tolerance;
  j["uavs"] = r.uavs;
  j["steps"] = r.steps;
  j["transitions"] = r.transitions;
  j["certified"] = r.certified;
  j["waves"] = r.waves;
  j["free_cells"] = r.free_cells;
  j["ideal_final_cells"] = r.ideal_final_cells;
  j["ideal_final_cell"] = r.ideal_final_cell ? cell_json(*r.ideal_final_cell) : Json(nullptr);
  j["failure_count"] = r.failure_count;
  j["failed_cells"] = r.failed_cells;
  Json failures = Json::array();
  for (const TransitionFailure& f : r.failures)
    failures.push_back(Json{{"step", f.step},
                            {"wave", f.wave},
                            {"cells", f.cells},
                            {"cell", cell_json(f.cell)},
                            {"position", to_json(f.position)},
                            {"uavs", f.uavs},
                            {"door", cell_json(f.door)},
                            {"door_position", to_json(f.door_position)}});
  j["failures"] = failures;
  j["summary"] = certificate_summary(r, geo);
  return j;
}

}  // namespace gs::certify
