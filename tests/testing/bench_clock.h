#pragma once
// What the benchmarks measure: wall time of a call and the peak resident memory so far.
#include <sys/resource.h>

#include <chrono>

namespace gs::testing {

// Largest resident set of this process so far, in MB (getrusage).
inline double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

// Wall-clock seconds that f() takes.
template <class F>
double timed(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace gs::testing
