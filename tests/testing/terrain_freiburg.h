#pragma once
// The Freiburg campus map (../shared/maps/freiburg, see its README) read with GDAL directly, so
// tests do not depend on core's raster readers: height = band 1 grey × 0.05 m, 0.15 m cells,
// wall unless the mask's R, G and B are all > 100 (green vegetation is honoured, though the map
// has none), everything else free. No height classification.
#include <optional>

#include "core/mission.h"
#include "core/raster.h"

namespace gs::testing {

// A crop [col0, col0 + cols) × [row0, row0 + rows) of the map (cols/rows < 0: to the edge), with
// its georeferencing shifted accordingly. nullopt when the map is not present.
std::optional<Terrain25D> load_freiburg(int col0 = 0, int row0 = 0, int cols = -1, int rows = -1);

// The authors' sensing parameters for this map: h_r 6.0 m, s_range 4.2 m, h_t 0.2 m.
Mission freiburg_sensing();

}  // namespace gs::testing
