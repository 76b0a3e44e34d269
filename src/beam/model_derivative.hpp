#pragma once
/// \file
/// Exact derivatives of a blade model's matrices, loads and static prestress with respect to a
/// parameter of its sections (issue 12, item 1): what `vawt-modal --sensitivity KEY` and the
/// optimizer's gradients use for section, material and section-geometry keys instead of
/// rebuilding the model at perturbed values.
///
/// Given the derivatives dP_k/dp of the section stations' constants (a SectionTable at the
/// model's station positions whose Station::props hold d(props)/dp, every field per unit of p),
/// with path, mesh and options fixed:
/// - the constants at every quadrature point are linear in the stations' (SectionTable::at), so
///   their derivative is the table of derivatives interpolated the same way;
/// - the element blocks (Z_FF, the section mass, Coriolis and softening matrices, f_ss, the
///   gravity load; SPEC §2.2, §2.4) are differentiated in forward mode (dual numbers through the
///   same functions the assembly uses), so dK_FF, dM, dC1, dKD1, df_ss1, df_g are exact; K_FD
///   holds no section constant (dK_FD = 0);
/// - the prestress: tau0 is the kTau force of the static solve S0 x = [0; f_ss1] with
///   S0 = [K_FF K_FD; K_DF 0]. Differentiating it directly, S0 dx = [-dK_FF xF; df_ss1] (one solve
///   with the factorization of S0 per parameter), gives dtau0 and, K_DD being linear in the
///   tension, dKDD1 = K_DD(dtau0) exactly (the same for the gravity tension and KDDg). The direct
///   form is used rather than an adjoint per mode (K_s^T a = d(x^H K_DD(tau(u)) x)/du): it costs
///   one solve per parameter and yields the matrix dKDD1 itself, which serves every mode and every
///   speed (--sensitivity-rpm); the adjoint costs one solve per mode and speed, so it would pay
///   only with more parameters than modes times speeds (the 17-m runs: 1-12 keys, 10 modes).
///   The closed-form tension (a uniform exact troposkien) is proportional to the mass per
///   length: dtau0 = tau0 dmass / mass.
/// The tension model is the one the neighbouring models p +- h have: the model's
/// (BeamModel::tension_used), except that with `auto` a closed-form model whose mass derivative
/// is not uniform along the blade (one station of several changed) takes the static tension, as
/// every model near it is non-uniform.
///
/// Usage:
///   vawt::beam::ModelDerivative d = vawt::beam::section_derivative(model, dtable);
///   vawt::beam::MixedSystem ds = vawt::beam::derivative_system(model, d);  // dQ/dp's blocks
#include <Eigen/Core>
#include <string>
#include <vector>

#include "beam/beam_model.hpp"
#include "beam/mixed_system.hpp"
#include "section/properties.hpp"

namespace vawt::beam {

/// d/dp of BeamModel's members, the same sizes (units: the member's per unit of p).
struct ModelDerivative {
  SparseMatrix K_FF, K_FD, M, C1, KD1, KDD1, KDDg;
  Eigen::VectorXd f_ss1, f_g;
  Eigen::VectorXd tau0_node1, tau0_g;  ///< size N+1
  double blade_mass = 0.0;             ///< [kg per unit of p]
};

/// Whether two section tables have their stations at the same positions s/l (the same count):
/// the condition for section_derivative and difference_of_sections. A key that moves a station
/// (section.stations[i].s_over_length, .z_m) fails it: differentiate rebuilt matrices there.
bool same_stations(const section::SectionTable& a, const section::SectionTable& b);

/// The derivatives for the stations' derivatives `dsections` (see the file comment). Throws
/// core::InputError if dsections' stations are not at the model's station positions.
ModelDerivative section_derivative(const BeamModel& model, const section::SectionTable& dsections);

/// sum_i weights[i] tables[i], station by station and field by field (e.g. (plus - minus) / 2h):
/// the derivative of the section constants from tables built at perturbed values. Throws
/// core::NumericalError naming `what` if the tables' stations differ in count or position.
section::SectionTable difference_of_sections(
    const std::vector<double>& weights, const std::vector<const section::SectionTable*>& tables,
    const std::string& what);

/// The derivative of the static solution `st` (solve_static(model, omega, terms), no extra load)
/// for the derivative d: S d[x] = d[rhs] - dS x with the saddle matrix S of that solve (one
/// factorization and solve) [the solution's units per unit of p].
StaticSolution static_solution_derivative(const BeamModel& model, const ModelDerivative& d,
                                          double omega, const StiffnessTerms& terms,
                                          const StaticSolution& st);

/// The derivative as a mixed system of the whole blade (full_system's unknowns), for
/// modal::pencil().
MixedSystem derivative_system(const BeamModel& model, const ModelDerivative& d);

}  // namespace vawt::beam
