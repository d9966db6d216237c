#pragma once
// The bundled maps' bridged polygons, built the way `gs-polygonize map.json | gs-simplify
// --mission mission.json` builds them, for the sweep tests and benchmark. Header-only on
// purpose: gs_testing links only gs_core, while the executables that include this link every
// module.
#include <optional>
#include <string>

#include "core/map_io.h"
#include "core/terrain.h"
#include "polygonize/polygonize.h"
#include "simplify/simplify.h"
#include "testing/paths.h"

namespace gs::testing {

struct SweepMap {
  std::string name;
  BridgedPolygon polygon;
  double sensor_range = 4.2;
  double delta = 2.1;
};

// maps/<name>/map.json with the map's own mission file; nullopt for Freiburg when its data is
// not beside the checkout.
inline std::optional<SweepMap> sweep_map(const std::string& name) {
  if (name == "freiburg" && freiburg_dir().empty()) return std::nullopt;
  const auto dir = source_dir() / "maps" / name;
  LoadedMap map = load_map(dir / "map.json");
  MissionOptions options;
  options.mission_file = (dir / "mission.json").string();
  Mission mission = resolve_mission(options, &map.spec);
  PolygonWithHoles polygon = polygonize::polygonize(map.terrain.reachable, map.terrain.geo,
                                                    alpha_in_cells(mission, map.terrain.geo.resolution));
  SimplePolygon simple = simplify::simplify(polygon, mission.epsilon, mission.min_hole_area);
  return SweepMap{name, simple.bridged, mission.sensor_range, mission.delta()};
}

}  // namespace gs::testing
