// gs-export's library on the corridor's golden stage outputs: the schedule against the protocol,
// the layers as OGR reads them over the free-space raster, the missions decoded back to world
// coordinates, and the same bytes twice. tests/cli/export_outputs_test.cpp checks the files of
// every pipeline run (Freiburg included) the same way.
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <filesystem>

#include "core/crs.h"
#include "core/formats_io.h"
#include "core/motion.h"
#include "core/output.h"
#include "core/raster_io.h"
#include "core/terrain.h"
#include "export/autopilot.h"
#include "export/layers.h"
#include "export/schedule.h"
#include "testing/export_checks.h"
#include "testing/paths.h"
#include "testing/scratch.h"
#include "testing/tools.h"

namespace gs::exporter {
namespace {

namespace fs = std::filesystem;

// A bundled map with its golden stage outputs (tests/golden/<name>).
struct Bundled {
  std::string name;
  LoadedMap map = load_map(testing::source_dir() / "maps" / name / "map.json");
  Mission mission = read_mission_file(map.spec.mission_path);
  fs::path golden = testing::source_dir() / "tests" / "golden" / name;
  StageOutputs stages = read_stage_outputs({(golden / "polygon.json").string(), (golden / "simple.json").string(),
                                            (golden / "sweep.json").string(), (golden / "poses.json").string(),
                                            (golden / "plan.json").string()});
  const Plan& plan = *stages.plan;
  Schedule schedule = flown_schedule_of(plan, map.terrain, mission);
  std::vector<UavMission> missions;
  Georeference geo{map.terrain.geo, map.spec.geographic_origin, "map.json"};

  explicit Bundled(std::string map_name = "corridor") : name(std::move(map_name)) {
    for (const UavSchedule& u : schedule.uavs) missions.push_back(mission_of(u, map.terrain, mission));
  }
  std::vector<Layer> layers() const { return build_layers({&map.terrain, &stages, &schedule, &missions, &mission}); }
  // free.tif as gs-polygonize writes it: the raster the layers must overlay.
  fs::path free_tif(const fs::path& dir) const {
    const fs::path tif = dir / "free.tif";
    write_geotiff_u8(tif.string(), map.terrain.reachable, output_georeference(map.spec, map.terrain.geo));
    return tif;
  }
};

const std::vector<std::string> kLayers = {"free_space", "simplified", "bridges",      "sweep_lines",
                                          "poses",      "waypoints",  "trajectories", "cleared"};

// On every bundled map: the corridor flies in one wave per step, corridor-grooves in up to two, town in
// up to six.
TEST(Export, ScheduleKeepsTheProtocol) {
  for (const char* name : {"corridor", "corridor-grooves", "town"}) {
  SCOPED_TRACE(name);
  const Bundled c(name);
  const Schedule& s = c.schedule;
  ASSERT_EQ(s.uavs.size(), c.plan.uavs.size());
  size_t free_steps = 0;
  for (size_t i = 0; i < s.uavs.size(); ++i)
    for (size_t t = 0; t < s.uavs[i].steps.size(); ++t) {
      const ScheduledStep& st = s.uavs[i].steps[t];
      // A free flight (kFreePhase): it departs as its first step starts, waits for nobody, and the
      // step after its last starts once it has arrived.
      if (st.wave == kFreePhase) {
        ++free_steps;
        const bool first = t == 0 || s.uavs[i].steps[t - 1].wave != kFreePhase;
        EXPECT_EQ(st.depart, first ? s.step_start[t] : s.uavs[i].steps[t - 1].depart);
        EXPECT_LE(st.depart, st.arrive);
        EXPECT_TRUE(st.waits_for.empty());
        if (t + 1 < s.step_start.size() && s.uavs[i].steps[t + 1].wave != kFreePhase) {
          EXPECT_GE(s.step_start[t + 1], st.arrive);
        }
        continue;
      }
      // After the step before has ended, after the earlier waves' arrivals, before its own arrival.
      EXPECT_GE(st.depart, s.step_start[t]);
      EXPECT_LE(st.depart, st.arrive);
      for (int j : st.waits_for) {
        EXPECT_LT(s.uavs[j].steps[t].wave, st.wave);
        EXPECT_LE(s.uavs[j].steps[t].arrive, st.depart);
      }
      // gs-assign's own departures: a UAV that holds arrives when it departs.
      if (!st.moves) {
        EXPECT_EQ(st.depart, st.arrive) << "UAV " << i << " step " << t;
      }
      if (t > 0) {
        EXPECT_GE(s.step_start[t], s.uavs[i].steps[t - 1].arrive);
      }
    }
  // Missions stop at every waypoint: a smooth plan is scheduled as it would be flown stop-and-go.
  EXPECT_DOUBLE_EQ(s.mission_time, c.plan.trajectory.mode == "smooth" ? c.plan.trajectory.stop_and_go_time
                                                                       : c.plan.planned_mission_time);
  // Transfers wait for other waves exactly where the plan has more than one phase.
  bool waits = false;
  for (const UavSchedule& u : s.uavs)
    for (const ScheduledStep& st : u.steps) waits = waits || !st.waits_for.empty();
  bool phases = false;
  for (const UavPlan& u : c.plan.uavs)
    for (int p : u.phase) phases = phases || p > 0;
  EXPECT_EQ(waits, phases);
  if (c.name == std::string("town")) {
    EXPECT_TRUE(waits);
    EXPECT_GT(free_steps, 0u) << "town's plan flies ahead free: the free flights went unchecked";
  }
  }
}

TEST(Export, MissionHoldsUntilTheNextDeparture) {
  const Bundled c;
  for (size_t i = 0; i < c.missions.size(); ++i) {
    const UavMission& m = c.missions[i];
    ASSERT_GE(m.items.size(), 3u);
    EXPECT_EQ(m.items.front().kind, ItemKind::takeoff);
    EXPECT_EQ(m.items.back().kind, ItemKind::land);
    EXPECT_NEAR(m.home.z, terrain_height_at(c.map.terrain, m.home.x, m.home.y), 0);
    double last = 0;
    for (const FlightItem& f : m.items) {
      EXPECT_GE(f.hold, 0);
      EXPECT_GE(f.arrive + 1e-9, last) << "UAV " << i << ": times go backwards";
      last = f.arrive + f.hold;
      if (f.step < 0 || f.kind != ItemKind::waypoint) continue;
      const ScheduledStep& s = c.schedule.uavs[i].steps[f.step];
      EXPECT_EQ(f.position, s.waypoint);
      EXPECT_EQ(f.arrive, s.arrive);
    }
  }
}

TEST(Export, LayersOverlayTheRaster) {
  const Bundled c;
  const testing::TempDir dir("export_layers");
  const std::vector<Layer> layers = c.layers();
  write_geopackage((dir.path / "corridor.gpkg").string(), layers, c.geo);
  const std::vector<std::string> files = write_geojson(dir.path.string(), "corridor", layers, c.geo);
  const testing::RasterFrame raster = testing::raster_frame(c.free_tif(dir.path));
  EXPECT_GT(testing::check_geopackage(dir.path / "corridor.gpkg", raster, kLayers), c.stages.poses->steps.size());
  ASSERT_EQ(files.size(), kLayers.size());
  for (const std::string& f : files)
    EXPECT_TRUE(testing::check_geojson(f, raster) > 0 || f.find("bridges") != std::string::npos) << f;
}

TEST(Export, GeoPackageIsByteIdentical) {
  const Bundled c;
  const testing::TempDir dir("export_bytes");
  const std::vector<Layer> layers = c.layers();
  write_geopackage((dir.path / "a.gpkg").string(), layers, c.geo);
  write_geopackage((dir.path / "b.gpkg").string(), c.layers(), c.geo);
  const std::string a = testing::slurp(dir.path / "a.gpkg"), b = testing::slurp(dir.path / "b.gpkg");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b);
}

// Every mission item, decoded from the files as a ground station reads them, is back at its world
// position within 1 cm; the items at plan waypoints are at the plan's waypoints.
void expect_round_trip(const testing::DecodedMission& d, const UavMission& m, const Plan& plan, size_t uav,
                       const std::string& what) {
  EXPECT_NEAR(d.home.x, m.home.x, 0.01) << what;
  EXPECT_NEAR(d.home.y, m.home.y, 0.01) << what;
  EXPECT_NEAR(d.home.z, m.home.z, 1e-9) << what;
  // The files have DO_CHANGE_SPEED after the take-off.
  ASSERT_EQ(d.items.size(), m.items.size() + 1) << what;
  EXPECT_EQ(d.items[1].command, kMavCmdDoChangeSpeed) << what;
  for (size_t k = 0, j = 0; k < m.items.size(); ++k, ++j) {
    if (j == 1) ++j;
    const FlightItem& f = m.items[k];
    const testing::DecodedItem& e = d.items[j];
    if (f.kind == ItemKind::land) {
      EXPECT_EQ(e.command, kMavCmdNavLand) << what;
      continue;
    }
    EXPECT_EQ(e.command, f.kind == ItemKind::takeoff ? kMavCmdNavTakeoff : kMavCmdNavWaypoint) << what;
    const Point3 want = f.step >= 0 ? plan.uavs[uav].waypoints[f.step] : f.position;
    EXPECT_LT(std::hypot(e.world.x - want.x, e.world.y - want.y, e.world.z - want.z), 0.01) << what << " item " << k;
    if (f.kind == ItemKind::waypoint) {
      EXPECT_NEAR(e.hold, f.hold, 1e-9) << what << " item " << k;
    }
  }
}

TEST(Export, MissionsRoundTripWithinOneCentimetre) {
  const Bundled c;
  const testing::TempDir dir("export_missions");
  const testing::RasterFrame raster = testing::raster_frame(c.free_tif(dir.path));
  AutopilotOptions options;
  options.speed = c.mission.max_speed;
  for (size_t i = 0; i < c.missions.size(); ++i) {
    write_file_atomically((dir.path / "u.plan").string(), dump_json(qgc_plan(c.missions[i], c.geo, options)));
    write_file_atomically((dir.path / "u.waypoints").string(), wpl_110(c.missions[i], c.geo, options));
    expect_round_trip(testing::read_qgc_plan(dir.path / "u.plan", raster), c.missions[i], c.plan, i, ".plan");
    expect_round_trip(testing::read_wpl(dir.path / "u.waypoints", raster), c.missions[i], c.plan, i, ".waypoints");
  }
}

TEST(Export, TheLocalCrsKeepsWorldMetres) {
  const Bundled c;
  // World (0, 0) is the geographic origin, and a point 100 m east is 100 m away on the ellipsoid.
  const LatLon o = c.geo.to_wgs84(0, 0);
  EXPECT_NEAR(o.lat, c.map.spec.geographic_origin->lat, 1e-12);
  EXPECT_NEAR(o.lon, c.map.spec.geographic_origin->lon, 1e-12);
  const Point2 back = c.geo.from_wgs84(c.geo.to_wgs84(100, -50));
  EXPECT_NEAR(back.x(), 100, 1e-6);
  EXPECT_NEAR(back.y(), -50, 1e-6);
  EXPECT_TRUE(c.geo.local());
}

TEST(Export, MapWithoutCrsNeedsAnOrigin) {
  GeoTransform geo;
  EXPECT_EQ(testing::error_of([&] { Georeference g(geo, std::nullopt, "map.json"); }),
            "map.json: the map has no CRS; give its geographic origin with --origin LAT,LON (or "
            "\"geographic_origin\" in map.json)");
  geo.crs = "EPSG:32617";
  EXPECT_EQ(testing::error_of([&] {
              Georeference g(geo, MapSpec::GeographicOrigin{48, 7}, "map.json");
            }),
            "map.json: the map has a CRS (EPSG:32617); a geographic origin is only for maps without one");
  const Georeference utm(geo, std::nullopt, "map.json");
  EXPECT_EQ(utm.description(), "EPSG:32617");
  EXPECT_THROW(parse_origin("48.0"), UsageError);
  EXPECT_THROW(parse_origin("91,7"), UsageError);
  EXPECT_THROW(parse_origin("48,7x"), UsageError);
  EXPECT_EQ(parse_origin("-33.5,151.25").lon, 151.25);
}

}  // namespace
}  // namespace gs::exporter
