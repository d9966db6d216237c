#pragma once
// Costs of DESIGN §4 in UAVs (line length / (2 s_range)), kept real; nothing is rounded here.
//
// The split oracle c(o | i,j) = min over p on e_o of g_i(p) + g_j(p), g = geodesic distance from
// an edge. A geodesic from e_i to p ends with a straight leg from a "source": a reflex corner
// with its geodesic weight, an end corner of e_i, or the perpendicular foot on e_i. So on e_o,
// g_i = min over the sources of (source's value), each source counted only where its last leg is
// visible and the path through it is taut (turns round its corner). Each source's value is convex
// along e_o, so min of g_i + g_j = min over pairs of sources of a convex 1-D minimum over the
// parameters where both are valid: at an end of such a range or at the pair's stationary point,
// in closed form. The ranges are exact up to rounding: visibility of a moving segment changes only
// where it passes a vertex (a root of a quadratic in the parameter), so one visibility test per
// piece between those roots decides it. Every value returned is the length of an actual path.
#include <memory>
#include <vector>

#include "sweep/geodesic.h"

namespace gs::sweep {

class CostModel {
 public:
  CostModel(const Geodesic& geodesic, double sensor_range);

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
  struct Span { double lo, hi; };  // closed parameter range on e_o
  struct Candidate {
    Source source;
    std::vector<Span> spans;  // where its last leg is visible and the path taut
  };
  // The far end of a last leg while its near end runs along e_o: a fixed corner, or the foot
  // on e_i at parameter s0 + s1·t.
  struct LegEnd {
    int corner = -1, edge = -1;
    double s0 = 0, s1 = 0;
  };
  struct EdgeCache {
    std::vector<std::unique_ptr<std::vector<Span>>> corner;     // per corner: parts of e_o it sees
    std::vector<std::unique_ptr<std::vector<Candidate>>> from;  // per edge i: sources on e_o
    std::vector<double> at_start, at_end;                       // g_i at the end corners of e_o
  };
  EdgeCache& cache(int o) const;
  const std::vector<Span>& corner_spans(int o, int c) const;
  const std::vector<Candidate>& candidates(int o, int i) const;
  std::vector<Span> visible_spans(int o, const LegEnd& end, double lo, double hi) const;
  double split_metres(int o, int i, int j, double* t) const;

  const Geodesic& geo_;
  double range_;
  int orient_ = 1;  // +1 counter-clockwise: the inside is left of each edge
  std::vector<char> reflex_;  // per corner
  // Unit vectors (x, y) per reflex corner: into its exterior wedge; per (edge i, reflex corner):
  // the direction of the geodesic from e_i as it arrives at the corner.
  std::vector<double> exterior_, arrival_;
  mutable std::vector<std::unique_ptr<EdgeCache>> cache_;
};

}  // namespace gs::sweep
