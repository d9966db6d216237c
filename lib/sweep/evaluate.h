#pragma once
// The independent evaluator: given a root and an order, replay DESIGN §4 literally — keep the set
// S of reached edges, find each new edge's neighbours in S, and recompute B(S) from its gaps at
// every step. It shares only the cost oracle with the optimisers, none of their bookkeeping, so
// it is the referee for both.
#include <vector>

#include "core/formats.h"
#include "sweep/costs.h"

namespace gs::sweep {

// The two coincident, opposite edges of one bridge and the cost of guarding it.
struct BridgeGuard {
  int side_a = -1, side_b = -1;
  double cost = 0;  // |bridge| / (2 s_range)
};

// Whether a bridge must be guarded while the reached set is `reached` (indexed by edge). A side is
// untouched while not reached, closed once it and both its neighbours are reached (no gap borders
// it, so the cleared region lines all of it), and partly cleared in between (a line ends on it).
// The bridge is an open door unless both sides are untouched or both are closed.
bool bridge_open(const BridgeGuard& bridge, const std::vector<char>& reached);
// During the split that reaches `edge`: open before or after it.
bool bridge_open_during(const BridgeGuard& bridge, std::vector<char>& reached, int edge);

// Pairs each artificial edge with its opposite twin; throws gs::Error for an unpaired one.
std::vector<BridgeGuard> find_bridges(const Geodesic& geodesic, const std::vector<bool>& artificial,
                                      double sensor_range);

struct Evaluation {
  std::vector<SplitEvent> events;  // split points in the local frame
  double cost_2d = 0;
  double cost_adapted = 0;
};

// Throws gs::Error unless `order` is a permutation of every edge except `root`.
void check_order(int edges, int root, const std::vector<int>& order);

Evaluation evaluate(const CostModel& costs, const std::vector<BridgeGuard>& bridges, int root,
                    const std::vector<int>& order);

}  // namespace gs::sweep
