#pragma once
/// \file
/// The eigen-decomposition of a real skew-symmetric matrix as that of the Hermitian i H, in real
/// arithmetic (the continuation's projected gyroscopic problem, modal/eigen_solver.cpp).
/// Internal (detail).
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>

namespace vawt::modal::detail {

/// Eigenvalues mu and eigenvectors z of the Hermitian i H for a real skew-symmetric H, in real
/// arithmetic: Householder reflections reduce H to a skew-symmetric tridiagonal T = Q^T H Q (a
/// two-sided reflection keeps skew symmetry: P A P = A + beta (v w^T - w v^T), w = A v), and with
/// D = diag(1, i, i^2, ...) the matrix D^* (i T) D is real symmetric tridiagonal with a zero
/// diagonal and T's subdiagonal, whose eigen-decomposition W diag(mu) W^T is Eigen's tridiagonal
/// QR. Then z = Q D w. The same spectrum as Eigen's complex Hermitian eigensolver on i H (which
/// this replaces: the 17-m sweep's frequencies unchanged to the digits printed by bench_modal) in
/// real arithmetic; eigenvectors are formed only when asked for, one at a time. Measured in perf
/// profiles of the 17-m continuation sweep: about 450 samples against 740 (40 % less).
class SkewEigen {
 public:
  explicit SkewEigen(Eigen::MatrixXd A) : n_(A.rows()), V_(A.rows(), A.rows()), beta_(A.rows()) {
    V_.setZero();
    beta_.setZero();
    Eigen::VectorXd sub = Eigen::VectorXd::Zero(std::max<Eigen::Index>(n_ - 1, 0));
    Eigen::VectorXd w;
    for (Eigen::Index j = 0; j + 1 < n_; ++j) {
      const Eigen::Index m = n_ - j - 1;
      auto x = A.col(j).tail(m);
      const double xn = x.norm();
      if (m == 1 || xn == 0.0) {
        sub(j) = m == 1 ? x(0) : 0.0;
        continue;
      }
      const double alpha = x(0) > 0.0 ? -xn : xn;
      auto v = V_.col(j).tail(m);
      v = x;
      v(0) -= alpha;
      const double vv = v.squaredNorm();
      if (!(vv > 0.0)) {
        sub(j) = x(0);
        continue;
      }
      beta_(j) = 2.0 / vv;
      auto A22 = A.bottomRightCorner(m, m);
      w.noalias() = A22 * v;
      A22.noalias() += beta_(j) * (v * w.transpose() - w * v.transpose());
      sub(j) = alpha;
      x.setZero();
      x(0) = alpha;
    }
    tri_.computeFromTridiagonal(Eigen::VectorXd::Zero(n_), sub, Eigen::ComputeEigenvectors);
  }
  bool ok() const { return tri_.info() == Eigen::Success; }
  /// mu, ascending.
  const Eigen::VectorXd& values() const { return tri_.eigenvalues(); }
  /// The unit eigenvector of i H for values()(q).
  Eigen::VectorXcd vector(Eigen::Index q) const {
    Eigen::VectorXd re = Eigen::VectorXd::Zero(n_), im = Eigen::VectorXd::Zero(n_);
    const auto wq = tri_.eigenvectors().col(q);
    for (Eigen::Index j = 0; j < n_; ++j) {
      switch (j % 4) {  // i^j w_j
        case 0:
          re(j) = wq(j);
          break;
        case 1:
          im(j) = wq(j);
          break;
        case 2:
          re(j) = -wq(j);
          break;
        default:
          im(j) = -wq(j);
          break;
      }
    }
    // z = P_0 P_1 ... P_{n-3} (D w): the reflections in reverse order
    for (Eigen::Index j = n_ - 2; j >= 0; --j) {
      if (beta_(j) == 0.0) continue;
      const Eigen::Index m = n_ - j - 1;
      const auto v = V_.col(j).tail(m);
      re.tail(m) -= (beta_(j) * v.dot(re.tail(m))) * v;
      im.tail(m) -= (beta_(j) * v.dot(im.tail(m))) * v;
    }
    Eigen::VectorXcd z(n_);
    z.real() = re;
    z.imag() = im;
    return z;
  }

 private:
  Eigen::Index n_;
  Eigen::MatrixXd V_;     ///< Householder vector of reflection j in column j, rows j+1..n-1
  Eigen::VectorXd beta_;  ///< its 2 / |v|^2 (0: no reflection)
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tri_;
};

}  // namespace vawt::modal::detail
