// The cleared region only grows and ends as the whole polygon (DESIGN §4, Motion), checked on a
// raster, independently of the sweep's geometry code. Definition (docs/sweep.md):
//  * cells: square grid of side `res`; a cell is free if its centre is inside P and no edge of P
//    (bridges included: they are walls) passes through it; only the largest 4-connected
//    component of free cells is used (slivers cut off by the boundary's cells are ignored);
//  * the lines of L(t) block the cells they pass through (sampled every res/3, so the blocked
//    cells of one line form an 8-connected chain that a 4-connected flood cannot cross);
//  * contamination enters from the edges not reached yet (DESIGN §4: the contaminated areas are
//    the gaps between reached edges): at step t the contaminated cells are the 4-connected
//    components of free, unblocked cells that touch an edge strictly inside a gap (during a
//    split's steps its edge o counts as reached; cells within one cell of a line are no seeds, as
//    a line may run along an unreached edge);
//  * cleared = free minus contaminated. Monotone: a cell contaminated at t was contaminated at
//    t−1 or lies within one cell of a line of L(t−1) (raster rounding of a moving line). A line
//    that leaves a hole to the boundary, or moves back into cleared ground, contaminates cells
//    far from the old lines. At the last step nothing may be contaminated. Weakness: a gap with a
//    single inner edge o has no seed during its own split (o counts as reached).
#include <gtest/gtest.h>

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "sweep/sweep.h"
#include "sweep_test_util.h"
#include "testing/sweep_polygons.h"

namespace gs::sweep {
namespace {

class Raster {
 public:
  Raster(const BridgedPolygon& p, double res) : res_(res) {
    double x1 = -1e300, y1 = -1e300;
    x0_ = y0_ = 1e300;
    for (const auto& v : p.vertices) {
      x0_ = std::min(x0_, v.x()); y0_ = std::min(y0_, v.y());
      x1 = std::max(x1, v.x()); y1 = std::max(y1, v.y());
    }
    // An origin off the polygons' round coordinates: a line along y = 1 that ends at a vertex
    // would otherwise lie on a cell boundary, and rounding may put it and the wall beside it in
    // different rows, opening a gap the flood passes through (comb seed 4, step 39).
    x0_ -= (2 + 0.3183) * res; y0_ -= (2 + 0.2718) * res;
    cols_ = static_cast<int>((x1 - x0_) / res) + 3;
    rows_ = static_cast<int>((y1 - y0_) / res) + 3;
    std::vector<char> free(size(), 0), wall(size(), 0);
    const auto& v = p.vertices;
    for (size_t i = 0; i < v.size(); ++i) mark(Polyline{v[i], v[(i + 1) % v.size()]}, wall);
    for (int r = 0; r < rows_; ++r)
      for (int c = 0; c < cols_; ++c) {
        Point2 centre(x0_ + (c + 0.5) * res, y0_ + (r + 0.5) * res);
        free[r * cols_ + c] = !wall[r * cols_ + c] &&
                              CGAL::bounded_side_2(v.begin(), v.end(), centre, Kernel()) == CGAL::ON_BOUNDED_SIDE;
      }
    // Keep the largest component.
    std::vector<int> label(size(), -1);
    int best = -1;
    size_t best_size = 0;
    for (size_t i = 0; i < size(); ++i) {
      if (!free[i] || label[i] >= 0) continue;
      std::vector<size_t> comp = flood(free, {i}, label, static_cast<int>(i));
      if (comp.size() > best_size) { best_size = comp.size(); best = static_cast<int>(i); }
    }
    inside_.assign(size(), 0);
    for (size_t i = 0; i < size(); ++i) inside_[i] = label[i] == best;
  }

  size_t size() const { return static_cast<size_t>(cols_) * rows_; }
  Point2 centre(size_t i) const {
    return Point2(x0_ + (static_cast<double>(i % cols_) + 0.5) * res_, y0_ + (static_cast<double>(i / cols_) + 0.5) * res_);
  }
  const std::vector<char>& inside() const { return inside_; }

  // Cells the lines pass through.
  void mark(const Polyline& l, std::vector<char>& cells) const {
    auto put = [&](const Point2& q) {
      int c = static_cast<int>(std::floor((q.x() - x0_) / res_)), r = static_cast<int>(std::floor((q.y() - y0_) / res_));
      if (c >= 0 && r >= 0 && c < cols_ && r < rows_) cells[r * cols_ + c] = 1;
    };
    put(l.front());
    for (size_t i = 0; i + 1 < l.size(); ++i) {
      const Point2 &a = l[i], &b = l[i + 1];
      int m = std::max(1, static_cast<int>(std::ceil(3 * std::hypot(b.x() - a.x(), b.y() - a.y()) / res_)));
      for (int k = 1; k <= m; ++k) put(Point2(a.x() + (b.x() - a.x()) * k / m, a.y() + (b.y() - a.y()) * k / m));
    }
  }
  // Cells within one cell of a marked one.
  std::vector<char> grow(const std::vector<char>& cells) const {
    std::vector<char> out(size(), 0);
    for (int r = 0; r < rows_; ++r)
      for (int c = 0; c < cols_; ++c)
        if (cells[r * cols_ + c])
          for (int dr = -1; dr <= 1; ++dr)
            for (int dc = -1; dc <= 1; ++dc)
              if (r + dr >= 0 && r + dr < rows_ && c + dc >= 0 && c + dc < cols_) out[(r + dr) * cols_ + c + dc] = 1;
    return out;
  }
  // 4-connected flood over `open` cells from the seeds, labelling with `id`.
  std::vector<size_t> flood(const std::vector<char>& open, const std::vector<size_t>& seeds, std::vector<int>& label,
                            int id) const {
    std::vector<size_t> out;
    std::deque<size_t> queue;
    for (size_t s : seeds)
      if (open[s] && label[s] != id) { label[s] = id; queue.push_back(s); }
    while (!queue.empty()) {
      size_t i = queue.front();
      queue.pop_front();
      out.push_back(i);
      const int r = static_cast<int>(i / cols_), c = static_cast<int>(i % cols_);
      const int nr[4] = {r - 1, r + 1, r, r}, nc[4] = {c, c, c - 1, c + 1};
      for (int k = 0; k < 4; ++k) {
        if (nr[k] < 0 || nr[k] >= rows_ || nc[k] < 0 || nc[k] >= cols_) continue;
        size_t j = static_cast<size_t>(nr[k]) * cols_ + nc[k];
        if (open[j] && label[j] != id) { label[j] = id; queue.push_back(j); }
      }
    }
    return out;
  }

 private:
  double res_, x0_, y0_;
  int cols_ = 0, rows_ = 0;
  std::vector<char> inside_;
};

// Returns the cleared fraction per step; fails the test on any recontamination.
std::vector<double> check_cleared(const BridgedPolygon& p, const SweepPlan& plan, double res, const std::string& what) {
  Raster raster(p, res);
  const auto& inside = raster.inside();
  const size_t n = raster.size(), edges = p.size();
  const size_t total = std::count(inside.begin(), inside.end(), 1);
  // Free cells next to each edge, on its inner side (so a thin spike of the outside does not
  // put cells of one side of it next to the other): where contamination enters from an
  // unreached edge.
  double area2 = 0;
  for (size_t e = 0; e < edges; ++e) {
    const Point2 &a = p.vertices[e], &b = p.vertices[(e + 1) % edges];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  std::vector<std::vector<size_t>> along(edges);
  for (size_t e = 0; e < edges; ++e) {
    const Point2 &a = p.vertices[e], &b = p.vertices[(e + 1) % edges];
    std::vector<char> cells(n, 0);
    raster.mark(Polyline{a, b}, cells);
    cells = raster.grow(cells);
    for (size_t i = 0; i < n; ++i) {
      if (!cells[i] || !inside[i]) continue;
      const Point2 c = raster.centre(i);
      const double cross = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      if (cross * area2 > 0) along[e].push_back(i);
    }
  }
  // The step from which each split's edge counts as reached: its first step. A split that moves
  // nothing has no step; it happens as soon as the split that made its gap has ended (in a
  // sequential schedule possibly later: counting it early only seeds less, a lenient bound).
  const size_t k_events = plan.events.size();
  std::vector<size_t> first(k_events, plan.steps.size()), last(k_events, 0), reached_from(k_events, 0);
  for (size_t t = 0; t < plan.steps.size(); ++t) {
    std::vector<int> here = plan.steps[t].concurrent;
    if (plan.steps[t].event >= 0) here.push_back(plan.steps[t].event);
    for (int e : here) {
      first[e] = std::min(first[e], t);
      last[e] = std::max(last[e], t);
    }
  }
  std::vector<int> event_of_edge(edges, -1);
  for (size_t k = 0; k < k_events; ++k) {
    event_of_edge[plan.events[k].edge] = static_cast<int>(k);
    const int parent = std::max(event_of_edge[plan.events[k].left], event_of_edge[plan.events[k].right]);
    if (first[k] < plan.steps.size())
      reached_from[k] = first[k];
    else if (parent < 0)
      reached_from[k] = 1;
    else
      reached_from[k] = first[parent] < plan.steps.size() ? last[parent] + 1 : reached_from[parent];
  }
  std::vector<char> contaminated(n, 0), near_prev(n, 0);
  std::vector<double> cleared;
  for (size_t t = 0; t < plan.steps.size(); ++t) {
    const SweepStep& step = plan.steps[t];
    // Reached edges: the root and every split from its first step on.
    std::vector<char> reached(edges, 0);
    reached[plan.root] = 1;
    for (size_t k = 0; k < k_events; ++k)
      if (t >= reached_from[k]) reached[plan.events[k].edge] = 1;
    std::vector<char> blocked(n, 0);
    for (const auto& l : step.lines) raster.mark(l.points, blocked);
    std::vector<char> near = raster.grow(blocked), open(n, 0);
    for (size_t i = 0; i < n; ++i) open[i] = inside[i] && !blocked[i];
    // Seeds: cells along edges strictly inside a gap (an edge not reached yet), unless a line
    // runs there (a line may lie along an unreached edge; the cells on its far side are cleared).
    std::vector<size_t> seeds;
    for (size_t e = 0; e < edges; ++e)
      if (!reached[e])
        for (size_t i : along[e])
          if (!near[i]) seeds.push_back(i);
    std::vector<int> label(n, -1);
    std::vector<char> now(n, 0);
    for (size_t i : raster.flood(open, seeds, label, 0)) now[i] = 1;
    if (t > 0) {
      size_t leaked = 0;
      for (size_t i = 0; i < n; ++i) leaked += now[i] && !contaminated[i] && !near_prev[i];
      EXPECT_EQ(leaked, 0u) << what << ": " << leaked << " cells recontaminated at step " << t << " (event "
                            << step.event << ")";
      if (leaked) return cleared;
    }
    contaminated = std::move(now);
    near_prev = std::move(near);
    size_t dirty = std::count(contaminated.begin(), contaminated.end(), 1);
    cleared.push_back(1.0 - static_cast<double>(dirty) / total);
  }
  EXPECT_EQ(cleared.back(), 1.0) << what << ": contaminated cells remain at the end";
  return cleared;
}

// The seeded family plans (five families, seeds 1..4) and the bridged square, planned with
// `base`'s schedule and budget; returns the number of family plans checked.
int check_families_cleared(const SweepOptions& base, const std::string& label) {
  int plans = 0;
  SweepOptions o = base;
  o.sensor_range = 1.0;
  o.delta = 0.5;
  for (const char* f : {"random", "orthogonal", "comb", "spiral", "star"}) {
    for (int seed = 1; seed <= 4; ++seed) {
      BridgedPolygon p = testing::polygon_family(f, 6 + 2 * seed, 4242 + seed);
      check_cleared(p, plan_sweep(p, o), 0.05, std::string(f) + " seed " + std::to_string(seed) + label);
      ++plans;
    }
  }
  BridgedPolygon square = testing::square_with_bridged_hole(10, 4);
  check_cleared(square, plan_sweep(square, o), 0.05, "bridged square" + label);
  return plans;
}

TEST(Cleared, FamiliesOnlyGrowAndEndComplete) {
  const int plans = check_families_cleared(SweepOptions{}, "");
  std::printf("cleared region: %d plans + bridged square monotone\n", plans);
}

// Splits run side by side (gs-sweep --schedule parallel): the lines still only ever grow the
// cleared region, with the default budget and with none.
TEST(Cleared, ParallelSchedulesOnlyGrowAndEndComplete) {
  int plans = 0;
  for (double budget : {0.0, 1e9}) {
    SweepOptions o;
    o.schedule = "parallel";
    o.parallel_budget = budget;
    plans += check_families_cleared(o, ", parallel, budget " + std::to_string(budget));
  }
  std::printf("cleared region, parallel: %d plans + bridged square (twice) monotone\n", plans);
}

class MapCleared : public ::testing::TestWithParam<const char*> {};

TEST_P(MapCleared, OnlyGrowsAndEndsComplete) {
  const test::MapPlan* m = test::map_plan(GetParam());
  if (!m) GTEST_SKIP() << "no Freiburg data beside the checkout";
  auto cleared = check_cleared(m->map.polygon, m->plan, m->map.delta / 8, GetParam());
  if (cleared.size() > 2)
    std::printf("%s: cleared %.3f after 1/4 of the steps, %.3f after 3/4\n", GetParam(), cleared[cleared.size() / 4],
                cleared[3 * cleared.size() / 4]);
}

INSTANTIATE_TEST_SUITE_P(Maps, MapCleared, ::testing::Values("corridor", "corridor-grooves", "town", "freiburg"));

// With the default budget and with none.
TEST(MapClearedParallel, TownOnlyGrowsAndEndsComplete) {
  const test::MapPlan* m = test::map_plan("town");
  ASSERT_TRUE(m);
  for (double budget : {0.0, 1e9}) {
    SweepOptions o;
    o.sensor_range = m->map.sensor_range;
    o.delta = m->map.delta;
    o.schedule = "parallel";
    o.parallel_budget = budget;
    const SweepPlan plan = plan_sweep(m->map.polygon, o);
    check_cleared(m->map.polygon, plan, m->map.delta / 8, "town, parallel, budget " + std::to_string(budget));
    EXPECT_LT(plan.steps.size(), m->plan.steps.size());
  }
}

}  // namespace
}  // namespace gs::sweep
