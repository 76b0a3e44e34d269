#pragma once
/// \file
/// A vawt case read from a YAML config (see README "Config reference"): rotor, blade path,
/// sections, structural options and modal-analysis settings. Every module's Params are built here
/// (the glue, like OpenFAST's), so modules never parse configs themselves.
///
/// Usage:
///   vawt::io::Case c = vawt::io::load_case("configs/sandia-17m.yaml");
///   vawt::beam::BeamModel model = vawt::beam::build_beam_model(c.path, c.sections, c.beam);
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "aero/vortex_model.hpp"
#include "beam/beam_model.hpp"
#include "geometry/blade_path.hpp"
#include "modal/campbell.hpp"
#include "section/properties.hpp"

namespace vawt::io {

struct ModalConfig {
  modal::CampbellSettings campbell;      ///< speed range, modes, switches
  double resonance_margin_percent = 10;  ///< flag modes closer than this to a harmonic [%]
  int harmonics = 6;                     ///< nP harmonics checked, n = 1..harmonics [-]
};

/// Aerodynamic model settings (config section "aero").
struct AeroConfig {
  bool present = false;      ///< the config has an "aero" section
  aero::AeroParams params;   ///< everything but the operating point; path and blades filled in
  std::string airfoil_file;  ///< the table read (resolved path)
};

/// Free stream (config section "wind"): a wind speed or a tip-speed ratio at the rotor speed.
struct WindConfig {
  double wind_speed_mps = 0.0;  ///< U_inf [m/s]; 0 if given as tsr
  double tsr = 0.0;             ///< R Omega / U_inf [-]; 0 if given as a speed
};

/// Time marching (config section "transient").
struct TransientConfig {
  int revs = 10;                         ///< revolutions [-]
  int steps_per_rev = 40;                ///< aerodynamic steps per revolution [-]
  double time_step_s = 0.0;              ///< time step for a rotor at rest (rotor_speed_rpm: 0) [s]
  double duration_s = 0.0;               ///< run time for a rotor at rest [s]
  std::vector<double> stations = {0.5};  ///< s/l of the stations written to elements.csv [-]
  std::vector<double> snapshots_deg;     ///< azimuths (cumulative) of wake snapshots [deg]
  // aeroelastic run only
  int substeps = 10;                        ///< structural steps per aerodynamic step [-]
  double damping_ratio = 0.05;              ///< stiffness-proportional damping ratio [-]
  int damping_mode = 10;                    ///< ... reached at this mode's frequency [-]
  std::vector<double> stress_azimuths_deg;  ///< cumulative azimuths of stress_along_blade.csv [deg]
  int transient_revs = 3;                   ///< start-up revolutions left out of statistics [-]
  bool start_static = true;  ///< start from the static centrifugal solution (false: from zero)
};

struct Case {
  std::string name;              ///< case name (config "name", default the file stem)
  std::string config_path;       ///< the file read
  int blades = 2;                ///< number of blades [-]
  double rotor_speed_rpm = 0.0;  ///< operating rotor speed [rpm]
  geometry::BladePathPtr path;
  bool has_section = false;  ///< a "section" was given (the structure needs one)
  section::SectionTable sections;
  nlohmann::json section_info;  ///< what the section input was and what it gave (for summaries)
  beam::BeamOptions beam;
  ModalConfig modal;
  AeroConfig aero;
  WindConfig wind;
  TransientConfig transient;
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

/// Checks the modal settings (after command-line overrides): rpm range ascending and non-negative,
/// positive step, at least one mode. `name_of` turns a key of the modal section ("rpm_max") into
/// the name used in messages (a key path, or the command-line flag that set it).
void validate_modal(const ModalConfig& m,
                    const std::function<std::string(const std::string&)>& name_of);

/// Section properties as JSON (SI units in the key names).
nlohmann::json to_json(const section::SectionProperties& p);

}  // namespace vawt::io
