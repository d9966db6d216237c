// Progress reports: what a stage tells (core/progress.h) and how a tool words it (core/cli.h).
#include <gtest/gtest.h>

#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "core/cli.h"
#include "core/progress.h"

namespace gs {
namespace {

TEST(ProgressPart, MapsAPhaseIntoItsShareOfTheWhole) {
  std::vector<std::pair<size_t, size_t>> seen;
  const ProgressSink whole = [&](size_t done, size_t total) { seen.emplace_back(done, total); };
  const ProgressSink second_half = progress_part(whole, 0.5, 1.0);
  second_half(0, 4);
  second_half(2, 4);
  second_half(4, 4);
  ASSERT_EQ(seen.size(), 3u);
  const double total = static_cast<double>(seen[0].second);
  EXPECT_DOUBLE_EQ(static_cast<double>(seen[0].first) / total, 0.5);
  EXPECT_DOUBLE_EQ(static_cast<double>(seen[1].first) / total, 0.75);
  EXPECT_DOUBLE_EQ(static_cast<double>(seen[2].first) / total, 1.0);
}

TEST(ConcurrentParts, TheWholeIsTheMeanOfItsParts) {
  std::vector<std::pair<size_t, size_t>> seen;
  const ProgressSink whole = [&](size_t done, size_t total) { seen.emplace_back(done, total); };
  ConcurrentParts parts(whole, 4);
  const ProgressSink first = parts.part(0), third = parts.part(2);
  first(1, 2);   // 0.5 of one part in four
  third(3, 3);   // and a whole part
  first(4, 2);   // more than its total counts as done
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0], std::make_pair(size_t{125}, size_t{1000}));
  EXPECT_EQ(seen[1], std::make_pair(size_t{375}, size_t{1000}));
  EXPECT_EQ(seen[2], std::make_pair(size_t{500}, size_t{1000}));
  EXPECT_FALSE(ConcurrentParts(ProgressSink{}, 2).part(0));
}

TEST(ProgressPart, OfNobodyIsNobody) { EXPECT_FALSE(progress_part(ProgressSink{}, 0, 1)); }

TEST(ProgressCounter, WorkersTogetherReachTheTotalExactlyOnce) {
  std::mutex mutex;
  size_t highest = 0, at_total = 0, calls = 0;
  const ProgressSink sink = [&](size_t done, size_t total) {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_LE(done, total);
    highest = std::max(highest, done);
    at_total += done == total;
    ++calls;
  };
  constexpr size_t kPerThread = 1000, kThreads = 4;
  ProgressCounter counter(sink, kPerThread * kThreads);
  std::vector<std::thread> pool;
  for (size_t t = 0; t < kThreads; ++t)
    pool.emplace_back([&] {
      for (size_t i = 0; i < kPerThread; ++i) counter.advance();
    });
  for (auto& th : pool) th.join();
  EXPECT_EQ(calls, kPerThread * kThreads);
  EXPECT_EQ(highest, kPerThread * kThreads);
  EXPECT_EQ(at_total, 1u);  // each count is reported once, the last one included
}

TEST(ProgressCounter, WithoutASinkOrATotalReportsNothing) {
  size_t calls = 0;
  const ProgressSink sink = [&](size_t, size_t) { ++calls; };
  ProgressCounter empty(sink, 0);
  empty.advance(3);
  const ProgressSink nobody;
  ProgressCounter unheard(nobody, 10);
  unheard.advance(3);
  report_progress(sink, 5, 0);
  EXPECT_EQ(calls, 0u);
  report_progress(sink, 12, 10);  // clamped to the total
  EXPECT_EQ(calls, 1u);
}

TEST(FormatDuration, SecondsMinutesHours) {
  EXPECT_EQ(format_duration(0), "0 s");
  EXPECT_EQ(format_duration(12.4), "12 s");
  EXPECT_EQ(format_duration(59.6), "1 min 00 s");
  EXPECT_EQ(format_duration(100), "1 min 40 s");
  EXPECT_EQ(format_duration(7500), "2 h 05 min");
  EXPECT_EQ(format_duration(-3), "0 s");
}

TEST(Progress, QuietHasNoSink) {
  Progress none(ProgressStyle::none, "gs-test: working");
  EXPECT_FALSE(none.sink());
  none.update(1, 2);  // draws nothing, does not fail
  none.finish();
  none.finish();  // idempotent
}

}  // namespace
}  // namespace gs
