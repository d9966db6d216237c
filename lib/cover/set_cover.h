#pragma once
// Minimum set cover, exactly where it is cheap (#15 item 5): the cells a step must still see are a
// few dozen to a few hundred, the candidate poses as many, so the fewest poses can often be proven.
//
// Greedy: each round takes the candidate that covers most of what is left (ties: the lowest index),
// until nothing coverable is left — the rule gs-cover has always used, kept bit for bit so that
// `--set-cover greedy` reproduces the older poses.
//
// Exact: depth-first branch and bound started from the greedy cover (its size is the first upper
// bound). Before the search, a candidate whose elements are a subset of another's is dropped (the
// one with the lower index is kept among equals). At a node, the uncovered element with the fewest
// candidates left is branched on: each of its candidates in turn (most new elements first, ties
// by index), the ones tried before excluded from the later branches, so every cover is met once.
// Lower bound: a set of uncovered elements no two of which share a candidate left (packed greedily
// in the order of fewest candidates) needs one candidate each. A node is pruned when the poses
// chosen plus that bound reach the best cover found. The search is bounded by a number of nodes,
// not by time, so the result is the same on every machine; a search cut short keeps the best
// cover found and says it is not proven minimum.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/formats.h"

namespace gs::cover {

struct SetCoverSettings {
  bool exact = true;
  // Nodes of the search per instance. Freiburg's largest instances (the doors of a step, the cells
  // its lines passed over) finish in a few hundred; the bound only keeps a pathological one finite.
  size_t node_limit = 20000;
};

struct SetCoverSolution {
  std::vector<size_t> chosen;  // candidate indices: greedy order, or increasing for the exact cover
  size_t greedy = 0;           // candidates the greedy cover takes
  size_t lower_bound = 0;      // proven at the root (the packing bound)
  bool optimal = false;        // chosen.size() is the minimum
  size_t nodes = 0;            // search nodes visited (0 when greedy already met the lower bound)
};

// `covers[k]`: the elements (indices below `elements`, each listed once) that candidate k covers.
// Elements no candidate covers stay uncovered; the caller decides whether that is an error.
SetCoverSolution minimum_set_cover(const std::vector<std::vector<uint32_t>>& covers, size_t elements,
                                   const SetCoverSettings& settings);

// What the set covers of one cover came to, summed over its instances: the figures poses.json
// reports per cover candidate (core/formats.h), added up here.
using SetCoverTally = CoverCandidate::SetCovers;
void add_to(SetCoverTally& tally, const SetCoverSolution& s);
void add_to(SetCoverTally& tally, const SetCoverTally& more);

}  // namespace gs::cover
