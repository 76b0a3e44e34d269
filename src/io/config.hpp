#pragma once
/// \file
/// A vawt case read from a YAML config (see README "Config reference"): rotor, blade path,
/// sections, structural options, modal-analysis settings, aerodynamics, wind and time stepping.
/// Every module's Params are built here (the glue, like OpenFAST's), so modules never parse
/// configs themselves; io sees only the Params headers of the engines, never the engines.
///
/// What the user wrote is validated here, once: the config keys by load_case and the tools'
/// command-line options by apply_overrides (one function for all three tools), each error naming
/// the key or flag. The operating point (rotor speed in rad/s, time step, wind) is built once, by
/// operating_point(), from the validated case.
///
/// Data files are not read here: the aero section's airfoil table is resolved and loaded by the
/// driver that needs it (resolve_airfoil), so a modal run never touches it.
///
/// Usage:
///   vawt::io::Case c = vawt::io::load_case("configs/sandia-17m.yaml");
///   vawt::io::apply_overrides(c, overrides);
///   vawt::core::OperatingPoint op = vawt::io::operating_point(c, c.wind_speed());
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "aero/params.hpp"
#include "aero/parasitic_params.hpp"
#include "beam/params.hpp"
#include "core/operating_point.hpp"
#include "coupling/params.hpp"
#include "geometry/blade_path.hpp"
#include "modal/settings.hpp"
#include "post/fatigue_params.hpp"
#include "section/properties.hpp"
#include "section/spec.hpp"

namespace vawt::io {

/// Modal settings (config section "modal"): the sweep as the user gives it, in rpm.
struct ModalConfig {
  double rpm_min = 0.0;                  ///< first rotor speed of the sweep [rpm]
  double rpm_max = 120.0;                ///< last rotor speed [rpm]
  double rpm_step = 1.0;                 ///< speed step [rpm]
  modal::ModalSettings modal;            ///< modal.modes = number of tracked modes; switches
  int extra_modes = 2;                   ///< solved above the tracked set [-]
  bool dense = false;                    ///< dense reference solver (--dense)
  bool continuation = true;              ///< continuation over speeds (modal.continuation,
                                         ///< --no-continuation; modal::CampbellSettings)
  int threads = 0;                       ///< OpenMP threads of the sweep (0: default)
  double resonance_margin_percent = 10;  ///< flag modes closer than this to a harmonic [%]
  int harmonics = 6;                     ///< nP harmonics checked, n = 1..harmonics [-]
  bool refine = false;                   ///< refine the mode-harmonic crossings (--refine)
  double refine_tol_rpm = 1e-6;          ///< their bracket width to reach [rpm]

  /// The sweep's speeds [rpm], rpm_min to rpm_max by rpm_step.
  std::vector<double> rpm_speeds() const;
  /// The engine's settings: the same speeds in rad/s.
  modal::CampbellSettings campbell() const;
};

/// Aerodynamic model settings (config section "aero").
struct AeroConfig {
  bool present = false;           ///< the config has an "aero" section
  aero::AeroParams params;        ///< everything but the operating point and the airfoil table (the
                                  ///< driver loads it: resolve_airfoil); path and blades filled in
  std::string airfoil;            ///< the table's file name as written (aero.airfoil)
  double airfoil_reynolds = 0.0;  ///< Re of a single-table file (aero.airfoil_reynolds; 0: none)
  aero::ParasiticParams losses;   ///< aero.losses: struts, joints, column (none: no breakdown)
};

/// Vertical wind shear (config wind.shear; core::WindProfile has the laws).
struct WindShearConfig {
  core::WindProfile::Law law = core::WindProfile::Law::kUniform;  ///< wind.shear.law
  double exponent = 0.0;            ///< power-law alpha [-] (wind.shear.exponent)
  double roughness_length_m = 0.0;  ///< log-law z0 [m] (wind.shear.roughness_length_m)
  double reference_height_m = 0.0;  ///< height of U_ref above the ground [m]; 0: the equator
};

/// Free stream (config section "wind"): a wind speed or a tip-speed ratio at the rotor speed, at
/// the reference height of an optional shear profile.
struct WindConfig {
  double wind_speed_mps = 0.0;      ///< U_inf [m/s]; 0 if given as tsr
  double tsr = 0.0;                 ///< R Omega / U_inf [-]; 0 if given as a speed
  double ground_clearance_m = 0.0;  ///< bottom hub above the ground [m] (wind.ground_clearance_m)
  WindShearConfig shear;            ///< wind.shear (uniform when absent)
};

/// Time marching (config section "transient").
struct TransientConfig {
  int revs = 10;  ///< revolutions [-] (revs_auto: the most of any point)
  /// transient.revs: auto (or --revs auto): each operating point runs the revolutions in which
  /// the free stream carries the wake wake_length_diameters rotor diameters downstream,
  /// auto_revs(); a rigid run only.
  bool revs_auto = false;
  double wake_length_diameters = 3.0;    ///< transient.wake_length_diameters [-]
  int steps_per_rev = 40;                ///< aerodynamic steps per revolution [-]
  double time_step_s = 0.0;              ///< time step for a rotor at rest (rotor_speed_rpm: 0) [s]
  double duration_s = 0.0;               ///< run time for a rotor at rest [s]
  std::vector<double> stations = {0.5};  ///< s/l of the stations written to elements.csv [-]
  std::vector<double> snapshots_deg;     ///< azimuths (cumulative) of wake snapshots [deg]
  // aeroelastic run only
  coupling::CouplingSettings coupling;  ///< substeps, damping ratio, initial state (the damping's
                                        ///< reference frequency is the driver's: damping_mode)
  int damping_mode = 10;                ///< the damping ratio is reached at this mode [-]
  std::vector<double> stress_azimuths_deg;  ///< cumulative azimuths of stress_along_blade.csv [deg]
  int transient_revs = 3;                   ///< start-up revolutions left out of statistics [-]
};

struct Case {
  std::string name;               ///< case name (config "name", default the file stem)
  std::string config_path;        ///< the file read
  int blades = 2;                 ///< number of blades [-]
  double rotor_speed_rpm = 0.0;   ///< operating rotor speed [rpm]
  geometry::PathSpec path_spec;   ///< the blade shape as given
  geometry::BladePathPtr path;    ///< made from path_spec
  bool has_section = false;       ///< a "section" was given (the structure needs one)
  bool section_stations = false;  ///< given as "stations" (else one uniform section)
  std::vector<section::SectionSpec> section_specs;  ///< the stations as given
  section::SectionTable sections;                   ///< built from section_specs
  nlohmann::json section_info;  ///< what the section input was and what it gave (for summaries)
  beam::BeamOptions beam;
  /// The whole rotor (config rotor.tower, rotor.guys, rotor.drive_train; beam/rotor_model.hpp):
  /// enabled when rotor.tower is given, else the blade-only model.
  beam::RotorOptions rotor;
  ModalConfig modal;
  AeroConfig aero;
  WindConfig wind;
  TransientConfig transient;
  post::FatigueSettings fatigue;  ///< config section "fatigue" (io/fatigue_config.hpp)
  std::string data_dir;  ///< where relative data files are looked for (LoadOptions::data_dir)
  /// The operating points' wind speeds [m/s] (the wind section, or the command line's --tsr,
  /// --wind-speed or a sweep: apply_overrides); empty: none given.
  std::vector<double> wind_speeds;
};

struct LoadOptions {
  /// Where relative data files (airfoil tables) are looked for when they are not found relative
  /// to the config file; empty: $VAWT_DATA_DIR if set.
  std::string data_dir;
};

/// Reads and validates a config file. Throws core::InputError naming the file and key path.
Case load_case(const std::string& config_path, const LoadOptions& options = {});
/// Same from YAML text (tests); `name` stands for the file name in messages and relative paths
/// are taken from the current directory.
Case load_case_from_string(const std::string& yaml, const std::string& name,
                           const LoadOptions& options = {});

/// Checks the modal settings: rpm range ascending and non-negative, positive step, at least one
/// mode. `name_of` turns a key of the modal section ("rpm_max") into the name used in messages
/// (a key path, or the command-line flag that set it).
void validate_modal(const ModalConfig& m,
                    const std::function<std::string(const std::string&)>& name_of);

/// The command-line options the tools share, one field per flag (unset: the config's value).
struct Overrides {
  // structure and modal sweep (vawt-modal)
  std::optional<double> rpm_min, rpm_max, rpm_step;  ///< --rpm-min, --rpm-max, --rpm-step [rpm]
  std::optional<int> modes;                          ///< --modes
  std::optional<int> mesh_elements;                  ///< --mesh-elements
  bool no_coriolis = false, no_stiffening = false, no_softening = false;
  bool no_mass_offset = false, dense = false;
  bool no_continuation = false;  ///< --no-continuation: a cold Arnoldi solve at every speed
  bool gravity = false, no_gravity = false;  ///< --gravity (standard g), --no-gravity
  // operating point and time stepping (vawt-transient)
  std::optional<double> tsr;                 ///< --tsr [-]
  std::optional<double> wind_speed_mps;      ///< --wind-speed [m/s]
  std::optional<double> wind_speed_mph;      ///< --wind-speed-mph [mph]
  std::vector<double> tsr_sweep;             ///< --tsr-sweep [-]
  std::vector<double> wind_sweep_mps;        ///< --wind-speed-sweep [m/s]
  std::vector<double> wind_sweep_mph;        ///< --wind-speed-sweep-mph [mph]
  std::optional<int> revs, steps_per_rev;    ///< --revs, --steps-per-rev
  bool revs_auto = false;                    ///< --revs auto
  std::optional<int> aero_elements;          ///< --elements
  std::string dynamic_stall;                 ///< --dynamic-stall ("": the config's)
  std::optional<int> substeps;               ///< --substeps
  std::optional<int> threads;                ///< --threads (the sweep's or the wake's)
  bool rigid = false;                        ///< --rigid (no structure: no --substeps)
  std::string wake_sum;                      ///< --wake-sum direct|tree ("": the config's)
  std::optional<double> wake_theta;          ///< --wake-theta [-]
  std::optional<double> wake_theta_loads;    ///< --wake-theta-loads [-]
  std::optional<double> far_wake_diameters;  ///< --far-wake-diameters [-]
  std::string far_wake;                      ///< --far-wake drop|freeze ("": the config's)
  // design search (vawt-optimize; applied by apply_overrides(ProblemConfig&, ...))
  std::optional<int> max_evals;  ///< --max-evals
  std::optional<int> seed;       ///< --seed
  std::string algorithm;         ///< --algorithm GLOBAL+LOCAL ("": the config's)
};

/// Applies the command-line options to the case and validates them (core::InputError naming the
/// flag, the value and what was expected); fills Case::wind_speeds from the options or the
/// config's wind section.
void apply_overrides(Case& c, const Overrides& o);

/// Checks that the case has what the structure needs (a section), naming the key.
void validate_structure(const Case& c);

/// "A:B:STEP" or "X,Y,Z" (positive values, 1 to 200 of them); InputError naming `flag`.
std::vector<double> parse_list(const std::string& text, const std::string& flag);

/// The rotor speed Omega [rad/s] of the case (rotor.rotor_speed_rpm).
double rotor_speed(const Case& c);
/// The operating point at one of the case's wind speeds [m/s] (U_ref of the shear profile, at its
/// reference height; the equator's by default): Omega, the wind profile, and the time
/// step, 2 pi / (Omega steps_per_rev) for a rotating rotor or transient.time_step_s at rest.
core::OperatingPoint operating_point(const Case& c, double wind_speed);
/// Revolutions for the free stream to carry the wake L = wake_length_diameters D downstream at
/// tip speed ratio tsr = R Omega / U: a revolution takes 2 pi / Omega, in which the free stream
/// moves 2 pi U / Omega = pi D / tsr, so revs = ceil(L tsr / pi), and at least 2 (the first
/// revolution is the start-up; CP is the last one's mean) [-].
int auto_revs(double wake_length_diameters, double tsr);
/// The revolutions of the point at wind speed U [m/s]: auto_revs() at its TSR for revs_auto,
/// transient.revs otherwise.
int revs_at(const Case& c, double wind_speed);

/// Aerodynamic steps of a run: revs x steps_per_rev, or ceil(duration / time step) at rest.
long step_count(const Case& c);
/// Checks that the case can run the transient: an aero section, a wind speed, valid stepping,
/// stations in [0, 1] (InputError naming the key); `elastic`: a section and a rotating rotor too.
void validate_transient(const Case& c, bool elastic);

// ---------------------------------------------------------------------------------------------
// Limits (README "Limits"): sizes are checked against what the run would allocate, before it
// allocates anything, so that a typo (10^9 elements) is an input error naming the key and the
// limit, never std::bad_alloc after minutes. The estimates are upper bounds of the large arrays,
// in bytes (n the structural elements, N = 18 (n + 1) the descriptor system's unknowns, k the
// modes solved, modes + extra_modes; B blades, E aerodynamic elements per blade, S steps, P
// recorded stations):
//   structure, sparse:  8 N (150 + 4 k) per sweep thread, per blade in the aeroelastic run
//                       without the 4 k (factorization with its fill, Arnoldi basis; measured:
//                       the 17-m at 3000 elements, one thread, peaks at 78 MB, 24 kB per element
//                       above the 368-element run, where the rule gives 28.5 kB)
//   structure, --dense: 64 N^2 (the dense state-space matrices and their factorization)
//   wake:               200 B (E + 1) (S + 1) (node positions, velocities and their
//                       Adams-Bashforth history, ages, filament strengths) + 8 (B E)^2 (the bound
//                       ring's Newton matrix)
//   records:            S (48 + 160 B P), and for the aeroelastic run S B (200 + 48 P)
// Their sum must stay under memory_limit_bytes(). Counts have fixed ranges besides: at most
// 3 (n - 1) - 2 modes solved (half the mesh's 6 (n - 1) modes, one symmetry half; the Arnoldi
// subspace needs two more), at most kMaxSteps aerodynamic steps, at most kMaxSubsteps
// structural substeps per step.

/// The largest number of aerodynamic time steps of one run [-] (a million steps of a free wake
/// is weeks of computing; the thesis's reference run has 400).
inline constexpr double kMaxSteps = 1.0e6;
/// The largest number of Newmark substeps per aerodynamic step [-].
inline constexpr int kMaxSubsteps = 10000;
/// The most Newton iterations per step for the bound circulation (aero.iterations) [-].
inline constexpr int kMaxIterations = 1000;
/// Operating-point ranges: tip-speed ratios (a Darrieus rotor's CP vanishes beyond TSR 10), wind
/// speeds [m/s] (the strongest measured gusts are about 113 m/s) and rotor speeds [rpm].
inline constexpr double kMinTsr = 0.01, kMaxTsr = 50.0;
inline constexpr double kMinWindSpeed = 0.01, kMaxWindSpeed = 200.0;
inline constexpr double kMaxRotorSpeedRpm = 10000.0;
/// The highest nP harmonic checked (modal.harmonics) [-].
inline constexpr int kMaxHarmonics = 1000;

/// What a run may allocate [bytes]: $VAWT_MEMORY_LIMIT_GB (GiB) if set, else half the machine's
/// physical memory.
double memory_limit_bytes();

enum class RunKind { kModal, kRigid, kAeroelastic };
/// The estimated allocation of a run of `kind` on the case [bytes] (the rule above).
double estimated_bytes(const Case& c, RunKind kind);
/// Checks the sizes of a run of `kind` (after apply_overrides): core::InputError naming the key or
/// flag that sets the largest size, its value, the limit and the estimate.
void check_limits(const Case& c, RunKind kind, const Overrides& o = {});

/// The airfoil table's file: absolute, relative to the config's folder, or relative to the data
/// directory (LoadOptions::data_dir, else $VAWT_DATA_DIR). InputError naming aero.airfoil and the
/// places looked in if it does not exist.
std::string resolve_airfoil(const Case& c);

/// Builds Case::sections and Case::section_info from Case::section_specs (core::InputError naming
/// the station's key path for a bad section).
void build_sections(Case& c);

/// Section properties as JSON (SI units in the key names).
nlohmann::json to_json(const section::SectionProperties& p);

}  // namespace vawt::io
