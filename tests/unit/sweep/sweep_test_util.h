#pragma once
// Shared set-up for the sweep tests: the internal stages run on a polygon as given (its
// coordinates are small, so no local frame is needed).
#include <memory>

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
