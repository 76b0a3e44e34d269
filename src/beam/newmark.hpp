#pragma once
/// \file
/// Newmark average-acceleration time integration of the blade in descriptor form (SPEC.md §4,
/// thesis §4.2.1):
///     M y'' + (C + C_damp) y' + K y = F(t),   K = K_D + K_DD - K_DF K_FF^-1 K_FD,
/// with stiffness-proportional damping C_damp = beta K (5 % at the 10th natural frequency:
/// beta = 2 zeta / omega_10). K is never formed: the unknowns of every step are the displacements
/// yD and the generalized forces yF together, and the damping force beta K y' is
/// beta (Kd y' + K_DF yF'), yF' the rate of the forces (the constraint K_FF yF + K_FD yD = 0 is
/// linear, so yF' follows the same trapezoidal rule). One step solves
///     [K_FF  K_FD                          ] [yF]   [0    ]
///     [K_DF  Kd + a M + b C                ] [yD] = [rhs_D],  a = 4/(g h^2), b = 2/(g h),
/// g = 1 + 2 beta / h (the D rows divided by g), with the sparse saddle-point solver, factorized
/// once for the whole run (constant Omega and h).
///
/// Average acceleration (trapezoidal) conserves the energy 1/2 y'^T M y' + 1/2 y^T K y of an
/// undamped, unforced linear system, Coriolis included (C is skew and does no work).
///
/// Usage:
///   vawt::beam::NewmarkIntegrator nm(model, {omega, h, beta});
///   vawt::beam::NewmarkState s = nm.initial_state(load0);
///   for (...) nm.step(s, load_next);
#include <Eigen/Core>
#include <memory>

#include "beam/beam_model.hpp"
#include "beam/saddle_solver.hpp"

namespace vawt::beam {

struct NewmarkSettings {
  double omega = 0.0;    ///< rotor speed [rad/s]
  double dt = 0.0;       ///< structural time step h [s]
  double beta = 0.0;     ///< stiffness-proportional damping coefficient [s]
  bool coriolis = true;  ///< include C
  StiffnessTerms terms;  ///< K_D, K_DD switches
};

/// State of one blade: displacements and generalized forces with their rates, on the model's D and
/// F unknowns (interior nodes for D, all nodes for F).
struct NewmarkState {
  Eigen::VectorXd y, v, a;  ///< yD, yD', yD'' [m, rad; per s; per s^2], size nD
  Eigen::VectorXd f, fv;    ///< yF and its rate [N, N m; per s], size nF
  double time = 0.0;        ///< [s]
};

class NewmarkIntegrator {
 public:
  NewmarkIntegrator(const BeamModel& model, const NewmarkSettings& settings);

  /// Zero displacement and velocity, a = M^-1 F0 (the thesis's start, y0 = y0' = 0).
  NewmarkState initial_state(const Eigen::VectorXd& load0) const;
  /// Advances one step h with the load F(t + h) (size nD, consistent nodal loads).
  void step(NewmarkState& s, const Eigen::VectorXd& load_next) const;

  /// Kinetic and strain energy of a state [J]: 1/2 v^T M v, 1/2 (y^T Kd y - f^T K_FF f).
  double kinetic_energy(const NewmarkState& s) const;
  double strain_energy(const NewmarkState& s) const;
  const NewmarkSettings& settings() const { return settings_; }

 private:
  const BeamModel& model_;
  NewmarkSettings settings_;
  SparseMatrix Kd_, C_;
  double gamma_ = 1.0;
  std::unique_ptr<SaddlePointSolver> solver_;
  mutable Eigen::VectorXd rhs_, sol_;
};

/// beta for a damping ratio zeta at the circular frequency omega_ref: 2 zeta / omega_ref [s].
inline double stiffness_damping(double zeta, double omega_ref) {
  return 2.0 * zeta / omega_ref;
}

}  // namespace vawt::beam
