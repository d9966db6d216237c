#pragma once
// gs-sweep's library: the order in which a sweep line team reaches the polygon's edges, its cost
// and the moving lines L(1..T). DESIGN §4; docs/sweep.md describes the choices made here.
#include <string>
#include <vector>

#include "core/formats.h"
#include "core/progress.h"

namespace gs::sweep {

struct SweepOptions {
  std::string method = "choice-set";  // "choice-set" | "exact" | "given"
  double sensor_range = 4.2;
  double delta = 2.1;                 // max Hausdorff distance between consecutive lines, metres
  size_t exact_max_edges = 20;
  int given_root = -1;
  std::vector<int> given_order;
  bool motion = true;                 // compute SweepPlan::steps
  // "sequential" (one split event at a time, the paper's) or "parallel" (motion.h, MotionSchedule):
  // events whose gaps' lines are there run side by side while the steps' cost stays within
  // parallel_budget UAVs (0: the sequential sweep's adapted cost, so that the sweep's own estimate
  // of the team does not grow).
  std::string schedule = "sequential";
  double parallel_budget = 0;
  // Told how far the order's search has got (core/progress.h); no effect on the plan.
  ProgressSink progress;
};

// Throws gs::Error unless the polygon is weakly simple: at least 3 finite vertices, no edge of zero
// length, non-zero area, edges meeting only at shared vertices or lying on each other as the two
// (artificial) sides of a bridge, and no crossing where the polygon visits a point twice.
// O(n log n + pairs of edges whose bounding boxes meet).
void check_polygon(const BridgedPolygon& polygon);

// Throws gs::Error for bad input (check_polygon, unknown method, exact above its size limit,
// a given order that is not a permutation of the other edges, unpaired bridge edges).
SweepPlan plan_sweep(const BridgedPolygon& polygon, const SweepOptions& options);

}  // namespace gs::sweep
