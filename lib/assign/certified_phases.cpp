#include "assign/certified_phases.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/motion.h"

namespace gs::assign {
namespace {

// Phases renumbered 0, 1, .. in the same order (an empty wave is no wave); `free` marks the UAVs
// that stay free (kFreePhase) whatever their number.
std::vector<int> compact(std::vector<int> phases, const std::vector<char>& free) {
  std::vector<int> used;
  for (size_t i = 0; i < phases.size(); ++i)
    if (!free[i]) used.push_back(phases[i]);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (size_t i = 0; i < phases.size(); ++i)
    phases[i] = free[i] ? kFreePhase
                        : static_cast<int>(std::lower_bound(used.begin(), used.end(), phases[i]) - used.begin());
  return phases;
}

// Idle UAVs tried as the next guard, nearest to the door first.
constexpr size_t kGuardCandidates = 4;
// Of the (guard, place) pairs of the wider search, those whose phases are searched for splits.
constexpr size_t kSplitPairs = 3;

std::vector<char> free_of(const std::vector<int>& phases) {
  std::vector<char> free(phases.size());
  for (size_t i = 0; i < phases.size(); ++i) free[i] = phases[i] == kFreePhase;
  return free;
}

}  // namespace

std::vector<int> compact_phases(std::vector<int> phases) {
  const std::vector<char> free = free_of(phases);
  return compact(std::move(phases), free);
}

namespace {

double distance_to_leg(const Point2& p, const Point2& a, const Point2& b) {
  return distance_from_reference(p.x(), p.y(), a.x(), a.y(), b.x(), b.y());  // core/motion.h
}

// The splits guided by one cell of the failure: the movers that see it from where they are leave
// last, once the others have arrived; those that will see it from where they go arrive first; or
// the whole wave one UAV at a time, ordered by distance to it (nearest first, or last).
template <typename Compact>
void add_splits(const certify::Certifier& certifier, const std::vector<int>& base, int wave,
                const std::vector<size_t>& movers, Cell cell, const Point2& position, const std::vector<Point2>& from,
                const std::vector<Point2>& to, Compact&& compact, std::vector<std::vector<int>>& out) {
  const size_t n = base.size();
  std::vector<int> keep = base, bring = base;
  bool any_keep = false, any_bring = false;
  for (size_t i : movers) {
    if (certifier.sees_now(i, cell)) {
      keep[i] = wave + 1;
      any_keep = true;
    }
    if (certifier.sees_after(i, cell)) {
      bring[i] = wave - 1;
      any_bring = true;
    }
  }
  if (any_keep) out.push_back(compact(keep));
  if (any_bring) out.push_back(compact(bring));
  if (any_keep && any_bring) {
    std::vector<int> both = keep;
    for (size_t i : movers)
      if (bring[i] != base[i]) both[i] = wave - 1;
    out.push_back(compact(both));
  }
  std::vector<size_t> order = movers;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const double da = distance_to_leg(position, from[a], to[a]), db = distance_to_leg(position, from[b], to[b]);
    return da != db ? da < db : a < b;
  });
  for (bool nearest_first : {true, false}) {
    std::vector<int> seq(n);
    for (size_t i = 0; i < n; ++i) seq[i] = base[i] * static_cast<int>(movers.size() + 1);
    for (size_t k = 0; k < order.size(); ++k) {
      const size_t rank = nearest_first ? k : order.size() - 1 - k;
      seq[order[k]] = wave * static_cast<int>(movers.size() + 1) + static_cast<int>(rank) -
                      static_cast<int>(movers.size() / 2);
    }
    out.push_back(compact(seq));
  }
}

// The splits of the wave that `f` names, as phase vectors (phases scaled by 2 first, so that a new
// wave fits between two old ones; compact() renumbers).
std::vector<std::vector<int>> splits(const certify::Certifier& certifier, const std::vector<int>& phases,
                                     const certify::TransitionFailure& f, const std::vector<Point2>& from,
                                     const std::vector<Point2>& to, bool by_door) {
  const size_t n = phases.size();
  const std::vector<char> free = free_of(phases);
  auto compact = [&](std::vector<int> p) { return gs::assign::compact(std::move(p), free); };
  std::vector<int> base(n);
  for (size_t i = 0; i < n; ++i) base[i] = 2 * phases[i] + 1;
  const int wave = 2 * f.wave + 1;
  std::vector<size_t> movers;
  for (size_t i = 0; i < n; ++i)
    if (!free[i] && phases[i] == f.wave && from[i] != to[i]) movers.push_back(i);
  std::vector<std::vector<int>> out;
  if (movers.size() < 2) return out;
  auto alone = [&](size_t u) {
    std::vector<int> after = base, before = base;
    after[u] = wave + 1;   // alone, once the rest of its wave has arrived
    before[u] = wave - 1;  // alone, before the rest of its wave leaves
    out.push_back(compact(after));
    out.push_back(compact(before));
  };
  for (int u : f.uavs) alone(static_cast<size_t>(u));
  add_splits(certifier, base, wave, movers, f.cell, f.position, from, to, compact, out);
  if (!by_door) return out;
  // The same guided by the door, where the contamination got in: after a large flood the first
  // leaked cell (the lowest row-major index) can lie anywhere in what was lost, far from every
  // UAV, while the door is where another order of departures can keep the way shut. The two
  // movers nearest the door go alone too.
  if (!(f.door == f.cell)) add_splits(certifier, base, wave, movers, f.door, f.door_position, from, to, compact, out);
  std::vector<size_t> near_door = movers;
  std::sort(near_door.begin(), near_door.end(), [&](size_t a, size_t b) {
    const double da = distance_to_leg(f.door_position, from[a], to[a]), db = distance_to_leg(f.door_position, from[b], to[b]);
    return da != db ? da < db : a < b;
  });
  for (size_t k = 0; k < std::min<size_t>(2, near_door.size()); ++k)
    if (std::find(f.uavs.begin(), f.uavs.end(), static_cast<int>(near_door[k])) == f.uavs.end()) alone(near_door[k]);
  return out;
}

}  // namespace

PhaseRepair certified_phases(certify::Certifier& certifier, const std::vector<Point2>& from,
                             const std::vector<Point2>& to, std::vector<int> phases, int step, int rounds) {
  PhaseRepair r;
  r.phases = phases;
  r.failure = certifier.check(to, phases, step);
  // Two searches: the splits guided by the leaked cell, then, if they find nothing, all of them
  // with those guided by the door from the start again (the search is greedy: on its own the
  // larger set could lead it away from an order the first one finds).
  for (bool by_door : {false, true}) {
    std::vector<int> current = phases;
    std::optional<certify::TransitionFailure> failure = r.failure;
    for (int round = 0; round < rounds && failure; ++round) {
      std::optional<std::vector<int>> best;
      std::optional<certify::TransitionFailure> best_failure;
      for (const std::vector<int>& candidate : splits(certifier, current, *failure, from, to, by_door)) {
        std::optional<certify::TransitionFailure> g = certifier.check(to, candidate, step);
        if (!g) {
          r.phases = candidate;
          r.failure.reset();
          r.repaired = true;
          return r;
        }
        if (!best_failure || g->cells < best_failure->cells) {
          best = candidate;
          best_failure = g;
        }
      }
      if (!best || best_failure->cells >= failure->cells) break;
      current = *best;
      failure = best_failure;
    }
  }
  return r;
}

std::vector<int> merged_waves(certify::Certifier& certifier, const std::vector<Point2>& to, std::vector<int> phases,
                              int step) {
  auto top = [&] {
    int p = 0;
    for (int q : phases) p = std::max(p, q);
    return p;
  };
  for (int wave = 0; wave < top();) {
    std::vector<int> merged = phases;
    for (int& p : merged)
      if (p > wave) --p;  // wave + 1 joins `wave`, the later ones move down (kFreePhase stays)
    if (!certifier.check(to, merged, step)) phases = std::move(merged);
    else ++wave;
  }
  return phases;
}

namespace {

size_t leaked_cells(const PhaseRepair& p) { return p.failure ? p.failure->cells : 0; }

// Guards added one at a time (see the header), each the best of the `candidates` idle UAVs nearest
// to the door; `hold`: a UAV in the cover may also guard where it is. `unguarded` is the repair
// without guards. The certifier keeps the relocations of the guards it returns.
GuardedRepair guard_search(certify::Certifier& certifier, const std::vector<Point2>& from_in,
                           const std::vector<Point2>& to, const std::vector<int>& phases,
                           const std::vector<char>& idle, int step, const PhaseRepair& unguarded,
                           size_t candidates, bool hold) {
  GuardedRepair r;
  r.to = to;
  r.from = from_in;
  const std::vector<Point2>& from = r.from;
  r.phases = unguarded;
  std::vector<int> planned = phases;  // the phases before repair, guards in front
  std::vector<char> free = idle;
  while (r.phases.failure) {
    const certify::TransitionFailure& f = *r.phases.failure;
    // Where to hover: above the door, or where a UAV the failure names leaves from (the guard
    // keeps its footprint while it flies), or, for a UAV in the cover now, where it is (it holds
    // there instead of leaving: a UAV that was to fly ahead keeps its footprint one step longer).
    std::vector<Point2> places{f.door_position};
    for (int u : f.uavs) places.push_back(from[static_cast<size_t>(u)]);
    // The idle UAVs nearest to the door are tried, each at every place; the one that leaks least
    // is kept.
    std::vector<std::pair<double, size_t>> nearest;
    for (size_t i = 0; i < free.size(); ++i)
      if (free[i]) nearest.push_back({std::hypot(from[i].x() - places[0].x(), from[i].y() - places[0].y()), i});
    if (nearest.empty()) break;
    std::sort(nearest.begin(), nearest.end());
    if (nearest.size() > candidates) nearest.resize(candidates);
    struct Tried {
      size_t guard;
      std::vector<int> phases;
      PhaseRepair repair;
      std::vector<Point2> to;
      bool relocates;
    };
    std::optional<Tried> kept;
    // A guard is in the protocol's waves (a free UAV sent as a guard is free no longer).
    auto guarded_phases = [&](size_t guard) {
      std::vector<int> guarded = planned;
      std::vector<char> stays_free = free_of(planned);
      for (size_t i = 0; i < guarded.size(); ++i) {
        const bool is_guard = i == guard || std::find(r.guards.begin(), r.guards.end(), i) != r.guards.end();
        if (is_guard) stays_free[i] = 0;
        guarded[i] = is_guard ? 0 : planned[i] + (r.guards.empty() ? 1 : 0);
      }
      return compact(guarded, stays_free);
    };
    // A free UAV (not in the cover now) is at its place when the step starts: its free flight goes
    // there instead (relocate), and it hovers from the start rather than flying in first.
    struct Pair {
      size_t guard;
      Point2 place;
      size_t first_check;  // leaked cells with the planned phases, before any split
    };
    std::vector<Pair> pairs;
    for (const auto& [distance, guard] : nearest) {
      for (const Point2& place : places) pairs.push_back({guard, place, 0});
      if (hold && certifier.present(guard)) pairs.push_back({guard, from[guard], 0});
    }
    auto with_guard_at = [&](const Pair& pair, std::vector<Point2>& start) {
      std::vector<Point2> with_guard = r.to;
      with_guard[pair.guard] = pair.place;
      start = from;
      if (!certifier.present(pair.guard)) {
        certifier.relocate(pair.guard, pair.place);
        start[pair.guard] = pair.place;
      }
      return with_guard;
    };
    if (candidates > 1 && pairs.size() > kSplitPairs) {
      // Many tries (the wider search): each pair is checked once with the planned phases, and only
      // the pairs that leak least get the splits, which cost tens of checks each.
      for (Pair& pair : pairs) {
        std::vector<Point2> start;
        const std::vector<Point2> with_guard = with_guard_at(pair, start);
        const std::optional<certify::TransitionFailure> g = certifier.check(with_guard, guarded_phases(pair.guard), step);
        pair.first_check = g ? g->cells : 0;
        if (!certifier.present(pair.guard)) certifier.relocate(pair.guard, from[pair.guard]);
      }
      std::stable_sort(pairs.begin(), pairs.end(),
                       [](const Pair& a, const Pair& b) { return a.first_check < b.first_check; });
      pairs.resize(kSplitPairs);
    }
    for (const Pair& pair : pairs) {
      const bool relocates = !certifier.present(pair.guard);
      std::vector<Point2> start;
      std::vector<Point2> with_guard = with_guard_at(pair, start);
      std::vector<int> guarded = guarded_phases(pair.guard);
      PhaseRepair tried = certified_phases(certifier, start, with_guard, guarded, step);
      if (relocates) certifier.relocate(pair.guard, from[pair.guard]);
      if (!kept || leaked_cells(tried) < leaked_cells(kept->repair))
        kept = Tried{pair.guard, std::move(guarded), std::move(tried), std::move(with_guard), relocates};
      if (!kept->repair.failure) break;
    }
    if (leaked_cells(kept->repair) >= f.cells) break;
    const size_t guard = kept->guard;
    free[guard] = 0;
    if (kept->relocates) {
      certifier.relocate(guard, kept->to[guard]);
      r.from[guard] = kept->to[guard];
      r.relocated.push_back(guard);
    }
    r.to = std::move(kept->to);
    r.phases = std::move(kept->repair);
    r.phases.repaired = true;
    planned = std::move(kept->phases);
    r.guards.push_back(guard);
  }
  return r;
}

}  // namespace

GuardedRepair certified_with_guards(certify::Certifier& certifier, const std::vector<Point2>& from,
                                    const std::vector<Point2>& to, const std::vector<int>& phases,
                                    const std::vector<char>& idle, int step) {
  const PhaseRepair unguarded = certified_phases(certifier, from, to, phases, step);
  // The nearest idle UAV first, as the repair always did: what it certifies stays as it was (and
  // so do the ideal states after it). Only where that fails, the wider search.
  GuardedRepair r = guard_search(certifier, from, to, phases, idle, step, unguarded, 1, false);
  if (r.phases.failure) {
    auto move_free = [&](const GuardedRepair& g, bool back) {
      for (size_t u : g.relocated) certifier.relocate(u, back ? from[u] : g.to[u]);
    };
    move_free(r, true);
    GuardedRepair wide = guard_search(certifier, from, to, phases, idle, step, unguarded, kGuardCandidates, true);
    if (leaked_cells(wide.phases) < leaked_cells(r.phases)) {
      r = std::move(wide);
    } else {
      move_free(wide, true);
      move_free(r, false);
    }
  }
  if (!r.phases.failure) {
    const std::vector<int> merged = merged_waves(certifier, r.to, r.phases.phases, step);
    r.merged = merged != r.phases.phases;
    r.phases.phases = merged;
  }
  return r;
}

}  // namespace gs::assign
