#pragma once
/// \file
/// Free-vortex filament model of a Darrieus rotor (SPEC.md §3; Strickland's VDART3 as in thesis
/// §3.2), marched in time with rigid or prescribed-deflection blades.
///
/// Per time step t_n = n dt (thesis eqs. 3.1-3.17):
///  1. blade nodes (quarter-chord points on the blade path, NE elements per blade) at azimuth
///     theta_B = 2 pi (BN - 1)/NB + Omega t (eq. 3.2), plus the structure's deflection;
///  2. far field: the older wake's filaments go to the FarField (aero/far_field.hpp; by default
///     the one AeroParams::wake_sum names, aero/tree_code.hpp's make_far_field), which gives the
///     velocity u0 at the load points; the bound rings' influence A (linear in Gamma_B) is
///     computed directly;
///  3. element kinematics -> circulation solve -> loads (aero/element.hpp, aero/circulation.hpp):
///     UR = U_inf i - Omega j x X + u_ind (eq. 3.3) at the element midpoint or the mean of its
///     ends (VelocityPoint), alpha, Re (eq. 3.4), CL, CD from the table, Gamma_B = CL C |UR| / 2
///     (eq. 3.6) solved with the near wake (NearWake), CT, CN (eq. 3.5), F_T = rho C le CT UR^2/2,
///     F_N likewise, torque Q = sum r F_T, P = Omega Q (3.14-3.17);
///  4. the wake nodes convect with their local velocity, Adams-Bashforth 2 (eq. 3.10), and the
///     blade's bound line is released as a new row, moved by one forward-Euler step (eq. 3.11);
///     the far wake is then dropped or frozen (AeroParams::far_wake_diameters,
///     aero/wake_management.hpp; frozen rows move with the free stream alone).
///
/// The state that evolves in time (wake lattice, bound circulation, clock, counters, the last
/// step's loads) is a public value, WakeState (aero/wake.hpp): state() reads it, restore() puts
/// a saved one back (checkpoint, restart; the continuation is bit-identical).
///
/// Near wake: NearWake::kIterate solves Gamma_B = G(Gamma_B) within the step by Newton's method
/// (the older wake's influence is computed once; the bound rings' is linear in Gamma_B, a small
/// dense influence matrix; G's Jacobian comes from the table's lift slope), with step halving.
/// NearWake::kLagged takes the bound ring at the previous step's Gamma_B (one pass, explicit).
/// The Newton iterates are kept within physical bounds (AeroParams::max_speed_ratio,
/// max_circulation_jump): a solve that ends outside them (a second, non-physical root of the
/// table's closure) is rejected and that step takes the lagged near wake; the steps so treated
/// are counted (circulation_fallbacks) next to the solve's residual and iteration count.
///
/// Vortex core: Vatistas n = 2 (aero/biot_savart.hpp) with a core radius that grows with filament
/// age by turbulent diffusion (Lamb-Oseen with eddy-viscosity factor delta):
///     rc(age)^2 = rc0^2 + 4 alpha_L delta nu age,  alpha_L = 1.25643.
///
/// Frames: inertial <i, j, k> (i downwind, j up the axis); the rotor turns at +Omega about j.
///
/// Ownership: the model owns its parameters (sharing the path and table), its state and its far
/// field (a FarField given to the constructor is taken over). Copyable (the far field is cloned).
///
/// Usage:
///   vawt::aero::VortexModel model(params, {omega, wind_speed, dt});
///   for (int n = 0; n < steps; ++n) { model.step(); use(model.loads()); }
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "aero/airfoil.hpp"
#include "aero/biot_savart.hpp"
#include "aero/element.hpp"
#include "aero/far_field.hpp"
#include "aero/params.hpp"
#include "aero/wake.hpp"
#include "geometry/blade_path.hpp"

namespace vawt::aero {

/// The model's own invariants on its Params and operating point (a blade path and an airfoil
/// table, at least one blade and element, positive chord, time step, wind speed, density,
/// viscosity, Reynolds number in fixed mode; a non-negative rotor speed): core::InputError
/// naming the key otherwise. The constructor checks them; a driver may check before it builds
/// anything expensive.
void validate(const AeroParams& params, const OperatingPoint& op);

class VortexModel {
 public:
  /// Validates the parameters (core::InputError naming the key) and sets up the blades. `far`:
  /// the far-field sum to use (nullptr: make_far_field(params), as params.wake_sum says).
  VortexModel(AeroParams params, OperatingPoint op, std::unique_ptr<FarField> far = nullptr);
  VortexModel(const VortexModel& other);
  VortexModel& operator=(const VortexModel& other);
  VortexModel(VortexModel&&) = default;
  VortexModel& operator=(VortexModel&&) = default;
  ~VortexModel() = default;

  /// Computes the loads at the current time and advances the wake one step.
  void step();
  /// Deflections applied from the next step on (one per blade); empty: rigid blades. A point's
  /// velocity is then Omega j x X + dv, X the deflected position. An input, not part of the
  /// state: a restored model keeps the deflections last set.
  void set_deflections(std::vector<BladeDeflection> d);
  /// Arc lengths of the NE + 1 aerodynamic nodes along the blade path [m].
  const std::vector<double>& node_arc_lengths() const { return s_node_; }

  /// Everything that evolves in time (aero/wake.hpp).
  const WakeState& state() const { return state_; }
  /// Replaces the state by `s` (one saved from a model with the same parameters). Throws
  /// core::InputError if its sizes do not fit these parameters.
  void restore(const WakeState& s);

  /// Time of the last loads [s].
  double time() const { return state_.t; }
  /// Rotor azimuth of the last loads [rad].
  double azimuth() const { return op_.omega * state_.t; }
  int steps_done() const { return state_.steps; }
  /// Loads of the last step, [blade][element].
  const std::vector<std::vector<ElementLoad>>& loads() const { return state_.loads; }
  double torque() const { return state_.torque; }             ///< [N m]
  double power() const { return op_.omega * state_.torque; }  ///< [W]
  double swept_area() const { return area_; }                 ///< A_F [m^2]
  const AeroParams& params() const { return params_; }
  const OperatingPoint& operating_point() const { return op_; }
  const FarField& far_field() const { return *far_; }
  /// The far field's work and time, with the near wake's tree at the wake nodes (near_far_).
  FarFieldStats wake_sum_stats() const {
    FarFieldStats s = far_->stats();
    if (near_far_) s += near_far_->stats();
    return s;
  }

  /// Bound plus shed circulation per element column at the last step, largest magnitude over all
  /// columns, relative to the largest bound circulation (Kelvin: zero to round-off).
  double circulation_residual() const { return state_.circulation_residual; }
  /// Filament-point interactions evaluated so far.
  double interactions() const { return state_.interactions; }
  long re_clamped_low() const { return state_.re_clamped_low; }
  long re_clamped_high() const { return state_.re_clamped_high; }
  std::size_t wake_nodes() const { return aero::wake_nodes(state_); }
  /// Filaments used at the last step (far field plus the near set).
  std::size_t filaments() const { return state_.filaments; }
  /// Passes of the last step's Gamma_B iteration.
  int last_iterations() const { return state_.last_iterations; }
  /// Whether the last step's Gamma_B iteration met AeroParams::iteration_tolerance (always true
  /// for the explicit passes: kLagged, the impulsive start).
  bool last_converged() const { return state_.last_converged; }
  /// The last step's max |Gamma - G(Gamma)| / max |G| (0 for an explicit pass; that of the
  /// rejected solve after a fallback).
  double last_residual() const { return state_.last_residual; }
  /// Whether the last step's solve left the physical bounds (AeroParams::max_speed_ratio,
  /// max_circulation_jump) and the step took the lagged near wake instead.
  bool last_fallback() const { return state_.last_fallback; }
  /// Steps since the start whose iterated near wake was rejected for the lagged one.
  long circulation_fallbacks() const { return state_.circulation_fallbacks; }
  /// Steps since the start whose solve returned the result of its restart from the lagged value
  /// (accepted or, outside the bounds, not).
  long circulation_restarts() const { return state_.circulation_restarts; }
  /// Steps since the start whose solve was accepted (within the bounds) unconverged.
  long circulation_unconverged() const { return state_.circulation_unconverged; }
  /// Worst relative residual of the accepted solves since the start.
  double circulation_residual_max() const { return state_.circulation_residual_max; }
  /// Worst |UR_k| / (Omega r_k + U_inf(z_k)) of the loads since the start.
  double speed_ratio_max() const { return state_.speed_ratio_max; }

 private:
  /// Load points of this step: the NB (NE + 1) blade nodes, then (kMidpoint) the NB NE element
  /// midpoints on the bound line.
  struct Targets {
    std::vector<Eigen::Vector3d> p;  ///< inertial [m]
    std::vector<double> x, y, z;     ///< the same as arrays [m]
    std::size_t nodes = 0;           ///< NB (NE + 1)
  };

  void place_blades(double t);
  double core_at(double age) const;
  void build_far();
  void build_near();
  void evaluate_loads();
  Targets load_targets() const;
  /// Velocity of one target set's columns (3 x n_targets) at element e of blade b: the mean of
  /// its end nodes (kElementEnds) or its midpoint's column.
  Eigen::Vector3d element_value(const Eigen::Matrix3Xd& u, const Targets& tg, std::size_t b,
                                std::size_t e) const;
  /// A[k] (3 x nel): velocity at element k per unit circulation of each bound ring [1/m].
  std::vector<Eigen::Matrix3Xd> bound_ring_influence(const Targets& tg);
  /// Frames and kinematic velocities of all elements (also sets the loads' s_mid, r, length).
  std::vector<ElementKinematics> all_element_kinematics();
  /// G(Gamma) over all elements given the far-field velocities u0 and A; records the element
  /// flow, coefficients and circulation in the loads and counts Re clamping in low_, high_.
  Eigen::VectorXd evaluate_circulation(const Eigen::VectorXd& gamma,
                                       const std::vector<Eigen::Vector3d>& u0,
                                       const std::vector<Eigen::Matrix3Xd>& A,
                                       const std::vector<ElementKinematics>& kin,
                                       std::vector<Eigen::RowVector3d>* dG_du);
  void kelvin_residual();
  Eigen::Vector3d free_stream(const Eigen::Vector3d& x) const;

  AeroParams params_;
  OperatingPoint op_;
  std::vector<double> s_node_;               ///< arc length of the NE + 1 nodes [m]
  std::vector<double> phase_;                ///< 2 pi (BN - 1) / NB per blade [rad]
  double area_ = 0.0;                        ///< A_F [m^2]
  double max_radius_ = 0.0;                  ///< the path's largest radius [m]
  double cl_max_ = 0.0;                      ///< max |CL| of the table (the bounds' scale) [-]
  std::vector<BladeDeflection> deflection_;  ///< empty: rigid
  StallTable stall_table_;                   ///< the table's stall characteristics (dynamic stall)
  WakeState state_;

  // Workspace of a step (rebuilt every step, not state).
  std::unique_ptr<FarField> far_;
  FilamentSet far_filaments_, near_;
  /// near_ summed at the wake's nodes by a tree (the far field's options) when the far field is
  /// a TreeSum (the near wake's hundred-odd filaments against thousands of nodes: about 8 % of a
  /// reference run's pair interactions if summed directly); null: near_ summed directly.
  std::unique_ptr<FarField> near_far_;
  /// The wake nodes convected and their induced velocities, kept from step to step so that
  /// their memory is reused (wake_u_: at least as many columns as nodes) [m], [m/s].
  std::vector<double> wake_x_, wake_y_, wake_z_;
  Eigen::Matrix3Xd wake_u_;
  long low_ = 0, high_ = 0;  ///< Re clamping of the latest G evaluation
  /// Unit chord (toward the trailing edge) at each blade node of the last loads, inertial:
  /// [blade][node], the mean of the adjacent elements' chords (WakeOrigin::kTrailingEdge).
  std::vector<std::vector<Eigen::Vector3d>> node_chord_;
  std::vector<DynamicStallState> stall_next_;  ///< element histories after the latest G
                                               ///< evaluation, [b * NE + e]
  std::vector<std::vector<double>> spanwise_far_, spanwise_near_;  ///< net spanwise strength per
                                                                   ///< [blade][element column]
};

}  // namespace vawt::aero
