// Pictures for large teams, their SVG form and the video: one colour per UAV, the raster and the
// vector picture drawn by the same calls, an H.264 file with the frames the pace asks for.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/error.h"
#include "render/render.h"
#include "render/svg.h"
#include "render/video.h"
#include "testing/render_fixtures.h"
#include "testing/scratch.h"
#include "visibility/detection.h"

namespace {

using namespace gs::render;

// A plan of `n` UAVs on the room: UAV i flies from the bottom row up its own column, so every
// UAV's path and end marker are visible somewhere.
gs::Plan column_plan(const gs::Terrain25D& t, int n) {
  gs::Plan plan;
  plan.team_size = n;
  const int cols = t.height.cols, rows = t.height.rows;
  for (int i = 0; i < n; ++i) {
    gs::UavPlan u;
    const int col = 3 + (cols - 6) * i / std::max(1, n - 1);
    for (int k = 0; k < 4; ++k) {
      // Rows 3 … rows/3: free in the room fixture (its inner block is in the middle).
      const gs::Point2 p = t.geo.cell_centre(col, rows - 4 - k * (rows / 12));
      u.waypoints.push_back({p.x(), p.y(), 3.0});
      u.planned_arrival.push_back(10.0 * k);
      u.pose.push_back(i);
      u.phase.push_back(0);
    }
    plan.uavs.push_back(u);
  }
  plan.planned_mission_time = 30;
  return plan;
}

uint32_t key(Colour c) { return static_cast<uint32_t>(c[0]) << 16 | static_cast<uint32_t>(c[1]) << 8 | c[2]; }

TEST(RenderPalette, SixtyFourDistinctColoursStableAcrossCalls) {
  std::set<uint32_t> seen;
  for (int i = 0; i < 64; ++i) {
    EXPECT_EQ(palette(i), palette(i));
    for (int j = 0; j < i; ++j) {
      const cv::Vec3i d = cv::Vec3i(palette(i)) - cv::Vec3i(palette(j));
      // Apart by more than a JPEG's or a viewer's rounding; well apart on Freiburg's team of 34.
      EXPECT_GT(cv::norm(d, cv::NORM_L1), i < 34 ? 60 : 30) << i << " and " << j << " look alike";
    }
    seen.insert(key(palette(i)));
  }
  EXPECT_EQ(seen.size(), 64u);
  // The first ten are the long-standing fixed colours: small teams keep their pictures.
  EXPECT_EQ(palette(0), rgb(31, 119, 180));
  EXPECT_EQ(palette(9), rgb(90, 90, 90));
}

// The room with a plan of 34 UAVs, Freiburg's team size.
struct LargeTeam {
  gs::testing::RenderRoom room = gs::testing::render_room(160, 120);
  gs::Plan plan = column_plan(room.terrain, 34);
  Scene scene;
  LargeTeam(const LargeTeam&) = delete;
  LargeTeam() {
    scene.terrain = &room.terrain;
    scene.map_name = "room";
    scene.plan = &plan;
  }
};

TEST(RenderTrajectories, ThirtyFourUavsThirtyFourColours) {
  const LargeTeam team;
  const Scene& scene = team.scene;
  for (const Picture& p : {render_trajectories(scene, {}), render_trajectory_panels(scene, {})}) {
    std::set<uint32_t> present;
    for (int y = 0; y < p.image.rows; ++y)
      for (int x = 0; x < p.image.cols; ++x) present.insert(key(p.image.at<Colour>(y, x)));
    int found = 0;
    for (int i = 0; i < 34; ++i) found += present.count(key(palette(i))) > 0;
    EXPECT_EQ(found, 34);
  }
  const Picture panels = render_trajectory_panels(scene, {});
  EXPECT_EQ(panels.panels.size(), 34u);
}

TEST(RenderSvg, RecordsThePictureWithoutChangingIt) {
  LargeTeam team;
  Scene& scene = team.scene;
  scene.map_name = "room <&> \"quoted\"";
  const Picture plain = render_trajectories(scene, {});
  std::string doc;
  {
    const svg::Recording recording;
    const Picture recorded = render_trajectories(scene, {});
    EXPECT_EQ(cv::countNonZero(cv::Mat(plain.image != recorded.image).reshape(1)), 0);
    doc = recording.document(recorded.image);
  }
  EXPECT_EQ(doc.rfind("<?xml", 0), 0u);
  EXPECT_NE(doc.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(doc.find("room &lt;&amp;&gt; &quot;quoted&quot;"), std::string::npos);
  // One polyline (and its white casing) per UAV, each in its own colour.
  std::set<std::string> strokes;
  size_t polylines = 0;
  for (size_t at = doc.find("<polyline"); at != std::string::npos; at = doc.find("<polyline", at + 1)) {
    ++polylines;
    const size_t s = doc.find("stroke=\"", at);
    strokes.insert(doc.substr(s + 8, 7));
  }
  EXPECT_GE(polylines, 68u);
  EXPECT_GE(strokes.size(), 35u);  // 34 UAVs and the white casing
  EXPECT_THROW(svg::Recording().document(plain.image), gs::Error);
}

TEST(RenderSvg, Base64) {
  EXPECT_EQ(svg::base64({}), "");
  EXPECT_EQ(svg::base64({'f'}), "Zg==");
  EXPECT_EQ(svg::base64({'f', 'o'}), "Zm8=");
  EXPECT_EQ(svg::base64({'f', 'o', 'o', 'b', 'a', 'r'}), "Zm9vYmFy");
}

TEST(RenderVideo, PaceFitsLongAndShortMissions) {
  const RenderOptions o;
  const VideoPace freiburg = video_pace(10596, o);
  EXPECT_EQ(freiburg.mission_seconds_per_second, 120);
  EXPECT_EQ(freiburg.label, "2 min of mission per second");
  EXPECT_NEAR(freiburg.frames / double(freiburg.fps), 88.3, 0.2);
  const VideoPace corridor = video_pace(305, o);
  EXPECT_EQ(corridor.mission_seconds_per_second, 5);
  EXPECT_EQ(corridor.label, "5 s of mission per second");
  EXPECT_EQ(video_pace(0, o).frames, 1);
}

TEST(RenderVideo, YuvOfKnownColours) {
  cv::Mat img(2, 4, CV_8UC3, cv::Scalar(255, 255, 255));
  img(cv::Rect(2, 0, 2, 2)).setTo(cv::Scalar(0, 0, 0));
  const auto yuv = VideoEncoder::i420(img);
  ASSERT_EQ(yuv.size(), 12u);
  EXPECT_EQ(yuv[0], 235);   // white: Y 235
  EXPECT_EQ(yuv[2], 16);    // black: Y 16
  EXPECT_EQ(yuv[8], 128);   // neutral chroma
  EXPECT_EQ(yuv[9], 128);
  EXPECT_EQ(yuv[10], 128);
  EXPECT_EQ(yuv[11], 128);
}

// The video of a short mission: an MP4 with the frames of the pace; encoding again gives the
// same bytes.
TEST(RenderVideo, EncodesTheMissionDeterministically) {
  const auto room = gs::testing::render_room();
  const auto mission = gs::testing::column_sweep(room.terrain, 4.2, 3.0, 6);
  Scene scene;
  scene.terrain = &room.terrain;
  scene.map_name = "room";
  scene.plan = &mission.plan;
  const gs::visibility::DetectionSets sets(room.terrain, scene.mission);
  RenderOptions options;
  options.video_max_seconds = 4;
  const gs::testing::TempDir dir("render-video");
  auto encode = [&](const std::string& name) {
    const std::string path = (dir.path / name).string();
    const int frames = render_video(scene, options, sets, path, name);
    std::ifstream in(path, std::ios::binary);
    return std::make_pair(frames, std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  };
  const auto [frames, bytes] = encode("a.mp4");
  const VideoPace pace = video_pace(mission.plan.planned_mission_time, options);
  EXPECT_EQ(frames, pace.frames + pace.hold_frames);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");
  EXPECT_NE(bytes.find("avc1"), std::string::npos);
  EXPECT_EQ(encode("b.mp4").second, bytes);
  EXPECT_NE(gs::testing::error_of([&] { render_video(scene, options, sets, (dir.path / "no/such/x.mp4").string(), "x.mp4"); })
                .find("x.mp4: ffmpeg"),
            std::string::npos);
}

}  // namespace
