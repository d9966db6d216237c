// Detection sets against an independent brute-force reference, hand-made scenes and properties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <thread>

#include "core/error.h"
#include "testing/terrain_freiburg.h"
#include "testing/terrain_reference.h"
#include "testing/terrain_synthetic.h"
#include "visibility/detection.h"

namespace {

using gs::Cell;
using gs::Terrain;
using gs::Terrain25D;
using gs::visibility::DetectionSets;
using gs::visibility::SensorModel;

// The brute-force reference (tests/testing/terrain_reference.h) is written from the header's
// definition only: every target its own Bresenham ray, direct height comparison.
using gs::testing::reference_ray;

bool reference_detects(const Terrain25D& t, const SensorModel& s, Cell p, Cell q,
                       std::vector<Cell>& ray) {
  return gs::testing::reference_detects(t, s.flight_height, s.sensor_range, s.target_height, p, q,
                                        ray);
}

// Compares D(p) with the reference, cell for cell over the whole window around p.
void expect_matches_reference(const Terrain25D& t, const SensorModel& s,
                              const std::vector<Cell>& cells) {
  DetectionSets sets(t, s);
  const int r = static_cast<int>(std::ceil(s.sensor_range / t.geo.resolution)) + 1;
  std::vector<Cell> ray;
  size_t mismatched = 0, seen = 0, hidden = 0;
  for (const Cell& p : cells) {
    const auto& d = sets.at(p);
    size_t want_size = 0, bad = 0;
    Cell first_bad{};
    for (int row = p.row - r; row <= p.row + r; ++row)
      for (int col = p.col - r; col <= p.col + r; ++col) {
        bool want = reference_detects(t, s, p, {col, row}, ray);
        want_size += want;
        if (want != d.contains({col, row}) && bad++ == 0) first_bad = {col, row};
        if (!want && t.height.inside(col, row) && gs::traversable(t.terrain.at(col, row)) &&
            (col - p.col) * (col - p.col) + (row - p.row) * (row - p.row) <= r * r / 2)
          ++hidden;
      }
    seen += want_size;
    if (bad > 0 || want_size != d.size()) {
      if (++mismatched <= 5)
        ADD_FAILURE() << "D(" << p.col << ", " << p.row << "): " << bad
                      << " cells differ from the reference, first (" << first_bad.col << ", "
                      << first_bad.row << "); sizes " << d.size() << " vs " << want_size;
    }
  }
  EXPECT_EQ(mismatched, 0u) << "of " << cells.size() << " cells";
  // The comparison must be about occlusion, not only about range.
  EXPECT_GT(seen, 0u);
  EXPECT_GT(hidden, 0u);
}

std::vector<Cell> all_cells(const Terrain25D& t, int stride = 1) {
  std::vector<Cell> out;
  for (int r = 0; r < t.height.rows; r += stride)
    for (int c = 0; c < t.height.cols; c += stride) out.push_back({c, r});
  return out;
}

SensorModel freiburg_sensor() { return SensorModel::from(gs::testing::freiburg_sensing()); }

// ---- Rays -------------------------------------------------------------------------------------

TEST(BresenhamRay, MatchesIncrementalFormAndIsSymmetric) {
  for (int dr = -30; dr <= 30; ++dr)
    for (int dc = -30; dc <= 30; ++dc) {
      Cell a{100, 200}, b{100 + dc, 200 + dr};
      auto ray = gs::visibility::bresenham_ray(a, b);
      auto ref = reference_ray(a, b);
      ASSERT_EQ(ray.size(), ref.size());
      for (size_t i = 0; i < ray.size(); ++i) ASSERT_EQ(ray[i], ref[i]) << dc << "," << dr;
      EXPECT_EQ(ray.front(), a);
      EXPECT_EQ(ray.back(), b);
      // Mirroring the offset mirrors the ray; swapping the axes swaps it.
      auto mirrored = gs::visibility::bresenham_ray(a, {100 - dc, 200 + dr});
      auto swapped = gs::visibility::bresenham_ray(a, {100 + dr, 200 + dc});
      for (size_t i = 0; i < ray.size(); ++i) {
        EXPECT_EQ(mirrored[i].col - 100, -(ray[i].col - 100));
        EXPECT_EQ(mirrored[i].row, ray[i].row);
        EXPECT_EQ(swapped[i].col - 100, ray[i].row - 200);
        EXPECT_EQ(swapped[i].row - 200, ray[i].col - 100);
      }
      // Consecutive cells are 8-neighbours.
      for (size_t i = 1; i < ray.size(); ++i) {
        EXPECT_LE(std::abs(ray[i].col - ray[i - 1].col), 1);
        EXPECT_LE(std::abs(ray[i].row - ray[i - 1].row), 1);
      }
    }
}

TEST(RayTable, TargetsAreExactlyTheDiscAndTrieIsCompact) {
  gs::visibility::RayTable table(4.2, 0.15);
  EXPECT_EQ(table.radius, 28);  // 4.2 / 0.15 = 28 cells, boundary included
  size_t disc = 0;
  for (int dr = -28; dr <= 28; ++dr)
    for (int dc = -28; dc <= 28; ++dc) {
      bool in = dc * dc + dr * dr <= 28 * 28;
      disc += in;
      EXPECT_EQ(table.target_index(dc, dr) >= 0, in) << dc << "," << dr;
    }
  EXPECT_EQ(table.targets(), disc);
  EXPECT_EQ(table.target_index(0, 29), -1);
  // Each target's own node is where its ray ends, and its depth is the ray's step count.
  size_t with_target = 0;
  for (size_t k = 0; k < table.nodes(); ++k)
    if (table.node_target[k] >= 0) {
      ++with_target;
      int t = table.node_target[k];
      EXPECT_EQ(table.node_dc[k], table.target_dc[t]);
      EXPECT_EQ(table.node_dr[k], table.target_dr[t]);
      EXPECT_EQ(table.node_depth[k], std::max(std::abs(table.target_dc[t]), std::abs(table.target_dr[t])));
    }
  EXPECT_EQ(with_target, table.targets());
  // Far fewer nodes than the total ray length Σ n (which is what a per-target walk costs).
  size_t total = 0;
  for (size_t t = 0; t < table.targets(); ++t)
    total += std::max(std::abs(table.target_dc[t]), std::abs(table.target_dr[t]));
  EXPECT_LT(table.nodes() * 2, total);
}

// ---- Brute force on random terrains -----------------------------------------------------------

TEST(DetectionSet, EqualsBruteForceOnRandomTerrains) {
  for (uint64_t seed : {1u, 2u, 3u, 4u}) {
    gs::testing::RandomTerrainOptions o;
    o.quantum = seed % 2 ? 0.05 : 0.0;  // 8-bit-like heights produce exact ties
    Terrain25D t = gs::testing::random_terrain(seed, 72, 64, o);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_matches_reference(t, freiburg_sensor(), all_cells(t));
  }
}

TEST(DetectionSet, EqualsBruteForceWithOtherRangesAndHeights) {
  std::mt19937_64 rng(77);
  for (int trial = 0; trial < 6; ++trial) {
    gs::testing::RandomTerrainOptions o;
    o.resolution = 0.1 + 0.2 * std::uniform_real_distribution<double>(0, 1)(rng);
    o.building_height = 2 + trial;
    o.quantum = trial % 3 == 0 ? 0.05 : 0;
    Terrain25D t = gs::testing::random_terrain(100 + trial, 50, 45, o);
    SensorModel s;
    s.sensor_range = std::uniform_real_distribution<double>(0.5, 4.0)(rng);
    s.flight_height = std::uniform_real_distribution<double>(0.5, 8.0)(rng);
    s.target_height = std::uniform_real_distribution<double>(0.0, 1.5)(rng);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_matches_reference(t, s, all_cells(t));
  }
}

TEST(DetectionSet, EqualsBruteForceOnFreiburgCrops) {
  // Three crops: the image corner (borders), a building block, the middle of the campus.
  for (auto [c0, r0] : {std::pair{0, 0}, std::pair{250, 400}, std::pair{420, 800}}) {
    auto t = gs::testing::load_freiburg(c0, r0, 80, 80);
    if (!t) GTEST_SKIP() << "Freiburg map not present";
    SCOPED_TRACE("crop at " + std::to_string(c0) + "," + std::to_string(r0));
    expect_matches_reference(*t, freiburg_sensor(), all_cells(*t));
  }
}

TEST(DetectionSet, FreiburgCropHasStructure) {
  // Guards the loader: a crop with walls has both visible and hidden free cells in range.
  auto t = gs::testing::load_freiburg(250, 400, 90, 90);
  if (!t) GTEST_SKIP() << "Freiburg map not present";
  size_t walls = std::count(t->terrain.data.begin(), t->terrain.data.end(), Terrain::wall);
  EXPECT_GT(walls, 100u);
  DetectionSets sets(*t, freiburg_sensor());
  size_t hidden_somewhere = 0;
  for (const Cell& p : all_cells(*t, 9)) {
    size_t in_range_free = 0;
    for (int r = p.row - 28; r <= p.row + 28; ++r)
      for (int c = p.col - 28; c <= p.col + 28; ++c)
        if (t->height.inside(c, r) && gs::traversable(t->terrain.at(c, r)) &&
            (c - p.col) * (c - p.col) + (r - p.row) * (r - p.row) <= 784)
          ++in_range_free;
    if (sets.at(p).size() < in_range_free) ++hidden_somewhere;
  }
  EXPECT_GT(hidden_somewhere, 0u);
}

// ---- Hand-made scenes ---------------------------------------------------------------------------

TEST(DetectionSet, FlatGroundSeesTheWholeDisc) {
  Terrain25D t = gs::testing::flat_terrain(80, 80);
  DetectionSets sets(t, freiburg_sensor());
  EXPECT_EQ(sets.at({40, 40}).size(), sets.table().targets());
  // At a corner only the quarter disc inside the raster.
  size_t quarter = 0;
  for (int r = 0; r <= 28; ++r)
    for (int c = 0; c <= 28; ++c) quarter += c * c + r * r <= 784;
  EXPECT_EQ(sets.at({0, 0}).size(), quarter);
  EXPECT_TRUE(sets.at({40, 40}).contains({68, 40}));   // exactly 28 cells = 4.2 m
  EXPECT_FALSE(sets.at({40, 40}).contains({69, 40}));
  EXPECT_FALSE(sets.at({40, 40}).contains({60, 60}));  // 28.28 cells
}

TEST(DetectionSet, WallHidesWhatIsBehindIt) {
  Terrain25D t = gs::testing::flat_terrain(80, 40);
  gs::testing::paint_block(t, 30, 0, 30, 39, 3.0f, Terrain::wall);  // 3 m wall, one cell thick
  DetectionSets sets(t, freiburg_sensor());
  const auto& d = sets.at({20, 20});  // 10 cells before the wall, eye at 6 m
  // The sight line to a target n cells away crosses the wall (i = 10) at 6 − 5.8·10/n m, below the
  // 3 m top for n ≤ 19: a shadow of 9 cells right behind the wall, then visible again.
  for (int c = 21; c <= 29; ++c) EXPECT_TRUE(d.contains({c, 20})) << c;
  EXPECT_FALSE(d.contains({30, 20}));  // the wall itself is no target cell
  for (int c = 31; c <= 39; ++c) EXPECT_FALSE(d.contains({c, 20})) << c;
  for (int c = 40; c <= 48; ++c) EXPECT_TRUE(d.contains({c, 20})) << c;
  EXPECT_FALSE(d.contains({49, 20}));  // out of range

  // A wall higher than the UAV hides everything behind it, whatever the distance.
  gs::testing::paint_block(t, 30, 0, 30, 39, 10.0f, Terrain::wall);
  DetectionSets tall(t, freiburg_sensor());
  const auto& e = tall.at({20, 20});
  for (int r = 0; r < 40; ++r)
    for (int c = 31; c < 80; ++c) EXPECT_FALSE(e.contains({c, r})) << c << "," << r;
  EXPECT_TRUE(e.contains({29, 20}));
  // From above the wall's far side everything near it is visible again.
  EXPECT_TRUE(tall.at({31, 20}).contains({40, 20}));
}

TEST(DetectionSet, VegetationBlocksByShrubHeight) {
  Terrain25D t = gs::testing::flat_terrain(80, 40);
  t.shrub_height = 3.0;
  gs::testing::paint_block(t, 30, 0, 30, 39, 0.0f, Terrain::vegetation);
  DetectionSets sets(t, freiburg_sensor());
  const auto& d = sets.at({20, 20});
  EXPECT_TRUE(d.contains({30, 20}));   // vegetation is traversable: a target there is seen
  EXPECT_FALSE(d.contains({35, 20}));  // but the shrub hides the ground just behind it
  EXPECT_TRUE(d.contains({45, 20}));
  t.shrub_height = 0.0;
  DetectionSets bare(t, freiburg_sensor());
  EXPECT_TRUE(bare.at({20, 20}).contains({35, 20}));
}

TEST(DetectionSet, GrooveHiddenFromAfarVisibleFromAbove) {
  gs::testing::CorridorOptions o;
  o.length = 120;
  o.width = 30;
  o.grooves = 1;
  o.groove_width = 2;
  o.groove_depth = 2.0;
  Terrain25D t = gs::testing::corridor_with_grooves(o);
  const int g = 60 - 1;  // groove columns 59, 60
  ASSERT_LT(t.height.at(g, 15), -1.0f);
  ASSERT_LT(t.height.at(g + 1, 15), -1.0f);
  DetectionSets sets(t, freiburg_sensor());
  // From 20 cells away the groove floor lies below the sight lines grazing its rim.
  EXPECT_FALSE(sets.at({g - 20, 15}).contains({g, 15}));
  EXPECT_FALSE(sets.at({g - 20, 15}).contains({g + 1, 15}));
  EXPECT_FALSE(sets.at({g + 21, 15}).contains({g + 1, 15}));
  // From nearly above (next to the rim, or over the groove) the floor is seen.
  EXPECT_TRUE(sets.at({g - 1, 15}).contains({g, 15}));
  EXPECT_TRUE(sets.at({g, 15}).contains({g + 1, 15}));
  EXPECT_TRUE(sets.at({g + 1, 15}).contains({g + 1, 15}));
  // The walls bounding the corridor are not targets.
  EXPECT_FALSE(sets.at({g, 15}).contains({g, 0}));
}

TEST(DetectionSet, HigherTargetOrUavNeverSeesLess) {
  std::mt19937_64 rng(2024);
  for (uint64_t seed = 10; seed < 14; ++seed) {
    gs::testing::RandomTerrainOptions o;
    o.quantum = seed % 2 ? 0.05 : 0.0;
    Terrain25D t = gs::testing::random_terrain(seed, 90, 90, o);
    SensorModel base = freiburg_sensor();
    SensorModel taller = base, higher = base;
    taller.target_height += std::uniform_real_distribution<double>(0.05, 1.0)(rng);
    higher.flight_height += std::uniform_real_distribution<double>(0.05, 3.0)(rng);
    DetectionSets a(t, base), b(t, taller), c(t, higher);
    size_t grew = 0;
    for (const Cell& p : all_cells(t, 3)) {
      const auto& d = a.at(p);
      const auto &dt = b.at(p), &dh = c.at(p);
      d.for_each([&](Cell q) {
        EXPECT_TRUE(dt.contains(q));
        EXPECT_TRUE(dh.contains(q));
      });
      grew += (dt.size() > d.size()) + (dh.size() > d.size());
    }
    EXPECT_GT(grew, 0u) << "the property test must exercise occlusion";
  }
}

// ---- API --------------------------------------------------------------------------------------

TEST(DetectionSets, LibraryPairPredicateAgreesWithSets) {
  Terrain25D t = gs::testing::random_terrain(5, 60, 60, {});
  SensorModel s = freiburg_sensor();
  DetectionSets sets(t, s);
  for (const Cell& p : all_cells(t, 7)) {
    const auto& d = sets.at(p);
    for (int r = 0; r < 60; ++r)
      for (int c = 0; c < 60; ++c)
        ASSERT_EQ(d.contains({c, r}), gs::visibility::detects(t, s, p, {c, r}));
  }
}

TEST(DetectionSets, CacheIsThreadSafeAndEqualsUncached) {
  Terrain25D t = gs::testing::random_terrain(6, 100, 80, {});
  DetectionSets sets(t, freiburg_sensor());
  auto cells = all_cells(t, 2);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      // Each thread walks the cells in a different order, racing for the same slots.
      for (size_t i = 0; i < cells.size(); ++i) sets.at(cells[(i * (k + 1) * 7919) % cells.size()]);
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(sets.cached(), cells.size());
  for (const Cell& p : cells) {
    const auto& cached = sets.at(p);
    EXPECT_EQ(&cached, &sets.at(p));
    EXPECT_TRUE(cached == sets.compute(p));
  }
  DetectionSets other(t, freiburg_sensor());
  other.precompute(cells, 2);
  EXPECT_EQ(other.cached(), cells.size());
  for (const Cell& p : cells) EXPECT_TRUE(other.at(p) == sets.at(p));
}

TEST(DetectionSets, WorldPositionUsesTheContainingCell) {
  Terrain25D t = gs::testing::random_terrain(8, 50, 40, {});
  t.geo.origin_x = 1000;
  t.geo.origin_y = 2000;
  DetectionSets sets(t, freiburg_sensor());
  const double res = t.geo.resolution;
  // Anywhere inside cell (12, 7): same set as the cell.
  for (double fx : {0.01, 0.5, 0.99})
    for (double fy : {0.01, 0.5, 0.99}) {
      double x = 1000 + (12 + fx) * res, y = 2000 - (7 + fy) * res;
      EXPECT_EQ(&sets.at_position(x, y), &sets.at({12, 7}));
    }
  EXPECT_THROW(sets.at_position(999.9, 1999.0), gs::Error);
  EXPECT_THROW(sets.at({50, 0}), gs::Error);
  EXPECT_THROW(sets.at({0, -1}), gs::Error);
}

TEST(DetectionSets, MarkIndicesAndCounts) {
  Terrain25D t = gs::testing::random_terrain(9, 70, 70, {});
  DetectionSets sets(t, freiburg_sensor());
  const auto& d = sets.at({30, 35});
  gs::Grid<uint8_t> mask(70, 70, 0);
  d.mark(mask, uint8_t{1});
  size_t marked = std::count(mask.data.begin(), mask.data.end(), uint8_t{1});
  EXPECT_EQ(marked, d.size());
  auto idx = d.indices(70);
  EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
  EXPECT_EQ(idx.size(), d.size());
  for (uint32_t i : idx) EXPECT_EQ(mask.data[i], 1);
  for (int r = 0; r < 70; ++r)
    for (int c = 0; c < 70; ++c) EXPECT_EQ(mask.at(c, r) == 1, d.contains({c, r}));
  gs::Grid<uint16_t> counts(70, 70, 0);
  d.add_to(counts);
  d.add_to(counts);
  for (uint32_t i : idx) EXPECT_EQ(counts.data[i], 2);
}

TEST(DetectionSets, RejectsBadInput) {
  Terrain25D t = gs::testing::flat_terrain(10, 10);
  t.terrain = gs::Grid<Terrain>(9, 10, Terrain::free);
  EXPECT_THROW(DetectionSets(t, freiburg_sensor()), gs::Error);
  Terrain25D u = gs::testing::flat_terrain(10, 10);
  u.height.at(3, 3) = std::nanf("");
  EXPECT_THROW(DetectionSets(u, freiburg_sensor()), gs::Error);
  Terrain25D v = gs::testing::flat_terrain(10, 10);
  SensorModel s = freiburg_sensor();
  s.sensor_range = -1;
  EXPECT_THROW(DetectionSets(v, s), gs::Error);
}

}  // namespace
