// validate(): every kind of bad polygon gets a one-line gs::Error.
#include <gtest/gtest.h>

#include <string>

#include "simplify/simplify.h"

namespace gs::simplify {
namespace {

Ring square(double x0, double y0, double s, bool ccw = true) {
  Ring r{{x0, y0}, {x0 + s, y0}, {x0 + s, y0 + s}, {x0, y0 + s}};
  if (!ccw) std::reverse(r.begin(), r.end());
  return r;
}

std::string error_of(const PolygonWithHoles& p) {
  try {
    validate(p);
  } catch (const Error& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.find('\n'), std::string::npos);
    return w;
  }
  return "";
}

TEST(Validate, AcceptsSquareWithHoles) {
  PolygonWithHoles p{square(0, 0, 10), {square(2, 2, 2, false), square(6, 6, 2, false)}};
  EXPECT_EQ(error_of(p), "");
}

TEST(Validate, Rejects) {
  const Ring outer = square(0, 0, 10);
  EXPECT_EQ(error_of({Ring{{0, 0}, {1, 0}}, {}}), "outer ring has 2 vertices (at least 3 needed)");
  EXPECT_EQ(error_of({Ring{{0, 0}, {1, 0}, {1, 0}, {0, 1}}, {}}), "outer ring: vertices 1 and 2 coincide");
  EXPECT_EQ(error_of({Ring{{0, 0}, {1, 0}, {1, 1}, {0, 0}}, {}}), "outer ring: vertices 3 and 0 coincide");
  // Bow tie.
  EXPECT_NE(error_of({Ring{{0, 0}, {3, 3}, {3, 0}, {0, 2}}, {}}).find("intersects itself"), std::string::npos);
  // A spike folding back on itself.
  EXPECT_NE(error_of({Ring{{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 6}, {2, 4}, {0, 4}}, {}}), "");
  EXPECT_EQ(error_of({square(0, 0, 10, false), {}}), "outer ring is clockwise (must be counter-clockwise)");
  EXPECT_EQ(error_of({outer, {square(2, 2, 2, true)}}), "hole 0 is counter-clockwise (must be clockwise)");
  EXPECT_EQ(error_of({outer, {square(20, 20, 2, false)}}), "hole 0 is outside the outer ring");
  EXPECT_EQ(error_of({outer, {Ring{{2, 2}, {3, 3}, {4, 4}}}}), "hole 0 has zero area");
  // A symmetric bow tie's two lobes cancel to zero area: what is wrong with it is the crossing.
  EXPECT_EQ(error_of({outer, {Ring{{2, 2}, {6, 6}, {6, 2}, {2, 6}}}}), "hole 0 intersects itself (edges 0 and 2)");
  EXPECT_EQ(error_of({Ring{{0, 0}, {4, 4}, {4, 0}, {0, 4}}, {}}), "outer ring intersects itself (edges 0 and 2)");
  EXPECT_NE(error_of({outer, {square(8, 8, 4, false)}}).find("outer ring and hole 0 intersect"), std::string::npos);
  EXPECT_EQ(error_of({outer, {square(1, 1, 6, false), square(2, 2, 2, false)}}), "hole 1 lies inside hole 0");
  EXPECT_NE(error_of({outer, {square(1, 1, 3, false), square(4, 1, 3, false)}}).find("intersect"), std::string::npos);
  // A hole touching the outer ring at one vertex is a contact, not allowed.
  EXPECT_NE(error_of({outer, {Ring{{0, 5}, {3, 4}, {3, 6}}}}).find("intersect"), std::string::npos);
  EXPECT_NE(error_of({Ring{{0, 0}, {1, 0}, {std::nan(""), 1}}, {}}).find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace gs::simplify
