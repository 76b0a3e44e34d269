#include "modal/eigen_solver.hpp"

#include <Spectra/GenEigsSolver.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "beam/saddle_solver.hpp"
#include "core/error.hpp"
#include "core/units.hpp"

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
  /// Continuation (SparseModalSolver::set_continuation): the D and F rows of the last solve's
  /// eigenvectors (the wanted modes and kGuardModes above them; no columns: none yet), and how
  /// many modes the mirror-class split asked this class for last time (0: none yet).
  Eigen::MatrixXcd basis_d, basis_f;
  /// The bases of up to the last kHistory speeds (newest first) and those speeds [rad/s], for the
  /// extrapolated start of continue_at.
  std::vector<Eigen::MatrixXcd> hist_d, hist_f;
  std::vector<double> hist_omega;
  int last_want = 0;
  void forget() {
    basis_d.resize(0, 0);
    basis_f.resize(0, 0);
    hist_d.clear();
    hist_f.clear();
    hist_omega.clear();
  }
  void remember(double omega, const Eigen::MatrixXcd& d, const Eigen::MatrixXcd& f);
  explicit ClassSolver(beam::MixedSystem s) : system(std::move(s)), solver(system) {}
};

/// Speeds kept for the extrapolated continuation start (3: quadratic extrapolation) [-].
constexpr std::size_t kHistory = 3;

void ClassSolver::remember(double omega, const Eigen::MatrixXcd& d, const Eigen::MatrixXcd& f) {
  basis_d = d;
  basis_f = f;
  if (!hist_d.empty() && hist_d.front().cols() != d.cols()) {
    hist_d.clear();
    hist_f.clear();
    hist_omega.clear();
  }
  hist_d.insert(hist_d.begin(), d);
  hist_f.insert(hist_f.begin(), f);
  hist_omega.insert(hist_omega.begin(), omega);
  if (hist_d.size() > kHistory) {
    hist_d.pop_back();
    hist_f.pop_back();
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
  BlockNorms(const beam::MixedSystem& sys, const SparseMatrix& Kd_, const SparseMatrix& C_)
      : K_FF(inf_norm(sys.K_FF)),
        K_FD(inf_norm(sys.K_FD)),
        K_DF(inf_norm(sys.K_FD, true)),
        Kd(inf_norm(Kd_)),
        C(inf_norm(C_)),
        M(inf_norm(sys.M)) {}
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
                           bool remember) {
  const beam::MixedSystem& sys = cs.system;
  const SpeedOperators ops = factorize_at(cs, omega_rotor, settings, sigma);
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
      const BlockNorms norms(sys, Kd, C);
      Eigen::MatrixXcd forces(sys.nF(), vec.cols());
      for (std::size_t j = 0; j < keep.size(); ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        Eigen::VectorXcd yF;
        residual[j] = eigenpair_residual(cs, Kd, C, norms, sigma, kept(jj), vec.col(jj), yF);
        forces.col(jj) = yF;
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
      if (remember) cs.remember(omega_rotor, vec, forces);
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
/// about the square of the eigenvector's: at 1e-8 the eigenvalues of the 17-m sweep (368
/// elements, 0-120 rpm, 12 modes) agree with Spectra's (tolerance 1e-11) to 2.5e-11 relative,
/// the same as at 1e-9 (the agreement is then the cold path's own error), with fewer steps; the
/// attained floor of these pairs is about 1e-11 (the compliances' scale). Spectra's own pairs
/// measure up to 1.5e-9 (kResidualLimit's comment).
constexpr double kContinuationTolerance = 1e-8;
/// The guard modes' backward error above which they are corrected too [-].
constexpr double kGuardTolerance = 1e-6;
/// Projection steps before a continuation gives up and the cold Arnoldi solve runs [-].
constexpr int kContinuationSteps = 6;

/// A basis U (orthonormal columns) with the force rows UF of its columns, in preallocated
/// storage: the first k columns are in use.
struct ProjectionBasis {
  Eigen::MatrixXcd U, UF;
  Eigen::Index k = 0;
  ProjectionBasis(Eigen::Index nD, Eigen::Index nF, Eigen::Index capacity)
      : U(nD, capacity), UF(nF, capacity) {}
};

/// Appends the columns of (td, tf) to the basis, orthonormal in U's columns: block classical
/// Gram-Schmidt against the basis twice, then modified Gram-Schmidt among the new columns; a
/// column whose norm falls below 1e-4 of its own is dropped (already in the span to that
/// accuracy: keeping it would amplify the round-off of its F rows). The F rows follow the same
/// linear combinations, so K_FF UF + K_FD U = 0 stays true to round-off.
void extend_basis(ProjectionBasis& b, Eigen::MatrixXcd td, Eigen::MatrixXcd tf) {
  const Eigen::VectorXd n0 = td.colwise().norm().transpose();
  if (b.k > 0) {
    for (int pass = 0; pass < 2; ++pass) {
      const Eigen::MatrixXcd h = b.U.leftCols(b.k).adjoint() * td;
      td.noalias() -= b.U.leftCols(b.k) * h;
      tf.noalias() -= b.UF.leftCols(b.k) * h;
    }
  }
  const Eigen::Index first_new = b.k;
  for (Eigen::Index j = 0; j < td.cols() && b.k < b.U.cols(); ++j) {
    if (!(n0(j) > 0.0) || !std::isfinite(n0(j))) continue;
    Eigen::VectorXcd d = td.col(j), f = tf.col(j);
    for (int pass = 0; pass < 2; ++pass) {  // against the columns appended in this call
      for (Eigen::Index c = first_new; c < b.k; ++c) {
        const std::complex<double> h = b.U.col(c).dot(d);
        d -= h * b.U.col(c);
        f -= h * b.UF.col(c);
      }
    }
    const double n1 = d.norm();
    if (!(n1 > 1e-4 * n0(j))) continue;
    b.U.col(b.k) = d / n1;
    b.UF.col(b.k) = f / n1;
    ++b.k;
  }
}

/// Start vectors at omega from the bases of the last speeds: each mode of the newest basis is
/// matched to the column of each older basis it is most parallel to (|cos| > 0.9, the phase
/// aligned), and the matched vectors are extrapolated to omega by the Lagrange polynomial through
/// their speeds (quadratic with three speeds). The modes vary smoothly with the speed away from
/// crossings, so the start's residual drops from O(h) (the last vectors, h the speed step) to
/// O(h^3); a mode without a clear match starts from its newest vector. The F rows follow the
/// same linear combination, which keeps K_FF uF + K_FD u = 0.
void extrapolated_start(const ClassSolver& cs, double omega, Eigen::MatrixXcd& Xd,
                        Eigen::MatrixXcd& Xf) {
  Xd = cs.hist_d.front();
  Xf = cs.hist_f.front();
  const std::size_t h = cs.hist_d.size();
  if (h < 2) return;
  // Lagrange weights at omega of the nodes hist_omega[0..h-1]
  std::vector<double> w(h, 1.0);
  for (std::size_t a = 0; a < h; ++a) {
    for (std::size_t b = 0; b < h; ++b) {
      if (a != b) w[a] *= (omega - cs.hist_omega[b]) / (cs.hist_omega[a] - cs.hist_omega[b]);
    }
  }
  for (Eigen::Index j = 0; j < Xd.cols(); ++j) {
    const Eigen::VectorXcd x0 = cs.hist_d[0].col(j);
    Eigen::VectorXcd d = w[0] * x0, f = w[0] * cs.hist_f[0].col(j);
    bool matched = true;
    for (std::size_t a = 1; a < h && matched; ++a) {
      const Eigen::MatrixXcd& H = cs.hist_d[a];
      Eigen::Index best = -1;
      double best_cos = 0.0;
      std::complex<double> best_ip = 0.0;
      for (Eigen::Index c = 0; c < H.cols(); ++c) {
        const std::complex<double> ip = H.col(c).dot(x0);  // H_c^H x0
        const double cs_ = std::abs(ip) / (H.col(c).norm() * x0.norm());
        if (cs_ > best_cos) {
          best_cos = cs_;
          best = c;
          best_ip = ip;
        }
      }
      if (best < 0 || best_cos < 0.9) {
        matched = false;
        break;
      }
      const std::complex<double> phase = best_ip / std::abs(best_ip);  // H_c phase to x0's
      d += w[a] * phase * H.col(best);
      f += w[a] * phase * cs.hist_f[a].col(best);
    }
    if (matched) {
      Xd.col(j) = d;
      Xf.col(j) = f;
    }
  }
}

/// Continuation solve of one system: the `modes` modes nearest sigma from the basis of the last
/// speed (cs.basis_d, cs.basis_f), by an iterative projection of the descriptor equations (a
/// nonlinear Arnoldi method with residual inverse iteration: Neumaier, SIAM J. Numer. Anal. 22,
/// 1985; Voss, BIT 44, 2004). Every basis vector u carries its force rows uF with
/// K_FF uF + K_FD u = 0, so the condensed stiffness acts as K u = Kd u + K_DF uF without K_FF^-1
/// (those two blocks do not depend on the speed). A step:
///   1. Galerkin projection onto the basis U: (lambda^2 U^H M U + lambda U^H C U + U^H K U) y = 0,
///      solved densely;
///   2. the Ritz pairs nearest sigma (wanted + kGuardModes) and their backward errors in the
///      unshifted descriptor equations (descriptor_backward_error, the cold path's check);
///   3. done when every wanted pair is below kContinuationTolerance and oscillates; else each
///      pair above it adds t = S(sigma)^-1 {0; r} (its D and F rows) to U: one factorization per
///      speed, two real solves per correction.
/// Returns false (and the caller solves cold) if a wanted mode does not oscillate, fewer modes
/// than wanted appear, or kContinuationSteps steps do not converge.
bool continue_at(ClassSolver& cs, int n_elem, double omega_rotor, int modes,
                 const ModalSettings& settings, long& operations, std::vector<Mode>& out) {
  const beam::MixedSystem& sys = cs.system;
  const double sigma = settings.shift;
  const SpeedOperators ops = factorize_at(cs, omega_rotor, settings, sigma);
  const BlockNorms norms(sys, ops.Kd, ops.C);
  const Eigen::Index nF = sys.nF(), nD = sys.nD();
  const int keep_n = std::min<int>(modes + kGuardModes, static_cast<int>(cs.basis_d.cols()));
  const Eigen::Index cap = static_cast<Eigen::Index>(keep_n) * (kContinuationSteps + 1);
  ProjectionBasis basis(nD, nF, cap);
  {
    Eigen::MatrixXcd Xd, Xf;
    extrapolated_start(cs, omega_rotor, Xd, Xf);
    extend_basis(basis, std::move(Xd), std::move(Xf));
  }
  // products of the basis columns: K U (= Kd U + K_DF UF), C U, M U, and K_FF UF + K_FD U
  Eigen::MatrixXcd KUs(nD, cap), CUs(nD, cap), MUs(nD, cap), FUs(nF, cap);
  Eigen::MatrixXcd Kps(cap, cap), Cps(cap, cap), Mps(cap, cap);  // the projected matrices
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nF + nD), sol;
  Eigen::Index k0 = 0;
  for (int step = 0; step < kContinuationSteps; ++step) {
    // products and projections of the new columns only (extend_basis leaves the old ones)
    const Eigen::Index k = basis.k, kn = k - k0;
    if (k < modes) return false;
    const auto U = basis.U.leftCols(k);
    const auto UF = basis.UF.leftCols(k);
    const Eigen::MatrixXcd Un = basis.U.middleCols(k0, kn), UFn = basis.UF.middleCols(k0, kn);
    KUs.middleCols(k0, kn) = mul(ops.Kd, Un) + mul_transposed(sys.K_FD, UFn);
    CUs.middleCols(k0, kn) = mul(ops.C, Un);
    MUs.middleCols(k0, kn) = mul(sys.M, Un);
    FUs.middleCols(k0, kn) = mul(sys.K_FF, UFn) + mul(sys.K_FD, Un);
    const auto KU = KUs.leftCols(k);
    const auto CU = CUs.leftCols(k);
    const auto MU = MUs.leftCols(k);
    const auto FU = FUs.leftCols(k);
    auto Kp = Kps.topLeftCorner(k, k);
    auto Cp = Cps.topLeftCorner(k, k);
    auto Mp = Mps.topLeftCorner(k, k);
    Kp.rightCols(kn).noalias() = U.adjoint() * KU.rightCols(kn);
    Cp.rightCols(kn).noalias() = U.adjoint() * CU.rightCols(kn);
    Mp.rightCols(kn).noalias() = U.adjoint() * MU.rightCols(kn);
    // Hermitian, skew-Hermitian and Hermitian in exact arithmetic (K, M symmetric, C skew)
    Kp.bottomLeftCorner(kn, k0) = Kp.topRightCorner(k0, kn).adjoint();
    Cp.bottomLeftCorner(kn, k0) = -Cp.topRightCorner(k0, kn).adjoint();
    Mp.bottomLeftCorner(kn, k0) = Mp.topRightCorner(k0, kn).adjoint();
    k0 = k;
    // The projected gyroscopic problem (lambda^2 Mp + lambda Cp + Kp) y = 0 with Kp, Mp positive
    // definite: z = {lambda y, y} solves the Hermitian-definite pencil
    //     i [Cp Kp; -Kp 0] z = mu [Mp 0; 0 Kp] z,   lambda = i mu, mu real
    // (the skew block matrix times i is Hermitian): the Ritz values lie on the imaginary axis, as
    // the undamped rotor's eigenvalues do while K is positive definite. Kp not positive definite
    // (softening beyond the stiffness: a divergence near) leaves the speed to the cold solve.
    const Eigen::LLT<Eigen::MatrixXcd> llt_k(Kp.eval()), llt_m(Mp.eval());
    if (llt_k.info() != Eigen::Success || llt_m.info() != Eigen::Success) return false;
    const std::complex<double> I(0.0, 1.0);
    Eigen::MatrixXcd H(2 * k, 2 * k), B = Eigen::MatrixXcd::Zero(2 * k, 2 * k);
    H.topLeftCorner(k, k) = I * Cp;
    H.topRightCorner(k, k) = I * Kp;
    H.bottomLeftCorner(k, k) = -I * Kp;
    H.bottomRightCorner(k, k).setZero();
    B.topLeftCorner(k, k) = Mp;
    B.bottomRightCorner(k, k) = Kp;
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXcd> es(H, B);
    if (es.info() != Eigen::Success) return false;
    std::vector<Eigen::Index> pos;
    for (Eigen::Index q = 0; q < 2 * k; ++q) {
      if (es.eigenvalues()(q) > 0.0) pos.push_back(q);
    }
    auto lam_of = [&](Eigen::Index q) { return I * es.eigenvalues()(q); };
    std::stable_sort(pos.begin(), pos.end(), [&](Eigen::Index a, Eigen::Index b) {
      return std::abs(lam_of(a) - sigma) < std::abs(lam_of(b) - sigma);
    });
    if (static_cast<int>(pos.size()) < modes) return false;
    const int p = std::min<int>(keep_n, static_cast<int>(pos.size()));
    Eigen::MatrixXcd Y(k, p);
    Eigen::VectorXcd kept(p);
    for (int j = 0; j < p; ++j) {
      kept(j) = lam_of(pos[static_cast<std::size_t>(j)]);
      Y.col(j) = es.eigenvectors().col(pos[static_cast<std::size_t>(j)]).tail(k);
    }
    const Eigen::MatrixXcd X = U * Y, XF = UF * Y;
    // the descriptor residuals of all p pairs: r_D = K_DF xF + (Kd + lambda C + lambda^2 M) x
    const Eigen::MatrixXcd RD =
        KU * Y + (CU * Y) * kept.asDiagonal() + (MU * Y) * kept.cwiseAbs2().asDiagonal() * (-1.0);
    const Eigen::MatrixXcd RF = FU * Y;
    std::vector<double> residual(static_cast<std::size_t>(p));
    std::vector<int> open;
    bool wanted_done = true;
    for (int j = 0; j < p; ++j) {
      const double al = std::abs(kept(j));
      auto inf = [](const auto& v) { return std::sqrt(v.cwiseAbs2().maxCoeff()); };
      const double yF_norm = inf(XF.col(j));
      const double d_norm = inf(X.col(j));
      const double scale_F = norms.K_FF * yF_norm + norms.K_FD * d_norm;
      const double scale_D =
          norms.K_DF * yF_norm + (norms.Kd + al * norms.C + al * al * norms.M) * d_norm;
      const double rF = scale_F > 0.0 ? inf(RF.col(j)) / scale_F : 0.0;
      const double rD = scale_D > 0.0 ? inf(RD.col(j)) / scale_D : 0.0;
      const double r = std::isfinite(std::max(rF, rD)) ? std::max(rF, rD) : 1e300;
      residual[static_cast<std::size_t>(j)] = r;
      if (j < modes && !(r <= kContinuationTolerance)) wanted_done = false;
      if (!(r <= (j < modes ? kContinuationTolerance : kGuardTolerance))) open.push_back(j);
    }
    if (wanted_done) {
      for (int j = 0; j < modes; ++j) {
        if (classify(kept(j)) != ModeKind::oscillatory) return false;
      }
      cs.remember(omega_rotor, X, XF);
      Eigen::VectorXcd lam_w = kept.head(modes);
      residual.resize(static_cast<std::size_t>(modes));
      out = make_modes(lam_w, X.leftCols(modes), residual, sys.expand_D, n_elem, sigma);
      return true;
    }
    // corrections t = S(sigma)^-1 {0; r}, r = Q(lambda) x the D rows of the descriptor residual
    Eigen::MatrixXcd td(nD, static_cast<Eigen::Index>(open.size()));
    Eigen::MatrixXcd tf(nF, td.cols());
    for (std::size_t q = 0; q < open.size(); ++q) {
      const int j = open[q];
      const Eigen::VectorXcd r = RD.col(j);
      for (int part = 0; part < 2; ++part) {
        if (part == 0) {
          rhs.tail(nD) = r.real();
        } else {
          rhs.tail(nD) = r.imag();
        }
        cs.solver.solve(rhs, sol);
        ++operations;
        const auto qq = static_cast<Eigen::Index>(q);
        if (part == 0) {
          td.col(qq).real() = sol.tail(nD);
          tf.col(qq).real() = sol.head(nF);
        } else {
          td.col(qq).imag() = sol.tail(nD);
          tf.col(qq).imag() = sol.head(nF);
        }
      }
    }
    extend_basis(basis, std::move(td), std::move(tf));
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
                               const ModalSettings& settings, long& operations, bool remember) {
  const int cap = static_cast<int>(cs.system.nD() - 1);
  if (!remember) {
    cs.forget();
  } else if (cs.basis_d.cols() >= std::min(modes + kGuardModes, cap)) {
    std::vector<Mode> out;
    if (continue_at(cs, n_elem, omega_rotor, modes, settings, operations, out)) return out;
  }
  try {
    const int asked = remember ? std::min(modes + kGuardModes, cap) : modes;
    std::vector<Mode> out =
        solve_at(cs, n_elem, omega_rotor, asked, settings, settings.shift, operations, remember);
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
                             settings, res.operations, impl_->continuation);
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
                                impl_->continuation);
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
