#include "section/properties.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vawt::section {

using core::format_number;
using core::InputError;

void validate(const SectionProperties& p, const std::string& where) {
  auto positive = [&](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InputError(where + "." + name, format_number(v), "a positive finite value");
    }
  };
  positive("EA_n", p.EA);
  positive("EI_flatwise_nm2", p.EI_flat);
  positive("EI_edgewise_nm2", p.EI_edge);
  positive("GJ_nm2", p.GJ);
  positive("GA_flatwise_n", p.GA_flat);
  positive("GA_edgewise_n", p.GA_edge);
  positive("mass_per_length_kg_m", p.mass);
  positive("chord_m", p.chord);
  positive("radius_of_gyration_m", p.r_alpha);
  if (!(p.lambda >= 0.0 && p.lambda < 1.0)) {
    throw InputError(where + ".lambda", format_number(p.lambda),
                     "a ratio I_yy/I_alpha in [0, 1) (1 leaves no flatwise rotary inertia)");
  }
  for (auto [name, v] :
       {std::pair{"mass_offset_xalpha", p.x_alpha}, std::pair{"neutral_offset_xn", p.x_n},
        std::pair{"ea_ac_distance_m", p.d0}, std::pair{"trailing_edge_offset_m", p.x_te}}) {
    if (!std::isfinite(v)) throw InputError(where + "." + name, format_number(v), "a finite value");
  }
  if (std::abs(p.x_alpha) >= 2.0) {
    throw InputError(where + ".mass_offset_xalpha", format_number(p.x_alpha),
                     "an offset inside the section, |x_alpha| < 2 semichords");
  }
}

SectionTable::SectionTable(std::vector<Station> stations) : stations_(std::move(stations)) {
  if (stations_.empty()) throw InputError("section", "", "at least one section station");
  for (std::size_t i = 1; i < stations_.size(); ++i) {
    const bool step = stations_[i].s_over_l == stations_[i - 1].s_over_l &&
                      (i < 2 || stations_[i - 2].s_over_l < stations_[i].s_over_l);
    if (!(stations_[i].s_over_l > stations_[i - 1].s_over_l) && !step) {
      throw InputError("section.stations[" + std::to_string(i) + "].s_over_length",
                       format_number(stations_[i].s_over_l),
                       "stations ascending in s/l (two at one place only for a step change)");
    }
  }
  if (stations_.size() > 1 &&
      (stations_.front().s_over_l > 0.0 || stations_.back().s_over_l < 1.0)) {
    throw InputError("section.stations",
                     "s/l from " + format_number(stations_.front().s_over_l) + " to " +
                         format_number(stations_.back().s_over_l),
                     "stations that cover the whole blade, s/l from 0 to 1");
  }
}

std::vector<double> SectionTable::steps() const {
  std::vector<double> out;
  for (std::size_t i = 1; i < stations_.size(); ++i) {
    if (stations_[i].s_over_l == stations_[i - 1].s_over_l) out.push_back(stations_[i].s_over_l);
  }
  return out;
}

SectionProperties SectionTable::at(double s_over_l) const {
  if (stations_.size() == 1) return stations_.front().props;
  s_over_l = std::clamp(s_over_l, 0.0, 1.0);
  auto it = std::upper_bound(stations_.begin() + 1, stations_.end() - 1, s_over_l,
                             [](double v, const Station& st) { return v < st.s_over_l; });
  const Station& a = *(it - 1);
  const Station& b = *it;
  const double w = (s_over_l - a.s_over_l) / (b.s_over_l - a.s_over_l);
  auto lerp = [w](double x, double y) { return x + w * (y - x); };
  SectionProperties p;
  p.EA = lerp(a.props.EA, b.props.EA);
  p.EI_flat = lerp(a.props.EI_flat, b.props.EI_flat);
  p.EI_edge = lerp(a.props.EI_edge, b.props.EI_edge);
  p.GJ = lerp(a.props.GJ, b.props.GJ);
  p.GA_flat = lerp(a.props.GA_flat, b.props.GA_flat);
  p.GA_edge = lerp(a.props.GA_edge, b.props.GA_edge);
  p.mass = lerp(a.props.mass, b.props.mass);
  p.x_alpha = lerp(a.props.x_alpha, b.props.x_alpha);
  p.x_n = lerp(a.props.x_n, b.props.x_n);
  p.r_alpha = lerp(a.props.r_alpha, b.props.r_alpha);
  p.lambda = lerp(a.props.lambda, b.props.lambda);
  p.d0 = lerp(a.props.d0, b.props.d0);
  p.chord = lerp(a.props.chord, b.props.chord);
  p.youngs_modulus = lerp(a.props.youngs_modulus, b.props.youngs_modulus);
  p.x_te = lerp(a.props.x_te, b.props.x_te);
  return p;
}

}  // namespace vawt::section
