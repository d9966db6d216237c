// What fuzzing (scripts/fuzz, docs/hardening.md) found in the readers, one test each, and every
// input kept in tests/fuzz/regressions/<harness>/ read again through the harness's reader: each
// must be read or refused with one gs::Error, nothing else.
#include <gtest/gtest.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "core/error.h"
#include "core/flight_log.h"
#include "core/formats_io.h"
#include "core/json_io.h"
#include "core/map_io.h"
#include "core/raster_io.h"
#include "testing/paths.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("gs_fuzz_regressions_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path / name, std::ios::binary) << bytes;
    return path / name;
  }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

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
      {"png", [](const std::string& p) {
         try {
           read_height_raster(p, nullptr);
         } catch (const Error&) {
         }
         read_rgb_raster(p);
       }},
      {"geotiff", [](const std::string& p) {
         try {
           read_height_raster(p, nullptr);
         } catch (const Error&) {
         }
         read_rgb_raster(p);
       }},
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
