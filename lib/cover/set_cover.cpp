#include "cover/set_cover.h"

#include <algorithm>
#include <numeric>

namespace gs::cover {

namespace {

std::vector<size_t> greedy_cover(const std::vector<std::vector<uint32_t>>& covers, size_t elements) {
  std::vector<uint8_t> covered(elements, 0);
  std::vector<size_t> chosen;
  for (;;) {
    size_t best = 0, best_count = 0;
    for (size_t k = 0; k < covers.size(); ++k) {
      size_t count = 0;
      for (uint32_t e : covers[k]) count += covered[e] ? 0 : 1;
      if (count > best_count) {
        best_count = count;
        best = k;
      }
    }
    if (best_count == 0) return chosen;
    chosen.push_back(best);
    for (uint32_t e : covers[best]) covered[e] = 1;
  }
}

// The search over the candidates that survive the dominance reduction.
class BranchAndBound {
 public:
  BranchAndBound(std::vector<std::vector<uint32_t>> sets, size_t elements, size_t node_limit)
      : sets_(std::move(sets)), of_element_(elements), cover_count_(elements, 0), excluded_(sets_.size(), 0),
        stamp_(sets_.size(), 0), node_limit_(node_limit) {
    for (size_t k = 0; k < sets_.size(); ++k)
      for (uint32_t e : sets_[k]) of_element_[e].push_back(static_cast<uint32_t>(k));
    for (size_t e = 0; e < elements; ++e)
      if (!of_element_[e].empty()) ++uncovered_;
    // The packing's order: the elements with fewest candidates first (ties: by index).
    order_.resize(elements);
    std::iota(order_.begin(), order_.end(), 0u);
    std::stable_sort(order_.begin(), order_.end(),
                     [&](uint32_t a, uint32_t b) { return of_element_[a].size() < of_element_[b].size(); });
  }

  // Searches for a cover smaller than `upper` sets; returns whether the search finished.
  bool run(size_t upper) {
    best_size_ = upper;
    search();
    return nodes_ <= node_limit_;
  }
  size_t root_bound() { return packing_bound(); }
  const std::vector<uint32_t>& best() const { return best_; }
  bool found() const { return found_; }
  size_t nodes() const { return nodes_; }

 private:
  size_t packing_bound() {
    ++generation_;
    size_t bound = 0;
    for (uint32_t e : order_) {
      if (cover_count_[e] || of_element_[e].empty()) continue;
      bool free = true;
      for (uint32_t k : of_element_[e])
        if (!excluded_[k] && stamp_[k] == generation_) {
          free = false;
          break;
        }
      if (!free) continue;
      ++bound;
      for (uint32_t k : of_element_[e])
        if (!excluded_[k]) stamp_[k] = generation_;
    }
    return bound;
  }

  void take(uint32_t k, int sign) {
    for (uint32_t e : sets_[k]) {
      if (sign > 0 && cover_count_[e]++ == 0) --uncovered_;
      if (sign < 0 && --cover_count_[e] == 0) ++uncovered_;
    }
  }

  void search() {
    if (++nodes_ > node_limit_) return;
    if (uncovered_ == 0) {
      if (chosen_.size() < best_size_) {
        best_size_ = chosen_.size();
        best_ = chosen_;
        found_ = true;
      }
      return;
    }
    if (chosen_.size() + std::max<size_t>(1, packing_bound()) >= best_size_) return;
    // The uncovered element with the fewest candidates left.
    uint32_t pick = 0;
    size_t fewest = SIZE_MAX;
    for (uint32_t e : order_) {
      if (cover_count_[e] || of_element_[e].empty()) continue;
      size_t left = 0;
      for (uint32_t k : of_element_[e]) left += excluded_[k] ? 0 : 1;
      if (left < fewest) {
        fewest = left;
        pick = e;
        if (left <= 1) break;
      }
    }
    if (fewest == 0) return;  // the exclusions left it no candidate: no cover down this branch
    std::vector<std::pair<size_t, uint32_t>> branches;  // (-new elements, candidate)
    for (uint32_t k : of_element_[pick]) {
      if (excluded_[k]) continue;
      size_t gain = 0;
      for (uint32_t e : sets_[k]) gain += cover_count_[e] ? 0 : 1;
      branches.push_back({SIZE_MAX - gain, k});
    }
    std::sort(branches.begin(), branches.end());
    size_t tried = 0;
    for (const auto& [_, k] : branches) {
      chosen_.push_back(k);
      take(k, +1);
      search();
      take(k, -1);
      chosen_.pop_back();
      excluded_[k] = 1;
      ++tried;
      if (nodes_ > node_limit_) break;
    }
    for (size_t i = 0; i < tried; ++i) excluded_[branches[i].second] = 0;
  }

  std::vector<std::vector<uint32_t>> sets_;
  std::vector<std::vector<uint32_t>> of_element_;
  std::vector<uint32_t> cover_count_;
  std::vector<uint8_t> excluded_;
  std::vector<uint64_t> stamp_;
  std::vector<uint32_t> order_;
  std::vector<uint32_t> chosen_, best_;
  uint64_t generation_ = 0;
  size_t uncovered_ = 0, best_size_ = 0, nodes_ = 0, node_limit_;
  bool found_ = false;
};

}  // namespace

SetCoverSolution minimum_set_cover(const std::vector<std::vector<uint32_t>>& covers, size_t elements,
                                   const SetCoverSettings& settings) {
  SetCoverSolution out;
  out.chosen = greedy_cover(covers, elements);
  out.greedy = out.chosen.size();
  if (out.greedy <= 1) {
    out.lower_bound = out.greedy;
    out.optimal = true;
    return out;
  }
  // Dominance: a candidate whose elements all lie in another's is never needed.
  std::vector<std::vector<uint32_t>> sorted(covers.size());
  for (size_t k = 0; k < covers.size(); ++k) {
    sorted[k] = covers[k];
    std::sort(sorted[k].begin(), sorted[k].end());
  }
  std::vector<size_t> by_size(covers.size());
  std::iota(by_size.begin(), by_size.end(), size_t{0});
  std::stable_sort(by_size.begin(), by_size.end(),
                   [&](size_t a, size_t b) { return sorted[a].size() > sorted[b].size(); });
  std::vector<size_t> kept;  // indices into covers, larger sets first
  for (size_t k : by_size) {
    if (sorted[k].empty()) continue;
    bool dominated = false;
    for (size_t j : kept)
      if (std::includes(sorted[j].begin(), sorted[j].end(), sorted[k].begin(), sorted[k].end())) {
        dominated = true;
        break;
      }
    if (!dominated) kept.push_back(k);
  }
  std::sort(kept.begin(), kept.end());
  std::vector<std::vector<uint32_t>> reduced;
  for (size_t k : kept) reduced.push_back(sorted[k]);
  BranchAndBound search(std::move(reduced), elements, settings.node_limit);
  out.lower_bound = search.root_bound();
  if (!settings.exact || out.greedy <= out.lower_bound) {
    out.optimal = out.greedy <= out.lower_bound;
    return out;
  }
  const bool finished = search.run(out.greedy);
  out.nodes = search.nodes();
  out.optimal = finished;
  if (search.found()) {
    out.chosen.clear();
    for (uint32_t k : search.best()) out.chosen.push_back(kept[k]);
    std::sort(out.chosen.begin(), out.chosen.end());
  }
  return out;
}

void add_to(SetCoverTally& tally, const SetCoverSolution& s) {
  ++tally.instances;
  tally.optimal += s.optimal ? 1 : 0;
  tally.greedy_poses += s.greedy;
  tally.poses += s.chosen.size();
}

void add_to(SetCoverTally& tally, const SetCoverTally& more) {
  tally.instances += more.instances;
  tally.optimal += more.optimal;
  tally.greedy_poses += more.greedy_poses;
  tally.poses += more.poses;
}

}  // namespace gs::cover
