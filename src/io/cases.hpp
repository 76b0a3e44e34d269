#pragma once
/// \file
/// Case lists: a sweep written as one folder per case, each with its full config, so that every
/// point is an independent run (GNU parallel, Slurm job arrays, or `vawt-cases run`).
///
/// A sweep axis is a config key path and its values (`--sweep wind.tsr=3,4,5`); the cases are
/// the Cartesian product of the axes, the first axis varying slowest, numbered case-001, ... in
/// that order. Each case's config is the base config with the values written into its YAML tree
/// (the key's parent maps are created if missing; a value is written as the text given, so it
/// parses exactly as the user wrote it); the wind section takes one of wind_speed_mps,
/// wind_speed_mph, tsr, so writing one removes the others. A relative aero.airfoil is made
/// absolute (the case folders live elsewhere). Every case config is loaded (io::load_case) at
/// make time: a bad key or value is an InputError naming the key and the case, and nothing is
/// written.
///
/// Layout of DIR:
///   cases.json                  tool, base config, axes, case ids and their values (the manifest)
///   cases.csv                   case_id, one column per swept key, status, message
///   case-001/config.yaml        the case's full config
///   case-001/out/               the tool's outputs (summary.json ...)
///   case-001/status.json        {"status": "done"|"failed", "exit_code", "message", "seconds"}
///   case-001/log.txt            the tool's stdout and stderr
///
/// Usage:
///   auto axes = {vawt::io::parse_sweep("wind.tsr=3,4,5")};
///   vawt::io::CaseList list = vawt::io::make_cases("configs/sandia-17m.yaml", axes,
///                                                  "transient-rigid", "out/cases");
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vawt::io {

struct SweepAxis {
  std::string key;                  ///< dotted key path of the config (wind.tsr)
  std::vector<std::string> values;  ///< as written on the command line
};

struct CaseEntry {
  std::string id;                   ///< case-001 ...
  std::vector<std::string> values;  ///< one per axis
  std::string status = "pending";   ///< pending | done | failed
  std::string message;              ///< a failure's last line of output
};

struct CaseList {
  std::string dir;          ///< the case list's folder
  std::string tool;         ///< modal | transient | transient-rigid
  std::string base_config;  ///< the config the cases were made from (absolute)
  std::vector<SweepAxis> axes;
  std::vector<CaseEntry> cases;
};

/// "KEY=V1,V2,..." (InputError naming --sweep).
SweepAxis parse_sweep(const std::string& text);
/// The base config's YAML with `key = value` pairs written in (the rules above), as text.
std::string config_with(const std::string& config_path,
                        const std::vector<std::pair<std::string, std::string>>& values);
/// The same from YAML text (`name` for messages).
std::string yaml_with(const std::string& yaml, const std::string& name,
                      const std::vector<std::pair<std::string, std::string>>& values);
/// Writes the case list into `dir` (which must not exist, or be empty): see above.
CaseList make_cases(const std::string& config_path, const std::vector<SweepAxis>& axes,
                    const std::string& tool, const std::string& dir);
/// A case list of given full configs (one per case, with its values of the axes), e.g. the best
/// designs of a search: written, checked and laid out as make_cases does.
CaseList make_case_list(const std::string& base_config, const std::vector<SweepAxis>& axes,
                        const std::vector<std::vector<std::string>>& values,
                        const std::vector<std::string>& configs, const std::string& tool,
                        const std::string& dir);
/// Reads DIR/cases.json and each case's status.json (InputError naming DIR if it is no case list).
CaseList read_cases(const std::string& dir);
/// Rewrites DIR/cases.csv from the list's statuses (atomically: a temporary file renamed).
void write_cases_csv(const CaseList& list);

/// DIR/ID/... paths.
std::string case_dir(const CaseList& list, const std::string& id);
/// A case is done when its status says so and its summary.json exists.
bool case_done(const CaseList& list, const std::string& id);
/// Writes DIR/ID/status.json atomically.
void write_status(const CaseList& list, const std::string& id, const nlohmann::json& status);
/// Index of a case id (InputError naming the id if unknown).
std::size_t case_index(const CaseList& list, const std::string& id);

}  // namespace vawt::io
