#pragma once
/// \file
/// Settings of the modal engine (modal/eigen_solver.hpp) and of Campbell sweeps
/// (modal/campbell.hpp): plain values in SI units that io builds from a config's "modal" section
/// (where the user writes rpm) and the drivers hand to the engines.
///
/// Usage:
///   vawt::modal::CampbellSettings cs;
///   cs.rotor_speeds = vawt::modal::sweep_speeds(0.0, 12.0, 0.5);  // [rad/s]
///   cs.modal.modes = 6;
#include <atomic>
#include <cmath>
#include <vector>

#include "beam/params.hpp"

namespace vawt::modal {

struct ModalSettings {
  int modes = 10;              ///< number of modes wanted (each a conjugate pair) [-]
  bool coriolis = true;        ///< include C (Coriolis / gyroscopic) [-]
  beam::StiffnessTerms terms;  ///< softening K_D and stiffening K_DD switches
  double shift = 0.0;          ///< real shift sigma [rad/s]; 0 gives the lowest modes
  double tolerance = 1e-11;    ///< Spectra's relative tolerance on the Ritz values [-]
  int max_iterations = 1000;   ///< Spectra restarts [-]
  int subspace = 0;            ///< Krylov subspace dimension ncv; 0: automatic [-]
  bool use_symmetry = true;    ///< solve symmetric and antisymmetric modes separately when the
                               ///< blade is mirror-symmetric about mid-span (same eigenpairs,
                               ///< half the unknowns per solve; see beam/mixed_system.hpp)
};

struct CampbellSettings {
  std::vector<double> rotor_speeds;  ///< Omega of each sweep point, ascending [rad/s]
  ModalSettings modal;               ///< modal.modes = number of tracked modes
  int extra_modes = 2;               ///< solved above the tracked set to follow crossings [-]
  bool dense = false;                ///< use the dense reference solver (small meshes only)
  int threads = 0;                   ///< OpenMP threads for the speed loop (0: OpenMP default)
  /// Set (e.g. by a SIGINT handler) to stop the sweep early: the speeds not yet started are
  /// skipped and the result keeps the speeds solved before the first skipped one. Null: never.
  const std::atomic<bool>* stop = nullptr;
  /// Continuation over the speeds (SparseModalSolver::set_continuation): each run of
  /// continuation_chunk consecutive speeds starts cold and continues from the previous speeds'
  /// modes (block shift-invert steps and a Rayleigh-Ritz projection, with the residual checks;
  /// a speed that fails them is solved cold); the runs are independent, so the results do not
  /// depend on the thread count. Off by default here (the cold path is the library's reference;
  /// vawt-modal turns it on: io::ModalConfig::continuation): measured about 2x less CPU on the
  /// 17-m sweep, eigenvalues equal to 1e-11 (BENCHMARKS.md).
  bool continuation = false;
  /// Speeds per continuation run [-]: each run starts with a cold solve (about 5 continued
  /// solves' cost); 61 makes the 121-speed sweep 2 runs, one per thread on 2 threads (31: 4 runs,
  /// measured 4 % more CPU on 2 threads, BENCHMARKS.md; more runs to share on more cores).
  int continuation_chunk = 61;
  /// Hand back every speed's solved modes, shapes included (CampbellResult::modes): the sweep
  /// holds them until tracking anyway, so asking costs no solve and no extra peak memory; off,
  /// the result is the same less that field.
  bool keep_modes = false;
};

/// The points first, first + step, ... up to last inclusive (within round-off): a sweep's speeds
/// in whatever unit the three are given.
inline std::vector<double> sweep_speeds(double first, double last, double step) {
  std::vector<double> out;
  const auto n = static_cast<long>(std::floor((last - first) / step + 1e-9));
  for (long k = 0; k <= n; ++k)
    out.push_back(first + static_cast<double>(k) * step);
  return out;
}

}  // namespace vawt::modal
