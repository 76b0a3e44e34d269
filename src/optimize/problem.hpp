#pragma once
/// \file
/// A blade/rotor design problem for `vawt-optimize`: the design variables of a config (any numeric
/// key, addressed by its dotted path, with bounds; string and integer keys searched by running
/// each listed value), one objective, and the frequency-placement and strength constraints, all
/// evaluated by the modal engine on the design's own config.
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
/// Usage:
///   auto problem = vawt::optimize::load_problem("configs/optimize-17m.yaml");
///   vawt::optimize::Evaluation e = problem.evaluate(problem.start(), 0);
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/config.hpp"

namespace vawt::optimize {

enum class Objective { kMass, kMassPerSweptArea, kMinMargin, kWeighted };

struct Variable {
  std::string key;  ///< dotted config path, e.g. "section.wall_thickness_m"
  double lower = 0.0, upper = 0.0;
  double start = 0.0;  ///< the config's value, clamped into the bounds
};

/// A key searched by running each value (a material, the number of blades).
struct Choice {
  std::string key;
  std::vector<std::string> values;  ///< as YAML scalars
};

struct Constraints {
  int modes = 4;                                ///< first k tracked modes checked [-]
  int harmonics = 6;                            ///< nP, n = 1..N (0: no margin constraint) [-]
  double margin_percent = 10.0;                 ///< required margin [%] (0: none)
  double band_lo_rpm = 0.0, band_hi_rpm = 0.0;  ///< operating band [rpm]
  /// Without band_rpm the band is rotor_speed_rpm -+ band_percent (so it follows a rotor-speed
  /// variable; band_percent 0: the operating speed alone).
  bool band_follows_speed = true;
  double band_percent = 10.0;           ///< [%]
  double band_step_rpm = 1.0;           ///< speed step over the band [rpm]
  double min_first_frequency_hz = 0.0;  ///< 0: none
  double overspeed_rpm = 0.0;           ///< 0: none
  double safety_factor = 0.0;           ///< root stress constraint (0: none)
  double allowable_stress_pa = 0.0;     ///< 0: the material's yield stress
};

struct SearchSettings {
  std::string global = "direct-l";  ///< direct-l | isres | crs2 | none
  std::string local = "cobyla";     ///< cobyla | bobyqa | none
  int max_evals = 500;              ///< evaluations in all (split over the choice combinations)
  double global_share = 0.6;        ///< share of a combination's budget for the global stage
  unsigned seed = 1;                ///< for the stochastic global algorithms
  double xtol = 1e-6;               ///< local stage: relative tolerance on the scaled variables
};

struct VerifySettings {
  std::vector<double> wind_speeds_mps;  ///< empty: the config's wind
  int revs = 6, steps_per_rev = 20;
};

/// Names of the constraint values, in Evaluation::g order.
const std::vector<std::string>& constraint_names();

struct Evaluation {
  std::vector<double> x;  ///< variables [their units]
  int combination = 0;    ///< index into Problem::combinations()
  bool ok = false;        ///< false: the design could not be built or solved (see error)
  std::string error;
  double objective = 0.0;  ///< raw: kg, kg/m^2, or -margin % (minimized)
  double scaled = 0.0;     ///< objective / its value at the start design (weighted: as defined)
  double mass = 0.0, swept_area = 0.0;       ///< rotor blade mass [kg], swept area [m^2]
  double min_margin_percent = 0.0;           ///< smallest clearance c (see margin above) [%]
  int margin_mode = 0, margin_harmonic = 0;  ///< where it is
  double margin_rpm = 0.0;
  double f1_min_hz = 0.0;  ///< lowest first frequency over the band [Hz]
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
  double violation() const;  ///< sum of max(0, g); infinite if !ok
};

class Problem {
 public:
  std::string config_path;  ///< absolute
  Objective objective = Objective::kMass;
  double weight_mass = 1.0, weight_margin = 1.0;
  std::vector<Variable> variables;
  std::vector<Choice> choices;
  Constraints constraints;
  SearchSettings search;
  VerifySettings verify;
  io::LoadOptions load_options;

  /// Whether constraint i (constraint_names() order) is set (a zero value disables one).
  bool constraint_enabled(std::size_t i) const;
  /// Every combination of choice values (one empty combination without choices).
  std::vector<std::vector<std::string>> combinations() const;
  std::vector<double> start() const;
  /// Builds and analyses the design; never throws for a bad design (ok = false instead).
  Evaluation evaluate(const std::vector<double>& x, int combination) const;
  /// The design as a complete config (the optimize section dropped, the modal sweep set to cover
  /// the band and overspeed, data paths made absolute) for vawt-modal and vawt-transient.
  std::string design_yaml(const std::vector<double>& x, int combination) const;
  /// The design's case (as design_yaml, parsed).
  io::Case design_case(const std::vector<double>& x, int combination) const;
  /// The reference for the scaled objective (set by the search from the start design).
  double objective_reference = 1.0;
  /// Band of a design [rpm] (follows rotor_speed_rpm unless band_rpm is given).
  std::pair<double, double> band(const io::Case& c) const;

  nlohmann::json to_json() const;

 private:
  friend Problem load_problem(const std::string&, const io::LoadOptions&);
  std::string yaml_text_;  ///< the config as read
};

/// Reads the config's optimize section; throws core::InputError naming the key.
Problem load_problem(const std::string& config_path, const io::LoadOptions& options = {});

}  // namespace vawt::optimize
