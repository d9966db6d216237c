// The files gs-export left in a pipeline run (GS_EXPORT_OUT, map name GS_EXPORT_NAME), judged as
// QGIS and QGroundControl read them (tests/testing/export_checks.h): the GeoPackage's layers all
// in free.tif's CRS with valid geometries and the poses in the cells they name, every GeoJSON
// file RFC 7946, one .plan and one .waypoints per UAV of plan.json, each decoded back onto the
// plan's waypoints within 1 cm. Run by ctest export_<map> after pipeline_<map>.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/formats_io.h"
#include "testing/export_checks.h"

namespace {

namespace fs = std::filesystem;

fs::path out_dir() {
  const char* d = std::getenv("GS_EXPORT_OUT");
  return d ? fs::path(d) : fs::path();
}
std::string map_name() {
  const char* n = std::getenv("GS_EXPORT_NAME");
  return n ? n : "";
}

std::vector<fs::path> files(const std::string& prefix, const std::string& ext) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(out_dir())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && e.path().extension() == ext) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ExportOutputs, GeoPackageAndGeoJsonOverlayTheRaster) {
  ASSERT_FALSE(out_dir().empty()) << "set GS_EXPORT_OUT and GS_EXPORT_NAME";
  const gs::testing::RasterFrame raster = gs::testing::raster_frame(out_dir() / "free.tif");
  const std::vector<std::string> layers = {"free_space", "simplified", "bridges",      "sweep_lines",
                                           "poses",      "waypoints",  "trajectories", "cleared"};
  const fs::path gpkg = out_dir() / (map_name() + ".gpkg");
  const size_t features = gs::testing::check_geopackage(gpkg, raster, layers);
  std::printf("%s: %zu features in %zu layers, %.1f MB\n", gpkg.filename().c_str(), features, layers.size(),
              fs::file_size(gpkg) / 1e6);
  const std::vector<fs::path> geojson = files(map_name() + "-", ".geojson");
  EXPECT_EQ(geojson.size(), layers.size());
  for (const fs::path& f : geojson)
    EXPECT_TRUE(gs::testing::check_geojson(f, raster) > 0 || f.filename() == map_name() + "-bridges.geojson") << f;
}

TEST(ExportOutputs, OneMissionPerUavOnThePlansWaypoints) {
  ASSERT_FALSE(out_dir().empty()) << "set GS_EXPORT_OUT and GS_EXPORT_NAME";
  const gs::testing::RasterFrame raster = gs::testing::raster_frame(out_dir() / "free.tif");
  const gs::Plan plan = gs::read_plan_file((out_dir() / "plan.json").string());
  const std::vector<fs::path> plans = files(map_name() + "-uav", ".plan");
  const std::vector<fs::path> wpls = files(map_name() + "-uav", ".waypoints");
  ASSERT_EQ(plans.size(), plan.uavs.size());
  ASSERT_EQ(wpls.size(), plan.uavs.size());
  for (size_t i = 0; i < plan.uavs.size(); ++i) {
    // The waypoints a UAV flies to: its start, then each that differs from the one before.
    std::vector<gs::Point3> want{plan.launch.empty() ? plan.uavs[i].waypoints.front() : plan.launch[i]};
    for (const gs::Point3& w : plan.uavs[i].waypoints)
      if (!(w == want.back())) want.push_back(w);
    for (const gs::testing::DecodedMission& d :
         {gs::testing::read_qgc_plan(plans[i], raster), gs::testing::read_wpl(wpls[i], raster)}) {
      // In order among the mission's waypoints (climb and descent points in between), within 1 cm.
      size_t k = 0;
      double worst = 0;
      for (const gs::testing::DecodedItem& item : d.items) {
        if (k == want.size() || item.command != 16) continue;
        const double e = std::hypot(item.world.x - want[k].x, item.world.y - want[k].y, item.world.z - want[k].z);
        if (e < 0.01) {
          worst = std::max(worst, e);
          ++k;
        }
      }
      EXPECT_EQ(k, want.size()) << plans[i] << ": waypoint " << k << " of " << want.size() << " not found";
      EXPECT_LT(worst, 0.01);
    }
  }
}

}  // namespace
