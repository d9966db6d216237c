#pragma once
// Brute-force geometric checks used by the gs-polygonize and gs-simplify tests (independent of
// the library's own validation code).
#include <string>

#include "core/formats.h"

namespace gs::testing {

double ring_area(const Ring& r);  // signed, positive when counter-clockwise
double point_segment_distance(const Point2& p, const Point2& a, const Point2& b);
double point_ring_distance(const Point2& p, const Ring& r);
// Empty when fine, else what is wrong. O(n²) over all edges.
std::string ring_problem(const Ring& r);                    // < 3 vertices, duplicates, crossings
std::string rings_problem(const Ring& a, const Ring& b);    // any contact between two rings
// Every pair of edges meets only at shared end points, or is a bridge: two artificial edges
// that are each other's reverse.
std::string weakly_simple_problem(const BridgedPolygon& p);
double bridged_area(const BridgedPolygon& p);

}  // namespace gs::testing
