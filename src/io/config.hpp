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

struct Case {
  std::string name;              ///< case name (config "name", default the file stem)
  std::string config_path;       ///< the file read
  int blades = 2;                ///< number of blades [-]
  double rotor_speed_rpm = 0.0;  ///< operating rotor speed [rpm]
  geometry::BladePathPtr path;
  section::SectionTable sections;
  nlohmann::json section_info;  ///< what the section input was and what it gave (for summaries)
  beam::BeamOptions beam;
  ModalConfig modal;
};

/// Reads and validates a config file. Throws core::InputError naming the file and key path.
Case load_case(const std::string& config_path);
/// Same from YAML text (tests); `name` stands for the file name in messages.
Case load_case_from_string(const std::string& yaml, const std::string& name);

/// Checks the modal settings (after command-line overrides): rpm range ascending and non-negative,
/// positive step, at least one mode. `name_of` turns a key of the modal section ("rpm_max") into
/// the name used in messages (a key path, or the command-line flag that set it).
void validate_modal(const ModalConfig& m,
                    const std::function<std::string(const std::string&)>& name_of);

/// Section properties as JSON (SI units in the key names).
nlohmann::json to_json(const section::SectionProperties& p);

}  // namespace vawt::io
