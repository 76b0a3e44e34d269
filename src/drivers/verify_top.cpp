#include "drivers/verify_top.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vawt::drivers {

std::vector<int> top_designs(const optimize::SearchResult& r, const optimize::Problem& p, int k) {
  std::vector<int> order;
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    if (r.history[i].ok && r.history[i].feasible) order.push_back(static_cast<int>(i));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return r.history[static_cast<std::size_t>(a)].objective <
           r.history[static_cast<std::size_t>(b)].objective;
  });
  auto same = [&](const optimize::Evaluation& a, const optimize::Evaluation& b) {
    if (a.combination != b.combination) return false;
    for (std::size_t v = 0; v < p.variables.size(); ++v) {
      const double span = p.variables[v].upper - p.variables[v].lower;
      if (std::abs(a.x[v] - b.x[v]) > 1e-6 * span) return false;
    }
    return true;
  };
  std::vector<int> top;
  for (int i : order) {
    if (static_cast<int>(top.size()) >= k) break;
    bool dup = false;
    for (int j : top)
      dup = dup ||
            same(r.history[static_cast<std::size_t>(i)], r.history[static_cast<std::size_t>(j)]);
    if (!dup) top.push_back(i);
  }
  return top;
}

io::CaseList verify_top_cases(const DesignSearch& ds, const optimize::SearchResult& r,
                              const std::vector<int>& top, const std::string& dir) {
  const optimize::Problem& p = ds.problem;
  std::vector<double> speeds = p.verify.wind_speeds_mps;
  if (speeds.empty()) speeds = ds.config.base.wind_speeds;
  if (speeds.empty()) {
    throw core::InputError(p.config_path + ": optimize.verify.wind_speeds_mps", "",
                           "wind speeds for --verify-top (or a wind section)");
  }
  io::SweepAxis design{"design", {}}, wind{"wind.wind_speed_mps", {}};
  for (int i : top)
    design.values.push_back(std::to_string(i + 1));
  for (double u : speeds)
    wind.values.push_back(core::format_number(u));
  std::vector<std::vector<std::string>> values;
  std::vector<std::string> configs;
  for (std::size_t d = 0; d < top.size(); ++d) {
    const std::string yaml = ds.best_yaml(r.history.at(static_cast<std::size_t>(top[d])));
    for (const std::string& u : wind.values) {
      values.push_back({design.values[d], u});
      // as verify_design: the verify stepping, no snapshots or stress profiles
      configs.push_back(
          io::yaml_with(yaml, p.config_path,
                        {{"wind.wind_speed_mps", u},
                         {"transient.revs", std::to_string(p.verify.revs)},
                         {"transient.steps_per_rev", std::to_string(p.verify.steps_per_rev)},
                         {"transient.wake_snapshots_deg", "[]"},
                         {"transient.stress_azimuths_deg", "[]"}}));
    }
  }
  return io::make_case_list(p.config_path, {design, wind}, values, configs, "transient", dir);
}

}  // namespace vawt::drivers
