#pragma once
// The exact reference: the cost of a step depends only on the reached set S and the new edge, so
// the best sweep is a bottleneck path through the lattice of subsets, O(2^n n) states×moves.
#include <vector>

#include "core/progress.h"
#include "sweep/costs.h"

namespace gs::sweep {

struct OrderResult {
  int root = 0;
  std::vector<int> order;
  double cost = 0;  // max μ (2D)
};

// Throws gs::Error when the polygon has more than max_edges edges. `progress` is told the subsets
// solved (2^n of them).
OrderResult solve_exact(const CostModel& costs, size_t max_edges, const ProgressSink& progress = {});

}  // namespace gs::sweep
