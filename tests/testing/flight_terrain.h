#pragma once
// Synthetic terrain and pose sets for the gs-assign / gs-fly tests and benchmarks.
#include <cstdint>

#include <vector>

#include "core/formats.h"
#include "core/mission.h"
#include "core/raster.h"
#include "testing/terrain_synthetic.h"  // flat_terrain

namespace gs::testing {

// Sets the height of every cell whose centre lies in [x0, x1] × [y0, y1] (world metres).
void raise_block(Terrain25D& terrain, double x0, double y0, double x1, double y1, double height);

// `steps` steps; each has between 1 and max_team poses (at least one step has exactly max_team),
// uniformly placed in [0, extent]², at height z. Deterministic for a given seed.
PoseSet random_pose_set(uint32_t seed, int steps, int max_team, double extent, double z);

// A plan in which UAV i visits waypoints[i][0], waypoints[i][1], ... (all UAVs the same number of
// steps), every step in one departure phase; planned arrivals follow core/motion.h. With `barrier`
// every UAV holds pose i at every step, so all fly in lockstep (GroupTiming); without, every pose is
// -1 and each UAV flies its own transfer at full speed. No launch positions.
Plan plan_from_waypoints(const std::vector<std::vector<Point3>>& waypoints, const Terrain25D& terrain,
                         const Mission& mission, bool barrier = false);

}  // namespace gs::testing
