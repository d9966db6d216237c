// Numbers in messages: the shortest text that reads back, never std::to_string's six decimals.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/number.h"

namespace gs {
namespace {

TEST(Shortest, PlainDecimalsWithoutTrailingZeros) {
  EXPECT_EQ(shortest(5000), "5000");
  EXPECT_EQ(shortest(305.29), "305.29");
  EXPECT_EQ(shortest(0), "0");
  EXPECT_EQ(shortest(-44), "-44");
  EXPECT_EQ(shortest(100000), "100000");
  EXPECT_EQ(shortest(1e9), "1000000000");
  EXPECT_EQ(shortest(0.1), "0.1");
}

TEST(Shortest, ExponentsOnlyForTheVeryLargeAndSmall) {
  EXPECT_EQ(shortest(1e300), "1e+300");
  EXPECT_EQ(shortest(1e-7), "1e-07");
  EXPECT_EQ(shortest(-3.4028234663852886e38), "-3.4028234663852886e+38");
}

TEST(Shortest, ReadsBackToTheSameDouble) {
  for (double v : {1.0 / 3, 2.0 / 3 * 1e-3, 123456.789, 6.000000000000001, 1e15 - 1, 4.2e14 + 0.5})
    EXPECT_EQ(std::strtod(shortest(v).c_str(), nullptr), v) << shortest(v);
}

TEST(Metres, ACellCentreReadsWithoutTheNoiseOfItsSum) {
  // -23.3 + (256 + 0.5) * 0.1 as the raster computes a centre: 2.3500000000000014 in doubles.
  const double centre = -23.3 + (256 + 0.5) * 0.1;
  ASSERT_NE(shortest(centre), "2.35");
  EXPECT_EQ(metres(centre), "2.35");
  EXPECT_EQ(metres(0.1 + 0.2), "0.3");
  EXPECT_EQ(metres(-2.3000000000000003), "-2.3");
  EXPECT_EQ(metres(-1e-9), "0");
  EXPECT_EQ(metres(512.000001), "512.000001");
}

}  // namespace
}  // namespace gs
