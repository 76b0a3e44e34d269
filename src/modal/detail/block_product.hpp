#pragma once
/// \file
/// Products of a real sparse matrix with a block of dense columns, Y = A X (and Y = A X + B Z),
/// evaluated with the block's rows contiguous (row-major copies of X and Y): Eigen's kernel for
/// a column-major sparse A then updates a whole row of Y per non-zero, vectorized across the
/// columns, instead of one scattered scalar update per non-zero and column. Measured on a 17-m
/// mirror class (1101 rows, 3291 non-zeros in M, 18 columns; `bench_modal 0 products`): 49-53 us
/// column-major, 18 us for the row-major product itself, 36 us with the two copies. For a
/// column-major A each entry of Y is accumulated over the same non-zeros in the same order either
/// way, so the results are the same bits (the benchmark prints the difference: 0); a transposed
/// (row-major) operand, as K_FD^T in the continuation, is summed in another order: equal to
/// round-off.
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace vawt::modal::detail {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A X for a column-major sparse A and a dense block X (columns of any count).
template <class Sparse, class Dense>
Eigen::MatrixXd block_product(const Sparse& A, const Dense& X) {
  const RowMatrix Xr = X;
  RowMatrix Yr(A.rows(), Xr.cols());
  Yr.noalias() = A * Xr;
  return Yr;
}

/// A X + B Z (two sparse products summed in that order).
template <class SparseA, class DenseX, class SparseB, class DenseZ>
Eigen::MatrixXd block_product_sum(const SparseA& A, const DenseX& X, const SparseB& B,
                                  const DenseZ& Z) {
  const RowMatrix Xr = X, Zr = Z;
  RowMatrix Yr(A.rows(), Xr.cols());
  Yr.noalias() = A * Xr;
  Yr.noalias() += B * Zr;
  return Yr;
}

}  // namespace vawt::modal::detail
