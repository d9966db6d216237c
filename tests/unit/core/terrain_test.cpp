#include <gtest/gtest.h>

#include "core/error.h"
#include "core/terrain.h"
#include "testing/paths.h"

namespace gs {
namespace {

MapSpec height_rule_spec() {
  MapSpec s;
  s.height_classification = true;
  s.wall_height = 1.0;
  s.flat_height = 0.3;
  s.grow_obstacles = 0;
  s.border = 0;
  return s;
}

TEST(Classify, HeightRuleSeparatesWallsObstaclesAndFreeCells) {
  Grid<float> h(20, 20, 0.0f);
  h.at(5, 5) = 2.0f;    // a post higher than wall_height: wall, and walls within 2 cells of it
  h.at(15, 15) = 0.5f;  // a step above 1.5 flat_height but below wall_height: obstacle
  auto t = classify(h, nullptr, height_rule_spec());
  EXPECT_EQ(t.at(5, 5), Terrain::wall);
  EXPECT_EQ(t.at(7, 7), Terrain::wall);   // 5x5 window reaches the post
  EXPECT_EQ(t.at(8, 5), Terrain::free);   // three cells away: outside the window
  EXPECT_EQ(t.at(15, 15), Terrain::obstacle);
  EXPECT_EQ(t.at(13, 15), Terrain::obstacle);
  EXPECT_EQ(t.at(0, 0), Terrain::free);
}

TEST(Classify, GentleSlopeIsFreeAndRoughGroundIsObstacle) {
  Grid<float> slope(10, 10), rough(10, 10);
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 10; ++c) {
      slope.at(c, r) = 0.1f * c;                       // 0.1 m per cell: max 0.2 in 5x5 < 0.45
      rough.at(c, r) = ((c + r) % 2) ? 0.7f : 0.0f;  // 3x3 mean difference 0.35 > flat_height
    }
  auto a = classify(slope, nullptr, height_rule_spec());
  auto b = classify(rough, nullptr, height_rule_spec());
  EXPECT_EQ(a.at(5, 5), Terrain::free);
  EXPECT_EQ(b.at(5, 5), Terrain::obstacle);
}

TEST(Classify, MaskOverridesGrowthAndBorder) {
  Grid<float> h(12, 12, 0.0f);
  cv::Mat mask(12, 12, CV_8UC3, cv::Scalar(255, 255, 255));
  mask.at<cv::Vec3b>(6, 6) = cv::Vec3b(255, 0, 0);  // red: wall
  mask.at<cv::Vec3b>(2, 9) = cv::Vec3b(0, 255, 0);  // green: vegetation
  MapSpec spec = height_rule_spec();
  spec.height_classification = false;
  spec.grow_obstacles = 1;
  spec.border = 1;
  auto t = classify(h, &mask, spec);
  EXPECT_EQ(t.at(6, 6), Terrain::wall);
  EXPECT_EQ(t.at(7, 7), Terrain::obstacle);  // grown by one cell
  EXPECT_EQ(t.at(8, 8), Terrain::free);
  EXPECT_EQ(t.at(9, 2), Terrain::vegetation);
  EXPECT_TRUE(traversable(t.at(9, 2)));
  EXPECT_EQ(t.at(0, 5), Terrain::wall);  // border
  EXPECT_EQ(t.at(11, 5), Terrain::wall);
}

TEST(Reachable, StartsFromTheStartCellAndRefusesBadStarts) {
  Grid<Terrain> t(10, 10, Terrain::free);
  for (int r = 0; r < 10; ++r) t.at(5, r) = Terrain::wall;  // splits the map into two halves
  auto left = reachable_free_space(t, Cell{1, 1});
  EXPECT_EQ(left.at(4, 9), 1);
  EXPECT_EQ(left.at(6, 0), 0);
  auto largest = reachable_free_space(t, std::nullopt);  // left has 5 columns, right 4
  EXPECT_EQ(largest.at(0, 0), 1);
  EXPECT_THROW(reachable_free_space(t, Cell{5, 3}), Error);
  try {
    reachable_free_space(t, Cell{10, 3});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "start cell (10, 3) is off the map (10 x 10 cells)");
  }
  Grid<Terrain> walls(4, 4, Terrain::wall);
  EXPECT_THROW(reachable_free_space(walls, std::nullopt), Error);
}

TEST(LoadMap, BundledMapsHaveReachableFreeSpace) {
  for (const char* name : {"corridor", "corridor-grooves", "town"}) {
    LoadedMap m = load_map(testing::source_dir() / "maps" / name / "map.json");
    size_t reachable = 0;
    for (auto v : m.terrain.reachable.data) reachable += v;
    EXPECT_GT(reachable, m.terrain.reachable.size() / 5) << name;
    EXPECT_EQ(m.inputs.size(), std::string(name) == "town" ? 2u : 3u) << name;
  }
}

TEST(LoadMap, FreiburgReadsAsOneHeightBandWithItsGeoreferencing) {
  if (testing::freiburg_dir().empty()) GTEST_SKIP() << "../shared/maps/freiburg not present";
  LoadedMap m = load_map(testing::source_dir() / "maps" / "freiburg" / "map.json");
  EXPECT_EQ(m.terrain.height.cols, 610);
  EXPECT_EQ(m.terrain.height.rows, 1031);
  EXPECT_DOUBLE_EQ(m.terrain.geo.resolution, 0.15);
  EXPECT_NEAR(m.terrain.geo.origin_x, 602099.7, 1e-6);
  EXPECT_NEAR(m.terrain.geo.origin_y, 4480100.7, 1e-6);
  float top = 0;
  for (float h : m.terrain.height.data) top = std::max(top, h);
  EXPECT_LE(top, 12.75f + 1e-4f);
  EXPECT_GT(top, 1.0f);
  EXPECT_EQ(m.terrain.reachable.at(10, 10), 1);
}

}  // namespace
}  // namespace gs
