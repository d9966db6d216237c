#pragma once
// The discrete invariant gs-cover holds, and the repair that holds it (docs/cover.md, "The
// invariant, and two covers").
//
// The sweep's cleared region on the raster. B(t) is the set of cells of E that the lines of step t
// pass through (every line, guards and zero-length ones included, continued into E at its ends as
// the cover continues them); C(t) ⊆ B(t) are the lines' own cells, without the continuations.
// N_t(x): x lies within `advance_cells` 8-neighbour steps of C(t) (through E). S(t), the cells the
// sweep has cleared by step t:
//     S(0) = C(0)
//     S(t) = C(t) ∪ A(t) ∪ P(t), where A(t) are the cells of E − B(t) with N_t and N_{t−1}
//            (between the old and the new lines) 4-connected through such cells to a cell of
//            S(t − 1) − B(t), and P(t) every part of E − B(t) − S(t − 1) − A(t), 4-connected and
//            no larger than `pocket_cells`, next to A(t)
// and S(T − 1) = E at the last step (the lines have closed). The lines of a step cut E into the
// parts ahead of them and behind them; what the lines passed over since the step before is joined
// to the part behind, and so is a pocket of E outside the sweep's polygon once the lines have
// passed its mouth (cleared with the region it opens on). The distance bound keeps a way around
// the lines (E joins what the polygon separates) from joining what lies ahead: the cells beside
// such a way are doors below. A larger part stays ahead. 4-connectivity keeps a line that meets a
// wall corner to corner from joining the two sides (the contamination model is 8-connected and
// still sees that gap, as a door). The continuations separate but do not join S: a continuation
// past a line's bend may stick out into what lies ahead. S only grows.
//
// The ideal state. With R(t) = ∪ rest(p) over the poses p of step t (what a UAV hovering at p
// within the protocol's tolerance sees whatever it does; certify/certificate.h), the contaminated
// cells of the discrete model are K(−1) = E, K(t) = reach(K(t − 1) − R(t), E − R(t)) — the
// certificate's ideal state with the idle UAVs left out (they can only clear more).
//
// The invariant: K(t) ∩ S(t) = ∅ at every step, so K(T − 1) = ∅: the discrete plan clears all of E.
// The repair: where step t's poses leave K(t) ∩ S(t) ≠ ∅, the doors
//     D(t) = { x ∈ K(t) ∩ S(t) : x ∈ K(t − 1), or x has an 8-neighbour in K(t) − S(t) }
// are seen by more poses (set cover, cover/set_cover.h). One round suffices: on the way of any contamination
// into S(t) the first cell in S(t) is a door, and poses added only shrink K(t). The repair is
// checked anyway, and a failure is an error that names the step and the cell.
#include <cstdint>
#include <limits>
#include <vector>

#include "core/formats.h"
#include "core/progress.h"
#include "core/raster.h"
#include "cover/set_cover.h"
#include "visibility/detection.h"

namespace gs::cover {

inline constexpr int32_t kNeverCleared = std::numeric_limits<int32_t>::max();

// The first step at which each cell is in S (see above), kNeverCleared for cells outside E.
// `barrier[t]` are the line cells of step t (cells outside E are ignored).
struct ClearedParameters {
  int advance_cells = 0;    // how far (8-neighbour steps) the lines may pass over in one step
  size_t pocket_cells = 0;  // the largest pocket joined to the cleared region at once (cells)
};

Grid<int32_t> first_cleared_step(const Terrain25D& terrain, const std::vector<std::vector<Cell>>& barrier,
                                 const std::vector<std::vector<Cell>>& core, const ClearedParameters& parameters);

// What the repair did at one step.
struct RepairStep {
  size_t doors = 0;  // |D(t)| before the repair
  size_t poses = 0;  // poses it added
};

// Adds to `poses[t]` (cells, in the order placed) what each step needs to hold the invariant, one
// step after the other; `candidates[t]` are further cells a repair pose may take (the line cells of
// the step; the doors themselves always are). `tolerance` is the protocol's (metres). Throws
// gs::Error naming the step and cell if a step cannot be repaired. The doors are covered by
// `set_cover` (cover/set_cover.h), each step's outcome added to `tally` when given.
std::vector<RepairStep> hold_invariant(const visibility::DetectionSets& sets, const Grid<int32_t>& cleared,
                                       const std::vector<std::vector<Cell>>& candidates,
                                       std::vector<std::vector<Cell>>& poses, double tolerance,
                                       const ProgressSink& progress = {}, const SetCoverSettings& set_cover = {},
                                       SetCoverTally* tally = nullptr);

// |K(T − 1)|: the cells of E the discrete plan of `poses` leaves contaminated at its last step
// (computed like hold_invariant, incrementally).
size_t cells_left(const visibility::DetectionSets& sets, const std::vector<std::vector<Cell>>& poses, double tolerance);

// K(t) for every step of `poses` (see above), as the number of cells of K(t) ∩ S(t) and of K(t):
// what a test checks the invariant with, independently of the repair's bookkeeping.
struct IdealStep {
  size_t leaked = 0;        // |K(t) ∩ S(t)|
  size_t contaminated = 0;  // |K(t)|
};
std::vector<IdealStep> ideal_states(const visibility::DetectionSets& sets, const Grid<int32_t>& cleared,
                                    const std::vector<std::vector<Cell>>& poses, double tolerance);

}  // namespace gs::cover
