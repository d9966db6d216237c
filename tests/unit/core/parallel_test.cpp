// core/parallel.h: every index once, on as many threads as asked, and a worker's error reported
// as a single thread would have met it, never a terminated process.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/parallel.h"

namespace gs {
namespace {

TEST(ParallelFor, RunsEveryIndexOnce) {
  for (int threads : {1, 2, 5, 0}) {
    std::vector<std::atomic<int>> runs(1000);
    parallel_for(runs.size(), threads, [&](size_t i) { runs[i].fetch_add(1); });
    for (size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].load(), 1) << "index " << i << ", threads " << threads;
  }
  parallel_for(0, 2, [](size_t) { FAIL() << "no index to run"; });
}

TEST(ParallelFor, UsesTheThreadsAskedForAndTheCallersAmongThem) {
  std::mutex mutex;
  std::set<std::thread::id> seen;
  std::atomic<int> waiting{0};
  // Each index waits until three are running at once, which needs three threads (for at most
  // 10 s, so that too few threads fail the test instead of hanging it).
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  parallel_for(3, 3, [&](size_t) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      seen.insert(std::this_thread::get_id());
    }
    ++waiting;
    while (waiting.load() < 3 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
  });
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_TRUE(seen.count(std::this_thread::get_id()));
}

TEST(ParallelFor, RethrowsTheErrorOfTheLowestIndexAfterAllHaveRun) {
  std::atomic<int> ran{0};
  try {
    parallel_for(64, 4, [&](size_t i) {
      ++ran;
      if (i == 40 || i == 7 || i == 63) throw std::runtime_error("index " + std::to_string(i));
    });
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "index 7");
  }
  EXPECT_EQ(ran.load(), 64);
}

TEST(WorkerThreads, ZeroMeansOnePerCore) {
  EXPECT_EQ(worker_threads(3), 3);
  EXPECT_GE(worker_threads(0), 1);
  EXPECT_EQ(worker_threads(-1), worker_threads(0));
}

}  // namespace
}  // namespace gs
