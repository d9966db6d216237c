// verify.json against schemas/verify.schema.json, and the gs-verify executable end to end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/document.h"
#include "core/flight_log.h"
#include "core/formats_io.h"
#include "core/output.h"
#include "core/raster_io.h"
#include "testing/paths.h"
#include "testing/scratch.h"
#include "testing/tools.h"
#include "testing/verify_scenes.h"
#include "verify/verify.h"

namespace {

namespace fs = std::filesystem;

struct TempDir : gs::testing::TempDir {
  TempDir() : gs::testing::TempDir("gs_verify_test") {}
};

using gs::testing::run_command;
using gs::testing::slurp;
using gs::testing::validate_json;

gs::Mission mission() {
  gs::Mission m;
  m.flight_height = 3.0;
  m.sensor_range = 1.5;
  m.target_height = 0.2;
  return m;
}

gs::testing::LineSweep sweep() {
  gs::testing::LineSweep w;
  w.uavs = 4;
  w.y_low = 0.15;
  w.y_high = 9.15;
  w.x_start = 0.5;
  w.x_end = 29.5;
  w.step = 0.3;
  w.speed = 0.5;
  return w;
}

gs::Plan gap_plan() {
  gs::Plan plan = gs::testing::line_sweep_plan(sweep());
  for (auto& p : plan.uavs[1].waypoints) p.y -= 0.6;
  for (auto& p : plan.uavs[2].waypoints) p.y += 0.6;
  return plan;
}

void write_document(const fs::path& path, const gs::verify::VerifyReport& r) {
  gs::Json doc = gs::make_document("verify", "gs-verify", gs::Json{{"sensor_range", 1.5}}, {});
  gs::append_body(doc, gs::verify::verify_body(r));
  gs::write_file_atomically(path.string(), gs::dump_json(doc));
}

TEST(VerifyJson, PassingAndFailingReportsValidate) {
  TempDir dir;
  gs::Terrain25D t = gs::testing::verify_corridor(200, 60, 0.15);
  const auto pass = gs::verify::verify_plan(t, mission(), gs::testing::line_sweep_plan(sweep()));
  const auto fail = gs::verify::verify_plan(t, mission(), gap_plan());
  ASSERT_TRUE(pass.guarantee);
  ASSERT_FALSE(fail.guarantee);
  write_document(dir.path / "pass.json", pass);
  write_document(dir.path / "fail.json", fail);
  EXPECT_EQ(validate_json({dir.path / "pass.json", dir.path / "fail.json"}), 0);
  const gs::Json j = gs::read_json_file(dir.path / "fail.json");
  EXPECT_EQ(j["first_recontamination"]["cause"], "gap between UAV 1 and UAV 2");
  EXPECT_EQ(j["guarantee"], false);
  EXPECT_TRUE(pass.first_recontamination == std::nullopt);
  // The check is not vacuous: an unknown member or a wrong kind is rejected.
  gs::Json bad = j;
  bad["first_recontamination"]["kind"] = "somewhere";
  gs::write_file_atomically((dir.path / "bad1.json").string(), gs::dump_json(bad));
  EXPECT_NE(validate_json({dir.path / "bad1.json"}, true), 0);
  bad = j;
  bad["extra"] = 1;
  gs::write_file_atomically((dir.path / "bad2.json").string(), gs::dump_json(bad));
  EXPECT_NE(validate_json({dir.path / "bad2.json"}, true), 0);
}

// A flat map on disk: elevation GeoTIFF (all 0), height rule on, 2-cell wall border.
fs::path write_map(const fs::path& dir) {
  const int cols = 204, rows = 66;
  gs::GeoTransform geo;
  geo.origin_x = -0.3;
  geo.origin_y = 9.6;
  geo.resolution = 0.15;
  gs::write_geotiff_u8((dir / "elevation.tif").string(), gs::Grid<uint8_t>(cols, rows, 0), geo);
  std::ofstream(dir / "map.json") << R"({"schema": "gs-map/2", "name": "flat", "elevation": {"file": "elevation.tif"},
    "resolution": 0.15, "origin": [-0.3, 9.6], "classification": {"height_rule": true, "grow": 0, "border": 0.3},
    "start": {"col": 100, "row": 30}})";
  return dir / "map.json";
}

TEST(VerifyTool, PlanAndFlightLogEndToEnd) {
  TempDir dir;
  const fs::path exe = gs::testing::binary_dir() / "bin" / "gs-verify";
  ASSERT_TRUE(fs::exists(exe)) << exe << " is not built";
  const fs::path map = write_map(dir.path);
  auto write_plan = [&](const fs::path& p, const gs::Plan& plan) {
    gs::Json doc = gs::make_document("plan", "gs-assign", gs::Json::object(), {});
    gs::append_body(doc, gs::plan_body(plan));
    gs::write_file_atomically(p.string(), gs::dump_json(doc));
  };
  write_plan(dir.path / "good.json", gs::testing::line_sweep_plan(sweep()));
  write_plan(dir.path / "gap.json", gap_plan());
  gs::write_file_atomically((dir.path / "flight.csv").string(),
                            gs::flight_log_csv(gs::testing::flight_log_of(gs::testing::line_sweep_plan(sweep()), 10)));
  // A log without the .csv extension is recognised by its content.
  fs::copy_file(dir.path / "flight.csv", dir.path / "flight.log");
  const std::string flags = " --map " + map.string() + " --flight-height 3 --sensor-range 1.5 --target-height 0.2 --threads 2";
  auto verify = [&](const std::string& input, const std::string& out) {
    return run_command(exe.string() + " " + (dir.path / input).string() + flags + " -o " + (dir.path / out).string() +
                       " 2> " + (dir.path / (out + ".err")).string());
  };

  EXPECT_EQ(verify("good.json", "good.verify.json"), 0) << slurp(dir.path / "good.verify.json.err");
  gs::Json good = gs::read_json_file(dir.path / "good.verify.json");
  EXPECT_EQ(good["guarantee"], true);
  EXPECT_EQ(good["source"], "plan");
  EXPECT_EQ(good["parameters"]["sensor_range"], 1.5);
  EXPECT_EQ(good["inputs"][0]["name"], "good.json");

  for (const char* log : {"flight.csv", "flight.log"}) {
    const std::string out = std::string(log) + ".verify.json";
    EXPECT_EQ(verify(log, out), 0) << slurp(dir.path / (out + ".err"));
    EXPECT_EQ(gs::read_json_file(dir.path / out)["source"], "flight-log");
  }

  EXPECT_EQ(verify("gap.json", "gap.verify.json"), 1);
  ASSERT_TRUE(fs::exists(dir.path / "gap.verify.json"));  // written before failing
  EXPECT_EQ(validate_json({dir.path / "good.verify.json", dir.path / "flight.csv.verify.json",
                      dir.path / "flight.log.verify.json", dir.path / "gap.verify.json"}),
            0);
  const std::string err = slurp(dir.path / "gap.verify.json.err");
  EXPECT_EQ(err.rfind("gs-verify: error: guarantee violated: ", 0), 0u) << err;
  EXPECT_NE(err.find("cells contaminated at the end; first recontamination at t="), std::string::npos) << err;
  EXPECT_NE(err.find("gap between UAV 1 and UAV 2"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;

  // Usage errors exit 2, bad input 1.
  EXPECT_EQ(run_command(exe.string() + " 2>/dev/null"), 2);
  std::ofstream(dir.path / "junk.json") << "{\"schema\": \"gs-poses/1\"}";
  EXPECT_EQ(verify("junk.json", "junk.verify.json"), 1);
}

}  // namespace
