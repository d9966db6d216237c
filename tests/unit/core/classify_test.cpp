// Classification (DESIGN §3) and the reachable free space E on hand-made rasters.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/terrain.h"

namespace gs {
namespace {

MapSpec bare_spec() {
  MapSpec s;
  s.height_classification = true;
  s.wall_height = 1.0;
  s.flat_height = 0.3;
  s.grow_obstacles = 0;
  s.border = 0;
  return s;
}

TEST(Classify, FlatGroundIsFree) {
  const Grid<float> h(12, 9, 3.5f);
  const auto t = classify(h, nullptr, bare_spec());
  for (Terrain x : t.data) EXPECT_EQ(x, Terrain::free);
}

TEST(Classify, TallStepIsWallWithinTwoCells) {
  Grid<float> h(20, 5, 0.f);
  for (int r = 0; r < 5; ++r)
    for (int c = 10; c < 20; ++c) h.at(c, r) = 2.0f;  // a 2 m step between col 9 and 10
  const auto t = classify(h, nullptr, bare_spec());
  for (int r = 0; r < 5; ++r) {
    EXPECT_EQ(t.at(7, r), Terrain::free);   // 3 cells from the step: outside the 5×5 window
    EXPECT_EQ(t.at(8, r), Terrain::wall);   // the 5×5 window reaches col 10
    EXPECT_EQ(t.at(11, r), Terrain::wall);
    EXPECT_EQ(t.at(12, r), Terrain::free);
  }
}

TEST(Classify, MaxRuleMakesObstacle) {
  // A 0.5 m bump: maxΔ = 0.5 > 1.5 · 0.3 but ≤ wall height → obstacle around it.
  Grid<float> h(11, 11, 0.f);
  h.at(5, 5) = 0.5f;
  const auto t = classify(h, nullptr, bare_spec());
  EXPECT_EQ(t.at(5, 5), Terrain::obstacle);
  EXPECT_EQ(t.at(3, 5), Terrain::obstacle);  // 5×5 window
  EXPECT_EQ(t.at(2, 5), Terrain::free);
}

TEST(Classify, AverageRuleMakesObstacle) {
  // Ridges of 0.2 m on every other column: on a ridge 6 of the 8 neighbours differ by 0.2 m,
  // so avgΔ = 0.15 while maxΔ = 0.2.
  Grid<float> h(12, 12, 0.f);
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; c += 2) h.at(c, r) = 0.2f;
  MapSpec s = bare_spec();
  s.flat_height = 0.14;  // 1.5 · 0.14 = 0.21 > maxΔ 0.2: the max rule does not fire
  const auto t = classify(h, nullptr, s);
  // Interior cell on a ridge: neighbours differ in 6 of 8 → mean 0.15 > 0.14.
  EXPECT_EQ(t.at(6, 6), Terrain::obstacle);
  s.flat_height = 0.16;  // mean 0.15 < 0.16 and 0.2 < 0.24
  const auto t2 = classify(h, nullptr, s);
  EXPECT_EQ(t2.at(6, 6), Terrain::free);
}

TEST(Classify, MaskOverridesAndFindsVegetation) {
  const Grid<float> h(6, 4, 0.f);
  cv::Mat mask(4, 6, CV_8UC3, cv::Scalar(255, 255, 255));
  mask.at<cv::Vec3b>(1, 2) = {200, 50, 50};  // red: wall
  mask.at<cv::Vec3b>(2, 3) = {50, 230, 60};  // green: vegetation
  mask.at<cv::Vec3b>(3, 0) = {101, 101, 100};  // B not > 100: wall
  mask.at<cv::Vec3b>(0, 5) = {101, 101, 101};  // all > 100: free
  const MapSpec s = bare_spec();
  const auto t = classify(h, &mask, s);
  EXPECT_EQ(t.at(2, 1), Terrain::wall);
  EXPECT_EQ(t.at(3, 2), Terrain::vegetation);
  EXPECT_EQ(t.at(0, 3), Terrain::wall);
  EXPECT_EQ(t.at(5, 0), Terrain::free);
  EXPECT_EQ(t.at(0, 0), Terrain::free);
  MapSpec no_veg = s;
  no_veg.mask_vegetation = false;
  EXPECT_EQ(classify(h, &mask, no_veg).at(3, 2), Terrain::wall);  // R = 50 ≤ 100
  cv::Mat rgba(4, 6, CV_8UC4, cv::Scalar(255, 255, 255, 255));
  rgba.at<cv::Vec4b>(1, 1) = {0, 0, 0, 255};
  EXPECT_EQ(classify(h, &rgba, s).at(1, 1), Terrain::wall);
  cv::Mat small(3, 6, CV_8UC3, cv::Scalar(255, 255, 255));
  EXPECT_THROW(classify(h, &small, s), Error);
}

TEST(Classify, MaskKeepsHeightClassOfWhiteCells) {
  Grid<float> h(20, 5, 0.f);
  for (int r = 0; r < 5; ++r)
    for (int c = 10; c < 20; ++c) h.at(c, r) = 2.0f;
  cv::Mat mask(5, 20, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto t = classify(h, &mask, bare_spec());
  EXPECT_EQ(t.at(9, 2), Terrain::wall);
  MapSpec mask_only = bare_spec();
  mask_only.height_classification = false;
  EXPECT_EQ(classify(h, &mask, mask_only).at(9, 2), Terrain::free);
}

TEST(Classify, GrowthAndBorder) {
  const Grid<float> h(15, 15, 0.f);
  cv::Mat mask(15, 15, CV_8UC3, cv::Scalar(255, 255, 255));
  mask.at<cv::Vec3b>(7, 7) = {0, 0, 0};
  MapSpec s = bare_spec();
  s.height_classification = false;
  s.grow_obstacles = 2;
  s.border = 1;
  const auto t = classify(h, &mask, s);
  for (int r = 0; r < 15; ++r)
    for (int c = 0; c < 15; ++c) {
      const bool border = r < 1 || c < 1 || r >= 14 || c >= 14;
      const bool grown = std::abs(r - 7) <= 2 && std::abs(c - 7) <= 2;
      EXPECT_EQ(t.at(c, r), border || grown ? Terrain::wall : Terrain::free) << c << "," << r;
    }
}

TEST(Classify, GrowthKeepsTheStrongerClass) {
  Grid<float> h(20, 20, 0.f);
  h.at(5, 5) = 0.5f;  // obstacle patch 5×5 around (5, 5)
  MapSpec s = bare_spec();
  s.grow_obstacles = 1;
  const auto t = classify(h, nullptr, s);
  EXPECT_EQ(t.at(8, 5), Terrain::obstacle);  // 3 = 2 (window) + 1 (growth)
  EXPECT_EQ(t.at(9, 5), Terrain::free);
  EXPECT_EQ(t.at(5, 8), Terrain::obstacle);
}

TEST(Reachable, FollowsEightConnectivityFromStart) {
  Grid<Terrain> t(6, 6, Terrain::wall);
  t.at(1, 1) = t.at(2, 2) = t.at(3, 3) = Terrain::free;  // diagonal chain
  t.at(3, 4) = Terrain::vegetation;
  t.at(5, 0) = Terrain::free;  // separate
  const auto e = reachable_free_space(t, Cell{1, 1});
  EXPECT_EQ(e.at(1, 1), 1);
  EXPECT_EQ(e.at(3, 3), 1);
  EXPECT_EQ(e.at(3, 4), 1);
  EXPECT_EQ(e.at(5, 0), 0);
  EXPECT_EQ(e.at(0, 0), 0);
}

TEST(Reachable, LargestComponentWithoutStart) {
  Grid<Terrain> t(10, 3, Terrain::wall);
  t.at(0, 0) = Terrain::free;
  for (int c = 4; c < 9; ++c) t.at(c, 1) = Terrain::free;
  const auto e = reachable_free_space(t, std::nullopt);
  EXPECT_EQ(e.at(0, 0), 0);
  for (int c = 4; c < 9; ++c) EXPECT_EQ(e.at(c, 1), 1);
}

TEST(Reachable, Errors) {
  Grid<Terrain> t(610, 1031, Terrain::wall);
  t.at(100, 100) = Terrain::obstacle;
  try {
    reachable_free_space(t, Cell{10, 10});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "start cell (10, 10) is in a wall");
  }
  try {
    reachable_free_space(t, Cell{610, 3});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "start cell (610, 3) is off the map (610 x 1031)");
  }
  EXPECT_THROW(reachable_free_space(t, Cell{100, 100}), Error);
  try {
    reachable_free_space(t, std::nullopt);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "no free space: every cell is a wall or an obstacle");
  }
}

}  // namespace
}  // namespace gs
