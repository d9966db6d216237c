#pragma once
// Seeded polygon families for the sweep stage's tests and benchmark (and anyone else's).
// Every generator returns a simple, counter-clockwise polygon with no artificial edges unless
// it says otherwise; the same seed always gives the same polygon.
#include <cstdint>
#include <string>
#include <vector>

#include "core/formats.h"

namespace gs::testing {

BridgedPolygon from_points(const std::vector<Point2>& ring);
// CGAL's random_polygon_2 over n random points in a square of side `size`.
BridgedPolygon random_polygon(int n, std::uint32_t seed, double size = 20);
// Rectilinear "skyline": columns of random height on a flat base; n even, n ≥ 4.
BridgedPolygon orthogonal_polygon(int n, std::uint32_t seed);
// A comb with n/4 teeth of random heights; n multiple of 4.
BridgedPolygon comb_polygon(int n, std::uint32_t seed);
// A spiral corridor with n/2 points on each wall; n even, n ≥ 4.
BridgedPolygon spiral_polygon(int n, std::uint32_t seed);
// Star-shaped about the origin: random radii at sorted random angles.
BridgedPolygon star_polygon(int n, std::uint32_t seed);
BridgedPolygon regular_polygon(int n, double radius);
// An axis-aligned square of side `outer` with a centred square hole of side `hole`, bridged.
BridgedPolygon square_with_bridged_hole(double outer, double hole);

// Family by name ("random", "orthogonal", "comb", "spiral", "star"); rounds n to what the
// family can make and returns it in `made`.
BridgedPolygon polygon_family(const std::string& family, int n, std::uint32_t seed, int* made = nullptr);

// Transformations for property tests.
BridgedPolygon relabel(const BridgedPolygon& p, int shift);  // vertex i → i + shift
BridgedPolygon mirror(const BridgedPolygon& p);               // x → −x
BridgedPolygon jitter(const BridgedPolygon& p, double amount, std::uint32_t seed);
BridgedPolygon translate(const BridgedPolygon& p, double dx, double dy);

}  // namespace gs::testing
