// Motion invariants (DESIGN §4): lines inside P, consecutive configurations within δ, steps of
// reasonable length, the sweep ends with nothing left to guard. On the seeded families and on
// the bundled maps' simplified polygons (the cleared-region test is in test_cleared.cpp).
#include <gtest/gtest.h>

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"
#include "core/formats_io.h"
#include "core/json_io.h"
#include "sweep/hausdorff.h"
#include "sweep/motion.h"
#include "sweep/sweep.h"
#include "sweep_test_util.h"
#include "testing/sweep_polygons.h"

namespace gs::sweep {
namespace {

double point_segment(const Point2& p, const Point2& a, const Point2& b) {
  double dx = b.x() - a.x(), dy = b.y() - a.y(), l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? std::clamp(((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x() - a.x() - t * dx, p.y() - a.y() - t * dy);
}

// Inside or within rounding of the boundary.
bool inside(const BridgedPolygon& poly, const Point2& p) {
  const auto& v = poly.vertices;
  if (CGAL::bounded_side_2(v.begin(), v.end(), p, Kernel()) != CGAL::ON_UNBOUNDED_SIDE) return true;
  for (size_t i = 0; i < v.size(); ++i)
    if (point_segment(p, v[i], v[(i + 1) % v.size()]) < 1e-7) return true;
  return false;
}

std::vector<Point2> samples(const Polyline& l, double spacing) {
  std::vector<Point2> out{l.front()};
  for (size_t i = 0; i + 1 < l.size(); ++i) {
    const Point2 &a = l[i], &b = l[i + 1];
    int m = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x() - a.x(), b.y() - a.y()) / spacing)));
    for (int k = 1; k <= m; ++k) out.emplace_back(a.x() + (b.x() - a.x()) * k / m, a.y() + (b.y() - a.y()) * k / m);
  }
  return out;
}

// Guard lines (bridges watched while open) stand still and appear where a bridge opens: the δ
// bound is about the moving lines.
double to_lines(const Point2& p, const SweepStep& s) {
  double best = 1e300;
  for (const auto& l : s.lines) {
    if (l.guard) continue;
    if (l.points.size() == 1) best = std::min(best, std::hypot(p.x() - l.points[0].x(), p.y() - l.points[0].y()));
    for (size_t i = 0; i + 1 < l.points.size(); ++i) best = std::min(best, point_segment(p, l.points[i], l.points[i + 1]));
  }
  return best;
}

bool zero_length(const Polyline& l) { return polyline_length(l) == 0; }

// The test's own measure, independent of sweep/hausdorff: sampled points of every
// positive-length line of one configuration to the nearest line of the other, both ways. A lower
// bound of the true distance, so it must not exceed δ.
double sampled_distance(const SweepStep& a, const SweepStep& b, double spacing) {
  double h = 0;
  for (const auto& [from, to] : {std::make_pair(&a, &b), std::make_pair(&b, &a)})
    for (const auto& l : from->lines)
      if (!zero_length(l.points) && !l.guard)
        for (const auto& q : samples(l.points, spacing)) h = std::max(h, to_lines(q, *to));
  return h;
}

std::vector<Polyline> lines_of(const SweepStep& s) {
  std::vector<Polyline> out;
  for (const auto& l : s.lines)
    if (!l.guard) out.push_back(l.points);
  return out;
}

struct Checked {
  int steps = 0, short_steps = 0;
  double worst = 0;  // largest certified step distance / δ
};

// Every invariant for one plan. `inside_spacing` 0 skips the inside test; it then runs only on
// lines that changed from the previous step when `changed_only`.
Checked check_plan(const BridgedPolygon& p, const SweepPlan& plan, double delta, const std::string& what,
                   double inside_spacing, bool changed_only) {
  Checked c;
  EXPECT_FALSE(plan.steps.empty()) << what;
  if (plan.steps.empty()) return c;
  // L(1) is the root's zero-length line, L(T) holds nothing.
  EXPECT_EQ(plan.steps.front().lines.size(), 1u) << what;
  if (!plan.steps.front().lines.empty()) {
    EXPECT_TRUE(zero_length(plan.steps.front().lines[0].points)) << what;
  }
  EXPECT_TRUE(plan.steps.back().lines.empty()) << what;
  for (size_t t = 0; t < plan.steps.size(); ++t) {
    const auto& s = plan.steps[t];
    for (const auto& l : s.lines) {
      EXPECT_GE(l.cost, 0);
      if (l.guard) {
        EXPECT_EQ(l.points.size(), 2u) << what << " step " << t << ": a guard is one bridge segment";
        EXPECT_GE(s.event, 0) << what << " step " << t << ": guards belong to split events";
      }
      if (inside_spacing <= 0) continue;
      if (changed_only && t > 0) {
        bool old = false;
        for (const auto& m : plan.steps[t - 1].lines) old = old || m.points == l.points;
        if (old) continue;
      }
      for (const auto& q : samples(l.points, inside_spacing)) {
        EXPECT_TRUE(inside(p, q)) << what << " step " << t << " (" << q.x() << ", " << q.y() << ")";
        if (!inside(p, q)) return c;
      }
    }
    if (t == 0) continue;
    const auto& prev = plan.steps[t - 1];
    DistanceBound d = configuration_distance(lines_of(prev), lines_of(s), 1e-3 * delta);
    EXPECT_LE(d.upper, delta * (1 + 1e-9)) << what << " step " << t << " event " << s.event;
    double sampled = sampled_distance(prev, s, delta / 64);
    EXPECT_LE(sampled, delta * (1 + 1e-9)) << what << " step " << t << " event " << s.event;
    c.worst = std::max(c.worst, d.upper / delta);
    if (d.upper < 0.1 * delta) ++c.short_steps;
    ++c.steps;
  }
  // Adaptive steps: only the last, truncated step of a phase (two phases per split), a phase that
  // hardly moves, and the final vanishing may be short; uniform tiny steps would be many more.
  EXPECT_LE(c.short_steps, 3 * static_cast<int>(plan.events.size()) + 2) << what;
  return c;
}

TEST(Hausdorff, BoundsContainDenseSampling) {
  std::mt19937 gen(77);
  std::uniform_real_distribution<double> u(0, 10);
  double worst_gap = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Polyline a, b;
    for (int k = 0; k < 2 + trial % 5; ++k) a.emplace_back(u(gen), u(gen));
    for (int k = 0; k < 1 + trial % 4; ++k) b.emplace_back(u(gen), u(gen));
    const double tol = 1e-3;
    DistanceBound d = hausdorff_bound(a, b, tol);
    // Dense sampling at spacing s: sampled ≤ exact ≤ sampled + s/2 (the distance is 1-Lipschitz).
    const double s = 1e-3;
    double sampled = 0;
    for (const auto& [x, y] : {std::make_pair(&a, &b), std::make_pair(&b, &a)})
      for (const auto& q : samples(*x, s)) sampled = std::max(sampled, point_to_lines(q, {y}));
    EXPECT_GE(d.upper + 1e-12, sampled) << trial;
    EXPECT_LE(d.lower, sampled + s / 2 + 1e-12) << trial;
    EXPECT_LE(d.upper - d.lower, tol + 1e-12) << trial;
    worst_gap = std::max(worst_gap, d.upper - sampled);
  }
  // Symmetric and zero on itself.
  Polyline l{{0, 0}, {3, 0}, {3, 4}};
  EXPECT_EQ(hausdorff_bound(l, l, 1e-6).upper, 0);
  EXPECT_NEAR(hausdorff_bound(l, {{0, 1}, {3, 1}}, 1e-9).upper, 3, 1e-6);
  std::printf("hausdorff: upper − dense sample ≤ %.2g m\n", worst_gap);
}

TEST(Hausdorff, ZeroLengthLinesMayAppearAndVanish) {
  std::vector<Polyline> before{{{0, 0}, {1, 0}}, {{5, 5}}}, after{{{0, 0.2}, {1, 0.2}}};
  EXPECT_NEAR(configuration_distance(before, after, 1e-9).upper, 0.2, 1e-6);
  // ... but a line of positive length may not.
  before.push_back({{5, 5}, {5, 6}});
  EXPECT_GT(configuration_distance(before, after, 1e-9).lower, 5);
}

// The seeded family polygons (five families, n = 8..18) with the options their plans use.
template <typename Check>
void for_each_family(Check&& check) {
  for (const char* f : {"random", "orthogonal", "comb", "spiral", "star"}) {
    for (int seed = 1; seed <= 6; ++seed) {
      SweepOptions o;
      o.sensor_range = 1.0;
      o.delta = 0.5;
      check(testing::polygon_family(f, 6 + 2 * seed, 4242 + seed), o, std::string(f) + " seed " + std::to_string(seed));
    }
  }
}

TEST(Motion, FamiliesWithinDeltaInsideAndEnding) {
  int plans = 0, steps = 0, short_steps = 0;
  double worst = 0;
  for_each_family([&](const BridgedPolygon& p, const SweepOptions& o, const std::string& what) {
    Checked c = check_plan(p, plan_sweep(p, o), o.delta, what, 0.05, false);
    ++plans;
    steps += c.steps;
    short_steps += c.short_steps;
    worst = std::max(worst, c.worst);
  });
  std::printf("motion: %d plans, %d steps (%d shorter than δ/10), largest step %.3f δ\n", plans, steps,
              short_steps, worst);
}

TEST(Motion, BridgedSquareWithinDelta) {
  BridgedPolygon p = testing::square_with_bridged_hole(10, 4);
  SweepOptions o;
  o.sensor_range = 1.0;
  o.delta = 0.5;
  check_plan(p, plan_sweep(p, o), o.delta, "bridged square", 0.05, false);
}

// The events each step of a plan runs.
std::vector<int> running(const SweepStep& s) {
  std::vector<int> out;
  if (s.event >= 0) out.push_back(s.event);
  out.insert(out.end(), s.concurrent.begin(), s.concurrent.end());
  return out;
}

// A parallel schedule against the sequential one of the same order: every split takes as many
// steps as it did alone, starts only once the split that made its gap has ended (the later of
// the splits that reached its two neighbours), runs beside others only within the budget, and
// the whole takes no more steps. Returns the parallel plan's steps.
size_t check_parallel(const BridgedPolygon& p, const SweepPlan& sequential, const SweepOptions& sequential_options,
                      double budget, const std::string& what, double inside_spacing = 0.05, bool changed_only = false) {
  SweepOptions o = sequential_options;
  o.schedule = "parallel";
  o.parallel_budget = budget;
  SweepPlan parallel = plan_sweep(p, o);
  check_plan(p, parallel, o.delta, what + ", parallel", inside_spacing, changed_only);
  // Same input, same schedule: the list scheduler has no hidden state.
  EXPECT_EQ(dump_json(sweep_body(plan_sweep(p, o))), dump_json(sweep_body(parallel))) << what;
  EXPECT_EQ(parallel.order, sequential.order) << what;
  EXPECT_EQ(parallel.schedule, "parallel");
  EXPECT_DOUBLE_EQ(parallel.schedule_budget, budget > 0 ? budget : sequential.cost_adapted) << what;
  const size_t k = sequential.events.size();
  std::vector<int> alone(k, 0), beside(k, 0), first(k, -1), last(k, -1);
  for (const auto& s : sequential.steps) {
    EXPECT_TRUE(s.concurrent.empty()) << what;
    if (s.event >= 0) ++alone[s.event];
  }
  for (size_t t = 0; t < parallel.steps.size(); ++t) {
    const auto& s = parallel.steps[t];
    const auto here = running(s);
    EXPECT_TRUE(std::is_sorted(here.begin(), here.end())) << what << " step " << t;
    for (int e : here) {
      ++beside[e];
      if (first[e] < 0) first[e] = static_cast<int>(t);
      last[e] = static_cast<int>(t);
    }
    if (here.size() > 1) {
      double c = 0;
      for (const auto& l : s.lines) c += l.cost;
      // Each running event was counted at its peak when it started; a door that another
      // event's end opens later may add its guard on top.
      double guards = 0;
      for (const auto& l : s.lines) guards += l.guard ? l.cost : 0;
      EXPECT_LE(c, parallel.schedule_budget + guards + 1e-9) << what << " step " << t;
    }
  }
  EXPECT_EQ(beside, alone) << what;
  std::vector<int> event_of_edge(p.size(), -1);
  for (size_t e = 0; e < k; ++e) {
    event_of_edge[sequential.events[e].edge] = static_cast<int>(e);
    const int parent = std::max(event_of_edge[sequential.events[e].left], event_of_edge[sequential.events[e].right]);
    if (parent >= 0 && first[e] >= 0 && last[parent] >= 0) {
      EXPECT_GT(first[e], last[parent]) << what << ": split " << e << " starts before split " << parent
                                        << " made its gap";
    }
  }
  EXPECT_LE(parallel.steps.size(), sequential.steps.size()) << what;
  return parallel.steps.size();
}

TEST(Motion, ParallelSplitsRunAsAloneOnceTheirGapIsMade) {
  size_t sequential_steps = 0, default_steps = 0, unbounded_steps = 0;
  for_each_family([&](const BridgedPolygon& p, const SweepOptions& o, const std::string& what) {
    const SweepPlan sequential = plan_sweep(p, o);
    sequential_steps += sequential.steps.size();
    default_steps += check_parallel(p, sequential, o, 0, what);
    unbounded_steps += check_parallel(p, sequential, o, 1e9, what + " unbounded");
  });
  BridgedPolygon square = testing::square_with_bridged_hole(10, 4);
  SweepOptions o;
  o.sensor_range = 1.0;
  o.delta = 0.5;
  check_parallel(square, plan_sweep(square, o), o, 1e9, "bridged square");
  // Independent splits exist in these families: running them side by side must shorten the sweep.
  EXPECT_LT(unbounded_steps, sequential_steps);
  EXPECT_LE(unbounded_steps, default_steps);
  std::printf("parallel motion: %zu steps sequential, %zu within the sequential cost, %zu unbounded\n",
              sequential_steps, default_steps, unbounded_steps);
}

TEST(Motion, ParallelScheduleIsRefusedWhenUnknown) {
  BridgedPolygon p = testing::polygon_family("random", 8, 1);
  SweepOptions o;
  o.schedule = "sideways";
  EXPECT_THROW(plan_sweep(p, o), Error);
  o.schedule = "parallel";
  o.parallel_budget = -1;
  EXPECT_THROW(plan_sweep(p, o), Error);
}

class MapMotion : public ::testing::TestWithParam<const char*> {};

TEST_P(MapMotion, WithinDeltaInsideAndEnding) {
  const test::MapPlan* m = test::map_plan(GetParam());
  if (!m) GTEST_SKIP() << "no Freiburg data beside the checkout";
  Checked c = check_plan(m->map.polygon, m->plan, m->map.delta, GetParam(), 0.25, true);
  std::printf("%s: %zu edges, T = %zu steps, %zu splits, largest step %.3f δ, plan_sweep %.2f s\n", GetParam(),
              m->map.polygon.size(), m->plan.steps.size(), m->plan.events.size(), c.worst, m->seconds);
}

TEST_P(MapMotion, ParallelWithinDeltaInsideAndEnding) {
  const test::MapPlan* m = test::map_plan(GetParam());
  if (!m) GTEST_SKIP() << "no Freiburg data beside the checkout";
  SweepOptions o;
  o.sensor_range = m->map.sensor_range;
  o.delta = m->map.delta;
  const size_t steps = check_parallel(m->map.polygon, m->plan, o, 0, GetParam(), 0.25, true);
  std::printf("%s parallel: T = %zu steps (sequential %zu)\n", GetParam(), steps, m->plan.steps.size());
}

INSTANTIATE_TEST_SUITE_P(Maps, MapMotion, ::testing::Values("corridor", "corridor-grooves", "town", "freiburg"),
                         [](const auto& info) {
                           std::string s = info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

}  // namespace
}  // namespace gs::sweep
