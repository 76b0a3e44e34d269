#pragma once
/// \file
/// Aeroelastic coupling of the free-vortex aerodynamics and the mixed-FEM blades (SPEC.md §4,
/// thesis §4.2): the only module that sees both `beam` and `aero`.
///
/// Loose coupling per aerodynamic step t_n -> t_n + dt:
///  1. the wake model computes the loads at t_n on the deflected blades;
///  2. each aerodynamic element's tangential and normal forces, per unit length, are moved to the
///     elastic axis: N along e1, T along e2 and the moment -d0 N about e3 (d0 the EA-AC distance),
///     and spread over the FEM elements inside it by their consistent (linear shape function)
///     nodal loads; the steady centrifugal load Omega^2 f_ss is added;
///  3. each blade's structure advances `substeps` Newmark steps with that load held (one
///     factorization for the whole run, beam/newmark.hpp), damping beta K with beta = 2 zeta /
///     omega_ref (the driver gives omega_ref: by default the 10th natural frequency at the
///     rotor speed, for 5 % there);
///  4. the aerodynamic centres' positions, velocities and chord directions follow from the
///     structural state (coupling/kinematics.hpp) for the next step.
/// Every blade carries its own structural state. A NaN or a runaway displacement stops the run
/// with core::NumericalError naming the blade, station, quantity and time.
///
/// Usage:
///   vawt::coupling::AeroelasticSimulation sim(model, aero_params, op, settings);
///   for (int n = 0; n < steps; ++n) sim.step();
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "aero/vortex_model.hpp"
#include "beam/beam_model.hpp"
#include "beam/newmark.hpp"
#include "coupling/kinematics.hpp"
#include "coupling/params.hpp"

namespace vawt::coupling {

/// Internal state of one blade section (interpolated at arc length s).
struct SectionResult {
  Vec6 y = Vec6::Zero();  ///< yD
  Vec6 v = Vec6::Zero();  ///< yD rate
  Vec6 f = Vec6::Zero();  ///< yF
};

class AeroelasticSimulation {
 public:
  AeroelasticSimulation(const beam::BeamModel& model, aero::AeroParams aero,
                        aero::OperatingPoint op, const CouplingSettings& settings);

  /// One aerodynamic step and its structural substeps.
  void step();

  double time() const { return vortex_.time(); }                  ///< time of the last loads [s]
  double azimuth() const { return vortex_.azimuth(); }            ///< [rad]
  double structure_time() const { return states_.front().time; }  ///< after the substeps [s]
  const aero::VortexModel& aero() const { return vortex_; }
  const beam::BeamModel& model() const { return model_; }
  const beam::NewmarkIntegrator& integrator() const { return *newmark_; }
  const std::vector<beam::NewmarkState>& states() const { return states_; }
  /// Wall time spent outside the wake model: loads, Newmark substeps, deflection feedback [s].
  double structure_seconds() const { return structure_seconds_; }
  double damping_beta() const { return beta_; }                                         ///< [s]
  double reference_frequency() const { return settings_.damping_reference_frequency; }  ///< [rad/s]
  /// Section state of blade b at arc length s (linear between FEM nodes).
  SectionResult section(int blade, double s) const;
  /// Generalized forces at FEM node i of blade b (yF), [N, N m].
  Vec6 node_forces(int blade, int node) const;
  /// Current total load vector of blade b (aero + centrifugal), size nD.
  const Eigen::VectorXd& load(int blade) const { return loads_[static_cast<std::size_t>(blade)]; }

 private:
  void update_loads();
  void update_deflections();
  void check_state(int blade) const;

  const beam::BeamModel& model_;
  aero::VortexModel vortex_;
  aero::OperatingPoint op_;
  CouplingSettings settings_;
  double beta_ = 0.0;
  double structure_seconds_ = 0.0;
  std::unique_ptr<beam::NewmarkIntegrator> newmark_;
  std::vector<beam::NewmarkState> states_;
  std::vector<Eigen::VectorXd> loads_;
  Eigen::VectorXd steady_load_;  ///< centrifugal + gravity load on the D dofs [N]
  /// consistent-load weights: aero element e -> (FEM node, weight [m]) pairs
  std::vector<std::vector<std::pair<int, double>>> spread_;
  double d0_mid_ = 0.0;
};

}  // namespace vawt::coupling
