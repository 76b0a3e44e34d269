#pragma once
/// \file
/// Free-vortex filament model of a Darrieus rotor (SPEC.md §3; Strickland's VDART3 as in thesis
/// §3.2), marched in time with rigid blades.
///
/// Per time step t_n (thesis eqs. 3.1-3.17):
///  1. blade nodes (quarter-chord points on the blade path, NE elements per blade) at azimuth
///     theta_B = 2 pi (BN - 1)/NB + Omega t (eq. 3.2);
///  2. relative velocity at each node UR = U_inf i - Omega j x X + u_ind (eq. 3.3), element value
///     the mean of its two ends; alpha, Re (eq. 3.4), CL, CD from the table, CT, CN (eq. 3.5);
///     bound circulation Gamma_B = CL C |UR| / 2 (eq. 3.6);
///  3. loads F_T = rho C le CT UR^2 / 2, F_N likewise, torque Q = sum r F_T, P = Omega Q
///  (3.14-3.17);
///  4. the wake nodes convect with their local velocity, Adams-Bashforth 2 (eq. 3.10), forward
///     Euler on a node's first step (eq. 3.11); the blade's bound line is released as a new row.
///
/// Wake representation: a lattice per blade, rows (one per time step) by NE + 1 columns. Ring k
/// between rows k and k+1 carries the bound circulation the blade had when it was released; the
/// newest ring, between the last row and the blade, is the bound ring (circulation Gamma_B). The
/// filaments carry net strengths: spanwise in row k, Gamma_{k-1} - Gamma_k (the shed vortex of
/// eq. 3.8), trailing at column j, Gamma(j) - Gamma(j-1) (eq. 3.9, the blade ends shedding the end
/// element's circulation). Bound plus shed circulation is zero by construction (Kelvin), checked by
/// circulation_residual().
///
/// The newest shed filaments depend on Gamma_B(t_n): NearWake::kIterate solves Gamma_B = G(Gamma_B)
/// within the step by Newton's method (the older wake's influence is computed once; the bound
/// rings' is linear in Gamma_B, a small dense influence matrix; G's Jacobian comes from the table's
/// lift slope), with step halving. Plain relaxed fixed-point passes diverge when elements are short
/// next to the distance the blade travels in a step (the ring's self-influence gain exceeds 1).
/// NearWake::kLagged takes the bound ring at the previous step's Gamma_B (one pass, explicit).
///
/// Vortex core: Vatistas n = 2 (aero/biot_savart.hpp) with a core radius that grows with filament
/// age by turbulent diffusion (Lamb-Oseen with eddy-viscosity factor delta):
///     rc(age)^2 = rc0^2 + 4 alpha_L delta nu age,  alpha_L = 1.25643.
///
/// Frames: inertial <i, j, k> (i downwind, j up the axis); the rotor turns at +Omega about j.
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
#include "geometry/blade_path.hpp"

namespace vawt::aero {

enum class NearWake { kIterate, kLagged };

/// Where an element's relative velocity is taken: the mean of its two end nodes (VDART3, thesis
/// eq. 3.3), or its midpoint on the bound line (the discrete lifting line's collocation point).
/// At the ends, each node sits on the axis of the trailing filaments it sheds, which therefore
/// induce nothing there: near a blade tip the mean misses most of the tip vortex's downwash and
/// the lift converges slowly with NE (an AR-8 wing's lift slope is 6 % high at 24 elements). At
/// the midpoint the scheme converges to Prandtl's lifting line at second order.
enum class VelocityPoint { kMidpoint, kElementEnds };

struct AeroParams {
  geometry::BladePathPtr path;  ///< quarter-chord line of each blade
  int blades = 2;               ///< NB [-]
  int elements = 23;            ///< NE per blade [-]
  double chord = 0.61;          ///< C [m]
  double pitch = 0.0;           ///< blade preset pitch, chord turned about s toward n [rad]
  std::shared_ptr<const AirfoilTable> airfoil;
  bool fixed_reynolds = false;             ///< VDART3's single-Re mode
  double reynolds = 3e5;                   ///< the Re used in fixed mode [-]
  bool clamp_reynolds = true;              ///< outside the table's Re range: clamp (true) or fail
  double air_density = 1.225;              ///< rho [kg/m^3]
  double kinematic_viscosity = 1.4607e-5;  ///< nu [m^2/s], ISA sea level (mu 1.7894e-5, rho 1.225)
  double core_radius = 0.0;                ///< rc0 [m]; 0: 5 % of the chord
  double core_growth_delta = 100;          ///< eddy-viscosity factor delta of the core growth [-]
  NearWake near_wake = NearWake::kIterate;
  VelocityPoint velocity_point = VelocityPoint::kMidpoint;
  int iterations = 20;                 ///< Newton iterations at most (kIterate)
  double iteration_tolerance = 1e-10;  ///< stop when max |Gamma - G(Gamma)| < tol max |G|
  int threads = 0;                     ///< OpenMP threads (0: default)
};

struct OperatingPoint {
  double omega = 0.0;       ///< rotor speed [rad/s] (0: a fixed blade in the wind)
  double wind_speed = 0.0;  ///< U_inf along +i [m/s]
  double dt = 0.0;          ///< time step [s]
};

/// Aerodynamic state of one element at the current step.
struct ElementLoad {
  double s_mid = 0.0;                             ///< arc length of the element midpoint [m]
  double r = 0.0;                                 ///< radius of the midpoint [m]
  double length = 0.0;                            ///< le [m]
  double alpha = 0.0;                             ///< angle of attack [rad]
  double re = 0.0;                                ///< Reynolds number [-]
  double cl = 0.0, cd = 0.0, ct = 0.0, cn = 0.0;  ///< coefficients [-]
  double ur = 0.0;                                ///< in-plane relative speed |UR| [m/s]
  double gamma = 0.0;                             ///< bound circulation [m^2/s]
  double ft = 0.0;                                ///< tangential force F_T (forward, along -c) [N]
  double fn = 0.0;                                ///< normal force F_N (along n) [N]
  double ft_plus = 0.0, fn_plus = 0.0;  ///< F+T = CT (UR/U_inf)^2, F+N = CN (UR/U_inf)^2 [-]
  Eigen::Vector3d u_induced = Eigen::Vector3d::Zero();  ///< wake-induced velocity, inertial [m/s]
};

/// Elastic motion of one blade's aerodynamic points about their rigid positions (inertial frame),
/// given by the structure for the next step (aeroelastic coupling, SPEC.md §4).
struct BladeDeflection {
  std::vector<Eigen::Vector3d> node_dx;  ///< AC displacement at the NE + 1 nodes [m]
  std::vector<Eigen::Vector3d> node_dv;  ///< its rate seen in the rotating frame [m/s]
  std::vector<Eigen::Vector3d> mid_dx;   ///< at the NE element midpoints (on the path) [m]
  std::vector<Eigen::Vector3d> mid_dv;   ///< [m/s]
  std::vector<Eigen::Vector3d> chord;    ///< per element, unit vector toward the trailing edge
};

class VortexModel {
 public:
  /// Validates the parameters (core::InputError naming the key) and sets up the blades.
  VortexModel(AeroParams params, OperatingPoint op);

  /// Computes the loads at the current time and advances the wake one step.
  void step();
  /// Deflections applied from the next step on (one per blade); empty: rigid blades. A point's
  /// velocity is then Omega j x X + dv, X the deflected position.
  void set_deflections(std::vector<BladeDeflection> d);
  /// Arc lengths of the NE + 1 aerodynamic nodes along the blade path [m].
  const std::vector<double>& node_arc_lengths() const { return s_node_; }

  double time() const { return t_; }                 ///< time of the last loads [s]
  double azimuth() const { return op_.omega * t_; }  ///< rotor azimuth of the last loads [rad]
  int steps_done() const { return steps_; }
  /// Loads of the last step, [blade][element].
  const std::vector<std::vector<ElementLoad>>& loads() const { return loads_; }
  double torque() const { return torque_; }             ///< [N m]
  double power() const { return op_.omega * torque_; }  ///< [W]
  double swept_area() const { return area_; }           ///< A_F [m^2]
  const AeroParams& params() const { return params_; }
  const OperatingPoint& operating_point() const { return op_; }

  /// Bound plus shed circulation per element column, largest magnitude over all columns, relative
  /// to the largest bound circulation (Kelvin: zero to round-off).
  double circulation_residual() const;
  /// Filament-point interactions evaluated so far.
  double interactions() const { return interactions_; }
  long re_clamped_low() const { return clamped_low_; }
  long re_clamped_high() const { return clamped_high_; }
  std::size_t wake_nodes() const;
  std::size_t filaments() const { return far_.size() + near_.size(); }
  /// Writes the wake (nodes with age, filaments with Gamma) as VTK polydata (.vtp).
  void write_vtp(const std::string& path) const;
  /// Passes of the last step's Gamma_B iteration.
  int last_iterations() const { return last_iterations_; }

 private:
  struct Row {
    std::vector<Eigen::Vector3d> x;       ///< node positions [m]
    std::vector<Eigen::Vector3d> u_prev;  ///< induced velocity of the previous step [m/s]
    bool has_prev = false;
    double birth = 0.0;  ///< release time [s]
  };
  struct Blade {
    double phase = 0.0;                     ///< 2 pi (BN - 1) / NB [rad]
    std::vector<Row> rows;                  ///< wake rows, oldest first
    std::vector<std::vector<double>> ring;  ///< ring[k][e]: between rows k and k+1 [m^2/s]
    std::vector<Eigen::Vector3d> node;      ///< blade nodes now [m]
    std::vector<Eigen::Vector3d> node_u;    ///< induced velocity at the blade nodes [m/s]
    std::vector<double> gamma;              ///< bound circulation per element [m^2/s]
  };

  void place_blades(double t);
  double core_at(double age) const;
  void build_far();
  void build_near();
  void evaluate_loads();
  Eigen::Vector3d free_stream(const Eigen::Vector3d& x) const;

  AeroParams params_;
  OperatingPoint op_;
  std::vector<double> s_node_;  ///< arc length of the NE + 1 nodes [m]
  std::vector<Blade> blades_;
  FilamentSet far_, near_;
  std::vector<BladeDeflection> deflection_;  ///< empty: rigid
  std::vector<std::vector<ElementLoad>> loads_;
  double t_ = 0.0;
  int steps_ = 0;
  double torque_ = 0.0;
  double area_ = 0.0;
  double interactions_ = 0.0;
  long clamped_low_ = 0, clamped_high_ = 0;
  int last_iterations_ = 0;
  std::vector<std::vector<double>> spanwise_far_, spanwise_near_;  ///< net spanwise strength per
                                                                   ///< [blade][element column]
};

}  // namespace vawt::aero
