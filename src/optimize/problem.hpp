#pragma once
/// \file
/// A blade/rotor design problem for `vawt-optimize`: design variables bound to the Params of a
/// design (optimize/params.hpp: numeric inputs with bounds; choices searched by running each
/// listed value), one objective, and the frequency-placement and strength constraints, all
/// evaluated by the modal engine on the design's blade, built from its input specs.
///
/// Config section (README "vawt-optimize"):
///   optimize:
///     objective: mass          # mass | mass_per_swept_area | min_margin | weighted
///     variables: {section.wall_thickness_m: [0.003, 0.008], section.chord_m: [0.5, 0.8]}
///     choices: {section.material: [aluminium-6063-t6, steel], rotor.blades: [2, 3]}
///     constraints: {modes: 4, harmonics: 6, margin_percent: 10, band_rpm: [45, 55], ...}
///     search: {global: direct-l, local: cobyla, max_evals: 500, seed: 1}
///
/// Constraint values g are normalized so that g <= 0 is met:
///   margin:         (m - c) / m with c the smallest clearance of the first k tracked modes
///                   from the harmonics nP, n = 1..N, over the band's speeds: per mode and n,
///                   with r = f_k / (n Omega) - 1 over the band, c = max(r_min, -r_max) [%],
///                   the margin min |r| when the mode stays on one side of nP and negative
///                   (the depth of the crossing) when it crosses nP inside the band. Unlike
///                   min |r| (zero at any crossing) it is continuous in the design, so a
///                   local search can climb out of a crossing;
///   min_frequency:  1 - min f_1 / f_target over the band;
///   overspeed:      1e-3 - f_os / f_1(band start), f_os the lowest first frequency at four speeds
///                   from the band's top to the overspeed: the first mode has not gone to zero
///                   (divergence under centrifugal softening) up to the overspeed;
///   root_stress:    SF max|sigma_root| / allowable - 1, the static centrifugal stress at the hubs
///                   (elastic axis and trailing edge) at the highest speed (band end or overspeed).
///
/// Gradients (issue 12 item 2; evaluate(x, combination, true)): the margins, the first
/// frequencies and the objective are chained through the exact eigenvalue derivatives
/// (modal/sensitivity.hpp) of the modes at each band speed and at the overspeed's lowest point,
/// with dQ/dx_i
/// - for a section variable (section.*: walls, chord, thickness ratio, spar, stations[i].*) the
///   exact derivative of the model for the central difference of the section constants alone
///   (section::build_sections at x +- h_i e_i, h_i = kGradientStep (upper - lower); no model
///   built, no static solve; beam/model_derivative.hpp: the matrices in forward mode, the
///   prestress by the static solve differentiated directly); the mass its exact derivative, the
///   root stress the static solution's derivative through the stress recovery (differentiated
///   by hand at the largest point), the swept area unchanged;
/// - for any other variable (geometry, rotor speed, a station's height) the central difference
///   of the ASSEMBLED systems of the two designs x +- h_i e_i (sections, mesh, mass and prestress
///   rebuilt; no eigen solve there), the mass, the swept area and the root stress central
///   differences of the same rebuilt models. Each tracked mode of the Campbell sweep is matched
/// to the solve's mode nearest in frequency at each speed.
/// The rotor speed as a variable (rotor.rotor_speed_rpm; io requires constraints.band_percent,
/// so that the band lo, hi = speed (1 -+ band_percent / 100) follows it): the band's speeds
/// (band_speeds: both ends and equal intervals between, so that they move smoothly with it) and
/// the highest speed top = max(hi, overspeed_rpm) move, and each frequency's total derivative
/// is d omega / dx_i + (d omega / d Omega) d Omega_j / dx_i, d omega / d Omega the exact pencil
/// derivative in the speed (modal::pencil_rotor_speed_derivative: Coriolis and the prestress
/// and softening terms, no model rebuilt) at the same band speed Omega_j; a pair's clearance,
/// r = f / (n Omega_j) - 1, adds -(f / (n Omega_j^2)) n d Omega_j / dx_i (the harmonic moves
/// too). The overspeed's four speeds (hi to top) and the root stress's speed move likewise
/// (the stress a central difference at the rebuilt designs' own top speeds). The min over the
/// pairs and the crossings are handled as for any variable (below): the speed moves modes and
/// harmonics relative to each other, so a pair's side (above or below nP) is still fixed on
/// every feasible design and changes only through a crossing.
/// Smoothness: the search gets one constraint per (mode, harmonic) pair (margin_g), not the min
/// over them. A pair's clearance max(r_min, -r_max) is differentiated at the band speed where
/// r takes its extreme (r = f / (n Omega) - 1 falls with speed, so that is a band end and stays
/// one). The max() between the sides (mode above or below nP) has its kink only at the middle
/// of a crossing, where the clearance is negative (far infeasible): every feasible design has a
/// neighbourhood where each pair's constraint is smooth. Which side of each harmonic a mode
/// lies on is the global stage's choice. Modes whose frequencies cluster (modal::kDegenerateGap)
/// get the cluster mean's derivative: at a crossing of two modes their numbered constraints
/// have a kink, which a gradient method sees as a one-sided derivative.
///
/// Whole rotor (issue 15 item 6; the config has rotor.tower, Design::rotor enabled): each
/// candidate's blade model is put on the config's column, guys, drive train and joints
/// (beam::build_rotor_model, rotor.blades = the candidate's blades) and the rotor's Campbell
/// sweep (modal::rotor_campbell_sweep, rotating-frame frequencies as vawt-modal's) replaces the
/// blade's: the margins, min_frequency and overspeed read the rotor's tracked modes. The margin
/// applies to those of the first k tracked rotor modes whose family (modal::label_rotor_mode:
/// "blade ...", "tower bending ...", "rotor torsion / drive train") is in
/// Constraints::rotor_modes at some band speed (a mode that changes family inside the band is
/// constrained if it is of a listed family anywhere in it); the pairs of the other modes get
/// margin_g = -1 (met), so that the search sees as many constraints at every design. The mass
/// is the blades' plus the column's (beam::RotorModel::column_mass; guys not counted); the root
/// stress stays the clamped blade's (the static stress at its hubs). A rigid column
/// (rotor.tower.rigid) gives N copies of each blade mode: the blade-only margins with k N modes.
/// Gradients are not available with a tower (the constructor refuses a gradient local method).
///
/// Failures: a design that cannot be built (core::InputError from the geometry or section
/// builders: a wall thicker than the profile, ...) or solved (core::NumericalError) is infeasible
/// (Evaluation::ok false); any other exception is a bug and propagates.
///
/// Usage:
///   vawt::optimize::Problem problem(settings, base_design, "configs/optimize-17m.yaml");
///   vawt::optimize::Evaluation e = problem.evaluate(problem.start(), 0);
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimize/params.hpp"

namespace vawt::optimize {

/// Names of the constraint values, in Evaluation::g order.
const std::vector<std::string>& constraint_names();

/// Step of the gradients' central differences of the assembled models, relative to a variable's
/// range [-]: the models are smooth in the inputs, so the truncation error is of order
/// (1e-4)^2 relative and the round-off 1e-16 / 1e-4 = 1e-12.
inline constexpr double kGradientStep = 1e-4;

struct Evaluation {
  std::vector<double> x;  ///< variables [their units]
  int combination = 0;    ///< index into Problem::combinations()
  bool ok = false;        ///< false: the design could not be built or solved (see error)
  std::string error;
  double objective = 0.0;  ///< raw: kg, kg/m^2, or -margin % (minimized)
  double scaled = 0.0;     ///< objective / its value at the start design (weighted: as defined)
  /// rotor blade mass (with a tower: blades + column) [kg], swept area [m^2]
  double mass = 0.0, swept_area = 0.0;
  double column_mass = 0.0;                  ///< the column's share of mass (0: none) [kg]
  double min_margin_percent = 0.0;           ///< smallest clearance c (see margin above) [%]
  int margin_mode = 0, margin_harmonic = 0;  ///< where it is
  double margin_rpm = 0.0;
  std::string margin_label;  ///< with a tower: the rotor mode's label there (else empty)
  double f1_min_hz = 0.0;    ///< lowest first frequency over the band [Hz]
  /// Lowest first frequency from the band's top to the overspeed [Hz]; negative where the mode
  /// has diverged: minus its growth rate / 2 pi (continuous through the divergence).
  double f1_overspeed_hz = 0.0;
  double root_stress_pa = 0.0;  ///< static centrifugal stress at the hubs, highest speed [Pa]
  double allowable_pa = 0.0;    ///< allowable stress (0: none known) [Pa]
  std::vector<double> g;  ///< normalized constraint values (<= 0 met), constraint_names() order
  /// The margin constraint per mode and harmonic, (m - c_kn) / m, k-major (g[0] is their
  /// maximum): COBYLA gets these separately, each smooth where their maximum is not.
  std::vector<double> margin_g;
  bool feasible = false;
  /// With gradients (Problem::evaluate(x, combination, true)): d scaled / dx, d g / dx and
  /// d margin_g / dx, each entry a vector over the variables [per the variable's unit]; empty
  /// without (see "Gradients" above).
  bool has_gradient = false;
  std::vector<double> dscaled;
  std::vector<std::vector<double>> dg, dmargin_g;
  double violation() const;  ///< sum of max(0, g); infinite if !ok
};

class Problem {
 public:
  /// Checks that the base design builds for every choice combination at the start values
  /// (core::InputError naming the station or key otherwise), the whole rotor too with a tower,
  /// and that no gradient local method is asked with a tower (core::InputError naming
  /// optimize.search.local). `name` is the config's path (for
  /// messages and summaries).
  Problem(ProblemSettings settings, Design base, std::string name);

  std::string config_path;  ///< the config read (absolute)
  Objective objective = Objective::kMass;
  double weight_mass = 1.0, weight_margin = 1.0;
  std::vector<Variable> variables;
  std::vector<Choice> choices;
  Constraints constraints;
  SearchSettings search;
  VerifySettings verify;
  Design base;  ///< the config's design (variables at their config values)

  /// Whether each candidate is analysed on the whole rotor (the config has rotor.tower).
  bool whole_rotor() const { return base.rotor.enabled; }
  /// Whether constraint i (constraint_names() order) is set (a zero value disables one).
  bool constraint_enabled(std::size_t i) const;
  /// Every combination of choice value indices (one empty combination without choices).
  std::vector<std::vector<std::size_t>> combinations() const;
  /// The values of a combination as written in the config.
  std::vector<std::string> combination_values(int combination) const;
  std::vector<double> start() const;
  /// The design at x with the choice values of `combination`.
  Design design(const std::vector<double>& x, int combination) const;
  /// Builds and analyses the design; a design that cannot be built or solved gives ok = false.
  /// With `gradient`, also the derivatives (see "Gradients").
  Evaluation evaluate(const std::vector<double>& x, int combination, bool gradient = false) const;
  /// The reference for the scaled objective (set by the search from the start design).
  double objective_reference = 1.0;
  /// Band of a design at rotor speed rotor_speed_rpm [rpm] (follows it unless band_rpm is given).
  std::pair<double, double> band(double rotor_speed_rpm) const;
  /// The band's speeds at rotor speed rotor_speed_rpm [rpm]: both ends and band_intervals()
  /// equal intervals between them (so that the ends, where each margin takes its extreme, move
  /// smoothly with a rotor-speed variable; a band whose width is a whole number of
  /// band_step_rpm gets exactly those steps). One speed for a band of zero width.
  std::vector<double> band_speeds(double rotor_speed_rpm) const;
  /// The fewest equal intervals of the band no longer than band_step_rpm (0: zero width).
  int band_intervals(double rotor_speed_rpm) const;
  /// The speeds of the modal sweep that covers the band and the overspeed [rpm]: lo, top, step
  /// (the band's own interval, so that the sweep holds every band speed; top the first of its
  /// points at or above the overspeed).
  struct Sweep {
    double lo = 0.0, top = 0.0, step = 1.0;
  };
  Sweep sweep(double rotor_speed_rpm) const;

  nlohmann::json to_json() const;
};

}  // namespace vawt::optimize
