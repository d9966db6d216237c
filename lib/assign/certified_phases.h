#pragma once
// Departure phases that the transition certificate accepts (docs/certificate.md): gs-assign's
// phases (make before break, neighbours that must not part) are a guess at a safe order; the
// certificate decides. Where it finds a leak, the wave that leaks is split, guided by what the
// failure names, until the transition is certified or the tries run out.
#include <optional>
#include <vector>

#include "certify/certificate.h"

namespace gs::assign {

// Departure phases renumbered 0, 1, .. in the same order (an empty wave is no wave), kFreePhase
// kept.
std::vector<int> compact_phases(std::vector<int> phases);

struct PhaseRepair {
  std::vector<int> phases;                          // the phases to fly (the input when none certifies)
  std::optional<certify::TransitionFailure> failure;  // of those phases; nullopt: certified
  bool repaired = false;                            // certified with phases other than the input
};

// Tries `phases` for the transition of the UAVs from `from` to `to` (step `step`) and, when it
// fails, splits the leaking wave: each UAV the failure names alone after the rest of its wave or
// before it; the UAVs that see the leaked cell from where they are leaving last, those that will
// see it from where they go arriving first; or the whole wave one UAV at a time (nearest to the
// leak first, or last). The split that certifies wins; otherwise the one with the fewest leaked
// cells is split further, at most `rounds` times. Where that finds nothing, the search starts
// again with the same splits guided by the failure's door added (after a large flood the
// lowest-index cell lost can be anywhere) and the two movers nearest the door alone: a
// transition the first search certifies is repaired exactly as by it.
PhaseRepair certified_phases(certify::Certifier& certifier, const std::vector<Point2>& from,
                             const std::vector<Point2>& to, std::vector<int> phases, int step, int rounds = 6);

// Where no order of departures closes a leak, a UAV that has no pose in this step (`idle`) can:
// it flies, in a wave of its own before every other, to hover above the door the failure names
// (TransitionFailure::door), or where one of the UAVs it names leaves from, or (a UAV in the cover
// now) stays where it is, whichever leaks least, and holds the way shut while the others move. The
// last is what a UAV about to fly ahead needs when its own footprint is the way shut: a free UAV
// leaves as the step starts, before the UAVs that take over its part have arrived, so it holds
// for this step and flies ahead from the next. Guards are added one at a time, each followed by
// certified_phases(): of the four idle UAVs nearest to the door, the one (and place) that leaks
// least, for as long as each lowers the leaked cells (each pair of UAV and place is checked once
// with the phases planned, and only the three that leak least are searched for splits); a guard that does not is not kept. A guard
// that is free now (not in the certifier's cover) does not fly in first: its free flight goes to
// its place instead (Certifier::relocate), and it hovers there from the start of the step
// (`relocated`; `from` has it there). `to` and the phases of the result are those to fly;
// `guards` the UAVs sent, in order. Once certified, the waves are merged where the certificate
// allows (merged_waves).
struct GuardedRepair {
  PhaseRepair phases;
  std::vector<Point2> from, to;
  std::vector<size_t> guards;
  std::vector<size_t> relocated;
  bool merged = false;  // merged_waves changed the phases
};
// Departure phases with fewer waves that the certificate still accepts: wave w + 1 joins wave w
// wherever the transition stays certified, from the first wave on (`phases` must be certified;
// kFreePhase is kept). Gs-assign's make-before-break phases and the repair's splits are guesses at
// a safe order; each wave merged is one arrival less that the others wait for.
std::vector<int> merged_waves(certify::Certifier& certifier, const std::vector<Point2>& to, std::vector<int> phases,
                              int step);

GuardedRepair certified_with_guards(certify::Certifier& certifier, const std::vector<Point2>& from,
                                    const std::vector<Point2>& to, const std::vector<int>& phases,
                                    const std::vector<char>& idle, int step);

}  // namespace gs::assign
