#include "section/spec.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace vawt::section {

bool PropertyOverrides::any() const {
  return EA || EI_flat || EI_edge || GJ || GA || GA_flat || GA_edge || mass || x_alpha || x_n ||
         radius_of_gyration || lambda || d0 || x_te || youngs_modulus || chord;
}

void apply(const PropertyOverrides& o, SectionProperties& p) {
  if (o.EA) p.EA = *o.EA;
  if (o.EI_flat) p.EI_flat = *o.EI_flat;
  if (o.EI_edge) p.EI_edge = *o.EI_edge;
  if (o.GJ) p.GJ = *o.GJ;
  if (o.GA) p.GA_flat = p.GA_edge = *o.GA;
  if (o.GA_flat) p.GA_flat = *o.GA_flat;
  if (o.GA_edge) p.GA_edge = *o.GA_edge;
  if (o.mass) p.mass = *o.mass;
  if (o.x_alpha) p.x_alpha = *o.x_alpha;
  if (o.x_n) p.x_n = *o.x_n;
  if (o.radius_of_gyration) p.r_alpha = *o.radius_of_gyration / p.semichord();
  if (o.lambda) p.lambda = *o.lambda;
  if (o.d0) p.d0 = *o.d0;
  if (o.x_te) p.x_te = *o.x_te;
  if (o.youngs_modulus) p.youngs_modulus = *o.youngs_modulus;
  if (o.chord) p.chord = *o.chord;
}

BuiltSection build_section(const SectionSpec& spec) {
  BuiltSection out;
  if (spec.kind == SectionSpec::Kind::kNacaShell) {
    NacaShellResult res = compute_naca_shell(spec.shell, spec.where);
    out.props = res.props;
    out.walls = res.walls;
  } else {
    SectionProperties p = spec.direct.props;
    p.r_alpha = spec.direct.radius_of_gyration / p.semichord();
    p.x_te = spec.direct.x_te ? *spec.direct.x_te : p.d0 - 0.75 * p.chord;
    out.props = p;
  }
  out.computed = out.props;
  apply(spec.overrides, out.props);
  const bool given = spec.kind == SectionSpec::Kind::kDirect || spec.overrides.EI_edge.has_value();
  if (given && spec.edgewise_axis == StiffnessAxis::kShearCentre) {
    SectionProperties& p = out.props;
    const double e = p.semichord() * p.x_n;
    const double parallel_axis = p.EA * e * e;
    if (!(p.EI_edge > parallel_axis)) {
      throw core::InputError(spec.where + ".EI_edgewise_nm2", core::format_number(p.EI_edge),
                             "an edgewise stiffness about the shear centre above EA (b x_n)^2 = " +
                                 core::format_number(parallel_axis) +
                                 " N m^2 (or say stiffness_axis: neutral_centre)");
    }
    p.EI_edge -= parallel_axis;
  }
  validate(out.props, spec.where);
  return out;
}

std::vector<SectionSpec> placed(std::vector<SectionSpec> specs, const geometry::BladePath& path) {
  const double L = path.length();
  const double z_top = path.at(0.0).z;
  const double z_bottom = path.at(L).z;
  for (SectionSpec& s : specs) {
    if (!s.z) continue;
    const double z = *s.z;
    const double tol = 1e-9 * std::abs(z_top - z_bottom);  // a height written to ~10 digits
    if (!(z >= std::min(z_top, z_bottom) - tol && z <= std::max(z_top, z_bottom) + tol)) {
      throw core::InputError(s.where + ".z_m", core::format_number(z),
                             "a height on the blade, from " + core::format_number(z_bottom) +
                                 " to " + core::format_number(z_top) + " m");
    }
    // z(s) is monotonic: bisection to round-off
    double lo = 0.0, hi = L;
    const double sign = z_top > z_bottom ? 1.0 : -1.0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * L; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (sign * (path.at(mid).z - z) > 0.0) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    s.s_over_l = std::clamp(0.5 * (lo + hi) / L, 0.0, 1.0);
    if (s.s_over_l < 1e-9) s.s_over_l = 0.0;  // on a hub: exactly the table's end
    if (s.s_over_l > 1.0 - 1e-9) s.s_over_l = 1.0;
  }
  std::stable_sort(specs.begin(), specs.end(), [](const SectionSpec& a, const SectionSpec& b) {
    return a.s_over_l < b.s_over_l;
  });
  return specs;
}

SectionTable build_sections(const std::vector<SectionSpec>& specs,
                            const geometry::BladePath& path) {
  std::vector<SectionTable::Station> st;
  for (const SectionSpec& s : placed(specs, path))
    st.push_back({s.s_over_l, build_section(s).props});
  return SectionTable(std::move(st));
}

}  // namespace vawt::section
