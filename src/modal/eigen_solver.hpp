#pragma once
/// \file
/// State-space eigen engine of the rotating blade (SPEC.md §2.5, thesis eqs. 2.24, 2.25).
///
/// The undamped system M y'' + C y' + K y = 0, with K = K_D + K_DD - K_DF K_FF^-1 K_FD, is solved
/// in descriptor form without forming K, M^-1 or A: with X = {yD, vD, yF},
///     A = [0 I 0; -Kd -C -K_DF; K_FD 0 K_FF],  E = diag(I, M, 0),  A X = lambda E X,
/// and Spectra's Arnoldi iteration runs on the shift-invert operator (A - sigma E)^-1 E
/// (eigenvalues nu = 1/(lambda - sigma)). Eliminating the velocity rows, one application is one
/// solve with the sparse saddle-point matrix S(sigma) = [K_FF K_FD; K_DF Kd + sigma C + sigma^2 M],
/// factorized once per rotor speed by UMFPACK (SuiteSparse): S {yF; d} = {0; -M y2 - (C + sigma M)
/// y1}, v = y1 + sigma d.
///
/// The dense reference (solve_dense) forms A = [0 I; -M^-1 K -M^-1 C] and calls Eigen's
/// EigenSolver; it is O(n^3) and meant for small meshes (tests, benchmarks).
///
/// Output: omega = |Im lambda| [rad/s], damping ratio -Re lambda/|lambda| [-], and the complex mode
/// shape yD at every node, scaled so that its largest translation is 1 with phase 0.
///
/// Validity (README "Validity limits of the eigen engine"). Both engines return the `modes`
/// eigenvalues nearest the shift in |lambda - sigma| (for a stable rotor, lambda = +-i omega, these
/// are the lowest frequencies), one member of each conjugate pair. Every mode says what it is:
/// - ModeKind::oscillatory: |Re lambda| <= kUnstableRatio |lambda|, a vibration mode;
/// - ModeKind::divergence: a real pair +-a (centrifugal softening has made K indefinite): the
///   reported omega is 0 and the growth rate is a = |lambda|;
/// - ModeKind::flutter: a complex quadruple +-a +-i b (two modes merged, gyroscopic flutter).
/// The undamped system is conservative, so anything but oscillatory means the rotor is unstable at
/// that speed: the result is valid as an eigenvalue, not as a vibration frequency. Every sparse
/// eigenpair is checked against the unshifted descriptor equations (Mode::residual, a normwise
/// backward error, Tisseur 2000); a residual above kResidualLimit, or fewer converged modes than
/// asked for, throws core::NumericalError naming the speed: never a silent wrong frequency.
///
/// Usage:
///   vawt::modal::SparseModalSolver solver(model);
///   vawt::modal::ModalResult res = solver.solve(omega_rotor, settings);
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <vector>

#include "beam/beam_model.hpp"
#include "beam/mixed_system.hpp"
#include "modal/settings.hpp"

namespace vawt::modal {

/// What an eigenvalue describes (see the file comment).
enum class ModeKind { oscillatory, divergence, flutter };

/// "ok", "divergence" or "flutter" (the status column of campbell.csv).
const char* to_string(ModeKind kind);

/// |Re lambda| / |lambda| above which a mode counts as unstable [-]. A converged undamped mode has
/// |Re lambda| of round-off size (below 1e-9 |lambda| measured on the 17-m blade, 0-5000 rpm);
/// the smallest growth this flags is a time constant of 1e6 periods.
inline constexpr double kUnstableRatio = 1e-6;

/// Largest accepted normwise backward error of an eigenpair [-] (Tisseur 2000, see
/// eigen_solver.cpp). Measured: converged pairs up to 1.5e-9 (17-m shell blade, 24 and 120
/// elements, 0-6000 rpm, sparse and dense), 1e-6 on a blade made a million times stiffer
/// (compliances of 1e-16 beside unit coupling terms; tests/coupling); pairs of a loose Spectra
/// tolerance (0.1) up to 2e-6 with frequencies still right to 1e-6; spurious ones (tolerance
/// 0.5) 0.25. A failed pair makes the sparse engine move its shift and solve again (an eigenvalue
/// almost at the shift, as at the onset of a divergence, degrades every solve).
inline constexpr double kResidualLimit = 1e-5;

/// A system with a rigid-body motion (beam::MixedSystem::rigid_body, a free drive train): a Ritz
/// pair whose shape has a mass-weighted MAC >= kRigidBodyMac with it is that motion, left out of
/// the modes (not residual-checked). Its eigenvalue is a defective double zero where the model
/// has no prestress; with prestress (gravity, spin) the model's tension-only stiffening makes the
/// rigid rotation of a curved or bending-loaded blade not quite stress-free, and it moves off
/// zero (README "Whole rotor", free drive train). The elastic modes are M-orthogonal to it at
/// rest (the MAC of a drive-train mode with it is 0 to round-off).
inline constexpr double kRigidBodyMac = 0.9;

struct Mode {
  std::complex<double> lambda;  ///< eigenvalue [1/s]
  double omega = 0.0;           ///< natural frequency |Im lambda| [rad/s] (0 for a divergence)
  double damping_ratio = 0.0;   ///< -Re lambda / |lambda| [-] (negative: growing)
  ModeKind kind = ModeKind::oscillatory;
  double residual = 0.0;   ///< backward error of (lambda, shape) in the model's equations [-]
  Eigen::VectorXcd shape;  ///< yD at all N+1 nodes, size 6(N+1) (zero at the hubs)
};

struct ModalResult {
  double rotor_speed = 0.0;  ///< Omega [rad/s]
  std::vector<Mode> modes;   ///< ascending in |lambda - shift| (in omega when all oscillate
                             ///< and the shift is 0)
  long operations = 0;       ///< operator applications (saddle-point solves) used [-]
  int continued = 0;  ///< systems (mirror classes, or the whole) answered by the continuation
                      ///< (SparseModalSolver::set_continuation), not by a cold Arnoldi solve [-]
  /// The first mode that is not oscillatory, or oscillatory if all are (the speed's status).
  ModeKind status() const;
};

/// Classifies an eigenvalue of the undamped system (kUnstableRatio).
ModeKind classify(std::complex<double> lambda);

/// Sparse shift-invert engine. Holds the factorization workspace; reuse one object across rotor
/// speeds (the symbolic analysis is kept). Not thread-safe: use one per thread.
class SparseModalSolver {
 public:
  explicit SparseModalSolver(const beam::BeamModel& model);
  /// A system not made of one clamped blade (a whole rotor, beam/rotor_model.hpp): solved whole
  /// (no mirror classes); Mode::shape is expand_D times the system's D vector (no hub padding).
  explicit SparseModalSolver(beam::MixedSystem system);
  ~SparseModalSolver();
  SparseModalSolver(const SparseModalSolver&) = delete;
  SparseModalSolver& operator=(const SparseModalSolver&) = delete;

  /// Modes at rotor speed omega_rotor [rad/s]. Throws core::NumericalError if the factorization
  /// is singular (sigma is an eigenvalue), Arnoldi does not converge, fewer than settings.modes
  /// modes are found, or an eigenpair's residual exceeds kResidualLimit.
  ModalResult solve(double omega_rotor, const ModalSettings& settings);

  /// Continuation over a sequence of nearby solves (a speed sweep). When on, a solve first
  /// tries block shift-invert steps from the previous speeds' modes (wanted + 2 guards, their
  /// vectors and eigenvalues extrapolated in speed): one multi-right-hand-side solve with this
  /// speed's factorization of S(sigma), a Rayleigh-Ritz projection of the gyroscopic equations
  /// onto the real and imaginary parts of the result, then residual-inverse-iteration
  /// corrections if needed (eigen_solver.cpp, continue_at). It accepts the modes when every
  /// wanted pair's backward error in the unshifted descriptor equations is below 1e-6 and every
  /// guard's below 1e-4, and otherwise (no modes yet, K not positive definite on the basis, no
  /// convergence in 3 steps) runs the cold Arnoldi solve with the same factorization, which then
  /// starts the next speed. ModalResult::continued counts the systems so answered. The
  /// eigenvalues agree with a cold solve to the tolerances' square (1e-11 measured), not bit for
  /// bit: a result depends on the solves since the last call of set_continuation (which forgets
  /// the previous modes either way).
  void set_continuation(bool on);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Dense reference: condensed K, A = [0 I; -M^-1 K -M^-1 C], Eigen::EigenSolver. The same
/// selection (nearest sigma in |lambda - sigma|) and the same residual check as the sparse engine
/// (on the condensed equations).
ModalResult solve_dense(const beam::BeamModel& model, double omega_rotor,
                        const ModalSettings& settings);

/// Scales a shape so that its largest translation (u, v or w) is 1 with phase 0.
void normalize_shape(Eigen::VectorXcd& shape);

}  // namespace vawt::modal
