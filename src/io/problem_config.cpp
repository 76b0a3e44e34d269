#include "io/problem_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <optional>
#include <sstream>
#include <variant>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/yaml_reader.hpp"
#include "section/spec.hpp"
#include "section/thin_walled.hpp"

namespace vawt::io {

using core::format_number;
using core::InputError;
namespace fs = std::filesystem;
using optimize::Design;

namespace {

YAML::Node find(const YAML::Node& root, const std::string& key);

using Setter = std::function<void(Design&, double)>;

/// A key bound to the design: its value in the base design and how to set it.
struct Binding {
  double value = 0.0;
  Setter set;
};

/// A field of the active geometry spec T, reached through a member pointer.
template <class T>
Binding geometry_field(const Case& c, double T::*field) {
  return {std::get<T>(c.path_spec).*field,
          [field](Design& d, double v) { std::get<T>(d.path).*field = v; }};
}

std::optional<Binding> bind_geometry(const std::string& k, const Case& c) {
  using namespace geometry;
  if (std::holds_alternative<SandiaSpec>(c.path_spec)) {
    if (k == "equator_radius_m") return geometry_field(c, &SandiaSpec::equator_radius);
    if (k == "arc_radius_m") return geometry_field(c, &SandiaSpec::arc_radius);
    if (k == "straight_length_m") return geometry_field(c, &SandiaSpec::straight_length);
  } else if (std::holds_alternative<TroposkienSpec>(c.path_spec)) {
    if (k == "equator_radius_m") return geometry_field(c, &TroposkienSpec::equator_radius);
    if (k == "half_height_m") return geometry_field(c, &TroposkienSpec::half_height);
  } else if (std::holds_alternative<TroposkienLengthSpec>(c.path_spec)) {
    if (k == "length_over_height") {
      return geometry_field(c, &TroposkienLengthSpec::length_over_height);
    }
    if (k == "half_height_m") return geometry_field(c, &TroposkienLengthSpec::half_height);
  } else if (std::holds_alternative<StraightSpec>(c.path_spec)) {
    if (k == "height_m") return geometry_field(c, &StraightSpec::height);
    if (k == "radius_top_m") return geometry_field(c, &StraightSpec::radius_top);
    if (k == "radius_bottom_m") return geometry_field(c, &StraightSpec::radius_bottom);
    if (k == "radius_m") {
      return Binding{std::get<StraightSpec>(c.path_spec).radius_top, [](Design& d, double v) {
                       auto& s = std::get<StraightSpec>(d.path);
                       s.radius_top = s.radius_bottom = v;
                     }};
    }
  }
  return std::nullopt;
}

/// A field of spec j (Case::section_specs order, which is Design::sections'), reached by a
/// function returning a reference to it.
Binding section_field(const Case& c, std::size_t j,
                      std::function<double&(section::SectionSpec&)> ref) {
  section::SectionSpec copy = c.section_specs.at(j);
  return {ref(copy), [j, ref](Design& d, double v) { ref(d.sections.at(j)) = v; }};
}

/// An override field of spec j: its base value is the override if given, else the computed
/// constant.
Binding override_field(const Case& c, std::size_t j,
                       std::optional<double> section::PropertyOverrides::*field, double base) {
  const auto& o = c.section_specs.at(j).overrides;
  return {(o.*field) ? *(o.*field) : base,
          [j, field](Design& d, double v) { d.sections.at(j).overrides.*field = v; }};
}

/// Key k (below "section." or "section.stations[i].") of spec j.
std::optional<Binding> bind_spec(const std::string& k, const Case& c, std::size_t j) {
  using section::SectionSpec;
  const SectionSpec& s = c.section_specs.at(j);
  using R = std::function<double&(SectionSpec&)>;
  // the constants the station is built with (a uniform blade's table is that one station)
  const section::SectionProperties used =
      c.section_stations ? section::build_section(s).props : c.sections.at(0.5);
  // overrides.<key>
  const std::string ov = "overrides.";
  if (k.rfind(ov, 0) == 0) {
    using O = section::PropertyOverrides;
    const std::string f = k.substr(ov.size());
    if (f == "EA_n") return override_field(c, j, &O::EA, used.EA);
    if (f == "EI_flatwise_nm2") return override_field(c, j, &O::EI_flat, used.EI_flat);
    if (f == "EI_edgewise_nm2") return override_field(c, j, &O::EI_edge, used.EI_edge);
    if (f == "GJ_nm2") return override_field(c, j, &O::GJ, used.GJ);
    if (f == "GA_n") return override_field(c, j, &O::GA, used.GA_flat);
    if (f == "GA_flatwise_n") return override_field(c, j, &O::GA_flat, used.GA_flat);
    if (f == "GA_edgewise_n") return override_field(c, j, &O::GA_edge, used.GA_edge);
    if (f == "mass_per_length_kg_m") return override_field(c, j, &O::mass, used.mass);
    if (f == "mass_offset_xalpha") return override_field(c, j, &O::x_alpha, used.x_alpha);
    if (f == "neutral_offset_xn") return override_field(c, j, &O::x_n, used.x_n);
    if (f == "radius_of_gyration_m") {
      return override_field(c, j, &O::radius_of_gyration, used.r_alpha * used.semichord());
    }
    if (f == "lambda") return override_field(c, j, &O::lambda, used.lambda);
    if (f == "ea_ac_distance_m") return override_field(c, j, &O::d0, used.d0);
    if (f == "trailing_edge_offset_m") return override_field(c, j, &O::x_te, used.x_te);
    if (f == "youngs_modulus_pa")
      return override_field(c, j, &O::youngs_modulus, used.youngs_modulus);
    if (f == "chord_m") return override_field(c, j, &O::chord, used.chord);
    return std::nullopt;
  }
  if (s.kind == SectionSpec::Kind::kNacaShell) {
    const std::vector<std::pair<std::string, R>> keys = {
        {"chord_m", [](SectionSpec& x) -> double& { return x.shell.chord; }},
        {"thickness_ratio", [](SectionSpec& x) -> double& { return x.shell.thickness_ratio; }},
        {"wall_thickness_m", [](SectionSpec& x) -> double& { return x.shell.wall_thickness; }},
        {"spar.end_x_over_c", [](SectionSpec& x) -> double& { return x.shell.spar_end_x_over_c; }},
        {"spar.wall_thickness_m",
         [](SectionSpec& x) -> double& { return x.shell.spar_wall_thickness; }},
        {"nonstructural_mass_kg_m",
         [](SectionSpec& x) -> double& { return x.shell.nonstructural_mass; }},
        {"nonstructural_x_over_c",
         [](SectionSpec& x) -> double& { return x.shell.nonstructural_x_over_c; }},
        {"edgewise_stiffness_factor",
         [](SectionSpec& x) -> double& { return x.shell.edgewise_stiffness_factor; }},
        {"flatwise_stiffness_factor",
         [](SectionSpec& x) -> double& { return x.shell.flatwise_stiffness_factor; }},
        {"material.youngs_modulus_pa",
         [](SectionSpec& x) -> double& { return x.shell.material.E; }},
        {"material.shear_modulus_pa", [](SectionSpec& x) -> double& { return x.shell.material.G; }},
        {"material.density_kg_m3",
         [](SectionSpec& x) -> double& { return x.shell.material.density; }},
        {"material.yield_stress_pa",
         [](SectionSpec& x) -> double& { return x.shell.material.yield_stress; }}};
    for (const auto& [name, ref] : keys) {
      if (k == name) return section_field(c, j, ref);
    }
    return std::nullopt;
  }
  const std::vector<std::pair<std::string, R>> keys = {
      {"chord_m", [](SectionSpec& x) -> double& { return x.direct.props.chord; }},
      {"EA_n", [](SectionSpec& x) -> double& { return x.direct.props.EA; }},
      {"EI_flatwise_nm2", [](SectionSpec& x) -> double& { return x.direct.props.EI_flat; }},
      {"EI_edgewise_nm2", [](SectionSpec& x) -> double& { return x.direct.props.EI_edge; }},
      {"GJ_nm2", [](SectionSpec& x) -> double& { return x.direct.props.GJ; }},
      {"GA_flatwise_n", [](SectionSpec& x) -> double& { return x.direct.props.GA_flat; }},
      {"GA_edgewise_n", [](SectionSpec& x) -> double& { return x.direct.props.GA_edge; }},
      {"mass_per_length_kg_m", [](SectionSpec& x) -> double& { return x.direct.props.mass; }},
      {"mass_offset_xalpha", [](SectionSpec& x) -> double& { return x.direct.props.x_alpha; }},
      {"neutral_offset_xn", [](SectionSpec& x) -> double& { return x.direct.props.x_n; }},
      {"radius_of_gyration_m",
       [](SectionSpec& x) -> double& { return x.direct.radius_of_gyration; }},
      {"lambda", [](SectionSpec& x) -> double& { return x.direct.props.lambda; }},
      {"ea_ac_distance_m", [](SectionSpec& x) -> double& { return x.direct.props.d0; }},
      {"youngs_modulus_pa",
       [](SectionSpec& x) -> double& { return x.direct.props.youngs_modulus; }}};
  for (const auto& [name, ref] : keys) {
    if (k == name) return section_field(c, j, ref);
  }
  if (k == "GA_n") {
    return Binding{s.direct.props.GA_flat, [j](Design& d, double v) {
                     auto& p = d.sections.at(j).direct.props;
                     p.GA_flat = p.GA_edge = v;
                   }};
  }
  if (k == "trailing_edge_offset_m") {
    return Binding{used.x_te, [j](Design& d, double v) { d.sections.at(j).direct.x_te = v; }};
  }
  return std::nullopt;
}

/// A numeric key of the whole rotor (rotor.tower, guys, drive_train, joints; the config has
/// rotor.tower), `k` without its "rotor." prefix: the column's section given by its stiffnesses
/// (not its tube), the guys' stiffness and pretension, the drive train, the flexible joints.
std::optional<Binding> bind_rotor(const std::string& k, const Case& c) {
  if (!c.rotor.enabled) return std::nullopt;
  using beam::RotorOptions;
  using F = double& (*)(RotorOptions&);
  const std::vector<std::pair<std::string, F>> keys = {
      {"tower.EA_n", [](RotorOptions& r) -> double& { return r.tower.EA; }},
      {"tower.EI_nm2", [](RotorOptions& r) -> double& { return r.tower.EI; }},
      {"tower.GJ_nm2", [](RotorOptions& r) -> double& { return r.tower.GJ; }},
      {"tower.GA_n", [](RotorOptions& r) -> double& { return r.tower.GA; }},
      {"tower.mass_kg_per_m", [](RotorOptions& r) -> double& { return r.tower.mass; }},
      {"tower.polar_inertia_kg_m",
       [](RotorOptions& r) -> double& { return r.tower.polar_inertia; }},
      {"guys.EA_n", [](RotorOptions& r) -> double& { return r.guys.EA; }},
      {"guys.pretension_n", [](RotorOptions& r) -> double& { return r.guys.pretension; }},
      {"drive_train.shaft_stiffness_nm_per_rad",
       [](RotorOptions& r) -> double& { return r.drive_train.shaft_stiffness; }},
      {"drive_train.generator_inertia_kg_m2",
       [](RotorOptions& r) -> double& { return r.drive_train.generator_inertia; }},
      {"joints.translational_stiffness_n_per_m",
       [](RotorOptions& r) -> double& { return r.joints.translational; }},
      {"joints.rotational_stiffness_nm_per_rad",
       [](RotorOptions& r) -> double& { return r.joints.rotational; }}};
  for (const auto& [name, ref] : keys) {
    if (k == name) {
      RotorOptions copy = c.rotor;
      const F f = ref;
      return Binding{f(copy), [f](Design& d, double v) { f(d.rotor) = v; }};
    }
  }
  return std::nullopt;
}

/// section.<k>: a key of the single section, or of one station: stations[i].<key>, or
/// stations[i].above.<key> / stations[i].below.<key> for a station that is a step. `where`
/// names the variable in messages: an index past the list or a step's key without its side is
/// an InputError naming them; any other key the station does not have is nothing.
std::optional<Binding> bind_section(const std::string& k, const Case& c, const std::string& where) {
  const std::string st = "stations[";
  if (k.rfind(st, 0) != 0) {
    if (c.section_specs.size() != 1 || c.section_stations) return std::nullopt;
    return bind_spec(k, c, 0);
  }
  if (!c.section_stations) return std::nullopt;
  const std::size_t close = k.find(']');
  if (close == std::string::npos || close == st.size() || close + 2 > k.size() ||
      k[close + 1] != '.') {
    return std::nullopt;
  }
  const std::string index = k.substr(st.size(), close - st.size());
  if (index.find_first_not_of("0123456789") != std::string::npos || index.size() > 6) {
    return std::nullopt;
  }
  // the stations as written: the specs' key paths are section.stations[i] (.above/.below)
  const std::string prefix = "section.stations[";
  std::size_t count = 0;
  for (const section::SectionSpec& s : c.section_specs) {
    if (s.where.rfind(prefix, 0) == 0) {
      count =
          std::max(count, static_cast<std::size_t>(std::stoul(s.where.substr(prefix.size()))) + 1);
    }
  }
  if (count == 0) return std::nullopt;  // no spec named as a station (not the reader's naming)
  const std::size_t i = std::stoul(index);
  if (i >= count) {
    throw InputError(where, index,
                     "a station index 0 to " + std::to_string(count - 1) +
                         " (section.stations has " + std::to_string(count) + " entries)");
  }
  const std::string station = prefix + index + "]";
  std::string rest = k.substr(close + 2);
  std::string path = station;
  const auto spec_at = [&c](const std::string& p) -> std::optional<std::size_t> {
    for (std::size_t j = 0; j < c.section_specs.size(); ++j)
      if (c.section_specs[j].where == p) return j;
    return std::nullopt;
  };
  if (!spec_at(station)) {  // a step: its two sides are specs
    const std::size_t dot = rest.find('.');
    const std::string side = rest.substr(0, dot);
    if ((side != "above" && side != "below") || dot == std::string::npos) {
      throw InputError(
          where, rest,
          station + " is a step: " + station + ".above.<key> or " + station + ".below.<key>");
    }
    path += "." + side;
    rest = rest.substr(dot + 1);
  }
  const std::optional<std::size_t> j = spec_at(path);
  if (!j) return std::nullopt;
  return bind_spec(rest, c, *j);
}

/// The numeric design key `key` of the case, or nothing (an InputError naming `where` for a
/// station index or step side that the config does not have).
std::optional<Binding> bind(const std::string& key, const Case& c, const std::string& where) {
  if (key == "rotor.rotor_speed_rpm") {
    return Binding{c.rotor_speed_rpm, [](Design& d, double v) { d.rotor_speed_rpm = v; }};
  }
  const std::string r = "rotor.";
  if (key.rfind(r, 0) == 0) return bind_rotor(key.substr(r.size()), c);
  const std::string g = "geometry.", s = "section.";
  if (key.rfind(g, 0) == 0) return bind_geometry(key.substr(g.size()), c);
  if (key.rfind(s, 0) == 0 && c.has_section) return bind_section(key.substr(s.size()), c, where);
  return std::nullopt;
}

const char* kNumericKeys =
    "a numeric design key: rotor.rotor_speed_rpm, geometry.<a number of the shape given, e.g. "
    "geometry.arc_radius_m>, section.<a number of a single section, e.g. "
    "section.wall_thickness_m, or section.overrides.<key>>, or with stations "
    "section.stations[i].<the same keys of station i> (a step: section.stations[i].above.<key>, "
    "section.stations[i].below.<key>), and with rotor.tower "
    "rotor.tower.{EA_n, EI_nm2, GJ_nm2, GA_n, mass_kg_per_m, polar_inertia_kg_m} (a column "
    "given by its tube: write these keys instead to vary it), rotor.guys.{EA_n, pretension_n}, "
    "rotor.drive_train.{shaft_stiffness_nm_per_rad, generator_inertia_kg_m2}, "
    "rotor.joints.{translational_stiffness_n_per_m, rotational_stiffness_nm_per_rad}";

optimize::Choice bind_choice(const std::string& key, const std::vector<std::string>& values,
                             const Case& c, const std::string& where) {
  optimize::Choice ch;
  ch.key = key;
  ch.values = values;
  if (key == "section.material") {
    if (!c.has_section || c.section_stations ||
        c.section_specs.front().kind != section::SectionSpec::Kind::kNacaShell) {
      throw InputError(where, key, "a single naca_shell section whose material to choose");
    }
    std::vector<section::Material> mats;
    for (const std::string& v : values) {
      try {
        mats.push_back(section::material_by_name(v));
      } catch (const InputError&) {
        std::string list;
        for (const auto& n : section::material_names())
          list += (list.empty() ? "" : ", ") + n;
        throw InputError(where + " (section.material)", v, "one of " + list);
      }
    }
    ch.set = [mats](Design& d, std::size_t i) { d.sections.front().shell.material = mats[i]; };
    return ch;
  }
  // switches and counts: each value parsed now, applied by index
  auto text_choice = [&](const std::vector<std::string>& allowed, auto apply) {
    for (const std::string& v : values) {
      if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed)
          list += (list.empty() ? "" : ", ") + a;
        throw InputError(where, v, "one of " + list);
      }
    }
    ch.set = [values, apply](Design& d, std::size_t i) { apply(d, values[i]); };
    return ch;
  };
  auto int_choice = [&](int lo, auto apply) {
    std::vector<int> n;
    for (const std::string& v : values) {
      char* end = nullptr;
      const long k = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || k < lo || k > 1000000) {
        throw InputError(where, v, "an integer >= " + std::to_string(lo));
      }
      n.push_back(static_cast<int>(k));
    }
    ch.set = [n, apply](Design& d, std::size_t i) { apply(d, n[i]); };
    return ch;
  };
  const std::vector<std::string> booleans = {"true", "false"};
  if (key == "rotor.blades") return int_choice(1, [](Design& d, int n) { d.blades = n; });
  if (key == "structure.tension") {
    return text_choice({"auto", "closed_form", "static"}, [](Design& d, const std::string& v) {
      d.beam.tension = v == "closed_form" ? beam::TensionModel::kClosedForm
                       : v == "static"    ? beam::TensionModel::kStatic
                                          : beam::TensionModel::kAuto;
    });
  }
  if (key == "structure.inertia44") {
    return text_choice({"default", "thesis"}, [](Design& d, const std::string& v) {
      d.beam.thesis_inertia44 = v == "thesis";
    });
  }
  if (key == "structure.mass_offset") {
    return text_choice(booleans,
                       [](Design& d, const std::string& v) { d.beam.mass_offset = v == "true"; });
  }
  if (key == "modal.coriolis") {
    return text_choice(booleans,
                       [](Design& d, const std::string& v) { d.modal.coriolis = v == "true"; });
  }
  if (key == "modal.stiffening") {
    return text_choice(
        booleans, [](Design& d, const std::string& v) { d.modal.terms.stiffening = v == "true"; });
  }
  if (key == "modal.softening") {
    return text_choice(
        booleans, [](Design& d, const std::string& v) { d.modal.terms.softening = v == "true"; });
  }
  if (key == "structure.mesh_elements") {
    return int_choice(2, [](Design& d, int n) { d.beam.elements = n; });
  }
  if (key == "structure.gauss_points") {
    return int_choice(2, [](Design& d, int n) { d.beam.gauss_points = n; });
  }
  if (key == "section.panels_per_surface" && c.has_section && !c.section_stations &&
      c.section_specs.front().kind == section::SectionSpec::Kind::kNacaShell) {
    return int_choice(16,
                      [](Design& d, int n) { d.sections.front().shell.panels_per_surface = n; });
  }
  const std::optional<Binding> b = bind(key, c, where);
  if (!b) {
    throw InputError(where, key,
                     std::string("section.material, rotor.blades, structure.tension, "
                                 "structure.inertia44, structure.mass_offset, "
                                 "structure.mesh_elements, structure.gauss_points, "
                                 "modal.coriolis, modal.stiffening, modal.softening, "
                                 "section.panels_per_surface, or ") +
                         kNumericKeys);
  }
  std::vector<double> x;
  for (const std::string& v : values) {
    char* end = nullptr;
    const double num = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(num)) {
      throw InputError(where, v, "numbers (" + key + " is numeric)");
    }
    x.push_back(num);
  }
  const Setter set = b->set;
  ch.set = [x, set](Design& d, std::size_t i) { set(d, x[i]); };
  return ch;
}

/// optimize.constraints.rotor_modes: a non-empty list of distinct families (a config with a tower).
optimize::RotorModeFamilies parse_rotor_modes(const YAML::Node& y, const std::string& where,
                                              bool tower) {
  if (!tower) {
    throw InputError(where, "given without rotor.tower",
                     "rotor.tower too (the families are those of the whole rotor's modes)");
  }
  const char* expected = "a list of rotor mode families: blade, tower, drive_train";
  if (!y.IsSequence() || y.size() == 0) throw InputError(where, YAML::Dump(y), expected);
  optimize::RotorModeFamilies f{false, false, false};
  for (const auto& e : y) {
    const std::string v = e.IsScalar() ? e.as<std::string>() : YAML::Dump(e);
    bool* slot = v == "blade"         ? &f.blade
                 : v == "tower"       ? &f.tower
                 : v == "drive_train" ? &f.drive_train
                                      : nullptr;
    if (slot == nullptr || !e.IsScalar()) {
      throw InputError(where, v, "one of blade, tower, drive_train");
    }
    if (*slot) throw InputError(where, v, "each family once");
    *slot = true;
  }
  return f;
}

optimize::Objective parse_objective(const std::string& s) {
  if (s == "mass") return optimize::Objective::kMass;
  if (s == "mass_per_swept_area") return optimize::Objective::kMassPerSweptArea;
  if (s == "min_margin") return optimize::Objective::kMinMargin;
  return optimize::Objective::kWeighted;
}

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string p;
  while (std::getline(ss, p, '.'))
    parts.push_back(p);
  return parts;
}

/// A part of a dotted path: "stations[2]" is the map key "stations" and list element 2.
struct PathPart {
  std::string key;
  std::optional<std::size_t> index;
};
PathPart path_part(const std::string& part) {
  const std::size_t br = part.find('[');
  if (br == std::string::npos || part.back() != ']') return {part, std::nullopt};
  const std::string idx = part.substr(br + 1, part.size() - br - 2);
  if (idx.empty() || idx.size() > 6 || idx.find_first_not_of("0123456789") != std::string::npos) {
    return {part, std::nullopt};
  }
  return {part.substr(0, br), static_cast<std::size_t>(std::stoul(idx))};
}

/// Sets the scalar at a dotted path that find() found.
void set(YAML::Node& root, const std::string& key, const std::string& value) {
  const auto parts = split_path(key);
  YAML::Node n;
  n.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const PathPart pp = path_part(parts[i]);
    YAML::Node next = n[pp.key];
    if (pp.index) {
      YAML::Node element = next[*pp.index];
      next.reset(element);
    }
    n.reset(next);
  }
  n[parts.back()] = value;
}

/// The node at a dotted path, list elements as [i] (undefined if absent); never modifies the
/// tree.
YAML::Node find(const YAML::Node& root, const std::string& key) {
  YAML::Node n;
  n.reset(root);
  for (const std::string& part : split_path(key)) {
    const PathPart pp = path_part(part);
    const YAML::Node& cn = n;
    if (!cn.IsMap() || !cn[pp.key]) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(cn[pp.key]);
    if (pp.index) {
      const YAML::Node& list = n;
      if (!list.IsSequence() || *pp.index >= list.size()) {
        return YAML::Node(YAML::NodeType::Undefined);
      }
      n.reset(list[*pp.index]);
    }
  }
  return n;
}

/// Whether the station spec holding a section.stations[i]... key is a YAML alias of another
/// station spec (&anchor / *anchor): best.yaml, written by setting the key, would change both
/// while the design changes one.
bool aliased_station(const YAML::Node& root, const std::string& key) {
  if (key.rfind("section.stations[", 0) != 0) return false;
  const YAML::Node stations = root["section"]["stations"];
  std::vector<YAML::Node> specs;
  for (const YAML::Node& e : stations) {
    if (e["above"] || e["below"]) {
      if (e["above"]) specs.push_back(e["above"]);
      if (e["below"]) specs.push_back(e["below"]);
    } else {
      specs.push_back(e);
    }
  }
  // the spec: the key's path up to its station (and side)
  const auto parts = split_path(key);
  const bool step = parts.size() > 2 && (parts[2] == "above" || parts[2] == "below");
  std::string spec_path = parts[0] + "." + parts[1] + (step ? "." + parts[2] : "");
  const YAML::Node spec = find(root, spec_path);
  int same = 0;
  for (const YAML::Node& s : specs)
    if (s.is(spec)) ++same;
  return same > 1;
}

std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

/// mlsl's sample takes at most optimize::kMlslMostVariables variables: an InputError naming
/// `where` (the key or flag) and `value` otherwise.
void check_mlsl_size(const std::string& where, const std::string& value,
                     const optimize::ProblemSettings& p) {
  if (p.search.global == "mlsl" && p.variables.size() > optimize::kMlslMostVariables) {
    throw InputError(where, value,
                     "a global stage other than mlsl for " + std::to_string(p.variables.size()) +
                         " design variables (mlsl's low-discrepancy sample takes at most " +
                         std::to_string(optimize::kMlslMostVariables) + "; multistart any number)");
  }
}

}  // namespace

void apply_overrides(ProblemConfig& pc, const Overrides& o) {
  optimize::SearchSettings& s = pc.settings.search;
  if (!o.algorithm.empty()) {
    const std::vector<std::string> globals = {"direct-l", "isres", "crs2", "multistart", "mlsl"};
    const std::vector<std::string> locals = {"cobyla", "bobyqa", "slsqp", "mma", "ccsaq"};
    std::string g = "none", l = "none";
    std::stringstream ss(o.algorithm);
    std::string item;
    int parts = 0;
    while (std::getline(ss, item, '+')) {
      ++parts;
      if (std::find(globals.begin(), globals.end(), item) != globals.end() && g == "none") {
        g = item;
      } else if (std::find(locals.begin(), locals.end(), item) != locals.end() && l == "none") {
        l = item;
      } else if (item != "none") {
        throw InputError(
            "--algorithm", o.algorithm,
            "GLOBAL+LOCAL, GLOBAL or LOCAL with GLOBAL one of direct-l, "
            "isres, crs2, multistart, mlsl and LOCAL one of cobyla, bobyqa, slsqp, mma, "
            "ccsaq");
      }
    }
    if (parts == 0 || (g == "none" && l == "none")) {
      throw InputError("--algorithm", o.algorithm, "at least one algorithm");
    }
    if (pc.design.rotor.enabled && optimize::gradient_local(l)) {
      throw InputError("--algorithm", o.algorithm, optimize::kNoGradientsWithTower);
    }
    s.global = g;
    s.local = l;
    check_mlsl_size("--algorithm", o.algorithm, pc.settings);
  }
  if (o.max_evals) {
    if (*o.max_evals < 1)
      throw InputError("--max-evals", std::to_string(*o.max_evals), "at least 1");
    s.max_evals = *o.max_evals;
  }
  if (o.seed) {
    if (*o.seed < 0) throw InputError("--seed", std::to_string(*o.seed), "0 or more");
    s.seed = static_cast<unsigned>(*o.seed);
  }
}

optimize::Design design_of(const Case& c) {
  optimize::Design d;
  d.blades = c.blades;
  d.rotor_speed_rpm = c.rotor_speed_rpm;
  d.path = c.path_spec;
  d.sections = c.section_specs;
  d.beam = c.beam;
  d.modal = c.modal.modal;
  d.rotor = c.rotor;
  return d;
}

ProblemConfig load_problem(const std::string& config_path, const LoadOptions& options) {
  ProblemConfig pc;
  pc.config_path = fs::absolute(config_path).lexically_normal().string();
  {
    std::ifstream in(config_path);
    if (!in) throw InputError(config_path, "", "a readable config file");
    std::stringstream ss;
    ss << in.rdbuf();
    pc.yaml_text = ss.str();
  }
  // The case itself must load (every other section checked by the config reader).
  pc.base = load_case(config_path, options);
  const Case& base = pc.base;
  const Node root = Node::load_file(config_path);
  const auto where = [&](const std::string& k) { return config_path + ": optimize." + k; };
  const auto o = root.optional_child("optimize");
  if (!o) {
    throw InputError(config_path + ": optimize", "",
                     "an optimize section (variables, objective, "
                     "constraints; README \"vawt-optimize\")");
  }
  if (!base.has_section) {
    throw InputError(config_path + ": section", "", "a blade section to optimize");
  }
  optimize::ProblemSettings& p = pc.settings;
  o->expect_keys(
      {"objective", "weights", "variables", "choices", "constraints", "search", "verify"});
  p.objective = parse_objective(
      o->choice_or("objective", "mass", {"mass", "mass_per_swept_area", "min_margin", "weighted"}));
  if (auto w = o->optional_child("weights")) {
    w->expect_keys({"mass", "margin"});
    p.weight_mass = w->non_negative_or("mass", 1.0, "a weight >= 0");
    p.weight_margin = w->non_negative_or("margin", 1.0, "a weight >= 0");
    w->finish();
  }
  const YAML::Node yroot = YAML::Load(pc.yaml_text);
  // variables: key: [lower, upper]
  if (auto v = o->optional_child("variables")) {
    const YAML::Node yv = yroot["optimize"]["variables"];
    if (!yv.IsMap()) throw InputError(where("variables"), "", "a map of key: [lower, upper]");
    for (const auto& kv : yv) {
      const std::string key = kv.first.as<std::string>();
      v->ignore(key);
      optimize::Variable var;
      var.key = key;
      const YAML::Node b = kv.second;
      bool good = b.IsSequence() && b.size() == 2;
      try {
        if (good) {
          var.lower = b[0].as<double>();
          var.upper = b[1].as<double>();
        }
      } catch (const YAML::Exception&) {
        good = false;
      }
      if (!good || !(var.lower < var.upper) || !std::isfinite(var.lower) ||
          !std::isfinite(var.upper)) {
        throw InputError(where("variables." + key), YAML::Dump(b),
                         "bounds [lower, upper], lower < upper");
      }
      // a key the config gives (so that best.yaml, written by setting it, is the design
      // evaluated) and that a design can vary
      const YAML::Node cur = find(yroot, key);
      bool numeric = cur && cur.IsScalar();
      if (numeric) {
        try {
          (void)cur.as<double>();
        } catch (const YAML::Exception&) {
          numeric = false;
        }
      }
      // bound first: a station index the config does not have is named as such
      const std::optional<Binding> bound = io::bind(key, base, where("variables." + key));
      if (bound && numeric && aliased_station(yroot, key)) {
        throw InputError(where("variables." + key), key,
                         "a station written out, not a YAML alias (*name) of another station: "
                         "best.yaml would set both");
      }
      if (!bound || !numeric) {
        throw InputError(where("variables." + key), key,
                         std::string("a numeric key the config gives, and ") + kNumericKeys);
      }
      if (key == "rotor.rotor_speed_rpm" && !(var.lower > 0.0)) {
        throw InputError(where("variables." + key), YAML::Dump(b),
                         "bounds of a rotor speed above 0 rpm (the margins are ratios to nP)");
      }
      var.start = std::clamp(bound->value, var.lower, var.upper);
      var.set = bound->set;
      p.variables.push_back(var);
    }
    v->finish();
  }
  if (auto ch = o->optional_child("choices")) {
    const YAML::Node yc = yroot["optimize"]["choices"];
    if (!yc.IsMap()) throw InputError(where("choices"), "", "a map of key: [value, value, ...]");
    for (const auto& kv : yc) {
      const std::string key = kv.first.as<std::string>();
      ch->ignore(key);
      if (!kv.second.IsSequence() || kv.second.size() == 0) {
        throw InputError(where("choices." + key), YAML::Dump(kv.second), "a list of values");
      }
      std::vector<std::string> values;
      for (const auto& e : kv.second) {
        if (!e.IsScalar()) {
          throw InputError(where("choices." + key), YAML::Dump(e), "scalar values");
        }
        values.push_back(e.as<std::string>());
      }
      if (!find(yroot, key)) {
        throw InputError(where("choices." + key), key,
                         "the dotted path of a key present in the config");
      }
      p.choices.push_back(bind_choice(key, values, base, where("choices." + key)));
    }
    ch->finish();
  }
  if (p.variables.empty() && p.choices.empty()) {
    throw InputError(where("variables"), "", "at least one design variable or choice");
  }
  optimize::Constraints& k = p.constraints;
  if (auto c = o->optional_child("constraints")) {
    c->expect_keys({"modes", "harmonics", "margin_percent", "band_rpm", "band_percent",
                    "band_step_rpm", "min_first_frequency_hz", "overspeed_rpm", "safety_factor",
                    "allowable_stress_pa", "rotor_modes"});
    k.modes = c->integer_or("modes", k.modes, "a number of modes >= 1");
    if (k.modes < 1)
      throw InputError(where("constraints.modes"), std::to_string(k.modes), "at least 1");
    // the modal runs solve these modes plus extra_modes (io::check_limits's rule)
    const long most = 3L * (base.beam.elements - 1L) - 2L - base.modal.extra_modes;
    if (k.modes > most) {
      throw InputError(where("constraints.modes"), std::to_string(k.modes),
                       "at most " + std::to_string(most) + " modes for a mesh of " +
                           std::to_string(base.beam.elements) + " elements");
    }
    k.harmonics = c->integer_or("harmonics", k.harmonics, "a number of harmonics >= 0");
    if (k.harmonics < 0 || k.harmonics > kMaxHarmonics) {
      throw InputError(where("constraints.harmonics"), std::to_string(k.harmonics),
                       "0 to " + std::to_string(kMaxHarmonics));
    }
    k.margin_percent = c->non_negative_or("margin_percent", k.margin_percent, "a margin in % >= 0");
    if (auto b = c->optional_child("band_rpm")) {
      const auto e = b->elements();
      if (e.size() != 2)
        throw InputError(where("constraints.band_rpm"), "", "[lower, upper] in rpm");
      k.band_lo_rpm = e[0].as_number("a speed in rpm");
      k.band_hi_rpm = e[1].as_number("a speed in rpm");
      k.band_follows_speed = false;
      if (!(k.band_lo_rpm >= 0.0 && k.band_hi_rpm >= k.band_lo_rpm)) {
        throw InputError(where("constraints.band_rpm"),
                         format_number(k.band_lo_rpm) + ", " + format_number(k.band_hi_rpm),
                         "0 <= lower <= upper");
      }
    } else {
      k.band_percent =
          c->non_negative_or("band_percent", k.band_percent, "a band half-width in % >= 0");
      if (k.band_percent >= 100.0) {
        throw InputError(where("constraints.band_percent"), format_number(k.band_percent),
                         "a band half-width below 100 %");
      }
    }
    k.band_step_rpm = c->positive_or("band_step_rpm", 1.0, "a speed step in rpm (> 0)");
    k.min_first_frequency_hz =
        c->non_negative_or("min_first_frequency_hz", 0.0, "a frequency in Hz >= 0");
    k.overspeed_rpm = c->non_negative_or("overspeed_rpm", 0.0, "a speed in rpm >= 0");
    k.safety_factor = c->non_negative_or("safety_factor", 0.0, "a safety factor >= 0 (0: none)");
    k.allowable_stress_pa =
        c->non_negative_or("allowable_stress_pa", 0.0, "a stress in Pa (0: the material's yield)");
    if (c->has("rotor_modes")) {
      c->ignore("rotor_modes");
      k.rotor_modes = parse_rotor_modes(yroot["optimize"]["constraints"]["rotor_modes"],
                                        where("constraints.rotor_modes"), base.rotor.enabled);
    }
    c->finish();
  }
  if (!k.band_follows_speed) {  // a band of fixed speeds would not see the speed variable
    for (const optimize::Variable& var : p.variables) {
      if (var.key != "rotor.rotor_speed_rpm") continue;
      throw InputError(where("constraints.band_rpm"),
                       format_number(k.band_lo_rpm) + ", " + format_number(k.band_hi_rpm),
                       "constraints.band_percent instead (a band that follows the "
                       "rotor.rotor_speed_rpm variable: rotor speed -+ band_percent)");
    }
  }
  const auto& first = base.section_specs.front();
  const double yield = first.kind == section::SectionSpec::Kind::kNacaShell
                           ? first.shell.material.yield_stress
                           : 0.0;
  if (k.safety_factor > 0.0 && k.allowable_stress_pa == 0.0 && !(yield > 0.0)) {
    throw InputError(where("constraints.allowable_stress_pa"), "",
                     "an allowable stress: the (first station's) section has no material "
                     "yield stress");
  }
  if (k.overspeed_rpm > 0.0 && !k.band_follows_speed && k.overspeed_rpm < k.band_hi_rpm) {
    throw InputError(where("constraints.overspeed_rpm"), format_number(k.overspeed_rpm),
                     "a speed at or above the band's upper end");
  }
  if (auto s = o->optional_child("search")) {
    s->expect_keys({"global", "local", "max_evals", "global_share", "seed", "xtol"});
    p.search.global = s->choice_or("global", p.search.global,
                                   {"direct-l", "isres", "crs2", "multistart", "mlsl", "none"});
    check_mlsl_size(where("search.global"), p.search.global, p);
    p.search.local = s->choice_or("local", p.search.local,
                                  {"cobyla", "bobyqa", "slsqp", "mma", "ccsaq", "none"});
    p.search.max_evals =
        s->integer_or("max_evals", p.search.max_evals, "an evaluation budget >= 1");
    if (p.search.max_evals < 1) {
      throw InputError(where("search.max_evals"), std::to_string(p.search.max_evals), "at least 1");
    }
    p.search.global_share =
        s->number_or("global_share", p.search.global_share, "a share in (0, 1)");
    if (!(p.search.global_share > 0.0 && p.search.global_share < 1.0)) {
      throw InputError(where("search.global_share"), format_number(p.search.global_share),
                       "a share between 0 and 1");
    }
    const int seed = s->integer_or("seed", 1, "an integer seed >= 0");
    if (seed < 0) throw InputError(where("search.seed"), std::to_string(seed), "0 or more");
    p.search.seed = static_cast<unsigned>(seed);
    p.search.xtol = s->positive_or("xtol", p.search.xtol, "a relative tolerance (> 0)");
    s->finish();
  }
  if (auto v = o->optional_child("verify")) {
    v->expect_keys({"wind_speeds_mps", "wind_speeds_mph", "revs", "steps_per_rev"});
    if (auto w = v->optional_child("wind_speeds_mps")) {
      for (const auto& e : w->elements())
        p.verify.wind_speeds_mps.push_back(e.as_number("m/s"));
    }
    if (auto w = v->optional_child("wind_speeds_mph")) {
      for (const auto& e : w->elements()) {
        p.verify.wind_speeds_mps.push_back(core::mph_to_mps(e.as_number("mph")));
      }
    }
    for (double u : p.verify.wind_speeds_mps) {
      if (!(u > 0.0))
        throw InputError(where("verify.wind_speeds"), format_number(u), "positive speeds");
    }
    p.verify.revs = v->integer_or("revs", p.verify.revs, "revolutions >= 1");
    p.verify.steps_per_rev = v->integer_or("steps_per_rev", p.verify.steps_per_rev, "steps >= 1");
    if (p.verify.revs < 1 || p.verify.steps_per_rev < 1) {
      throw InputError(where("verify"), "", "revs and steps_per_rev of at least 1");
    }
    v->finish();
  }
  o->finish();
  pc.design = design_of(base);
  return pc;
}

std::string design_yaml(const ProblemConfig& pc, const std::vector<double>& x,
                        const std::vector<std::string>& choice_values, double rpm_lo,
                        double rpm_top, double rpm_step, int modes) {
  const auto& p = pc.settings;
  YAML::Node root = YAML::Load(pc.yaml_text);
  for (std::size_t i = 0; i < p.variables.size(); ++i)
    set(root, p.variables[i].key, exact(x[i]));
  for (std::size_t i = 0; i < p.choices.size(); ++i)
    set(root, p.choices[i].key, choice_values[i]);
  root.remove("optimize");
  YAML::Node name = root["name"];
  root["name"] =
      (name ? name.as<std::string>() : fs::path(pc.config_path).stem().string()) + "-best";
  YAML::Node modal = root["modal"];
  modal["rpm_min"] = exact(rpm_lo);
  modal["rpm_max"] = exact(rpm_top);
  modal["rpm_step"] = exact(rpm_step);
  modal["modes"] = std::to_string(modes);
  if (root["aero"] && root["aero"]["airfoil"] && pc.base.aero.present) {
    // the table where the config's reader finds it, so that best.yaml runs from anywhere
    try {
      // resolved where the reader found it, links followed: a config reached through a link
      // (configs/ -> elsewhere) has its "../" taken physically, as the reader did
      root["aero"]["airfoil"] =
          fs::weakly_canonical(fs::absolute(resolve_airfoil(pc.base))).string();
    } catch (const InputError&) {
      // not found: left as written (the aerodynamic run that needs it says so)
    }
  }
  std::ostringstream os;
  os << "# Best design of vawt-optimize on " << pc.config_path << "\n"
     << "#   vawt-modal best.yaml --out DIR --plot; vawt-transient best.yaml --out DIR\n"
     << YAML::Dump(root) << "\n";
  return os.str();
}

}  // namespace vawt::io
