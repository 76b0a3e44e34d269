#include "modal/eigen_solver.hpp"

#include <Spectra/GenEigsSolver.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "beam/saddle_solver.hpp"
#include "core/error.hpp"

namespace vawt::modal {

using beam::SparseMatrix;
using core::format_number;
using core::NumericalError;

void normalize_shape(Eigen::VectorXcd& shape) {
  Eigen::Index best = -1;
  double best_abs = -1.0;
  for (Eigen::Index i = 0; i < shape.size(); ++i) {
    const int c = static_cast<int>(i % 6);
    if (c != beam::kU && c != beam::kV && c != beam::kW) continue;
    if (std::abs(shape(i)) > best_abs) {
      best_abs = std::abs(shape(i));
      best = i;
    }
  }
  if (best >= 0 && best_abs > 0.0) shape /= shape(best);
}

namespace {

/// Keeps one eigenvalue of each conjugate pair (Im >= 0), sorted by omega, the first `modes`.
ModalResult collect(double omega_rotor, const Eigen::VectorXcd& lambda,
                    const Eigen::MatrixXcd& vectors_d, int modes, int n_elem) {
  std::vector<Eigen::Index> keep;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    const double scale = std::abs(lambda(k));
    // positive-frequency member of a pair; real eigenvalues (divergence) kept if Re >= 0
    if (lambda(k).imag() > 1e-9 * scale ||
        (std::abs(lambda(k).imag()) <= 1e-9 * scale && lambda(k).real() >= 0.0)) {
      keep.push_back(k);
    }
  }
  std::stable_sort(keep.begin(), keep.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(lambda(a).imag()) < std::abs(lambda(b).imag());
  });
  ModalResult res;
  res.rotor_speed = omega_rotor;
  const Eigen::Index nD = vectors_d.rows();
  for (Eigen::Index k : keep) {
    if (static_cast<int>(res.modes.size()) >= modes) break;
    Mode m;
    m.lambda = lambda(k);
    m.omega = std::abs(lambda(k).imag());
    const double mag = std::abs(lambda(k));
    m.damping_ratio = mag > 0.0 ? -lambda(k).real() / mag : 0.0;
    m.shape = Eigen::VectorXcd::Zero(6 * (n_elem + 1));
    m.shape.segment(6, nD) = vectors_d.col(k);
    normalize_shape(m.shape);
    res.modes.push_back(std::move(m));
  }
  return res;
}

/// Spectra operator y = (A - sigma E)^-1 E x on the state (d, v).
class ShiftInvertOp {
 public:
  using Scalar = double;
  ShiftInvertOp(const beam::SaddlePointSolver& solver, const SparseMatrix& M, const SparseMatrix& C,
                double sigma, Eigen::Index nF)
      : solver_(solver),
        M_(M),
        C_(C),
        sigma_(sigma),
        nD_(M.rows()),
        rhs_(Eigen::VectorXd::Zero(nF + M.rows())) {}
  Eigen::Index rows() const { return 2 * nD_; }
  Eigen::Index cols() const { return 2 * nD_; }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> y1(x_in, nD_);
    Eigen::Map<const Eigen::VectorXd> y2(x_in + nD_, nD_);
    auto tail = rhs_.tail(nD_);
    tail.noalias() = -(M_ * y2);
    tail.noalias() -= C_ * y1;
    if (sigma_ != 0.0) tail.noalias() -= sigma_ * (M_ * y1);
    solver_.solve(rhs_, sol_);
    Eigen::Map<Eigen::VectorXd> d(y_out, nD_);
    Eigen::Map<Eigen::VectorXd> v(y_out + nD_, nD_);
    d = sol_.tail(nD_);
    v = y1 + sigma_ * d;
  }

 private:
  const beam::SaddlePointSolver& solver_;
  const SparseMatrix& M_;
  const SparseMatrix& C_;
  double sigma_;
  Eigen::Index nD_;
  mutable Eigen::VectorXd rhs_, sol_;
};

/// GenEigsSolver that forms only the eigenvectors it is asked for, and only their displacement
/// rows: one member of each conjugate pair is enough, and the velocity half is not needed.
class PartialEigs : public Spectra::GenEigsSolver<ShiftInvertOp> {
 public:
  using Spectra::GenEigsSolver<ShiftInvertOp>::GenEigsSolver;
  /// Ritz vectors k (indices into eigenvalues()), rows [0, rows).
  Eigen::MatrixXcd vectors(const std::vector<Eigen::Index>& k, Eigen::Index rows) const {
    Eigen::MatrixXcd R(this->m_ncv, static_cast<Eigen::Index>(k.size()));
    for (std::size_t j = 0; j < k.size(); ++j) {
      R.col(static_cast<Eigen::Index>(j)) = this->m_ritz_vec.col(k[j]);
    }
    const auto V = this->m_fac.matrix_V().topRows(rows);
    Eigen::MatrixXcd out(rows, R.cols());
    out.real().noalias() = V * R.real();
    out.imag().noalias() = V * R.imag();
    return out;
  }
};

}  // namespace

struct SparseModalSolver::Impl {
  const beam::BeamModel& model;
  beam::SaddlePointSolver solver;
  explicit Impl(const beam::BeamModel& m) : model(m), solver(m) {}
};

SparseModalSolver::SparseModalSolver(const beam::BeamModel& model)
    : impl_(std::make_unique<Impl>(model)) {}
SparseModalSolver::~SparseModalSolver() = default;

ModalResult SparseModalSolver::solve(double omega_rotor, const ModalSettings& settings) {
  const beam::BeamModel& model = impl_->model;
  const double sigma = settings.shift;
  const double w2 = omega_rotor * omega_rotor;
  const double cor = settings.coriolis ? omega_rotor : 0.0;
  const std::string where = "modal solve at Omega = " + format_number(omega_rotor) + " rad/s";
  beam::SaddlePointSolver::Coefficients coeffs;
  coeffs.kd1 = settings.terms.softening ? w2 : 0.0;
  coeffs.kdd1 = settings.terms.stiffening ? w2 : 0.0;
  coeffs.mass = sigma * sigma;
  coeffs.coriolis = sigma * cor;
  impl_->solver.factorize(coeffs, where);

  const SparseMatrix C = cor * model.C1;
  const Eigen::Index nD = model.nD();
  const Eigen::Index n = 2 * nD;
  ShiftInvertOp op(impl_->solver, model.M, C, sigma, model.nF());
  const auto nev = static_cast<Eigen::Index>(std::min<Eigen::Index>(2 * settings.modes, n - 2));
  // Subspace: ncv - nev must be even. The Ritz values come in conjugate pairs (+-i/omega when
  // undamped) and an odd number of unwanted ones splits a pair among the restart shifts: the
  // implicit restarts then stall (seen at Omega = 0 with ncv = 2 nev + 1). nev + max(nev/2, 14)
  // was the fastest measured for the 17-m blade; the cost is the Gram-Schmidt on 2 nD vectors.
  // A failed run is retried with twice the subspace.
  Eigen::Index ncv = settings.subspace > 0 ? static_cast<Eigen::Index>(settings.subspace)
                                           : nev + std::max<Eigen::Index>(nev / 2, 14);
  ncv += (ncv - nev) % 2;
  ncv = std::min<Eigen::Index>(std::max<Eigen::Index>(ncv, nev + 2), n);
  for (int attempt = 0;; ++attempt) {
    PartialEigs eigs(op, nev, ncv);
    eigs.init();  // Spectra's fixed-seed start: results do not depend on call order
    eigs.compute(Spectra::SortRule::LargestMagn, settings.max_iterations, settings.tolerance);
    if (eigs.info() == Spectra::CompInfo::Successful) {
      const Eigen::VectorXcd nu = eigs.eigenvalues();
      // lambda = sigma + 1/nu; keep the member of each pair with Im(lambda) > 0 (Im nu < 0), or
      // a real lambda >= 0 (divergence), sorted by frequency.
      std::vector<Eigen::Index> keep;
      for (Eigen::Index k = 0; k < nu.size(); ++k) {
        const std::complex<double> lam = sigma + 1.0 / nu(k);
        const double tiny = 1e-9 * std::abs(lam);
        if (lam.imag() > tiny || (std::abs(lam.imag()) <= tiny && lam.real() >= 0.0)) {
          keep.push_back(k);
        }
      }
      Eigen::VectorXcd lambda(static_cast<Eigen::Index>(keep.size()));
      for (std::size_t j = 0; j < keep.size(); ++j) {
        lambda(static_cast<Eigen::Index>(j)) = sigma + 1.0 / nu(keep[j]);
      }
      ModalResult res =
          collect(omega_rotor, lambda, eigs.vectors(keep, nD), settings.modes, model.elements());
      res.operations = static_cast<long>(eigs.num_operations());
      return res;
    }
    if (attempt == 2 || ncv == n) {
      throw NumericalError(where + ": Arnoldi (Spectra) did not converge for " +
                           std::to_string(settings.modes) + " modes in " +
                           std::to_string(settings.max_iterations) + " restarts (subspace " +
                           std::to_string(ncv) + ")");
    }
    ncv = std::min<Eigen::Index>(2 * ncv, n);
  }
}

ModalResult solve_dense(const beam::BeamModel& model, double omega_rotor,
                        const ModalSettings& settings) {
  const Eigen::Index nD = model.nD();
  const Eigen::MatrixXd K = beam::condensed_stiffness_dense(
      model, beam::rotating_stiffness(model, omega_rotor, settings.terms));
  const Eigen::MatrixXd M = Eigen::MatrixXd(model.M);
  const Eigen::MatrixXd C = (settings.coriolis ? omega_rotor : 0.0) * Eigen::MatrixXd(model.C1);
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() != Eigen::Success) {
    throw NumericalError("dense modal solve: the mass matrix is not positive definite");
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * nD, 2 * nD);
  A.topRightCorner(nD, nD).setIdentity();
  A.bottomLeftCorner(nD, nD) = -llt.solve(K);
  A.bottomRightCorner(nD, nD) = -llt.solve(C);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  if (es.info() != Eigen::Success) {
    throw NumericalError("dense modal solve at Omega = " + format_number(omega_rotor) +
                         " rad/s: EigenSolver did not converge");
  }
  return collect(omega_rotor, es.eigenvalues(), es.eigenvectors().topRows(nD), settings.modes,
                 model.elements());
}

}  // namespace vawt::modal
