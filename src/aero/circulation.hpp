#pragma once
/// \file
/// The near-wake circulation solve of the free-vortex model (SPEC.md §3, "the newest shed
/// filaments depend on the current Gamma_B"; NearWake::kIterate).
///
/// Within a step the velocity induced at element k is affine in the bound circulations:
///     u_k(Gamma) = u0_k + A_k Gamma,
/// u0_k from the older wake (computed once), A_k (3 x nel, [1/m]) the velocity at k per unit
/// circulation of each element's bound ring (bound line, its back edge and the two trailing
/// sides). The airfoil table closes the system, Gamma = G(Gamma) with
/// G_k = CL(alpha_k, Re_k) C |UR_k| / 2 (eq. 3.6). solve_circulation takes Newton steps on
///     R(Gamma) = Gamma - G(Gamma),   J = I - diag(dG_k/du_k) A,
/// halving the step (8 times at most) until max |R| decreases, and stops when
/// max |R| <= tolerance max(max |G|, 1e-300) or after max_iterations steps. Plain relaxed
/// fixed-point passes diverge when elements are short next to the distance the blade travels in
/// a step (the ring's self-influence gain exceeds 1); Newton does not.
///
/// Physical bounds. R(Gamma) = 0 can have more than one root: a table's CL(alpha) is not
/// monotonic past stall, and a large enough Gamma induces a relative speed that feeds a larger
/// Gamma (a root at hundreds of m/s and alpha beyond -90 deg exists next to the physical one).
/// Newton from the previous step's Gamma may jump into such a root's basin. With an `admissible`
/// predicate (the model's bounds on |UR| and on the change of Gamma in a step), a trial iterate
/// that fails it is halved like one that does not reduce max |R|, and the iteration stops where
/// no admissible step remains. If that attempt does not end converged and admissible, Newton is
/// restarted once from the lagged value G(gamma0) (the circulation of the start's near wake, one
/// explicit pass), and the better of the two is returned (admissible first, then the smaller
/// residual). The solution says whether its final iterate is admissible and converged; the
/// caller decides what to use otherwise (the model falls back to the lagged value itself).
///
/// Units: Gamma [m^2/s], A [1/m], dG/du [m]. Sizes: nel = NB NE elements.
///
/// The map G is the caller's (the model evaluates the table and records the element loads as a
/// side effect): its last evaluation is always at the returned iterate, so whatever it recorded
/// belongs to the returned circulation.
///
/// Usage:
///   const CirculationSolution s = solve_circulation(gamma0, A, G, p.iterations,
///                                                   p.iteration_tolerance);
///   gamma = s.gamma;  // G at the final iterate
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace vawt::aero {

/// Gamma -> G(Gamma) (size nel, [m^2/s]); when dG_du is not null it also writes each element's
/// gradient dG_k/du_k (1 x 3, [m], nel of them) at that Gamma.
using CirculationMap =
    std::function<Eigen::VectorXd(const Eigen::VectorXd& gamma, std::vector<Eigen::RowVector3d>*)>;

/// (Gamma, G(Gamma)) -> whether the iterate is physically admissible (see the file comment): the
/// flow the loads see is induced by the iterate Gamma, the circulation returned is G(Gamma).
using CirculationBounds =
    std::function<bool(const Eigen::VectorXd& gamma, const Eigen::VectorXd& G)>;

struct CirculationSolution {
  Eigen::VectorXd gamma;   ///< G at the final iterate [m^2/s], nel
  int iterations = 1;      ///< 1 + the Newton steps taken [-]
  bool converged = false;  ///< max |R| <= tolerance max |G| at the final iterate
  double residual = 0.0;   ///< max |R| / max(max |G|, 1e-300) at the final iterate [-]
  bool admissible = true;  ///< the final iterate passes the bounds (true without bounds)
  bool restarted = false;  ///< returned from the restart at G(gamma0) [-]
};

/// Newton's method on Gamma = G(Gamma) from gamma0 (nel), with the bound-ring influence A
/// (nel matrices 3 x nel: A[k] maps Gamma to the velocity at element k). `admissible` (may be
/// empty: no bounds) restricts the iterates to the physical region.
CirculationSolution solve_circulation(const Eigen::VectorXd& gamma0,
                                      const std::vector<Eigen::Matrix3Xd>& A,
                                      const CirculationMap& G, int max_iterations, double tolerance,
                                      const CirculationBounds& admissible = {});

}  // namespace vawt::aero
