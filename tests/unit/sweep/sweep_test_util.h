#pragma once
// Shared set-up for the sweep tests: the internal stages run on a polygon as given (its
// coordinates are small, so no local frame is needed).
#include <chrono>
#include <memory>
#include <optional>

#include "core/formats.h"
#include "sweep/costs.h"
#include "sweep/geodesic.h"

namespace gs::sweep::test {

struct Model {
  std::unique_ptr<Geodesic> geo;
  std::unique_ptr<CostModel> costs;
  explicit Model(const BridgedPolygon& p, double range = 1.0)
      : geo(std::make_unique<Geodesic>(p.vertices)), costs(std::make_unique<CostModel>(*geo, range)) {}
};

}  // namespace gs::sweep::test

#include <map>
#include <string>

#include "sweep/sweep.h"
#include "testing/sweep_maps.h"

namespace gs::sweep::test {

// A bundled map's polygon and its sweep plan with motion (δ = the mission's), computed once per
// test run; nullptr when the map's data is absent (Freiburg outside the shared checkout).
struct MapPlan {
  testing::SweepMap map;
  SweepPlan plan;
  double seconds = 0;  // plan_sweep wall time
};
inline const MapPlan* map_plan(const std::string& name) {
  static std::map<std::string, std::optional<MapPlan>> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    std::optional<MapPlan> made;
    if (auto m = testing::sweep_map(name)) {
      SweepOptions o;
      o.sensor_range = m->sensor_range;
      o.delta = m->delta;
      auto t0 = std::chrono::steady_clock::now();
      SweepPlan plan = plan_sweep(m->polygon, o);
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      made = MapPlan{*m, std::move(plan), s};
    }
    it = cache.emplace(name, std::move(made)).first;
  }
  return it->second ? &*it->second : nullptr;
}

}  // namespace gs::sweep::test
