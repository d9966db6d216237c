// Elevation data as users bring it, written with GDAL at test time: a DSM with a NoData triangle
// and NaN cells, a GeoTIFF in degrees, palette rasters, a CRS without an EPSG code. The loader and
// gs-polygonize must make walls of no data, refuse what cannot be heights in metres, read a
// palette mask by its colours and keep every CRS.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/json_io.h"
#include "core/raster_io.h"
#include "core/terrain.h"
#include "testing/gdal_dataset.h"
#include "testing/geotiff_writer.h"
#include "testing/scratch.h"
#include "testing/tools.h"

namespace gs {
namespace {

namespace fs = std::filesystem;
using testing::error_of;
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
  return dir.write("map.json", "{\"schema\": \"gs-map/2\", \"name\": \"dsm\", \"elevation\": {\"file\": \"" +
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
      if (in_triangle(c, r) || is_nan_cell(c, r)) {
        EXPECT_EQ(classes[static_cast<size_t>(r) * kCols + c], 255) << c << ", " << r;  // no data: NoData
      }
  // Their neighbours are walls grown from them (not traversable), not no data.
  EXPECT_EQ(classes[static_cast<size_t>(20) * kCols + 12], 0);
  EXPECT_EQ(classes[static_cast<size_t>(25) * kCols + 5], 2);  // the start is reachable
  // A GIS shows the classes by name and colour, and no data as no data.
  testing::Dataset ds = testing::open_dataset(free);
  GDALRasterBand* band = ds->GetRasterBand(1);
  int has_no_data = 0;
  EXPECT_EQ(band->GetNoDataValue(&has_no_data), 255);
  EXPECT_TRUE(has_no_data);
  ASSERT_NE(band->GetColorTable(), nullptr);
  EXPECT_STREQ(band->GetMetadataItem("CLASS_2"), "reachable free space (E)");
  EXPECT_STREQ(band->GetMetadataItem("CLASS_255"), "no elevation data");
}

TEST(RealData, GeographicCrsIsRefusedWithTheLocalUtmZone) {
  testing::TempDir dir("gs_real_data");
  struct Case {
    double lon, lat;
    const char* epsg;
  };
  // Freiburg (zone 32 north) and Santiago de Chile (zone 19 south).
  for (const Case& k : {Case{7.85, 48.0, "32632"}, Case{-70.65, -33.45, "32719"}}) {
    GeoTiffSpec s = dsm("EPSG:4326");
    s.geotransform = {k.lon, 0.00001, 0, k.lat, 0, -0.00001};
    const fs::path tif = dir.path / "dsm.tif";
    testing::write_geotiff(tif, s);
    const std::string out = (dir.path / "dsm-utm.tif").string();
    EXPECT_EQ(error_of([&] { read_height_raster(tif.string(), nullptr); }),
              tif.string() + ": CRS EPSG:4326 (WGS 84) is geographic (degrees); reproject it to a projected CRS in " +
                  "metres, e.g. gdalwarp -t_srs EPSG:" + k.epsg + " " + tif.string() + " " + out);
  }
}

TEST(RealData, PaletteElevationIsRefused) {
  testing::TempDir dir("gs_real_data");
  GeoTiffSpec s;
  s.cols = 4;
  s.rows = 3;
  s.float32 = false;
  s.values.assign(12, 1);
  s.palette = {{0, 0, 0}, {255, 255, 255}};
  testing::write_geotiff(dir.path / "elevation.tif", s);
  const std::string path = (dir.path / "elevation.tif").string();
  EXPECT_EQ(error_of([&] { read_height_raster(path, nullptr); }),
            path + ": band 1 is a colour palette (its values are colour indices, not heights); give the heights "
                   "as a grey raster");
}

TEST(RealData, PaletteMaskIsReadByItsColours) {
  testing::TempDir dir("gs_real_data");
  GeoTiffSpec mask;
  mask.cols = kCols;
  mask.rows = kRows;
  mask.float32 = false;
  mask.palette = {{255, 255, 255}, {200, 0, 0}, {0, 230, 0}};  // free, wall, vegetation
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) mask.values.push_back(c >= 30 ? 1 : c >= 10 && c < 20 ? 2 : 0);
  testing::write_geotiff(dir.path / "mask.tif", mask);
  GeoTiffSpec ground = dsm();
  ground.has_no_data = false;
  ground.values.assign(ground.values.size(), kGround);
  testing::write_geotiff(dir.path / "dsm.tif", ground);
  const cv::Mat rgb = read_rgb_raster((dir.path / "mask.tif").string());
  EXPECT_EQ(rgb.at<cv::Vec3b>(0, 15), cv::Vec3b(0, 230, 0));
  const LoadedMap m = load_map(write_map(dir, "dsm.tif",
                                         ", \"classification\": {\"height_rule\": false, \"grow\": 0, \"border\": 0}, "
                                         "\"mask\": {\"file\": \"mask.tif\"}"));
  EXPECT_EQ(m.terrain.terrain.at(5, 5), Terrain::free);
  EXPECT_EQ(m.terrain.terrain.at(15, 5), Terrain::vegetation);
  EXPECT_EQ(m.terrain.terrain.at(35, 5), Terrain::wall);
}

TEST(RealData, CrsWithoutEpsgCodeIsCarriedAsWkt) {
  testing::TempDir dir("gs_real_data");
  // A local transverse Mercator, as survey offices use: no authority has a code for it.
  const std::string local = "+proj=tmerc +lat_0=0 +lon_0=7.8 +k=1 +x_0=0 +y_0=0 +ellps=GRS80 +units=m +no_defs";
  testing::write_geotiff(dir.path / "dsm.tif", dsm(local));
  const fs::path map = write_map(dir, "dsm.tif");
  const LoadedMap m = load_map(map);
  EXPECT_EQ(m.terrain.geo.crs.rfind("PROJCRS[", 0), 0u) << m.terrain.geo.crs;
  EXPECT_EQ(m.terrain.geo.crs.find('\n'), std::string::npos);

  const fs::path polygon = dir.path / "polygon.json", free = dir.path / "free.tif";
  ASSERT_EQ(testing::run_command(testing::tool("gs-polygonize").string() + " -q " + map.string() + " -o " +
                                 polygon.string() + " --free-space " + free.string()),
            0);
  EXPECT_EQ(testing::validate_json({polygon}), 0);
  EXPECT_EQ(read_json_file(polygon)["parameters"]["crs"], m.terrain.geo.crs);
  EXPECT_TRUE(testing::has_same_crs(free, local));
  EXPECT_TRUE(testing::has_same_crs(dir.path / "dsm.tif", m.terrain.geo.crs));
}

}  // namespace
}  // namespace gs
