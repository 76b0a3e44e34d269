#include "optimize/problem.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "beam/beam_model.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "io/yaml_reader.hpp"
#include "modal/campbell.hpp"
#include "modal/eigen_solver.hpp"

namespace vawt::optimize {

using core::format_number;
using core::InputError;
namespace fs = std::filesystem;

const std::vector<std::string>& constraint_names() {
  static const std::vector<std::string> names = {"margin", "min_frequency", "overspeed",
                                                 "root_stress"};
  return names;
}

double Evaluation::violation() const {
  if (!ok) return std::numeric_limits<double>::infinity();
  double v = 0.0;
  for (double gi : g)
    v += std::max(0.0, gi);
  return v;
}

namespace {

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string p;
  while (std::getline(ss, p, '.'))
    parts.push_back(p);
  return parts;
}

/// The node at a dotted path (undefined if absent); never modifies the tree.
YAML::Node find(const YAML::Node& root, const std::string& key) {
  YAML::Node n;
  n.reset(root);
  for (const std::string& part : split_path(key)) {
    const YAML::Node& cn = n;
    if (!cn.IsMap() || !cn[part]) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(cn[part]);
  }
  return n;
}

void set(YAML::Node& root, const std::string& key, const std::string& value) {
  const auto parts = split_path(key);
  YAML::Node n;
  n.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = n[parts[i]];
    n.reset(next);
  }
  n[parts.back()] = value;
}

std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

Objective parse_objective(const std::string& s) {
  if (s == "mass") return Objective::kMass;
  if (s == "mass_per_swept_area") return Objective::kMassPerSweptArea;
  if (s == "min_margin") return Objective::kMinMargin;
  return Objective::kWeighted;
}

const char* objective_name(Objective o) {
  switch (o) {
    case Objective::kMass:
      return "mass";
    case Objective::kMassPerSweptArea:
      return "mass_per_swept_area";
    case Objective::kMinMargin:
      return "min_margin";
    case Objective::kWeighted:
      return "weighted";
  }
  return "";
}

}  // namespace

Problem load_problem(const std::string& config_path, const io::LoadOptions& options) {
  Problem p;
  p.config_path = fs::absolute(config_path).lexically_normal().string();
  p.load_options = options;
  {
    std::ifstream in(config_path);
    if (!in) throw InputError(config_path, "", "a readable config file");
    std::stringstream ss;
    ss << in.rdbuf();
    p.yaml_text_ = ss.str();
  }
  // The case itself must load (every other section checked by the config reader).
  const io::Case base = io::load_case(config_path, options);
  const io::Node root = io::Node::load_file(config_path);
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
  const YAML::Node yroot = YAML::Load(p.yaml_text_);
  // variables: key: [lower, upper]
  if (auto v = o->optional_child("variables")) {
    const YAML::Node yv = yroot["optimize"]["variables"];
    if (!yv.IsMap()) throw InputError(where("variables"), "", "a map of key: [lower, upper]");
    for (const auto& kv : yv) {
      const std::string key = kv.first.as<std::string>();
      v->ignore(key);
      Variable var;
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
      const YAML::Node cur = find(yroot, key);
      double value = 0.0;
      try {
        if (!cur || !cur.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
        value = cur.as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(where("variables." + key), key,
                         "the dotted path of a numeric key present in the config (e.g. "
                         "section.wall_thickness_m)");
      }
      var.start = std::clamp(value, var.lower, var.upper);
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
      Choice c;
      c.key = key;
      if (!kv.second.IsSequence() || kv.second.size() == 0) {
        throw InputError(where("choices." + key), YAML::Dump(kv.second), "a list of values");
      }
      for (const auto& e : kv.second) {
        if (!e.IsScalar()) {
          throw InputError(where("choices." + key), YAML::Dump(e), "scalar values");
        }
        c.values.push_back(e.as<std::string>());
      }
      if (!find(yroot, key)) {
        throw InputError(where("choices." + key), key,
                         "the dotted path of a key present in the config");
      }
      p.choices.push_back(c);
    }
    ch->finish();
  }
  if (p.variables.empty() && p.choices.empty()) {
    throw InputError(where("variables"), "", "at least one design variable or choice");
  }
  Constraints& k = p.constraints;
  if (auto c = o->optional_child("constraints")) {
    c->expect_keys({"modes", "harmonics", "margin_percent", "band_rpm", "band_percent",
                    "band_step_rpm", "min_first_frequency_hz", "overspeed_rpm", "safety_factor",
                    "allowable_stress_pa"});
    k.modes = c->integer_or("modes", k.modes, "a number of modes >= 1");
    if (k.modes < 1)
      throw InputError(where("constraints.modes"), std::to_string(k.modes), "at least 1");
    k.harmonics = c->integer_or("harmonics", k.harmonics, "a number of harmonics >= 0");
    if (k.harmonics < 0) {
      throw InputError(where("constraints.harmonics"), std::to_string(k.harmonics), "0 or more");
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
    c->finish();
  }
  if (k.safety_factor > 0.0 && k.allowable_stress_pa == 0.0 &&
      !(base.section_info.value("yield_stress_pa", 0.0) > 0.0)) {
    throw InputError(where("constraints.allowable_stress_pa"), "",
                     "an allowable stress: the section's material has no yield stress");
  }
  if (k.overspeed_rpm > 0.0 && !k.band_follows_speed && k.overspeed_rpm < k.band_hi_rpm) {
    throw InputError(where("constraints.overspeed_rpm"), format_number(k.overspeed_rpm),
                     "a speed at or above the band's upper end");
  }
  if (auto s = o->optional_child("search")) {
    s->expect_keys({"global", "local", "max_evals", "global_share", "seed", "xtol"});
    p.search.global =
        s->choice_or("global", p.search.global, {"direct-l", "isres", "crs2", "none"});
    p.search.local = s->choice_or("local", p.search.local, {"cobyla", "bobyqa", "none"});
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
  // Every combination must at least parse at the start design (a misspelt material, ...).
  for (std::size_t i = 0; i < p.combinations().size(); ++i) {
    (void)p.design_case(p.start(), static_cast<int>(i));
  }
  return p;
}

std::vector<std::vector<std::string>> Problem::combinations() const {
  std::vector<std::vector<std::string>> out(1);
  for (const Choice& c : choices) {
    std::vector<std::vector<std::string>> next;
    for (const auto& prefix : out) {
      for (const std::string& v : c.values) {
        auto row = prefix;
        row.push_back(v);
        next.push_back(row);
      }
    }
    out = next;
  }
  return out;
}

bool Problem::constraint_enabled(std::size_t i) const {
  const Constraints& k = constraints;
  switch (i) {
    case 0:
      return k.harmonics > 0 && k.margin_percent > 0.0;
    case 1:
      return k.min_first_frequency_hz > 0.0;
    case 2:
      return k.overspeed_rpm > 0.0;
    case 3:
      return k.safety_factor > 0.0;
    default:
      return false;
  }
}

std::vector<double> Problem::start() const {
  std::vector<double> x;
  for (const Variable& v : variables)
    x.push_back(v.start);
  return x;
}

namespace {

YAML::Node apply(const std::string& text, const Problem& p, const std::vector<double>& x,
                 int combination) {
  YAML::Node root = YAML::Load(text);
  for (std::size_t i = 0; i < p.variables.size(); ++i)
    set(root, p.variables[i].key, exact(x[i]));
  const auto combos = p.combinations();
  const auto& combo = combos.at(static_cast<std::size_t>(combination));
  for (std::size_t i = 0; i < p.choices.size(); ++i)
    set(root, p.choices[i].key, combo[i]);
  root.remove("optimize");
  return root;
}

}  // namespace

io::Case Problem::design_case(const std::vector<double>& x, int combination) const {
  YAML::Node root = apply(yaml_text_, *this, x, combination);
  // structure only: the aerodynamic sections are not needed for the modal analysis
  root.remove("aero");
  root.remove("wind");
  root.remove("transient");
  return io::load_case_from_string(YAML::Dump(root), config_path, load_options);
}

std::pair<double, double> Problem::band(const io::Case& c) const {
  if (constraints.band_follows_speed) {
    const double f = constraints.band_percent / 100.0;
    return {c.rotor_speed_rpm * (1.0 - f), c.rotor_speed_rpm * (1.0 + f)};
  }
  return {constraints.band_lo_rpm, constraints.band_hi_rpm};
}

std::string Problem::design_yaml(const std::vector<double>& x, int combination) const {
  YAML::Node root = apply(yaml_text_, *this, x, combination);
  const io::Case c = design_case(x, combination);
  const auto [lo, hi] = band(c);
  YAML::Node name = root["name"];
  root["name"] = (name ? name.as<std::string>() : fs::path(config_path).stem().string()) + "-best";
  YAML::Node modal = root["modal"];
  const double top = std::max(hi, constraints.overspeed_rpm);
  modal["rpm_min"] = exact(lo);
  modal["rpm_max"] = exact(top);
  modal["rpm_step"] = exact(constraints.band_step_rpm);
  const int modes = std::max(constraints.modes, c.modal.campbell.modal.modes);
  modal["modes"] = std::to_string(modes);
  if (root["aero"] && root["aero"]["airfoil"]) {
    const io::Case full = io::load_case_from_string(YAML::Dump(root), config_path, load_options);
    root["aero"]["airfoil"] = fs::absolute(full.aero.airfoil_file).lexically_normal().string();
  }
  std::ostringstream os;
  os << "# Best design of vawt-optimize on " << config_path << "\n"
     << "#   vawt-modal best.yaml --out DIR --plot; vawt-transient best.yaml --out DIR\n"
     << YAML::Dump(root) << "\n";
  return os.str();
}

Evaluation Problem::evaluate(const std::vector<double>& x, int combination) const {
  Evaluation e;
  e.x = x;
  e.combination = combination;
  e.g.assign(constraint_names().size(), 0.0);
  try {
    const io::Case c = design_case(x, combination);
    const beam::BeamModel model = beam::build_beam_model(c.path, c.sections, c.beam);
    e.mass = c.blades * model.blade_mass;
    e.swept_area = c.path->swept_area();
    const auto [lo, hi] = band(c);
    modal::CampbellSettings cs;
    cs.rpm_min = lo;
    cs.rpm_max = hi;
    cs.rpm_step = hi > lo ? std::min(constraints.band_step_rpm, hi - lo) : 1.0;
    cs.modal = c.modal.campbell.modal;
    cs.modal.modes = constraints.modes;
    cs.extra_modes = 2;
    const modal::CampbellResult cr = modal::campbell_sweep(model, cs);
    // margins
    e.min_margin_percent = std::numeric_limits<double>::infinity();
    e.f1_min_hz = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < cr.rpm.size(); ++j) {
      e.f1_min_hz = std::min(e.f1_min_hz, cr.tracked.front().omega[j] / core::two_pi);
    }
    const bool margin_constraint = constraint_enabled(0);
    if (constraints.harmonics > 0) {  // also for the min_margin objective without a constraint
      for (int m = 0; m < constraints.modes && m < static_cast<int>(cr.tracked.size()); ++m) {
        const auto& om = cr.tracked[static_cast<std::size_t>(m)].omega;
        for (int n = 1; n <= constraints.harmonics; ++n) {
          // r = f / (n Omega) - 1 over the band; its clearance from zero is r_min when the
          // mode stays above nP, -r_max when below, and negative (the depth of the crossing)
          // when it crosses: continuous in the design, unlike min |r|.
          double rmin = std::numeric_limits<double>::infinity(), rmax = -rmin;
          double rpm_min = 0.0, rpm_max = 0.0;
          for (std::size_t j = 0; j < cr.rpm.size(); ++j) {
            const double h = n * cr.rpm[j] / 60.0;
            if (!(h > 0.0)) continue;
            const double r = om[j] / core::two_pi / h - 1.0;
            if (r < rmin) rmin = r, rpm_min = cr.rpm[j];
            if (r > rmax) rmax = r, rpm_max = cr.rpm[j];
          }
          if (!std::isfinite(rmin)) continue;
          const double clearance = 100.0 * std::max(rmin, -rmax);
          if (margin_constraint) {
            e.margin_g.push_back((constraints.margin_percent - clearance) /
                                 constraints.margin_percent);
          }
          if (clearance < e.min_margin_percent) {
            e.min_margin_percent = clearance;
            e.margin_mode = m + 1;
            e.margin_harmonic = n;
            e.margin_rpm = rmin >= -rmax ? rpm_min : rpm_max;
          }
        }
      }
      if (margin_constraint) {
        e.g[0] = (constraints.margin_percent - e.min_margin_percent) / constraints.margin_percent;
      }
    }
    if (!std::isfinite(e.min_margin_percent)) e.min_margin_percent = 0.0;
    if (constraints.min_first_frequency_hz > 0.0) {
      e.g[1] = 1.0 - e.f1_min_hz / constraints.min_first_frequency_hz;
    }
    if (constraints.overspeed_rpm > 0.0) {
      // "up to the overspeed": the lowest first frequency at four speeds from the band's top to
      // the overspeed (the solver keeps a divergent mode's real eigenvalue)
      modal::ModalSettings ms = c.modal.campbell.modal;
      ms.modes = 1;
      modal::SparseModalSolver solver(model);
      e.f1_overspeed_hz = std::numeric_limits<double>::infinity();
      for (int k = 1; k <= 4; ++k) {
        const double rpm = hi + 0.25 * k * (std::max(hi, constraints.overspeed_rpm) - hi);
        const modal::ModalResult r = solver.solve(core::rpm_to_rad_s(rpm), ms);
        if (r.modes.empty())
          throw core::NumericalError("no first mode at " + format_number(rpm) + " rpm");
        // signed, so that the constraint is continuous through divergence: the frequency, or
        // minus the growth rate of a divergent (real, positive) eigenvalue
        const modal::Mode& m1 = r.modes.front();
        const double f = m1.omega > 1e-9 * std::abs(m1.lambda) ? m1.omega : -m1.lambda.real();
        e.f1_overspeed_hz = std::min(e.f1_overspeed_hz, f / core::two_pi);
      }
      const double f1_lo = cr.tracked.front().omega.front() / core::two_pi;
      e.g[2] = 1e-3 - e.f1_overspeed_hz / f1_lo;
    }
    {  // the root stress is always reported (verify prints it beside the vibratory stress)
      const double top = std::max(hi, constraints.overspeed_rpm);
      const beam::StaticSolution st =
          beam::solve_static(model, core::rpm_to_rad_s(top), c.modal.campbell.modal.terms);
      double smax = 0.0;
      for (int node : {0, model.elements()}) {
        const auto p = model.section_at(model.s_node[static_cast<std::size_t>(node)]);
        const double tau = st.yF(6 * node + beam::kTau);
        const double m1 = st.yF(6 * node + beam::kM1);
        const double m2 = st.yF(6 * node + beam::kM2);
        for (double xx : {0.0, p.x_te}) {
          smax = std::max(smax, std::abs(beam::axial_stress(p, tau, m1, m2, xx, 0.0)));
        }
      }
      e.root_stress_pa = smax;
      e.allowable_pa = constraints.allowable_stress_pa > 0.0
                           ? constraints.allowable_stress_pa
                           : c.section_info.value("yield_stress_pa", 0.0);
      if (constraints.safety_factor > 0.0) {
        e.g[3] = constraints.safety_factor * smax / e.allowable_pa - 1.0;
      }
    }
    switch (objective) {
      case Objective::kMass:
        e.objective = e.mass;
        break;
      case Objective::kMassPerSweptArea:
        e.objective = e.mass / e.swept_area;
        break;
      case Objective::kMinMargin:
        e.objective = -e.min_margin_percent;
        break;
      case Objective::kWeighted:
        e.objective = weight_mass * e.mass / objective_reference -
                      weight_margin * e.min_margin_percent / 100.0;
        break;
    }
    e.scaled = objective == Objective::kWeighted ? e.objective
                                                 : e.objective / std::abs(objective_reference);
    e.ok = std::isfinite(e.objective);
    for (double gi : e.g)
      e.ok = e.ok && std::isfinite(gi);
    for (double gi : e.margin_g)
      e.ok = e.ok && std::isfinite(gi);
    if (!e.ok) e.error = "non-finite objective or constraint";
    e.feasible = e.ok && std::all_of(e.g.begin(), e.g.end(), [](double gi) { return gi <= 1e-9; });
  } catch (const std::exception& ex) {
    e.ok = false;
    e.feasible = false;
    e.error = ex.what();
  }
  return e;
}

nlohmann::json Problem::to_json() const {
  nlohmann::json vars = nlohmann::json::array();
  for (const auto& v : variables) {
    vars.push_back({{"key", v.key}, {"lower", v.lower}, {"upper", v.upper}, {"start", v.start}});
  }
  nlohmann::json ch = nlohmann::json::array();
  for (const auto& c : choices)
    ch.push_back({{"key", c.key}, {"values", c.values}});
  const Constraints& k = constraints;
  return {{"objective", objective_name(objective)},
          {"variables", vars},
          {"choices", ch},
          {"constraints",
           {{"modes", k.modes},
            {"harmonics", k.harmonics},
            {"margin_percent", k.margin_percent},
            {"band_rpm", k.band_follows_speed ? nlohmann::json(nullptr)
                                              : nlohmann::json({k.band_lo_rpm, k.band_hi_rpm})},
            {"band_percent",
             k.band_follows_speed ? nlohmann::json(k.band_percent) : nlohmann::json(nullptr)},
            {"band_step_rpm", k.band_step_rpm},
            {"min_first_frequency_hz", k.min_first_frequency_hz},
            {"overspeed_rpm", k.overspeed_rpm},
            {"safety_factor", k.safety_factor},
            {"allowable_stress_pa", k.allowable_stress_pa}}},
          {"search",
           {{"global", search.global},
            {"local", search.local},
            {"max_evals", search.max_evals},
            {"global_share", search.global_share},
            {"seed", search.seed},
            {"xtol", search.xtol}}}};
}

}  // namespace vawt::optimize
