#pragma once
// How a long computation tells whoever listens how far it has got, without knowing who that is:
// the library reports units done out of a total, a tool draws it (core/cli.h: Progress). Library
// code stays free of terminal code, and reporting never feeds back into a result, so outputs are
// the same with and without a listener.
#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

namespace gs {

// Called with 0 <= done <= total, total > 0. Parallel stages call it from their worker threads,
// so a sink must be safe to call concurrently (cli.h's Progress is). Empty: nobody listens.
using ProgressSink = std::function<void(size_t done, size_t total)>;

// Reports one part of a computation made of several: the part's own (done, total) lands in
// [begin, end) of the whole (fractions of 1), so a stage with a quick and a slow phase gives one
// bar that does not jump back to 0 between them. Empty when `whole` is.
ProgressSink progress_part(const ProgressSink& whole, double begin, double end);

// One bar over parts that advance at the same time (core/parallel.h): each part's sink records its
// own fraction done, and the whole is told their mean. The parts' sinks refer to this object, which
// must outlive them.
class ConcurrentParts {
 public:
  ConcurrentParts(const ProgressSink& whole, size_t parts) : whole_(whole), share_(parts) {}
  ProgressSink part(size_t k);  // empty when the whole is

 private:
  const ProgressSink& whole_;
  std::vector<std::atomic<double>> share_;
};

// A count that worker threads advance together (atomically), each advance reported to the sink.
// `total` may be 0 (nothing is then reported).
class ProgressCounter {
 public:
  ProgressCounter(const ProgressSink& sink, size_t total) : sink_(sink), total_(total) {}
  void advance(size_t units = 1) {
    const size_t done = done_.fetch_add(units, std::memory_order_relaxed) + units;
    if (sink_ && total_ > 0) sink_(done < total_ ? done : total_, total_);
  }

 private:
  const ProgressSink& sink_;
  size_t total_;
  std::atomic<size_t> done_{0};
};

// Reports (done, total) when a sink is set: the one-liner for sequential loops.
inline void report_progress(const ProgressSink& sink, size_t done, size_t total) {
  if (sink && total > 0) sink(done < total ? done : total, total);
}

}  // namespace gs
