// The alpha-shape polygon of the reachable free space (DESIGN §3).
#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "core/number.h"
#include "polygonize/polygonize.h"

namespace gs::polygonize {
namespace {

using K = Kernel;
using Vb = CGAL::Alpha_shape_vertex_base_2<K>;
struct FaceInfo {
  int comp = -2;       // component id; -1 candidate not yet labelled, -2 not a candidate
  unsigned done = 0;   // bit k: boundary edge opposite vertex k already traced
};
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Alpha_shape_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
using AlphaShape = CGAL::Alpha_shape_2<Dt>;
using Face = AlphaShape::Face_handle;

// Points are in "cell space": x = col, y = −row, so orientation is that of the world frame.
Point2 to_world(const GeoTransform& geo, double x, double y) {
  const Point2 c0 = geo.cell_centre(0, 0);
  return {c0.x() + x * geo.resolution, c0.y() + y * geo.resolution};
}

// Chebyshev distance (capped at `cap`) from each cell to the nearest cell with e != inside,
// cells off the raster counting as such (two-pass chamfer).
Grid<uint8_t> distance_to_other(const Grid<uint8_t>& e, bool inside, int cap) {
  Grid<uint8_t> d(e.cols, e.rows, static_cast<uint8_t>(cap));
  for (int r = 0; r < e.rows; ++r)
    for (int c = 0; c < e.cols; ++c) {
      if ((e.at(c, r) != 0) != inside) d.at(c, r) = 0;
      else if (c == 0 || r == 0 || c == e.cols - 1 || r == e.rows - 1) d.at(c, r) = 1;
    }
  auto relax = [&](int c, int r, int dc, int dr) {
    if (!d.inside(c + dc, r + dr)) return;
    d.at(c, r) = std::min<int>(d.at(c, r), d.at(c + dc, r + dr) + 1);
  };
  for (int r = 0; r < e.rows; ++r)
    for (int c = 0; c < e.cols; ++c) relax(c, r, -1, 0), relax(c, r, -1, -1), relax(c, r, 0, -1), relax(c, r, 1, -1);
  for (int r = e.rows - 1; r >= 0; --r)
    for (int c = e.cols - 1; c >= 0; --c) relax(c, r, 1, 0), relax(c, r, 1, 1), relax(c, r, 0, 1), relax(c, r, -1, 1);
  return d;
}

// The cell centres of E (free_cells) or of the cells outside E (non_free_cells). With `thin`,
// cells farther than `band` from the other kind are kept only on a lattice of spacing `stride`:
// its triangles have circumradius stride/√2 < √α, so the alpha shape still covers those areas,
// and the dense band (wider than an alpha disk) leaves the triangles near the boundary as they
// were. For non_free_cells a two-cell frame around the raster seals E off the raster edge.
std::vector<Point2> collect_points(const Grid<uint8_t>& e, double alpha, PointSet set, bool thin) {
  const bool want_e = set == PointSet::free_cells;
  const int band = std::max(4, static_cast<int>(std::ceil(2 * std::sqrt(alpha))) + 2);
  const int stride = thin ? std::max(1, static_cast<int>(std::floor(std::sqrt(2.0 * alpha) * 0.9))) : 1;
  const int cap = std::min(band + 1, 255);
  const Grid<uint8_t> dist = distance_to_other(e, want_e, cap);
  std::vector<Point2> pts;
  const int frame = want_e ? 0 : 2;
  for (int r = -frame; r < e.rows + frame; ++r)
    for (int c = -frame; c < e.cols + frame; ++c) {
      if (!e.inside(c, r)) {
        pts.emplace_back(c, -r);
        continue;
      }
      const int d = dist.at(c, r);
      if (d == 0) continue;  // the other kind
      if (d <= band || (c % stride == 0 && r % stride == 0)) pts.emplace_back(c, -r);
    }
  return pts;
}

double face_area(const Face& f) {
  return std::abs(CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
}

struct Traced {
  std::vector<std::vector<Point2>> rings;  // cell space, region on the left
};

// Walks the boundary of the faces with info() == comp; at a vertex the walk turns into the
// next boundary edge around the region, so rings touch at pinches but never cross.
Traced trace(AlphaShape& as, int comp) {
  auto in = [&](Face f) { return !as.is_infinite(f) && f->info().comp == comp; };
  Traced out;
  for (auto f = as.finite_faces_begin(); f != as.finite_faces_end(); ++f) {
    if (f->info().comp != comp) continue;
    for (int j = 0; j < 3; ++j) {
      if (in(f->neighbor(j)) || (f->info().done >> j & 1u)) continue;
      std::vector<Point2> ring;
      Face g = f;
      int k = j;
      while (!(g->info().done >> k & 1u)) {
        g->info().done |= 1u << k;
        ring.push_back(g->vertex(AlphaShape::ccw(k))->point());
        // Rotate around b through region faces until the next boundary edge.
        Face h = g;
        int m = AlphaShape::ccw(k);
        while (in(h->neighbor(m))) {
          const Face n = h->neighbor(m);
          const int kk = n->index(h);
          h = n;
          m = AlphaShape::ccw(kk);
        }
        g = h;
        k = m;
      }
      out.rings.push_back(std::move(ring));
    }
  }
  return out;
}

double signed_area(const std::vector<Point2>& r) {
  double a = 0;
  for (size_t i = 0, n = r.size(); i < n; ++i) {
    const Point2& p = r[i];
    const Point2& q = r[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}

// Gives each occurrence of a vertex shared by several ring passages its own copy, moved by `d`
// along the bisector of its own (left-hand) wedge.
size_t split_pinches(std::vector<std::vector<Point2>>& rings, double d) {
  std::unordered_map<long long, int> count;
  auto key = [](const Point2& p) {
    return (static_cast<long long>(std::llround(p.x())) << 32) ^
           static_cast<long long>(static_cast<uint32_t>(std::llround(p.y())));
  };
  for (auto& r : rings)
    for (auto& p : r) ++count[key(p)];
  size_t pinches = 0;
  for (auto& r : rings) {
    const std::vector<Point2> orig = r;
    const size_t n = orig.size();
    for (size_t i = 0; i < n; ++i) {
      if (count[key(orig[i])] < 2) continue;
      ++pinches;
      const Point2& v = orig[i];
      const Point2& prev = orig[(i + n - 1) % n];
      const Point2& next = orig[(i + 1) % n];
      const double a_prev = std::atan2(prev.y() - v.y(), prev.x() - v.x());
      const double a_next = std::atan2(next.y() - v.y(), next.x() - v.x());
      double delta = a_prev - a_next;  // the wedge runs counter-clockwise from next to prev
      while (delta <= 0) delta += 2 * M_PI;
      while (delta > 2 * M_PI) delta -= 2 * M_PI;
      const double a = a_next + delta / 2;
      r[i] = Point2(v.x() + d * std::cos(a), v.y() + d * std::sin(a));
    }
  }
  return pinches;
}

}  // namespace

PolygonWithHoles polygonize(const Grid<uint8_t>& free_space, const GeoTransform& geo,
                            double alpha_cells2, PolygonizeStats* stats) {
  return polygonize(free_space, geo, alpha_cells2, PolygonizeOptions{}, stats);
}

PolygonWithHoles polygonize(const Grid<uint8_t>& free_space, const GeoTransform& geo,
                            double alpha_cells2, const PolygonizeOptions& options,
                            PolygonizeStats* stats) {
  if (!(alpha_cells2 > 0.5))
    throw Error("alpha must be > 0.5 cells² (the squared circumradius of a grid triangle)");
  if (!(geo.resolution > 0)) throw Error("resolution must be > 0");
  if (free_space.size() != static_cast<size_t>(free_space.cols) * free_space.rows)
    throw Error("free-space raster data does not match its size");
  PolygonizeStats st;
  for (uint8_t v : free_space.data) st.free_cells += v != 0;
  if (st.free_cells == 0) throw Error("no free space");

  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Point2> pts = collect_points(free_space, alpha_cells2, options.points, options.thin_interior);
  st.input_points = pts.size();
  AlphaShape as(pts.begin(), pts.end(), K::FT(alpha_cells2), AlphaShape::REGULARIZED);
  st.seconds_alpha = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Candidate faces: in the alpha shape (free cells) or left out of it (non-free cells).
  const bool want_interior = options.points == PointSet::free_cells;
  for (auto f = as.all_faces_begin(); f != as.all_faces_end(); ++f) f->info().comp = -2;
  for (auto f = as.finite_faces_begin(); f != as.finite_faces_end(); ++f) {
    const bool interior = as.classify(f) == AlphaShape::INTERIOR;
    f->info().comp = interior == want_interior ? -1 : -2;
  }
  // Components through shared edges; those reaching the convex hull are unbounded.
  int n_comp = 0, best = -1;
  double best_area = 0;
  for (auto f0 = as.finite_faces_begin(); f0 != as.finite_faces_end(); ++f0) {
    if (f0->info().comp != -1) continue;
    const int id = n_comp++;
    double area = 0;
    bool bounded = true;
    std::vector<Face> stack{f0};
    f0->info().comp = id;
    while (!stack.empty()) {
      const Face f = stack.back();
      stack.pop_back();
      area += face_area(f);
      for (int j = 0; j < 3; ++j) {
        const Face n = f->neighbor(j);
        if (as.is_infinite(n)) bounded = false;
        else if (n->info().comp == -1) n->info().comp = id, stack.push_back(n);
      }
    }
    if ((bounded || want_interior) && area > best_area) best_area = area, best = id;
  }
  st.regions = static_cast<size_t>(n_comp);
  if (best < 0)
    throw Error("the alpha shape of the free space is empty (free space too thin for alpha = " +
                shortest(alpha_cells2) + " cells^2)");

  Traced tr = trace(as, best);
  st.pinches_split = split_pinches(tr.rings, 0.2 / std::max(1.0, 2 * std::sqrt(alpha_cells2)));
  PolygonWithHoles out;
  int outer = -1;
  for (size_t i = 0; i < tr.rings.size(); ++i)
    if (signed_area(tr.rings[i]) > 0) {
      if (outer >= 0) throw Error("internal: alpha-shape region has two outer boundaries");
      outer = static_cast<int>(i);
    }
  if (outer < 0) throw Error("internal: alpha-shape region has no outer boundary");
  auto world = [&](const std::vector<Point2>& r) {
    Ring w;
    w.reserve(r.size());
    for (const Point2& p : r) w.push_back(to_world(geo, p.x(), p.y()));
    return w;
  };
  double area = signed_area(tr.rings[outer]);
  out.outer = world(tr.rings[outer]);
  for (size_t i = 0; i < tr.rings.size(); ++i)
    if (static_cast<int>(i) != outer) {
      area += signed_area(tr.rings[i]);
      out.holes.push_back(world(tr.rings[i]));
    }
  // Canonical order, independent of the triangulation's: each ring starts at its lowest-leftmost
  // vertex, holes sorted by that vertex.
  auto canon = [](Ring& r) {
    auto lowest = [](const Point2& a, const Point2& b) { return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x()); };
    std::rotate(r.begin(), std::min_element(r.begin(), r.end(), lowest), r.end());
  };
  canon(out.outer);
  for (Ring& h : out.holes) canon(h);
  std::sort(out.holes.begin(), out.holes.end(), [](const Ring& a, const Ring& b) {
    return a[0].y() < b[0].y() || (a[0].y() == b[0].y() && a[0].x() < b[0].x());
  });
  st.area_cells = area;
  st.holes = out.holes.size();
  st.vertices = out.outer.size();
  for (const Ring& h : out.holes) st.vertices += h.size();
  compare_with_free_space(out, free_space, geo, st);
  if (stats) *stats = st;
  return out;
}

void compare_with_free_space(const PolygonWithHoles& polygon, const Grid<uint8_t>& e,
                             const GeoTransform& geo, PolygonizeStats& st) {
  // Every ring in cell space (fractional col, row).
  std::vector<std::vector<std::pair<double, double>>> rings;
  std::unordered_map<long long, bool> vertex_cells;
  auto add = [&](const Ring& r) {
    std::vector<std::pair<double, double>> cr;
    for (const Point2& p : r) {
      const double c = (p.x() - geo.origin_x) / geo.resolution - 0.5;
      const double w = (geo.origin_y - p.y()) / geo.resolution - 0.5;
      cr.emplace_back(c, w);
      const long long ic = std::llround(c), iw = std::llround(w);
      if (std::abs(c - ic) < 1e-6 && std::abs(w - iw) < 1e-6) vertex_cells[ic * 1000003LL + iw] = true;
    }
    rings.push_back(std::move(cr));
  };
  add(polygon.outer);
  for (const Ring& h : polygon.holes) add(h);
  st.e_cells_outside = st.other_cells_inside = 0;
  std::vector<double> xs;
  for (int r = 0; r < e.rows; ++r) {
    xs.clear();
    for (const auto& ring : rings)
      for (size_t i = 0, n = ring.size(); i < n; ++i) {
        const auto [x0, y0] = ring[i];
        const auto [x1, y1] = ring[(i + 1) % n];
        if ((y0 <= r) != (y1 <= r)) xs.push_back(x0 + (r - y0) * (x1 - x0) / (y1 - y0));
      }
    std::sort(xs.begin(), xs.end());
    size_t k = 0;
    for (int c = 0; c < e.cols; ++c) {
      while (k < xs.size() && xs[k] < c) ++k;
      const bool on_vertex = vertex_cells.count(static_cast<long long>(c) * 1000003LL + r) > 0;
      const bool inside = (k % 2) == 1;
      if (e.at(c, r) && !inside && !on_vertex) ++st.e_cells_outside;
      if (!e.at(c, r) && inside && !on_vertex) ++st.other_cells_inside;
    }
  }
}

}  // namespace gs::polygonize
