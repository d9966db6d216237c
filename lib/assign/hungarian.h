#pragma once
// Minimum-cost assignment (the Hungarian method, in its O(n²m) shortest-augmenting-path form with
// dual potentials).
#include <Eigen/Core>
#include <vector>

namespace gs::assign {

// Minimum total cost assignment on a rows × cols cost matrix (rectangular allowed). Returns, for
// each row, the assigned column or -1. Exactly min(rows, cols) rows are assigned, each column to at
// most one row. Costs must be finite (throws gs::Error otherwise).
//
// Determinism: the result is a pure function of the matrix. Among equal-cost alternatives the
// algorithm keeps the first one found when scanning columns (and, for more rows than columns,
// rows) in increasing index order, so an unchanged input always gives the same answer.
std::vector<int> hungarian(const Eigen::MatrixXd& cost);

// Total cost of an assignment as returned by hungarian() (rows with -1 contribute nothing).
double assignment_cost(const Eigen::MatrixXd& cost, const std::vector<int>& assignment);

}  // namespace gs::assign
