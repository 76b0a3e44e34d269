#pragma once
/// \file
/// Fatigue of an aeroelastic study's stations (post/fatigue.hpp on the elastic histories), per
/// wind speed and over the year's wind distribution. Shared by `vawt-transient` (a config with a
/// `fatigue` section) and `vawt-cases gather` (the same numbers from a case list's summaries).
///
/// Stations: the trailing edge of blade 1 at the root (bottom hub attachment, s/l = 1) and at each
/// `transient.stations_s_over_length` (0.5: the equator), the point where vawt-transient reports
/// the vibratory stress. The model has no struts and no column: they are not assessed.
///
/// Per wind speed (one run): the history after the start-up revolutions (`transient_revs`, as
/// the vibratory stress) is rainflow counted; the window's Miner damage and cycle count give
/// rates per hour of operation, the damage-equivalent amplitude is referred to one cycle per
/// revolution (n_eq = the revolutions counted, slope: post::sn_slope).
/// Over the year: damage per year = sum over bins (post::wind_bins) of damage per hour x hours in
/// the bin; life = 1 / damage per year. A single wind speed stands for the bin U/2 .. 3U/2.
///
/// Outputs: fatigue.csv, summary keys fatigue_life_years_min, fatigue_life_station and a
/// `fatigue` object; with plots fatigue_damage.png (damage per year against wind speed).
///
/// Usage:
///   std::vector<FatiguePoint> pts = ...;  // from runs (fatigue_point) or summaries (from_json)
///   write_fatigue(c.fatigue, pts, out, summary_json, plot_scripts);
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/output.hpp"
#include "post/fatigue_params.hpp"

namespace vawt::drivers {

struct StationFatigue {
  std::string station;           ///< "root_te", "s0.5_te" (blade 1)
  double s_over_length = 0.0;    ///< from the top hub [-]
  double cycles_per_hour = 0.0;  ///< rainflow cycles (half cycles count 0.5) per hour [1/h]
  double damage_per_hour = 0.0;  ///< Miner damage per hour of operation [1/h]
  double del_amplitude = 0.0;    ///< damage-equivalent amplitude at 1 cycle per rev [Pa]
  double mean_stress = 0.0;      ///< mean over the window [Pa]
};
struct FatiguePoint {
  double wind_speed = 0.0;  ///< [m/s]
  std::vector<StationFatigue> stations;
};

/// The rates of one station's stress history [Pa] sampled over `seconds` and `revolutions`.
StationFatigue station_fatigue(const std::string& name, double s_over_length,
                               const std::vector<double>& stress, double seconds,
                               double revolutions, const post::FatigueSettings& f);

/// As written into a summary point ("fatigue": [...]) and read back by gather.
nlohmann::json to_json(const StationFatigue& s);
StationFatigue station_from_json(const nlohmann::json& j);

/// Writes fatigue.csv (and fatigue_damage.gp for plots, appended to `scripts` when `plot`) and adds
/// the life keys to `summary`. Points in any order (sorted by wind speed here).
void write_fatigue(const post::FatigueSettings& f, std::vector<FatiguePoint> points,
                   io::Staging& out, nlohmann::json& summary, bool plot,
                   std::vector<std::string>& scripts, const std::string& title);

}  // namespace vawt::drivers
