#include "sweep/exact.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>

#include "core/error.h"

namespace gs::sweep {

OrderResult solve_exact(const CostModel& costs, size_t max_edges, const ProgressSink& progress) {
  const int n = costs.size();
  if (static_cast<size_t>(n) > max_edges || n > 26)
    throw Error("exact method handles at most " + std::to_string(std::min<size_t>(max_edges, 26)) +
                " edges, polygon has " + std::to_string(n) + "; use --method choice-set");
  std::vector<double> blk(n * n), spl(static_cast<size_t>(n) * n * n, kInfinity);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) blk[a * n + b] = costs.block(a, b);
  // Only triples with o strictly inside the gap a→b ever occur (a == b: the root's gap).
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int o = (a + 1) % n; o != b; o = (o + 1) % n)
        spl[(static_cast<size_t>(o) * n + a) * n + b] = costs.split(o, a, b);

  using Mask = std::uint32_t;
  const Mask full = (Mask{1} << n) - 1;
  std::vector<double> to_go(size_t{1} << n, kInfinity);
  to_go[full] = 0;
  auto neighbours = [&](Mask s, int o, int& a, int& b) {
    Mask above = s & ~((Mask{2} << o) - 1), below = s & ((Mask{1} << o) - 1);
    b = above ? std::countr_zero(above) : std::countr_zero(s);
    a = below ? 31 - std::countl_zero(below) : 31 - std::countl_zero(s);
  };
  auto blocking = [&](Mask s) {
    int first = std::countr_zero(s), prev = first;
    double sum = 0;
    for (Mask rest = s & (s - 1); rest; rest &= rest - 1) {
      int e = std::countr_zero(rest);
      sum += blk[prev * n + e];
      prev = e;
    }
    return sum + blk[prev * n + first];
  };
  auto step = [&](Mask s, double bs, int o) {
    int a, b;
    neighbours(s, o, a, b);
    return bs - blk[a * n + b] + spl[(static_cast<size_t>(o) * n + a) * n + b];
  };
  for (Mask s = full - 1; s >= 1; --s) {
    if ((s & 0xffff) == 0) report_progress(progress, full - s, full);
    double bs = blocking(s), best = kInfinity;
    for (Mask free = full & ~s; free; free &= free - 1) {
      int o = std::countr_zero(free);
      best = std::min(best, std::max(step(s, bs, o), to_go[s | (Mask{1} << o)]));
    }
    to_go[s] = best;
  }
  OrderResult res;
  res.cost = kInfinity;
  for (int r = 0; r < n; ++r)
    if (to_go[Mask{1} << r] < res.cost) {
      res.cost = to_go[Mask{1} << r];
      res.root = r;
    }
  // Walk forward along moves that realise the optimum; the values are recomputed identically.
  Mask s = Mask{1} << res.root;
  while (s != full) {
    double bs = blocking(s);
    for (Mask free = full & ~s; free; free &= free - 1) {
      int o = std::countr_zero(free);
      if (std::max(step(s, bs, o), to_go[s | (Mask{1} << o)]) <= to_go[s]) {
        res.order.push_back(o);
        s |= Mask{1} << o;
        break;
      }
    }
  }
  return res;
}

}  // namespace gs::sweep
