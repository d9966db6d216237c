#include "assign/hungarian.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace gs::assign {

namespace {

// Solves the case rows ≤ cols. Rows are added one at a time; for each new row a shortest
// augmenting path (Dijkstra on reduced costs) is grown over the columns, the potentials are
// updated so that reduced costs stay non-negative, and the path is flipped. Index 0 of the column
// arrays is a virtual column holding the row being inserted.
std::vector<int> solve_wide(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(a.cols());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> row_pot(n + 1, 0.0), col_pot(m + 1, 0.0);
  std::vector<int> owner(m + 1, 0);  // owner[j]: 1-based row matched to column j, 0 = free
  std::vector<int> prev(m + 1, 0);   // predecessor column on the augmenting path
  std::vector<double> dist(m + 1);
  std::vector<char> done(m + 1);
  for (int row = 1; row <= n; ++row) {
    owner[0] = row;
    int col = 0;
    std::fill(dist.begin(), dist.end(), inf);
    std::fill(done.begin(), done.end(), 0);
    do {
      done[col] = 1;
      const int r = owner[col];
      double best = inf;
      int best_col = -1;
      for (int j = 1; j <= m; ++j) {
        if (done[j]) continue;
        const double reduced = a(r - 1, j - 1) - row_pot[r] - col_pot[j];
        if (reduced < dist[j]) {
          dist[j] = reduced;
          prev[j] = col;
        }
        if (dist[j] < best) {
          best = dist[j];
          best_col = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (done[j]) {
          row_pot[owner[j]] += best;
          col_pot[j] -= best;
        } else {
          dist[j] -= best;
        }
      }
      col = best_col;
    } while (owner[col] != 0);
    // Flip the path back to the virtual column.
    while (col != 0) {
      const int p = prev[col];
      owner[col] = owner[p];
      col = p;
    }
  }
  std::vector<int> result(n, -1);
  for (int j = 1; j <= m; ++j)
    if (owner[j] != 0) result[owner[j] - 1] = j - 1;
  return result;
}

}  // namespace

std::vector<int> hungarian(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  if (rows == 0) return {};
  if (cols == 0) return std::vector<int>(rows, -1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (!std::isfinite(cost(r, c)))
        throw Error("hungarian", "cost(" + std::to_string(r) + ", " + std::to_string(c) +
                                     ") is not finite");
  if (rows <= cols) return solve_wide(cost);
  // More rows than columns: assign columns to rows on the transpose, then invert.
  const Eigen::MatrixXd t = cost.transpose();
  const std::vector<int> by_col = solve_wide(t);
  std::vector<int> result(rows, -1);
  for (int c = 0; c < cols; ++c) result[by_col[c]] = c;
  return result;
}

double assignment_cost(const Eigen::MatrixXd& cost, const std::vector<int>& assignment) {
  double total = 0;
  for (size_t r = 0; r < assignment.size(); ++r)
    if (assignment[r] >= 0) total += cost(static_cast<Eigen::Index>(r), assignment[r]);
  return total;
}

}  // namespace gs::assign
