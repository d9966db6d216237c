// The band beside a line (cover_band), what line ends and whole lines pass over between steps
// (swept_by_ends, swept_by_line), and lines continued into E beyond their ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cover/cover.h"
#include "cover/distance.h"  // cells_of
#include "testing/terrain_synthetic.h"

namespace {

using gs::Cell;
using gs::Point2;
using gs::Terrain;

gs::Terrain25D open_field() {
  auto t = gs::testing::flat_terrain(80, 80, 0.25);
  t.reachable = gs::Grid<uint8_t>(80, 80, 1);
  return t;
}

gs::Mission short_range_sensing() {
  gs::Mission m;
  m.sensor_range = 2.0;
  return m;
}

// A horizontal line across the middle of the field, cells 20..59 of row 40.
gs::Polyline middle_line(const gs::Terrain25D& t) {
  const double y = t.geo.cell_centre(0, 40).y();
  return {Point2(5.1, y), Point2(14.9, y)};
}

TEST(Band, CellsWithinTheWidthThroughFreeSpaceOnly) {
  auto t = open_field();
  // A wall just above the line: nothing beyond it is beside the line.
  gs::testing::paint_block(t, 0, 37, 79, 37, 5.0f, Terrain::wall);
  for (int c = 0; c < 80; ++c) t.reachable.at(c, 37) = 0;
  const auto cells = gs::cover::rasterize_line(middle_line(t), t.geo, 80, 80);
  const auto band = gs::cover::band_cells(cells, t, 1.0);
  ASSERT_FALSE(band.empty());
  for (const auto& b : band) {
    for (const auto& c : cells) EXPECT_FALSE(c.cell == b.cell) << "line cells are not band cells";
    EXPECT_GT(b.cell.row, 37) << "the band does not pass the wall";
    EXPECT_LE(std::abs(b.cell.row - 40), 4) << "1 m is 4 cells";
  }
  // Below the line (no wall) the band reaches 4 rows.
  bool reached = false;
  for (const auto& b : band) reached = reached || b.cell.row == 44;
  EXPECT_TRUE(reached);
  for (size_t k = 1; k < band.size(); ++k) EXPECT_LE(band[k - 1].arc, band[k].arc);
}

TEST(Band, CoverSeesTheWholeBand) {
  auto t = open_field();
  gs::visibility::DetectionSets sets(t, short_range_sensing());
  const auto cells = gs::cover::rasterize_line(middle_line(t), t.geo, 80, 80);
  gs::cover::LineCoverParameters with_band{0.25, 1.0};
  const auto poses = gs::cover::cover_line(sets, cells, with_band);
  const auto plain = gs::cover::cover_line(sets, cells, gs::cover::LineCoverParameters{0.25, 0});
  EXPECT_GT(poses.size(), plain.size()) << "a band of 1 m needs more poses than the line alone";
  const double reach = 2.0 / 0.25;  // cells beside the line are seen once: the whole range counts
  auto seen = [&](const Cell& c) {
    for (const Cell& p : poses) {
      const double dc = c.col - p.col, dr = c.row - p.row;
      if (dc * dc + dr * dr <= reach * reach + 1e-9 && sets.at(p).contains(c)) return true;
    }
    return false;
  };
  for (const auto& b : gs::cover::band_cells(cells, t, 1.0)) EXPECT_TRUE(seen(b.cell)) << b.cell.col << "," << b.cell.row;
  for (const auto& c : cells) EXPECT_TRUE(seen(c.cell));
}

// A line along row `row` from column 20 to the wall (E ends at column 59).
std::vector<gs::cover::LineCell> line_to_wall(const gs::Terrain25D& t, int row) {
  const double y = t.geo.cell_centre(0, row).y();
  return gs::cover::rasterize_line({Point2(t.geo.cell_centre(20, row).x(), y), Point2(t.geo.cell_centre(59, row).x(), y)},
                                   t.geo, 80, 80);
}

gs::Terrain25D field_with_wall() {
  auto t = open_field();
  gs::testing::paint_block(t, 60, 0, 79, 79, 5.0f, Terrain::wall);
  for (int r = 0; r < 80; ++r)
    for (int c = 60; c < 80; ++c) t.reachable.at(c, r) = 0;
  return t;
}

TEST(SweptByEnds, TheStripEachEndPassedAndNothingElse) {
  const auto t = field_with_wall();
  const auto before = line_to_wall(t, 40), after = line_to_wall(t, 44);  // moved by 1 m
  const auto swept = gs::cover::swept_by_ends(after, gs::cover::cells_of(before), t, 2.0);
  auto has = [&](int c, int r) {
    return std::find(swept.begin(), swept.end(), Cell{c, r}) != swept.end();
  };
  for (int r = 41; r <= 43; ++r) {
    EXPECT_TRUE(has(59, r)) << "the foot of the wall between the two ends, row " << r;
    EXPECT_TRUE(has(20, r)) << "the strip behind the left end, row " << r;
  }
  for (const Cell& c : swept) {
    EXPECT_TRUE(t.reachable[c]) << "only cells of E";
    EXPECT_TRUE((c.col <= 23 || c.col >= 56) && c.row >= 39 && c.row <= 45)
        << c.col << "," << c.row << ": a thin lens at each end, not the strip along the whole line";
    for (const auto& lc : after) EXPECT_FALSE(lc.cell == c) << "not the line's own cells";
  }
  EXPECT_TRUE(gs::cover::swept_by_ends(after, gs::cover::cells_of(after), t, 2.0).empty()) << "a line that did not move";
  EXPECT_TRUE(gs::cover::swept_by_ends(after, gs::cover::cells_of(before), t, 0.5).empty()) << "ends beyond the limit";
}

TEST(SweptByEnds, CoverSeesWhatTheEndsPassed) {
  const auto t = field_with_wall();
  gs::visibility::DetectionSets sets(t, short_range_sensing());
  const auto before = line_to_wall(t, 36), after = line_to_wall(t, 44);  // moved by 2 m
  const auto swept = gs::cover::swept_by_ends(after, gs::cover::cells_of(before), t, 4.0);
  ASSERT_FALSE(swept.empty());
  const auto poses = gs::cover::cover_line(sets, after, gs::cover::LineCoverParameters{0.25, 0}, swept);
  const auto plain = gs::cover::cover_line(sets, after, gs::cover::LineCoverParameters{0.25, 0});
  EXPECT_GE(poses.size(), plain.size());
  for (size_t k = 0; k < plain.size(); ++k) EXPECT_EQ(poses[k], plain[k]) << "the line's own poses come first, unchanged";
  const double reach = 2.0 / 0.25;
  for (const Cell& c : swept) {
    bool seen = false;
    for (const Cell& p : poses) {
      const double dc = c.col - p.col, dr = c.row - p.row;
      seen = seen || (dc * dc + dr * dr <= reach * reach + 1e-9 && sets.at(p).contains(c));
    }
    EXPECT_TRUE(seen) << c.col << "," << c.row;
  }
}

TEST(SweptByLine, TheStripBetweenTheTwoPositionsAndNothingElse) {
  const auto t = field_with_wall();
  const auto before = line_to_wall(t, 40), after = line_to_wall(t, 44);  // moved by 1 m
  const auto swept = gs::cover::swept_by_line(after, gs::cover::cells_of(before), t, 2.0);
  auto has = [&](int c, int r) { return std::find(swept.begin(), swept.end(), Cell{c, r}) != swept.end(); };
  for (int c = 21; c <= 59; ++c)
    for (int r = 41; r <= 43; ++r) EXPECT_TRUE(has(c, r)) << "between the lines: " << c << "," << r;
  for (const Cell& c : swept) {
    EXPECT_TRUE(t.reachable[c]) << "only cells of E";
    EXPECT_TRUE(c.row >= 39 && c.row <= 45) << c.col << "," << c.row << ": nothing ahead of or behind the strip";
    for (const auto& lc : after) EXPECT_FALSE(lc.cell == c) << "not the line's own cells";
  }
  EXPECT_TRUE(gs::cover::swept_by_line(after, gs::cover::cells_of(after), t, 2.0).empty()) << "a line that did not move";
  EXPECT_TRUE(gs::cover::swept_by_line(after, gs::cover::cells_of(before), t, 0.5).empty()) << "a move beyond the limit";
  // A line that grew: its new part, far from the old line, swept nothing.
  const auto short_before = gs::cover::rasterize_line(
      {t.geo.cell_centre(20, 40), t.geo.cell_centre(35, 40)}, t.geo, 80, 80);
  for (const Cell& c : gs::cover::swept_by_line(after, gs::cover::cells_of(short_before), t, 2.0))
    EXPECT_LE(c.col, 35 + 8) << c.col << "," << c.row << ": beside the part that was there before";
}

// A sweep of two steps, one line each, across the field from column 20 to the wall along the
// given rows.
gs::SweepPlan two_steps(const gs::Terrain25D& t, int first_row, int second_row) {
  gs::SweepPlan plan;
  for (int row : {first_row, second_row}) {
    gs::SweepStep step;
    gs::SweepLine line;
    line.points = {t.geo.cell_centre(20, row), t.geo.cell_centre(59, row)};
    step.lines.push_back(line);
    plan.steps.push_back(step);
  }
  return plan;
}

// Two steps 3 m apart with a sensor range of 2 m: poses on the old line see the first 2 m of the
// strip, poses on the new line its last 2 m, and the middle lies beyond both at the strip's ends.
// The whole-line sweep makes the step that passed the strip see all of it, except the cells within
// the cover margin of the old line, which the old line's poses saw (its barrier); without it, some
// of the strip stays unseen.
TEST(SweptByLine, CoverSweepSeesTheStripAtTheStepThatPassedIt) {
  const auto t = field_with_wall();
  gs::visibility::DetectionSets sets(t, short_range_sensing());
  const gs::SweepPlan plan = two_steps(t, 28, 40);
  gs::cover::CoverOptions options;
  options.line = gs::cover::LineCoverParameters{0.25, 0};  // margin: one cell
  const auto plain = gs::cover::cover_sweep(sets, plan, options);
  options.swept_line = 4.0;
  const auto watched = gs::cover::cover_sweep(sets, plan, options);
  EXPECT_EQ(watched.steps[0].poses.size(), plain.steps[0].poses.size()) << "nothing was swept before step 0";
  EXPECT_GT(watched.steps[1].poses.size(), plain.steps[1].poses.size());
  for (size_t k = 0; k < plain.steps[1].poses.size(); ++k)
    EXPECT_EQ(watched.steps[1].poses[k].position, plain.steps[1].poses[k].position) << "the line's own poses first";
  const double reach = 2.0 / 0.25;
  auto seen_at = [&](const gs::PoseSet& poses, size_t step, const Cell& c) {
    for (const auto& p : poses.steps[step].poses) {
      const Cell at = t.geo.cell_of(p.position.x, p.position.y);
      const double dc = c.col - at.col, dr = c.row - at.row;
      if (dc * dc + dr * dr <= reach * reach + 1e-9 && sets.at(at).contains(c)) return true;
    }
    return false;
  };
  size_t unseen_before = 0, only_before = 0;
  for (int c = 21; c <= 58; ++c)
    for (int r = 29; r <= 39; ++r) {
      const Cell x{c, r};
      if (r == 29) {
        EXPECT_TRUE(seen_at(watched, 0, x) || seen_at(watched, 1, x)) << c << "," << r;
      } else {
        EXPECT_TRUE(seen_at(watched, 1, x)) << c << "," << r << ": farther than the margin from the old line";
      }
      unseen_before += !seen_at(plain, 0, x) && !seen_at(plain, 1, x);
      only_before += r > 29 && seen_at(plain, 0, x) && !seen_at(plain, 1, x);
    }
  EXPECT_GT(unseen_before, 0u) << "the test needs cells no step's own poses see";
  EXPECT_GT(only_before, 0u) << "the test needs cells only the old line's poses see";
}

// Cells of E that no line passes (here: everything beyond the two lines' ends and beyond their
// reach) are seen once each, at the last step whose lines pass closest; nothing is left unseen.
TEST(UnseenCells, EveryCellOfEIsSeenOnceAtTheStepThatPassesClosest) {
  const auto t = field_with_wall();
  gs::visibility::DetectionSets sets(t, short_range_sensing());
  const gs::SweepPlan plan = two_steps(t, 28, 40);
  gs::cover::CoverOptions options;
  options.line = gs::cover::LineCoverParameters{0.25, 0};
  const auto plain = gs::cover::cover_sweep(sets, plan, options);
  options.unseen_cells = true;
  const auto all = gs::cover::cover_sweep(sets, plan, options);
  auto counts = gs::cover::coverage_counts(sets, plain);
  size_t unseen_before = 0;
  for (int r = 0; r < 80; ++r)
    for (int c = 0; c < 80; ++c) unseen_before += t.reachable.at(c, r) && counts.at(c, r) == 0;
  EXPECT_GT(unseen_before, 0u);
  counts = gs::cover::coverage_counts(sets, all);
  for (int r = 0; r < 80; ++r)
    for (int c = 0; c < 80; ++c)
      if (t.reachable.at(c, r)) {
        EXPECT_GT(counts.at(c, r), 0) << c << "," << r;
      }
  // (10, 34) lies as far from either line: the later step sees it.
  const double reach = 2.0 / 0.25;
  bool seen_late = false;
  for (const auto& p : all.steps[1].poses) {
    const Cell at = t.geo.cell_of(p.position.x, p.position.y);
    const double dc = 10 - at.col, dr = 34 - at.row;
    seen_late = seen_late || (dc * dc + dr * dr <= reach * reach + 1e-9 && sets.at(at).contains(Cell{10, 34}));
  }
  EXPECT_TRUE(seen_late);
  for (size_t k = 0; k < plain.steps[1].poses.size(); ++k)
    EXPECT_EQ(all.steps[1].poses[k].position, plain.steps[1].poses[k].position) << "the lines' own poses first";
}

// The exemption of part 3 asks that a cell beside the old line stay in view of a UAV that drifts
// off its pose. On open ground it does; a pit in a 7 m canopy is seen from the cell beside it (no
// cell between them) but not from two cells away (the canopy cell between hides it).
TEST(SeenDespiteDrift, OpenGroundYesAPitSeenOnlyFromBesideItNo) {
  auto t = open_field();
  gs::testing::paint_block(t, 30, 30, 50, 50, 7.0f, Terrain::free);
  gs::testing::paint_block(t, 40, 40, 40, 40, 0.0f, Terrain::free);
  gs::visibility::DetectionSets sets(t, short_range_sensing());
  const Cell pit{40, 40}, beside{40, 41};
  ASSERT_TRUE(sets.at(beside).contains(pit));
  ASSERT_FALSE(sets.at(Cell{40, 42}).contains(pit));
  EXPECT_FALSE(gs::cover::seen_despite_drift(sets, beside, pit, 1));
  EXPECT_TRUE(gs::cover::seen_despite_drift(sets, Cell{20, 22}, Cell{20, 20}, 1)) << "open ground";
  EXPECT_TRUE(gs::cover::seen_despite_drift(sets, Cell{20, 22}, Cell{20, 20}, 3));
  // Drifted beyond the range: 7 cells away, 2 more is past the 8-cell range.
  ASSERT_TRUE(sets.at(Cell{20, 27}).contains(Cell{20, 20}));
  EXPECT_FALSE(gs::cover::seen_despite_drift(sets, Cell{20, 27}, Cell{20, 20}, 2));
  // Drifted cells outside the raster or outside E are skipped: at the raster's corner, with the
  // cells above and left of it out of the raster, and E cut off below and right of it.
  for (int r = 0; r < 80; ++r)
    for (int c = 0; c < 80; ++c) t.reachable.at(c, r) = c <= 1 && r <= 1;
  gs::visibility::DetectionSets corner(t, short_range_sensing());
  EXPECT_TRUE(gs::cover::seen_despite_drift(corner, Cell{0, 0}, Cell{1, 1}, 2));
}

TEST(Extension, ContinuesIntoEUntilItsEdgeAndNoFurther) {
  auto t = open_field();
  // E ends 3 cells right of the line's end (column 62 and beyond are not in E).
  for (int r = 0; r < 80; ++r)
    for (int c = 62; c < 80; ++c) t.reachable.at(c, r) = 0;
  const auto line = middle_line(t);
  const auto cells = gs::cover::rasterize_line(line, t.geo, 80, 80);
  const auto longer = gs::cover::extend_into_free_space(cells, line, t, 5.0);
  EXPECT_EQ(longer.front().cell.col, cells.front().cell.col - 20) << "5 m to the left, all in E";
  EXPECT_EQ(longer.back().cell.col, 61) << "stops at the last cell of E";
  for (size_t k = 1; k < longer.size(); ++k) EXPECT_LE(longer[k - 1].arc, longer[k].arc);
  EXPECT_EQ(gs::cover::extend_into_free_space(cells, line, t, 0).size(), cells.size());
}

}  // namespace
