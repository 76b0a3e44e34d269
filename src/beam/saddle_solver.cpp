#include "beam/saddle_solver.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vawt::beam {

namespace {

/// Values of `part` on the pattern of `pattern` (part's pattern must be a subset).
Eigen::VectorXd values_on_pattern(const SparseMatrix& pattern, const SparseMatrix& part) {
  SparseMatrix sum = 0.0 * pattern + part;  // union pattern == pattern
  sum.makeCompressed();
  if (sum.nonZeros() != pattern.nonZeros()) {
    throw core::NumericalError("saddle-point solver: matrix pattern mismatch");
  }
  return Eigen::Map<const Eigen::VectorXd>(sum.valuePtr(), sum.nonZeros());
}

}  // namespace

SaddlePointSolver::SaddlePointSolver(const BeamModel& model, const SparseMatrix& extra)
    : SaddlePointSolver(full_system(model), extra) {}

SaddlePointSolver::SaddlePointSolver(const MixedSystem& model, const SparseMatrix& extra) {
  const Eigen::Index nF = model.nF();
  const Eigen::Index nD = model.nD();
  // Banded order: node by node, a node's D unknowns before its F unknowns.
  std::vector<std::pair<long, Eigen::Index>> key;  // (2 node + kind, original index)
  for (Eigen::Index k = 0; k < nF; ++k)
    key.emplace_back(2L * model.f_node[static_cast<std::size_t>(k)] + 1, k);
  for (Eigen::Index k = 0; k < nD; ++k)
    key.emplace_back(2L * model.d_node[static_cast<std::size_t>(k)], nF + k);
  std::stable_sort(key.begin(), key.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  Eigen::VectorXi p(nF + nD);
  for (std::size_t pos = 0; pos < key.size(); ++pos) {
    p(key[pos].second) = static_cast<int>(pos);
  }
  perm_ = Eigen::PermutationMatrix<Eigen::Dynamic>(p);

  const SparseMatrix zero_d(nD, nD);
  const SparseMatrix extra_d = extra.rows() == nD ? extra : zero_d;
  auto permuted = [&](const SparseMatrix& S) {
    SparseMatrix out = perm_ * S * perm_.transpose();
    out.makeCompressed();
    return out;
  };
  // Union pattern: every D-block term with a unit placeholder value.
  auto ones = [](SparseMatrix A) {
    for (int k = 0; k < A.outerSize(); ++k) {
      for (SparseMatrix::InnerIterator it(A, k); it; ++it)
        it.valueRef() = 1.0;
    }
    return A;
  };
  const SparseMatrix d_pattern = ones(model.KD1) + ones(model.KDD1) + ones(model.M) +
                                 ones(model.C1) + ones(extra_d) + ones(model.KDDg);
  Sp_ = permuted(saddle_point(model.K_FF, model.K_FD, d_pattern));
  base_ = values_on_pattern(Sp_, permuted(saddle_point(model.K_FF, model.K_FD, zero_d)));
  auto d_only = [&](const SparseMatrix& D) {
    SparseMatrix S(nF + nD, nF + nD);
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < D.outerSize(); ++k) {
      for (SparseMatrix::InnerIterator it(D, k); it; ++it) {
        t.emplace_back(nF + it.row(), nF + it.col(), it.value());
      }
    }
    S.setFromTriplets(t.begin(), t.end());
    return values_on_pattern(Sp_, permuted(S));
  };
  kd1_ = d_only(model.KD1);
  kdd1_ = d_only(model.KDD1);
  kddg_ = d_only(model.KDDg);
  mass_ = d_only(model.M);
  cor_ = d_only(model.C1);
  extra_ = d_only(extra_d);

  // Keep the banded order: no fill-reducing reordering, no postorder.
  ldlt_.cholmod().nmethods = 1;
  ldlt_.cholmod().method[0].ordering = CHOLMOD_NATURAL;
  ldlt_.cholmod().postorder = 0;
  ldlt_.cholmod().print = 0;  // zero pivots are reported through info(), not printed
  lu_.umfpackControl()(UMFPACK_ORDERING) = UMFPACK_ORDERING_NONE;
  lu_.umfpackControl()(UMFPACK_IRSTEP) = 0;
}

void SaddlePointSolver::factorize(const Coefficients& c, const std::string& what) {
  Eigen::Map<Eigen::VectorXd> v(Sp_.valuePtr(), Sp_.nonZeros());
  v = base_ + c.kd1 * kd1_ + c.kdd1 * kdd1_ + c.mass * mass_ + c.coriolis * cor_ +
      c.extra * extra_ + c.kddg * kddg_;
  use_ldlt_ = false;
  if (c.coriolis == 0.0) {
    if (!ldlt_analyzed_) {
      ldlt_.analyzePattern(Sp_);
      ldlt_analyzed_ = true;
    }
    ldlt_.factorize(Sp_);
    if (ldlt_.info() == Eigen::Success) {
      // Accept the unpivoted factorization only if it solves accurately: normwise backward error
      // |S x - b| / (|S| |x| + |b|) of a test solve, max norms.
      const Eigen::VectorXd b = Eigen::VectorXd::Ones(Sp_.rows());
      const Eigen::VectorXd x = ldlt_.solve(b);
      Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(Sp_.rows());
      for (int k = 0; k < Sp_.outerSize(); ++k) {
        for (SparseMatrix::InnerIterator it(Sp_, k); it; ++it) {
          row_sum(it.row()) += std::abs(it.value());
        }
      }
      const double eta = (Sp_ * x - b).lpNorm<Eigen::Infinity>() /
                         (row_sum.maxCoeff() * x.lpNorm<Eigen::Infinity>() + 1.0);
      use_ldlt_ = x.allFinite() && eta < 1e-13;
    }
  }
  if (!use_ldlt_) {
    if (!lu_analyzed_) {
      lu_.analyzePattern(Sp_);
      lu_analyzed_ = true;
    }
    lu_.factorize(Sp_);
    if (lu_.info() != Eigen::Success) {
      throw core::NumericalError(what + ": the saddle-point matrix is singular (UMFPACK)");
    }
  }
}

void SaddlePointSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  bp_ = perm_ * b;
  if (use_ldlt_) {
    xp_ = ldlt_.solve(bp_);
  } else {
    xp_ = lu_.solve(bp_);
  }
  x = perm_.transpose() * xp_;
}

void SaddlePointSolver::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const {
  Bp_ = perm_ * B;
  if (use_ldlt_) {
    Xp_ = ldlt_.solve(Bp_);
  } else {
    Xp_ = lu_.solve(Bp_);
  }
  X = perm_.transpose() * Xp_;
}

Eigen::VectorXd SaddlePointSolver::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x;
  solve(b, x);
  return x;
}

SparseMatrix SaddlePointSolver::matrix() const {
  return perm_.transpose() * Sp_ * perm_;
}

}  // namespace vawt::beam
