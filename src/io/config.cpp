#include "io/config.hpp"

#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/yaml_reader.hpp"
#include "section/thin_walled.hpp"

namespace vawt::io {

using core::format_number;
using core::InputError;

nlohmann::json to_json(const section::SectionProperties& p) {
  return {{"EA_n", p.EA},
          {"EI_flatwise_nm2", p.EI_flat},
          {"EI_edgewise_nm2", p.EI_edge},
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

// ---------------------------------------------------------------------------------------------
// geometry

geometry::BladePathPtr read_geometry(const Node& g) {
  const std::string type = g.choice_or("type", "", {"sandia", "troposkien", "straight", "points"});
  geometry::BladePathPtr path;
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
    path = geometry::make_sandia_path(s);
  } else if (type == "troposkien") {
    const double h = g.positive("half_height_m", "half the hub-to-hub height in metres (> 0)");
    if (g.has("length_over_height")) {
      geometry::TroposkienLengthSpec s;
      s.half_height = h;
      s.length_over_height =
          g.number("length_over_height", "the blade length over the height l/(2h), > 1");
      path = geometry::make_troposkien_path(s);
    } else {
      geometry::TroposkienSpec s;
      s.half_height = h;
      s.equator_radius = g.positive("equator_radius_m",
                                    "the equator radius in metres (or give length_over_height)");
      path = geometry::make_troposkien_path(s);
    }
  } else if (type == "straight") {
    geometry::StraightSpec s;
    s.height = g.positive("height_m", "the hub-to-hub height in metres (> 0)");
    s.radius_top = g.non_negative_or("radius_top_m", 0.0, "a radius in metres (>= 0)");
    s.radius_bottom = g.non_negative_or("radius_bottom_m", 0.0, "a radius in metres (>= 0)");
    if (g.has("radius_m")) {
      s.radius_top = s.radius_bottom = g.positive("radius_m", "a radius in metres (> 0)");
    }
    path = geometry::make_straight_path(s);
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
    path = geometry::make_points_path(s);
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

void apply_overrides(const Node& o, section::SectionProperties& p) {
  o.expect_keys(kPropertyKeys);
  const std::string num = "a number";
  auto opt = [&](const char* key, double& field) {
    if (o.has(key)) field = o.number(key, num);
  };
  opt("EA_n", p.EA);
  opt("EI_flatwise_nm2", p.EI_flat);
  opt("EI_edgewise_nm2", p.EI_edge);
  opt("GJ_nm2", p.GJ);
  if (o.has("GA_n")) p.GA_flat = p.GA_edge = o.number("GA_n", num);
  opt("GA_flatwise_n", p.GA_flat);
  opt("GA_edgewise_n", p.GA_edge);
  opt("mass_per_length_kg_m", p.mass);
  opt("mass_offset_xalpha", p.x_alpha);
  opt("neutral_offset_xn", p.x_n);
  if (o.has("radius_of_gyration_m")) {
    p.r_alpha = o.number("radius_of_gyration_m", num) / p.semichord();
  }
  opt("lambda", p.lambda);
  opt("ea_ac_distance_m", p.d0);
  opt("trailing_edge_offset_m", p.x_te);
  opt("youngs_modulus_pa", p.youngs_modulus);
  if (o.has("chord_m")) p.chord = o.number("chord_m", num);
  o.finish();
}

section::SectionProperties read_direct(const Node& s) {
  section::SectionProperties p;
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
  p.r_alpha = s.number("radius_of_gyration_m",
                       "the polar mass radius of gyration about the mass centre in metres") /
              p.semichord();
  p.lambda = s.number("lambda", "the inertia ratio I_yy/I_alpha in [0, 1)");
  p.d0 = s.number_or("ea_ac_distance_m", 0.0, "a distance in metres");
  p.youngs_modulus =
      s.non_negative_or("youngs_modulus_pa", 0.0, "Young's modulus for stresses in Pa");
  p.x_te = s.number_or("trailing_edge_offset_m", p.d0 - 0.75 * p.chord,
                       "the trailing-edge position along e2 from the elastic axis in metres");
  return p;
}

section::SectionProperties read_section_spec(const Node& s, nlohmann::json& info) {
  const std::string type = s.choice_or("type", "", {"naca_shell", "direct"});
  std::vector<std::string> keys{"type", "overrides", "s_over_length"};
  if (type == "naca_shell") {
    keys.insert(keys.end(),
                {"chord_m", "thickness_ratio", "wall_thickness_m", "spar", "webs", "material",
                 "nonstructural_mass_kg_m", "nonstructural_x_over_c", "edgewise_stiffness_factor",
                 "flatwise_stiffness_factor", "panels_per_surface"});
  } else {
    keys.insert(keys.end(), kPropertyKeys.begin(), kPropertyKeys.end());
  }
  s.expect_keys(keys);
  section::SectionProperties p;
  if (type == "naca_shell") {
    section::NacaShellSpec spec;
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
    const section::NacaShellResult res = section::compute_naca_shell(spec, s.path());
    p = res.props;
    info["type"] = "naca_shell";
    info["material"] = spec.material.name;
    info["yield_stress_pa"] = spec.material.yield_stress;
    info["wall_area_m2"] = res.walls.area;
    info["shear_centre_x_over_c"] = res.walls.xi_shear_centre / spec.chord;
    info["centroid_x_over_c"] = res.walls.xi_centroid / spec.chord;
    info["computed"] = to_json(p);
  } else if (type == "direct") {
    p = read_direct(s);
    info["type"] = "direct";
  } else {
    s.text("type", "naca_shell or direct");
  }
  if (auto o = s.optional_child("overrides")) {
    apply_overrides(*o, p);
    info["overrides_applied"] = true;
  }
  s.finish();
  section::validate(p, s.path());
  info["used"] = to_json(p);
  return p;
}

section::SectionTable read_sections(const Node& s, nlohmann::json& info) {
  if (!s.has("stations")) {
    return section::SectionTable({{0.0, read_section_spec(s, info)}});
  }
  s.expect_keys({"stations"});
  std::vector<section::SectionTable::Station> st;
  info = nlohmann::json::array();
  for (const Node& n : s.child("stations").elements()) {
    section::SectionTable::Station station;
    station.s_over_l = n.number("s_over_length", "the station position s/l in [0, 1]");
    nlohmann::json one;
    station.props = read_section_spec(n, one);
    one["s_over_length"] = station.s_over_l;
    info.push_back(one);
    st.push_back(station);
  }
  s.finish();
  return section::SectionTable(std::move(st));
}

// ---------------------------------------------------------------------------------------------
// structure and modal settings

beam::BeamOptions read_structure(const std::optional<Node>& s) {
  beam::BeamOptions b;
  if (!s) return b;
  s->expect_keys({"mesh_elements", "tension", "mass_offset", "inertia44", "gauss_points"});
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
  s->finish();
  return b;
}

ModalConfig read_modal(const std::optional<Node>& m) {
  ModalConfig c;
  if (!m) return c;
  m->expect_keys({"modes", "rpm_min", "rpm_max", "rpm_step", "coriolis", "stiffening", "softening",
                  "extra_modes", "resonance_margin_percent", "harmonics"});
  auto& cs = c.campbell;
  cs.modal.modes = m->integer_or("modes", 10, "an integer number of modes (>= 1)");
  cs.rpm_min = m->number_or("rpm_min", cs.rpm_min, "a rotor speed in rpm (>= 0)");
  cs.rpm_max = m->number_or("rpm_max", cs.rpm_max, "a rotor speed in rpm");
  cs.rpm_step = m->number_or("rpm_step", cs.rpm_step, "a speed step in rpm (> 0)");
  cs.modal.coriolis = m->boolean_or("coriolis", true);
  cs.modal.terms.stiffening = m->boolean_or("stiffening", true);
  cs.modal.terms.softening = m->boolean_or("softening", true);
  cs.extra_modes = m->integer_or("extra_modes", cs.extra_modes, "an integer (>= 0)");
  c.resonance_margin_percent =
      m->non_negative_or("resonance_margin_percent", 10.0, "a margin in percent (>= 0)");
  c.harmonics = m->integer_or("harmonics", 6, "the highest nP harmonic to check (>= 1)");
  m->finish();
  const std::string prefix = m->path();
  validate_modal(c, [&](const std::string& key) { return prefix + "." + key; });
  return c;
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

AeroConfig read_aero(const std::optional<Node>& a, const Case& c, const std::string& file,
                     const LoadOptions& opt) {
  AeroConfig out;
  if (!a) return out;
  out.present = true;
  a->expect_keys({"airfoil", "airfoil_reynolds", "chord_m", "elements", "reynolds",
                  "fixed_reynolds", "clamp_reynolds", "pitch_deg", "near_wake", "velocity_point",
                  "core_radius_over_chord", "core_growth_delta", "air_density_kg_m3",
                  "kinematic_viscosity_m2_s", "iterations"});
  aero::AeroParams& p = out.params;
  p.path = c.path;
  p.blades = c.blades;
  out.airfoil_file = resolve_data_file(a->path() + ".airfoil",
                                       a->text("airfoil", "an airfoil table file name"), file, opt);
  auto table = std::make_shared<aero::AirfoilTable>(aero::load_airfoil(out.airfoil_file));
  if (a->has("airfoil_reynolds")) {
    table->override_reynolds(
        a->positive("airfoil_reynolds", "the Reynolds number of a single-table file"));
  }
  p.airfoil = table;
  const double section_chord = c.has_section ? c.sections.at(0.5).chord : 0.0;
  p.chord = section_chord > 0.0
                ? a->positive_or("chord_m", section_chord, "the chord in metres (> 0)")
                : a->positive("chord_m", "the chord in metres (> 0; no section given)");
  p.elements = a->integer_or("elements", 23, "an integer number of elements per blade (>= 1)");
  if (p.elements < 1) {
    throw InputError(a->path() + ".elements", std::to_string(p.elements), "at least 1 element");
  }
  p.fixed_reynolds = a->choice_or("reynolds", "variable", {"variable", "fixed"}) == "fixed";
  if (p.fixed_reynolds) {
    p.reynolds = a->positive("fixed_reynolds", "the Reynolds number of the fixed-Re mode");
  }
  p.clamp_reynolds = a->boolean_or("clamp_reynolds", true);
  p.pitch = core::deg_to_rad(a->number_or("pitch_deg", 0.0, "a pitch angle in degrees"));
  p.near_wake = a->choice_or("near_wake", "iterate", {"iterate", "lagged"}) == "lagged"
                    ? aero::NearWake::kLagged
                    : aero::NearWake::kIterate;
  p.velocity_point = a->choice_or("velocity_point", "midpoint", {"midpoint", "ends"}) == "ends"
                         ? aero::VelocityPoint::kElementEnds
                         : aero::VelocityPoint::kMidpoint;
  p.core_radius =
      a->positive_or("core_radius_over_chord", 0.05, "a core radius over chord (> 0)") * p.chord;
  p.core_growth_delta =
      a->non_negative_or("core_growth_delta", p.core_growth_delta, "an eddy-viscosity factor >= 0");
  p.air_density = a->positive_or("air_density_kg_m3", p.air_density, "a density in kg/m^3 (> 0)");
  p.kinematic_viscosity = a->positive_or("kinematic_viscosity_m2_s", p.kinematic_viscosity,
                                         "a kinematic viscosity in m^2/s (> 0)");
  p.iterations = a->integer_or("iterations", p.iterations, "an integer number of iterations");
  a->finish();
  return out;
}

WindConfig read_wind(const std::optional<Node>& w) {
  WindConfig out;
  if (!w) return out;
  w->expect_keys({"wind_speed_mps", "wind_speed_mph", "tsr"});
  const int given = (w->has("wind_speed_mps") ? 1 : 0) + (w->has("wind_speed_mph") ? 1 : 0) +
                    (w->has("tsr") ? 1 : 0);
  if (given != 1) {
    throw InputError(w->path(), std::to_string(given) + " of wind_speed_mps, wind_speed_mph, tsr",
                     "exactly one of them");
  }
  if (w->has("tsr")) out.tsr = w->positive("tsr", "a tip-speed ratio (> 0)");
  if (w->has("wind_speed_mps")) {
    out.wind_speed_mps = w->positive("wind_speed_mps", "a wind speed in m/s (> 0)");
  }
  if (w->has("wind_speed_mph")) {
    out.wind_speed_mps =
        core::mph_to_mps(w->positive("wind_speed_mph", "a wind speed in mph (> 0)"));
  }
  w->finish();
  return out;
}

TransientConfig read_transient(const std::optional<Node>& t) {
  TransientConfig out;
  if (!t) return out;
  t->expect_keys({"revs", "steps_per_rev", "time_step_s", "duration_s", "stations_s_over_length",
                  "wake_snapshots_deg", "substeps", "damping_ratio", "damping_mode",
                  "stress_azimuths_deg", "transient_revs", "initial_state"});
  out.revs = t->integer_or("revs", out.revs, "an integer number of revolutions (>= 1)");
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
  out.substeps = t->integer_or("substeps", out.substeps, "structural steps per aerodynamic step");
  if (out.substeps < 1) {
    throw InputError(t->path() + ".substeps", std::to_string(out.substeps), "at least 1");
  }
  out.damping_ratio = t->non_negative_or("damping_ratio", out.damping_ratio, "a ratio >= 0");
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
  out.start_static = t->choice_or("initial_state", "static", {"static", "zero"}) == "static";
  t->finish();
  return out;
}

Case read_case(const Node& root, const std::string& file, const LoadOptions& opt) {
  Case c;
  c.config_path = file;
  root.expect_keys({"name", "rotor", "geometry", "section", "structure", "modal", "aero", "wind",
                    "transient", "optimize"});
  root.ignore("optimize");  // vawt-optimize's own section (optimize/problem.hpp)
  c.name = root.text_or("name", std::filesystem::path(file).stem().string(), "a case name");
  const Node rotor = root.child("rotor");
  rotor.expect_keys({"blades", "rotor_speed_rpm"});
  c.blades = rotor.integer("blades", "the number of blades (>= 1)");
  if (c.blades < 1) {
    throw InputError(file + ": rotor.blades", std::to_string(c.blades), "at least 1 blade");
  }
  c.rotor_speed_rpm = rotor.number("rotor_speed_rpm", "the operating rotor speed in rpm (>= 0)");
  if (!(c.rotor_speed_rpm >= 0.0)) {
    throw InputError(file + ": rotor.rotor_speed_rpm", format_number(c.rotor_speed_rpm),
                     "a rotor speed >= 0 rpm");
  }
  rotor.finish();
  c.path = with_file(file, [&] { return read_geometry(root.child("geometry")); });
  if (root.has("section")) {
    c.has_section = true;
    c.sections =
        with_file(file, [&] { return read_sections(root.child("section"), c.section_info); });
  } else {
    root.ignore("section");
  }
  c.beam = read_structure(root.optional_child("structure"));
  c.modal = read_modal(root.optional_child("modal"));
  c.aero = with_file(file, [&] { return read_aero(root.optional_child("aero"), c, file, opt); });
  c.wind = with_file(file, [&] { return read_wind(root.optional_child("wind")); });
  c.transient = with_file(file, [&] { return read_transient(root.optional_child("transient")); });
  root.finish();
  return c;
}

}  // namespace

void validate_modal(const ModalConfig& m,
                    const std::function<std::string(const std::string&)>& name_of) {
  const auto& cs = m.campbell;
  if (cs.modal.modes < 1) {
    throw InputError(name_of("modes"), std::to_string(cs.modal.modes), "at least 1 mode");
  }
  if (!(cs.rpm_min >= 0.0)) {
    throw InputError(name_of("rpm_min"), format_number(cs.rpm_min), "a rotor speed >= 0 rpm");
  }
  if (!(cs.rpm_step > 0.0)) {
    throw InputError(name_of("rpm_step"), format_number(cs.rpm_step),
                     "a positive speed step in rpm");
  }
  if (!(cs.rpm_max >= cs.rpm_min)) {
    throw InputError(name_of("rpm_max"), format_number(cs.rpm_max),
                     "a speed no lower than " + name_of("rpm_min") + " = " +
                         format_number(cs.rpm_min) + " rpm (the range is inverted)");
  }
  if ((cs.rpm_max - cs.rpm_min) / cs.rpm_step > 100000.0) {
    throw InputError(name_of("rpm_step"), format_number(cs.rpm_step),
                     "a step giving at most 100000 speeds");
  }
  if (cs.extra_modes < 0) {
    throw InputError(name_of("extra_modes"), std::to_string(cs.extra_modes), "an integer >= 0");
  }
  if (m.harmonics < 1) {
    throw InputError(name_of("harmonics"), std::to_string(m.harmonics), "at least 1");
  }
}

Case load_case(const std::string& config_path, const LoadOptions& options) {
  return read_case(Node::load_file(config_path), config_path, options);
}

Case load_case_from_string(const std::string& yaml, const std::string& name,
                           const LoadOptions& options) {
  return read_case(Node::load_string(yaml, name), name, options);
}

}  // namespace vawt::io
