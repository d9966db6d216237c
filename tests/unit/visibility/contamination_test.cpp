// The incremental contamination replay against a slow reference that floods the whole grid at
// every sample, plus the sample schedule and hand-made scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>

#include "core/error.h"
#include "testing/terrain_synthetic.h"
#include "testing/verify_scenes.h"
#include "visibility/contamination.h"

namespace {

using gs::Cell;
using gs::Grid;
using gs::Point2;
using gs::Terrain25D;
using gs::visibility::ContaminationReplay;
using gs::visibility::DetectionSets;
using gs::visibility::SensorModel;
using gs::visibility::Trajectory;

// ---- Reference: DESIGN §7 literally, a full multi-source flood at every sample ----------------
class ReferenceReplay {
 public:
  explicit ReferenceReplay(const DetectionSets& sets) : sets_(sets), reach_(sets.terrain().reachable) {
    contaminated = reach_;
  }
  void step(const std::vector<Point2>& positions) {
    const Terrain25D& t = sets_.terrain();
    Grid<uint8_t> covered(reach_.cols, reach_.rows, 0);
    for (const Point2& p : positions)
      for (const Cell& c : sets_.compute(t.geo.cell_of(p)).cells()) covered[c] = 1;
    std::deque<Cell> queue;
    for (int r = 0; r < reach_.rows; ++r)
      for (int c = 0; c < reach_.cols; ++c) {
        if (covered.at(c, r)) contaminated.at(c, r) = 0;
        if (contaminated.at(c, r)) queue.push_back({c, r});
      }
    while (!queue.empty()) {
      const Cell a = queue.front();
      queue.pop_front();
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const Cell b{a.col + dc, a.row + dr};
          if (!reach_.inside(b) || !reach_[b] || covered[b] || contaminated[b]) continue;
          contaminated[b] = 1;
          queue.push_back(b);
        }
    }
  }
  Grid<uint8_t> contaminated;

 private:
  const DetectionSets& sets_;
  const Grid<uint8_t>& reach_;
};

size_t count(const Grid<uint8_t>& g) { return static_cast<size_t>(std::count(g.data.begin(), g.data.end(), 1)); }

Terrain25D random_case(uint64_t seed, int cols, int rows) {
  gs::testing::RandomTerrainOptions o;
  o.buildings = 5;
  o.vegetation = 3;
  o.hill_height = 1.0;
  Terrain25D t = gs::testing::random_terrain(seed, cols, rows, o);
  gs::testing::verify_set_reachable(t);
  return t;
}

Trajectory random_trajectory(std::mt19937_64& rng, const Terrain25D& t, int points, double duration) {
  const double w = t.height.cols * t.geo.resolution, h = t.height.rows * t.geo.resolution;
  std::uniform_real_distribution<double> ux(t.geo.origin_x + 1e-6, t.geo.origin_x + w - 1e-6);
  std::uniform_real_distribution<double> uy(t.geo.origin_y - h + 1e-6, t.geo.origin_y - 1e-6);
  std::uniform_real_distribution<double> ut(0.0, duration);
  std::vector<double> times(static_cast<size_t>(points));
  for (double& v : times) v = ut(rng);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  Trajectory tr;
  for (double v : times) tr.push_back({v, ux(rng), uy(rng)});
  return tr;
}

SensorModel small_sensor() { return {3.0, 1.0, 0.2}; }  // range 1 m ≈ 6.7 cells of 0.15 m

// ---- Fast vs reference ------------------------------------------------------------------------

TEST(Contamination, MatchesReferenceOnRandomTrajectories) {
  size_t recontaminating_samples = 0, total_samples = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    Terrain25D t = random_case(seed, 56 + static_cast<int>(seed % 3) * 7, 44);
    DetectionSets sets(t, small_sensor());
    std::mt19937_64 rng(seed * 977);
    const int uavs = 1 + static_cast<int>(seed % 5);
    std::vector<Trajectory> trs;
    for (int i = 0; i < uavs; ++i) trs.push_back(random_trajectory(rng, t, 1 + static_cast<int>(rng() % 6), 20.0));
    ContaminationReplay engine(sets, trs.size());
    ReferenceReplay reference(sets);
    gs::visibility::for_each_sample(trs, t.geo.resolution, [&](double time, const std::vector<Point2>& ps) {
      const Grid<uint8_t> before = reference.contaminated;
      engine.step(time, ps);
      reference.step(ps);
      ASSERT_EQ(engine.contaminated().data, reference.contaminated.data) << "seed " << seed << " t " << time;
      ASSERT_EQ(engine.contaminated_cells(), count(reference.contaminated));
      size_t fresh = 0;
      for (size_t k = 0; k < before.size(); ++k) fresh += !before.data[k] && reference.contaminated.data[k];
      ASSERT_EQ(engine.newly_contaminated().size(), fresh);
      size_t leaked = 0;
      for (const auto& l : engine.leaks()) leaked += l.cells;
      ASSERT_EQ(leaked, fresh);
      recontaminating_samples += fresh > 0;
      ++total_samples;
    });
  }
  // The scenes must exercise recontamination, not only clearing.
  EXPECT_GT(recontaminating_samples, 20u);
  EXPECT_GT(total_samples, 1000u);
}

TEST(Contamination, MatchesReferenceWhenUavsJumpFar) {
  // The engine does not rely on the one-cell rule: arbitrary jumps between samples.
  for (uint64_t seed = 21; seed <= 26; ++seed) {
    Terrain25D t = random_case(seed, 50, 50);
    DetectionSets sets(t, small_sensor());
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(0.01, 50 * 0.15 - 0.01), uy(0.01, 50 * 0.15 - 0.01);
    const size_t uavs = 2 + seed % 3;
    ContaminationReplay engine(sets, uavs);
    ReferenceReplay reference(sets);
    std::vector<Point2> ps(uavs);
    for (int s = 0; s < 150; ++s) {
      for (size_t i = 0; i < uavs; ++i)
        if (s == 0 || rng() % 3 == 0) ps[i] = Point2(ux(rng), uy(rng));  // some hold still
      engine.step(s, ps);
      reference.step(ps);
      ASSERT_EQ(engine.contaminated().data, reference.contaminated.data) << "seed " << seed << " sample " << s;
    }
  }
}

TEST(Contamination, CoverageCountsMatchFootprints) {
  Terrain25D t = random_case(5, 40, 40);
  DetectionSets sets(t, small_sensor());
  ContaminationReplay engine(sets, 3);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.01, 40 * 0.15 - 0.01);
  for (int s = 0; s < 40; ++s) {
    std::vector<Point2> ps = {Point2(u(rng), u(rng)), Point2(u(rng), u(rng)), Point2(u(rng), u(rng))};
    engine.step(s, ps);
    Grid<uint16_t> expect(40, 40, 0);
    for (const auto& p : ps) sets.at_position(p.x(), p.y()).add_to(expect);
    ASSERT_EQ(engine.coverage().data, expect.data);
    for (size_t i = 0; i < 3; ++i) EXPECT_EQ(engine.uav_cells()[i], t.geo.cell_of(ps[i]));
  }
}

// ---- Sample schedule ---------------------------------------------------------------------------

TEST(Contamination, SamplesMoveAtMostOneCellAndFollowTheTrajectories) {
  Terrain25D t = gs::testing::verify_open_field(80, 60, 0.15);
  std::mt19937_64 rng(11);
  for (int round = 0; round < 5; ++round) {
    std::vector<Trajectory> trs;
    for (int i = 0; i < 4; ++i) trs.push_back(random_trajectory(rng, t, 2 + round, 5.0));
    std::vector<double> keys;
    for (const auto& tr : trs)
      for (const auto& p : tr) keys.push_back(p.t);
    std::vector<Cell> last;
    std::vector<double> times;
    const size_t n = gs::visibility::for_each_sample(trs, t.geo.resolution, [&](double time, const std::vector<Point2>& ps) {
      ASSERT_EQ(ps.size(), trs.size());
      if (!times.empty()) {
        ASSERT_GE(time, times.back());
      }
      times.push_back(time);
      std::vector<Cell> cells;
      for (size_t i = 0; i < ps.size(); ++i) {
        const Point2 want = gs::visibility::position_at(trs[i], time);
        ASSERT_NEAR(ps[i].x(), want.x(), 1e-9);
        ASSERT_NEAR(ps[i].y(), want.y(), 1e-9);
        cells.push_back(t.geo.cell_of(ps[i]));
      }
      for (size_t i = 0; i < last.size(); ++i) {
        ASSERT_LE(std::abs(cells[i].col - last[i].col), 1);
        ASSERT_LE(std::abs(cells[i].row - last[i].row), 1);
      }
      last = cells;
    });
    EXPECT_EQ(n, times.size());
    for (double k : keys) EXPECT_TRUE(std::binary_search(times.begin(), times.end(), k)) << k;
  }
}

TEST(Contamination, PositionIsHeldOutsideTheTrajectory) {
  Trajectory tr = {{1.0, 2.0, 3.0}, {3.0, 4.0, 3.0}};
  EXPECT_DOUBLE_EQ(gs::visibility::position_at(tr, 0.0).x(), 2.0);
  EXPECT_DOUBLE_EQ(gs::visibility::position_at(tr, 2.0).x(), 3.0);
  EXPECT_DOUBLE_EQ(gs::visibility::position_at(tr, 9.0).x(), 4.0);
}

TEST(Contamination, RejectsBadTrajectories) {
  auto none = [](double, const std::vector<Point2>&) {};
  EXPECT_THROW(gs::visibility::for_each_sample({}, 0.15, none), gs::Error);
  EXPECT_THROW(gs::visibility::for_each_sample({Trajectory{}}, 0.15, none), gs::Error);
  EXPECT_THROW(gs::visibility::for_each_sample({Trajectory{{1, 0, 0}, {1, 1, 1}}}, 0.15, none), gs::Error);
  EXPECT_THROW(gs::visibility::for_each_sample({Trajectory{{0, 0, 0}, {1, 1e9, 0}}}, 0.15, none, 1000), gs::Error);
  Terrain25D t = gs::testing::verify_open_field(20, 20, 0.15);
  DetectionSets sets(t, small_sensor());
  ContaminationReplay engine(sets, 1);
  EXPECT_THROW(engine.step(0, {Point2(-1, 1)}), gs::Error);
  EXPECT_THROW(engine.step(0, {Point2(1, 1), Point2(1, 1)}), gs::Error);
  Terrain25D no_e = gs::testing::flat_terrain(10, 10, 0.15);
  DetectionSets sets2(no_e, small_sensor());
  EXPECT_THROW(ContaminationReplay(sets2, 1), gs::Error);
}

// ---- Hand-made scenes --------------------------------------------------------------------------

TEST(Contamination, StationaryUavClearsExactlyItsFootprint) {
  Terrain25D t = gs::testing::verify_open_field(30, 30, 0.15);
  DetectionSets sets(t, small_sensor());
  ContaminationReplay engine(sets, 1);
  engine.step(0, {Point2(2.25, 2.25)});
  const auto& d = sets.at_position(2.25, 2.25);
  EXPECT_EQ(engine.contaminated_cells(), 900u - d.size());
  d.for_each([&](Cell c) { EXPECT_EQ(engine.contaminated()[c], 0); });
  // Holding still changes nothing; moving away lets everything back in.
  engine.step(1, {Point2(2.25, 2.25)});
  EXPECT_EQ(engine.contaminated_cells(), 900u - d.size());
  EXPECT_TRUE(engine.leaks().empty());
  engine.step(2, {Point2(2.4, 2.25)});
  EXPECT_FALSE(engine.leaks().empty());
  EXPECT_EQ(engine.contaminated_cells(), 900u - sets.at_position(2.4, 2.25).size());
}

TEST(Contamination, SingleUavSweepsANarrowCorridor) {
  // 7 free rows under a sensor of radius ≈ 6.7 cells: one UAV flying along the centre clears all.
  Terrain25D t = gs::testing::verify_corridor(120, 7, 0.15);
  DetectionSets sets(t, small_sensor());
  const double y = t.geo.cell_centre(0, 4).y();
  const double x_end = 120 * 0.15 - 0.01;
  gs::visibility::ReplayOptions o;
  o.snapshot_every = 25;
  std::vector<Grid<uint8_t>> seen;
  o.on_sample = [&](const ContaminationReplay& e) { seen.push_back(e.contaminated()); };
  auto r = gs::visibility::replay_contamination(sets, {Trajectory{{0, 0.01, y}, {18, x_end, y}}}, o);
  EXPECT_EQ(r.free_cells, 7u * 120u);
  EXPECT_EQ(r.contaminated.back(), 0u);
  EXPECT_EQ(count(r.final_contaminated), 0u);
  for (size_t k = 1; k < r.contaminated.size(); ++k) EXPECT_LE(r.contaminated[k], r.contaminated[k - 1]);
  EXPECT_EQ(std::count(r.recontaminated.begin(), r.recontaminated.end(), 0u),
            static_cast<long>(r.recontaminated.size()));
  // Snapshots: every 25th sample and the last, equal to the state the callback saw.
  ASSERT_EQ(r.snapshots.size(), (seen.size() + 24) / 25 + ((seen.size() - 1) % 25 != 0));
  for (const auto& s : r.snapshots) EXPECT_EQ(s.contaminated.data, seen[s.sample].data);
  EXPECT_EQ(r.snapshots.back().sample, seen.size() - 1);
}

TEST(Contamination, UavTurningBackInAWideCorridorLetsContaminationIn) {
  Terrain25D t = gs::testing::verify_corridor(120, 30, 0.15);  // 30 rows: wider than a footprint
  DetectionSets sets(t, small_sensor());
  const double y = t.geo.cell_centre(0, 8).y();
  auto r = gs::visibility::replay_contamination(
      sets, {Trajectory{{0, 0.01, y}, {9, 9.0, y}, {18, 0.01, y}}});
  EXPECT_GT(r.contaminated.back(), 0u);
  EXPECT_GT(*std::max_element(r.recontaminated.begin(), r.recontaminated.end()), 0u);
}

TEST(Contamination, PrecomputedAndLazyReplaysAgree) {
  Terrain25D t = random_case(77, 60, 50);
  DetectionSets a(t, small_sensor()), b(t, small_sensor());
  std::mt19937_64 rng(77);
  std::vector<Trajectory> trs;
  for (int i = 0; i < 3; ++i) trs.push_back(random_trajectory(rng, t, 4, 10.0));
  gs::visibility::ReplayOptions eager, lazy;
  eager.threads = 2;
  lazy.precompute = false;
  auto ra = gs::visibility::replay_contamination(a, trs, eager);
  auto rb = gs::visibility::replay_contamination(b, trs, lazy);
  EXPECT_EQ(ra.contaminated, rb.contaminated);
  EXPECT_EQ(ra.final_contaminated.data, rb.final_contaminated.data);
  EXPECT_EQ(ra.times, rb.times);
}

}  // namespace
