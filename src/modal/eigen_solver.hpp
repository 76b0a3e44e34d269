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

struct Mode {
  std::complex<double> lambda;  ///< eigenvalue [1/s]
  double omega = 0.0;           ///< natural frequency |Im lambda| [rad/s]
  double damping_ratio = 0.0;   ///< -Re lambda / |lambda| [-]
  Eigen::VectorXcd shape;       ///< yD at all N+1 nodes, size 6(N+1) (zero at the hubs)
};

struct ModalResult {
  double rotor_speed = 0.0;  ///< Omega [rad/s]
  std::vector<Mode> modes;   ///< ascending in omega
  long operations = 0;       ///< operator applications (saddle-point solves) used [-]
};

/// Sparse shift-invert engine. Holds the factorization workspace; reuse one object across rotor
/// speeds (the symbolic analysis is kept). Not thread-safe: use one per thread.
class SparseModalSolver {
 public:
  explicit SparseModalSolver(const beam::BeamModel& model);
  ~SparseModalSolver();
  SparseModalSolver(const SparseModalSolver&) = delete;
  SparseModalSolver& operator=(const SparseModalSolver&) = delete;

  /// Modes at rotor speed omega_rotor [rad/s]. Throws core::NumericalError if the factorization
  /// is singular (sigma is an eigenvalue) or Arnoldi does not converge.
  ModalResult solve(double omega_rotor, const ModalSettings& settings);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Dense reference: condensed K, A = [0 I; -M^-1 K -M^-1 C], Eigen::EigenSolver.
ModalResult solve_dense(const beam::BeamModel& model, double omega_rotor,
                        const ModalSettings& settings);

/// Scales a shape so that its largest translation (u, v or w) is 1 with phase 0.
void normalize_shape(Eigen::VectorXcd& shape);

}  // namespace vawt::modal
