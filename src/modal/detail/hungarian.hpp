#pragma once
/// \file
/// Optimal assignment (Kuhn-Munkres / Hungarian algorithm with potentials, O(n^2 m)).
#include <Eigen/Core>
#include <vector>

namespace vawt::modal::detail {

/// Minimizes sum_i cost(i, assignment[i]) over injective assignments of the n rows to the m >= n
/// columns. Returns the column of each row.
std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost);

}  // namespace vawt::modal::detail
