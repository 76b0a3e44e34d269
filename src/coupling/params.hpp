#pragma once
/// \file
/// Settings of the aeroelastic coupling (coupling/aeroelastic.hpp): plain values that io builds
/// from a config's "transient" section; the driver adds the damping's reference frequency.
///
/// Usage:
///   vawt::coupling::CouplingSettings s;  s.substeps = 10;  s.damping_reference_frequency = w10;
#include "beam/params.hpp"

namespace vawt::coupling {

/// Where the structure starts.
enum class InitialState {
  kStatic,  ///< at rest in the static centrifugal solution (the rotor at speed before the wind)
  kZero,    ///< undeflected, the full centrifugal load applied at t = 0 (the thesis's start)
};

struct CouplingSettings {
  InitialState initial = InitialState::kStatic;  ///< where the structure starts
  int substeps = 10;                             ///< structural steps per aerodynamic step [-]
  double damping_ratio = 0.05;                   ///< zeta of the stiffness-proportional damping [-]
  /// omega_ref, where the damping reaches zeta: beta = 2 zeta / omega_ref [rad/s]. The driver
  /// computes it (a natural frequency of the blade at the rotor speed); 0 with zeta > 0 is an
  /// error.
  double damping_reference_frequency = 0.0;
  bool coriolis = true;           ///< the Coriolis matrix C in the structure [switch]
  beam::StiffnessTerms terms;     ///< softening K_D, stiffening K_DD [switches]
  bool aero_loads = true;         ///< false: centrifugal load only (tests) [switch]
  bool feedback = true;           ///< structure -> aerodynamics (false: rigid-blade aerodynamics)
  double runaway_fraction = 0.1;  ///< stop when a translation exceeds this fraction of the blade
                                  ///< length [-]
};

}  // namespace vawt::coupling
