#include "sweep/choice_set.h"

#include <algorithm>
#include <numeric>

namespace gs::sweep {

// F = start, μ1, b1, μ2, b2, …; Liu's hill–valley segmentation applied to F reversed: take the
// highest value of what is left (earliest in F on ties), the lowest value before it (earliest on
// ties), and repeat on the part before that valley. The valleys and hills found, read forward,
// are the blocks.
std::vector<ProfileStep> compress(double start, const std::vector<ProfileStep>& raw) {
  const int len = 2 * static_cast<int>(raw.size());
  auto f = [&](int idx) {
    if (idx == 0) return start;
    const ProfileStep& s = raw[(idx - 1) / 2];
    return idx % 2 ? s.mu : s.rest;
  };
  std::vector<std::pair<int, int>> found;  // (hill, valley) indices into F, last block first
  int end = len;
  while (end >= 0) {
    int h = 0;
    for (int k = 1; k <= end; ++k)
      if (f(k) > f(h)) h = k;
    int v = 0;
    for (int k = 1; k <= h; ++k)
      if (f(k) < f(v)) v = k;
    found.push_back({h, v});
    end = v - 1;
  }
  // Forward: block j climbs to hill j and rests at the valley of the next block (or at the end).
  std::vector<int> counts(raw.size() + 1, 0);  // prefix sums of raw counts
  for (size_t k = 0; k < raw.size(); ++k) counts[k + 1] = counts[k] + raw[k].count;
  std::vector<ProfileStep> out;
  int prev_rest = 0;
  for (int j = static_cast<int>(found.size()) - 1; j >= 0; --j) {
    int rest_idx = j == 0 ? len : found[j - 1].second;
    if (rest_idx == prev_rest) continue;  // the degenerate block at the start
    ProfileStep s{f(found[j].first), f(rest_idx), counts[rest_idx / 2] - counts[prev_rest / 2]};
    // The tail may not fall below the last valley (e.g. both 0): one block, not two.
    while (!out.empty() && (out.back().rest <= s.rest || out.back().mu >= s.mu)) {
      s.mu = std::max(s.mu, out.back().mu);
      s.count += out.back().count;
      out.pop_back();
    }
    out.push_back(s);
    prev_rest = rest_idx;
  }
  return out;
}

std::vector<ProfileStep> merge(const Profile& left, const Profile& right, std::vector<char>* side) {
  std::vector<ProfileStep> out;
  out.reserve(left.steps.size() + right.steps.size());
  double cl = left.start, cr = right.start;
  size_t l = 0, r = 0;
  if (side) side->clear();
  while (l < left.steps.size() || r < right.steps.size()) {
    bool take_left = r == right.steps.size() ||
                     (l < left.steps.size() && left.steps[l].mu - cl <= right.steps[r].mu - cr);
    if (take_left) {
      out.push_back({left.steps[l].mu + cr, left.steps[l].rest + cr, left.steps[l].count});
      cl = left.steps[l++].rest;
    } else {
      out.push_back({right.steps[r].mu + cl, right.steps[r].rest + cl, right.steps[r].count});
      cr = right.steps[r++].rest;
    }
    if (side) side->push_back(take_left ? 0 : 1);
  }
  return out;
}

bool dominates(const Profile& p, const Profile& q, double tol) {
  size_t j = 0;
  for (const ProfileStep& s : q.steps) {
    while (j < p.steps.size() && p.steps[j].rest > s.rest + tol) ++j;
    if (j == p.steps.size() || p.steps[j].mu > s.mu + tol) return false;
  }
  return true;
}

namespace {

struct Solver {
  const CostModel& costs;
  int n;
  std::vector<std::vector<Profile>> sets;  // index k * n + i

  std::vector<Profile>& at(int i, int k) { return sets[k * n + (i % n + n) % n]; }

  void solve_set(int i, int k) {
    const int a = (i - 1 + n) % n, b = (i + k) % n;
    const double start = costs.block(a, b);
    std::vector<std::pair<double, int>> splits;
    for (int d = 0; d < k; ++d) {
      int o = (i + d) % n;
      splits.push_back({std::max(start, costs.block(a, o) + costs.block(o, b)), d});
    }
    // Cheap lower bounds first: a split whose first line already costs as much as a complete
    // profile's peak is dominated by that profile.
    std::sort(splits.begin(), splits.end());
    std::vector<Profile> kept;
    double best_peak = kInfinity;
    for (auto [bound, d] : splits) {
      if (bound >= best_peak) break;
      const int o = (i + d) % n;
      const double c = costs.split(o, a, b);
      if (c >= best_peak) continue;
      const auto& lefts = at(i, d);
      const auto& rights = at(o + 1, k - 1 - d);
      for (int li = 0; li < static_cast<int>(lefts.size()); ++li) {
        for (int ri = 0; ri < static_cast<int>(rights.size()); ++ri) {
          std::vector<ProfileStep> raw{{c, lefts[li].start + rights[ri].start, 1}};
          auto merged = merge(lefts[li], rights[ri]);
          raw.insert(raw.end(), merged.begin(), merged.end());
          Profile p{start, compress(start, raw), o, li, ri};
          if (p.peak() >= best_peak) {
            // Only the peak matters once it cannot win: skip the dominance scan.
            if (std::any_of(kept.begin(), kept.end(), [&](const Profile& q) { return q.peak() <= p.steps.front().mu; }))
              continue;
          }
          if (std::any_of(kept.begin(), kept.end(), [&](const Profile& q) { return dominates(q, p); })) continue;
          kept.erase(std::remove_if(kept.begin(), kept.end(), [&](const Profile& q) { return dominates(p, q); }),
                     kept.end());
          best_peak = std::min(best_peak, p.peak());
          kept.push_back(std::move(p));
        }
      }
    }
    at(i, k) = std::move(kept);
  }

  // The raw order of a profile: its split, then the two sub-orders interleaved block by block.
  std::vector<int> expand(int i, int k, int pi) {
    if (k == 0) return {};
    const Profile& p = at(i, k)[pi];
    const int d = ((p.split - i) % n + n) % n;
    std::vector<int> lo = expand(i, d, p.left), hi = expand(p.split + 1, k - 1 - d, p.right);
    std::vector<char> side;
    merge(at(i, d)[p.left], at(p.split + 1, k - 1 - d)[p.right], &side);
    const auto& ls = at(i, d)[p.left].steps;
    const auto& rs = at(p.split + 1, k - 1 - d)[p.right].steps;
    std::vector<int> out{p.split};
    size_t lb = 0, rb = 0, lpos = 0, rpos = 0;
    for (char s : side) {
      if (s == 0) {
        for (int c = 0; c < ls[lb].count; ++c) out.push_back(lo[lpos++]);
        ++lb;
      } else {
        for (int c = 0; c < rs[rb].count; ++c) out.push_back(hi[rpos++]);
        ++rb;
      }
    }
    return out;
  }
};

}  // namespace

ChoiceSetResult solve_choice_sets(const CostModel& costs, const ProgressSink& progress) {
  const int n = costs.size();
  Solver s{costs, n, std::vector<std::vector<Profile>>(static_cast<size_t>(n) * n)};
  for (int i = 0; i < n; ++i) s.at(i, 0) = {Profile{costs.block(i - 1, i), {}, -1, -1, -1}};
  ChoiceSetResult res;
  for (int k = 1; k < n; ++k) {
    report_progress(progress, static_cast<size_t>(k - 1), static_cast<size_t>(n - 1));
    ChoiceSetStats st;
    st.subset_size = k;
    size_t total = 0;
    for (int i = 0; i < n; ++i) {
      s.solve_set(i, k);
      size_t m = s.at(i, k).size();
      total += m;
      st.max_profiles = std::max(st.max_profiles, m);
      ++st.choice_sets;
    }
    st.mean_profiles = static_cast<double>(total) / n;
    res.stats.push_back(st);
  }
  res.best.cost = kInfinity;
  int best_i = 0, best_p = 0;
  for (int i = 0; i < n; ++i) {
    const auto& top = s.at(i, n - 1);
    for (int p = 0; p < static_cast<int>(top.size()); ++p)
      if (top[p].peak() < res.best.cost) {
        res.best.cost = top[p].peak();
        best_i = i;
        best_p = p;
      }
  }
  res.best.root = (best_i - 1 + n) % n;
  res.best.order = s.expand(best_i, n - 1, best_p);
  return res;
}

}  // namespace gs::sweep
