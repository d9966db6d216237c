// Validity of the polygon gs-sweep is given: weakly simple, i.e. its edges meet only where they
// share a vertex or lie on each other as the two sides of a bridge, and where the polygon visits
// a point more than once the visits touch without crossing.
#include <CGAL/intersections.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "core/error.h"
#include "sweep/sweep.h"

namespace gs::sweep {
namespace {

std::string fmt(const Point2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", p.x(), p.y());
  return buf;
}

// Edges p→q and p→r from a common end p overlap beyond p iff they are collinear and go the same way.
bool overlap_from(const Point2& p, const Point2& q, const Point2& r) {
  return CGAL::orientation(p, q, r) == CGAL::COLLINEAR && (q - p) * (r - p) > 0;
}

double angle_of(const Point2& from, const Point2& to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }

double ccw_from(double start, double a) {
  constexpr double two_pi = 2 * std::numbers::pi;
  double d = std::fmod(a - start + two_pi, two_pi);
  return d < 0 ? d + two_pi : d;
}

}  // namespace

void check_polygon(const BridgedPolygon& polygon) {
  const auto& v = polygon.vertices;
  const size_t n = v.size();
  if (n < 3) throw Error("bridged polygon: " + std::to_string(n) + " vertices (at least 3 needed)");
  if (!polygon.artificial.empty() && polygon.artificial.size() != n)
    throw Error("bridged polygon: " + std::to_string(n) + " vertices but " +
                std::to_string(polygon.artificial.size()) + " artificial flags");
  auto artificial = [&](size_t e) { return !polygon.artificial.empty() && polygon.artificial[e]; };
  double area2 = 0;
  for (size_t i = 0; i < n; ++i) {
    const Point2 &a = v[i], &b = v[(i + 1) % n];
    if (!std::isfinite(a.x()) || !std::isfinite(a.y()))
      throw Error("bridged polygon: vertex " + std::to_string(i) + " is not finite");
    if (a == b)
      throw Error("bridged polygon: vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                  " coincide (edge " + std::to_string(i) + " has zero length)");
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  if (!(area2 != 0) || !std::isfinite(area2)) throw Error("bridged polygon: zero area");
  const int orient = area2 > 0 ? 1 : -1;

  // Every pair of edges whose boxes meet.
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> box(n);
  std::vector<size_t> by_x(n);
  for (size_t i = 0; i < n; ++i) {
    const Point2 &a = v[i], &b = v[(i + 1) % n];
    box[i] = {std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()), std::max(a.y(), b.y())};
    by_x[i] = i;
  }
  std::sort(by_x.begin(), by_x.end(), [&](size_t a, size_t b) { return box[a].x0 < box[b].x0 || (box[a].x0 == box[b].x0 && a < b); });
  auto fail_pair = [&](size_t i, size_t j, const char* what) {
    if (i > j) std::swap(i, j);
    throw Error("bridged polygon: edges " + std::to_string(i) + " and " + std::to_string(j) + " " + what +
                " (the polygon must be weakly simple)");
  };
  for (size_t s = 0; s < n; ++s) {
    const size_t i = by_x[s];
    for (size_t t = s + 1; t < n && box[by_x[t]].x0 <= box[i].x1; ++t) {
      const size_t j = by_x[t];
      if (box[j].y0 > box[i].y1 || box[j].y1 < box[i].y0) continue;
      const Point2 &a = v[i], &b = v[(i + 1) % n], &c = v[j], &d = v[(j + 1) % n];
      const bool ac = a == c, ad = a == d, bc = b == c, bd = b == d;
      if ((ad && bc) || (ac && bd)) {
        // The two sides of a bridge: opposite directions, both marked artificial.
        if (ac) fail_pair(i, j, "are the same edge twice");
        if (!artificial(i) || !artificial(j)) fail_pair(i, j, "lie on each other but are not both bridge edges");
        continue;
      }
      if (ac || ad || bc || bd) {
        const Point2& p = ac || ad ? a : b;
        const Point2& q = ac || ad ? b : a;
        const Point2& r = ac || bc ? d : c;
        if (overlap_from(p, q, r)) fail_pair(i, j, "overlap");
        continue;  // meeting at a shared vertex: the visits are checked below
      }
      if (CGAL::do_intersect(Segment2(a, b), Segment2(c, d))) fail_pair(i, j, "intersect");
    }
  }

  // Visits of one point: each visit passes through along two rays (to its neighbours); two
  // visits cross there iff their rays interleave around the point (a ray shared by two visits,
  // a bridge, is no crossing). Visits that do not cross may still pinch the interior to a point
  // (two lobes meeting at a corner): at a bridge's end the visits' interior wedges split the
  // corner's angle, at a pinch they overlap, and no geodesic passes through a pinch.
  std::map<std::pair<double, double>, std::vector<size_t>> visits;
  for (size_t k = 0; k < n; ++k) visits[{v[k].x(), v[k].y()}].push_back(k);
  for (const auto& [where, ks] : visits) {
    if (ks.size() < 2) continue;
    std::vector<std::pair<double, double>> rays;  // angles to the next and the previous vertex
    for (size_t k : ks) rays.emplace_back(angle_of(v[k], v[(k + 1) % n]), angle_of(v[k], v[(k + n - 1) % n]));
    // Interior wedge: counter-clockwise from the ray out to the ray in (the reverse when the
    // polygon runs clockwise); a slit's tip (both rays equal) sees all around.
    auto wedge = [&](size_t x) {
      const double out = orient > 0 ? rays[x].first : rays[x].second;
      const double in = orient > 0 ? rays[x].second : rays[x].first;
      const double width = ccw_from(out, in);
      return std::make_pair(out, width == 0 ? 2 * std::numbers::pi : width);
    };
    for (size_t x = 0; x < ks.size(); ++x)
      for (size_t y = x + 1; y < ks.size(); ++y) {
        const auto [a1, a2] = rays[x];
        const auto [b1, b2] = rays[y];
        if (a1 == b1 || a1 == b2 || a2 == b1 || a2 == b2) continue;
        const double arc = ccw_from(a1, a2);
        const bool b1_in = ccw_from(a1, b1) < arc, b2_in = ccw_from(a1, b2) < arc;
        if (b1_in != b2_in)
          throw Error("bridged polygon: it crosses itself at " + fmt(v[ks[x]]) + ", vertices " +
                      std::to_string(ks[x]) + " and " + std::to_string(ks[y]) +
                      " (the polygon must be weakly simple)");
        const auto [sa, wa] = wedge(x);
        const auto [sb, wb] = wedge(y);
        if (ccw_from(sa, sb) < wa || ccw_from(sb, sa) < wb)
          throw Error("bridged polygon: its interior is pinched to a point at " + fmt(v[ks[x]]) + ", vertices " +
                      std::to_string(ks[x]) + " and " + std::to_string(ks[y]) +
                      " (lobes meeting at a corner cannot be swept; only bridges may join there)");
      }
  }
}

}  // namespace gs::sweep
