#pragma once
// Shortest paths inside a weakly simple (bridged) polygon, in a local frame.
//
// Paths bend only at reflex corners, so every geodesic is: a straight leg from a point of the
// first edge to the first reflex corner (or straight to the target), legs between mutually visible
// reflex corners, and a last straight leg. The leg that leaves an edge always ends at the clamped
// perpendicular foot of the next corner on that edge: once the path is pinned at a corner, the
// two halves are independent and each is a point-to-segment distance. That turns all n² edge
// distances into n Dijkstra runs over the reflex-corner visibility graph.
#include <limits>
#include <map>
#include <vector>

#include "core/geometry.h"

namespace gs::sweep {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A point of the boundary together with its owner. In a weakly simple polygon the same
// coordinates can lie on both sides of a bridge, and only the owner says which side is meant.
struct Site {
  Point2 p;
  int corner = -1;  // vertex index when the point is a vertex
  int edge = -1;    // edge index when the point is strictly inside an edge
};

// Where the last straight leg of a geodesic from an edge starts.
struct Source {
  enum Kind { point, line } kind = point;
  int id = -1;        // point: vertex index; line: edge index (perpendicular distance)
  double weight = 0;  // geodesic length from the edge to the vertex (0 for a line source)
  friend bool operator==(const Source& a, const Source& b) { return a.kind == b.kind && a.id == b.id; }
};

class Geodesic {
 public:
  // `vertices` in the local frame; edge i runs from vertices[i] to vertices[i+1].
  explicit Geodesic(std::vector<Point2> vertices);

  int size() const { return static_cast<int>(v_.size()); }
  const Point2& vertex(int k) const { return v_[wrap(k)]; }
  int wrap(int k) const { int n = size(); return ((k % n) + n) % n; }
  double edge_length(int e) const;
  Point2 edge_point(int e, double t) const;
  Site corner_site(int k) const { return Site{vertex(k), wrap(k), -1}; }
  Site edge_site(int e, double t) const;  // t = 0 / 1 give the end corners
  // Parameter of the point of edge e closest to p, clamped to [0, 1].
  double foot(int e, const Point2& p) const;

  // True when the closed segment a–b lies in the polygon (touching the boundary is allowed,
  // crossing it or a bridge is not).
  bool visible(const Site& a, const Site& b) const;

  const std::vector<int>& reflex() const { return reflex_; }
  // The other side of a bridge edge e (same segment, opposite direction), or −1.
  int bridge_twin(int e) const { return twin_edge_[wrap(e)]; }
  // Geodesic distance (metres) between edges a and b.
  double edge_distance(int a, int b) const { return edge_dist_[a * size() + b]; }
  // Geodesic distance from edge a to reflex corner number r (index into reflex()).
  double edge_to_reflex(int a, int r) const { return g_[a * reflex_.size() + r]; }
  // The reflex corner (index into reflex()) before r on that geodesic, −1 if it leaves e_a there.
  int reflex_before(int a, int r) const { return pred_[a * reflex_.size() + r]; }
  // Distances from every edge to a boundary site, with the source of each last leg.
  void distances_to(const Site& s, std::vector<double>& dist, std::vector<Source>& source,
                    std::vector<char>* reflex_visible = nullptr) const;
  // Length of the leg from `source` (seen from edge a) to the point p, infinite if invalid.
  double source_value(int a, const Source& source, const Point2& p) const;
  Site source_site(int a, const Source& source, const Point2& p) const;

  // The geodesics themselves, as polylines in the local frame.
  // From e_a to s (starts on e_a); empty if no path exists (s outside P).
  Polyline path_to(int a, const Site& s) const;
  // A point of P as a site: owned by the edge it lies on (within 1e-9 of its coordinates'
  // magnitude, then projected onto it) when there is exactly one, else free.
  Site locate(const Point2& p) const;
  // Between two sites, from s to t (one point if they coincide); empty if none exists.
  Polyline path_between_points(const Site& s, const Site& t) const;
  Polyline path_between(int a, int b) const;

 private:
  bool in_wedge(int k, const Point2& t) const;
  bool side_ok(const Site& s, const Site& other) const;
  bool passes_through_ok(int k, const Point2& a, const Point2& b) const;
  int edge_along(int corner, const Point2& t) const;
  void build_reflex_graph();
  void build_edge_fields();
  Polyline chain_from(int a, int r) const;  // edge a ... reflex corner r, starting at the foot

  std::vector<Point2> v_;
  int orient_ = 1;                     // +1 counter-clockwise, −1 clockwise
  std::vector<double> box_;            // per edge: xmin, ymin, xmax, ymax
  std::vector<std::vector<int>> twins_;  // vertices at the same coordinates
  std::map<std::pair<double, double>, int> corner_at_;  // a vertex at each corner position
  std::vector<int> twin_edge_;         // the coincident opposite edge of a bridge side, or −1
  std::vector<int> reflex_;
  std::vector<double> rr_;             // reflex–reflex straight distance, ∞ if not visible
  std::vector<double> init_;           // edge a → reflex r direct leg, ∞ if not visible
  std::vector<double> g_;              // edge a → reflex r geodesic
  std::vector<int> pred_;              // previous reflex on that geodesic, −1: leaves the edge
  std::vector<double> edge_dist_;
};

}  // namespace gs::sweep
