#include "drivers/fatigue_study.hpp"

#include <algorithm>
#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "post/fatigue.hpp"
#include "post/revolutions.hpp"

namespace vawt::drivers {

StationFatigue station_fatigue(const std::string& name, double s_over_length,
                               const std::vector<double>& stress, double seconds,
                               double revolutions, const post::FatigueSettings& f) {
  StationFatigue s;
  s.station = name;
  s.s_over_length = s_over_length;
  if (stress.empty() || !(seconds > 0.0)) return s;
  const std::vector<post::Cycle> cycles = post::rainflow(stress);
  double n = 0.0;
  for (const auto& c : cycles)
    n += c.count;
  const double hours = seconds / 3600.0;
  s.cycles_per_hour = n / hours;
  s.damage_per_hour = post::miner_damage(cycles, f) / hours;
  s.del_amplitude = post::damage_equivalent_amplitude(cycles, f, revolutions, post::sn_slope(f.sn));
  s.mean_stress = post::mean(stress.data(), stress.size());
  return s;
}

nlohmann::json to_json(const StationFatigue& s) {
  return {{"station", s.station},
          {"s_over_length", s.s_over_length},
          {"cycles_per_hour", s.cycles_per_hour},
          {"damage_per_hour", s.damage_per_hour},
          {"del_amplitude_mpa", s.del_amplitude / 1e6},
          {"mean_stress_mpa", s.mean_stress / 1e6}};
}

StationFatigue station_from_json(const nlohmann::json& j) {
  StationFatigue s;
  s.station = j.at("station").get<std::string>();
  s.s_over_length = j.at("s_over_length").get<double>();
  s.cycles_per_hour = j.at("cycles_per_hour").get<double>();
  s.damage_per_hour = j.at("damage_per_hour").get<double>();
  s.del_amplitude = 1e6 * j.at("del_amplitude_mpa").get<double>();
  s.mean_stress = 1e6 * j.at("mean_stress_mpa").get<double>();
  return s;
}

void write_fatigue(const post::FatigueSettings& f, std::vector<FatiguePoint> points,
                   io::Staging& out, nlohmann::json& summary, bool plot,
                   std::vector<std::string>& scripts, const std::string& title) {
  if (points.empty()) return;
  std::stable_sort(points.begin(), points.end(), [](const FatiguePoint& a, const FatiguePoint& b) {
    return a.wind_speed < b.wind_speed;
  });
  std::vector<double> speeds;
  for (const auto& p : points)
    speeds.push_back(p.wind_speed);
  for (std::size_t i = 1; i < speeds.size(); ++i) {
    if (!(speeds[i] > speeds[i - 1])) {
      throw core::InputError("wind speeds", core::format_number(speeds[i]),
                             "distinct wind speeds for a fatigue assessment over the year");
    }
  }
  std::vector<post::WindBin> bins;
  if (speeds.size() == 1 && f.wind.kind == post::WindDistribution::Kind::kWeibull) {
    post::WindBin b;
    b.wind_speed = speeds[0];
    b.low = 0.5 * speeds[0];
    b.high = 1.5 * speeds[0];
    b.hours_per_year = f.wind.hours_per_year *
                       (post::weibull_cdf(f.wind, b.high) - post::weibull_cdf(f.wind, b.low));
    bins.push_back(b);
  } else {
    bins = post::wind_bins(speeds, f.wind);
  }
  const std::size_t ns = points.front().stations.size();
  std::vector<double> per_year(ns, 0.0);
  io::CsvWriter csv(out.file("fatigue.csv"),
                    {"station", "s_over_length", "wind_speed_mps", "bin_low_mps", "bin_high_mps",
                     "hours_per_year_h", "cycles_per_hour", "cycles_per_year", "damage_per_hour",
                     "damage_per_year", "del_1p_amplitude_pa", "mean_stress_pa"});
  for (std::size_t k = 0; k < ns; ++k) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const StationFatigue& s = points[i].stations.at(k);
      const double h = bins[i].hours_per_year;
      per_year[k] += s.damage_per_hour * h;
      csv.row(s.station, s.s_over_length, bins[i].wind_speed, bins[i].low, bins[i].high, h,
              s.cycles_per_hour, s.cycles_per_hour * h, s.damage_per_hour, s.damage_per_hour * h,
              s.del_amplitude, s.mean_stress);
    }
  }
  csv.close();
  nlohmann::json stations = nlohmann::json::array();
  double life_min = std::numeric_limits<double>::infinity();
  std::string where;
  for (std::size_t k = 0; k < ns; ++k) {
    const double life = per_year[k] > 0.0 ? 1.0 / per_year[k] : -1.0;  // -1: no damage
    const auto& s = points.front().stations[k];
    stations.push_back({{"station", s.station},
                        {"s_over_length", s.s_over_length},
                        {"damage_per_year", per_year[k]},
                        {"life_years", life}});
    if (life >= 0.0 && life < life_min) {
      life_min = life;
      where = s.station;
    }
  }
  double hours = 0.0;
  for (const auto& b : bins)
    hours += b.hours_per_year;
  summary["fatigue_life_years_min"] = where.empty() ? -1.0 : life_min;
  summary["fatigue_life_station"] = where;
  const bool weibull = f.wind.kind == post::WindDistribution::Kind::kWeibull;
  summary["fatigue"] = {
      {"stations", stations},
      {"wind", weibull
                   ? nlohmann::json{{"distribution", f.wind.shape == 2.0 ? "rayleigh" : "weibull"},
                                    {"mean_mps", f.wind.mean_mps},
                                    {"shape", f.wind.shape}}
                   : nlohmann::json{{"distribution", "table"}}},
      {"operating_hours_per_year", hours},
      {"mean_stress", f.mean_stress == post::MeanStress::kGoodman  ? "goodman"
                      : f.mean_stress == post::MeanStress::kGerber ? "gerber"
                                                                   : "none"},
      {"ultimate_strength_mpa", f.ultimate_strength / 1e6},
      {"sn_source", f.sn.source},
      {"note", "life_years -1: no damage counted; trailing edge of blade 1; Miner sum to 1"}};
  if (plot) {
    scripts.push_back(out.file("fatigue_damage.gp"));
    out.file("fatigue_damage.png");
    std::ofstream gp(scripts.back());
    gp << "set terminal pngcairo size 900,600 font ',11'\nset output 'fatigue_damage.png'\n"
       << "set title 'Fatigue damage per year by wind bin: " << title << "'\nset grid\n"
       << "set xlabel 'wind speed [m/s]'\nset ylabel 'Miner damage per year [-]'\n"
       << "set logscale y\nset key outside right\nplot ";
    for (std::size_t k = 0; k < ns; ++k) {
      gp << "'-' w lp pt 7 lw 2 title '" << points.front().stations[k].station << "'"
         << (k + 1 < ns ? ", " : "\n");
    }
    for (std::size_t k = 0; k < ns; ++k) {
      for (std::size_t i = 0; i < points.size(); ++i) {
        const double d = points[i].stations[k].damage_per_hour * bins[i].hours_per_year;
        if (d > 0.0) gp << bins[i].wind_speed << ' ' << d << '\n';
      }
      gp << "e\n";
    }
  }
}

}  // namespace vawt::drivers
