// What fuzzing (scripts/fuzz, docs/hardening.md) found in the readers, one test each, and every
// input kept in tests/fuzz/regressions/<harness>/ read again through the harness's reader: each
// must be read or refused with one gs::Error, nothing else.
#include <gtest/gtest.h>
#include <unistd.h>

#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include <gdal_priv.h>

#include "core/error.h"
#include "core/flight_log.h"
#include "core/formats_io.h"
#include "core/json_io.h"
#include "core/map_io.h"
#include "core/raster_io.h"
#include "testing/paths.h"
#include "testing/read_rasters.h"
#include "testing/scratch.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

using testing::error_of;

struct TempDir : testing::TempDir {
  TempDir() : testing::TempDir("gs_fuzz_regressions") {}
};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---- JSON ---------------------------------------------------------------------------------------

// Found by fuzz_polygon in seconds, and true of every JSON reader: a number beyond a double's range
// made nlohmann throw out_of_range while parsing, which nothing caught (the tool died by
// std::terminate instead of printing one line).
TEST(FuzzRegressions, NumberOverflowIsOneErrorWithItsPosition) {
  EXPECT_EQ(error_of([] { parse_json("{\"a\": [1,\n  -1e309]}", "x.json"); }),
            "x.json: line 2, column 3: number -1e309 is out of range");
  EXPECT_EQ(error_of([] { parse_json("[10e99999999999]", "y.json"); }),
            "y.json: line 1, column 2: number 10e99999999999 is out of range");
  TempDir dir;
  auto path = dir.write("poses.json", "{\"schema\": \"gs-poses/1\", \"team_size\": 1e400}");
  EXPECT_EQ(error_of([&] { read_poses_file(path.string()); }),
            path.string() + ": line 1, column 39: number 1e400 is out of range");
}

// Found by review: above LLONG_MAX nlohmann stores an unsigned integer, which integer() wrapped
// around, so 18446744073709551615 read as -1 ("holding" as a plan's pose, a valid start column).
TEST(FuzzRegressions, HugeUnsignedIntegerIsRefusedNotWrapped) {
  Json j = parse_json("{\"pose\": 18446744073709551615, \"ok\": 9223372036854775807}", "p.json");
  JsonView root(j, "p.json");
  EXPECT_EQ(error_of([&] { root["pose"].integer_in(-1, 1 << 30); }),
            "p.json: /pose: must be an integer of at most 9223372036854775807");
  EXPECT_EQ(root["ok"].integer(), LLONG_MAX);
}

// ---- rasters ------------------------------------------------------------------------------------

// A PNG whose header declares `cols` x `rows` cells and whose data is cut off: OpenCV allocated the
// whole image before decoding anything and before the cell limit was checked, so 2 KB claiming
// 30000 x 30000 cost gigabytes (an out-of-memory under the fuzzer's limit).
std::string png_claiming(uint32_t cols, uint32_t rows) {
  std::string png = read_bytes(testing::source_dir() / "maps/corridor/mask.png");
  for (int i = 0; i < 4; ++i) {
    png[16 + i] = static_cast<char>(cols >> (24 - 8 * i));
    png[20 + i] = static_cast<char>(rows >> (24 - 8 * i));
  }
  return png.substr(0, 200);
}

TEST(FuzzRegressions, PngDeclaringTooManyCellsIsRefusedBeforeDecoding) {
  TempDir dir;
  auto path = dir.write("huge.png", png_claiming(30000, 30000)).string();
  std::string expected = path + ": 30000 x 30000 cells exceed the limit of " + std::to_string(kDefaultMaxCells) + " cells (see --max-cells)";
  EXPECT_EQ(error_of([&] { read_height_raster(path, nullptr); }), expected);
  EXPECT_EQ(error_of([&] { read_rgb_raster(path); }), expected);
  EXPECT_EQ(error_of([&] { read_rgb_raster(path, 100); }),
            path + ": 30000 x 30000 cells exceed the limit of 100 cells (see --max-cells)");
}

TEST(FuzzRegressions, PngFileThatIsNoPngIsRefused) {
  TempDir dir;
  // OpenCV chooses its decoder by content: a BMP (or TIFF, JPEG...) named .png used to be decoded.
  std::string bmp = "BM";
  bmp += std::string(52, '\0');
  for (const char* content : {"", "\x89PNG", "not an image at all, but long enough to hold a header"}) {
    auto path = dir.write("x.png", content).string();
    EXPECT_EQ(error_of([&] { read_height_raster(path, nullptr); }), path + ": cannot decode image (corrupt or not a PNG)");
  }
  auto path = dir.write("x.png", bmp).string();
  EXPECT_EQ(error_of([&] { read_rgb_raster(path); }), path + ": cannot decode image (corrupt or not a PNG)");
}

// Found by review: GDAL opened whatever driver matched the content, among them VRT, whose XML
// names other files to read (any file on the machine) — only GeoTIFF is a raster format here.
TEST(FuzzRegressions, GeoTiffReaderOpensOnlyGeoTiff) {
  TempDir dir;
  std::string vrt =
      "<VRTDataset rasterXSize=\"4\" rasterYSize=\"4\"><VRTRasterBand dataType=\"Byte\" band=\"1\">"
      "<SimpleSource><SourceFilename relativeToVRT=\"0\">" +
      (testing::source_dir() / "maps/corridor/mask.png").string() +
      "</SourceFilename><SourceBand>1</SourceBand></SimpleSource></VRTRasterBand></VRTDataset>";
  auto path = dir.write("elevation.tif", vrt).string();
  std::string msg = error_of([&] { read_height_raster(path, nullptr); });
  EXPECT_EQ(msg.rfind(path + ": cannot read raster: ", 0), 0u) << msg;
  msg = error_of([&] { read_rgb_raster(path); });
  EXPECT_EQ(msg.rfind(path + ": cannot read raster: ", 0), 0u) << msg;
}

// Found by review: a geotransform of NaN or infinity passed the checks (NaN compares false) and
// became the map's origin or cell size.
TEST(FuzzRegressions, GeoTiffWithNonFiniteGeoreferencingIsRefused) {
  TempDir dir;
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  ASSERT_NE(driver, nullptr);
  const double nan = std::nan(""), inf = HUGE_VAL;
  int k = 0;
  for (auto gt : {std::array<double, 6>{nan, 1, 0, 10, 0, -1}, std::array<double, 6>{0, 1, 0, inf, 0, -1},
                  std::array<double, 6>{0, inf, 0, 0, 0, -inf}, std::array<double, 6>{0, 1, 0, 0, 0, nan}}) {
    std::string path = (dir.path / ("g" + std::to_string(k++) + ".tif")).string();
    GDALDataset* ds = driver->Create(path.c_str(), 3, 2, 1, GDT_Byte, nullptr);
    ASSERT_NE(ds, nullptr);
    ds->SetGeoTransform(gt.data());
    GDALClose(ds);
    EXPECT_EQ(error_of([&] { read_height_raster(path, nullptr); }),
              path + ": georeferencing holds a number that is not finite");
  }
}

// ---- every kept input, through its harness's reader ---------------------------------------------

const std::map<std::string, std::function<void(const std::string&)>>& readers() {
  static const std::map<std::string, std::function<void(const std::string&)>> table = {
      {"polygon", [](const std::string& p) { read_polygon_file(p); }},
      {"simple", [](const std::string& p) { read_simple_file(p); }},
      {"sweep", [](const std::string& p) { read_sweep_file(p); }},
      {"poses", [](const std::string& p) { read_poses_file(p); }},
      {"plan", [](const std::string& p) { read_plan_file(p); }},
      {"map", [](const std::string& p) { read_map_spec(p); }},
      {"mission", [](const std::string& p) { read_mission_file(p); }},
      {"flight_log", [](const std::string& p) { trajectories(read_flight_log(p)); }},
      {"png", [](const std::string& p) { testing::read_as_elevation_and_mask(p); }},
      {"geotiff", [](const std::string& p) { testing::read_as_elevation_and_mask(p); }},
  };
  return table;
}

TEST(FuzzRegressions, KeptInputsAreReadOrRefusedWithOneError) {
  const fs::path kept = testing::source_dir() / "tests/fuzz/regressions";
  ASSERT_TRUE(fs::is_directory(kept));
  TempDir dir;
  const std::map<std::string, std::string> file_names = {{"png", "input.png"}, {"geotiff", "input.tif"},
                                                         {"flight_log", "input.csv"}};
  int count = 0;
  for (const auto& harness : fs::directory_iterator(kept)) {
    std::string name = harness.path().filename().string();
    auto reader = readers().find(name);
    ASSERT_NE(reader, readers().end()) << "no reader for " << harness.path();
    for (const auto& input : fs::directory_iterator(harness.path())) {
      SCOPED_TRACE(input.path().string());
      auto fn = file_names.count(name) ? file_names.at(name) : "input.json";
      auto path = dir.write(fn, read_bytes(input.path())).string();
      try {
        reader->second(path);
      } catch (const Error&) {
      }  // anything else fails the test
      ++count;
    }
  }
  EXPECT_GT(count, 0);
}

}  // namespace
}  // namespace gs
