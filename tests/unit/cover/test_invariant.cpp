// gs-cover's discrete invariant (cover/invariant.h): the cleared region S(t), the repair that keeps
// K(t) ∩ S(t) empty, and the choice between the two covers, on seeded terrains.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "core/motion.h"
#include "cover/cover.h"
#include "cover/invariant.h"
#include "testing/terrain_freiburg.h"
#include "testing/terrain_synthetic.h"
#include "testing/verify_scenes.h"
#include "visibility/detection.h"

namespace {

using gs::Cell;
using gs::Point2;
using gs::Terrain25D;

// A vertical line across the whole raster that moves east by `step` cells per step: its ends lie
// on the raster's edge, so it cuts E into the part it has passed and the part ahead.
Terrain25D terrain(uint64_t seed, int cols, int rows, const gs::testing::RandomTerrainOptions& o) {
  Terrain25D t = gs::testing::random_terrain(seed, cols, rows, o);
  gs::testing::verify_set_reachable(t);
  return t;
}

gs::SweepPlan sweeping_line(const Terrain25D& t, double step) {
  gs::SweepPlan plan;
  plan.method = "given";
  const double top = t.geo.origin_y - 0.01, bottom = t.geo.origin_y - t.height.rows * t.geo.resolution + 0.01;
  for (double col = 0.5; col < t.height.cols; col += step) {
    const double x = t.geo.origin_x + col * t.geo.resolution;
    plan.steps.push_back({{{{{x, top}, {x, bottom}}, 0, false}}, -1, {}});
  }
  return plan;
}

std::vector<std::vector<Cell>> pose_cells(const Terrain25D& t, const gs::PoseSet& poses) {
  std::vector<std::vector<Cell>> out(poses.steps.size());
  for (size_t s = 0; s < poses.steps.size(); ++s)
    for (const auto& p : poses.steps[s].poses) out[s].push_back(t.geo.cell_of(p.position.x, p.position.y));
  return out;
}

gs::cover::CoverOptions invariant_options(double advance) {
  gs::cover::CoverOptions o;
  o.invariant = true;
  o.line_advance = advance;
  o.line.margin = 0.5;
  return o;
}

// The cleared region of the moving line, and S(t) as cover/invariant.h defines it.
struct Cleared {
  std::vector<std::vector<Cell>> lines;
  gs::Grid<int32_t> step;
};
Cleared cleared_of(const Terrain25D& t, const gs::SweepPlan& plan, double advance_metres) {
  Cleared out;
  for (const auto& s : plan.steps) {
    std::vector<Cell> cells;
    for (const auto& lc : gs::cover::rasterize_line(s.lines[0].points, t.geo, t.height.cols, t.height.rows))
      cells.push_back(lc.cell);
    out.lines.push_back(cells);
  }
  gs::cover::ClearedParameters p;
  p.advance_cells = static_cast<int>(std::ceil(advance_metres / t.geo.resolution)) + 2;
  p.pocket_cells = 100;
  out.step = gs::cover::first_cleared_step(t, out.lines, out.lines, p);
  return out;
}

TEST(ClearedRegion, NeverAheadOfTheLineAndAlmostAlwaysRightBehindIt) {
  for (uint64_t seed : {5u, 6u, 7u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    gs::testing::RandomTerrainOptions o;
    o.buildings = 10;
    const Terrain25D t = terrain(seed, 120, 90, o);
    const double step = 6.0;  // cells per step
    const gs::SweepPlan plan = sweeping_line(t, step);
    const Cleared c = cleared_of(t, plan, step * t.geo.resolution);
    size_t cells = 0, on_time = 0;
    for (int r = 0; r < t.height.rows; ++r)
      for (int col = 0; col < t.height.cols; ++col) {
        if (!t.reachable.at(col, r)) {
          EXPECT_EQ(c.step.at(col, r), gs::cover::kNeverCleared);
          continue;
        }
        // The first step whose line is at or east of the cell.
        int passed = static_cast<int>(plan.steps.size()) - 1;
        for (size_t s = 0; s < plan.steps.size(); ++s)
          if (c.lines[s].front().col >= col) {
            passed = static_cast<int>(s);
            break;
          }
        ++cells;
        ASSERT_GE(c.step.at(col, r), passed) << "cell (" << col << ", " << r << ") cleared before the line passed it";
        on_time += c.step.at(col, r) == passed;
      }
    EXPECT_GT(on_time, cells * 95 / 100);
  }
}

TEST(ClearedRegion, GrowsOnlyAndCoversEAtTheLastStep) {
  gs::testing::RandomTerrainOptions o;
  o.buildings = 12;
  const Terrain25D t = terrain(11, 100, 80, o);
  const gs::SweepPlan plan = sweeping_line(t, 4.0);
  const Cleared c = cleared_of(t, plan, 4.0 * t.geo.resolution);
  for (size_t i = 0; i < c.step.data.size(); ++i)
    if (t.reachable.data[i]) {
      EXPECT_GE(c.step.data[i], 0);
      EXPECT_LE(c.step.data[i], static_cast<int32_t>(plan.steps.size()) - 1);
    }
}

// The invariant holds at every step, checked by ideal_states' own whole-grid floods, and the
// discrete plan clears E; the line cover alone does not hold it on the same terrains (the test can
// fail: 2.5D hides cells from the line's poses).
TEST(HoldInvariant, EveryStepKeepsWhatTheLinesClearedOnSeededTerrains) {
  const gs::Mission m = gs::testing::freiburg_sensing();
  int plain_leaks = 0;
  for (uint64_t seed : {31u, 32u, 33u, 34u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    gs::testing::RandomTerrainOptions o;
    o.buildings = 12;
    o.vegetation = 6;
    const Terrain25D t = terrain(seed, 140, 100, o);
    const double advance = 1.0;  // metres per step
    const gs::SweepPlan plan = sweeping_line(t, advance / t.geo.resolution);
    gs::visibility::DetectionSets sets(t, m);
    const Cleared c = cleared_of(t, plan, advance);
    gs::cover::CoverOptions plain;
    plain.line.margin = 0.5;
    const gs::PoseSet held = gs::cover::cover_sweep(sets, plan, invariant_options(advance));
    const gs::PoseSet alone = gs::cover::cover_sweep(sets, plan, plain);
    // cover_sweep's S(t) uses the same lines (nothing to extend them into here).
    const auto states = gs::cover::ideal_states(sets, c.step, pose_cells(t, held), gs::kProtocolTolerance);
    for (size_t s = 0; s < states.size(); ++s) EXPECT_EQ(states[s].leaked, 0u) << "step " << s;
    EXPECT_EQ(states.back().contaminated, 0u);
    const auto plain_states = gs::cover::ideal_states(sets, c.step, pose_cells(t, alone), gs::kProtocolTolerance);
    plain_leaks += std::any_of(plain_states.begin(), plain_states.end(), [](const auto& s) { return s.leaked > 0; });
    // The incremental count the cover chooses by agrees with the whole-grid floods.
    EXPECT_EQ(gs::cover::cells_left(sets, pose_cells(t, alone), gs::kProtocolTolerance), plain_states.back().contaminated);
    EXPECT_EQ(gs::cover::cells_left(sets, pose_cells(t, held), gs::kProtocolTolerance), 0u);
    EXPECT_GE(held.team_size, alone.team_size);
  }
  EXPECT_GT(plain_leaks, 0);
}

TEST(HoldInvariant, DoorsAreSeenOnlyWhereTheyAreNeeded) {
  // Flat open ground: the line's own poses hold the barrier, so the repair adds nothing.
  gs::testing::RandomTerrainOptions o;
  o.hills = 0;
  o.buildings = 0;
  o.vegetation = 0;
  o.noise = 0;
  const Terrain25D t = terrain(3, 120, 80, o);
  const gs::Mission m = gs::testing::freiburg_sensing();
  gs::visibility::DetectionSets sets(t, m);
  const gs::SweepPlan plan = sweeping_line(t, 1.0 / t.geo.resolution);
  gs::cover::CoverOptions plain;
  plain.line.margin = 0.5;
  const gs::PoseSet held = gs::cover::cover_sweep(sets, plan, invariant_options(1.0));
  const gs::PoseSet alone = gs::cover::cover_sweep(sets, plan, plain);
  ASSERT_EQ(held.steps.size(), alone.steps.size());
  for (size_t s = 0; s < held.steps.size(); ++s) EXPECT_EQ(held.steps[s].poses.size(), alone.steps[s].poses.size());
}

// The set covers solved exactly or greedily (cover/set_cover.h): either way the invariant holds at
// every step; the exact search takes no more poses than greedy on any instance, proves most of
// them, and saves poses somewhere on these terrains (the test can fail); greedy mode's tally is
// greedy's own.
TEST(HoldInvariant, ExactAndGreedySetCoversBothHoldItAndExactTakesNoMore) {
  const gs::Mission m = gs::testing::freiburg_sensing();
  size_t saved = 0;
  std::vector<Terrain25D> terrains;
  for (uint64_t seed : {31u, 32u, 33u, 34u}) {
    gs::testing::RandomTerrainOptions o;
    o.buildings = 12;
    o.vegetation = 6;
    terrains.push_back(terrain(seed, 140, 100, o));
  }
  // Two crops of Freiburg: drop-outs and block feet that lines' poses cannot see need poses of
  // their own, several to a step, where the exact search finds fewer.
  for (const auto& [col, row] : {std::pair{150, 300}, std::pair{300, 600}}) {
    std::optional<Terrain25D> crop = gs::testing::load_freiburg(col, row, 240, 200);
    ASSERT_TRUE(crop) << "the Freiburg map is not found";
    gs::testing::verify_set_reachable(*crop);
    terrains.push_back(std::move(*crop));
  }
  for (size_t i = 0; i < terrains.size(); ++i) {
    SCOPED_TRACE("terrain " + std::to_string(i));
    const Terrain25D& t = terrains[i];
    const double advance = 1.0;
    const gs::SweepPlan plan = sweeping_line(t, advance / t.geo.resolution);
    gs::visibility::DetectionSets sets(t, m);
    const Cleared c = cleared_of(t, plan, advance);
    for (bool exact : {false, true}) {
      gs::cover::CoverOptions options = gs::cover::with_mission({}, m, t.geo.resolution);
      options.line_advance = advance;
      options.set_cover.exact = exact;
      const gs::PoseSet poses = gs::cover::cover_sweep(sets, plan, options);
      EXPECT_EQ(poses.set_cover, exact ? "exact" : "greedy");
      for (const gs::CoverCandidate& k : poses.candidates) {
        SCOPED_TRACE(k.method);
        EXPECT_LE(k.set_cover.optimal, k.set_cover.instances);
        const bool exact_candidate = k.method.ends_with("-exact");
        EXPECT_TRUE(exact || !exact_candidate) << "greedy alone was asked for";
        if (exact_candidate) {
          EXPECT_LE(k.set_cover.poses, k.set_cover.greedy_poses);
          saved += k.set_cover.greedy_poses - k.set_cover.poses;
        } else {
          EXPECT_EQ(k.set_cover.poses, k.set_cover.greedy_poses);
        }
        if (!k.method.starts_with("invariant")) continue;
        const gs::PoseSet held = gs::select_cover(poses, k.method);
        const auto states = gs::cover::ideal_states(sets, c.step, pose_cells(t, held), gs::kProtocolTolerance);
        for (size_t s = 0; s < states.size(); ++s) EXPECT_EQ(states[s].leaked, 0u) << "step " << s;
        EXPECT_EQ(states.back().contaminated, 0u);
      }
    }
  }
  EXPECT_GT(saved, 0u);
}

// Two covers: the file's steps are one candidate, the other rides along; each candidate's team
// and what its discrete plan leaves are recorded.
TEST(TwoCovers, BothCandidatesAreRecordedAndTheKeptOneClearsE) {
  gs::testing::RandomTerrainOptions o;
  o.buildings = 12;
  const Terrain25D t = terrain(41, 140, 100, o);
  const gs::Mission m = gs::testing::freiburg_sensing();
  gs::visibility::DetectionSets sets(t, m);
  const gs::SweepPlan plan = sweeping_line(t, 1.0 / t.geo.resolution);
  gs::cover::CoverOptions both = gs::cover::with_mission({}, m, t.geo.resolution);
  both.line_advance = 1.0;
  const gs::PoseSet poses = gs::cover::cover_sweep(sets, plan, both);
  // The greedy covers, then the exact ones that differ from them.
  ASSERT_GE(poses.candidates.size(), 2u);
  ASSERT_LE(poses.candidates.size(), 4u);
  EXPECT_EQ(poses.candidates[0].method, "invariant");
  EXPECT_EQ(poses.candidates[1].method, "passes");
  for (size_t k = 2; k < poses.candidates.size(); ++k) EXPECT_TRUE(poses.candidates[k].method.ends_with("-exact"));
  EXPECT_EQ(poses.candidates[0].cells_left, 0u);
  int with_steps = 0;
  for (const auto& c : poses.candidates) {
    if (c.method == poses.method) {
      EXPECT_TRUE(c.steps.empty());
      EXPECT_EQ(c.team_size, poses.team_size);
    } else {
      ++with_steps;
      EXPECT_EQ(c.steps.size(), poses.steps.size());
      EXPECT_EQ(gs::select_cover(poses, c.method).team_size, c.team_size);
    }
  }
  EXPECT_EQ(with_steps, static_cast<int>(poses.candidates.size()) - 1);
  EXPECT_THROW(gs::select_cover(poses, "exact"), gs::Error);
  // Greedy alone: the two greedy covers.
  both.set_cover.exact = false;
  const gs::PoseSet greedy = gs::cover::cover_sweep(sets, plan, both);
  ASSERT_EQ(greedy.candidates.size(), 2u);
  EXPECT_EQ(greedy.set_cover, "greedy");
}

}  // namespace
