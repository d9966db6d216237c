#pragma once
// The choice-set algorithm (Kleiner & Kolling, ICRA 2013, §IV-A).
//
// T(i,k) = edges i..i+k−1, bracketed by the reached edges i−1 and i+k. Its sweeps start with one
// split o; then the sub-sets left and right of o evolve independently and interleave. A sweep of
// T is summarised by its compressed cost profile: the initial rest b(i−1,i+k) and pairs
// (μ, b) — peak during a block of steps, rest after it — with μ strictly rising and b strictly
// falling. Two profiles interleave optimally by taking blocks in increasing ρ = μ − rest before
// (Liu's hill–valley merge, read backwards in time), and the merged sequence is compressed again.
// Per choice set only profiles not dominated by another are kept. Every root r is the top-level
// set T(r+1, n−1), bracketed by r on both sides, so one bottom-up pass solves all roots.
#include <vector>

#include "core/formats.h"
#include "sweep/costs.h"
#include "sweep/exact.h"

namespace gs::sweep {

struct ProfileStep {
  double mu = 0;   // peak cost of the gap during this block of steps
  double rest = 0; // gap cost after it
  int count = 0;   // raw steps in the block
};

struct Profile {
  double start = 0;
  std::vector<ProfileStep> steps;
  int split = -1;               // first edge reached in the choice set
  int left = -1, right = -1;    // profile indices in the two sub-sets
  double peak() const { return steps.empty() ? start : steps.back().mu; }
};

// Compression of a raw step sequence (exposed for tests).
std::vector<ProfileStep> compress(double start, const std::vector<ProfileStep>& raw);
// Interleaving of two compressed profiles by increasing ρ; side[k] = 0/1 for left/right.
std::vector<ProfileStep> merge(const Profile& left, const Profile& right, std::vector<char>* side = nullptr);
// P dominates Q: P reaches every rest level of Q at no greater peak (same start assumed).
bool dominates(const Profile& p, const Profile& q, double tolerance = 1e-12);

struct ChoiceSetResult {
  OrderResult best;
  std::vector<ChoiceSetStats> stats;  // per subset size k = 1..n−1
};

ChoiceSetResult solve_choice_sets(const CostModel& costs, const ProgressSink& progress = {});

}  // namespace gs::sweep
