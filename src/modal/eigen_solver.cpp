#include "modal/eigen_solver.hpp"

#include <Spectra/GenEigsSolver.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>

#include "beam/saddle_solver.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "modal/detail/block_product.hpp"
#include "modal/detail/skew_eigen.hpp"

namespace vawt::modal {

using beam::SparseMatrix;
using core::format_number;
using core::NumericalError;

const char* to_string(ModeKind kind) {
  switch (kind) {
    case ModeKind::divergence:
      return "divergence";
    case ModeKind::flutter:
      return "flutter";
    case ModeKind::oscillatory:
      break;
  }
  return "ok";
}

ModeKind classify(std::complex<double> lambda) {
  const double mag = std::abs(lambda);
  if (!(std::abs(lambda.real()) > kUnstableRatio * mag)) return ModeKind::oscillatory;
  // Real pairs +-a have Im lambda of round-off size; a flutter quadruple has both parts.
  return std::abs(lambda.imag()) <= kUnstableRatio * mag ? ModeKind::divergence : ModeKind::flutter;
}

ModeKind ModalResult::status() const {
  for (const Mode& m : modes) {
    if (m.kind != ModeKind::oscillatory) return m.kind;
  }
  return ModeKind::oscillatory;
}

void normalize_shape(Eigen::VectorXcd& shape) {
  // compared in |.|^2: std::abs of a complex is a hypot call, measured 4 % of a Campbell sweep
  Eigen::Index best = -1;
  double best_abs2 = -1.0;
  for (Eigen::Index i = 0; i < shape.size(); ++i) {
    const int c = static_cast<int>(i % 6);
    if (c != beam::kU && c != beam::kV && c != beam::kW) continue;
    if (std::norm(shape(i)) > best_abs2) {
      best_abs2 = std::norm(shape(i));
      best = i;
    }
  }
  if (best >= 0 && best_abs2 > 0.0) shape /= shape(best);
}

namespace {

/// The engines' order: nearest the shift first (what shift-invert Arnoldi converges to).
void sort_modes(std::vector<Mode>& modes, double sigma) {
  std::stable_sort(modes.begin(), modes.end(), [sigma](const Mode& a, const Mode& b) {
    return std::abs(a.lambda - sigma) < std::abs(b.lambda - sigma);
  });
}

/// Modes from eigenvalues and eigenvectors of a system's D unknowns (one per column), expanded to
/// the whole blade's node vectors; ascending in omega.
/// n_elem < 0: no hub padding (the shape is expand_D times the vector).
std::vector<Mode> make_modes(const Eigen::VectorXcd& lambda, const Eigen::MatrixXcd& vectors_d,
                             const std::vector<double>& residual, const SparseMatrix& expand_D,
                             int n_elem, double sigma) {
  std::vector<Mode> out;
  const Eigen::Index nD_full = expand_D.rows();
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    Mode m;
    m.lambda = lambda(k);
    m.omega = std::abs(lambda(k).imag());
    const double mag = std::abs(lambda(k));
    m.damping_ratio = mag > 0.0 ? -lambda(k).real() / mag : 0.0;
    m.kind = classify(lambda(k));
    if (m.kind == ModeKind::divergence) m.omega = 0.0;
    m.residual = residual[static_cast<std::size_t>(k)];
    const Eigen::Index pad = n_elem < 0 ? 0 : 6;
    m.shape = Eigen::VectorXcd::Zero(nD_full + 2 * pad);
    Eigen::VectorXcd full(nD_full);
    full.real() = expand_D * vectors_d.col(k).real();
    full.imag() = expand_D * vectors_d.col(k).imag();
    m.shape.segment(pad, nD_full) = full;
    normalize_shape(m.shape);
    out.push_back(std::move(m));
  }
  sort_modes(out, sigma);
  return out;
}

/// Indices of the member of each conjugate pair with Im(lambda) > 0, or a real lambda >= 0
/// (divergence).
std::vector<Eigen::Index> positive_members(const Eigen::VectorXcd& lambda) {
  std::vector<Eigen::Index> keep;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    const double tiny = 1e-9 * std::abs(lambda(k));
    if (lambda(k).imag() > tiny ||
        (std::abs(lambda(k).imag()) <= tiny && lambda(k).real() >= 0.0)) {
      keep.push_back(k);
    }
  }
  return keep;
}

/// Takes the rigid-body pair of sys.rigid_body out of keep (vec: keep's shapes, D rows): a Ritz
/// vector with a mass-weighted MAC >= kRigidBodyMac with the rigid motion. Without prestress its
/// eigenvalue is a defective double zero, which converges only to about the square root of the
/// Ritz tolerance (|lambda| ~ 3e-4 1/s, residual 0.08, measured on a small rotor): it is not a
/// mode, and its residual is not checked. The elastic eigenvalues are not affected (shift-invert
/// keeps every eigenvalue; their own residuals are checked).
void drop_rigid_body(const beam::MixedSystem& sys, const Eigen::MatrixXcd& vec,
                     std::vector<Eigen::Index>& keep) {
  const Eigen::VectorXcd g = sys.rigid_body.cast<std::complex<double>>();
  const Eigen::VectorXcd Mg = sys.M * g;
  const double gg = std::real(g.dot(Mg));
  std::vector<Eigen::Index> out;
  for (std::size_t j = 0; j < keep.size(); ++j) {
    const Eigen::VectorXcd x = vec.col(static_cast<Eigen::Index>(j));
    const double xx = std::real(x.dot(sys.M * x));
    const double mac = std::norm(Mg.dot(x)) / (gg * xx);
    if (!(mac >= kRigidBodyMac)) out.push_back(keep[j]);
  }
  keep = std::move(out);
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

/// One system (the whole blade or a mirror class) with its factorization workspace.
struct ClassSolver {
  beam::MixedSystem system;
  beam::SaddlePointSolver solver;
  /// Continuation (SparseModalSolver::set_continuation): the D rows of the last solve's
  /// eigenvectors (the wanted modes and kGuardModes above them; no columns: none yet), and how
  /// many modes the mirror-class split asked this class for last time (0: none yet).
  Eigen::MatrixXcd basis_d;
  /// The eigenvectors (D rows, scaled to unit norm) and eigenvalues [1/s] of up to the last
  /// kHistory speeds (newest first) and those speeds [rad/s], for the extrapolated start of
  /// continue_at.
  std::vector<Eigen::MatrixXcd> hist_d;
  std::vector<Eigen::VectorXcd> hist_lambda;
  std::vector<double> hist_omega;
  int last_want = 0;
  /// Infinity norms of the speed-independent blocks K_FF, K_FD, K_DF and M for the residual
  /// checks (BlockNorms), computed on first use (negative: not yet).
  double fixed_norms[4] = {-1.0, -1.0, -1.0, -1.0};
  void forget() {
    basis_d.resize(0, 0);
    hist_d.clear();
    hist_lambda.clear();
    hist_omega.clear();
  }
  void remember(double omega, const Eigen::MatrixXcd& d, const Eigen::VectorXcd& lambda);
  explicit ClassSolver(beam::MixedSystem s) : system(std::move(s)), solver(system) {}
};

/// Speeds kept for the extrapolated continuation start (3: quadratic extrapolation) [-].
constexpr std::size_t kHistory = 3;

void ClassSolver::remember(double omega, const Eigen::MatrixXcd& d,
                           const Eigen::VectorXcd& lambda) {
  if (!hist_d.empty() && hist_d.front().cols() != d.cols()) forget();
  // unit norm, and the phase that makes the real and imaginary parts orthogonal with the real
  // part the larger (x^T x real and positive): the imaginary part is then what Coriolis adds,
  // not a copy of the real part, and continue_at's real basis keeps it
  basis_d = d;
  for (Eigen::Index j = 0; j < d.cols(); ++j) {
    const std::complex<double> xx = d.col(j).transpose() * d.col(j);
    const double n = d.col(j).norm();
    if (n > 0.0)
      basis_d.col(j) *= (std::abs(xx) > 0.0 ? std::polar(1.0, -0.5 * std::arg(xx)) : 1.0) / n;
  }
  if (!hist_omega.empty() && hist_omega.front() == omega) {
    // the same speed again (a class solved twice): replace it, so that the extrapolation's
    // nodes stay distinct (a repeated node would divide by zero in its Lagrange weights)
    hist_d.front() = basis_d;
    hist_lambda.front() = lambda;
    return;
  }
  hist_d.insert(hist_d.begin(), basis_d);
  hist_lambda.insert(hist_lambda.begin(), lambda);
  hist_omega.insert(hist_omega.begin(), omega);
  if (hist_d.size() > kHistory) {
    hist_d.pop_back();
    hist_lambda.pop_back();
    hist_omega.pop_back();
  }
}

struct SparseModalSolver::Impl {
  const beam::BeamModel* model = nullptr;     ///< null for a given system
  bool symmetric = false;                     ///< the blade is mirror-symmetric
  bool continuation = false;                  ///< warm starts from the previous solve
  std::unique_ptr<ClassSolver> whole;         ///< built on first use (given: at construction)
  std::unique_ptr<ClassSolver> sym, antisym;  ///< built on first use
  explicit Impl(const beam::BeamModel& m) : model(&m), symmetric(beam::is_mirror_symmetric(m)) {}
  explicit Impl(beam::MixedSystem s) : whole(std::make_unique<ClassSolver>(std::move(s))) {}
  /// Elements of the blade, -1 for a given system (shapes without hub padding).
  int n_elem() const { return model != nullptr ? model->elements() : -1; }
  ClassSolver& get(std::unique_ptr<ClassSolver>& slot, int parity) {
    if (!slot) {
      slot = std::make_unique<ClassSolver>(parity == 0 ? beam::full_system(*model)
                                                       : beam::mirror_system(*model, parity));
    }
    return *slot;
  }
};

namespace {

/// Infinity norm (largest absolute row sum) of A, or of its transpose.
double inf_norm(const SparseMatrix& A, bool transpose = false) {
  Eigen::VectorXd sums = Eigen::VectorXd::Zero(transpose ? A.cols() : A.rows());
  for (int k = 0; k < A.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(A, k); it; ++it)
      sums(transpose ? it.col() : it.row()) += std::abs(it.value());
  }
  return sums.size() > 0 ? sums.maxCoeff() : 0.0;
}

/// Backward error of an eigenpair (lambda, d) of one system, d its displacement rows. The force
/// rows come from one application of the shift-invert operator to the exact-eigenvector state
/// (d, lambda d), whose solution is {yF, d} / (lambda - sigma); then both unshifted descriptor
/// equations
///     r_F = K_FF yF + K_FD d,   r_D = K_DF yF + (Kd + lambda C + lambda^2 M) d
/// are evaluated with the matrices themselves (not the factorization), each block row scaled as
/// the normwise backward error of a polynomial eigenpair (Tisseur, Linear Algebra Appl. 309, 2000,
/// Thm. 1; infinity norms): |r| / (sum of |coefficient matrix| |lambda|^k |vector|); the larger
/// of the two is returned. An unconverged or spurious Ritz pair, or one spoilt by a
/// factorization that is nearly singular, shows up here; one extra solve per mode.
/// Infinity norms of the blocks the residual check scales by, computed once per solve.
struct BlockNorms {
  double K_FF = 0.0, K_FD = 0.0, K_DF = 0.0, Kd = 0.0, C = 0.0, M = 0.0;
  BlockNorms(ClassSolver& cs, const SparseMatrix& Kd_, const SparseMatrix& C_)
      : Kd(inf_norm(Kd_)), C(inf_norm(C_)) {
    const beam::MixedSystem& sys = cs.system;
    double* fixed = cs.fixed_norms;
    if (fixed[0] < 0.0) {
      fixed[0] = inf_norm(sys.K_FF);
      fixed[1] = inf_norm(sys.K_FD);
      fixed[2] = inf_norm(sys.K_FD, true);
      fixed[3] = inf_norm(sys.M);
    }
    K_FF = fixed[0];
    K_FD = fixed[1];
    K_DF = fixed[2];
    M = fixed[3];
  }
};

/// y = A x for a real sparse A and complex x (column by column).
Eigen::MatrixXcd mul(const SparseMatrix& A, const Eigen::MatrixXcd& x) {
  Eigen::MatrixXcd y(A.rows(), x.cols());
  y.real() = A * x.real();
  y.imag() = A * x.imag();
  return y;
}
Eigen::MatrixXcd mul_transposed(const SparseMatrix& A, const Eigen::MatrixXcd& x) {
  Eigen::MatrixXcd y(A.cols(), x.cols());
  y.real() = A.transpose() * x.real();
  y.imag() = A.transpose() * x.imag();
  return y;
}

/// Largest |x_i| of a complex vector, from |x_i|^2 (lpNorm<Infinity> takes a hypot per entry).
double max_abs(const Eigen::VectorXcd& x) {
  return x.size() > 0 ? std::sqrt(x.cwiseAbs2().maxCoeff()) : 0.0;
}

/// The backward error of (lambda, {yF, d}) in the unshifted descriptor equations (see
/// eigenpair_residual).
double descriptor_backward_error(const beam::MixedSystem& sys, const SparseMatrix& Kd,
                                 const SparseMatrix& C, const BlockNorms& norm,
                                 std::complex<double> lambda, const Eigen::VectorXcd& yF,
                                 const Eigen::VectorXcd& d) {
  const Eigen::VectorXcd a = mul(sys.K_FF, yF), b = mul(sys.K_FD, d);
  const Eigen::VectorXcd c = mul_transposed(sys.K_FD, yF);
  const Eigen::VectorXcd e = mul(Kd, d);
  const Eigen::VectorXcd g = lambda * mul(C, d), h = lambda * lambda * mul(sys.M, d);
  const double yF_norm = max_abs(yF), d_norm = max_abs(d);
  const double al = std::abs(lambda);
  const double scale_F = norm.K_FF * yF_norm + norm.K_FD * d_norm;
  const double scale_D = norm.K_DF * yF_norm + (norm.Kd + al * norm.C + al * al * norm.M) * d_norm;
  const double rF = scale_F > 0.0 ? max_abs(a + b) / scale_F : 0.0;
  const double rD = scale_D > 0.0 ? max_abs(c + e + g + h) / scale_D : 0.0;
  const double r = std::max(rF, rD);
  return std::isfinite(r) ? r : 1e300;
}

double eigenpair_residual(const ClassSolver& cs, const SparseMatrix& Kd, const SparseMatrix& C,
                          const BlockNorms& norm, double sigma, std::complex<double> lambda,
                          const Eigen::VectorXcd& d, Eigen::VectorXcd& yF) {
  const beam::MixedSystem& sys = cs.system;
  const Eigen::Index nF = sys.nF();
  const Eigen::Index nD = sys.nD();
  yF.resize(nF);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nF + nD), sol;
  for (int part = 0; part < 2; ++part) {
    // state (y1, y2) = (d, lambda d), real and imaginary parts in turn (the operator is real)
    const Eigen::VectorXcd ld = lambda * d;
    const Eigen::VectorXd y1 = part == 0 ? d.real().eval() : d.imag().eval();
    const Eigen::VectorXd y2 = part == 0 ? ld.real().eval() : ld.imag().eval();
    rhs.tail(nD) = -(sys.M * y2) - C * y1 - sigma * (sys.M * y1);
    cs.solver.solve(rhs, sol);
    if (part == 0) {
      yF.real() = sol.head(nF);
    } else {
      yF.imag() = sol.head(nF);
    }
  }
  yF *= lambda - sigma;
  return descriptor_backward_error(sys, Kd, C, norm, lambda, yF, d);
}

/// A pair that failed the residual check, with the distance of the nearest converged eigenvalue
/// from the shift (to move the shift by).
struct ResidualFailure : NumericalError {
  double spacing;
  ResidualFailure(const std::string& what, double d) : NumericalError(what), spacing(d) {}
};

/// Operators of one system at one rotor speed, with S(sigma) factorized.
struct SpeedOperators {
  SparseMatrix C;   ///< Omega C1 (or zero without Coriolis)
  SparseMatrix Kd;  ///< softening, stiffening and gravity-tension terms of the D block
  std::string where;
};

SpeedOperators factorize_at(ClassSolver& cs, double omega_rotor, const ModalSettings& settings,
                            double sigma) {
  const beam::MixedSystem& sys = cs.system;
  const double w2 = omega_rotor * omega_rotor;
  const double cor = settings.coriolis ? omega_rotor : 0.0;
  SpeedOperators ops;
  ops.where = "modal solve at Omega = " + format_number(omega_rotor) + " rad/s" +
              (sys.parity > 0   ? " (symmetric modes)"
               : sys.parity < 0 ? " (antisymmetric modes)"
                                : "");
  beam::SaddlePointSolver::Coefficients coeffs;
  coeffs.kd1 = settings.terms.softening ? w2 : 0.0;
  coeffs.kdd1 = settings.terms.stiffening ? w2 : 0.0;
  coeffs.kddg = settings.terms.stiffening ? 1.0 : 0.0;
  coeffs.mass = sigma * sigma;
  coeffs.coriolis = sigma * cor;
  cs.solver.factorize(coeffs, ops.where);
  ops.C = cor * sys.C1;
  ops.Kd = coeffs.kd1 * sys.KD1 + coeffs.kdd1 * sys.KDD1 + coeffs.kddg * sys.KDDg;
  return ops;
}

/// The `modes` modes of one system nearest sigma at rotor speed omega_rotor. With `remember`,
/// their D and F rows become the system's continuation basis.
std::vector<Mode> solve_at(ClassSolver& cs, int n_elem, double omega_rotor, int modes,
                           const ModalSettings& settings, double sigma, long& operations,
                           bool remember, const SpeedOperators* factorized = nullptr) {
  const beam::MixedSystem& sys = cs.system;
  const SpeedOperators ops =
      factorized != nullptr ? *factorized : factorize_at(cs, omega_rotor, settings, sigma);
  const SparseMatrix& C = ops.C;
  const SparseMatrix& Kd = ops.Kd;
  const std::string& where = ops.where;
  const Eigen::Index nD = sys.nD();
  const Eigen::Index n = 2 * nD;
  ShiftInvertOp op(cs.solver, sys.M, C, sigma, sys.nF());
  auto nev = static_cast<Eigen::Index>(std::min<Eigen::Index>(2 * modes, n - 2));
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
      operations += static_cast<long>(eigs.num_operations());
      const Eigen::VectorXcd nu = eigs.eigenvalues();
      Eigen::VectorXcd lam(nu.size());
      for (Eigen::Index k = 0; k < nu.size(); ++k)
        lam(k) = sigma + 1.0 / nu(k);
      std::vector<Eigen::Index> keep = positive_members(lam);
      if (sys.rigid_body.size() > 0) drop_rigid_body(sys, eigs.vectors(keep, nD), keep);
      // A real pair (divergence) is one mode from two Ritz values, like a conjugate pair, but a
      // pair split at the edge of the wanted set leaves one member out: ask for more.
      if (static_cast<int>(keep.size()) < modes && nev + 2 <= n - 2) {
        nev += 2 * (modes - static_cast<Eigen::Index>(keep.size()));
        nev = std::min<Eigen::Index>(nev, n - 2);
        ncv = std::min<Eigen::Index>(std::max<Eigen::Index>(ncv, nev + 14), n);
        --attempt;
        continue;
      }
      Eigen::VectorXcd kept(static_cast<Eigen::Index>(keep.size()));
      for (std::size_t j = 0; j < keep.size(); ++j)
        kept(static_cast<Eigen::Index>(j)) = lam(keep[j]);
      const Eigen::MatrixXcd vec = eigs.vectors(keep, nD);
      std::vector<double> residual(keep.size());
      const BlockNorms norms(cs, Kd, C);
      for (std::size_t j = 0; j < keep.size(); ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        Eigen::VectorXcd yF;
        residual[j] = eigenpair_residual(cs, Kd, C, norms, sigma, kept(jj), vec.col(jj), yF);
        if (!(residual[j] <= kResidualLimit)) {
          double spacing = 0.0;
          for (Eigen::Index k = 0; k < kept.size(); ++k)
            spacing = std::max(spacing, std::abs(kept(k) - sigma) / static_cast<double>(modes));
          throw ResidualFailure(
              where + ": the eigenpair lambda = " + format_number(kept(jj).real()) +
                  (kept(jj).imag() < 0 ? " - " : " + ") + format_number(std::abs(kept(jj).imag())) +
                  " i 1/s fails the residual check (backward error " + format_number(residual[j]) +
                  ", limit " + format_number(kResidualLimit) + ")",
              spacing);
        }
      }
      if (remember) cs.remember(omega_rotor, vec, kept);
      return make_modes(kept, vec, residual, sys.expand_D, n_elem, sigma);
    }
    if (attempt == 2 || ncv == n) {
      throw NumericalError(where + ": Arnoldi (Spectra) did not converge for " +
                           std::to_string(modes) + " modes in " +
                           std::to_string(settings.max_iterations) + " restarts (subspace " +
                           std::to_string(ncv) + ")");
    }
    ncv = std::min<Eigen::Index>(2 * ncv, n);
  }
}

/// Modes solved above the wanted ones to keep in a continuation basis [-]: a mode coming down
/// from above the wanted set between two speeds is then already in the basis.
constexpr int kGuardModes = 2;
/// Backward error below which a continuation eigenpair counts as converged [-]. The Galerkin
/// projection of the gyroscopic pencil (Hermitian at lambda = i omega) makes the eigenvalue error
/// about the square of the eigenvector's: on the 17-m sweep (368 elements, 0-120 rpm by 1, 12
/// modes) the frequencies agree with the cold path's (Spectra, tolerance 1e-11) to 3.3e-12
/// relative at 1e-8, 1e-7 and 1e-6 alike (the cold path's own error; BENCHMARKS.md), while 1e-8
/// sent 19 of its 234 continuation solves (near the mid-range crossings) to the cold solve. The
/// shapes carry the backward error itself (1e-6 relative at most); the cold path accepts pairs up
/// to kResidualLimit.
constexpr double kContinuationTolerance = 1e-6;
/// The guard modes' backward error above which the step is repeated [-]. The guards are not
/// returned; they start the next speed, where a poor start costs a step, not accuracy. At 1e-6
/// the 17-m sweep fell back to the cold solve 3 times, at 1e-4 never (same frequencies).
constexpr double kGuardTolerance = 1e-4;
/// Block steps before a continuation gives up and the cold Arnoldi solve runs [-].
constexpr int kContinuationSteps = 3;

/// A real basis U of D vectors, M-orthonormal (U^T M U = I), with the force rows UF of its
/// columns (K_FF UF + K_FD U = 0 for columns out of solves with S, and their combinations) and
/// the products the projection and the residuals need (M U, K U = Kd U + K_DF UF, C U and
/// K_FF UF + K_FD U), in preallocated storage: the first k columns are in use.
struct RealBasis {
  Eigen::MatrixXd U, UF, MU, KU, CU, FU;
  Eigen::Index k = 0;
  RealBasis(Eigen::Index nD, Eigen::Index nF, Eigen::Index capacity)
      : U(nD, capacity),
        UF(nF, capacity),
        MU(nD, capacity),
        KU(nD, capacity),
        CU(nD, capacity),
        FU(nF, capacity) {}
};

/// Appends the columns of (td, tf) M-orthonormally: classical Gram-Schmidt in the M inner
/// product, twice, column by column (M u updated by linearity after its one product). A column
/// whose M-norm falls below 1e-8 of its own is dropped (in the span already to round-off: keeping
/// it would amplify the round-off of its F rows, whose equation the residual checks; a
/// correction keeps most of its norm, and the imaginary part of a mode near rest, of the order of
/// Omega / omega, is kept). Then the products of the new columns.
void append_columns(RealBasis& b, const Eigen::MatrixXd& td, const Eigen::MatrixXd& tf,
                    const beam::MixedSystem& sys, const SpeedOperators& ops) {
  const Eigen::Index k0 = b.k;
  const Eigen::MatrixXd Mt = detail::block_product(sys.M, td);
  Eigen::VectorXd u, f, Mu, h;
  for (Eigen::Index j = 0; j < td.cols() && b.k < b.U.cols(); ++j) {
    u = td.col(j);
    f = tf.col(j);
    Mu = Mt.col(j);
    const double n0 = std::sqrt(std::max(u.dot(Mu), 0.0));
    if (!(n0 > 0.0) || !std::isfinite(n0)) continue;
    for (int pass = 0; pass < 2 && b.k > 0; ++pass) {
      h.noalias() = b.U.leftCols(b.k).transpose() * Mu;
      u.noalias() -= b.U.leftCols(b.k) * h;
      f.noalias() -= b.UF.leftCols(b.k) * h;
      Mu.noalias() -= b.MU.leftCols(b.k) * h;
    }
    const double n1 = std::sqrt(std::max(u.dot(Mu), 0.0));
    if (!(n1 > 1e-8 * n0)) continue;
    b.U.col(b.k) = u / n1;
    b.UF.col(b.k) = f / n1;
    b.MU.col(b.k) = Mu / n1;
    ++b.k;
  }
  const Eigen::Index kn = b.k - k0;
  const auto U = b.U.middleCols(k0, kn);
  const auto UF = b.UF.middleCols(k0, kn);
  b.KU.middleCols(k0, kn) = detail::block_product_sum(ops.Kd, U, sys.K_FD.transpose(), UF);
  b.CU.middleCols(k0, kn) = detail::block_product(ops.C, U);
  b.FU.middleCols(k0, kn) = detail::block_product_sum(sys.K_FF, UF, sys.K_FD, U);
}

/// Start vectors and eigenvalues at omega from the last speeds: each mode of the newest speed is
/// matched to the mode of each older speed whose eigenvalue is nearest, if that one is clearly
/// nearest (under a quarter of the distance to the next) and its vector parallel (|cos| > 0.9,
/// the phase aligned; the vectors are stored with unit norm); vector and eigenvalue are then
/// extrapolated to omega by the Lagrange polynomial through their speeds (quadratic with three
/// speeds). The modes vary smoothly with the speed away from crossings, so the start's error
/// drops from O(h) (the last vectors, h the speed step) to O(h^3); a mode without a clear match
/// (near a crossing) starts from its newest vector.
void extrapolated_start(const ClassSolver& cs, double omega, Eigen::MatrixXcd& X,
                        Eigen::VectorXcd& lam) {
  static_assert(kHistory == 3, "the one-pass vector extrapolation below takes at most 3 speeds");
  X = cs.hist_d.front();
  lam = cs.hist_lambda.front();
  const std::size_t h = cs.hist_d.size();
  if (h < 2) return;
  // Lagrange weights at omega of the nodes hist_omega[0..h-1]
  std::vector<double> w(h, 1.0);
  for (std::size_t a = 0; a < h; ++a) {
    for (std::size_t b = 0; b < h; ++b) {
      if (a != b) w[a] *= (omega - cs.hist_omega[b]) / (cs.hist_omega[a] - cs.hist_omega[b]);
    }
  }
  std::vector<Eigen::Index> match(h);
  std::vector<std::complex<double>> phase(h);
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    const auto x0 = cs.hist_d[0].col(j);
    const std::complex<double> l0 = cs.hist_lambda[0](j);
    bool matched = true;
    for (std::size_t a = 1; a < h && matched; ++a) {
      const Eigen::VectorXcd& L = cs.hist_lambda[a];
      Eigen::Index best = -1;
      double d1 = 1e300, d2 = 1e300;
      for (Eigen::Index c = 0; c < L.size(); ++c) {
        const double d = std::abs(L(c) - l0);
        if (d < d1) {
          d2 = d1;
          d1 = d;
          best = c;
        } else if (d < d2) {
          d2 = d;
        }
      }
      if (best < 0 || !(d1 < 0.25 * d2)) {
        matched = false;
        break;
      }
      const std::complex<double> ip = cs.hist_d[a].col(best).dot(x0);  // H_c^H x0
      if (!(std::norm(ip) > 0.81)) {
        matched = false;
        break;
      }
      match[a] = best;
      phase[a] = ip / std::abs(ip);  // H_c's phase to x0's
    }
    if (!matched) continue;
    lam(j) = w[0] * l0;
    for (std::size_t a = 1; a < h; ++a)
      lam(j) += w[a] * cs.hist_lambda[a](match[a]);
    // one pass over the column (the history is about 0.5 MB per system, mostly outside L1)
    if (h == 3) {
      X.col(j) = w[0] * x0 + (w[1] * phase[1]) * cs.hist_d[1].col(match[1]) +
                 (w[2] * phase[2]) * cs.hist_d[2].col(match[2]);
    } else {
      X.col(j) = w[0] * x0 + (w[1] * phase[1]) * cs.hist_d[1].col(match[1]);
    }
  }
}

/// The real block S(sigma)^-1 {0; -(lambda M + C + sigma M) x} of complex pairs (lambda_j, x_j),
/// x given as XX = [Re X, Im X]: the shift-invert operator applied to the states (x, lambda x),
/// x / (lambda - sigma) for an exact eigenpair; its real and imaginary parts are the columns of
/// td (D rows) and tf (F rows), in XX's order (S(sigma) is real). One multi-right-hand-side solve.
void block_step(const ClassSolver& cs, const SpeedOperators& ops, double sigma,
                const Eigen::MatrixXd& XX, const Eigen::VectorXcd& lam, Eigen::MatrixXd& td,
                Eigen::MatrixXd& tf, long& operations) {
  const beam::MixedSystem& sys = cs.system;
  const Eigen::Index nF = sys.nF(), nD = sys.nD(), p = lam.size();
  const Eigen::MatrixXd MX = detail::block_product(sys.M, XX);
  const Eigen::MatrixXd CX = detail::block_product(ops.C, XX);
  Eigen::MatrixXd rhs(nF + nD, 2 * p), sol;
  rhs.topRows(nF).setZero();
  for (Eigen::Index j = 0; j < p; ++j) {
    const double a = lam(j).real() + sigma, b = lam(j).imag();
    // -((a + i b) M + C) (xr + i xi), real and imaginary parts
    rhs.col(j).tail(nD) = -(a * MX.col(j) - b * MX.col(p + j) + CX.col(j));
    rhs.col(p + j).tail(nD) = -(a * MX.col(p + j) + b * MX.col(j) + CX.col(p + j));
  }
  cs.solver.solve(rhs, sol);
  operations += 2 * p;
  td = sol.bottomRows(nD);
  tf = sol.topRows(nF);
}

/// max_i |a_i + i b_i|^2 over two real columns.
template <class A, class B>
double max_abs2(const A& a, const B& b) {
  return (a.cwiseAbs2() + b.cwiseAbs2()).maxCoeff();
}

/// Continuation solve of one system: the `modes` modes nearest sigma from the modes of the last
/// speeds (wanted + kGuardModes, extrapolated in speed), by block shift-invert steps with the one
/// factorization of S(sigma) at this speed and a Galerkin (Rayleigh-Ritz) projection of the
/// gyroscopic equations. Every basis vector u comes out of a solve with S, so it carries its
/// force rows uF with K_FF uF + K_FD u = 0, and the condensed stiffness acts as
/// K u = Kd u + K_DF uF without K_FF^-1. A step:
///   1. first step: the block of the start pairs (x_j, lambda_j) through the shift-invert
///      operator (one multi-right-hand-side solve, block_step); later steps: the corrections
///      S(sigma)^-1 {0; r_D} of the pairs not yet converged (one solve); the real and imaginary
///      parts appended M-orthonormally to a real basis U;
///   2. the projected problem (lambda^2 I + lambda U^T C U + U^T K U) y = 0 with U^T K U = R^T R
///      (Cholesky; not positive definite, a divergence near: the cold solve answers) is the
///      eigenproblem of the real skew-symmetric H = [0 R; -R^T -U^T C U] (H z = lambda z with
///      z = {R y; lambda y}): i H is Hermitian, so the Ritz values lie on the imaginary axis, as
///      the undamped rotor's eigenvalues do while K is positive definite;
///   3. the Ritz pairs nearest sigma (wanted + guards) and their backward errors in the unshifted
///      descriptor equations (the cold path's formula, descriptor_backward_error, on the pair's D
///      and F rows, with the matrices themselves);
///   4. done when every wanted pair is below kContinuationTolerance and every guard below
///      kGuardTolerance, else the next step corrects the others.
/// Returns false (and the caller solves cold, with this factorization) if the projected stiffness
/// is not positive definite, fewer modes than wanted appear, or kContinuationSteps steps do not
/// converge. A mode that does not oscillate (flutter) cannot pass: its eigenvalue is off the axis.
bool continue_at(ClassSolver& cs, const SpeedOperators& ops, int n_elem, double omega_rotor,
                 int modes, const ModalSettings& settings, long& operations,
                 std::vector<Mode>& out) {
  const beam::MixedSystem& sys = cs.system;
  const double sigma = settings.shift;
  const BlockNorms norms(cs, ops.Kd, ops.C);
  const Eigen::Index nF = sys.nF(), nD = sys.nD();
  const int keep_n = std::min<int>(modes + kGuardModes, static_cast<int>(cs.basis_d.cols()));
  Eigen::MatrixXcd X;
  Eigen::VectorXcd lam;
  extrapolated_start(cs, omega_rotor, X, lam);
  Eigen::MatrixXd XX(nD, 2 * X.cols());  // [Re X, Im X]
  XX.leftCols(X.cols()) = X.real();
  XX.rightCols(X.cols()) = X.imag();
  const std::complex<double> I(0.0, 1.0);
  RealBasis basis(nD, nF, 2 * static_cast<Eigen::Index>(keep_n) * kContinuationSteps);
  Eigen::MatrixXd td, tf, open_r;  // open_r: residuals r_D of the pairs not yet converged
  for (int step = 0; step < kContinuationSteps; ++step) {
    if (step == 0) {
      block_step(cs, ops, sigma, XX, lam, td, tf, operations);
    } else {
      // corrections t = S(sigma)^-1 {0; r_D} (residual inverse iteration, Neumaier, SIAM J.
      // Numer. Anal. 22, 1985): with x in the basis, the span of {x, T x} without the
      // cancellation of T x - x / lambda
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nF + nD, open_r.cols()), sol;
      rhs.bottomRows(nD) = open_r;
      cs.solver.solve(rhs, sol);
      operations += open_r.cols();
      td = sol.bottomRows(nD);
      tf = sol.topRows(nF);
    }
    append_columns(basis, td, tf, sys, ops);
    const Eigen::Index k = basis.k;
    if (k < 2 * modes) return false;
    const auto U = basis.U.leftCols(k);
    Eigen::MatrixXd Kp = U.transpose() * basis.KU.leftCols(k);
    Eigen::MatrixXd Cp = U.transpose() * basis.CU.leftCols(k);
    // symmetric and skew in exact arithmetic (K, M symmetric, C skew); U^T M U = I
    Kp = (0.5 * (Kp + Kp.transpose())).eval();
    Cp = (0.5 * (Cp - Cp.transpose())).eval();
    const Eigen::LLT<Eigen::MatrixXd> llt(Kp);
    if (llt.info() != Eigen::Success) return false;
    const Eigen::MatrixXd R = llt.matrixU();
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2 * k, 2 * k);
    H.topRightCorner(k, k) = R;
    H.bottomLeftCorner(k, k) = -R.transpose();
    H.bottomRightCorner(k, k) = -Cp;
    const detail::SkewEigen es(std::move(H));
    if (!es.ok()) return false;
    // i H z = mu z: lambda = -i mu; the positive-frequency members have mu < 0
    std::vector<Eigen::Index> pos;
    for (Eigen::Index q = 0; q < 2 * k; ++q) {
      if (es.values()(q) < 0.0) pos.push_back(q);
    }
    auto lam_of = [&](Eigen::Index q) { return -I * es.values()(q); };
    std::stable_sort(pos.begin(), pos.end(), [&](Eigen::Index a, Eigen::Index b) {
      return std::abs(lam_of(a) - sigma) < std::abs(lam_of(b) - sigma);
    });
    if (static_cast<int>(pos.size()) < modes) return false;
    const int p = std::min<int>(keep_n, static_cast<int>(pos.size()));
    Eigen::MatrixXd YY(k, 2 * p);  // [Re Y, Im Y], y = z's lower half / lambda
    lam.resize(p);
    for (int j = 0; j < p; ++j) {
      const Eigen::Index q = pos[static_cast<std::size_t>(j)];
      lam(j) = lam_of(q);
      const Eigen::VectorXcd y = es.vector(q).tail(k) / lam(j);
      YY.col(j) = y.real();
      YY.col(p + j) = y.imag();
    }
    XX.noalias() = U * YY;
    const Eigen::MatrixXd XF = basis.UF.leftCols(k) * YY;
    const Eigen::MatrixXd KX = basis.KU.leftCols(k) * YY;
    const Eigen::MatrixXd CX = basis.CU.leftCols(k) * YY;
    const Eigen::MatrixXd MX = basis.MU.leftCols(k) * YY;
    const Eigen::MatrixXd FX = basis.FU.leftCols(k) * YY;
    // the descriptor residuals of all p pairs: r_D = K_DF xF + (Kd + lambda C + lambda^2 M) x,
    // r_F = K_FF xF + K_FD x; backward errors as descriptor_backward_error's
    std::vector<double> residual(static_cast<std::size_t>(p));
    bool done = true;
    Eigen::VectorXd rr, ri;
    open_r.resize(nD, 2 * p);
    Eigen::Index n_open = 0;
    for (int j = 0; j < p; ++j) {
      const std::complex<double> l = lam(j), l2 = l * l;
      rr = KX.col(j) + l.real() * CX.col(j) - l.imag() * CX.col(p + j) + l2.real() * MX.col(j) -
           l2.imag() * MX.col(p + j);
      ri = KX.col(p + j) + l.real() * CX.col(p + j) + l.imag() * CX.col(j) +
           l2.real() * MX.col(p + j) + l2.imag() * MX.col(j);
      const double al = std::abs(l);
      const double yF_norm = std::sqrt(max_abs2(XF.col(j), XF.col(p + j)));
      const double d_norm = std::sqrt(max_abs2(XX.col(j), XX.col(p + j)));
      const double scale_F = norms.K_FF * yF_norm + norms.K_FD * d_norm;
      const double scale_D =
          norms.K_DF * yF_norm + (norms.Kd + al * norms.C + al * al * norms.M) * d_norm;
      const double rF =
          scale_F > 0.0 ? std::sqrt(max_abs2(FX.col(j), FX.col(p + j))) / scale_F : 0.0;
      const double rD = scale_D > 0.0 ? std::sqrt(max_abs2(rr, ri)) / scale_D : 0.0;
      const double r = std::isfinite(std::max(rF, rD)) ? std::max(rF, rD) : 1e300;
      residual[static_cast<std::size_t>(j)] = r;
      if (!(r <= (j < modes ? kContinuationTolerance : kGuardTolerance))) {
        done = false;
        open_r.col(n_open++) = rr;
        open_r.col(n_open++) = ri;
      }
    }
    open_r.conservativeResize(nD, n_open);
    if (!done) continue;
    X.resize(nD, p);
    X.real() = XX.leftCols(p);
    X.imag() = XX.rightCols(p);
    cs.remember(omega_rotor, X, lam);
    Eigen::VectorXcd lam_w = lam.head(modes);
    residual.resize(static_cast<std::size_t>(modes));
    out = make_modes(lam_w, X.leftCols(modes), residual, sys.expand_D, n_elem, sigma);
    return true;
  }
  return false;
}

/// The `modes` modes of one system nearest settings.shift. With `remember` (continuation), a
/// system with a basis from the last speed tries continue_at first, and a cold solve asks for
/// kGuardModes more modes so as to start the basis. If a pair fails the residual check,
/// the usual cause is an eigenvalue almost at the shift (a mode crossing zero at the onset of a
/// divergence: S(sigma) nearly singular, every solve amplifies round-off along that mode): the
/// solve is repeated once with the shift moved left along the real axis by half the mean spacing
/// of the eigenvalues (for the oscillating modes, at +-i omega, the order in |lambda - sigma| is
/// the same), with two extra modes, and the result re-sorted about settings.shift.
std::vector<Mode> solve_system(ClassSolver& cs, int n_elem, double omega_rotor, int modes,
                               const ModalSettings& settings, long& operations, bool remember,
                               int& continued) {
  const int cap = static_cast<int>(cs.system.nD() - 1);
  // with continuation: this speed's factorization, shared by the continuation and the cold solve
  std::unique_ptr<SpeedOperators> ops;
  if (!remember) {
    cs.forget();
  } else if (cs.basis_d.cols() >= std::min(modes + kGuardModes, cap)) {
    ops = std::make_unique<SpeedOperators>(factorize_at(cs, omega_rotor, settings, settings.shift));
    std::vector<Mode> out;
    if (continue_at(cs, *ops, n_elem, omega_rotor, modes, settings, operations, out)) {
      ++continued;
      return out;
    }
  }
  try {
    const int asked = remember ? std::min(modes + kGuardModes, cap) : modes;
    std::vector<Mode> out = solve_at(cs, n_elem, omega_rotor, asked, settings, settings.shift,
                                     operations, remember, ops.get());
    if (static_cast<int>(out.size()) > modes) out.resize(static_cast<std::size_t>(modes));
    return out;
  } catch (const ResidualFailure& f) {
    cs.forget();
    const double moved = settings.shift - 0.5 * f.spacing;
    std::vector<Mode> out;
    try {
      out = solve_at(cs, n_elem, omega_rotor, std::min(modes + 2, cap), settings, moved, operations,
                     false);
    } catch (const ResidualFailure& again) {
      throw NumericalError(std::string(again.what()) + "; also with the shift moved to " +
                           format_number(moved) + " 1/s (first try: " + f.what() + ")");
    }
    sort_modes(out, settings.shift);
    if (static_cast<int>(out.size()) > modes) out.resize(static_cast<std::size_t>(modes));
    return out;
  }
}

}  // namespace

SparseModalSolver::SparseModalSolver(const beam::BeamModel& model)
    : impl_(std::make_unique<Impl>(model)) {}
SparseModalSolver::SparseModalSolver(beam::MixedSystem system)
    : impl_(std::make_unique<Impl>(std::move(system))) {}
SparseModalSolver::~SparseModalSolver() = default;

void SparseModalSolver::set_continuation(bool on) {
  impl_->continuation = on;
  for (auto* slot : {&impl_->whole, &impl_->sym, &impl_->antisym}) {
    if (*slot) {
      (*slot)->forget();
      (*slot)->last_want = 0;
    }
  }
}

ModalResult SparseModalSolver::solve(double omega_rotor, const ModalSettings& settings) {
  const int n_elem = impl_->n_elem();
  const double sigma = settings.shift;
  ModalResult res;
  res.rotor_speed = omega_rotor;
  // Distance from the shift: the order in which shift-invert finds the eigenvalues.
  auto dist = [sigma](const Mode& m) { return std::abs(m.lambda - sigma); };
  if (!(settings.use_symmetry && impl_->symmetric)) {
    res.modes = solve_system(impl_->get(impl_->whole, 0), n_elem, omega_rotor, settings.modes,
                             settings, res.operations, impl_->continuation, res.continued);
  } else {
    // Mirror classes: ask each for a bit over half the modes; if a class's farthest mode lies
    // nearer the shift than the union's settings.modes-th it may hide more modes before it: ask
    // it for twice as many and repeat.
    ClassSolver* cls[2] = {&impl_->get(impl_->sym, +1), &impl_->get(impl_->antisym, -1)};
    int want[2] = {settings.modes / 2 + 1, settings.modes / 2 + 1};
    // continuation: start from the split the previous speed ended with
    if (impl_->continuation) {
      for (int c = 0; c < 2; ++c)
        want[c] = std::max(want[c], cls[c]->last_want);
    }
    std::vector<Mode> got[2];
    bool stale[2] = {true, true};
    for (;;) {
      for (int c = 0; c < 2; ++c) {
        const auto cap = static_cast<int>(cls[c]->system.nD() - 1);
        want[c] = std::min(want[c], cap);
        if (stale[c]) {
          got[c] = solve_system(*cls[c], n_elem, omega_rotor, want[c], settings, res.operations,
                                impl_->continuation, res.continued);
        }
        stale[c] = false;
      }
      std::vector<double> all;
      for (const auto& g : got) {
        for (const auto& m : g)
          all.push_back(dist(m));
      }
      std::sort(all.begin(), all.end());
      const bool enough = static_cast<int>(all.size()) >= settings.modes;
      const double d_cut = enough ? all[static_cast<std::size_t>(settings.modes - 1)] : 1e300;
      for (int c = 0; c < 2; ++c) {
        const bool full = static_cast<int>(got[c].size()) >= want[c];
        const bool may_hide = full && (got[c].empty() || dist(got[c].back()) < d_cut);
        if (may_hide && want[c] < static_cast<int>(cls[c]->system.nD() - 1)) {
          want[c] *= 2;
          stale[c] = true;
        }
      }
      if (!stale[0] && !stale[1]) break;
    }
    for (int c = 0; c < 2; ++c)
      cls[c]->last_want = impl_->continuation ? want[c] : 0;
    for (auto& g : got) {
      for (auto& m : g)
        res.modes.push_back(std::move(m));
    }
    sort_modes(res.modes, sigma);
  }
  if (static_cast<int>(res.modes.size()) < settings.modes) {
    throw NumericalError("modal solve at Omega = " + format_number(omega_rotor) + " rad/s (" +
                         format_number(core::rad_s_to_rpm(omega_rotor)) + " rpm): only " +
                         std::to_string(res.modes.size()) + " of the " +
                         std::to_string(settings.modes) + " wanted modes were found");
  }
  res.modes.resize(static_cast<std::size_t>(settings.modes));
  return res;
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
  const Eigen::VectorXcd lam = es.eigenvalues();
  const double sigma = settings.shift;
  std::vector<Eigen::Index> keep = positive_members(lam);
  // The sparse engine's selection: nearest the shift in |lambda - sigma| (for a stable rotor the
  // lowest frequencies; a divergence's real pair +-a sits at distance a, not at omega = 0).
  std::stable_sort(keep.begin(), keep.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(lam(a) - sigma) < std::abs(lam(b) - sigma);
  });
  if (static_cast<int>(keep.size()) > settings.modes)
    keep.resize(static_cast<std::size_t>(settings.modes));
  Eigen::VectorXcd kept(static_cast<Eigen::Index>(keep.size()));
  Eigen::MatrixXcd vec(nD, kept.size());
  std::vector<double> residual(keep.size());
  const double normM = M.cwiseAbs().rowwise().sum().maxCoeff();
  const double normC = C.cwiseAbs().rowwise().sum().maxCoeff();
  const double normK = K.cwiseAbs().rowwise().sum().maxCoeff();
  for (std::size_t j = 0; j < keep.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const std::complex<double> l = lam(keep[j]);
    kept(jj) = l;
    vec.col(jj) = es.eigenvectors().col(keep[j]).head(nD);
    // the condensed equations (lambda^2 M + lambda C + K) y = 0: normwise backward error as in
    // eigenpair_residual
    const Eigen::VectorXcd y = vec.col(jj);
    const Eigen::VectorXcd a = l * l * (M * y), b = l * (C * y), c = K * y;
    const double al = std::abs(l);
    const double scale = (al * al * normM + al * normC + normK) * y.lpNorm<Eigen::Infinity>();
    residual[j] = scale > 0.0 ? (a + b + c).lpNorm<Eigen::Infinity>() / scale : 0.0;
    if (!(residual[j] <= kResidualLimit)) {
      throw NumericalError("dense modal solve at Omega = " + format_number(omega_rotor) +
                           " rad/s: an eigenpair fails the residual check (backward error " +
                           format_number(residual[j]) + ")");
    }
  }
  ModalResult res;
  res.rotor_speed = omega_rotor;
  SparseMatrix I(nD, nD);
  I.setIdentity();
  res.modes = make_modes(kept, vec, residual, I, model.elements(), sigma);
  return res;
}

}  // namespace vawt::modal
