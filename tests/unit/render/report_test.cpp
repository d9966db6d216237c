// report.html's data (gs-report/1) and page: frames against an independent replay, steps against
// the plan, the page's embedding. The page's drawing is tested in a browser
// (tests/cli/report_browser_test.py).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/document.h"
#include "core/error.h"
#include "core/formats_io.h"
#include "render/report.h"
#include "render/tracks.h"
#include "testing/render_fixtures.h"
#include "visibility/contamination.h"
#include "visibility/detection.h"

namespace {

using namespace gs::render;

// RFC 4648 decoding, written here rather than taken from the code under test.
std::string unbase64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::string out;
  int bits = 0, acc = 0;
  for (char c : s) {
    const int v = value(c);
    if (v < 0) break;
    acc = (acc << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xff);
    }
  }
  return out;
}

cv::Mat decode_png(const std::string& b64) {
  const std::string bytes = unbase64(b64);
  return cv::imdecode(std::vector<uchar>(bytes.begin(), bytes.end()), cv::IMREAD_UNCHANGED);
}

struct ReportFixture {
  gs::testing::RenderRoom room = gs::testing::render_room();
  gs::testing::RenderMission mission;
  Scene scene;
  ReportFixture() {
    mission = gs::testing::column_sweep(room.terrain, scene.mission.sensor_range, scene.mission.flight_height, 6);
    scene.terrain = &room.terrain;
    scene.map_name = "room";
    scene.polygon = &room.polygon;
    scene.simple = &room.simple;
    scene.sweep = &mission.sweep;
    scene.plan = &mission.plan;
    scene.flight = &mission.flight;
  }
};

TEST(ReportBase64, KnownVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

// Frames evenly over the flight, positions where the flight log puts the UAVs, and cells in the
// state an independent replay has at that time.
TEST(ReportData, FramesAgreeWithTheFlightAndTheReplay) {
  ReportFixture f;
  const gs::visibility::DetectionSets sets(f.room.terrain, f.scene.mission);
  RenderOptions options;
  options.report_max_frames = 12;
  int count = 0;
  const gs::Json body = report_body(f.scene, options, sets, &count);
  const gs::Json& frames = body["frames"];
  ASSERT_EQ(count, 12);
  ASSERT_EQ(frames.size(), 12u);
  EXPECT_EQ(body["motion"], "flight log");
  EXPECT_EQ(body["uavs"].size(), f.mission.plan.uavs.size());

  const Tracks tracks = tracks_from_flight(f.mission.flight);
  gs::visibility::ReplayOptions ro;
  ro.snapshot_every = 1;
  const auto replay = gs::visibility::replay_contamination(sets, tracks.paths, ro);
  const auto& e = f.room.terrain.reachable;
  for (size_t k = 0; k < frames.size(); ++k) {
    const double t = frames[k]["t"];
    EXPECT_NEAR(t, tracks.start + (tracks.end - tracks.start) * k / 11.0, 1e-9);
    for (size_t i = 0; i < tracks.paths.size(); ++i) {
      const gs::Point2 p = gs::visibility::position_at(tracks.paths[i], t);
      EXPECT_NEAR(frames[k]["positions"][i][0].get<double>(), p.x(), 0.0006);
      EXPECT_NEAR(frames[k]["positions"][i][1].get<double>(), p.y(), 0.0006);
    }
    const cv::Mat cells = decode_png(frames[k]["cells"]);
    ASSERT_EQ(cells.type(), CV_8U);
    ASSERT_EQ(cells.cols, e.cols);
    ASSERT_EQ(cells.rows, e.rows);
    const gs::Grid<uint8_t>* truth = &replay.snapshots.front().contaminated;
    for (const auto& s : replay.snapshots)
      if (s.t <= t) truth = &s.contaminated;
    size_t dirty = 0, wrong = 0;
    for (int r = 0; r < e.rows; ++r)
      for (int c = 0; c < e.cols; ++c) {
        const uint8_t v = cells.at<uint8_t>(r, c);
        if (!e.at(c, r)) {
          wrong += v != 0;
          continue;
        }
        dirty += truth->at(c, r) != 0;
        wrong += (v == 170) != (truth->at(c, r) != 0);
        wrong += v != 85 && v != 170 && v != 255;
      }
    EXPECT_EQ(wrong, 0u) << "frame " << k;
    EXPECT_NEAR(frames[k]["cleared"].get<double>(), 1.0 - static_cast<double>(dirty) / replay.free_cells, 1e-9);
  }
  // Seen cells (255) appear once the UAVs fly.
  const cv::Mat last = decode_png(frames.back()["cells"]);
  EXPECT_GT(cv::countNonZero(last == 255), 0);
}

// Each step: the time its line is in place, the UAVs holding its poses and its lines; each frame
// names the last step in place by then.
TEST(ReportData, StepsFollowThePlan) {
  ReportFixture f;
  const gs::visibility::DetectionSets sets(f.room.terrain, f.scene.mission);
  RenderOptions options;
  options.report_max_frames = 30;
  const gs::Json body = report_body(f.scene, options, sets);
  const gs::Plan& plan = f.mission.plan;
  const gs::Json& steps = body["steps"];
  ASSERT_EQ(steps.size(), plan.uavs.front().waypoints.size());
  double latest = 0;
  for (size_t k = 0; k < steps.size(); ++k) {
    size_t duty = 0;
    for (const auto& u : plan.uavs) {
      latest = std::max(latest, u.planned_arrival[k]);
      duty += u.pose[k] >= 0;
    }
    EXPECT_DOUBLE_EQ(steps[k]["t"].get<double>(), latest);
    EXPECT_EQ(steps[k]["on_duty"].size(), duty);
    EXPECT_EQ(steps[k]["lines"].size(), f.mission.sweep.steps[k].lines.size());
  }
  for (const auto& frame : body["frames"]) {
    const int step = frame["step"];
    const double t = frame["t"];
    if (step >= 0) {
      EXPECT_LE(steps[step]["t"].get<double>(), t);
    }
    if (step + 1 < static_cast<int>(steps.size())) {
      EXPECT_GT(steps[step + 1]["t"].get<double>(), t);
    }
  }
  // The map: one pixel per cell.
  const cv::Mat base = decode_png(body["map"]["image"]);
  EXPECT_EQ(base.cols, f.room.terrain.height.cols);
  EXPECT_EQ(base.rows, f.room.terrain.height.rows);
  EXPECT_EQ(body["simple"]["bridges"].size(), f.room.simple.bridges.size());
}

TEST(ReportData, NeedsMotion) {
  ReportFixture f;
  f.scene.plan = nullptr;
  f.scene.flight = nullptr;
  const gs::visibility::DetectionSets sets(f.room.terrain, f.scene.mission);
  EXPECT_THROW(report_body(f.scene, RenderOptions{}, sets), gs::Error);
}

// Table I is flight.json's body; a file that is not one is refused with its pointer.
TEST(ReportData, TableFromFlightSummary) {
  ReportFixture f;
  gs::FlightSummary summary;
  summary.mission_time = 12.5;
  summary.uavs = {{10, 1, 0.5}, {20, 2, 0.75}};
  summary.min_separation = std::numeric_limits<double>::infinity();
  f.scene.summary = &summary;
  const gs::visibility::DetectionSets sets(f.room.terrain, f.scene.mission);
  RenderOptions options;
  options.report_max_frames = 2;
  const gs::Json body = report_body(f.scene, options, sets);
  EXPECT_EQ(body["table"]["team_size"], 2);
  EXPECT_TRUE(body["table"]["min_separation"].is_null());
  EXPECT_EQ(body["table"]["uavs"][1]["total_distance"], 20.0);
  const gs::FlightSummary back = gs::read_flight_body(gs::JsonView(body["table"], "table"));
  EXPECT_EQ(back.uavs.size(), 2u);
  EXPECT_DOUBLE_EQ(back.uavs[1].average_velocity, 0.75);
  gs::Json bad = body["table"];
  bad["uavs"][0]["total_waiting"] = -1;
  EXPECT_THROW(gs::read_flight_body(gs::JsonView(bad, "flight.json")), gs::Error);
}

// The page: template filled, data embedded so that no string in it can end the script element,
// the same bytes for the same document.
TEST(ReportPage, EmbedsTheDocumentSafely) {
  ReportFixture f;
  f.scene.map_name = "a </script><b>@DATA@";
  const gs::visibility::DetectionSets sets(f.room.terrain, f.scene.mission);
  RenderOptions options;
  options.report_max_frames = 3;
  gs::Json doc = gs::make_document("report", "gs-render", gs::Json::object(), {});
  gs::append_body(doc, report_body(f.scene, options, sets));
  const std::string page = report_html(doc, "Mission report: " + f.scene.caption());
  EXPECT_EQ(page, report_html(doc, "Mission report: " + f.scene.caption()));
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(page.find("@STYLE@"), std::string::npos);
  EXPECT_EQ(page.find("@SCRIPT@"), std::string::npos);
  EXPECT_NE(page.find("<title>Mission report: a &lt;/script&gt;&lt;b&gt;@DATA@"), std::string::npos);
  const std::string open = "<script type=\"application/json\" id=\"gs-report-data\">";
  const size_t start = page.find(open);
  ASSERT_NE(start, std::string::npos);
  const size_t end = page.find("</script>", start);
  const gs::Json back = gs::parse_json(page.substr(start + open.size(), end - start - open.size()), "page");
  EXPECT_EQ(back, doc);
  EXPECT_EQ(back["map"]["name"], "a </script><b>@DATA@");
  EXPECT_NE(page.find("gsReport"), std::string::npos);  // the script is in
}

}  // namespace
