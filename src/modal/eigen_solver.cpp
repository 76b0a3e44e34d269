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

/// Modes from eigenvalues and eigenvectors of a system's D unknowns (one per column), expanded to
/// the whole blade's node vectors; ascending in omega.
std::vector<Mode> make_modes(const Eigen::VectorXcd& lambda, const Eigen::MatrixXcd& vectors_d,
                             const SparseMatrix& expand_D, int n_elem) {
  std::vector<Mode> out;
  const Eigen::Index nD_full = expand_D.rows();
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    Mode m;
    m.lambda = lambda(k);
    m.omega = std::abs(lambda(k).imag());
    const double mag = std::abs(lambda(k));
    m.damping_ratio = mag > 0.0 ? -lambda(k).real() / mag : 0.0;
    m.shape = Eigen::VectorXcd::Zero(6 * (n_elem + 1));
    Eigen::VectorXcd full(nD_full);
    full.real() = expand_D * vectors_d.col(k).real();
    full.imag() = expand_D * vectors_d.col(k).imag();
    m.shape.segment(6, nD_full) = full;
    normalize_shape(m.shape);
    out.push_back(std::move(m));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Mode& a, const Mode& b) { return a.omega < b.omega; });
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
  explicit ClassSolver(beam::MixedSystem s) : system(std::move(s)), solver(system) {}
};

struct SparseModalSolver::Impl {
  const beam::BeamModel& model;
  bool symmetric;                             ///< the blade is mirror-symmetric
  std::unique_ptr<ClassSolver> whole;         ///< built on first use
  std::unique_ptr<ClassSolver> sym, antisym;  ///< built on first use
  explicit Impl(const beam::BeamModel& m) : model(m), symmetric(beam::is_mirror_symmetric(m)) {}
  ClassSolver& get(std::unique_ptr<ClassSolver>& slot, int parity) {
    if (!slot) {
      slot = std::make_unique<ClassSolver>(parity == 0 ? beam::full_system(model)
                                                       : beam::mirror_system(model, parity));
    }
    return *slot;
  }
};

namespace {

/// The `modes` lowest modes of one system at rotor speed omega_rotor.
std::vector<Mode> solve_system(ClassSolver& cs, int n_elem, double omega_rotor, int modes,
                               const ModalSettings& settings, long& operations) {
  const beam::MixedSystem& sys = cs.system;
  const double sigma = settings.shift;
  const double w2 = omega_rotor * omega_rotor;
  const double cor = settings.coriolis ? omega_rotor : 0.0;
  const std::string where = "modal solve at Omega = " + format_number(omega_rotor) + " rad/s" +
                            (sys.parity > 0   ? " (symmetric modes)"
                             : sys.parity < 0 ? " (antisymmetric modes)"
                                              : "");
  beam::SaddlePointSolver::Coefficients coeffs;
  coeffs.kd1 = settings.terms.softening ? w2 : 0.0;
  coeffs.kdd1 = settings.terms.stiffening ? w2 : 0.0;
  coeffs.kddg = settings.terms.stiffening ? 1.0 : 0.0;
  coeffs.mass = sigma * sigma;
  coeffs.coriolis = sigma * cor;
  cs.solver.factorize(coeffs, where);

  const SparseMatrix C = cor * sys.C1;
  const Eigen::Index nD = sys.nD();
  const Eigen::Index n = 2 * nD;
  ShiftInvertOp op(cs.solver, sys.M, C, sigma, sys.nF());
  const auto nev = static_cast<Eigen::Index>(std::min<Eigen::Index>(2 * modes, n - 2));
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
      const std::vector<Eigen::Index> keep = positive_members(lam);
      Eigen::VectorXcd kept(static_cast<Eigen::Index>(keep.size()));
      for (std::size_t j = 0; j < keep.size(); ++j)
        kept(static_cast<Eigen::Index>(j)) = lam(keep[j]);
      return make_modes(kept, eigs.vectors(keep, nD), sys.expand_D, n_elem);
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

}  // namespace

SparseModalSolver::SparseModalSolver(const beam::BeamModel& model)
    : impl_(std::make_unique<Impl>(model)) {}
SparseModalSolver::~SparseModalSolver() = default;

ModalResult SparseModalSolver::solve(double omega_rotor, const ModalSettings& settings) {
  const int n_elem = impl_->model.elements();
  ModalResult res;
  res.rotor_speed = omega_rotor;
  if (!(settings.use_symmetry && impl_->symmetric)) {
    res.modes = solve_system(impl_->get(impl_->whole, 0), n_elem, omega_rotor, settings.modes,
                             settings, res.operations);
    if (static_cast<int>(res.modes.size()) > settings.modes)
      res.modes.resize(static_cast<std::size_t>(settings.modes));
    return res;
  }
  // Mirror classes: ask each for a bit over half the modes; if a class's highest mode lies below
  // the union's settings.modes-th frequency it may hide more modes below it: ask it for twice as
  // many and repeat.
  ClassSolver* cls[2] = {&impl_->get(impl_->sym, +1), &impl_->get(impl_->antisym, -1)};
  int want[2] = {settings.modes / 2 + 1, settings.modes / 2 + 1};
  std::vector<Mode> got[2];
  bool stale[2] = {true, true};
  for (;;) {
    for (int c = 0; c < 2; ++c) {
      const auto cap = static_cast<int>(cls[c]->system.nD() - 1);
      want[c] = std::min(want[c], cap);
      if (stale[c]) {
        got[c] = solve_system(*cls[c], n_elem, omega_rotor, want[c], settings, res.operations);
      }
      stale[c] = false;
    }
    std::vector<double> all;
    for (const auto& g : got) {
      for (const auto& m : g)
        all.push_back(m.omega);
    }
    std::sort(all.begin(), all.end());
    const bool enough = static_cast<int>(all.size()) >= settings.modes;
    const double w_cut = enough ? all[static_cast<std::size_t>(settings.modes - 1)] : 1e300;
    for (int c = 0; c < 2; ++c) {
      const bool full = static_cast<int>(got[c].size()) >= want[c];
      const bool may_hide = full && (got[c].empty() || got[c].back().omega < w_cut);
      if (may_hide && want[c] < static_cast<int>(cls[c]->system.nD() - 1)) {
        want[c] *= 2;
        stale[c] = true;
      }
    }
    if (!stale[0] && !stale[1]) break;
  }
  for (auto& g : got) {
    for (auto& m : g)
      res.modes.push_back(std::move(m));
  }
  std::stable_sort(res.modes.begin(), res.modes.end(),
                   [](const Mode& a, const Mode& b) { return a.omega < b.omega; });
  if (static_cast<int>(res.modes.size()) > settings.modes)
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
  std::vector<Eigen::Index> keep = positive_members(lam);
  std::stable_sort(keep.begin(), keep.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(lam(a).imag()) < std::abs(lam(b).imag());
  });
  if (static_cast<int>(keep.size()) > settings.modes)
    keep.resize(static_cast<std::size_t>(settings.modes));
  Eigen::VectorXcd kept(static_cast<Eigen::Index>(keep.size()));
  Eigen::MatrixXcd vec(nD, kept.size());
  for (std::size_t j = 0; j < keep.size(); ++j) {
    kept(static_cast<Eigen::Index>(j)) = lam(keep[j]);
    vec.col(static_cast<Eigen::Index>(j)) = es.eigenvectors().col(keep[j]).head(nD);
  }
  ModalResult res;
  res.rotor_speed = omega_rotor;
  SparseMatrix I(nD, nD);
  I.setIdentity();
  res.modes = make_modes(kept, vec, I, model.elements());
  return res;
}

}  // namespace vawt::modal
