// gs-cover: line rasterisation, the greedy line cover, whole sweeps and coverage counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "core/error.h"
#include "cover/cover.h"
#include "testing/terrain_freiburg.h"
#include "testing/terrain_reference.h"
#include "testing/terrain_synthetic.h"

namespace {

using gs::Cell;
using gs::Point2;
using gs::Terrain;
using gs::Terrain25D;
using gs::cover::CoverOptions;

CoverOptions on_threads(int threads) {
  CoverOptions options;
  options.threads = threads;
  return options;
}

Point2 world(const Terrain25D& t, double col, double row) {
  return {t.geo.origin_x + col * t.geo.resolution, t.geo.origin_y - row * t.geo.resolution};
}

// A random polyline of `vertices` points, in continuous cell coordinates kept `margin` cells
// away from the raster edge.
gs::Polyline random_line(std::mt19937_64& rng, const Terrain25D& t, int vertices, double margin) {
  std::uniform_real_distribution<double> uc(margin, t.height.cols - margin),
      ur(margin, t.height.rows - margin), step(-25, 25);
  gs::Polyline line;
  double c = uc(rng), r = ur(rng);
  for (int i = 0; i < vertices; ++i) {
    line.push_back(world(t, c, r));
    c = std::clamp(c + step(rng), margin, t.height.cols - margin);
    r = std::clamp(r + step(rng), margin, t.height.rows - margin);
  }
  return line;
}

gs::SweepPlan random_sweep(uint64_t seed, const Terrain25D& t, int steps) {
  std::mt19937_64 rng(seed);
  gs::SweepPlan plan;
  plan.method = "given";
  for (int s = 0; s < steps; ++s) {
    gs::SweepStep step;
    int lines = 1 + static_cast<int>(rng() % 3);
    for (int l = 0; l < lines; ++l)
      step.lines.push_back({random_line(rng, t, 1 + static_cast<int>(rng() % 4), 0.01), 0});
    plan.steps.push_back(step);
  }
  return plan;
}

// The line's cells found independently: the cells of points sampled every 1/50 cell.
std::set<std::pair<int, int>> sampled_cells(const Terrain25D& t, const gs::Polyline& line) {
  std::set<std::pair<int, int>> out;
  auto add = [&](double x, double y) {
    Cell c = t.geo.cell_of(x, y);
    out.insert({c.col, c.row});
  };
  add(line[0].x(), line[0].y());
  for (size_t i = 1; i < line.size(); ++i) {
    double len = std::hypot(line[i].x() - line[i - 1].x(), line[i].y() - line[i - 1].y());
    int n = std::max(1, static_cast<int>(std::ceil(len / (t.geo.resolution / 50))));
    for (int k = 1; k <= n; ++k) {
      double f = static_cast<double>(k) / n;
      add(line[i - 1].x() + f * (line[i].x() - line[i - 1].x()),
          line[i - 1].y() + f * (line[i].y() - line[i - 1].y()));
    }
  }
  return out;
}

// Every free cell of every line lies in the detection set of a pose of its step, checked with
// the brute-force reference; also checks the poses' coordinates. Returns the number of cells.
size_t expect_covered(const Terrain25D& t, const gs::SweepPlan& plan, const gs::PoseSet& poses,
                      const gs::Mission& m) {
  EXPECT_EQ(poses.steps.size(), plan.steps.size());
  std::vector<Cell> ray;
  size_t checked = 0;
  int team = 0;
  for (size_t s = 0; s < plan.steps.size() && s < poses.steps.size(); ++s) {
    const auto& ps = poses.steps[s].poses;
    team = std::max(team, static_cast<int>(ps.size()));
    std::vector<Cell> uavs;
    for (const auto& p : ps) {
      Cell c = t.geo.cell_of(p.position.x, p.position.y);
      uavs.push_back(c);
      Point2 centre = t.geo.cell_centre(c);
      EXPECT_NEAR(p.position.x, centre.x(), 1e-9);
      EXPECT_NEAR(p.position.y, centre.y(), 1e-9);
      EXPECT_NEAR(p.position.z, t.height[c] + m.flight_height, 1e-6);
      EXPECT_GE(p.line, 0);
      EXPECT_LT(p.line, static_cast<int>(plan.steps[s].lines.size()));
    }
    // Zero-length lines need no pose unless the whole step is made of them (cover.h).
    auto zero = [](const gs::SweepLine& l) {
      return std::all_of(l.points.begin(), l.points.end(), [&](const Point2& p) { return p == l.points.front(); });
    };
    const bool all_zero = std::all_of(plan.steps[s].lines.begin(), plan.steps[s].lines.end(), zero);
    for (const auto& line : plan.steps[s].lines)
      for (auto [col, row] : (!all_zero && zero(line)) ? std::set<std::pair<int, int>>{} : sampled_cells(t, line.points)) {
        Cell q{col, row};
        if (!gs::traversable(t.terrain[q])) continue;
        ++checked;
        bool seen = std::any_of(uavs.begin(), uavs.end(), [&](Cell u) {
          return gs::testing::reference_detects(t, m.flight_height, m.sensor_range,
                                                m.target_height, u, q, ray);
        });
        EXPECT_TRUE(seen) << "step " << s << ": free line cell (" << col << ", " << row
                          << ") is seen by no pose";
      }
  }
  EXPECT_EQ(poses.team_size, team);
  return checked;
}

bool same(const gs::PoseSet& a, const gs::PoseSet& b) {
  if (a.team_size != b.team_size || a.steps.size() != b.steps.size()) return false;
  for (size_t s = 0; s < a.steps.size(); ++s) {
    const auto &pa = a.steps[s].poses, &pb = b.steps[s].poses;
    if (pa.size() != pb.size()) return false;
    for (size_t i = 0; i < pa.size(); ++i)
      if (!(pa[i].position == pb[i].position) || pa[i].line != pb[i].line) return false;
  }
  return true;
}

// ---- Rasterisation ------------------------------------------------------------------------------

TEST(RasterizeLine, StraightLineCellsAndArcs) {
  Terrain25D t = gs::testing::flat_terrain(50, 20, 0.5);
  auto cells = gs::cover::rasterize_line({world(t, 2.5, 3.5), world(t, 12.5, 3.5)}, t.geo, 50, 20);
  ASSERT_EQ(cells.size(), 11u);
  for (int i = 0; i <= 10; ++i) {
    EXPECT_EQ(cells[i].cell, (Cell{2 + i, 3}));
    EXPECT_NEAR(cells[i].arc, i == 0 ? 0.0 : (i - 0.5) * 0.5, 1e-9);
  }
  auto point = gs::cover::rasterize_line({world(t, 7.2, 9.9)}, t.geo, 50, 20);
  ASSERT_EQ(point.size(), 1u);
  EXPECT_EQ(point[0].cell, (Cell{7, 9}));
}

TEST(RasterizeLine, ChainIsEdgeConnectedAndContainsEverySampledCell) {
  Terrain25D t = gs::testing::flat_terrain(120, 90);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    gs::Polyline line = random_line(rng, t, 2 + trial % 5, 0.001);
    if (trial % 10 == 0)  // exact corners: through cell corners and along cell boundaries
      line = {world(t, 10, 10), world(t, 30, 30), world(t, 30, 50), world(t, 5, 50)};
    auto cells = gs::cover::rasterize_line(line, t.geo, t.height.cols, t.height.rows);
    std::set<std::pair<int, int>> got;
    for (size_t i = 0; i < cells.size(); ++i) {
      got.insert({cells[i].cell.col, cells[i].cell.row});
      if (i > 0) {
        int d = std::abs(cells[i].cell.col - cells[i - 1].cell.col) +
                std::abs(cells[i].cell.row - cells[i - 1].cell.row);
        EXPECT_EQ(d, 1) << "trial " << trial << " cell " << i;
        EXPECT_GE(cells[i].arc, cells[i - 1].arc - 1e-12);
      }
    }
    for (auto c : sampled_cells(t, line))
      EXPECT_TRUE(got.count(c)) << "trial " << trial << ": sampled cell " << c.first << ","
                                << c.second << " missing";
  }
}

TEST(RasterizeLine, RejectsLinesOutsideTheRaster) {
  Terrain25D t = gs::testing::flat_terrain(40, 30);
  try {
    gs::cover::rasterize_line({world(t, 5, 5), world(t, 41, 5)}, t.geo, 40, 30, "sweep step 7, line 2");
    FAIL() << "no error";
  } catch (const gs::Error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("sweep step 7, line 2"), std::string::npos) << what;
    EXPECT_NE(what.find("vertex 1"), std::string::npos) << what;
    EXPECT_NE(what.find("outside the elevation raster"), std::string::npos) << what;
  }
  EXPECT_THROW(gs::cover::rasterize_line({world(t, 5, -0.1)}, t.geo, 40, 30), gs::Error);
  EXPECT_THROW(gs::cover::rasterize_line({}, t.geo, 40, 30), gs::Error);
  gs::SweepPlan plan;
  plan.steps.resize(5);
  for (auto& s : plan.steps) s.lines.push_back({{world(t, 5, 5), world(t, 20, 5)}, 0});
  plan.steps[3].lines.push_back({{world(t, 5, 5), world(t, 5, 31)}, 0});
  for (int threads : {1, 3}) {
    try {
      gs::cover::cover_sweep(t, plan, gs::testing::freiburg_sensing(), on_threads(threads));
      FAIL() << "no error";
    } catch (const gs::Error& e) {
      EXPECT_NE(std::string(e.what()).find("sweep step 3, line 1"), std::string::npos) << e.what();
    }
  }
}

// ---- Line cover ---------------------------------------------------------------------------------

TEST(CoverLine, FlatLineNeedsAboutLengthOverTwoRanges) {
  Terrain25D t = gs::testing::flat_terrain(400, 20);
  gs::visibility::DetectionSets sets(t, gs::testing::freiburg_sensing());
  for (int length : {1, 10, 56, 57, 100, 300}) {
    auto cells = gs::cover::rasterize_line({world(t, 10.5, 10.5), world(t, 10.5 + length, 10.5)},
                                           t.geo, 400, 20);
    auto poses = gs::cover::cover_line(sets, cells);
    // Each pose covers the 57 cells within ±28 of it, the first one starts 28 cells in.
    size_t expected = static_cast<size_t>(std::ceil((length + 1) / 57.0));
    EXPECT_EQ(poses.size(), expected) << "length " << length;
    if (length > 60) {
      EXPECT_EQ(poses[0], (Cell{38, 10}));
    }
  }
}

TEST(CoverLine, NonFreeCellsNeedNoCover) {
  Terrain25D t = gs::testing::flat_terrain(200, 20);
  gs::testing::paint_block(t, 0, 0, 199, 19, 0.0f, Terrain::wall);
  gs::visibility::DetectionSets sets(t, gs::testing::freiburg_sensing());
  auto cells = gs::cover::rasterize_line({world(t, 5.5, 5.5), world(t, 150.5, 5.5)}, t.geo, 200, 20);
  EXPECT_TRUE(gs::cover::cover_line(sets, cells).empty());
  gs::testing::paint_block(t, 100, 5, 100, 5, 0.0f, Terrain::free);  // one free cell
  gs::visibility::DetectionSets sets2(t, gs::testing::freiburg_sensing());
  auto poses = gs::cover::cover_line(sets2, cells);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_TRUE(sets2.at(poses[0]).contains({100, 5}));
}

TEST(CoverLine, CellSeenOnlyFromAboveGetsAUavAboveIt) {
  // A one-cell pit 10 m deep: visible only from itself and its 8 neighbours.
  Terrain25D t = gs::testing::flat_terrain(200, 30);
  gs::testing::paint_block(t, 80, 15, 80, 15, -10.0f, Terrain::free);
  gs::visibility::DetectionSets sets(t, gs::testing::freiburg_sensing());
  EXPECT_FALSE(sets.at({78, 15}).contains({80, 15}));
  auto cells = gs::cover::rasterize_line({world(t, 20.5, 15.5), world(t, 180.5, 15.5)}, t.geo, 200, 30);
  auto poses = gs::cover::cover_line(sets, cells);
  bool pit_seen = false;
  for (Cell p : poses) {
    pit_seen |= sets.at(p).contains({80, 15});
    if (sets.at(p).contains({80, 15})) {
      EXPECT_LE(std::abs(p.col - 80), 1);
    }
  }
  EXPECT_TRUE(pit_seen);
  for (const auto& lc : cells) {
    bool seen = std::any_of(poses.begin(), poses.end(),
                            [&](Cell p) { return sets.at(p).contains(lc.cell); });
    EXPECT_TRUE(seen) << lc.cell.col;
  }
}

TEST(CoverLine, GroovedCorridorIsCovered) {
  gs::testing::CorridorOptions o;
  o.length = 300;
  o.width = 40;
  o.grooves = 4;
  Terrain25D t = gs::testing::corridor_with_grooves(o);
  gs::SweepPlan plan;
  // Lines across the corridor (the sweep's direction), one per step, and one along it.
  for (int c = 2; c < 298; c += 7) {
    gs::SweepStep step;
    step.lines.push_back({{world(t, c + 0.5, 1.5), world(t, c + 0.5, 40.5)}, 0});
    plan.steps.push_back(step);
  }
  plan.steps.push_back({{{{world(t, 1.5, 20.5), world(t, 298.5, 20.5)}, 0}}, -1, {}});
  auto poses = gs::cover::cover_sweep(t, plan, gs::testing::freiburg_sensing(), on_threads(2));
  EXPECT_GT(expect_covered(t, plan, poses, gs::testing::freiburg_sensing()), 1000u);
  // Along the corridor, the grooves need a UAV close above each one.
  EXPECT_GE(poses.steps.back().poses.size(), 5u);
}

// ---- Whole sweeps -------------------------------------------------------------------------------

TEST(CoverSweep, RandomTerrainsEveryFreeLineCellIsSeen) {
  for (uint64_t seed : {21u, 22u, 23u}) {
    gs::testing::RandomTerrainOptions o;
    o.buildings = 14;
    o.quantum = seed % 2 ? 0.05 : 0.0;
    Terrain25D t = gs::testing::random_terrain(seed, 160, 120, o);
    gs::SweepPlan plan = random_sweep(seed, t, 12);
    auto poses = gs::cover::cover_sweep(t, plan, gs::testing::freiburg_sensing(), on_threads(2));
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_GT(expect_covered(t, plan, poses, gs::testing::freiburg_sensing()), 100u);
  }
}

TEST(CoverSweep, FreiburgCropEveryFreeLineCellIsSeen) {
  auto t = gs::testing::load_freiburg(150, 300, 200, 200);
  if (!t) GTEST_SKIP() << "Freiburg map not present";
  gs::SweepPlan plan = random_sweep(99, *t, 10);
  auto poses = gs::cover::cover_sweep(*t, plan, gs::testing::freiburg_sensing(), {});
  EXPECT_GT(expect_covered(*t, plan, poses, gs::testing::freiburg_sensing()), 100u);
}

TEST(CoverSweep, ParallelEqualsSingleThreaded) {
  gs::testing::RandomTerrainOptions o;
  o.buildings = 20;
  Terrain25D t = gs::testing::random_terrain(31, 200, 150, o);
  gs::SweepPlan plan = random_sweep(31, t, 40);
  auto one = gs::cover::cover_sweep(t, plan, gs::testing::freiburg_sensing(), on_threads(1));
  EXPECT_GT(one.team_size, 1);
  for (int threads : {2, 3, 7, 0}) EXPECT_TRUE(same(one, gs::cover::cover_sweep(t, plan, gs::testing::freiburg_sensing(), on_threads(threads))))
      << threads << " threads";
}

TEST(CoverSweep, PosesOfOneStepAreDistinctAndTeamSizeIsTheLargestStep) {
  Terrain25D t = gs::testing::flat_terrain(300, 100);
  gs::SweepPlan plan;
  gs::Polyline a{world(t, 10.5, 50.5), world(t, 250.5, 50.5)};
  plan.steps.push_back({{{a, 0}, {a, 0}}, 0, {}});  // the same line twice
  plan.steps.push_back({{{{world(t, 10.5, 20.5), world(t, 40.5, 20.5)}, 0}}, 1, {}});
  plan.steps.push_back({});                       // a step without lines
  auto poses = gs::cover::cover_sweep(t, plan, gs::testing::freiburg_sensing(), {});
  ASSERT_EQ(poses.steps.size(), 3u);
  EXPECT_EQ(poses.steps[0].poses.size(), 5u);  // 241 cells, 57 per pose
  for (const auto& p : poses.steps[0].poses) EXPECT_EQ(p.line, 0);
  EXPECT_EQ(poses.steps[1].poses.size(), 1u);
  EXPECT_TRUE(poses.steps[2].poses.empty());
  EXPECT_EQ(poses.team_size, 5);
  expect_covered(t, plan, poses, gs::testing::freiburg_sensing());
}

// A zero-length line (a half shrunk into a corner, cost 0) guards nothing: it must not cost a UAV
// when its step has a real line, but L(1), the root's zero-length line alone, still gets its pose.
TEST(CoverSweep, ZeroLengthLinesGetNoPoseBesideARealLine) {
  Terrain25D t = gs::testing::flat_terrain(300, 100);
  gs::SweepPlan plan;
  const Point2 corner = world(t, 280.5, 90.5);
  gs::Polyline real{world(t, 10.5, 50.5), world(t, 40.5, 50.5)};  // 4.5 m: one pose
  plan.steps.push_back({{{{corner}, 0}}, -1, {}});                        // the root alone
  plan.steps.push_back({{{real, 0.7}, {{corner, corner}, 0}}, 0, {}});   // a real line and a point
  plan.steps.push_back({{{{corner}, 0}, {real, 0.7}}, 0, {}});
  auto poses = gs::cover::cover_sweep(t, plan, gs::testing::freiburg_sensing(), {});
  ASSERT_EQ(poses.steps.size(), 3u);
  ASSERT_EQ(poses.steps[0].poses.size(), 1u);
  EXPECT_NEAR(poses.steps[0].poses[0].position.x, corner.x(), 1e-9);
  ASSERT_EQ(poses.steps[1].poses.size(), 1u);
  EXPECT_EQ(poses.steps[1].poses[0].line, 0);
  ASSERT_EQ(poses.steps[2].poses.size(), 1u);
  EXPECT_EQ(poses.steps[2].poses[0].line, 1);
  EXPECT_EQ(poses.team_size, 1);
  expect_covered(t, plan, poses, gs::testing::freiburg_sensing());
}

TEST(CoverageCounts, CountsEveryPoseOfEveryStep) {
  gs::testing::RandomTerrainOptions o;
  Terrain25D t = gs::testing::random_terrain(41, 150, 120, o);
  gs::SweepPlan plan = random_sweep(41, t, 8);
  auto poses = gs::cover::cover_sweep(t, plan, gs::testing::freiburg_sensing(), {});
  auto counts = gs::cover::coverage_counts(t, poses, gs::testing::freiburg_sensing());
  ASSERT_EQ(counts.cols, 150);
  ASSERT_EQ(counts.rows, 120);
  gs::Grid<int> want(150, 120, 0);
  std::vector<Cell> ray;
  const gs::Mission m = gs::testing::freiburg_sensing();
  for (const auto& step : poses.steps)
    for (const auto& p : step.poses) {
      Cell u = t.geo.cell_of(p.position.x, p.position.y);
      for (int r = u.row - 29; r <= u.row + 29; ++r)
        for (int c = u.col - 29; c <= u.col + 29; ++c)
          if (gs::testing::reference_detects(t, m.flight_height, m.sensor_range, m.target_height,
                                             u, {c, r}, ray))
            ++want.at(c, r);
    }
  size_t nonzero = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    ASSERT_EQ(counts.data[i], want.data[i]) << i;
    nonzero += counts.data[i] > 0;
  }
  EXPECT_GT(nonzero, 0u);
  gs::PoseSet outside;
  outside.steps.push_back({{{{-5.0, 3.0, 0.0}, 0, {}}}});
  EXPECT_THROW(gs::cover::coverage_counts(t, outside, m), gs::Error);
}

}  // namespace
