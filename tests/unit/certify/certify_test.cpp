// The transition certificate (lib/certify/certificate.h, docs/certificate.md): the footprints it
// trusts, the soundness of one wave's bound against random timings simulated independently, its
// monotonicity, the incremental engine against the formula, and whole plans against gs-verify.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "certify/certificate.h"
#include "core/error.h"
#include "testing/terrain_synthetic.h"
#include "testing/verify_scenes.h"
#include "verify/verify.h"
#include "visibility/detection.h"

namespace gs::certify {
namespace {

using testing::LineSweep;

visibility::SensorModel sensor(double range) { return {2.0, range, 0.2}; }

// A hilly terrain with walls and vegetation, E = the largest free component.
Terrain25D rough_terrain(uint64_t seed, int cols = 48, int rows = 48) {
  testing::RandomTerrainOptions o;
  o.hills = 3;
  o.buildings = 3;
  o.building_height = 4.0;
  o.vegetation = 2;
  o.noise = 0.4;
  Terrain25D t = testing::random_terrain(seed, cols, rows, o);
  testing::verify_set_reachable(t);
  return t;
}

Point2 random_point(std::mt19937& rng, const Terrain25D& t, double margin = 0.3) {
  const double w = t.height.cols * t.geo.resolution, h = t.height.rows * t.geo.resolution;
  std::uniform_real_distribution<double> x(t.geo.origin_x + margin, t.geo.origin_x + w - margin);
  std::uniform_real_distribution<double> y(t.geo.origin_y - h + margin, t.geo.origin_y - margin);
  return {x(rng), y(rng)};
}

Point2 jitter(std::mt19937& rng, const Point2& p, double tolerance) {
  std::uniform_real_distribution<double> u(0, 1);
  const double r = tolerance * std::sqrt(u(rng)), a = 2 * M_PI * u(rng);
  return {p.x() + r * std::cos(a), p.y() + r * std::sin(a)};
}

// gs-verify's contamination model, written again here from DESIGN §7 so that the bound is checked
// against something it does not share code with: one sample with the UAVs at `positions`.
void sample(const visibility::DetectionSets& sets, Grid<uint8_t>& contaminated, const std::vector<Point2>& positions) {
  const Terrain25D& t = sets.terrain();
  Grid<uint8_t> covered(t.height.cols, t.height.rows, 0);
  for (const Point2& p : positions) {
    const Cell c = t.geo.cell_of(p);
    for (int r = 0; r < t.height.rows; ++r)
      for (int col = 0; col < t.height.cols; ++col)
        if (visibility::detects(t, sets.sensor(), c, {col, r})) covered.at(col, r) = 1;
  }
  for (size_t i = 0; i < covered.size(); ++i)
    if (covered.data[i]) contaminated.data[i] = 0;
  bool grew = true;
  while (grew) {
    grew = false;
    for (int r = 0; r < t.height.rows; ++r)
      for (int c = 0; c < t.height.cols; ++c) {
        if (!t.reachable.at(c, r) || covered.at(c, r) || contaminated.at(c, r)) continue;
        for (int dr = -1; dr <= 1 && !contaminated.at(c, r); ++dr)
          for (int dc = -1; dc <= 1; ++dc)
            if (contaminated.inside(c + dc, r + dr) && contaminated.at(c + dc, r + dr)) {
              contaminated.at(c, r) = 1;
              grew = true;
              break;
            }
      }
  }
}

bool subset(const Grid<uint8_t>& a, const Grid<uint8_t>& b) {
  for (size_t i = 0; i < a.size(); ++i)
    if (a.data[i] && !b.data[i]) return false;
  return true;
}

// Contamination in blobs: random seeds grown through E.
Grid<uint8_t> random_state(std::mt19937& rng, const Terrain25D& t, int seeds, int growth) {
  Grid<uint8_t> k(t.height.cols, t.height.rows, 0);
  std::uniform_int_distribution<int> col(0, t.height.cols - 1), row(0, t.height.rows - 1), step(-1, 1);
  for (int s = 0; s < seeds; ++s) {
    int c = col(rng), r = row(rng);
    for (int g = 0; g < growth; ++g) {
      if (t.reachable.at(c, r)) k.at(c, r) = 1;
      c = std::clamp(c + step(rng), 0, t.height.cols - 1);
      r = std::clamp(r + step(rng), 0, t.height.rows - 1);
    }
  }
  return k;
}

TEST(Certify, TubeCellsAreTheCellsWithinTheTolerance) {
  const Terrain25D t = testing::flat_terrain(10, 10, 1.0);
  auto tube = [&](Point2 a, Point2 b, double tol) { return tube_cells(t.geo, 10, 10, a, b, tol); };
  // A point inside a cell is in that cell alone; on an edge it is in both cells.
  EXPECT_EQ(tube({2.5, 2.5}, {2.5, 2.5}, 0).size(), 1u);
  EXPECT_EQ(tube({2.0, 2.5}, {2.0, 2.5}, 0).size(), 2u);
  // 0.6 from a centre reaches the four edge neighbours (0.5 away), not the diagonal ones (0.71).
  EXPECT_EQ(tube({2.5, 2.5}, {2.5, 2.5}, 0.6).size(), 5u);
  EXPECT_EQ(tube({2.5, 2.5}, {2.5, 2.5}, 0.75).size(), 9u);
  // A segment along a row, and a diagonal one through corners (both cells at a corner count).
  EXPECT_EQ(tube({0.5, 0.5}, {3.5, 0.5}, 0).size(), 4u);
  EXPECT_EQ(tube({0.5, 0.5}, {2.5, 2.5}, 0).size(), 7u);
  // Clipped to the raster.
  EXPECT_EQ(tube({0.1, 0.1}, {0.1, 0.1}, 0.5).size(), 1u);
  for (const Cell& c : tube({1.2, 7.7}, {6.3, 3.1}, 0.4)) {
    const Point2 centre = t.geo.cell_centre(c);
    EXPECT_LT(std::abs(centre.x() - 3.75) + std::abs(centre.y() - 5.4), 10.0);
  }
}

TEST(Certify, SeenFromAllIsTheIntersectionOfTheDetectionSets) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Terrain25D t = rough_terrain(seed);
    visibility::DetectionSets sets(t, sensor(1.2));
    std::mt19937 rng(static_cast<uint32_t>(seed));
    const Point2 a = random_point(rng, t), b = random_point(rng, t);
    const std::vector<Cell> cells = tube_cells(t.geo, t.height.cols, t.height.rows, a, b, 0.2);
    ASSERT_FALSE(cells.empty());
    std::vector<uint32_t> expected;
    for (int r = 0; r < t.height.rows; ++r)
      for (int c = 0; c < t.height.cols; ++c)
        if (std::all_of(cells.begin(), cells.end(), [&](const Cell& u) { return sets.at(u).contains({c, r}); }))
          expected.push_back(static_cast<uint32_t>(r * t.height.cols + c));
    EXPECT_EQ(seen_from_all(sets, cells), expected) << "seed " << seed;
  }
}

// Lemma 1 of docs/certificate.md: whatever the timing (each UAV anywhere within the tolerance of
// its reference at every sample, the flying ones anywhere along their segments, back and forth),
// the contamination after the wave is inside W(K). A bound that ignores the motion (the UAVs
// jumping to their new waypoints) is exceeded by some of these timings: the test has the power to
// catch an unsound bound.
TEST(Certify, OneWaveIsBoundedWhateverTheTiming) {
  const double tolerance = 0.05;
  int beyond_jump = 0, bounded = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const Terrain25D t = seed % 2 ? rough_terrain(seed, 36, 36) : testing::verify_open_field(40, 24, 0.15);
    visibility::DetectionSets sets(t, sensor(1.0));
    std::mt19937 rng(static_cast<uint32_t>(seed * 7919));
    std::vector<Point2> hovering;
    std::vector<Leg> flying;
    Grid<uint8_t> k0;
    std::uniform_real_distribution<double> len(0.2, 2.0), angle(0, 2 * M_PI), unit(0, 1);
    if (seed % 2) {
      // Anything anywhere: random hovering and flying UAVs, contamination in blobs.
      for (int k = 0; k < 3; ++k) hovering.push_back(random_point(rng, t));
      for (int k = 0; k < 3; ++k) {
        const Point2 a = random_point(rng, t, 2.3);
        const double l = len(rng), d = angle(rng);
        flying.push_back({a, {a.x() + l * std::cos(d), a.y() + l * std::sin(d)}});
      }
      k0 = random_state(rng, t, 4, 120);
    } else {
      // A barrier of two UAVs across an open field moving east into contamination: their
      // footprints overlap at both ends of the move, and a timing that has one arrive before the
      // other leaves opens a gap between them.
      const double w = t.height.cols * t.geo.resolution, h = t.height.rows * t.geo.resolution;
      const double x0 = w * (0.3 + 0.1 * unit(rng)), step = 0.8 + 0.4 * unit(rng);
      for (int k = 0; k < 2; ++k) {
        const double y = t.geo.origin_y - h * (k + 0.5) / 2;
        flying.push_back({{x0, y}, {x0 + step, y}});
      }
      k0 = Grid<uint8_t>(t.height.cols, t.height.rows, 0);
      for (int r = 0; r < t.height.rows; ++r)
        for (int c = 0; c < t.height.cols; ++c)
          k0.at(c, r) = t.reachable.at(c, r) && t.geo.cell_centre(c, r).x() > x0 + 1.0;
    }
    const Grid<uint8_t> bound = wave_bound(sets, k0, hovering, flying, tolerance);
    std::vector<Point2> ends = hovering;
    for (const Leg& l : flying) ends.push_back(l.to);
    const Grid<uint8_t> jump = wave_bound(sets, k0, ends, {}, tolerance);
    for (int timing = 0; timing < 4; ++timing) {
      Grid<uint8_t> c = k0;
      std::uniform_real_distribution<double> u(0, 1);
      for (int s = 0; s < 12; ++s) {
        std::vector<Point2> at;
        for (const Point2& w : hovering) at.push_back(jitter(rng, w, tolerance));
        for (const Leg& l : flying) {
          const double f = u(rng) < 0.2 ? 1.0 : u(rng);  // some arrive early, some go back
          at.push_back(jitter(rng, {l.from.x() + f * (l.to.x() - l.from.x()), l.from.y() + f * (l.to.y() - l.from.y())},
                              tolerance));
        }
        sample(sets, c, at);
      }
      std::vector<Point2> rest;
      for (const Point2& w : ends) rest.push_back(jitter(rng, w, tolerance));
      sample(sets, c, rest);
      EXPECT_TRUE(subset(c, bound)) << "seed " << seed << ", timing " << timing;
      bounded += subset(c, bound);
      beyond_jump += !subset(c, jump);
    }
  }
  EXPECT_EQ(bounded, 160);
  EXPECT_GT(beyond_jump, 0) << "no timing ever did worse than the jump: the test has no power";
}

// Lemma 2: more contamination before a wave never means less after it.
TEST(Certify, BoundIsMonotone) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const Terrain25D t = rough_terrain(seed, 40, 40);
    visibility::DetectionSets sets(t, sensor(1.0));
    std::mt19937 rng(static_cast<uint32_t>(seed));
    std::vector<Point2> hovering = {random_point(rng, t), random_point(rng, t)};
    const Point2 a = random_point(rng, t, 2.0);
    std::vector<Leg> flying = {{a, {a.x() + 1.1, a.y() - 0.4}}};
    const Grid<uint8_t> small = random_state(rng, t, 3, 80);
    Grid<uint8_t> large = small;
    const Grid<uint8_t> extra = random_state(rng, t, 3, 80);
    for (size_t i = 0; i < large.size(); ++i) large.data[i] |= extra.data[i];
    EXPECT_TRUE(subset(wave_bound(sets, small, hovering, flying, 0.15), wave_bound(sets, large, hovering, flying, 0.15)))
        << "seed " << seed;
  }
}

// A plan with random legs and departure phases on rough terrain.
Plan random_plan(std::mt19937& rng, const Terrain25D& t, int uavs, int steps) {
  Plan plan;
  plan.team_size = uavs;
  plan.uavs.resize(static_cast<size_t>(uavs));
  std::uniform_real_distribution<double> move(-0.8, 0.8), u(0, 1);
  std::uniform_int_distribution<int> phase(0, 2);
  const double w = t.height.cols * t.geo.resolution, h = t.height.rows * t.geo.resolution;
  for (auto& p : plan.uavs) {
    Point2 at = random_point(rng, t, 0.5);
    for (int s = 0; s < steps; ++s) {
      if (s > 0 && u(rng) < 0.7)
        at = {std::clamp(at.x() + move(rng), 0.3, w - 0.3), std::clamp(at.y() + move(rng), t.geo.origin_y - h + 0.3,
                                                                        t.geo.origin_y - 0.3)};
      p.waypoints.push_back({at.x(), at.y(), 2.0});
      p.planned_arrival.push_back(s);
      p.pose.push_back(0);
      p.phase.push_back(s == 0 ? 0 : phase(rng));
    }
  }
  return plan;
}

// The incremental engine of certify_plan gives what the formula gives, step by step. With
// `free_share` > 0 some UAVs are free in some steps (kFreePhase): the formula then leaves them out
// of everything while free, and has them hover at their waypoint from the start of the step in
// which they are back (the protocol: they have arrived before it starts).
void engine_matches_formula(double free_share) {
  int failures_seen = 0, certified_seen = 0, free_seen = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const Terrain25D t = rough_terrain(seed, 40, 40);
    visibility::DetectionSets sets(t, sensor(1.2));
    std::mt19937 rng(static_cast<uint32_t>(seed * 31));
    Plan plan = random_plan(rng, t, 4, 8);
    if (free_share > 0) {
      std::mt19937 pick(static_cast<uint32_t>(seed * 101));
      std::uniform_real_distribution<double> u(0, 1);
      for (auto& p : plan.uavs)
        for (size_t s = 1; s < p.phase.size(); ++s)
          if (u(pick) < free_share) {
            p.phase[s] = kFreePhase;
            ++free_seen;
          }
    }
    CertifyOptions options;
    options.tolerance = 0.15;
    options.max_failures = 1000;
    options.threads = 1 + static_cast<int>(seed % 2);
    const CertificateReport report = certify_plan(sets, plan, options);

    const size_t n = plan.uavs.size(), steps = plan.uavs[0].waypoints.size();
    auto at = [&](size_t i, size_t s) { return Point2(plan.uavs[i].waypoints[s].x, plan.uavs[i].waypoints[s].y); };
    std::vector<Point2> first;
    for (size_t i = 0; i < n; ++i) first.push_back(at(i, 0));
    Grid<uint8_t> all(t.height.cols, t.height.rows, 1);
    Grid<uint8_t> ideal = wave_bound(sets, all, first, {}, options.tolerance);
    std::vector<int> failed;
    auto is_free = [&](size_t i, size_t s) { return plan.uavs[i].phase[s] == kFreePhase; };
    for (size_t s = 1; s < steps; ++s) {
      Grid<uint8_t> bound = ideal;
      bool changed = false;
      for (size_t i = 0; i < n; ++i) changed = changed || at(i, s) != at(i, s - 1) || is_free(i, s) != is_free(i, s - 1);
      if (!changed) continue;
      {
        // As the step starts: those that become free are gone, those back hover where they are.
        std::vector<Point2> hovering;
        for (size_t i = 0; i < n; ++i)
          if (!is_free(i, s)) hovering.push_back(at(i, s - 1));
        bound = wave_bound(sets, bound, hovering, {}, options.tolerance);
      }
      for (int p = 0; p <= 2; ++p) {
        std::vector<Point2> hovering;
        std::vector<Leg> flying;
        for (size_t i = 0; i < n; ++i) {
          const int ph = plan.uavs[i].phase[s];
          if (ph == kFreePhase) continue;
          if (ph == p && at(i, s) != at(i, s - 1)) flying.push_back({at(i, s - 1), at(i, s)});
          else hovering.push_back(ph < p ? at(i, s) : (ph == p ? at(i, s) : at(i, s - 1)));
        }
        if (!flying.empty()) bound = wave_bound(sets, bound, hovering, flying, options.tolerance);
      }
      std::vector<Point2> now;
      for (size_t i = 0; i < n; ++i)
        if (!is_free(i, s)) now.push_back(at(i, s));
      ideal = wave_bound(sets, ideal, now, {}, options.tolerance);
      if (!subset(bound, ideal)) failed.push_back(static_cast<int>(s));
    }
    std::vector<int> reported;
    for (const TransitionFailure& f : report.failures) reported.push_back(f.step);
    EXPECT_EQ(reported, failed) << "seed " << seed;
    size_t left = 0;
    for (uint8_t v : ideal.data) left += v;
    EXPECT_EQ(report.ideal_final_cells, left) << "seed " << seed;
    failures_seen += static_cast<int>(failed.size());
    certified_seen += report.certified;
  }
  EXPECT_GT(failures_seen, 0);
  EXPECT_GT(certified_seen, 0);
  if (free_share > 0) {
    EXPECT_GT(free_seen, 20);
  }
}

TEST(Certify, IncrementalEngineMatchesTheFormula) { engine_matches_formula(0); }

TEST(Certify, IncrementalEngineMatchesTheFormulaWithFreeUavs) { engine_matches_formula(0.3); }

Mission corridor_mission(double range) {
  Mission m;
  m.flight_height = 2.0;
  m.sensor_range = range;
  m.target_height = 0.2;
  return m;
}

// A line of UAVs sweeping a corridor: with short steps every transition is certified and gs-verify
// agrees, at random speeds too; with steps longer than the footprints overlap, or one UAV short,
// the certificate fails, and so does gs-verify for the missing UAV.
TEST(Certify, CorridorSweep) {
  const Terrain25D t = testing::verify_corridor(120, 30, 0.15);
  const Mission mission = corridor_mission(1.5);
  visibility::DetectionSets sets(t, mission);
  LineSweep sweep;
  sweep.uavs = 2;
  sweep.y_low = 0.15;
  sweep.y_high = 0.15 + 30 * 0.15;
  sweep.x_start = 0.3;
  sweep.x_end = 120 * 0.15 - 0.3;
  sweep.step = 0.3;
  sweep.z = 2.0;
  const Plan plan = testing::line_sweep_plan(sweep);
  CertifyOptions options;
  options.tolerance = 0.15;
  const CertificateReport good = certify_plan(sets, plan, options);
  EXPECT_TRUE(good.certificate) << certificate_summary(good, t.geo);
  EXPECT_EQ(good.certified, good.transitions);
  EXPECT_EQ(good.ideal_final_cells, 0u);

  // gs-verify on random timings that keep the protocol: per step each UAV arrives at its own time.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> duration(0.1, 1.0);
  for (int run = 0; run < 3; ++run) {
    std::vector<visibility::Trajectory> tr(plan.uavs.size());
    double start = 0;
    for (size_t s = 0; s < plan.uavs[0].waypoints.size(); ++s) {
      double end = start;
      for (size_t i = 0; i < tr.size(); ++i) {
        const Point3& w = plan.uavs[i].waypoints[s];
        const double arrive = start + (s == 0 ? 0 : duration(rng));
        tr[i].push_back({arrive, w.x, w.y});
        end = std::max(end, arrive);
      }
      for (size_t i = 0; i < tr.size(); ++i)
        if (tr[i].back().t < end) tr[i].push_back({end, tr[i].back().x, tr[i].back().y});
      start = end + 0.01;
    }
    const verify::VerifyReport v = verify::verify_trajectories(t, mission, tr);
    EXPECT_TRUE(v.guarantee) << "run " << run;
  }

  // The two UAVs swap sides halfway: the discrete plan is as good as before (the same waypoints
  // at every step), but while both cross the corridor nothing guarantees its sides are watched.
  Plan swapped = plan;
  const size_t middle = swapped.uavs[0].waypoints.size() / 2;
  for (size_t s = middle; s < swapped.uavs[0].waypoints.size(); ++s)
    std::swap(swapped.uavs[0].waypoints[s], swapped.uavs[1].waypoints[s]);
  const CertificateReport swap = certify_plan(sets, swapped, options);
  EXPECT_FALSE(swap.certificate);
  EXPECT_EQ(swap.ideal_final_cells, 0u);
  ASSERT_EQ(swap.failure_count, 1) << certificate_summary(swap, t.geo);
  EXPECT_EQ(swap.failures[0].step, static_cast<int>(middle));
  EXPECT_EQ(swap.failures[0].uavs.size(), 2u);
  // Each UAV in a wave of its own does not help: whichever goes first leaves its side open.
  for (size_t s = 0; s < swapped.uavs[0].waypoints.size(); ++s) swapped.uavs[1].phase.push_back(s == middle);
  swapped.uavs[0].phase.assign(swapped.uavs[0].waypoints.size(), 0);
  EXPECT_FALSE(certify_plan(sets, swapped, options).certificate);

  // A free UAV (kFreePhase) counts for nothing, though its waypoint stays on the line: for one
  // step UAV 1 is free, its half of the corridor floods behind the line and is never cleared.
  Plan wandering = plan;
  for (auto& u : wandering.uavs) u.phase.assign(u.waypoints.size(), 0);
  wandering.uavs[1].phase[middle] = kFreePhase;
  const CertificateReport free_one = certify_plan(sets, wandering, options);
  EXPECT_FALSE(free_one.certificate);
  EXPECT_GT(free_one.ideal_final_cells, 0u);

  Plan short_one = plan;
  short_one.uavs.pop_back();
  short_one.team_size = 1;
  const CertificateReport missing = certify_plan(sets, short_one, options);
  EXPECT_FALSE(missing.certificate);
  EXPECT_FALSE(verify::verify_plan(t, mission, short_one).guarantee);
}

TEST(Certify, RefusesABadPlan) {
  const Terrain25D t = testing::verify_corridor(20, 10, 0.15);
  visibility::DetectionSets sets(t, sensor(1.0));
  Plan plan;
  plan.uavs.resize(2);
  plan.uavs[0].waypoints = {{0.5, 0.5, 2}, {0.6, 0.5, 2}};
  plan.uavs[1].waypoints = {{0.5, 0.5, 2}};
  EXPECT_THROW(certify_plan(sets, plan), Error);
  plan.uavs[1].waypoints = {{0.5, 0.5, 2}, {50, 0.5, 2}};
  EXPECT_THROW(certify_plan(sets, plan), Error);
  CertifyOptions negative;
  negative.tolerance = -1;
  plan.uavs[1].waypoints = {{0.5, 0.5, 2}, {0.6, 0.5, 2}};
  EXPECT_THROW(certify_plan(sets, plan, negative), Error);
}

}  // namespace
}  // namespace gs::certify
