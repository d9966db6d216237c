#include "core/progress.h"

#include <algorithm>

namespace gs {

ProgressSink progress_part(const ProgressSink& whole, double begin, double end) {
  if (!whole) return {};
  // The whole counts in millionths: fine enough for any bar, far from overflowing size_t.
  constexpr double kUnits = 1e6;
  return [whole, begin, end](size_t done, size_t total) {
    const double part = total > 0 ? std::min(1.0, static_cast<double>(done) / static_cast<double>(total)) : 0.0;
    whole(static_cast<size_t>((begin + (end - begin) * part) * kUnits), static_cast<size_t>(kUnits));
  };
}

ProgressSink ConcurrentParts::part(size_t k) {
  if (!whole_) return {};
  return [this, k](size_t done, size_t total) {
    share_[k].store(total > 0 ? std::min(1.0, static_cast<double>(done) / static_cast<double>(total)) : 0.0,
                    std::memory_order_relaxed);
    double sum = 0;
    for (const auto& f : share_) sum += f.load(std::memory_order_relaxed);
    report_progress(whole_, static_cast<size_t>(1000 * sum / static_cast<double>(share_.size())), 1000);
  };
}

}  // namespace gs
