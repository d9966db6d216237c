#pragma once
// The mission's clock (inside core: core/trajectory.cpp and core/timeline.cpp share it; tools use
// time_plan in core/trajectory.h).
#include <vector>

#include "core/formats.h"
#include "core/motion.h"
#include "core/raster.h"
#include "core/trajectory.h"

namespace gs {

// Mission times of `plan` flown as `smooth` says (stop-and-go outside its runs), free flights
// included (core/formats.h: kFreePhase): a free flight leaves as its first step starts, and the
// step after its last starts only once it has arrived. `late`: the boundaries inside runs where a
// free flight would arrive less than `margin` before the next step starts (a run cannot wait).
struct Timeline {
  std::vector<std::vector<double>> arrival;  // [uav][step]
  double end = 0;
  std::vector<size_t> late;
};

Timeline timeline_of(const Plan& plan, const Terrain25D& terrain, const MotionLimits& limits,
                     const SmoothTrajectory& smooth, double margin);

}  // namespace gs
