#include "io/config.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/fatigue_config.hpp"
#include "io/yaml_reader.hpp"
#include "section/spec.hpp"
#include "section/thin_walled.hpp"

namespace vawt::io {

using core::format_number;
using core::InputError;

nlohmann::json to_json(const section::SectionProperties& p) {
  return {{"EA_n", p.EA},
          {"EI_flatwise_nm2", p.EI_flat},
          // about the shear centre, as a config gives it by default; and the centroidal value
          {"EI_edgewise_nm2", p.EI_edge + p.EA * std::pow(p.semichord() * p.x_n, 2)},
          {"EI_edgewise_neutral_centre_nm2", p.EI_edge},
          {"GJ_nm2", p.GJ},
          {"GA_flatwise_n", p.GA_flat},
          {"GA_edgewise_n", p.GA_edge},
          {"mass_per_length_kg_m", p.mass},
          {"mass_offset_xalpha", p.x_alpha},
          {"neutral_offset_xn", p.x_n},
          {"radius_of_gyration_m", p.r_alpha * p.semichord()},
          {"lambda", p.lambda},
          {"ea_ac_distance_m", p.d0},
          {"chord_m", p.chord},
          {"youngs_modulus_pa", p.youngs_modulus},
          {"trailing_edge_offset_m", p.x_te}};
}

namespace {

/// aero.dynamic_stall when the config says nothing: Boeing-Vertol, on the evidence in README
/// ("Dynamic stall", "Validation against measured power": closest to the 34-m's measured curve at
/// TSR 3-6; the static table is low wherever the blades pass their stall angle). The configs that
/// reproduce the thesis and VDART3 (models without dynamic stall) say `none`.
constexpr const char* kDefaultDynamicStall = "boeing-vertol";
/// aero.flow_curvature when the config says nothing (README, "Flow curvature, mount point and
/// pitch along the span": off so that the shipped cases and the VDART3 comparisons keep their
/// numbers; VDART3 and the thesis have no flow curvature).
constexpr const char* kDefaultFlowCurvature = "none";

/// The model named by a checked choice.
aero::DynamicStall dynamic_stall_model(const std::string& name) {
  if (name == "boeing-vertol") return aero::DynamicStall::kBoeingVertol;
  if (name == "leishman-beddoes") return aero::DynamicStall::kLeishmanBeddoes;
  return aero::DynamicStall::kNone;
}

/// Runs f, giving module errors (which name keys but not the file) the file name.
template <class F>
auto with_file(const std::string& file, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (msg.rfind(file, 0) == 0) throw;
    throw InputError(file + ": " + msg);
  }
}

// ---------------------------------------------------------------------------------------------
// geometry

geometry::PathSpec read_geometry(const Node& g) {
  const std::string type = g.choice_or("type", "", {"sandia", "troposkien", "straight", "points"});
  geometry::PathSpec path;
  const std::vector<std::string> keys_by_type[] = {
      {"type", "equator_radius_m", "arc_radius_m", "straight_length_m"},
      {"type", "half_height_m", "equator_radius_m", "length_over_height"},
      {"type", "height_m", "radius_m", "radius_top_m", "radius_bottom_m"},
      {"type", "points_m"}};
  g.expect_keys(type == "sandia"       ? keys_by_type[0]
                : type == "troposkien" ? keys_by_type[1]
                : type == "straight"   ? keys_by_type[2]
                                       : keys_by_type[3]);
  if (type == "sandia") {
    geometry::SandiaSpec s;
    s.equator_radius = g.positive("equator_radius_m", "the equator radius in metres (> 0)");
    s.arc_radius = g.positive("arc_radius_m", "the radius of the middle arc in metres (> 0)");
    s.straight_length =
        g.positive("straight_length_m", "the length of each straight segment in metres (> 0)");
    path = s;
  } else if (type == "troposkien") {
    const double h = g.positive("half_height_m", "half the hub-to-hub height in metres (> 0)");
    if (g.has("length_over_height")) {
      geometry::TroposkienLengthSpec s;
      s.half_height = h;
      s.length_over_height =
          g.number("length_over_height", "the blade length over the height l/(2h), > 1");
      path = s;
    } else {
      geometry::TroposkienSpec s;
      s.half_height = h;
      s.equator_radius = g.positive("equator_radius_m",
                                    "the equator radius in metres (or give length_over_height)");
      path = s;
    }
  } else if (type == "straight") {
    geometry::StraightSpec s;
    s.height = g.positive("height_m", "the hub-to-hub height in metres (> 0)");
    s.radius_top = g.non_negative_or("radius_top_m", 0.0, "a radius in metres (>= 0)");
    s.radius_bottom = g.non_negative_or("radius_bottom_m", 0.0, "a radius in metres (>= 0)");
    if (g.has("radius_m")) {
      s.radius_top = s.radius_bottom = g.positive("radius_m", "a radius in metres (> 0)");
    }
    path = s;
  } else if (type == "points") {
    geometry::PointsSpec s;
    for (const Node& pt : g.child("points_m").elements()) {
      const std::vector<Node> rz = pt.elements();
      if (rz.size() != 2) {
        throw InputError(pt.path(), std::to_string(rz.size()) + " values",
                         "a pair [r, z] in metres");
      }
      s.r.push_back(rz[0].as_number("a radius r in metres"));
      s.z.push_back(rz[1].as_number("a height z in metres"));
    }
    path = s;
  } else {
    g.text("type", "one of sandia, troposkien, straight, points");
  }
  g.finish();
  return path;
}

// ---------------------------------------------------------------------------------------------
// sections

section::Material read_material(const Node& s) {
  if (s.child_is_scalar("material")) {
    const std::string name = s.text("material", "a material name");
    try {
      return section::material_by_name(name);
    } catch (const InputError&) {
      std::string list;
      for (const auto& k : section::material_names())
        list += (list.empty() ? "" : ", ") + k;
      throw InputError(s.path() + ".material", name, "one of " + list + " or a map of properties");
    }
  }
  const Node m = s.child("material");
  m.expect_keys(
      {"name", "youngs_modulus_pa", "shear_modulus_pa", "density_kg_m3", "yield_stress_pa"});
  section::Material mat;
  mat.name = m.text_or("name", "user material", "a name");
  mat.E = m.positive("youngs_modulus_pa", "Young's modulus in Pa (> 0)");
  mat.G = m.positive("shear_modulus_pa", "the shear modulus in Pa (> 0)");
  mat.density = m.positive("density_kg_m3", "the density in kg/m^3 (> 0)");
  mat.yield_stress = m.non_negative_or("yield_stress_pa", 0.0, "a stress in Pa (>= 0)");
  m.finish();
  return mat;
}

/// Applies `overrides:` (any SectionProperties field by its config key).
const std::vector<std::string> kPropertyKeys = {"EA_n",
                                                "EI_flatwise_nm2",
                                                "EI_edgewise_nm2",
                                                "GJ_nm2",
                                                "GA_n",
                                                "GA_flatwise_n",
                                                "GA_edgewise_n",
                                                "mass_per_length_kg_m",
                                                "mass_offset_xalpha",
                                                "neutral_offset_xn",
                                                "radius_of_gyration_m",
                                                "lambda",
                                                "ea_ac_distance_m",
                                                "trailing_edge_offset_m",
                                                "youngs_modulus_pa",
                                                "chord_m"};

section::PropertyOverrides read_overrides(const Node& o) {
  o.expect_keys(kPropertyKeys);
  section::PropertyOverrides r;
  const std::string num = "a number";
  auto opt = [&](const char* key, std::optional<double>& field) {
    if (o.has(key)) field = o.number(key, num);
  };
  opt("EA_n", r.EA);
  opt("EI_flatwise_nm2", r.EI_flat);
  opt("EI_edgewise_nm2", r.EI_edge);
  opt("GJ_nm2", r.GJ);
  opt("GA_n", r.GA);
  opt("GA_flatwise_n", r.GA_flat);
  opt("GA_edgewise_n", r.GA_edge);
  opt("mass_per_length_kg_m", r.mass);
  opt("mass_offset_xalpha", r.x_alpha);
  opt("neutral_offset_xn", r.x_n);
  opt("radius_of_gyration_m", r.radius_of_gyration);
  opt("lambda", r.lambda);
  opt("ea_ac_distance_m", r.d0);
  opt("trailing_edge_offset_m", r.x_te);
  opt("youngs_modulus_pa", r.youngs_modulus);
  opt("chord_m", r.chord);
  o.finish();
  return r;
}

section::DirectSpec read_direct(const Node& s) {
  section::DirectSpec d;
  section::SectionProperties& p = d.props;
  p.chord = s.positive("chord_m", "the chord in metres (> 0)");
  p.EA = s.number("EA_n", "the axial stiffness EA in N (> 0)");
  p.EI_flat = s.number("EI_flatwise_nm2", "the flatwise bending stiffness in N m^2 (> 0)");
  p.EI_edge = s.number("EI_edgewise_nm2", "the edgewise bending stiffness in N m^2 (> 0)");
  p.GJ = s.number("GJ_nm2", "the torsional stiffness in N m^2 (> 0)");
  if (s.has("GA_n")) {
    p.GA_flat = p.GA_edge = s.number("GA_n", "the shear stiffness in N (> 0)");
  } else {
    p.GA_flat = s.number("GA_flatwise_n", "the flatwise shear stiffness in N (or give GA_n)");
    p.GA_edge = s.number("GA_edgewise_n", "the edgewise shear stiffness in N (or give GA_n)");
  }
  p.mass = s.number("mass_per_length_kg_m", "the mass per length in kg/m (> 0)");
  p.x_alpha = s.number_or("mass_offset_xalpha", 0.0, "an offset in semichords");
  p.x_n = s.number_or("neutral_offset_xn", 0.0, "an offset in semichords");
  d.radius_of_gyration = s.number(
      "radius_of_gyration_m", "the polar mass radius of gyration about the mass centre in metres");
  p.lambda = s.number("lambda", "the inertia ratio I_yy/I_alpha in [0, 1)");
  p.d0 = s.number_or("ea_ac_distance_m", 0.0, "a distance in metres");
  p.youngs_modulus =
      s.non_negative_or("youngs_modulus_pa", 0.0, "Young's modulus for stresses in Pa");
  if (s.has("trailing_edge_offset_m")) {
    d.x_te = s.number("trailing_edge_offset_m",
                      "the trailing-edge position along e2 from the elastic axis in metres");
  }
  return d;
}

section::SectionSpec read_section_spec(const Node& s) {
  const std::string type = s.choice_or("type", "", {"naca_shell", "direct"});
  std::vector<std::string> keys{"type", "overrides", "s_over_length", "z_m", "stiffness_axis"};
  if (type == "naca_shell") {
    keys.insert(keys.end(),
                {"chord_m", "thickness_ratio", "wall_thickness_m", "spar", "webs", "material",
                 "nonstructural_mass_kg_m", "nonstructural_x_over_c", "edgewise_stiffness_factor",
                 "flatwise_stiffness_factor", "panels_per_surface"});
  } else {
    keys.insert(keys.end(), kPropertyKeys.begin(), kPropertyKeys.end());
  }
  s.expect_keys(keys);
  section::SectionSpec out;
  out.where = s.path();
  out.edgewise_axis = s.choice_or("stiffness_axis", "shear_centre",
                                  {"shear_centre", "neutral_centre"}) == "neutral_centre"
                          ? section::StiffnessAxis::kNeutralCentre
                          : section::StiffnessAxis::kShearCentre;
  if (type == "naca_shell") {
    out.kind = section::SectionSpec::Kind::kNacaShell;
    section::NacaShellSpec& spec = out.shell;
    spec.chord = s.positive("chord_m", "the chord in metres (> 0)");
    spec.thickness_ratio =
        s.positive("thickness_ratio", "the thickness over chord, e.g. 0.15 for NACA 0015");
    spec.wall_thickness = s.positive("wall_thickness_m", "the skin thickness in metres (> 0)");
    if (auto spar = s.optional_child("spar")) {
      spar->expect_keys({"end_x_over_c", "wall_thickness_m"});
      spec.spar_end_x_over_c =
          spar->positive("end_x_over_c", "the chord fraction where the thick skin ends");
      spec.spar_wall_thickness =
          spar->positive("wall_thickness_m", "the spar skin thickness in metres (> 0)");
      spar->finish();
    }
    if (auto webs = s.optional_child("webs")) {
      for (const Node& w : webs->elements()) {
        w.expect_keys({"x_over_c", "thickness_m"});
        section::NacaShellSpec::Web web;
        web.x_over_c = w.positive("x_over_c", "the web's chord fraction");
        web.thickness = w.positive("thickness_m", "the web thickness in metres (> 0)");
        w.finish();
        spec.webs.push_back(web);
      }
    }
    spec.material = read_material(s);
    spec.nonstructural_mass =
        s.non_negative_or("nonstructural_mass_kg_m", 0.0, "a mass per length in kg/m (>= 0)");
    spec.nonstructural_x_over_c =
        s.number_or("nonstructural_x_over_c", -1.0, "a chord fraction (< 0: wall centroid)");
    spec.edgewise_stiffness_factor =
        s.positive_or("edgewise_stiffness_factor", 1.0, "a positive factor on EI_edgewise");
    spec.flatwise_stiffness_factor =
        s.positive_or("flatwise_stiffness_factor", 1.0, "a positive factor on EI_flatwise");
    spec.panels_per_surface = s.integer_or("panels_per_surface", spec.panels_per_surface,
                                           "an integer number of panels (>= 16)");
  } else if (type == "direct") {
    out.kind = section::SectionSpec::Kind::kDirect;
    out.direct = read_direct(s);
  } else {
    s.text("type", "naca_shell or direct");
  }
  if (auto o = s.optional_child("overrides")) {
    out.overrides = read_overrides(*o);
  }
  s.finish();
  return out;
}

std::vector<section::SectionSpec> read_sections(const Node& s) {
  if (!s.has("stations")) return {read_section_spec(s)};
  s.expect_keys({"stations"});
  std::vector<section::SectionSpec> st;
  for (const Node& n : s.child("stations").elements()) {
    // the position: s/l along the blade from the top hub, or the height above the bottom hub
    if (n.has("s_over_length") == n.has("z_m")) {
      throw InputError(n.path(), n.has("z_m") ? "both s_over_length and z_m" : "no position",
                       "one of s_over_length (s/l in [0, 1]) and z_m (height in m)");
    }
    double s_over_l = 0.0;
    std::optional<double> z;
    if (n.has("z_m")) {
      z = n.number("z_m", "the station height above the bottom hub in m");
    } else {
      s_over_l = n.number("s_over_length", "the station position s/l in [0, 1]");
    }
    auto place = [&](section::SectionSpec spec) {
      spec.s_over_l = s_over_l;
      spec.z = z;
      st.push_back(std::move(spec));
    };
    if (n.has("above") || n.has("below")) {
      // a step change: the section above (toward the top hub, smaller s) first
      n.expect_keys({"s_over_length", "z_m", "above", "below"});
      place(read_section_spec(n.child("above")));
      place(read_section_spec(n.child("below")));
      n.finish();
    } else {
      place(read_section_spec(n));
    }
  }
  s.finish();
  return st;
}

/// What a station's input was and what it gave (for summaries).
nlohmann::json section_summary(const section::SectionSpec& spec, const section::BuiltSection& b) {
  nlohmann::json info;
  if (spec.kind == section::SectionSpec::Kind::kNacaShell) {
    info["type"] = "naca_shell";
    info["material"] = spec.shell.material.name;
    info["yield_stress_pa"] = spec.shell.material.yield_stress;
    info["wall_area_m2"] = b.walls->area;
    info["shear_centre_x_over_c"] = b.walls->xi_shear_centre / spec.shell.chord;
    info["centroid_x_over_c"] = b.walls->xi_centroid / spec.shell.chord;
    info["computed"] = to_json(b.computed);
  } else {
    info["type"] = "direct";
  }
  if (spec.overrides.any()) info["overrides_applied"] = true;
  info["used"] = to_json(b.props);
  return info;
}

beam::RotorOptions read_rotor_model(const Node& rotor, int blades) {
  beam::RotorOptions r;
  r.blades = blades;
  if (!rotor.has("tower")) {
    for (const char* k : {"guys", "drive_train", "struts"}) {
      if (rotor.has(k)) {
        throw InputError(rotor.path() + "." + k, "without rotor.tower",
                         "rotor.tower too (guys, drive train and struts belong to the whole-rotor "
                         "model)");
      }
    }
    return r;
  }
  r.enabled = true;
  const Node t = rotor.child("tower");
  t.expect_keys({"rigid", "bottom_m", "top_m", "elements", "bottom_bearing", "EA_n", "EI_nm2",
                 "GJ_nm2", "GA_n", "mass_kg_per_m", "polar_inertia_kg_m", "tube"});
  beam::TowerOptions& o = r.tower;
  o.rigid = t.boolean_or("rigid", false);
  o.z_bottom = t.number_or("bottom_m", 0.0,
                           "the bearing height in m (<= 0: at or below the "
                           "blades' bottom attachment)");
  o.z_top = t.number_or("top_m", -1.0, "the column top in m (>= the blades' top attachment)");
  o.elements = t.integer_or("elements", o.elements, "an integer number of column elements (>= 2)");
  o.bottom_clamped = t.choice_or("bottom_bearing", "clamped", {"clamped", "pinned"}) == "clamped";
  if (t.has("tube")) {
    const Node tb = t.child("tube");
    tb.expect_keys({"outer_diameter_m", "wall_thickness_m", "youngs_modulus_pa", "shear_modulus_pa",
                    "density_kg_m3"});
    const double D = tb.positive("outer_diameter_m", "the tube's outer diameter in m");
    const double w = tb.positive("wall_thickness_m", "the tube's wall thickness in m");
    if (!(2.0 * w <= D)) {
      throw InputError(tb.path() + ".wall_thickness_m", format_number(w),
                       "at most half the outer diameter, " + format_number(0.5 * D) + " m");
    }
    const double E = tb.positive("youngs_modulus_pa", "Young's modulus in Pa");
    const double G = tb.positive("shear_modulus_pa", "the shear modulus in Pa");
    const double rho = tb.positive("density_kg_m3", "the density in kg/m^3");
    tb.finish();
    const double ro = 0.5 * D, ri = ro - w;
    const double A = core::pi * (ro * ro - ri * ri);
    const double I = 0.25 * core::pi * (std::pow(ro, 4) - std::pow(ri, 4));
    o.EA = E * A;
    o.EI = E * I;
    o.GJ = G * 2.0 * I;
    o.GA = 0.5 * G * A;  // shear coefficient of a thin round tube (Cowper 1966: ~0.5)
    o.mass = rho * A;
    o.polar_inertia = rho * 2.0 * I;
  }
  o.EA = t.positive_or("EA_n", o.EA, "a positive axial stiffness in N");
  o.EI = t.positive_or("EI_nm2", o.EI, "a positive bending stiffness in N m^2");
  o.GJ = t.positive_or("GJ_nm2", o.GJ, "a positive torsional stiffness in N m^2");
  o.GA = t.positive_or("GA_n", o.GA, "a positive shear stiffness in N");
  o.mass = t.positive_or("mass_kg_per_m", o.mass, "a positive mass per length in kg/m");
  o.polar_inertia = t.positive_or("polar_inertia_kg_m", o.polar_inertia,
                                  "a positive polar mass moment of inertia per length in kg m");
  if (!o.rigid) {
    for (const auto& [key, v] : {std::pair<const char*, double>{"EA_n", o.EA},
                                 {"EI_nm2", o.EI},
                                 {"GJ_nm2", o.GJ},
                                 {"GA_n", o.GA},
                                 {"mass_kg_per_m", o.mass},
                                 {"polar_inertia_kg_m", o.polar_inertia}}) {
      if (!(v > 0.0)) {
        throw InputError(t.path() + "." + key, "missing",
                         "the column's section: tube {outer_diameter_m, wall_thickness_m, "
                         "youngs_modulus_pa, shear_modulus_pa, density_kg_m3} or EA_n, EI_nm2, "
                         "GJ_nm2, GA_n, mass_kg_per_m, polar_inertia_kg_m");
      }
    }
  }
  if (o.elements < 2) {
    throw InputError(t.path() + ".elements", std::to_string(o.elements), "at least 2 elements");
  }
  t.finish();
  if (rotor.has("guys")) {
    const Node g = rotor.child("guys");
    g.expect_keys({"cables", "EA_n", "length_m", "angle_deg", "pretension_n"});
    r.guys.cables = g.integer("cables", "the number of guy cables (>= 3, evenly spaced)");
    if (r.guys.cables < 3) {
      throw InputError(g.path() + ".cables", std::to_string(r.guys.cables),
                       "at least 3 cables evenly spaced (fewer are anisotropic: Floquet, out of "
                       "scope)");
    }
    r.guys.EA = g.positive("EA_n", "the cable axial stiffness in N");
    r.guys.length = g.positive("length_m", "the cable length in m");
    const double a = g.positive("angle_deg", "the cable angle below the horizontal in deg");
    if (!(a < 90.0)) {
      throw InputError(g.path() + ".angle_deg", format_number(a), "an angle in (0, 90) deg");
    }
    r.guys.angle = core::deg_to_rad(a);
    r.guys.pretension = g.non_negative_or("pretension_n", 0.0, "the cable tension in N (>= 0)");
    g.finish();
  }
  if (rotor.has("drive_train")) {
    const Node d = rotor.child("drive_train");
    d.expect_keys({"mode", "shaft_stiffness_nm_per_rad", "generator_inertia_kg_m2"});
    const std::string m =
        d.choice_or("mode", "constant_speed", {"constant_speed", "braked", "free"});
    r.drive_train.mode = m == "free"     ? beam::DriveTrainMode::kFree
                         : m == "braked" ? beam::DriveTrainMode::kBraked
                                         : beam::DriveTrainMode::kConstantSpeed;
    r.drive_train.shaft_stiffness = d.non_negative_or(
        "shaft_stiffness_nm_per_rad", 0.0, "the shaft's torsional stiffness in N m/rad (0: rigid)");
    r.drive_train.generator_inertia = d.non_negative_or(
        "generator_inertia_kg_m2", 0.0, "the generator inertia on the rotor shaft in kg m^2");
    d.finish();
  }
  if (rotor.has("joints")) {
    const Node j = rotor.child("joints");
    j.expect_keys({"type", "translational_stiffness_n_per_m", "rotational_stiffness_nm_per_rad"});
    r.joints.flexible = j.choice_or("type", "rigid", {"rigid", "flexible"}) == "flexible";
    if (r.joints.flexible) {
      r.joints.translational = j.positive("translational_stiffness_n_per_m",
                                          "the joint's spring on each translation in N/m (> 0)");
      r.joints.rotational = j.positive("rotational_stiffness_nm_per_rad",
                                       "the joint's spring on each rotation in N m/rad (> 0)");
    } else {
      for (const char* key :
           {"translational_stiffness_n_per_m", "rotational_stiffness_nm_per_rad"}) {
        if (j.has(key)) {
          throw InputError(j.path() + "." + key, "given",
                           "no joint stiffness with type rigid (set type: flexible)");
        }
      }
    }
    j.finish();
  }
  if (rotor.has("struts")) {
    const Node st = rotor.child("struts");
    for (const Node& n : st.elements()) {
      n.expect_keys({"z_m", "s_over_length", "elements", "root_radius_m", "EA_n", "EI_flat_nm2",
                     "EI_edge_nm2", "GJ_nm2", "GA_n", "mass_kg_per_m", "rotary_inertia_flat_kg_m",
                     "rotary_inertia_edge_kg_m"});
      beam::StrutOptions s;
      if (n.has("z_m") == n.has("s_over_length")) {
        throw InputError(n.path(), n.has("z_m") ? "both z_m and s_over_length" : "no height",
                         "one of z_m (height above the blades' bottom attachment in m) or "
                         "s_over_length (blade arc length from its top end / length)");
      }
      if (n.has("z_m")) {
        s.z = n.positive("z_m", "the strut's height above the blades' bottom attachment in m");
      } else {
        s.s_over_length = n.positive("s_over_length", "a fraction of the blade's arc length");
        if (!(s.s_over_length < 1.0)) {
          throw InputError(n.path() + ".s_over_length", format_number(s.s_over_length),
                           "a fraction of the blade's arc length in (0, 1)");
        }
      }
      s.elements = n.integer_or("elements", s.elements, "an integer number of strut elements");
      if (s.elements < 1) {
        throw InputError(n.path() + ".elements", std::to_string(s.elements), "at least 1 element");
      }
      s.root_radius = n.non_negative_or("root_radius_m", 0.0,
                                        "the strut root's distance from the axis in m (>= 0)");
      s.EA = n.positive("EA_n", "the strut's axial stiffness in N");
      s.EI_flat = n.positive("EI_flat_nm2", "the strut's flatwise bending stiffness in N m^2");
      s.EI_edge = n.positive("EI_edge_nm2", "the strut's edgewise bending stiffness in N m^2");
      s.GJ = n.positive("GJ_nm2", "the strut's torsional stiffness in N m^2");
      s.GA = n.positive("GA_n", "the strut's shear stiffness in N");
      s.mass = n.positive("mass_kg_per_m", "the strut's mass per length in kg/m");
      s.inertia_flat = n.positive("rotary_inertia_flat_kg_m",
                                  "the strut's rotary inertia per length about its flatwise "
                                  "bending axis in kg m");
      s.inertia_edge = n.positive("rotary_inertia_edge_kg_m",
                                  "the strut's rotary inertia per length about its edgewise "
                                  "bending axis in kg m");
      n.finish();
      r.struts.push_back(s);
    }
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// structure and modal settings

beam::BeamOptions read_structure(const std::optional<Node>& s) {
  beam::BeamOptions b;
  if (!s) return b;
  s->expect_keys(
      {"mesh_elements", "tension", "mass_offset", "inertia44", "gauss_points", "gravity_mps2"});
  b.elements = s->integer_or("mesh_elements", b.elements, "an integer number of elements (>= 2)");
  if (b.elements < 2) {
    throw InputError(s->path() + ".mesh_elements", std::to_string(b.elements),
                     "at least 2 elements");
  }
  const std::string t = s->choice_or("tension", "auto", {"auto", "closed_form", "static"});
  b.tension = t == "closed_form" ? beam::TensionModel::kClosedForm
              : t == "static"    ? beam::TensionModel::kStatic
                                 : beam::TensionModel::kAuto;
  b.mass_offset = s->boolean_or("mass_offset", true);
  b.thesis_inertia44 = s->choice_or("inertia44", "default", {"default", "thesis"}) == "thesis";
  b.gauss_points = s->integer_or("gauss_points", b.gauss_points, "2 to 8 points per element");
  b.gravity = s->non_negative_or("gravity_mps2", 0.0,
                                 "an acceleration in m/s^2 (>= 0; 9.80665 standard, 0 none)");
  if (b.gauss_points < 2 || b.gauss_points > 8) {
    throw InputError(s->path() + ".gauss_points", std::to_string(b.gauss_points),
                     "2 to 8 Gauss points per element");
  }
  s->finish();
  return b;
}

ModalConfig read_modal(const std::optional<Node>& m) {
  ModalConfig c;
  if (!m) return c;
  m->expect_keys({"modes", "rpm_min", "rpm_max", "rpm_step", "coriolis", "stiffening", "softening",
                  "extra_modes", "resonance_margin_percent", "harmonics", "refine",
                  "refine_tol_rpm", "continuation"});
  c.modal.modes = m->integer_or("modes", 10, "an integer number of modes (>= 1)");
  c.rpm_min = m->number_or("rpm_min", c.rpm_min, "a rotor speed in rpm (>= 0)");
  c.rpm_max = m->number_or("rpm_max", c.rpm_max, "a rotor speed in rpm");
  c.rpm_step = m->number_or("rpm_step", c.rpm_step, "a speed step in rpm (> 0)");
  c.modal.coriolis = m->boolean_or("coriolis", true);
  c.modal.terms.stiffening = m->boolean_or("stiffening", true);
  c.modal.terms.softening = m->boolean_or("softening", true);
  c.extra_modes = m->integer_or("extra_modes", c.extra_modes, "an integer (>= 0)");
  c.resonance_margin_percent =
      m->non_negative_or("resonance_margin_percent", 10.0, "a margin in percent (>= 0)");
  c.harmonics = m->integer_or("harmonics", 6, "the highest nP harmonic to check (>= 1)");
  c.refine = m->boolean_or("refine", false);
  c.continuation = m->boolean_or("continuation", c.continuation);
  c.refine_tol_rpm =
      m->number_or("refine_tol_rpm", c.refine_tol_rpm, "a bracket width in rpm (> 0)");
  m->finish();
  const std::string prefix = m->path();
  validate_modal(c, [&](const std::string& key) { return prefix + "." + key; });
  return c;
}

/// An airfoil file: absolute, relative to the config's folder, or relative to the data directory.
std::string resolve_data_file(const std::string& key, const std::string& name,
                              const std::string& config_file, const LoadOptions& opt) {
  namespace fs = std::filesystem;
  const fs::path p(name);
  std::vector<fs::path> tried;
  if (p.is_absolute()) {
    tried.push_back(p);
  } else {
    tried.push_back(fs::path(config_file).parent_path() / p);
    std::string dir = opt.data_dir;
    if (dir.empty()) {
      if (const char* env = std::getenv("VAWT_DATA_DIR")) dir = env;
    }
    if (!dir.empty()) tried.push_back(fs::path(dir) / p);
  }
  for (const auto& t : tried) {
    std::error_code ec;
    if (fs::is_regular_file(t, ec)) return t.string();
  }
  std::string where;
  for (const auto& t : tried)
    where += (where.empty() ? "" : " or ") + t.string();
  throw InputError(config_file + ": " + key, name,
                   "an existing airfoil table file (looked for " + where +
                       "; set --data-dir or VAWT_DATA_DIR for a data folder)");
}

/// t/c of a NACA 4-digit symmetric section named in a file name ("NACA_0015.dat": 0.15);
/// 0.12 when the name says nothing (only the Boeing-Vertol model reads it, and a config for
/// another section sets aero.thickness_over_chord).
double naca_thickness(const std::string& file) {
  const std::string name = std::filesystem::path(file).filename().string();
  for (std::size_t i = 0; i + 4 <= name.size(); ++i) {
    if (name[i] == '0' && name[i + 1] == '0' &&
        std::isdigit(static_cast<unsigned char>(name[i + 2])) &&
        std::isdigit(static_cast<unsigned char>(name[i + 3])) &&
        (i + 4 == name.size() || !std::isdigit(static_cast<unsigned char>(name[i + 4])))) {
      return (10 * (name[i + 2] - '0') + (name[i + 3] - '0')) / 100.0;
    }
  }
  return 0.12;
}

/// aero.pitch_along_span: {s_over_length: [...], pitch_deg: [...]}, ascending stations in [0, 1].
void read_pitch_along_span(const Node& ps, aero::AeroParams& p) {
  ps.expect_keys({"s_over_length", "pitch_deg"});
  std::vector<double> s, v;
  for (const Node& n : ps.child("s_over_length").elements())
    s.push_back(n.as_number("a station s/l in [0, 1] (from the top hub)"));
  for (const Node& n : ps.child("pitch_deg").elements())
    v.push_back(core::deg_to_rad(n.as_number("a pitch angle in degrees")));
  if (s.empty() || s.size() != v.size()) {
    throw InputError(
        ps.path() + ".pitch_deg", std::to_string(v.size()) + " values",
        "one pitch per station of s_over_length (" + std::to_string(s.size()) + "), at least one");
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!(s[i] >= 0.0 && s[i] <= 1.0) || (i > 0 && !(s[i] > s[i - 1]))) {
      throw InputError(ps.path() + ".s_over_length[" + std::to_string(i) + "]", format_number(s[i]),
                       "ascending stations s/l in [0, 1]");
    }
  }
  ps.finish();
  p.pitch_s_over_length = std::move(s);
  p.pitch_along_span = std::move(v);
}

/// aero.losses: struts and joints (one per blade each), the column.
aero::ParasiticParams read_losses(const Node& l, const Case& c) {
  l.expect_keys({"struts", "joints", "column"});
  aero::ParasiticParams pp;
  const double r_max = c.path->max_radius();
  const double height = c.path->height();
  auto in_height = [&](const Node& n, double z) {
    if (z < 0.0 || z > height) {
      throw InputError(
          n.path() + ".z_m", format_number(z),
          "a height from 0 to the rotor's " + format_number(height) + " m above the bottom hub");
    }
  };
  if (auto st = l.optional_child("struts")) {
    for (const Node& n : st->elements()) {
      n.expect_keys({"z_m", "r_inner_m", "r_outer_m", "chord_m", "cd"});
      aero::Strut s;
      s.z = n.number("z_m", "the strut's height above the bottom hub in m");
      in_height(n, s.z);
      s.r_inner = n.non_negative_or("r_inner_m", 0.0, "the radius where the strut starts, >= 0 m");
      s.r_outer = n.positive("r_outer_m", "the radius where the strut ends in m (> r_inner_m)");
      if (!(s.r_outer > s.r_inner) || s.r_outer > 1.5 * r_max) {
        throw InputError(n.path() + ".r_outer_m", format_number(s.r_outer),
                         "more than r_inner_m (" + format_number(s.r_inner) +
                             " m) and at most 1.5 times the rotor radius (" + format_number(r_max) +
                             " m)");
      }
      s.chord = n.positive("chord_m", "the strut's chord in m (> 0)");
      s.cd = n.positive("cd", "the strut section's drag coefficient on its chord (> 0)");
      n.finish();
      pp.struts.push_back(s);
    }
  }
  if (auto jt = l.optional_child("joints")) {
    for (const Node& n : jt->elements()) {
      n.expect_keys({"z_m", "r_m", "drag_area_m2"});
      aero::Joint j;
      j.z = n.number("z_m", "the joint's height above the bottom hub in m");
      in_height(n, j.z);
      j.r = n.non_negative_or("r_m", 0.0, "the joint's radius in m (>= 0)");
      j.drag_area = n.positive("drag_area_m2", "the joint's drag area CD A in m^2 (> 0)");
      n.finish();
      pp.joints.push_back(j);
    }
  }
  if (auto co = l.optional_child("column")) {
    co->expect_keys({"diameter_m", "z_bottom_m", "z_top_m", "cd", "shadow"});
    aero::Column& k = pp.column;
    k.diameter = co->positive("diameter_m", "the column's diameter in m (> 0)");
    k.z_bottom = co->number_or("z_bottom_m", 0.0, "the column's bottom height in m");
    k.z_top = co->number_or("z_top_m", height, "the column's top height in m");
    if (!(k.z_top > k.z_bottom)) {
      throw InputError(co->path() + ".z_top_m", format_number(k.z_top),
                       "above z_bottom_m (" + format_number(k.z_bottom) + " m)");
    }
    if (co->has("cd") && co->child_is_scalar("cd") &&
        co->text_or("cd", "", "a drag coefficient") == "auto") {
      k.cd = 0.0;
    } else {
      k.cd = co->positive_or("cd", 0.0, "the column's drag coefficient (> 0) or auto");
    }
    k.shadow = co->choice_or("shadow", "none", {"none", "powles"}) == "powles";
    co->finish();
  }
  l.finish();
  return pp;
}

AeroConfig read_aero(const std::optional<Node>& a, const Case& c) {
  AeroConfig out;
  if (!a) return out;
  out.present = true;
  a->expect_keys({"airfoil",
                  "airfoil_reynolds",
                  "chord_m",
                  "elements",
                  "element_spacing",
                  "reynolds",
                  "fixed_reynolds",
                  "clamp_reynolds",
                  "pitch_deg",
                  "near_wake",
                  "velocity_point",
                  "wake_origin",
                  "core_radius_over_chord",
                  "core_growth_delta",
                  "air_density_kg_m3",
                  "kinematic_viscosity_m2_s",
                  "iterations",
                  "wake_sum",
                  "wake_theta",
                  "wake_theta_loads",
                  "far_wake_diameters",
                  "far_wake",
                  "dynamic_stall",
                  "thickness_over_chord",
                  "mount_x_over_c",
                  "flow_curvature",
                  "pitch_along_span",
                  "losses"});
  aero::AeroParams& p = out.params;
  p.path = c.path;
  p.blades = c.blades;
  out.airfoil = a->text("airfoil", "an airfoil table file name");
  if (a->has("airfoil_reynolds")) {
    out.airfoil_reynolds =
        a->positive("airfoil_reynolds", "the Reynolds number of a single-table file");
  }
  const double section_chord = c.has_section ? c.sections.at(0.5).chord : 0.0;
  p.chord = section_chord > 0.0
                ? a->positive_or("chord_m", section_chord, "the chord in metres (> 0)")
                : a->positive("chord_m", "the chord in metres (> 0; no section given)");
  p.elements = a->integer_or("elements", 23, "an integer number of elements per blade (>= 1)");
  if (p.elements < 1) {
    throw InputError(a->path() + ".elements", std::to_string(p.elements), "at least 1 element");
  }
  p.element_spacing = a->choice_or("element_spacing", "uniform", {"uniform", "cosine"}) == "cosine"
                          ? aero::ElementSpacing::kCosine
                          : aero::ElementSpacing::kUniform;
  p.fixed_reynolds = a->choice_or("reynolds", "variable", {"variable", "fixed"}) == "fixed";
  if (p.fixed_reynolds) {
    p.reynolds = a->positive("fixed_reynolds", "the Reynolds number of the fixed-Re mode");
  }
  p.clamp_reynolds = a->boolean_or("clamp_reynolds", true);
  p.pitch = core::deg_to_rad(a->number_or("pitch_deg", 0.0, "a pitch angle in degrees"));
  if (auto ps = a->optional_child("pitch_along_span")) read_pitch_along_span(*ps, p);
  p.mount_x_over_c = a->number_or("mount_x_over_c", p.mount_x_over_c,
                                  "the mount's chordwise position over the chord, 0 to 1");
  if (!(p.mount_x_over_c >= 0.0 && p.mount_x_over_c <= 1.0)) {
    throw InputError(a->path() + ".mount_x_over_c", format_number(p.mount_x_over_c),
                     "the mount's chordwise position from the leading edge over the chord, 0 to 1");
  }
  p.flow_curvature =
      a->choice_or("flow_curvature", kDefaultFlowCurvature, {"none", "migliore"}) == "migliore"
          ? aero::FlowCurvature::kMigliore
          : aero::FlowCurvature::kNone;
  if (auto l = a->optional_child("losses")) out.losses = read_losses(*l, c);
  if (out.losses.column.shadow) p.shadow_column = out.losses.column;
  p.near_wake = a->choice_or("near_wake", "iterate", {"iterate", "lagged"}) == "lagged"
                    ? aero::NearWake::kLagged
                    : aero::NearWake::kIterate;
  p.velocity_point = a->choice_or("velocity_point", "midpoint", {"midpoint", "ends"}) == "ends"
                         ? aero::VelocityPoint::kElementEnds
                         : aero::VelocityPoint::kMidpoint;
  const std::string origin = a->choice_or(
      "wake_origin", "trailing_edge", {"trailing_edge", "bound_line", "trailing_edge_unconvected"});
  p.wake_origin = origin == "bound_line" ? aero::WakeOrigin::kBoundLine
                  : origin == "trailing_edge_unconvected"
                      ? aero::WakeOrigin::kTrailingEdgeUnconvected
                      : aero::WakeOrigin::kTrailingEdge;
  p.core_radius =
      a->positive_or("core_radius_over_chord", 0.05, "a core radius over chord (> 0)") * p.chord;
  p.core_growth_delta =
      a->non_negative_or("core_growth_delta", p.core_growth_delta, "an eddy-viscosity factor >= 0");
  p.air_density = a->positive_or("air_density_kg_m3", p.air_density, "a density in kg/m^3 (> 0)");
  p.kinematic_viscosity = a->positive_or("kinematic_viscosity_m2_s", p.kinematic_viscosity,
                                         "a kinematic viscosity in m^2/s (> 0)");
  p.iterations = a->integer_or("iterations", p.iterations, "an integer number of iterations");
  if (p.iterations < 1 || p.iterations > kMaxIterations) {
    throw InputError(a->path() + ".iterations", std::to_string(p.iterations),
                     "1 to " + std::to_string(kMaxIterations) + " Newton iterations per step");
  }
  p.wake_sum = a->choice_or("wake_sum", p.wake_sum == aero::WakeSum::kTree ? "tree" : "direct",
                            {"direct", "tree"}) == "tree"
                   ? aero::WakeSum::kTree
                   : aero::WakeSum::kDirect;
  p.wake_theta = a->non_negative_or("wake_theta", p.wake_theta,
                                    "the tree code's opening parameter theta, 0 to 1");
  if (p.wake_theta > 1.0) {
    throw InputError(a->path() + ".wake_theta", format_number(p.wake_theta),
                     "the tree code's opening parameter theta, 0 to 1");
  }
  p.wake_theta_loads = a->non_negative_or("wake_theta_loads", p.wake_theta_loads,
                                          "the tree code's opening parameter at the blade's load "
                                          "points, 0 (exact) to 1");
  if (p.wake_theta_loads > 1.0) {
    throw InputError(
        a->path() + ".wake_theta_loads", format_number(p.wake_theta_loads),
        "the tree code's opening parameter at the blade's load points, 0 (exact) to 1");
  }
  p.far_wake_diameters =
      a->non_negative_or("far_wake_diameters", p.far_wake_diameters,
                         "rotor diameters downstream beyond which the far wake is managed "
                         "(>= 0; 0: the full wake)");
  p.far_wake = a->choice_or("far_wake", p.far_wake == aero::FarWake::kFreeze ? "freeze" : "drop",
                            {"drop", "freeze"}) == "freeze"
                   ? aero::FarWake::kFreeze
                   : aero::FarWake::kDrop;
  const std::string ds = a->choice_or("dynamic_stall", kDefaultDynamicStall,
                                      {"none", "boeing-vertol", "leishman-beddoes"});
  p.dynamic_stall.model = dynamic_stall_model(ds);
  p.dynamic_stall.thickness =
      a->has("thickness_over_chord")
          ? a->positive("thickness_over_chord", "the section's thickness over chord (0 to 1)")
          : naca_thickness(out.airfoil);
  if (!(p.dynamic_stall.thickness > 0.0 && p.dynamic_stall.thickness < 1.0)) {
    throw InputError(a->path() + ".thickness_over_chord",
                     a->has("thickness_over_chord") ? format_number(p.dynamic_stall.thickness)
                                                    : "(not given; none in the file name)",
                     "the section's thickness over chord, between 0 and 1 (the Boeing-Vertol "
                     "dynamic stall needs it; a NACA 00tt file name gives it)");
  }
  a->finish();
  return out;
}

WindConfig read_wind(const std::optional<Node>& w) {
  WindConfig out;
  if (!w) return out;
  w->expect_keys({"wind_speed_mps", "wind_speed_mph", "tsr", "ground_clearance_m", "shear"});
  const int given = (w->has("wind_speed_mps") ? 1 : 0) + (w->has("wind_speed_mph") ? 1 : 0) +
                    (w->has("tsr") ? 1 : 0);
  if (given != 1) {
    throw InputError(w->path(), std::to_string(given) + " of wind_speed_mps, wind_speed_mph, tsr",
                     "exactly one of them");
  }
  const std::string tsr_range =
      "a tip-speed ratio from " + format_number(kMinTsr) + " to " + format_number(kMaxTsr);
  const std::string mps_range = "a wind speed from " + format_number(kMinWindSpeed) + " to " +
                                format_number(kMaxWindSpeed) + " m/s";
  const double per_mph = core::mph_to_mps(1.0);
  const std::string mph_range = "a wind speed from " + format_number(kMinWindSpeed / per_mph) +
                                " to " + format_number(kMaxWindSpeed / per_mph) + " mph";
  const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
  if (w->has("tsr")) {
    out.tsr = w->positive("tsr", tsr_range);
    if (!in(out.tsr, kMinTsr, kMaxTsr)) {
      throw InputError(w->path() + ".tsr", format_number(out.tsr), tsr_range);
    }
  }
  if (w->has("wind_speed_mps")) {
    out.wind_speed_mps = w->positive("wind_speed_mps", mps_range);
    if (!in(out.wind_speed_mps, kMinWindSpeed, kMaxWindSpeed)) {
      throw InputError(w->path() + ".wind_speed_mps", format_number(out.wind_speed_mps), mps_range);
    }
  }
  if (w->has("wind_speed_mph")) {
    const double mph = w->positive("wind_speed_mph", mph_range);
    out.wind_speed_mps = core::mph_to_mps(mph);
    if (!in(out.wind_speed_mps, kMinWindSpeed, kMaxWindSpeed)) {
      throw InputError(w->path() + ".wind_speed_mph", format_number(mph), mph_range);
    }
  }
  out.ground_clearance_m = w->non_negative_or(
      "ground_clearance_m", 0.0, "the bottom hub's height above the ground in m (>= 0)");
  if (const auto sh = w->optional_child("shear")) {
    using Law = core::WindProfile::Law;
    WindShearConfig& c = out.shear;
    const std::string law = sh->choice_or("law", "uniform", {"uniform", "power", "log"});
    c.law = law == "power" ? Law::kPower : law == "log" ? Law::kLog : Law::kUniform;
    if (c.law == Law::kPower) {
      sh->expect_keys({"law", "exponent", "reference_height_m"});
      c.exponent = sh->number("exponent", "a power-law exponent alpha >= 0 (e.g. 0.14)");
      if (!(c.exponent >= 0.0)) {
        throw InputError(sh->path() + ".exponent", format_number(c.exponent),
                         "a power-law exponent alpha >= 0 (e.g. 0.14)");
      }
    } else if (c.law == Law::kLog) {
      sh->expect_keys({"law", "roughness_length_m", "reference_height_m"});
      c.roughness_length_m =
          sh->positive("roughness_length_m", "a roughness length z0 in m (> 0, e.g. 0.03)");
    } else {
      sh->expect_keys({"law"});
    }
    if (c.law != Law::kUniform) {
      c.reference_height_m = sh->positive_or("reference_height_m", 0.0,
                                             "a reference height above the ground in m (> 0)");
      if (c.law == Law::kLog && sh->has("reference_height_m") &&
          !(c.reference_height_m > c.roughness_length_m)) {
        throw InputError(sh->path() + ".reference_height_m", format_number(c.reference_height_m),
                         "a reference height above the roughness length " +
                             format_number(c.roughness_length_m) + " m");
      }
    }
    sh->finish();
  }
  w->finish();
  return out;
}

TransientConfig read_transient(const std::optional<Node>& t) {
  TransientConfig out;
  if (!t) return out;
  t->expect_keys({"revs", "steps_per_rev", "time_step_s", "duration_s", "stations_s_over_length",
                  "wake_snapshots_deg", "substeps", "damping_ratio", "damping_mode",
                  "stress_azimuths_deg", "transient_revs", "initial_state",
                  "wake_length_diameters"});
  if (t->child_is_scalar("revs") && t->text_or("revs", "", "revolutions") == "auto") {
    out.revs_auto = true;
  } else {
    out.revs = t->integer_or("revs", out.revs, "an integer number of revolutions (>= 1) or auto");
  }
  out.wake_length_diameters =
      t->positive_or("wake_length_diameters", out.wake_length_diameters,
                     "a wake length in rotor diameters (> 0) for revs: auto");
  out.steps_per_rev = t->integer_or("steps_per_rev", out.steps_per_rev,
                                    "an integer number of steps per revolution (>= 1)");
  if (out.revs < 1) {
    throw InputError(t->path() + ".revs", std::to_string(out.revs), "at least 1 revolution");
  }
  if (out.steps_per_rev < 1) {
    throw InputError(t->path() + ".steps_per_rev", std::to_string(out.steps_per_rev),
                     "at least 1 step per revolution (a positive time step)");
  }
  out.time_step_s = t->number_or("time_step_s", 0.0, "a time step in seconds");
  out.duration_s = t->number_or("duration_s", 0.0, "a duration in seconds");
  if (auto st = t->optional_child("stations_s_over_length")) {
    out.stations.clear();
    for (const Node& n : st->elements())
      out.stations.push_back(n.as_number("a station s/l in [0, 1]"));
  }
  if (auto sn = t->optional_child("wake_snapshots_deg")) {
    for (const Node& n : sn->elements())
      out.snapshots_deg.push_back(n.as_number("an azimuth in degrees"));
  }
  auto& cs = out.coupling;
  cs.substeps = t->integer_or("substeps", cs.substeps, "structural steps per aerodynamic step");
  if (cs.substeps < 1 || cs.substeps > kMaxSubsteps) {
    throw InputError(t->path() + ".substeps", std::to_string(cs.substeps),
                     "1 to " + std::to_string(kMaxSubsteps) + " substeps");
  }
  cs.damping_ratio = t->non_negative_or("damping_ratio", cs.damping_ratio, "a ratio >= 0");
  out.damping_mode = t->integer_or("damping_mode", out.damping_mode, "a mode number >= 1");
  if (out.damping_mode < 1) {
    throw InputError(t->path() + ".damping_mode", std::to_string(out.damping_mode), "at least 1");
  }
  if (auto sa = t->optional_child("stress_azimuths_deg")) {
    for (const Node& n : sa->elements()) {
      out.stress_azimuths_deg.push_back(n.as_number("an azimuth in degrees"));
    }
  }
  out.transient_revs = t->integer_or("transient_revs", out.transient_revs, "revolutions >= 0");
  if (out.transient_revs < 0) {
    throw InputError(t->path() + ".transient_revs", std::to_string(out.transient_revs),
                     "0 or more revolutions");
  }
  cs.initial = t->choice_or("initial_state", "static", {"static", "zero"}) == "static"
                   ? coupling::InitialState::kStatic
                   : coupling::InitialState::kZero;
  t->finish();
  return out;
}

/// A TSR needs a rotating rotor: InputError naming `what` (the flag or key that gave the TSR).
void require_rotating(const Case& c, const std::string& what) {
  if (!(rotor_speed(c) > 0.0)) {
    throw InputError(what, "a TSR with the rotor at rest (rotor.rotor_speed_rpm = 0)",
                     "a wind speed for a rotor at rest (wind_speed_mps, --wind-speed), or a "
                     "rotating rotor for a TSR");
  }
}

/// U = R_max Omega / tsr [m/s].
double wind_for_tsr(const Case& c, double tsr) {
  return core::wind_speed_for_tsr(c.path->max_radius(), rotor_speed(c), tsr);
}

/// revs_auto: transient.revs becomes the most revolutions of any operating point (what the size
/// checks and the summary see); each point runs its own (revs_at).
void resolve_auto_revs(Case& c) {
  if (!c.transient.revs_auto || !c.path || !(rotor_speed(c) > 0.0)) return;
  int most = 0;
  for (double u : c.wind_speeds)
    most = std::max(most, revs_at(c, u));
  if (most > 0) c.transient.revs = most;
}

Case read_case(const Node& root, const std::string& file, const LoadOptions& opt) {
  Case c;
  c.config_path = file;
  root.expect_keys({"name", "rotor", "geometry", "section", "structure", "modal", "aero", "wind",
                    "transient", "optimize", "fatigue"});
  root.ignore("optimize");  // vawt-optimize's own section (optimize/problem.hpp)
  c.name = root.text_or("name", std::filesystem::path(file).stem().string(), "a case name");
  const Node rotor = root.child("rotor");
  rotor.expect_keys(
      {"blades", "rotor_speed_rpm", "tower", "guys", "drive_train", "joints", "struts"});
  c.blades = rotor.integer("blades", "the number of blades (>= 1)");
  if (c.blades < 1) {
    throw InputError(file + ": rotor.blades", std::to_string(c.blades), "at least 1 blade");
  }
  c.rotor_speed_rpm = rotor.number("rotor_speed_rpm", "the operating rotor speed in rpm (>= 0)");
  if (!(c.rotor_speed_rpm >= 0.0 && c.rotor_speed_rpm <= kMaxRotorSpeedRpm)) {
    throw InputError(file + ": rotor.rotor_speed_rpm", format_number(c.rotor_speed_rpm),
                     "a rotor speed from 0 to " + format_number(kMaxRotorSpeedRpm) + " rpm");
  }
  c.rotor = with_file(file, [&] { return read_rotor_model(rotor, c.blades); });
  rotor.finish();
  c.path_spec = with_file(file, [&] { return read_geometry(root.child("geometry")); });
  c.path = with_file(file, [&] {
    try {
      return geometry::make_path(c.path_spec);
    } catch (const InputError& e) {
      // geometry names the points "geometry.points[i]"; the config's key is points_m
      std::string msg = e.what();
      const std::string from = "geometry.points", to = "geometry.points_m";
      if (msg.rfind(from, 0) == 0 && msg.rfind(to, 0) != 0) msg.replace(0, from.size(), to);
      throw InputError(msg);
    }
  });
  if (root.has("section")) {
    c.has_section = true;
    c.section_specs = with_file(file, [&] { return read_sections(root.child("section")); });
    c.section_stations = root.child("section").has("stations");
    with_file(file, [&] { build_sections(c); });
  } else {
    root.ignore("section");
  }
  c.beam = with_file(file, [&] { return read_structure(root.optional_child("structure")); });
  // gravity is on by default for a whole rotor (off for the blade-only model)
  if (c.rotor.enabled) {
    const auto st = root.optional_child("structure");
    if (!st || !st->has("gravity_mps2")) c.beam.gravity = core::standard_gravity;
  }
  c.modal = with_file(file, [&] { return read_modal(root.optional_child("modal")); });
  c.aero = with_file(file, [&] { return read_aero(root.optional_child("aero"), c); });
  c.wind = with_file(file, [&] { return read_wind(root.optional_child("wind")); });
  c.transient = with_file(file, [&] { return read_transient(root.optional_child("transient")); });
  c.fatigue = with_file(file, [&] { return read_fatigue(root.optional_child("fatigue")); });
  root.finish();
  c.data_dir = opt.data_dir;
  // the config's own operating point (the command line may replace it: apply_overrides)
  if (c.wind.wind_speed_mps > 0.0) {
    c.wind_speeds = {c.wind.wind_speed_mps};
  } else if (c.wind.tsr > 0.0 && c.rotor_speed_rpm > 0.0) {
    c.wind_speeds = {wind_for_tsr(c, c.wind.tsr)};
  }
  resolve_auto_revs(c);
  return c;
}

}  // namespace

void validate_modal(const ModalConfig& m,
                    const std::function<std::string(const std::string&)>& name_of) {
  if (m.modal.modes < 1) {
    throw InputError(name_of("modes"), std::to_string(m.modal.modes), "at least 1 mode");
  }
  for (const char* k : {"rpm_min", "rpm_max", "rpm_step"}) {
    const double v = std::string(k) == "rpm_min"   ? m.rpm_min
                     : std::string(k) == "rpm_max" ? m.rpm_max
                                                   : m.rpm_step;
    if (!std::isfinite(v)) throw InputError(name_of(k), format_number(v), "a finite speed in rpm");
  }
  if (!(m.rpm_min >= 0.0)) {
    throw InputError(name_of("rpm_min"), format_number(m.rpm_min), "a rotor speed >= 0 rpm");
  }
  if (!(m.rpm_step > 0.0)) {
    throw InputError(name_of("rpm_step"), format_number(m.rpm_step),
                     "a positive speed step in rpm");
  }
  if (!(m.rpm_max >= m.rpm_min)) {
    throw InputError(name_of("rpm_max"), format_number(m.rpm_max),
                     "a speed no lower than " + name_of("rpm_min") + " = " +
                         format_number(m.rpm_min) + " rpm (the range is inverted)");
  }
  if ((m.rpm_max - m.rpm_min) / m.rpm_step > 100000.0) {
    throw InputError(name_of("rpm_step"), format_number(m.rpm_step),
                     "a step giving at most 100000 speeds");
  }
  if (m.extra_modes < 0) {
    throw InputError(name_of("extra_modes"), std::to_string(m.extra_modes), "an integer >= 0");
  }
  if (m.harmonics < 1 || m.harmonics > kMaxHarmonics) {
    throw InputError(name_of("harmonics"), std::to_string(m.harmonics),
                     "1 to " + std::to_string(kMaxHarmonics));
  }
  if (m.extra_modes > 1000) {
    throw InputError(name_of("extra_modes"), std::to_string(m.extra_modes), "0 to 1000");
  }
  // below 1e-12 rpm the bracket is a few doubles wide at rotor speeds (spacing ~1e-14 rpm)
  if (!(m.refine_tol_rpm >= 1e-12) || !std::isfinite(m.refine_tol_rpm)) {
    throw InputError(name_of("refine_tol_rpm"), format_number(m.refine_tol_rpm),
                     "a bracket width of at least 1e-12 rpm");
  }
  if (m.refine && m.refine_tol_rpm > m.rpm_step) {
    throw InputError(name_of("refine_tol_rpm"), format_number(m.refine_tol_rpm),
                     "a bracket width no larger than the sweep's step (" + name_of("rpm_step") +
                         " = " + format_number(m.rpm_step) + " rpm)");
  }
}

std::vector<double> ModalConfig::rpm_speeds() const {
  return modal::sweep_speeds(rpm_min, rpm_max, rpm_step);
}

modal::CampbellSettings ModalConfig::campbell() const {
  modal::CampbellSettings cs;
  for (double rpm : rpm_speeds())
    cs.rotor_speeds.push_back(core::rpm_to_rad_s(rpm));
  cs.modal = modal;
  cs.extra_modes = extra_modes;
  cs.dense = dense;
  cs.continuation = continuation;
  cs.threads = threads;
  return cs;
}

double rotor_speed(const Case& c) {
  return core::rpm_to_rad_s(c.rotor_speed_rpm);
}

core::OperatingPoint operating_point(const Case& c, double wind_speed) {
  const double omega = rotor_speed(c);
  const WindShearConfig& sh = c.wind.shear;
  core::WindProfile wind(wind_speed);
  if (sh.law != core::WindProfile::Law::kUniform) {
    // default reference height: the equator (mid-height of the axis) above the ground
    const double h_ref = sh.reference_height_m > 0.0
                             ? sh.reference_height_m
                             : c.wind.ground_clearance_m + 0.5 * c.path->height();
    if (sh.law == core::WindProfile::Law::kPower) {
      wind =
          core::WindProfile::power_law(wind_speed, h_ref, sh.exponent, c.wind.ground_clearance_m);
    } else {
      if (!(h_ref > sh.roughness_length_m)) {
        throw InputError(c.config_path + ": wind.shear.roughness_length_m",
                         format_number(sh.roughness_length_m),
                         "a roughness length below the reference height " + format_number(h_ref) +
                             " m (the equator's above the ground)");
      }
      wind = core::WindProfile::log_law(wind_speed, h_ref, sh.roughness_length_m,
                                        c.wind.ground_clearance_m);
    }
  }
  return {
      omega, wind,
      omega > 0.0 ? core::time_step(omega, c.transient.steps_per_rev) : c.transient.time_step_s};
}

int auto_revs(double wake_length_diameters, double tsr) {
  return std::max(2, static_cast<int>(std::ceil(wake_length_diameters * tsr / core::pi - 1e-9)));
}

int revs_at(const Case& c, double wind_speed) {
  if (!c.transient.revs_auto) return c.transient.revs;
  const double R = c.path->max_radius();
  return auto_revs(c.transient.wake_length_diameters,
                   R * core::rpm_to_rad_s(c.rotor_speed_rpm) / wind_speed);
}

long step_count(const Case& c) {
  if (rotor_speed(c) > 0.0) return static_cast<long>(c.transient.revs) * c.transient.steps_per_rev;
  return static_cast<long>(std::ceil(c.transient.duration_s / c.transient.time_step_s));
}

std::vector<double> parse_list(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !(v > 0.0) || !std::isfinite(v)) {
      throw InputError(flag, text, "A:B:STEP or a comma-separated list of positive finite values");
    }
    return v;
  };
  constexpr double kMaxValues = 200;
  if (text.find(':') != std::string::npos) {
    std::stringstream ss(text);
    std::string a, b, c;
    std::getline(ss, a, ':');
    std::getline(ss, b, ':');
    std::getline(ss, c, ':');
    const double lo = number(a), hi = number(b), step = number(c);
    if (hi < lo) throw InputError(flag, text, "A <= B in A:B:STEP");
    // counted before anything is made: a tiny STEP must not fill the memory
    if ((hi - lo) / step > kMaxValues) throw InputError(flag, text, "between 1 and 200 values");
    for (int k = 0; lo + k * step <= hi * (1 + 1e-12); ++k)
      out.push_back(lo + k * step);
  } else {
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
      out.push_back(number(item));
      if (static_cast<double>(out.size()) > kMaxValues) {
        throw InputError(flag, text, "between 1 and 200 values");
      }
    }
  }
  if (out.empty() || out.size() > 200) {
    throw InputError(flag, text, "between 1 and 200 values");
  }
  return out;
}

void apply_overrides(Case& c, const Overrides& o) {
  // every numeric flag finite (CLI11 reads "inf" and "nan" as numbers)
  const std::pair<const std::optional<double>*, const char*> reals[] = {
      {&o.rpm_min, "--rpm-min"},           {&o.rpm_max, "--rpm-max"},
      {&o.rpm_step, "--rpm-step"},         {&o.tsr, "--tsr"},
      {&o.wind_speed_mps, "--wind-speed"}, {&o.wind_speed_mph, "--wind-speed-mph"}};
  for (const auto& [v, flag] : reals) {
    if (*v && !std::isfinite(**v)) {
      throw InputError(flag, format_number(**v), "a finite number");
    }
  }
  // structure and modal sweep
  ModalConfig& m = c.modal;
  if (o.rpm_min) m.rpm_min = *o.rpm_min;
  if (o.rpm_max) m.rpm_max = *o.rpm_max;
  if (o.rpm_step) m.rpm_step = *o.rpm_step;
  if (o.modes) m.modal.modes = *o.modes;
  if (o.mesh_elements) {
    if (*o.mesh_elements < 2) {
      throw InputError("--mesh-elements", std::to_string(*o.mesh_elements), "at least 2 elements");
    }
    c.beam.elements = *o.mesh_elements;
  }
  if (o.threads) {
    if (*o.threads < 1 || *o.threads > 1024) {
      throw InputError("--threads", std::to_string(*o.threads), "1 to 1024 threads");
    }
    m.threads = *o.threads;
    c.aero.params.threads = *o.threads;
  }
  if (o.no_coriolis) m.modal.coriolis = false;
  if (o.no_stiffening) m.modal.terms.stiffening = false;
  if (o.no_softening) m.modal.terms.softening = false;
  if (o.no_mass_offset) c.beam.mass_offset = false;
  if (o.gravity && o.no_gravity) {
    throw InputError("--gravity", "with --no-gravity", "one of the two");
  }
  if (o.gravity) c.beam.gravity = core::standard_gravity;
  if (o.no_gravity) c.beam.gravity = 0.0;
  if (o.dense) m.dense = true;
  if (o.no_continuation) m.continuation = false;
  validate_modal(m, [&](const std::string& key) -> std::string {
    if (key == "rpm_min" && o.rpm_min) return "--rpm-min";
    if (key == "rpm_max" && o.rpm_max) return "--rpm-max";
    if (key == "rpm_step" && o.rpm_step) return "--rpm-step";
    if (key == "modes" && o.modes) return "--modes";
    return c.config_path + ": modal." + key;
  });

  // time stepping and the aerodynamic mesh
  if (o.revs) {
    if (*o.revs < 1) throw InputError("--revs", std::to_string(*o.revs), "at least 1 or auto");
    c.transient.revs = *o.revs;
    c.transient.revs_auto = false;
  }
  if (o.revs_auto) c.transient.revs_auto = true;
  if (o.steps_per_rev) {
    if (*o.steps_per_rev < 1) {
      throw InputError("--steps-per-rev", std::to_string(*o.steps_per_rev),
                       "at least 1 (a positive time step)");
    }
    c.transient.steps_per_rev = *o.steps_per_rev;
  }
  if (!o.wake_sum.empty()) {
    if (o.wake_sum != "direct" && o.wake_sum != "tree") {
      throw InputError("--wake-sum", o.wake_sum, "direct or tree");
    }
    c.aero.params.wake_sum = o.wake_sum == "tree" ? aero::WakeSum::kTree : aero::WakeSum::kDirect;
  }
  if (o.wake_theta) {
    if (!(*o.wake_theta >= 0.0 && *o.wake_theta <= 1.0)) {
      throw InputError("--wake-theta", format_number(*o.wake_theta),
                       "the tree code's opening parameter theta, 0 to 1");
    }
    c.aero.params.wake_theta = *o.wake_theta;
  }
  if (o.wake_theta_loads) {
    if (!(*o.wake_theta_loads >= 0.0 && *o.wake_theta_loads <= 1.0)) {
      throw InputError("--wake-theta-loads", format_number(*o.wake_theta_loads),
                       "the tree code's opening parameter at the blade's load points, 0 (exact) "
                       "to 1");
    }
    c.aero.params.wake_theta_loads = *o.wake_theta_loads;
  }
  if (o.far_wake_diameters) {
    if (!(*o.far_wake_diameters >= 0.0 && std::isfinite(*o.far_wake_diameters))) {
      throw InputError("--far-wake-diameters", format_number(*o.far_wake_diameters),
                       "rotor diameters downstream (>= 0; 0: the full wake)");
    }
    c.aero.params.far_wake_diameters = *o.far_wake_diameters;
  }
  if (!o.far_wake.empty()) {
    if (o.far_wake != "drop" && o.far_wake != "freeze") {
      throw InputError("--far-wake", o.far_wake, "drop or freeze");
    }
    c.aero.params.far_wake = o.far_wake == "freeze" ? aero::FarWake::kFreeze : aero::FarWake::kDrop;
  }
  if (!o.dynamic_stall.empty()) {
    if (o.dynamic_stall != "none" && o.dynamic_stall != "boeing-vertol" &&
        o.dynamic_stall != "leishman-beddoes") {
      throw InputError("--dynamic-stall", o.dynamic_stall,
                       "one of none, boeing-vertol, leishman-beddoes");
    }
    c.aero.params.dynamic_stall.model = dynamic_stall_model(o.dynamic_stall);
  }
  if (o.aero_elements) {
    if (*o.aero_elements < 1) {
      throw InputError("--elements", std::to_string(*o.aero_elements), "at least 1");
    }
    c.aero.params.elements = *o.aero_elements;
  }
  if (o.substeps) {
    if (o.rigid) {
      throw InputError("--substeps", std::to_string(*o.substeps),
                       "no --substeps with --rigid (there is no structure)");
    }
    if (*o.substeps < 1 || *o.substeps > kMaxSubsteps) {
      throw InputError("--substeps", std::to_string(*o.substeps),
                       "1 to " + std::to_string(kMaxSubsteps) + " substeps");
    }
    c.transient.coupling.substeps = *o.substeps;
  }

  // operating points
  const int given = (o.tsr ? 1 : 0) + (o.wind_speed_mps ? 1 : 0) + (o.wind_speed_mph ? 1 : 0) +
                    (o.tsr_sweep.empty() ? 0 : 1) + (o.wind_sweep_mps.empty() ? 0 : 1) +
                    (o.wind_sweep_mph.empty() ? 0 : 1);
  if (given > 1) {
    throw InputError(
        "--tsr, --wind-speed, --wind-speed-mph, --tsr-sweep, --wind-speed-sweep, "
        "--wind-speed-sweep-mph",
        std::to_string(given) + " given", "at most one of them");
  }
  // each value in range (a TSR or speed of 1e300 would pass as positive and fail as a numerical
  // error, or as a wind speed of 0, far from the flag)
  const auto tsr_ok = [](double t) { return t >= kMinTsr && t <= kMaxTsr; };
  const auto speed_ok = [](double u) { return u >= kMinWindSpeed && u <= kMaxWindSpeed; };
  const std::string tsr_range =
      "a TSR from " + format_number(kMinTsr) + " to " + format_number(kMaxTsr);
  const auto speed_range = [](const char* unit, double f) {
    return std::string("a wind speed from ") + format_number(kMinWindSpeed * f) + " to " +
           format_number(kMaxWindSpeed * f) + " " + unit;
  };
  const double per_mph = core::mph_to_mps(1.0);
  if (!o.tsr_sweep.empty()) {
    for (double t : o.tsr_sweep) {
      if (!tsr_ok(t)) throw InputError("--tsr-sweep", format_number(t), tsr_range);
    }
    require_rotating(c, "--tsr-sweep");
    c.wind_speeds.clear();
    for (double t : o.tsr_sweep)
      c.wind_speeds.push_back(wind_for_tsr(c, t));
  } else if (!o.wind_sweep_mps.empty()) {
    for (double u : o.wind_sweep_mps) {
      if (!speed_ok(u)) {
        throw InputError("--wind-speed-sweep", format_number(u), speed_range("m/s", 1.0));
      }
    }
    c.wind_speeds = o.wind_sweep_mps;
  } else if (!o.wind_sweep_mph.empty()) {
    c.wind_speeds.clear();
    for (double u : o.wind_sweep_mph) {
      if (!speed_ok(core::mph_to_mps(u))) {
        throw InputError("--wind-speed-sweep-mph", format_number(u),
                         speed_range("mph", 1.0 / per_mph));
      }
      c.wind_speeds.push_back(core::mph_to_mps(u));
    }
  } else if (o.tsr) {
    if (!tsr_ok(*o.tsr)) throw InputError("--tsr", format_number(*o.tsr), tsr_range);
    require_rotating(c, "--tsr");
    c.wind_speeds = {wind_for_tsr(c, *o.tsr)};
  } else if (o.wind_speed_mps) {
    if (!speed_ok(*o.wind_speed_mps)) {
      throw InputError("--wind-speed", format_number(*o.wind_speed_mps), speed_range("m/s", 1.0));
    }
    c.wind_speeds = {*o.wind_speed_mps};
  } else if (o.wind_speed_mph) {
    if (!speed_ok(core::mph_to_mps(*o.wind_speed_mph))) {
      throw InputError("--wind-speed-mph", format_number(*o.wind_speed_mph),
                       speed_range("mph", 1.0 / per_mph));
    }
    c.wind_speeds = {core::mph_to_mps(*o.wind_speed_mph)};
  }
  resolve_auto_revs(c);
}

void validate_structure(const Case& c) {
  if (!c.has_section) {
    throw InputError(c.config_path + ": section", "", "the blade's section for the structure");
  }
}

void validate_transient(const Case& c, bool elastic) {
  if (!c.aero.present) {
    throw InputError(c.config_path + ": aero", "",
                     "an aero section (airfoil table, elements) for the aerodynamic run");
  }
  if (c.transient.revs_auto && elastic) {
    throw InputError("transient.revs (or --revs)", "auto",
                     "a number of revolutions: auto is for --rigid runs");
  }
  if (c.transient.revs_auto && !(rotor_speed(c) > 0.0)) {
    throw InputError("transient.revs (or --revs)", "auto",
                     "a rotating rotor (rotor_speed_rpm > 0): at rest give duration_s");
  }
  for (double st : c.transient.stations) {
    if (!(st >= 0.0 && st <= 1.0)) {
      throw InputError(c.config_path + ": transient.stations_s_over_length", format_number(st),
                       "stations s/l in [0, 1]");
    }
  }
  const double omega = rotor_speed(c);
  if (c.wind_speeds.empty()) {
    if (c.wind.tsr > 0.0) require_rotating(c, c.config_path + ": wind.tsr");
    throw InputError(c.config_path + ": wind", "",
                     "a wind section (wind_speed_mps or tsr), or --tsr / --wind-speed");
  }
  if (!(omega > 0.0)) {
    if (!(c.transient.time_step_s > 0.0)) {
      throw InputError(c.config_path + ": transient.time_step_s",
                       format_number(c.transient.time_step_s),
                       "a positive time step in seconds for a rotor at rest");
    }
    if (!(c.transient.duration_s > 0.0)) {
      throw InputError(c.config_path + ": transient.duration_s",
                       format_number(c.transient.duration_s),
                       "a positive duration in seconds for a rotor at rest");
    }
  }
  if (elastic) {
    if (!c.has_section) {
      throw InputError(c.config_path + ": section", "",
                       "the blade's section for the aeroelastic run (or pass --rigid)");
    }
    if (!(omega > 0.0)) {
      throw InputError(c.config_path + ": rotor.rotor_speed_rpm", "0",
                       "a rotating rotor for the aeroelastic run");
    }
  }
}

std::string resolve_airfoil(const Case& c) {
  LoadOptions opt;
  opt.data_dir = c.data_dir;
  return resolve_data_file("aero.airfoil", c.aero.airfoil, c.config_path, opt);
}

void build_sections(Case& c) {
  std::vector<section::SectionTable::Station> st;
  nlohmann::json info = c.section_stations ? nlohmann::json::array() : nlohmann::json();
  for (const section::SectionSpec& spec : section::placed(c.section_specs, *c.path)) {
    const section::BuiltSection b = section::build_section(spec);
    st.push_back({spec.s_over_l, b.props});
    nlohmann::json one = section_summary(spec, b);
    if (info.is_array()) {
      one["s_over_length"] = spec.s_over_l;
      if (spec.z) one["z_m"] = *spec.z;
      info.push_back(one);
    } else {
      info = one;
    }
  }
  c.sections = section::SectionTable(std::move(st));
  c.section_info = info;
}

// ---------------------------------------------------------------------------------------------
// limits

double memory_limit_bytes() {
  constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
  if (const char* env = std::getenv("VAWT_MEMORY_LIMIT_GB")) {
    char* end = nullptr;
    const double gb = std::strtod(env, &end);
    if (end == env || *end != '\0' || !std::isfinite(gb) || !(gb > 0.0)) {
      throw InputError("VAWT_MEMORY_LIMIT_GB", env, "a positive number of GiB");
    }
    return gb * kGiB;
  }
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 8.0 * kGiB;  // unknown: a modest machine
  return 0.5 * static_cast<double>(pages) * static_cast<double>(page);
}

namespace {

constexpr int kMaxBlades = 100;  ///< rotor.blades: no rotor has more (the wake's cost is B^2)

/// One symmetry half of the mesh has 3 (n - 1) modes; the Arnoldi subspace needs two more.
long max_modes(int mesh_elements) {
  return std::max(0L, 3L * (mesh_elements - 1L) - 2L);
}

struct SizeTerms {
  double structure = 0.0;  ///< [bytes] the structure's arrays (all threads)
  double wake = 0.0;       ///< [bytes] wake nodes and filaments
  double newton = 0.0;     ///< [bytes] the bound ring's Newton matrix
  double records = 0.0;    ///< [bytes] per-step records
  double steps = 0.0;      ///< aerodynamic steps [-]
};

double steps_of(const Case& c) {
  if (rotor_speed(c) > 0.0) {
    return static_cast<double>(c.transient.revs) * static_cast<double>(c.transient.steps_per_rev);
  }
  if (!(c.transient.time_step_s > 0.0)) return 0.0;  // validate_transient names the key
  return std::ceil(c.transient.duration_s / c.transient.time_step_s);
}

SizeTerms size_terms(const Case& c, RunKind kind) {
  SizeTerms t;
  const double n = c.beam.elements, N = 18.0 * (n + 1.0);
  const double k = c.modal.modal.modes + c.modal.extra_modes;
  if (kind == RunKind::kModal) {
    const double speeds = std::floor((c.modal.rpm_max - c.modal.rpm_min) / c.modal.rpm_step) + 1;
    const double hw = std::max(1u, std::thread::hardware_concurrency());
    const double threads = std::min(speeds, c.modal.threads > 0 ? c.modal.threads : hw);
    t.structure = c.modal.dense ? 64.0 * N * N * threads : 8.0 * N * (150.0 + 4.0 * k) * threads;
  }
  if (kind == RunKind::kAeroelastic) t.structure = 8.0 * N * 150.0 * c.blades;
  if (kind != RunKind::kModal) {
    const double B = c.blades, E = c.aero.params.elements;
    const double P = static_cast<double>(c.transient.stations.size());
    t.steps = steps_of(c);
    t.wake = 200.0 * B * (E + 1.0) * (t.steps + 1.0);
    t.newton = 8.0 * (B * E) * (B * E);
    t.records = t.steps * (48.0 + 160.0 * B * P);
    if (kind == RunKind::kAeroelastic) t.records += t.steps * B * (200.0 + 48.0 * P);
  }
  return t;
}

std::string gib(double bytes) {
  std::ostringstream os;
  os.precision(3);
  os << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return os.str();
}

}  // namespace

double estimated_bytes(const Case& c, RunKind kind) {
  const SizeTerms t = size_terms(c, kind);
  return t.structure + t.wake + t.newton + t.records;
}

void check_limits(const Case& c, RunKind kind, const Overrides& o) {
  const auto key = [&](bool flag, const std::string& f, const std::string& k) {
    return flag ? f : c.config_path + ": " + k;
  };
  if (c.blades > kMaxBlades) {
    throw InputError(c.config_path + ": rotor.blades", std::to_string(c.blades),
                     "at most " + std::to_string(kMaxBlades) + " blades");
  }
  const bool structure = kind != RunKind::kRigid;
  if (structure && kind == RunKind::kModal) {
    const long k = static_cast<long>(c.modal.modal.modes) + c.modal.extra_modes;
    if (k > max_modes(c.beam.elements)) {
      throw InputError(
          key(o.modes.has_value(), "--modes", "modal.modes"), std::to_string(c.modal.modal.modes),
          "at most " + std::to_string(max_modes(c.beam.elements) - c.modal.extra_modes) +
              " modes (with extra_modes = " + std::to_string(c.modal.extra_modes) + ": a mesh of " +
              std::to_string(c.beam.elements) +
              " elements has 3 (n - 1) modes in each symmetry half, less 2 for "
              "the Arnoldi subspace)");
    }
  }
  if (kind == RunKind::kAeroelastic && c.transient.damping_mode > max_modes(c.beam.elements)) {
    throw InputError(c.config_path + ": transient.damping_mode",
                     std::to_string(c.transient.damping_mode),
                     "at most mode " + std::to_string(max_modes(c.beam.elements)) +
                         " of a mesh of " + std::to_string(c.beam.elements) + " elements");
  }
  const SizeTerms t = size_terms(c, kind);
  const bool rest = !(rotor_speed(c) > 0.0);
  const std::string steps_key =
      rest ? c.config_path + ": transient.duration_s"
           : key(o.revs.has_value() || o.steps_per_rev.has_value(), "--revs x --steps-per-rev",
                 "transient.revs x transient.steps_per_rev");
  const std::string steps_value =
      rest ? format_number(c.transient.duration_s) + " s at " +
                 format_number(c.transient.time_step_s) + " s a step"
           : std::to_string(c.transient.revs) + " x " + std::to_string(c.transient.steps_per_rev);
  if (kind != RunKind::kModal && t.steps > kMaxSteps) {
    throw InputError(steps_key, steps_value,
                     "at most " + format_number(kMaxSteps) + " aerodynamic steps (this is " +
                         format_number(t.steps) + ")");
  }
  const double limit = memory_limit_bytes(), total = t.structure + t.wake + t.newton + t.records;
  if (total <= limit) return;
  // Name the size that contributes most, with the largest value of it that fits (the others
  // kept), found by bisection on the same estimate.
  const std::string tail = " (the run would allocate about " + gib(total) + "; the limit is " +
                           gib(limit) + ", half the memory or $VAWT_MEMORY_LIMIT_GB)";
  const auto largest = [&](long hi, const std::function<void(Case&, long)>& set) {
    Case trial = c;
    long lo = 0;  // fits (or nothing does)
    while (hi - lo > 1) {
      const long mid = lo + (hi - lo) / 2;
      set(trial, mid);
      (estimated_bytes(trial, kind) <= limit ? lo : hi) = mid;
    }
    return std::to_string(lo);
  };
  if (t.structure >= t.wake + t.records && t.structure >= t.newton) {
    const std::string n_max =
        largest(c.beam.elements, [](Case& x, long v) { x.beam.elements = static_cast<int>(v); });
    throw InputError(key(o.mesh_elements.has_value(), "--mesh-elements", "structure.mesh_elements"),
                     std::to_string(c.beam.elements),
                     "at most " + n_max + " elements" +
                         (c.modal.dense && kind == RunKind::kModal ? " with --dense" : "") + tail);
  }
  if (t.newton >= t.wake + t.records) {
    const std::string e_max = largest(c.aero.params.elements, [](Case& x, long v) {
      x.aero.params.elements = static_cast<int>(v);
    });
    throw InputError(key(o.aero_elements.has_value(), "--elements", "aero.elements"),
                     std::to_string(c.aero.params.elements),
                     "at most " + e_max + " elements per blade" + tail);
  }
  // the steps: revolutions (or the duration at rest) cut down
  const std::string s_max =
      rest ? largest(static_cast<long>(t.steps),
                     [](Case& x, long v) {
                       x.transient.duration_s = static_cast<double>(v) * x.transient.time_step_s;
                     })
           : largest(c.transient.revs,
                     [](Case& x, long v) { x.transient.revs = static_cast<int>(v); });
  throw InputError(steps_key, steps_value,
                   "at most " + s_max + (rest ? " steps" : " revolutions of these steps") + tail);
}

Case load_case(const std::string& config_path, const LoadOptions& options) {
  return read_case(Node::load_file(config_path), config_path, options);
}

Case load_case_from_string(const std::string& yaml, const std::string& name,
                           const LoadOptions& options) {
  return read_case(Node::load_string(yaml, name), name, options);
}

}  // namespace vawt::io
