#pragma once
// Loops of independent iterations on several threads, shared by the stages (gs-cover's steps,
// the certificate's footprints, gs-assign's candidate plans), so that each has the same rules:
// the calling thread works too, a worker's exception never terminates the process, and the error
// reported is the one a single thread would have met first.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace gs {

// The threads a `threads` option asks for: itself when positive, otherwise one per core.
inline int worker_threads(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Runs f(0) .. f(count - 1) on up to worker_threads(threads) threads, in no stated order; once all
// have ended, rethrows the exception of the lowest index that threw. f must be safe to call
// concurrently for different indices.
template <class F>
void parallel_for(size_t count, int threads, F&& f) {
  const size_t workers = std::min(count, static_cast<size_t>(worker_threads(threads)));
  if (workers <= 1) {
    for (size_t i = 0; i < count; ++i) f(i);
    return;
  }
  std::vector<std::exception_ptr> errors(count);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < count;) {
      try {
        f(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace gs
