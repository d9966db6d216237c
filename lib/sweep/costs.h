#pragma once
// Costs of DESIGN §4 in UAVs (line length / (2 s_range)), kept real; nothing is rounded here.
//
// The split oracle c(o | i,j) = min over p on e_o of g_i(p) + g_j(p), g = geodesic distance from
// an edge. On e_o each g_i is a lower envelope of "sources" (the start of the last straight leg:
// a corner with its geodesic weight, or the perpendicular to e_i), each valid on one interval of
// e_o (what a point sees of a segment is connected in a simply connected polygon). The envelope
// is continuous and a switch between sources is a concave kink, so the minimum of the sum is at
// an end of e_o or at the stationary point of one pair of sources — a convex 1-D problem with a
// closed form. The sources of each (i, o) are found as the minimisers at samples of e_o, their
// intervals by bisection; sampled values are kept as a floor so the result is never worse than
// sampling. Every value returned is the length of an actual path, so it is an upper bound of the
// true minimum and exact when the sampling found the right sources (tests measure this).
#include <memory>
#include <mutex>
#include <vector>

#include "sweep/geodesic.h"

namespace gs::sweep {

class CostModel {
 public:
  CostModel(const Geodesic& geodesic, double sensor_range, int samples_per_edge = 16);

  int size() const { return geo_.size(); }
  const Geodesic& geodesic() const { return geo_; }
  double sensor_range() const { return range_; }
  double cost_of_length(double metres) const { return metres / (2 * range_); }

  // b(i,j): blocking cost of the gap from edge i forward to edge j. 0 when the gap is empty.
  double block(int i, int j) const;
  // c(o | i,j) and, optionally, the split point (local frame) and its parameter on e_o.
  double split(int o, int i, int j, Point2* where = nullptr, double* t = nullptr) const;
  // Geodesic distance from edge i to the point of e_o at parameter t (metres); for testing.
  double distance_to_edge_point(int i, int o, double t) const;

 private:
  struct Interval { double lo = 1, hi = 0; };
  struct SourceOnEdge { Source source; Interval valid; };
  struct EdgeSamples {
    std::vector<double> t;                 // sample parameters on e_o
    std::vector<double> dist;              // [k * n + i] = g_i(p_k) in metres
    std::vector<std::vector<SourceOnEdge>> sources;  // per edge i
  };
  const EdgeSamples& samples(int o) const;
  Interval interval(int o, int i, const Source& s, const EdgeSamples& es,
                    const std::vector<char>& seen) const;
  double split_metres(int o, int i, int j, double* t) const;

  const Geodesic& geo_;
  double range_;
  int samples_per_edge_;
  mutable std::vector<std::unique_ptr<EdgeSamples>> cache_;
};

}  // namespace gs::sweep
