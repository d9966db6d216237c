// The exact set cover (cover/set_cover.h) against brute force over every subset, on seeded random
// instances; the greedy rule it starts from; the node limit.
#include <gtest/gtest.h>

#include <random>

#include "cover/set_cover.h"

namespace {

using Covers = std::vector<std::vector<uint32_t>>;
using gs::cover::minimum_set_cover;
using gs::cover::SetCoverSettings;

Covers random_instance(uint64_t seed, size_t elements, size_t candidates, double density) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution in(density);
  Covers covers(candidates);
  for (auto& c : covers)
    for (uint32_t e = 0; e < elements; ++e)
      if (in(rng)) c.push_back(e);
  return covers;
}

std::vector<uint8_t> covered_by(const Covers& covers, size_t elements, const std::vector<size_t>& chosen) {
  std::vector<uint8_t> covered(elements, 0);
  for (size_t k : chosen)
    for (uint32_t e : covers[k]) covered[e] = 1;
  return covered;
}

// The fewest candidates covering every element some candidate covers, by trying every subset.
size_t brute_force_minimum(const Covers& covers, size_t elements) {
  const std::vector<uint8_t> coverable = covered_by(covers, elements, [&] {
    std::vector<size_t> all(covers.size());
    for (size_t k = 0; k < all.size(); ++k) all[k] = k;
    return all;
  }());
  size_t best = covers.size();
  for (uint64_t mask = 0; mask < (uint64_t{1} << covers.size()); ++mask) {
    std::vector<size_t> chosen;
    for (size_t k = 0; k < covers.size(); ++k)
      if (mask >> k & 1) chosen.push_back(k);
    if (chosen.size() >= best) continue;
    if (covered_by(covers, elements, chosen) == coverable) best = chosen.size();
  }
  return best;
}

TEST(SetCover, ExactMatchesBruteForceOnSeededInstances) {
  size_t improved = 0;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    const size_t elements = 6 + seed % 19, candidates = 4 + seed % 11;
    const double density = 0.08 + 0.3 * static_cast<double>(seed % 7) / 6.0;
    const Covers covers = random_instance(seed, elements, candidates, density);
    const auto exact = minimum_set_cover(covers, elements, {});
    const auto greedy = minimum_set_cover(covers, elements, {false, 0});
    const size_t minimum = brute_force_minimum(covers, elements);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(exact.chosen.size(), minimum);
    EXPECT_TRUE(exact.optimal);
    EXPECT_LE(exact.lower_bound, minimum);
    EXPECT_EQ(greedy.chosen.size(), greedy.greedy);
    EXPECT_EQ(exact.greedy, greedy.greedy);
    EXPECT_GE(greedy.greedy, minimum);
    // Both cover everything coverable.
    const auto all = covered_by(covers, elements, greedy.chosen);
    EXPECT_EQ(covered_by(covers, elements, exact.chosen), all);
    improved += greedy.greedy > minimum ? 1 : 0;
  }
  // The instances are hard enough that greedy is beaten on some of them (the test would pass
  // trivially otherwise).
  EXPECT_GT(improved, 5u);
}

// The classic trap: two rows of 7 elements cover everything, but a column block of 8 is larger
// than either row, and greedy, once it took it, needs the blocks of 4 and 2 as well.
TEST(SetCover, BeatsGreedyOnTheClassicTrap) {
  const Covers covers = {{0, 1, 2, 3, 4, 5, 6}, {7, 8, 9, 10, 11, 12, 13},  // the two rows
                         {0, 1, 2, 3, 7, 8, 9, 10}, {4, 5, 11, 12}, {6, 13}};  // columns of 8, 4, 2
  const auto greedy = minimum_set_cover(covers, 14, {false, 0});
  const auto exact = minimum_set_cover(covers, 14, {});
  EXPECT_EQ(greedy.chosen, (std::vector<size_t>{2, 3, 4}));
  EXPECT_EQ(exact.chosen, (std::vector<size_t>{0, 1}));
  EXPECT_TRUE(exact.optimal);
  EXPECT_EQ(exact.greedy, 3u);
}

TEST(SetCover, ANodeLimitKeepsAValidCoverAndSaysItIsNotProven) {
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const size_t elements = 60, candidates = 40;
    const Covers covers = random_instance(1000 + seed, elements, candidates, 0.1);
    const auto cut = minimum_set_cover(covers, elements, {true, 3});
    const auto greedy = minimum_set_cover(covers, elements, {false, 0});
    EXPECT_LE(cut.chosen.size(), greedy.chosen.size());
    EXPECT_EQ(covered_by(covers, elements, cut.chosen), covered_by(covers, elements, greedy.chosen));
    if (cut.nodes > 3) {
      EXPECT_FALSE(cut.optimal);
    }
    const auto full = minimum_set_cover(covers, elements, {});
    EXPECT_LE(full.chosen.size(), cut.chosen.size());
    EXPECT_GE(full.chosen.size(), full.lower_bound);
  }
}

TEST(SetCover, UncoverableElementsAreLeftAndEmptyInstancesTakeNothing) {
  EXPECT_TRUE(minimum_set_cover({}, 5, {}).chosen.empty());
  const auto s = minimum_set_cover({{0}, {0, 1}, {}}, 4, {});
  EXPECT_EQ(s.chosen, (std::vector<size_t>{1}));
  EXPECT_TRUE(s.optimal);
}

TEST(SetCover, SameInputSameCover) {
  const Covers covers = random_instance(77, 80, 50, 0.07);
  const auto a = minimum_set_cover(covers, 80, {}), b = minimum_set_cover(covers, 80, {});
  EXPECT_EQ(a.chosen, b.chosen);
  EXPECT_EQ(a.nodes, b.nodes);
}

}  // namespace
