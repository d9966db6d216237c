#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/map_io.h"
#include "core/output.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("gs-core-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicOutput, ReplacesWholeFileAndLeavesNoTemporary) {
  fs::path target = scratch("out.json");
  write_file_atomically(target.string(), "old\n");
  write_file_atomically(target.string(), "new\n");
  EXPECT_EQ(slurp(target), "new\n");
  size_t files = 0;
  for (auto& e : fs::directory_iterator(target.parent_path())) files += e.path().filename() != "out.json" ? 1 : 0;
  EXPECT_EQ(files, 0u);
}

TEST(AtomicOutput, MissingFolderIsAClearError) {
  try {
    write_file_atomically("/nonexistent-dir/x.json", "x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent-dir/x.json: folder /nonexistent-dir does not exist");
  }
}

TEST(AtomicFile, UncommittedTemporaryIsRemoved) {
  fs::path target = scratch("raster.tif");
  fs::path temp;
  {
    AtomicFile f(target);
    temp = f.temporary();
    std::ofstream(temp) << "partial";
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(target));
}

TEST(MissionFile, OverridesInOrderAndRejectsUnknownKeys) {
  fs::path file = scratch("mission.json");
  std::ofstream(file) << R"({"schema": "gs-mission/1", "sensor_range": 3.0, "flight_height": 8})";
  Mission m = read_mission_file(file);
  EXPECT_EQ(m.sensor_range, 3.0);
  EXPECT_EQ(m.flight_height, 8.0);
  EXPECT_EQ(m.target_height, 0.2);
  MissionOptions options;
  options.mission_file = file.string();
  options.flags["sensor_range"] = 5.0;
  EXPECT_EQ(resolve_mission(options, nullptr).sensor_range, 5.0);
  std::ofstream(file) << R"({"schema": "gs-mission/1", "sensor_rang": 3.0})";
  try {
    read_mission_file(file);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": /sensor_rang: unknown mission parameter");
  }
}

}  // namespace
}  // namespace gs
