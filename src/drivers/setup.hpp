#pragma once
/// \file
/// What every driver builds from a case before it runs an engine: the blade's structural model,
/// the aerodynamic Params with their airfoil table loaded, and the reference frequency of the
/// structural damping. The drivers own these: io turns the config into Params and value types
/// (the blade path and section table are values it makes from the specs), the drivers build the
/// engines' models from them and run the engines.
///
/// Usage:
///   vawt::beam::BeamModel model = vawt::drivers::blade_model(c);
///   vawt::aero::AeroParams p = vawt::drivers::aero_params(c);
///   double w10 = vawt::drivers::damping_reference_frequency(model, omega, 10, true, {});
#include "aero/vortex_model.hpp"
#include "beam/beam_model.hpp"
#include "io/config.hpp"
#include "io/vtk.hpp"

namespace vawt::drivers {

/// The case's blade model (geometry, sections, structure options).
beam::BeamModel blade_model(const io::Case& c);

/// The case's aerodynamic Params with the airfoil table read (io::resolve_airfoil; a table error
/// is a core::InputError naming the config and the file). `airfoil_file` (may be null) receives
/// the file read.
aero::AeroParams aero_params(const io::Case& c, std::string* airfoil_file = nullptr);

/// The mode-th natural frequency omega_mode [rad/s] of the rotating blade at rotor speed omega
/// [rad/s], with the given Coriolis and stiffness switches: where the stiffness-proportional
/// damping beta K reaches its ratio (beta = 2 zeta / omega_mode). core::NumericalError if fewer
/// than `mode` modes converge.
double damping_reference_frequency(const beam::BeamModel& model, double omega, int mode,
                                   bool coriolis, const beam::StiffnessTerms& terms);

/// The model's wake as filaments for io::write_wake_vtp: every wake node with its age since
/// release at the next step's time, each row's spanwise and each column's trailing filaments with
/// their net circulation (aero/wake.hpp).
io::WakeLines wake_lines(const aero::VortexModel& model);

}  // namespace vawt::drivers
