#include "assign/hungarian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "core/error.h"

namespace {

using gs::assign::assignment_cost;
using gs::assign::hungarian;

// Exhaustive minimum over every assignment of min(rows, cols) rows to distinct columns.
double brute_force(const Eigen::MatrixXd& c) {
  const bool wide = c.rows() <= c.cols();
  const Eigen::MatrixXd a = wide ? c : Eigen::MatrixXd(c.transpose());
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(a.cols());
  std::vector<char> used(m, 0);
  double best = std::numeric_limits<double>::infinity();
  auto dfs = [&](auto&& self, int row, double acc) -> void {
    if (row == n) {
      best = std::min(best, acc);
      return;
    }
    for (int j = 0; j < m; ++j) {
      if (used[j]) continue;
      used[j] = 1;
      self(self, row + 1, acc + a(row, j));
      used[j] = 0;
    }
  };
  dfs(dfs, 0, 0.0);
  return n == 0 ? 0.0 : best;
}

void expect_valid(const Eigen::MatrixXd& c, const std::vector<int>& a) {
  ASSERT_EQ(a.size(), static_cast<size_t>(c.rows()));
  std::vector<int> seen(c.cols(), 0);
  int assigned = 0;
  for (int col : a) {
    if (col < 0) {
      EXPECT_EQ(col, -1);
      continue;
    }
    ASSERT_LT(col, c.cols());
    EXPECT_EQ(seen[col]++, 0) << "column " << col << " used twice";
    ++assigned;
  }
  EXPECT_EQ(assigned, std::min(c.rows(), c.cols()));
}

Eigen::MatrixXd random_matrix(std::mt19937& rng, int rows, int cols, bool ties) {
  Eigen::MatrixXd m(rows, cols);
  std::uniform_real_distribution<double> real(-5.0, 20.0);
  std::uniform_int_distribution<int> small(0, 2);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = ties ? small(rng) : real(rng);
  return m;
}

TEST(Hungarian, MatchesBruteForceOnRandomRectangularMatrices) {
  std::mt19937 rng(20130506);
  int cases = 0;
  for (int rows = 1; rows <= 8; ++rows)
    for (int cols = 1; cols <= 8; ++cols)
      for (int rep = 0; rep < 3; ++rep) {
        const Eigen::MatrixXd c = random_matrix(rng, rows, cols, false);
        const auto a = hungarian(c);
        expect_valid(c, a);
        EXPECT_NEAR(assignment_cost(c, a), brute_force(c), 1e-9) << rows << "x" << cols << " rep " << rep;
        ++cases;
      }
  EXPECT_EQ(cases, 192);
}

TEST(Hungarian, MatchesBruteForceWithManyTies) {
  std::mt19937 rng(7);
  for (int rows = 1; rows <= 8; ++rows)
    for (int cols = 1; cols <= 8; ++cols)
      for (int rep = 0; rep < 2; ++rep) {
        const Eigen::MatrixXd c = random_matrix(rng, rows, cols, true);
        const auto a = hungarian(c);
        expect_valid(c, a);
        EXPECT_DOUBLE_EQ(assignment_cost(c, a), brute_force(c)) << rows << "x" << cols;
        EXPECT_EQ(hungarian(c), a) << "not deterministic";
        const Eigen::MatrixXd copy = c;
        EXPECT_EQ(hungarian(copy), a);
      }
}

TEST(Hungarian, AllEqualCostsGiveAValidDeterministicAssignment) {
  for (auto [rows, cols] : {std::pair{5, 5}, {8, 3}, {3, 8}}) {
    const Eigen::MatrixXd c = Eigen::MatrixXd::Constant(rows, cols, 4.0);
    const auto a = hungarian(c);
    expect_valid(c, a);
    EXPECT_DOUBLE_EQ(assignment_cost(c, a), 4.0 * std::min(rows, cols));
    EXPECT_EQ(a, hungarian(c));
  }
}

TEST(Hungarian, KnownSmallExample) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3,  //
      2, 0, 5,   //
      3, 2, 2;
  const auto a = hungarian(c);
  EXPECT_EQ(a, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(assignment_cost(c, a), 5.0);
}

TEST(Hungarian, MoreRowsThanColumnsLeavesTheExpensiveRowsOut) {
  Eigen::MatrixXd c(4, 2);
  c << 9, 9,  //
      1, 8,   //
      9, 9,   //
      7, 2;
  EXPECT_EQ(hungarian(c), (std::vector<int>{-1, 0, -1, 1}));
}

TEST(Hungarian, EmptyAndDegenerateShapes) {
  EXPECT_TRUE(hungarian(Eigen::MatrixXd(0, 0)).empty());
  EXPECT_TRUE(hungarian(Eigen::MatrixXd(0, 4)).empty());
  EXPECT_EQ(hungarian(Eigen::MatrixXd(3, 0)), (std::vector<int>{-1, -1, -1}));
  Eigen::MatrixXd one(1, 1);
  one << -3;
  EXPECT_EQ(hungarian(one), (std::vector<int>{0}));
}

TEST(Hungarian, RejectsNonFiniteCosts) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Ones(3, 3);
  c(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(hungarian(c), gs::Error);
  c(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(hungarian(c), gs::Error);
}

// Beyond brute-force sizes: the optimum cannot be improved by exchanging the columns of any two
// rows, nor by moving a row to an unused column, and it beats many random assignments.
TEST(Hungarian, LargeMatricesAreLocallyAndRandomlyUnbeatable) {
  std::mt19937 rng(99);
  for (auto [rows, cols] : {std::pair{40, 40}, {60, 35}, {35, 60}}) {
    const Eigen::MatrixXd c = random_matrix(rng, rows, cols, false);
    auto a = hungarian(c);
    expect_valid(c, a);
    const double best = assignment_cost(c, a);
    for (int i = 0; i < rows; ++i)
      for (int k = i + 1; k < rows; ++k) {
        auto b = a;
        std::swap(b[i], b[k]);
        EXPECT_GE(assignment_cost(c, b), best - 1e-9);
      }
    std::vector<char> used(cols, 0);
    for (int col : a)
      if (col >= 0) used[col] = 1;
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        if (!used[j] && a[i] >= 0) {
          auto b = a;
          b[i] = j;
          EXPECT_GE(assignment_cost(c, b), best - 1e-9);
        }
    const int k = std::min(rows, cols);
    for (int rep = 0; rep < 200; ++rep) {
      std::vector<int> perm_rows(rows), perm_cols(cols);
      for (int i = 0; i < rows; ++i) perm_rows[i] = i;
      for (int j = 0; j < cols; ++j) perm_cols[j] = j;
      std::shuffle(perm_rows.begin(), perm_rows.end(), rng);
      std::shuffle(perm_cols.begin(), perm_cols.end(), rng);
      std::vector<int> b(rows, -1);
      for (int i = 0; i < k; ++i) b[perm_rows[i]] = perm_cols[i];
      EXPECT_GE(assignment_cost(c, b), best - 1e-9);
    }
  }
}

}  // namespace
