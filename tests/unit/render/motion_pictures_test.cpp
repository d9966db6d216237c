// Contamination snapshots, the animation and the files gs-render writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "core/flight_log.h"
#include "core/formats_io.h"
#include "core/terrain.h"
#include "gif_decoder.h"
#include "render/render.h"
#include "render/tracks.h"
#include "testing/paths.h"
#include "testing/render_fixtures.h"
#include "visibility/contamination.h"
#include "visibility/detection.h"

namespace {

using namespace gs::render;
using gs::Cell;

struct MotionPictureFixture {
  gs::testing::RenderRoom room = gs::testing::render_room();
  gs::testing::RenderMission mission;
  Scene scene;
  MotionPictureFixture() {
    mission = gs::testing::column_sweep(room.terrain, scene.mission.sensor_range, scene.mission.flight_height, 6);
    scene.terrain = &room.terrain;
    scene.map_name = "room";
  }
};

TEST(RenderTracks, FromPlanAndFlight) {
  MotionPictureFixture f;
  const Tracks plan = tracks_from_plan(f.mission.plan);
  ASSERT_EQ(plan.paths.size(), f.mission.plan.uavs.size());
  EXPECT_DOUBLE_EQ(plan.end, f.mission.plan.planned_mission_time);
  for (const auto& p : plan.paths)
    for (size_t k = 1; k < p.size(); ++k) EXPECT_GT(p[k].t, p[k - 1].t);
  const Tracks flown = tracks_from_flight(f.mission.flight);
  ASSERT_EQ(flown.paths.size(), plan.paths.size());
  EXPECT_TRUE(flown.from_flight);
  const auto times = snapshot_times(flown, 5);
  ASSERT_EQ(times.size(), 5u);
  EXPECT_DOUBLE_EQ(times.front(), flown.start);
  EXPECT_DOUBLE_EQ(times.back(), flown.end);
  Scene empty;
  empty.terrain = &f.room.terrain;
  EXPECT_THROW(scene_tracks(empty), gs::Error);
}

// Every cell of E whose pixel shows only the contamination tint agrees with an independent replay.
TEST(RenderContamination, SnapshotsAgreeWithTheReplay) {
  MotionPictureFixture f;
  f.scene.flight = &f.mission.flight;
  const gs::visibility::DetectionSets sets(f.room.terrain, f.scene.mission);
  RenderOptions options;
  options.contamination_frames = 4;
  const Picture p = render_contamination(f.scene, options, sets);
  ASSERT_EQ(p.panels.size(), 4u);
  ASSERT_EQ(p.panel_times.size(), 4u);
  EXPECT_LE(std::max(p.image.cols, p.image.rows), 1200);

  const Tracks tracks = tracks_from_flight(f.mission.flight);
  gs::visibility::ReplayOptions ro;
  ro.snapshot_every = 1;
  const auto replay = gs::visibility::replay_contamination(sets, tracks.paths, ro);
  const cv::Mat base = base_map(f.room.terrain);
  const auto& e = f.room.terrain.reachable;
  for (size_t k = 0; k < p.panels.size(); ++k) {
    const View& v = p.panels[k];
    // The reference state: the last snapshot at or before the panel's time.
    const gs::Grid<uint8_t>* truth = &replay.snapshots.front().contaminated;
    for (const auto& s : replay.snapshots)
      if (s.t <= p.panel_times[k]) truth = &s.contaminated;
    // Cells seen at that moment carry the footprint overlay: leave them out.
    gs::Grid<uint8_t> seen(e.cols, e.rows, 0);
    for (const auto& path : tracks.paths) {
      const gs::Point2 q = gs::visibility::position_at(path, p.panel_times[k]);
      sets.at_position(q.x(), q.y()).mark(seen, uint8_t{1});
    }
    int red = 0, green = 0, truly_red = 0, sampled = 0;
    for (int r = 0; r < e.rows; r += 2)
      for (int c = 0; c < e.cols; c += 2) {
        if (!e.at(c, r) || seen.at(c, r)) continue;
        ++sampled;
        truly_red += truth->at(c, r) != 0;
        const Colour faded = muted(base.at<Colour>(r, c), 0.4);
        const Colour px = p.image.at<Colour>(v.pixel_index(v.geo.cell_centre(c, r).x(), v.geo.cell_centre(c, r).y()));
        if (px == mix(faded, colour::contaminated, 0.4)) {
          EXPECT_TRUE(truth->at(c, r)) << "panel " << k << " cell " << c << "," << r << " drawn contaminated";
          ++red;
        } else if (px == mix(faded, colour::cleared, 0.4)) {
          EXPECT_FALSE(truth->at(c, r)) << "panel " << k << " cell " << c << "," << r << " drawn clear";
          ++green;
        }
      }
    // Most cells show their state plainly, in the proportions of the replay.
    EXPECT_GT(red + green, sampled / 2) << "panel " << k;
    EXPECT_NEAR(static_cast<double>(red) / (red + green), static_cast<double>(truly_red) / sampled, 0.15)
        << "panel " << k;
  }
}

TEST(RenderAnimation, DecodesWithinBounds) {
  MotionPictureFixture f;
  f.scene.plan = &f.mission.plan;
  const gs::visibility::DetectionSets sets(f.room.terrain, f.scene.mission);
  RenderOptions options;
  options.animation_max_frames = 40;
  int frames = 0;
  const std::string gif = render_animation(f.scene, options, sets, &frames);
  const auto g = gs::render::testing::decode_gif(gif);
  EXPECT_TRUE(g.trailer);
  EXPECT_EQ(g.loop, 0);
  EXPECT_EQ(static_cast<int>(g.frames.size()), frames);
  EXPECT_LE(frames, 40);
  EXPECT_GE(frames, 10);
  EXPECT_LE(std::max(g.width, g.height), 800);
  EXPECT_LE(g.palette.size(), 256u);
  // The UAVs' colours are in the palette exactly, and the frames change as they fly.
  for (size_t i = 0; i < f.mission.plan.uavs.size(); ++i)
    EXPECT_NE(std::find(g.palette.begin(), g.palette.end(), palette(static_cast<int>(i))), g.palette.end());
  EXPECT_GT(cv::countNonZero(g.frames.front() != g.frames[g.frames.size() / 2]), 1000);
  int uav_pixels = 0;
  const cv::Mat& last = g.frames.back();
  for (int y = 0; y < last.rows; ++y)
    for (int x = 0; x < last.cols; ++x) uav_pixels += g.palette[last.at<uint8_t>(y, x)] == palette(0);
  EXPECT_GT(uav_pixels, 20);
}

TEST(RenderFiles, WritesEveryPictureFromFiles) {
  MotionPictureFixture f;
  const auto folder = gs::testing::binary_dir() / "test-render-output";
  std::filesystem::remove_all(folder);
  gs::testing::write_render_inputs(folder / "in", f.mission, &f.room);
  // Read back the way the tool does.
  const auto polygon = gs::read_polygon_file((folder / "in/polygon.json").string());
  const auto simple = gs::read_simple_file((folder / "in/simple.json").string());
  const auto sweep = gs::read_sweep_file((folder / "in/sweep.json").string());
  const auto poses = gs::read_poses_file((folder / "in/poses.json").string());
  const auto plan = gs::read_plan_file((folder / "in/plan.json").string());
  const auto flight = gs::read_flight_log((folder / "in/flight.csv").string());
  f.scene.polygon = &polygon;
  f.scene.simple = &simple;
  f.scene.sweep = &sweep;
  f.scene.poses = &poses;
  f.scene.plan = &plan;
  f.scene.flight = &flight;
  EXPECT_EQ(f.scene.team_size(), plan.team_size);
  EXPECT_NE(f.scene.caption().find(std::to_string(plan.team_size) + " UAVs"), std::string::npos);
  RenderOptions options;
  options.animation_max_frames = 30;
  std::vector<std::string> lines;
  const auto written = write_pictures(f.scene, options, true, (folder / "out").string(),
                                      [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(written.size(), 12u);  // 7 pictures (the GIF included) and 5 SVGs
  EXPECT_EQ(lines.size(), written.size());
  for (const char* name : {"map.png", "sweep.png", "poses.png", "trajectories.png", "trajectories-per-uav.png",
                           "contamination.png"}) {
    const cv::Mat img = cv::imread((folder / "out" / name).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << name;
    EXPECT_LE(std::max(img.cols, img.rows), 1200) << name;
    EXPECT_GE(std::max(img.cols, img.rows), 800) << name;
  }
  std::ifstream in(folder / "out/flight.gif", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto g = gs::render::testing::decode_gif(bytes);
  EXPECT_LE(g.frames.size(), 30u);
  EXPECT_TRUE(g.trailer);
  // No temporary files left behind.
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder / "out")) files += entry.is_regular_file();
  EXPECT_EQ(files, 12u);
}

// The bundled corridor with a synthetic west-to-east sweep: every still picture, the way the tool
// reads its inputs. The files stay in the build folder for looking at with gs-render.
TEST(RenderFiles, BundledCorridorWithASyntheticMission) {
  const gs::LoadedMap map = gs::load_map(gs::testing::source_dir() / "maps/corridor/map.json");
  Scene scene;
  scene.terrain = &map.terrain;
  scene.map_name = map.spec.name;
  const auto mission = gs::testing::column_sweep(map.terrain, scene.mission.sensor_range, scene.mission.flight_height, 10);
  const auto folder = gs::testing::binary_dir() / "test-render-corridor";
  std::filesystem::remove_all(folder);
  gs::testing::write_render_inputs(folder / "in", mission);
  const auto sweep = gs::read_sweep_file((folder / "in/sweep.json").string());
  const auto poses = gs::read_poses_file((folder / "in/poses.json").string());
  const auto flight = gs::read_flight_log((folder / "in/flight.csv").string());
  scene.sweep = &sweep;
  scene.poses = &poses;
  scene.flight = &flight;
  const auto written = write_pictures(scene, {}, false, (folder / "out").string(), {});
  EXPECT_EQ(written.size(), 11u);  // 6 pictures and 5 SVGs
  for (const auto& path : written) {
    if (std::filesystem::path(path).extension() != ".png") continue;
    const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << path;
    EXPECT_LE(std::max(img.cols, img.rows), 1200) << path;
  }
}

TEST(RenderFiles, BadDataLeavesNoPartialOutput) {
  MotionPictureFixture f;
  gs::Plan plan = f.mission.plan;
  plan.uavs.front().waypoints.back().x = -50;  // off the map
  f.scene.plan = &plan;
  const auto folder = gs::testing::binary_dir() / "test-render-baddata";
  std::filesystem::remove_all(folder);
  EXPECT_THROW(write_pictures(f.scene, {}, false, folder.string(), {}), gs::Error);
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(RenderFiles, AnimationWithoutMotionIsAnError) {
  MotionPictureFixture f;
  const auto folder = gs::testing::binary_dir() / "test-render-nomotion";
  EXPECT_THROW(write_pictures(f.scene, {}, true, folder.string(), {}), gs::Error);
}

}  // namespace
