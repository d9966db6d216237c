#pragma once
// Hausdorff distances between polylines and between sets of polylines (sweep configurations),
// with a proven error bound.
//
// The directed distance h(A → B) = sup over x ∈ A of d(x, B). Along one segment of A,
// f(x) = d(x, B) = min over B's segments of a convex function, and it is 1-Lipschitz. On an
// interval with end values f0, f1 and length L the supremum is therefore at most
// (f0 + f1 + L) / 2 and at most max(f_j(x0), f_j(x1)) for every segment j of B. Branch and bound
// splits every interval whose bound exceeds the best value seen by more than `tolerance`; the
// result is an interval [lower, upper] that contains the exact value, upper − lower ≤ tolerance.
// `upper` is a certificate: upper ≤ δ proves h ≤ δ.
#include <vector>

#include "core/geometry.h"

namespace gs::sweep {

struct DistanceBound {
  double lower = 0;  // attained at some evaluated point: h ≥ lower
  double upper = 0;  // proven: h ≤ upper
};

// Distance from p to the union of `lines` (a one-point polyline is that point); ∞ if empty.
double point_to_lines(const Point2& p, const std::vector<const Polyline*>& lines);

// h(A → ∪ B).
DistanceBound directed_hausdorff(const Polyline& a, const std::vector<const Polyline*>& b, double tolerance);
// max(h(A → B), h(B → A)).
DistanceBound hausdorff_bound(const Polyline& a, const Polyline& b, double tolerance);

// The distance between two consecutive configurations L(t−1), L(t) (DESIGN §4, Motion): the
// Hausdorff distance between the unions of their lines, except that a line of zero length (one
// point: where a team starts or finishes on the boundary) needs no partner — it may appear or
// vanish — though it counts as a partner for the other configuration's lines. That is,
// max(h(L⁺(t−1) → L(t)), h(L⁺(t) → L(t−1))) with L⁺ the positive-length lines; ∞ if a side with
// a positive-length line faces an empty configuration.
DistanceBound configuration_distance(const std::vector<Polyline>& before, const std::vector<Polyline>& after,
                                     double tolerance);

}  // namespace gs::sweep
