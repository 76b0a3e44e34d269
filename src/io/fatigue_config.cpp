#include "io/fatigue_config.hpp"

#include "core/error.hpp"

namespace vawt::io {

namespace {

/// [[a, b], ...] with positive numbers, at least `min` rows.
std::vector<std::pair<double, double>> read_pairs(const Node& n, const std::string& expected,
                                                  std::size_t min) {
  std::vector<std::pair<double, double>> out;
  for (const Node& row : n.elements()) {
    const std::vector<Node> v = row.elements();
    if (v.size() != 2) throw core::InputError(row.path(), "", expected);
    const double a = v[0].as_number(expected), b = v[1].as_number(expected);
    if (!(a > 0.0) || !(b >= 0.0)) {
      throw core::InputError(row.path(), core::format_number(a) + ", " + core::format_number(b),
                             expected);
    }
    out.emplace_back(a, b);
  }
  if (out.size() < min) {
    throw core::InputError(n.path(), std::to_string(out.size()) + " rows",
                           "at least " + std::to_string(min) + " rows of " + expected);
  }
  return out;
}

}  // namespace

post::FatigueSettings read_fatigue(const std::optional<Node>& node) {
  post::FatigueSettings f;
  if (!node) return f;
  f.enabled = true;
  const Node& n = *node;
  n.expect_keys({"mean_stress", "ultimate_strength_pa", "sn", "wind"});
  const std::string ms = n.choice_or("mean_stress", "goodman", {"goodman", "gerber", "none"});
  f.mean_stress = ms == "goodman"  ? post::MeanStress::kGoodman
                  : ms == "gerber" ? post::MeanStress::kGerber
                                   : post::MeanStress::kNone;
  f.ultimate_strength = n.positive_or("ultimate_strength_pa", f.ultimate_strength,
                                      "an ultimate tensile strength in Pa (> 0)");
  if (auto sn = n.optional_child("sn")) {
    sn->expect_keys({"s_ref_pa", "n_ref", "m", "table"});
    if (sn->has("table")) {
      f.sn = {};
      f.sn.kind = post::SnCurve::Kind::kTable;
      f.sn.table = read_pairs(sn->child("table"), "[cycles N, stress amplitude Pa] pairs", 2);
      for (std::size_t i = 1; i < f.sn.table.size(); ++i) {
        if (!(f.sn.table[i].first > f.sn.table[i - 1].first) ||
            !(f.sn.table[i].second < f.sn.table[i - 1].second) || !(f.sn.table[i].second > 0.0)) {
          throw core::InputError(
              sn->path() + ".table[" + std::to_string(i) + "]",
              core::format_number(f.sn.table[i].first) + ", " +
                  core::format_number(f.sn.table[i].second),
              "N rising and a positive stress amplitude falling along the table");
        }
      }
      f.sn.source = "config table";
    } else {
      f.sn = {};
      f.sn.s_ref = sn->positive("s_ref_pa", "the stress amplitude in Pa at n_ref cycles (> 0)");
      f.sn.n_ref = sn->positive("n_ref", "the cycles to failure at s_ref_pa (> 0)");
      f.sn.m = sn->positive("m", "the S-N inverse slope m of N = n_ref (s_ref / S)^m (> 0)");
      f.sn.source = "config power law";
    }
    sn->finish();
  }
  if (auto w = n.optional_child("wind")) {
    w->expect_keys({"mean_mps", "shape", "hours"});
    if (w->has("hours")) {
      f.wind.kind = post::WindDistribution::Kind::kTable;
      f.wind.hours = read_pairs(w->child("hours"), "[wind speed m/s, hours per year] pairs", 1);
    } else {
      f.wind.mean_mps =
          w->positive_or("mean_mps", f.wind.mean_mps, "a mean wind speed in m/s (> 0)");
      f.wind.shape = w->positive_or("shape", f.wind.shape, "a Weibull shape factor (> 0)");
    }
    w->finish();
  }
  n.finish();
  return f;
}

}  // namespace vawt::io
