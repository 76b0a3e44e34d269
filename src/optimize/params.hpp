#pragma once
/// \file
/// The Params of a design search (vawt-optimize, optimize/problem.hpp): the design that the modal
/// analysis of a candidate reads (as the input specs of the blade, so that a variable changes an
/// input and the blade is built again), the design variables bound to it, the objective, the
/// constraints, the search and the verification settings. io builds them from a config's
/// "optimize" section (io/problem_config.hpp); the search only sets values through the bindings,
/// it never sees YAML.
///
/// Usage:
///   vawt::optimize::Design d = base;
///   problem.variables[0].set(d, 0.004);  // section.wall_thickness_m = 4 mm
#include <functional>
#include <string>
#include <vector>

#include "beam/params.hpp"
#include "geometry/blade_path.hpp"
#include "modal/settings.hpp"
#include "section/spec.hpp"

namespace vawt::optimize {

/// One candidate: what its modal analysis and strength check read.
struct Design {
  /// The whole rotor (config rotor.tower, guys, drive train, joints; beam/rotor_model.hpp):
  /// enabled, each candidate's blades are put on it (rotor.blades = blades) and the frequency
  /// constraints apply to the rotor's modes; else the blade-only model.
  beam::RotorOptions rotor;
  int blades = 2;                              ///< [-]
  double rotor_speed_rpm = 0.0;                ///< operating speed [rpm] (a band may follow it)
  geometry::PathSpec path;                     ///< blade shape, meridional plane (r, z) [m]
  std::vector<section::SectionSpec> sections;  ///< stations
  beam::BeamOptions beam;                      ///< mesh, tension model
  modal::ModalSettings modal;                  ///< Coriolis, stiffness switches (the config's)
};

enum class Objective { kMass, kMassPerSweptArea, kMinMargin, kWeighted };

/// A numeric design variable: a named accessor on the Design (io binds a config key to it).
struct Variable {
  std::string key;                  ///< dotted config path, e.g. "section.wall_thickness_m"
  double lower = 0.0, upper = 0.0;  ///< bounds [the key's unit]
  double start = 0.0;               ///< the config's value, clamped into the bounds
  std::function<void(Design&, double)> set;  ///< writes a value into the design
};

/// A key searched by running each value (a material, the number of blades).
struct Choice {
  std::string key;                  ///< dotted config path, e.g. "section.material"
  std::vector<std::string> values;  ///< as written in the config
  /// Applies values[i] to the design (io checked every value when it bound the key).
  std::function<void(Design&, std::size_t)> set;
};

/// The rotor mode families whose margin from nP is constrained (a config with rotor.tower;
/// optimize.constraints.rotor_modes), by the labels of modal/rotor_modes.hpp.
struct RotorModeFamilies {
  bool blade = true;        ///< "blade ..." modes
  bool tower = true;        ///< "tower bending ..." modes
  bool drive_train = true;  ///< "rotor torsion / drive train" modes
  bool all() const { return blade && tower && drive_train; }
};

struct Constraints {
  int modes = 4;  ///< first k tracked modes checked (of the rotor, with a tower) [-]
  /// With a tower: of the first k tracked rotor modes, those of these families are constrained.
  RotorModeFamilies rotor_modes;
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

/// Whether a local method uses gradients (slsqp, mma, ccsaq: the constraints as such).
inline bool gradient_local(const std::string& local) {
  return local == "slsqp" || local == "mma" || local == "ccsaq";
}

/// The most design variables mlsl's low-discrepancy sample takes (one prime base per dimension;
/// optimize/search.hpp, low_discrepancy_points) [-].
inline constexpr std::size_t kMlslMostVariables = 26;

/// Why a gradient method is refused with rotor.tower (the InputError's "expected").
inline const char* kNoGradientsWithTower =
    "a derivative-free local method (cobyla, bobyqa or none) with rotor.tower: the gradients are "
    "of the blade-only model";

struct SearchSettings {
  /// direct-l | isres | crs2 | multistart | mlsl | none (multistart: global_share of the budget
  /// as uniform samples, then the local method from each of them in turn, best first, while the
  /// budget lasts; mlsl: the same with a scrambled Halton sample and MLSL's start order,
  /// optimize/search.hpp)
  std::string global = "direct-l";
  /// cobyla | bobyqa (derivative-free) | slsqp | mma | ccsaq (with gradients) | none
  std::string local = "cobyla";
  int max_evals = 500;        ///< evaluations in all (split over the choice combinations)
  double global_share = 0.6;  ///< share of a combination's budget for the global stage
  unsigned seed = 1;          ///< for the stochastic global algorithms
  double xtol = 1e-6;         ///< local stage: relative tolerance on the scaled variables
};

struct VerifySettings {
  std::vector<double> wind_speeds_mps;  ///< [m/s]; empty: the config's wind
  int revs = 6;                         ///< revolutions of each verification run [-]
  int steps_per_rev = 20;               ///< aerodynamic steps per revolution [-]
};

/// Everything a search is asked (the config's optimize section).
struct ProblemSettings {
  Objective objective = Objective::kMass;
  double weight_mass = 1.0, weight_margin = 1.0;  ///< weighted objective [-]
  std::vector<Variable> variables;
  std::vector<Choice> choices;
  Constraints constraints;
  SearchSettings search;
  VerifySettings verify;
};

}  // namespace vawt::optimize
