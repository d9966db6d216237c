// Elevation data as users bring it, written with GDAL at test time: a DSM with a NoData triangle
// and NaN cells. The loader and gs-polygonize must make walls of no data and say how much there was.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/json_io.h"
#include "core/terrain.h"
#include "testing/geotiff_writer.h"
#include "testing/scratch.h"
#include "testing/tools.h"

namespace gs {
namespace {

namespace fs = std::filesystem;
using testing::GeoTiffSpec;

constexpr int kCols = 40, kRows = 30;
constexpr double kGround = 300.0;
constexpr double kFloatNoData = -3.4028234663852886e38;  // what many DSM exporters write: −FLT_MAX

// The NoData triangle in the top right corner, as a DSM clipped to its survey area has.
bool in_triangle(int c, int r) { return c - 20 > r; }
// Two cells of NaN inside the ground, away from the triangle.
bool is_nan_cell(int c, int r) { return r == 20 && (c == 10 || c == 11); }

// 0.5 m cells of flat ground in UTM zone 32 (EPSG:32632), or in another CRS.
GeoTiffSpec dsm(const std::string& crs = "EPSG:32632") {
  GeoTiffSpec s;
  s.cols = kCols;
  s.rows = kRows;
  s.geotransform = {412000.0, 0.5, 0, 5320000.0, 0, -0.5};
  s.crs = crs;
  s.has_no_data = true;
  s.no_data = kFloatNoData;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c)
      s.values.push_back(in_triangle(c, r) ? kFloatNoData : is_nan_cell(c, r) ? std::nan("") : kGround);
  return s;
}

size_t no_data_count() {
  size_t n = 0;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) n += in_triangle(c, r) || is_nan_cell(c, r);
  return n;
}

// map.json beside the rasters; height rule on, start far from the no data.
fs::path write_map(const testing::TempDir& dir, const std::string& elevation, const std::string& extra = "") {
  return dir.write("map.json", "{\"schema\": \"gs-map/1\", \"name\": \"dsm\", \"elevation\": {\"file\": \"" +
                                   elevation + "\"}, \"start\": {\"col\": 5, \"row\": 25}" + extra + "}\n");
}

TEST(RealData, NoDataValueAndNaNCellsAreWalls) {
  testing::TempDir dir("gs_real_data");
  testing::write_geotiff(dir.path / "dsm.tif", dsm());
  const LoadedMap m = load_map(write_map(dir, "dsm.tif"));
  EXPECT_EQ(m.no_data_cells, no_data_count());
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      if (!in_triangle(c, r) && !is_nan_cell(c, r)) continue;
      EXPECT_EQ(m.terrain.terrain.at(c, r), Terrain::wall) << c << ", " << r;
      EXPECT_EQ(m.terrain.reachable.at(c, r), 0) << c << ", " << r;
      // The stages after classification get a finite, conservative height there.
      EXPECT_EQ(m.terrain.height.at(c, r), static_cast<float>(kGround)) << c << ", " << r;
    }
  // Ground beside the no data is not made a cliff by it: only the growth of the walls reaches it.
  EXPECT_EQ(m.terrain.terrain.at(10, 10), Terrain::free);
  EXPECT_EQ(m.terrain.terrain.at(10, 22), Terrain::free);
}

TEST(RealData, PolygonizeLeavesNoDataOutOfTheFreeSpaceAndCountsIt) {
  testing::TempDir dir("gs_real_data");
  testing::write_geotiff(dir.path / "dsm.tif", dsm());
  const fs::path map = write_map(dir, "dsm.tif");
  const fs::path polygon = dir.path / "polygon.json", free = dir.path / "free.tif", err = dir.path / "err.txt";
  ASSERT_EQ(testing::run_command(testing::tool("gs-polygonize").string() + " " + map.string() + " -o " +
                                 polygon.string() + " --free-space " + free.string() + " 2> " + err.string()),
            0)
      << testing::slurp(err);
  EXPECT_EQ(testing::validate_json({polygon}), 0);
  const Json doc = read_json_file(polygon);
  EXPECT_EQ(doc["stats"]["no_data_cells"], no_data_count());
  EXPECT_EQ(doc["parameters"]["crs"], "EPSG:32632");
  const std::vector<double> classes = testing::read_values(free);
  ASSERT_EQ(classes.size(), static_cast<size_t>(kCols) * kRows);
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c)
      if (in_triangle(c, r) || is_nan_cell(c, r))
        EXPECT_EQ(classes[static_cast<size_t>(r) * kCols + c], 0) << c << ", " << r;  // not traversable
  EXPECT_EQ(classes[static_cast<size_t>(25) * kCols + 5], 2);  // the start is reachable
}

}  // namespace
}  // namespace gs
