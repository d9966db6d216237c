// The pictures draw what the data says where the data says it.
#include <gtest/gtest.h>

#include <set>

#include "core/terrain.h"
#include "render/canvas.h"
#include "render/legend.h"
#include "render/render.h"
#include "testing/paths.h"
#include "testing/render_fixtures.h"
#include "visibility/detection.h"

namespace {

using namespace gs::render;
using gs::Cell;
using gs::Point2;

struct SweepPictureFixture {
  gs::testing::RenderRoom room = gs::testing::render_room();
  gs::testing::RenderMission mission;
  Scene scene;
  static constexpr int kStride = 4;  // columns between sweep steps
  SweepPictureFixture() {
    mission = gs::testing::column_sweep(room.terrain, scene.mission.sensor_range, scene.mission.flight_height, kStride);
    scene.terrain = &room.terrain;
    scene.map_name = "room";
  }
};

Colour at(const Picture& p, const View& v, double x, double y) {
  const cv::Point px = v.pixel_index(x, y);
  EXPECT_TRUE(v.rect.contains(px));
  return p.image.at<Colour>(px);
}
Colour at(const Picture& p, const View& v, Point2 w) { return at(p, v, w.x(), w.y()); }
Colour at_cell(const Picture& p, const View& v, Cell c) { return at(p, v, v.geo.cell_centre(c)); }

int distance(Colour a, Colour b) { return static_cast<int>(cv::norm(cv::Vec3i(a) - cv::Vec3i(b), cv::NORM_L1)); }

// Sized within bounds, not blank: many colours and real contrast.
void expect_a_real_picture(const Picture& p, int max_side = 1200) {
  ASSERT_FALSE(p.image.empty());
  EXPECT_EQ(p.image.type(), CV_8UC3);
  EXPECT_LE(std::max(p.image.cols, p.image.rows), max_side);
  EXPECT_GE(std::max(p.image.cols, p.image.rows), max_side * 2 / 3);
  std::set<uint32_t> colours;
  for (int y = 0; y < p.image.rows; y += 2)
    for (int x = 0; x < p.image.cols; x += 2) {
      const Colour c = p.image.at<Colour>(y, x);
      colours.insert(static_cast<uint32_t>(c[0]) << 16 | static_cast<uint32_t>(c[1]) << 8 | c[2]);
    }
  EXPECT_GE(colours.size(), 12u);
  cv::Scalar mean, stddev;
  cv::meanStdDev(p.image, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 30.0);
  for (const View& v : p.panels) EXPECT_EQ(v.rect & cv::Rect(0, 0, p.image.cols, p.image.rows), v.rect);
}

TEST(RenderLayout, ViewInvertsTheGeoTransform) {
  SweepPictureFixture f;
  const Picture p = render_map(f.scene, {});
  const View& v = p.panels.front();
  // The pixel at a cell's centre maps back to that cell, for cells all over the raster.
  for (int r = 0; r < v.rows; r += 7)
    for (int c = 0; c < v.cols; c += 5) {
      const cv::Point px = v.pixel_index(v.geo.cell_centre(c, r).x(), v.geo.cell_centre(c, r).y());
      EXPECT_EQ(v.col_at(px.x), c);
      EXPECT_EQ(v.row_at(px.y), r);
    }
  // North up, x east.
  const cv::Point2d west = v.pixel(1, 5), east = v.pixel(10, 5), north = v.pixel(5, 12), south = v.pixel(5, 2);
  EXPECT_LT(west.x, east.x);
  EXPECT_LT(north.y, south.y);
}

TEST(RenderLayout, PickStepsSpreadsEvenly) {
  EXPECT_EQ(pick_steps(100, 6), (std::vector<int>{0, 20, 40, 59, 79, 99}));
  EXPECT_EQ(pick_steps(3, 9), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(pick_steps(5, 1), (std::vector<int>{4}));
  EXPECT_TRUE(pick_steps(0, 4).empty());
}

TEST(RenderLayout, ScaleBarIsANiceNumberThatFits) {
  View v;
  v.geo.resolution = 0.25;
  v.scale = 4;  // 16 px per metre
  EXPECT_DOUBLE_EQ(scale_bar_metres(v, 170), 10.0);
  EXPECT_DOUBLE_EQ(scale_bar_metres(v, 100), 5.0);
  EXPECT_DOUBLE_EQ(scale_bar_metres(v, 40), 2.0);
}

TEST(RenderBaseMap, HillshadeLightsSlopesFacingNorthWest) {
  gs::Grid<float> h(20, 20, 0.0f);
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c) h.at(c, r) = static_cast<float>(0.5 * c);  // rises to the east
  const auto rising_east = hillshade(h, 1.0);
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c) h.at(c, r) = static_cast<float>(-0.5 * c);  // rises to the west
  const auto rising_west = hillshade(h, 1.0);
  // Light from the north-west: a slope rising to the east faces west, toward the light.
  EXPECT_GT(rising_east.at(10, 10), rising_west.at(10, 10) + 0.2f);
  const auto flat = hillshade(gs::Grid<float>(5, 5, 2.0f), 1.0);
  EXPECT_NEAR(flat.at(2, 2), std::sin(45 * CV_PI / 180), 1e-6);
}

TEST(RenderMap, DrawsClassesPolygonAndBridges) {
  SweepPictureFixture f;
  f.scene.simple = &f.room.simple;
  const Picture p = render_map(f.scene, {});
  expect_a_real_picture(p);
  const View& v = p.panels.front();
  EXPECT_EQ(at_cell(p, v, f.room.wall_cell), colour::wall);
  EXPECT_EQ(at_cell(p, v, {0, 0}), colour::wall);
  // A free cell is drawn in its class colour, hill-shaded: near the ground tint, far from walls.
  const Colour free = at_cell(p, v, f.room.free_cell);
  EXPECT_LT(distance(free, class_colour(f.room.terrain, f.room.free_cell.col, f.room.free_cell.row)), 60);
  EXPECT_GT(distance(free, colour::wall), 200);
  const gs::Bridge& b = f.room.simple.bridges.front();
  const Point2 mid((b.from.x() + b.to.x()) / 2, (b.from.y() + b.to.y()) / 2);
  EXPECT_LT(distance(at(p, v, mid), colour::bridge), 40);
  // Simplified outer ring: the middle of its northern edge.
  const auto& o = f.room.simple.simplified.outer;
  EXPECT_LT(distance(at(p, v, (o[2].x() + o[3].x()) / 2, o[2].y()), colour::simple_ring), 60);
}

TEST(RenderMap, DrawsPolygonRingsAndHoles) {
  SweepPictureFixture f;
  f.scene.polygon = &f.room.polygon;
  const Picture p = render_map(f.scene, {});
  const View& v = p.panels.front();
  const auto& o = f.room.polygon.outer;
  const auto& h = f.room.polygon.holes.front();
  EXPECT_LT(distance(at(p, v, (o[0].x() + o[1].x()) / 2, o[0].y()), colour::polygon_outer), 60);
  EXPECT_LT(distance(at(p, v, h[0].x(), (h[0].y() + h[1].y()) / 2), colour::polygon_hole), 60);
}

TEST(RenderMap, BundledCorridorMap) {
  const gs::LoadedMap map = gs::load_map(gs::testing::source_dir() / "maps/corridor/map.json");
  Scene scene;
  scene.terrain = &map.terrain;
  scene.map_name = map.spec.name;
  const Picture p = render_map(scene, {});
  expect_a_real_picture(p);
  const View& v = p.panels.front();
  const auto& t = map.terrain;
  int walls = 0, free = 0;
  for (int r = 0; r < t.height.rows; r += 9)
    for (int c = 0; c < t.height.cols; c += 9) {
      const Colour px = at_cell(p, v, {c, r});
      if (t.terrain.at(c, r) == gs::Terrain::wall) {
        EXPECT_EQ(px, colour::wall) << c << "," << r;
        ++walls;
      } else if (t.reachable.at(c, r)) {
        EXPECT_GT(distance(px, colour::wall), 200) << c << "," << r;
        ++free;
      }
    }
  EXPECT_GT(walls, 10);
  EXPECT_GT(free, 10);
}

TEST(RenderPoses, MarkersAndFootprintsAtThePoses) {
  SweepPictureFixture f;
  f.scene.poses = &f.mission.poses;
  f.scene.sweep = &f.mission.sweep;
  const gs::visibility::DetectionSets sets(f.room.terrain, f.scene.mission);
  const Picture p = render_poses(f.scene, {}, sets);
  expect_a_real_picture(p);
  ASSERT_EQ(p.panels.size(), p.panel_steps.size());
  ASSERT_GE(p.panels.size(), 4u);
  const cv::Mat base = base_map(f.room.terrain);
  int footprints_checked = 0;
  for (size_t k = 0; k < p.panels.size(); ++k) {
    const View& v = p.panels[k];
    const auto& poses = f.mission.poses.steps[static_cast<size_t>(p.panel_steps[k])].poses;
    for (size_t i = 0; i < poses.size(); ++i)
      EXPECT_EQ(at(p, v, poses[i].position.x, poses[i].position.y), palette(static_cast<int>(i)))
          << "panel " << k << " pose " << i;
    // A cell seen by exactly one pose, away from its outline and the sweep line, is tinted in
    // that pose's colour; a cell nobody sees shows the faded map only.
    for (size_t i = 0; i < poses.size(); ++i) {
      const Cell centre = v.geo.cell_of(poses[i].position.x, poses[i].position.y);
      const Cell probe{centre.col + 5, centre.row + 2};
      int seen_by = 0;
      for (const auto& q : poses) seen_by += sets.at_position(q.position.x, q.position.y).contains(probe);
      if (seen_by != 1 || !sets.at(centre).contains(probe)) continue;
      const Colour faded = mix(base.at<Colour>(probe.row, probe.col), colour::background, 0.45);  // as drawn
      EXPECT_LT(distance(at_cell(p, v, probe), mix(faded, palette(static_cast<int>(i)), 0.35)), 6);
      ++footprints_checked;
    }
  }
  EXPECT_GT(footprints_checked, 3);
  // Far from every pose of the first panel: the faded base map.
  const View& v0 = p.panels.front();
  const Cell far{f.room.terrain.height.cols - 4, f.room.terrain.height.rows / 2};
  EXPECT_EQ(at_cell(p, v0, far), mix(base.at<Colour>(far.row, far.col), colour::background, 0.45));
}

TEST(RenderTrajectories, WaypointsInTheirUavColour) {
  SweepPictureFixture f;
  f.scene.plan = &f.mission.plan;
  const Picture p = render_trajectories(f.scene, {});
  expect_a_real_picture(p);
  const View& v = p.panels.front();
  const auto& uavs = f.mission.plan.uavs;
  int checked = 0;
  for (size_t i = 0; i < uavs.size(); ++i)
    for (size_t k = 1; k + 1 < uavs[i].waypoints.size(); ++k) {
      const auto& w = uavs[i].waypoints[k];
      const cv::Point2d px = v.pixel(w.x, w.y);
      bool alone = true;  // no other UAV's waypoint and no start or end marker nearby
      for (size_t j = 0; j < uavs.size(); ++j)
        for (size_t m = 0; m < uavs[j].waypoints.size(); ++m) {
          const cv::Point2d q = v.pixel(uavs[j].waypoints[m].x, uavs[j].waypoints[m].y);
          const bool endpoint = m == 0 || m + 1 == uavs[j].waypoints.size();
          if ((j != i || endpoint) && cv::norm(q - px) < (endpoint ? 14 : 8)) alone = false;
        }
      if (!alone) continue;
      EXPECT_EQ(at(p, v, w.x, w.y), palette(static_cast<int>(i))) << "UAV " << i << " waypoint " << k;
      ++checked;
    }
  EXPECT_GT(checked, 5);
}

TEST(RenderTrajectories, FlownPathsWithoutAPlan) {
  SweepPictureFixture f;
  f.scene.flight = &f.mission.flight;
  const Picture p = render_trajectories(f.scene, {});
  expect_a_real_picture(p);
  // Midway between two logged samples of UAV 0, the path is drawn in UAV 0's colour.
  const View& v = p.panels.front();
  int checked = 0;
  for (size_t s = 0; s + 1 < f.mission.flight.size(); ++s) {
    const auto& a = f.mission.flight[s];
    if (a.uav != 0 || a.waiting) continue;
    const cv::Point2d here = v.pixel(a.position.x, a.position.y);
    bool near_other = false;  // another UAV's path, or a start or end marker
    for (const auto& q : f.mission.flight)
      if (q.uav != 0 && cv::norm(v.pixel(q.position.x, q.position.y) - here) < 8) near_other = true;
    for (const auto& u : f.mission.plan.uavs)
      for (const auto* w : {&u.waypoints.front(), &u.waypoints.back()})
        if (cv::norm(v.pixel(w->x, w->y) - here) < 14) near_other = true;
    if (near_other) continue;
    EXPECT_LT(distance(at(p, v, a.position.x, a.position.y), palette(0)), 60);
    if (++checked > 20) break;
  }
  EXPECT_GT(checked, 3);
}

TEST(RenderSweep, LinesInTheStepColourAndClearedSpaceBehindThem) {
  SweepPictureFixture f;
  f.scene.sweep = &f.mission.sweep;
  f.scene.simple = &f.room.simple;
  const Picture p = render_sweep(f.scene, {});
  expect_a_real_picture(p);
  const int count = static_cast<int>(f.mission.sweep.steps.size());
  ASSERT_GE(count, 6);
  ASSERT_GE(p.panels.size(), 6u);
  const cv::Mat base = base_map(f.room.terrain);
  const size_t k = p.panels.size() / 2;
  const View& v = p.panels[k];
  const int step = p.panel_steps[k];
  const auto& line = f.mission.sweep.steps[static_cast<size_t>(step)].lines.front();
  const Point2 mid((line.points.front().x() + line.points.back().x()) / 2,
                   (line.points.front().y() + line.points.back().y()) / 2);
  EXPECT_LT(distance(at(p, v, mid), ramp(static_cast<double>(step) / (count - 1))), 40);

  // West of the line, midway between two earlier lines: cleared. Far east: contaminated.
  const Cell line_cell = v.geo.cell_of(mid);
  const Cell west{line_cell.col - 3 * SweepPictureFixture::kStride - SweepPictureFixture::kStride / 2, f.room.free_cell.row};
  const Cell east{f.room.terrain.height.cols - 5, f.room.free_cell.row};
  const auto faded = [&](Cell c) { return muted(base.at<Colour>(c.row, c.col), 0.4); };
  ASSERT_GT(west.col, 2);
  EXPECT_EQ(at_cell(p, v, west), mix(faded(west), colour::cleared, 0.5));
  EXPECT_EQ(at_cell(p, v, east), mix(faded(east), colour::contaminated, 0.22));
  // The first step has cleared nothing.
  EXPECT_EQ(at_cell(p, p.panels.front(), west), mix(faded(west), colour::contaminated, 0.22));
}

// A caption wider than its panel is drawn smaller, within the panel's width, so that captions of
// neighbouring panels do not run into each other.
TEST(FramePanel, CaptionShrinksToThePanelWidth) {
  const std::string caption = "t = 1 h 52 min: 89.6% cleared";
  const int width = text_width(caption, 0.36);
  ASSERT_GT(text_width(caption, 0.45), width + 10) << "at the normal size it would run over";
  View view;
  view.rect = cv::Rect(10, 40, width, 50);
  cv::Mat image(120, 400, CV_8UC3, cv::Scalar(255, 255, 255));
  frame_panel(image, view, caption);
  int drawn = 0, beyond = 0;
  for (int y = 0; y < view.rect.y - 1; ++y)
    for (int x = 0; x < image.cols; ++x)
      if (image.at<Colour>(y, x) != Colour(255, 255, 255)) (x >= view.rect.x + width + 2 ? beyond : drawn)++;
  EXPECT_GT(drawn, 50) << "the caption is drawn";
  EXPECT_EQ(beyond, 0) << "and nothing of it beyond the panel's right edge";
}

}  // namespace
