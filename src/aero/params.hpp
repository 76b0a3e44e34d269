#pragma once
/// \file
/// The fixed inputs of the free-vortex model (SPEC.md §3): the rotor's aerodynamic description
/// (AeroParams), the operating point it runs at (OperatingPoint, shared with every engine through
/// core/operating_point.hpp) and the two choices of the discretization (NearWake, VelocityPoint).
/// Plain data, set up once by the driver (io builds AeroParams from a config) and never changed by
/// the model.
///
/// Units SI; frames: the inertial frame <i, j, k> of SPEC.md §1 (i downwind, j up the rotor axis,
/// origin at the bottom hub); the blade path is given in the meridional plane (r, z) of the
/// rotating frame and turned to azimuth theta_B = 2 pi (BN - 1)/NB + Omega t (thesis eq. 3.2).
///
/// Ownership: AeroParams shares the blade path and the airfoil table (immutable, safe to share
/// between models and threads); the caller keeps nothing else alive.
///
/// Usage:
///   vawt::aero::AeroParams p;
///   p.path = vawt::geometry::make_sandia_path({8.365, 5.64, 6.21});
///   p.airfoil = std::make_shared<vawt::aero::AirfoilTable>(vawt::aero::load_airfoil(file));
///   vawt::aero::OperatingPoint op{omega, wind_speed, vawt::core::time_step(omega, 40)};
#include <memory>
#include <vector>

#include "aero/dynamic_stall_params.hpp"
#include "aero/parasitic_params.hpp"
#include "core/operating_point.hpp"
#include "geometry/blade_path.hpp"

namespace vawt::aero {

class AirfoilTable;

/// How the newest shed filaments (which depend on the current Gamma_B) are treated:
/// kIterate solves Gamma_B = G(Gamma_B) within the step by Newton's method (aero/circulation.hpp);
/// kLagged takes the bound ring at the previous step's Gamma_B (one explicit pass).
enum class NearWake { kIterate, kLagged };

/// Where an element's relative velocity is taken: the mean of its two end nodes (VDART3, thesis
/// eq. 3.3), or its midpoint on the bound line (the discrete lifting line's collocation point).
/// At the ends, each node sits on the axis of the trailing filaments it sheds, which therefore
/// induce nothing there: near a blade tip the mean misses most of the tip vortex's downwash and
/// the lift converges slowly with NE (an AR-8 wing's lift slope is 6 % high at 24 elements). At
/// the midpoint the scheme converges to Prandtl's lifting line at second order.
enum class VelocityPoint { kMidpoint, kElementEnds };

/// Where a blade's newest wake row is released: at the trailing edge (3/4 of the chord behind
/// the bound line, along the section's chord, then convected one step), or on the bound line
/// itself (VDART3). Released on the bound line, the newest shed filament lies one step's travel
/// from the load point on the bound line, and the shed rows behind it at whole multiples of it:
/// their induced velocity there is a sum (dGamma/dt)/(2 pi V) sum_k 1/k that grows as
/// ln(1/dt), so the loads have no limit as the step shrinks (measured: CP -4.9 % from 40 to 80
/// steps per revolution on VDART3). Released at the trailing edge, the shed sheet starts 3/4 of
/// a chord from the load point (the 2-D unsteady airfoil's wake, Theodorsen and Wagner) and the
/// sum converges. kTrailingEdgeUnconvected releases the row at the trailing edge too but leaves
/// out its first convection step (eq. 3.11): the newest row then lags the fluid by (U + u) dt, an
/// O(dt) change that, on the 17-m rotor, nearly cancels the step error of kTrailingEdge (CP of
/// the 3rd revolution -0.2 % from 40 to 80 steps per revolution against -1.3 %; not on VDART3,
/// README "What is left of the step error").
enum class WakeOrigin { kTrailingEdge, kBoundLine, kTrailingEdgeUnconvected };

/// How the NE elements divide a blade's arc length L: equal lengths, or cosine spacing, node k at
/// s_k = L (1 - cos(pi k / NE)) / 2, the elements shortest at the two ends of the blade (where
/// the circulation falls to zero and the trailing vorticity is strongest), the spacing of
/// lifting-line and vortex-lattice codes that converge faster in the elements on a finite wing.
enum class ElementSpacing { kUniform, kCosine };

/// How the older wake's induced velocity is summed (aero/far_field.hpp): the direct
/// O(targets x filaments) sum, the reference, or the tree code (aero/tree_code.hpp), an
/// approximation controlled by AeroParams::wake_theta.
enum class WakeSum { kDirect, kTree };

/// What happens to the wake rows beyond AeroParams::far_wake_diameters downstream
/// (aero/wake_management.hpp): dropped (their rings removed, Kelvin still holds), or frozen
/// (convected with the free stream only, no longer moved by induced velocity, still inducing).
enum class FarWake { kDrop, kFreeze };

/// Flow curvature of a blade on its circular path (aero/flow_curvature.hpp): none, or Migliore's
/// virtual incidence and camber (Migliore, Wolfe & Fanucci 1980) added to the angle of attack
/// at which the section's table is read.
enum class FlowCurvature { kNone, kMigliore };

/// The rotor as the aerodynamics sees it, fixed after setup.
struct AeroParams {
  geometry::BladePathPtr path;  ///< quarter-chord line of each blade, meridional plane (r, z) [m]
  int blades = 2;               ///< NB [-]
  int elements = 23;            ///< NE per blade [-]
  ElementSpacing element_spacing = ElementSpacing::kUniform;  ///< the elements' lengths
  double chord = 0.61;                                        ///< C [m]
  double pitch = 0.0;  ///< blade preset pitch, chord turned about s toward n [rad]
  /// Pitch along the span (aero/flow_curvature.hpp, pitch_at): stations s/L (from the top hub,
  /// ascending, in [0, 1]) and the pitch there [rad], linear in between and constant beyond;
  /// empty: `pitch` everywhere. Both the same size.
  std::vector<double> pitch_s_over_length;  ///< [-]
  std::vector<double> pitch_along_span;     ///< [rad]
  /// Chordwise position of the blade's mount (the point the path gives), from the leading edge,
  /// over the chord [-]; 0.25: the path is the quarter-chord line. Off it, the kinematic
  /// velocity is taken at the quarter chord, (mount_x_over_c - 1/4) C ahead of the path.
  double mount_x_over_c = 0.25;
  FlowCurvature flow_curvature = FlowCurvature::kNone;  ///< virtual camber and incidence
  std::shared_ptr<const AirfoilTable> airfoil;  ///< CL, CD (alpha, Re) table, shared, immutable
  bool fixed_reynolds = false;                  ///< VDART3's single-Re mode
  double reynolds = 3e5;                        ///< the Re used in fixed mode [-]
  bool clamp_reynolds = true;               ///< outside the table's Re range: clamp (true) or fail
  double air_density = 1.225;               ///< rho [kg/m^3]
  double kinematic_viscosity = 1.4607e-5;   ///< nu [m^2/s], ISA sea level (mu 1.7894e-5, rho 1.225)
  double core_radius = 0.0;                 ///< rc0 [m]; 0: 5 % of the chord
  double core_growth_delta = 100;           ///< eddy-viscosity factor delta of the core growth [-]
  NearWake near_wake = NearWake::kIterate;  ///< near-wake treatment
  VelocityPoint velocity_point = VelocityPoint::kMidpoint;  ///< where UR is taken
  WakeOrigin wake_origin = WakeOrigin::kTrailingEdge;       ///< where a wake row is released
  int iterations = 20;                 ///< Newton iterations at most (kIterate) [-]
  double iteration_tolerance = 1e-10;  ///< stop when max |Gamma - G(Gamma)| < tol max |G| [-]
  /// Physical bounds on an iterated circulation (kIterate; aero/circulation.hpp), with
  /// V_k = Omega r_k + max(U_inf(z_k), U_ref) the rotor's own speed scale at element k: the
  /// relative speed |UR_k| (3-D) <= max_speed_ratio V_k, and the change in a step |Gamma_k -
  /// Gamma_k(t - dt)| <= max_circulation_jump C max|CL| V_k (1: the whole swing from -max|CL| to
  /// +max|CL| at V_k in one step). A solve that ends outside them (after one restart from the
  /// lagged value) falls back to the lagged near wake for that step
  /// (VortexModel::circulation_fallbacks()).
  double max_speed_ratio = 3.0;       ///< [-]
  double max_circulation_jump = 1.0;  ///< [-]
  /// A solve within the bounds that missed iteration_tolerance is still used (and counted) when
  /// its max |Gamma - G(Gamma)| / max |G| is at most this; above it the step falls back [-].
  double max_unconverged_residual = 1e-3;
  /// Dynamic stall of the sections (aero/dynamic_stall.hpp); model kNone: the static table.
  DynamicStallParams dynamic_stall;
  int threads = 0;  ///< OpenMP threads (0: default) [-]
  /// The older wake's velocity sum: the tree by default (its strength criterion), at theta 0.85
  /// at the wake's nodes and 0.3 at the load points; on the 17-m reference run CP per revolution
  /// within 0.2 % of the direct sum and the equator loads within 0.6 % (BENCHMARKS.md).
  WakeSum wake_sum = WakeSum::kTree;
  double wake_theta = 0.85;  ///< the tree's opening parameter theta at the wake's nodes [-]
  /// The tree's opening parameter at the blade's load points (FarField::add_velocities_accurate;
  /// 0: the exact sum): about a hundred targets against the wake's thousands, and their
  /// velocities enter the loads directly, the wake nodes' only through the wake's shape [-].
  double wake_theta_loads = 0.3;
  /// Wake rows wholly beyond this many rotor diameters (2 max r) downstream of the axis are
  /// managed as far_wake says (0: the full wake is kept) [-].
  double far_wake_diameters = 0.0;
  FarWake far_wake = FarWake::kDrop;  ///< what happens to them
  /// The column whose wake shades the blades' downwind pass (aero/parasitic.hpp,
  /// column_shadow); shadow false (the default): the undisturbed free stream everywhere.
  Column shadow_column;
};

/// Rotor speed Omega [rad/s] about +j, free stream U_inf(height) along +i [m/s], time step [s]
/// (core/operating_point.hpp). The model reads op.wind.reference_speed() for the force
/// parameters F+ and op.wind.speed_at(y) for the free stream at a point of height y.
using OperatingPoint = core::OperatingPoint;

}  // namespace vawt::aero
