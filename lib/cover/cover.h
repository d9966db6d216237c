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
// Greedy cover of one line. Only free cells (traversable: free or vegetation) need covering.
// s = the first free cell. Candidates are the line cells j ≥ s whose entry arc length is within
// s_range of cell s's, whatever their class (a UAV may hover above a wall). Candidate j's run is
// the longest stretch of line cells from s on that are each non-free, already covered by a pose
// placed earlier on this line, or in D(c_j); the candidate with the longest run wins (ties: the
// earliest along the line). Its pose is placed; s moves to the next free cell after the run not
// already covered by this line's poses; repeat until none is left. The candidate s itself is
// always in its own detection set (a UAV sees the cell below it), so every pose advances s by at
// least one cell: the walk never stalls and no free cell is left out — a cell nothing else sees
// gets a UAV straight above it.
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
#include "core/raster.h"
#include "visibility/detection.h"

namespace gs::cover {

struct CoverOptions {
  int threads = 0;  // 0 = hardware concurrency
};

struct LineCell {
  Cell cell;
  double arc = 0;  // metres along the polyline where it enters the cell
};

// The cells of `line` in order (see above). Throws gs::Error when a vertex lies outside the
// cols × rows raster or the line has no vertex; `where` prefixes the message (e.g. "step 3 line 1").
std::vector<LineCell> rasterize_line(const Polyline& line, const GeoTransform& geo, int cols,
                                     int rows, const std::string& where = "");

// The greedy cover of one rasterised line: the chosen UAV cells in the order they were placed.
std::vector<Cell> cover_line(const visibility::DetectionSets& sets,
                             const std::vector<LineCell>& cells);

// Poses covering every line of every step of `sweep`.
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
