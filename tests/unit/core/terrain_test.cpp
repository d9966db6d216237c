#include <gtest/gtest.h>

#include "core/error.h"
#include "core/terrain.h"
#include "testing/paths.h"

namespace gs {
namespace {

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
