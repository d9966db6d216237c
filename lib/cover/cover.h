#pragma once
// gs-cover: place UAV poses so that their detection sets cover every sweep line (DESIGN §5).
//
// Line cells. A sweep line (a polyline in world metres) is rasterised into the sequence of raster
// cells it passes through, in order from its first vertex: an exact grid traversal of each segment
// (Amanatides & Woo) in the continuous cell coordinates of GeoTransform::cell_of, so a point on a
// cell boundary belongs to the same cell as cell_of says. Where a segment passes exactly through a
// cell corner, the cell across the column boundary is taken before the one across the row
// boundary, so consecutive line cells always share an edge (a target moving 8-connected cannot slip
// diagonally between two of them). Consecutive repeats are dropped (a vertex shared by two
// segments); a line that comes back to a cell later lists it again. Each cell records the arc
// length along the polyline at which the line enters it (0 for the first). Every vertex must lie
// inside the raster, otherwise gs::Error names the step, line, vertex and raster extent.
//
// Greedy cover of one line, in two parts. (1) The line: what must be seen are its free cells
// (traversable: free or vegetation), in order along it. "c sees x": x ∈ D(c) and x within
// s_range − margin of c. s = the first need not yet seen. Candidates: the line cells whose arc
// length lies from cell s's to s_range after it, whatever their class (a UAV may hover above a
// wall), then the cell of s itself. A candidate's run is the longest stretch of needs from s on
// that are each already seen by a pose placed earlier on this line or seen by it; the longest run
// wins (ties: the earliest candidate). Its pose is placed; s moves to the next need it and the
// earlier poses leave unseen; repeat until none is left. Cell s sees itself, so every pose
// advances s: the walk never stalls and nothing is left out — a cell nothing else sees (the bottom
// of a groove) gets a UAV straight above it. (2) The cells beside the line — the band
// (LineCoverParameters::band) and what the line's ends passed over since the previous step
// (swept_by_ends) — that part 1 leaves unseen, by set cover (cover/set_cover.h: the fewest poses,
// searched from the greedy cover, which each round places the candidate — a line cell, or one of
// those cells itself — that sees most of what is left). They need
// to be seen once, not to hold a barrier, so the whole s_range counts for them. That is where
// 2.5D costs UAVs: a wall foot or a groove the line's own poses cannot look into needs poses of
// its own. (3) Once every step has its poses: what each whole line passed over since the step
// before (swept_by_line) and the step's poses leave unseen, again by set cover at full
// s_range, added to the step after the poses of parts 1 and 2; cells within the cover margin of the
// old line that a pose of the step before saw with the margin to spare (seen_despite_drift) are
// exempt. A cell the line passes between two steps
// was contaminated (or may be again: a footprint ahead of the line can lose it before the line
// arrives); unseen once the line has passed, it stays contaminated behind the line, walled in by
// footprints, and floods the cleared side as soon as they move on (Freiburg, step 32: a pocket
// 3 m behind a line moving 1 m per step; step 111: a cell seen by the step before, lost during
// the transfer). Cells that close to the old line were its barrier, seen with the margin to
// spare, and stay behind the moving line: demanding them again costs a UAV at every corner of
// the corridors, for nothing. Not so a cell that the old pose saw only from nearly straight above
// (a path under trees, a groove): it drops out of view as soon as that UAV moves off, before the
// new line arrives, is recontaminated from ahead and floods the cleared side (Freiburg, step 467:
// two such cells 0.4 m from the old line). (4) Every cell of E that no pose of any step sees then (cells no line
// passes: between the simplified polygon's edge and the real wall, beside a bridge) is seen once,
// at the last step whose lines pass closest to it (Euclidean distance to the line cells; ties
// within half a cell go to the later step), by the same set cover. Cost: the unseen cells times
// all line cells of all steps, which is small as long as the sweep covers the map.
//
// (5) The invariant (cover/invariant.h): what the lines have cleared stays clear in the discrete
// model; a step that would let contamination back behind its lines gets poses at the doors.
// Two covers (CoverOptions::choose, the pipeline's): parts 1–4, and part 1 (without the ends) with
// part 5 alone, each with greedy set covers and, in exact mode, again with exact ones ("-exact";
// left out where they place the same poses); all go into the poses file, and gs-assign keeps the
// one the certificate prefers (docs/cover.md, "The invariant, and two covers", "Exact set cover").
//
// Zero-length lines. A line whose vertices all coincide (a half that has shrunk into a corner
// between two reached edges, or a line about to grow from a boundary point) has an empty gap
// behind it and costs 0 UAVs (DESIGN §4): it gets no pose when its step has a line of positive
// length. Covering it would cost a UAV for nothing and, worse, lets the assignment pull a UAV off
// a real line to that point while a distant idle UAV flies in to replace it, leaving the line open
// for the whole transfer (the corridor plan failed verification this way). A step whose lines all
// have zero length (L(1), the root) keeps their poses, so the team gathers at the root.
//
// Poses. A pose is at the centre of its cell, z = h(cell) + h_r, Pose::line = the line's index in
// its step. P(t) is the union over the lines of step t in line order; a cell already chosen by an
// earlier line of the same step is not added twice (one UAV serves both). team_size = max |P(t)|.
// Steps are independent and computed in parallel; the result does not depend on the thread count.
#include "core/formats.h"
#include "core/mission.h"
#include "core/progress.h"
#include "core/raster.h"
#include "cover/set_cover.h"
#include "visibility/detection.h"

namespace gs::cover {

// How one line is covered (see "Greedy cover" above). All zero: the line's cells only, each seen
// anywhere within s_range.
struct LineCoverParameters {
  // A pose covers a cell only within s_range − margin (metres): neighbouring footprints overlap
  // by 2 × margin, so the barrier survives the UAVs' small moves between steps and the grid's
  // rounding at the rim of a footprint.
  double margin = 0;
  // Half-width of the band beside the line that must be seen too (metres; cells of E within that
  // distance of the line, measured through E). The lines move by at most δ per step, so with
  // band = δ / 2 every point the line passes over between two steps is seen at one of them —
  // including what the line's own cells leave out: pockets at the foot of a wall, grooves. Off
  // in the pipeline by default: on Freiburg it takes 78 UAVs instead of 26, since every cell
  // beside a line that the line cannot see needs a pose of its own.
  double band = 0;
};

struct CoverOptions {
  int threads = 0;  // 0 = hardware concurrency
  LineCoverParameters line;
  double extension = 0;  // metres a line is continued into E beyond its ends (extend_into_free_space)
  // Also see what each line end passed over since the previous step (swept_by_ends), searched up
  // to this many metres from the end (0: off).
  double swept_ends = 0;
  // Also see, at each step, what each whole line passed over since the previous step
  // (swept_by_line, part 3 above), searched up to this many metres from the line (0: off).
  double swept_line = 0;
  // Also see, once, every cell of E that no pose sees otherwise, at the last step whose lines pass
  // closest to it (part 4 above).
  bool unseen_cells = false;
  // Hold the discrete invariant (cover/invariant.h): poses where contamination would get back
  // behind the lines in the discrete model.
  bool invariant = false;
  double line_advance = 0;  // metres the lines move at most from one step to the next (δ)
  // Place the poses two ways, with the passes above (invariant off) and with the line cover and
  // the invariant alone (each also with exact set covers, unless set_cover says greedy), and keep
  // the one with fewest UAVs among those whose discrete plan clears E; ties and doubt go to the
  // invariant, greedy before exact (see "Two covers" above).
  bool choose = false;
  // How the set covers (the cells beside the lines, what they passed over, the cells no pose sees,
  // the doors) are solved: exactly within a node limit, from the greedy start (the default), or
  // greedy alone (the rule of older versions, for comparison).
  SetCoverSettings set_cover;
  // Told how far the cover has got (steps of each pass; core/progress.h); no effect on the poses.
  ProgressSink progress;
};

// The options the pipeline uses: margin = mission.cover_margin, band = mission.cover_band,
// swept_ends = swept_line = 2δ (mission.delta()),
// extension = epsilon + one cell (Douglas–Peucker moves the boundary by at most epsilon;
// a longer extension, s_range, broke town's guarantee: it ran lines along walls and past bridge
// ends and changed the assignment for the worse).
CoverOptions with_mission(CoverOptions options, const Mission& mission, double resolution);

struct LineCell {
  Cell cell;
  double arc = 0;  // metres along the polyline where it enters the cell
};

// The cells of `line` in order (see above). Throws gs::Error when a vertex lies outside the
// cols × rows raster or the line has no vertex; `where` prefixes the message (e.g. "step 3 line 1").
std::vector<LineCell> rasterize_line(const Polyline& line, const GeoTransform& geo, int cols,
                                     int rows, const std::string& where = "");

// The line continued beyond both ends along its end segments while the cells are in E (the
// polygon the sweep ran on is a simplification of E's boundary: where it cuts off a pocket of E,
// a line ending on it would leave a door into the pocket), at most `max_metres` each way.
std::vector<LineCell> extend_into_free_space(const std::vector<LineCell>& cells, const Polyline& line,
                                             const Terrain25D& terrain, double max_metres);

// The cells of E within `width` metres of the line (through E, 8-neighbour steps), not on it, each
// with the arc length of the line cell it is nearest to; sorted by that arc length.
std::vector<LineCell> band_cells(const std::vector<LineCell>& cells, const Terrain25D& terrain, double width);

// What the whole line passed over since the previous step: with b(x) the cell of `cells` nearest
// to x through E and a(b) the distance through E from b to `previous` (every line cell of the step
// before), the cells x of E with d(x, b(x)) + d(x, previous) <= a(b(x)) + 2 cells — the strip
// between the two positions of the line, one-sided (nothing ahead of the new line or behind the
// old one beyond the 2-cell slack). Line cells that did not move, or moved farther than `limit`
// metres (a part that is new after a split), sweep nothing.
// `from_old`, when given, receives each returned cell's distance through E to `previous`.
std::vector<Cell> swept_by_line(const std::vector<LineCell>& cells, const std::vector<Cell>& previous,
                                const Terrain25D& terrain, double limit, std::vector<double>* from_old = nullptr);

// Whether `c` stays in view of a UAV that drifts `drift` cells from `from` in any of the eight
// grid directions (diagonals rounded to whole cells), each drifted cell within the full sensor
// range of `c` and seeing it (visibility::detects). Drifted cells outside the raster or outside E
// are skipped: no UAV holding a line goes there. On open ground a cell well inside the range
// passes; a pit among taller cells, seen only from nearly overhead, fails. The drift the cover uses
// is the cover margin, rounded down to whole cells (at least one).
bool seen_despite_drift(const visibility::DetectionSets& sets, const Cell& from, const Cell& c, int drift);

// What the ends of a line passed over since the previous step. Between two steps a line's end
// slides along a wall by up to δ, and the strip of wall foot it passes is where no footprint
// centred on the line reaches: a pocket never seen there stays contaminated on the cleared side
// and floods it as soon as the UAVs move on (Freiburg, the foot of every slanted wall). For each
// end e1 of `cells`, e0 = the nearest cell of `previous` (every line cell of the step before); the
// cells x of E with d(x, e0) + d(x, e1) <= d(e0, e1) + 2 cells, distances through E (8-neighbour
// steps) — the thin lens between the two positions of the end, wall foot included. Nothing when
// e1 lies on the previous lines or e0 is more than `limit` metres away through E.
std::vector<Cell> swept_by_ends(const std::vector<LineCell>& cells, const std::vector<Cell>& previous,
                                const Terrain25D& terrain, double limit);

// The cover of one rasterised line: the chosen UAV cells in the order they were placed.
// `also` are further cells that must be seen (swept_by_ends), covered like the band, by the set
// cover `set_cover` (its outcome added to `tally` when given).
// `line_poses`, when given, receives how many of the returned cells part 1 (the line itself) placed:
// they come first, the cells beside it after.
std::vector<Cell> cover_line(const visibility::DetectionSets& sets, const std::vector<LineCell>& cells,
                             const LineCoverParameters& parameters, const std::vector<Cell>& also = {},
                             size_t* line_poses = nullptr, const SetCoverSettings& set_cover = {},
                             SetCoverTally* tally = nullptr);
std::vector<Cell> cover_line(const visibility::DetectionSets& sets, const std::vector<LineCell>& cells);

// Poses covering every line of every step of `sweep`, with with_mission(options, mission).
PoseSet cover_sweep(const Terrain25D& terrain, const SweepPlan& sweep, const Mission& mission,
                    const CoverOptions& options = {});
// The same with detection sets the caller keeps (and may reuse, e.g. for coverage_counts).
PoseSet cover_sweep(const visibility::DetectionSets& sets, const SweepPlan& sweep,
                    const CoverOptions& options = {});

// For every cell, how many poses see it, summed over all steps (saturating at 65535). A pose
// stands for the cell containing its (x, y); a pose outside the raster is an error.
Grid<uint16_t> coverage_counts(const Terrain25D& terrain, const PoseSet& poses,
                               const Mission& mission);
Grid<uint16_t> coverage_counts(const visibility::DetectionSets& sets, const PoseSet& poses);

}  // namespace gs::cover
