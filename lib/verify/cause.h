#pragma once
// Naming the cause of a recontamination (internal to gs::verify; the rule is in docs/verify.md).
#include "verify/verify.h"

namespace gs::verify {

// Describes the recontamination of the engine's last step (which must have leaks): the entry cell
// is the seed of the largest leak; the UAVs named are those whose footprints border the region
// recontaminated at this step nearest to that cell. `gap_distance` in metres (> 0).
Recontamination describe_recontamination(const visibility::ContaminationReplay& engine, double gap_distance);

}  // namespace gs::verify
