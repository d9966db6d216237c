#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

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

// A process id that is not running: a child that has exited and been reaped.
pid_t dead_pid() {
  pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

TEST(AtomicOutput, RemovesTemporariesOfDeadProcessesOnly) {
  fs::path target = scratch("stale.json");
  fs::path dir = target.parent_path();
  const fs::path dead = dir / (".stale.tmp." + std::to_string(dead_pid()) + ".json");
  const fs::path alive = dir / (".stale.tmp." + std::to_string(::getppid()) + ".json");
  const fs::path other = dir / ".other.tmp.1.json";
  for (const auto& p : {dead, alive, other}) std::ofstream(p) << "partial";
  write_file_atomically(target.string(), "whole\n");
  EXPECT_EQ(slurp(target), "whole\n");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));  // its writer may still be at work
  EXPECT_TRUE(fs::exists(other));  // another target's
  for (const auto& p : {alive, other}) fs::remove(p);
}

// A writer killed with its parent stays a zombie until init reaps it, which in some containers
// is never: its temporary must count as stale all the same.
TEST(AtomicFile, RemovesTemporariesOfZombies) {
  fs::path target = scratch("zombie.tif");
  pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  // Not reaped yet: wait until it is a zombie.
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | WNOWAIT), 0);
  const fs::path stale = target.parent_path() / (".zombie.tmp." + std::to_string(child) + ".tif");
  std::ofstream(stale) << "partial";
  { AtomicFile f(target); }
  EXPECT_FALSE(fs::exists(stale));
  int status = 0;
  ::waitpid(child, &status, 0);
}

TEST(AtomicFile, TemporaryIsRemovedWhenTerminated) {
  fs::path target = scratch("killed.tif");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  pid_t child = ::fork();
  if (child == 0) {
    AtomicFile f(target);
    std::ofstream(f.temporary()) << "partial";
    char c = 1;
    (void)!::write(ready[1], &c, 1);
    for (;;) ::pause();
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  const fs::path temp = target.parent_path() / (".killed.tmp." + std::to_string(child) + ".tif");
  EXPECT_TRUE(fs::exists(temp));
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);  // the signal still takes effect
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(target));
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST(MissionFile, OverridesInOrderAndRejectsUnknownKeys) {
  fs::path file = scratch("mission.json");
  std::ofstream(file) << R"({"schema": "gs-mission/2", "sensor_range": 3.0, "flight_height": 8})";
  Mission m = read_mission_file(file);
  EXPECT_EQ(m.sensor_range, 3.0);
  EXPECT_EQ(m.flight_height, 8.0);
  EXPECT_EQ(m.target_height, 0.2);
  MissionOptions options;
  options.mission_file = file.string();
  options.flags["sensor_range"] = 5.0;
  EXPECT_EQ(resolve_mission(options, nullptr).sensor_range, 5.0);
  std::ofstream(file) << R"({"schema": "gs-mission/2", "sensor_rang": 3.0})";
  try {
    read_mission_file(file);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": /sensor_rang: unknown mission parameter");
  }
}

TEST(MissionFile, TheMapsOwnMissionGivenAgainIsOneInput) {
  const fs::path file = scratch("own-mission.json"), other = scratch("other-mission.json");
  std::ofstream(file) << R"({"schema": "gs-mission/2"})";
  std::ofstream(other) << R"({"schema": "gs-mission/2"})";
  MapSpec map;
  map.mission_path = file.string();
  MissionOptions options;
  EXPECT_EQ(mission_sources(options, &map).size(), 1u);
  // The same file by another path (as Makefile.pipeline passes it) counts once.
  options.mission_file = (file.parent_path() / "." / file.filename()).string();
  ASSERT_EQ(mission_sources(options, &map).size(), 1u);
  EXPECT_EQ(mission_sources(options, &map)[0], fs::path(map.mission_path));
  options.mission_file = other.string();
  EXPECT_EQ(mission_sources(options, &map).size(), 2u);
  EXPECT_EQ(mission_sources(options, nullptr).size(), 1u);
}

TEST(MissionUnits, MetresConvertToTheCellsTheyWereWrittenFrom) {
  // The bundled maps' missions were 10 cells², 4 or 10 cells and 40 cells²: back exactly.
  for (auto [res, alpha_m2, hole_m2] : {std::tuple{0.2, 0.4, 1.6}, {0.25, 0.625, 2.5}, {0.15, 0.225, 0.9}}) {
    EXPECT_EQ(cells_from_area(alpha_m2, res), 10.0) << res;
    EXPECT_EQ(cells_from_area(hole_m2, res), 40.0) << res;
  }
  EXPECT_EQ(cells_at_least(0.2, 0.2), 1);
  EXPECT_EQ(cells_at_least(0.3, 0.15), 2);
  EXPECT_EQ(cells_at_least(0.25, 0.2), 2);  // rounded up: at least the length asked for
  EXPECT_EQ(cells_at_least(0, 0.2), 0);
  EXPECT_NEAR(cells_from_area(0.3, 0.2), 7.5, 1e-12);
}

TEST(MissionUnits, ParametersThatCannotWorkAtTheResolutionAreRefused) {
  const std::vector<std::string> all = {"alpha", "sensor_range", "cover_margin", "target_height", "flight_height"};
  Mission m;
  EXPECT_NO_THROW(check_mission_for_map(m, 0.15, all));
  auto message = [&](const Mission& bad, double res) {
    try {
      check_mission_for_map(bad, res, all);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Mission far = m;
  far.sensor_range = 40;
  EXPECT_EQ(message(far, 0.15), "sensor_range: 40 m is 266.667 cells at 0.15 m per cell; the sensor model "
                                "reaches at most 250 cells (37.5 m)");
  EXPECT_NO_THROW(check_mission_for_map(far, 0.2, all));  // 200 cells
  EXPECT_EQ(message(m, 1.0), "alpha: 0.225 m² is 0.225 cells² at 1 m per cell; the alpha shape needs more than 0.5 "
                             "cells² (0.5 m²)");
  Mission wide = m;
  wide.cover_margin = 4.2;
  EXPECT_EQ(message(wide, 0.15), "cover_margin: 4.2 m leaves nothing of sensor_range 4.2 m: it must be smaller");
  Mission tall = m;
  tall.target_height = 6;
  EXPECT_EQ(message(tall, 0.15), "target_height: 6 m is not below flight_height 6 m");
  // Only the parameters the stage reads are checked.
  EXPECT_NO_THROW(check_mission_for_map(far, 0.15, {"alpha"}));
}

}  // namespace
}  // namespace gs
