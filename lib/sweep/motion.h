#pragma once
// Turning an obstacle sequence into moving lines (DESIGN §4, Motion). Lines are in the local
// frame here; plan_sweep shifts them back to world metres.
#include <vector>

#include "core/formats.h"
#include "core/progress.h"
#include "sweep/costs.h"
#include "sweep/evaluate.h"

namespace gs::sweep {

double polyline_length(const Polyline& l);

// How the split events follow each other. Sequentially (the paper's), one at a time in the order's
// sequence. In parallel, every event whose gap's line is there (the event that left it has
// ended) may run beside the others, all advancing one configuration per step, as long as the
// steps' cost stays within `budget` with each running event counted at its own peak (an event
// starts alone whatever its cost, as it would sequentially). Events start in the order's sequence.
struct MotionSchedule {
  bool parallel = false;
  double budget = kInfinity;  // UAVs (|line| / 2 s_range summed over a step's lines, guards included)
};

// L(1..T): per split, the line of the gap pushes forward to the split point through geodesics
// from e_a via q(t) to e_b, then its halves relax to shortest(e_a,e_o) and shortest(e_o,e_b).
// Other lines wait (MotionSchedule: or run their own splits). Consecutive configurations of the moving line are within `delta`.
// Every step of an event also holds, as guard lines, the bridges with exactly one side reached
// before or after the event (the rule of the adapted cost, evaluate.h).
// `progress` is told the split events done. Where a family of lines is not continuous (a jump no
// finer step removes), the lines are blended across it in steps within `delta` and the jump is
// appended to `jumps` (docs/sweep.md, "Jumps").
std::vector<SweepStep> sweep_motion(const CostModel& costs, const std::vector<BridgeGuard>& bridges, int root,
                                    const std::vector<SplitEvent>& events, double delta,
                                    const MotionSchedule& schedule = {}, const ProgressSink& progress = {},
                                    std::vector<MotionJump>* jumps = nullptr);

}  // namespace gs::sweep
