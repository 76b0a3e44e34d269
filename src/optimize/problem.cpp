#include "optimize/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "beam/beam_model.hpp"
#include "beam/model_derivative.hpp"
#include "beam/rotor_model.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "geometry/blade_path.hpp"
#include "modal/campbell.hpp"
#include "modal/eigen_solver.hpp"
#include "modal/rotor_modes.hpp"
#include "modal/sensitivity.hpp"
#include "section/spec.hpp"

namespace vawt::optimize {

using core::format_number;
using core::InputError;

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

Problem::Problem(ProblemSettings settings, Design base_design, std::string name)
    : config_path(std::move(name)),
      objective(settings.objective),
      weight_mass(settings.weight_mass),
      weight_margin(settings.weight_margin),
      variables(std::move(settings.variables)),
      choices(std::move(settings.choices)),
      constraints(settings.constraints),
      search(settings.search),
      verify(settings.verify),
      base(std::move(base_design)) {
  if (whole_rotor() && gradient_local(search.local)) {
    throw InputError(config_path + ": optimize.search.local", search.local, kNoGradientsWithTower);
  }
  // Every combination must at least build at the start design (a wall thicker than the profile,
  // a web outside the section, ...): core::InputError naming the station's key otherwise.
  for (std::size_t i = 0; i < combinations().size(); ++i) {
    const Design d = design(start(), static_cast<int>(i));
    const geometry::BladePathPtr path = geometry::make_path(d.path);
    const auto sections = section::build_sections(d.sections, *path);
    if (whole_rotor()) {  // the rotor options' checks (rotor.* keys) at the start design
      beam::RotorOptions ro = d.rotor;
      ro.blades = d.blades;
      (void)beam::build_rotor_model(beam::build_beam_model(path, sections, d.beam), ro);
    }
  }
}

std::vector<std::vector<std::size_t>> Problem::combinations() const {
  std::vector<std::vector<std::size_t>> out(1);
  for (const Choice& c : choices) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& prefix : out) {
      for (std::size_t v = 0; v < c.values.size(); ++v) {
        auto row = prefix;
        row.push_back(v);
        next.push_back(row);
      }
    }
    out = next;
  }
  return out;
}

std::vector<std::string> Problem::combination_values(int combination) const {
  const auto combo = combinations().at(static_cast<std::size_t>(combination));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < choices.size(); ++i)
    out.push_back(choices[i].values[combo[i]]);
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

Design Problem::design(const std::vector<double>& x, int combination) const {
  Design d = base;
  for (std::size_t i = 0; i < variables.size(); ++i)
    variables[i].set(d, x[i]);
  const auto combo = combinations().at(static_cast<std::size_t>(combination));
  for (std::size_t i = 0; i < choices.size(); ++i)
    choices[i].set(d, combo[i]);
  return d;
}

std::pair<double, double> Problem::band(double rotor_speed_rpm) const {
  if (constraints.band_follows_speed) {
    const double f = constraints.band_percent / 100.0;
    return {rotor_speed_rpm * (1.0 - f), rotor_speed_rpm * (1.0 + f)};
  }
  return {constraints.band_lo_rpm, constraints.band_hi_rpm};
}

std::vector<double> Problem::band_speeds(double rotor_speed_rpm) const {
  const auto [lo, hi] = band(rotor_speed_rpm);
  const int n = band_intervals(rotor_speed_rpm);
  std::vector<double> out;
  for (int k = 0; k <= n; ++k)
    out.push_back(k == n ? hi : lo + (hi - lo) * k / n);
  return out;
}

int Problem::band_intervals(double rotor_speed_rpm) const {
  const auto [lo, hi] = band(rotor_speed_rpm);
  if (!(hi > lo)) return 0;
  // the fewest equal intervals no longer than the step (1e-9: a width that is a whole number of
  // steps gives exactly those steps)
  return std::max(1, static_cast<int>(std::ceil((hi - lo) / constraints.band_step_rpm - 1e-9)));
}

Problem::Sweep Problem::sweep(double rotor_speed_rpm) const {
  const auto [lo, hi] = band(rotor_speed_rpm);
  const int n = band_intervals(rotor_speed_rpm);
  const double step = n > 0 ? (hi - lo) / n : constraints.band_step_rpm;
  // the first sweep point at or above the overspeed (1e-9: one that lands on it is it)
  const double top = std::max(hi, constraints.overspeed_rpm);
  return {lo, lo + step * std::ceil((top - lo) / step - 1e-9), step};
}

namespace {

/// The yield stress of the first station's shell material (0: none known, a direct section).
double material_yield(const Design& d) {
  const auto& s = d.sections.front();
  return s.kind == section::SectionSpec::Kind::kNacaShell ? s.shell.material.yield_stress : 0.0;
}

/// A design's model and path.
struct Built {
  geometry::BladePathPtr path;
  beam::BeamModel model;
};

Built build(const Design& c) {
  geometry::BladePathPtr path = geometry::make_path(c.path);
  beam::BeamModel model =
      beam::build_beam_model(path, section::build_sections(c.sections, *path), c.beam);
  return {path, std::move(model)};
}

/// The largest static centrifugal axial stress at the hubs (elastic axis and trailing edge) at
/// rotor speed omega [Pa]. With `d` (a section derivative of the model, beam/model_derivative.hpp,
/// and `dt` its stations' derivatives) also its derivative in `dstress` [Pa per unit]: the static
/// solution's derivative and the stress recovery differentiated by hand, at the largest point
/// (the max is differentiated where it is attained).
double root_stress(const beam::BeamModel& model, double omega, const beam::StiffnessTerms& terms,
                   const beam::ModelDerivative* d = nullptr,
                   const section::SectionTable* dt = nullptr, double* dstress = nullptr) {
  const beam::StaticSolution st = beam::solve_static(model, omega, terms);
  beam::StaticSolution dst;
  if (d != nullptr) dst = beam::static_solution_derivative(model, *d, omega, terms, st);
  double smax = 0.0, dsmax = 0.0;
  for (int node : {0, model.elements()}) {
    const double s = model.s_node[static_cast<std::size_t>(node)];
    const auto p = model.section_at(s);
    const double tau = st.yF(6 * node + beam::kTau);
    const double m1 = st.yF(6 * node + beam::kM1);
    for (bool te : {false, true}) {
      const double xx = te ? p.x_te : 0.0;
      // y = 0: no flatwise term (M2 drops out)
      const double sigma = beam::axial_stress(p, tau, m1, 0.0, xx, 0.0);
      if (std::abs(sigma) <= smax) continue;
      smax = std::abs(sigma);
      if (d == nullptr) continue;
      // sigma = E (tau / EA + (x - e) (M1 - e tau) / EI_edge), e = b x_n (beam::axial_strain)
      const section::SectionProperties dp = dt->at(s / model.length());
      const double dtau = dst.yF(6 * node + beam::kTau);
      const double dm1 = dst.yF(6 * node + beam::kM1);
      const double dx = te ? dp.x_te : 0.0;
      const double e = p.semichord() * p.x_n;
      const double de = 0.5 * (dp.chord * p.x_n + p.chord * dp.x_n);
      const double k1 = (m1 - e * tau) / p.EI_edge;
      const double dk1 = (dm1 - de * tau - e * dtau) / p.EI_edge - k1 * dp.EI_edge / p.EI_edge;
      const double eps = tau / p.EA + (xx - e) * k1;
      const double deps =
          dtau / p.EA - tau * dp.EA / (p.EA * p.EA) + (dx - de) * k1 + (xx - e) * dk1;
      const double dsigma = dp.youngs_modulus * eps + p.youngs_modulus * deps;
      dsmax = sigma < 0.0 ? -dsigma : dsigma;
    }
  }
  if (dstress != nullptr) *dstress = dsmax;
  return smax;
}

/// d omega / dx_i [rad/s per unit] of the solve's modes at rotor speed omega, one vector per mode,
/// from the system at x and the systems' derivatives dsys[i].
/// With domega_dx (the speed's own derivatives d Omega / dx_i [rad/s per unit], empty or all
/// zero: no variable moves this speed) each total derivative adds the speed's share,
/// (d omega / d Omega) (d Omega / dx_i), d omega / d Omega from the exact pencil derivative in
/// Omega (modal::pencil_rotor_speed_derivative).
std::vector<std::vector<double>> mode_gradients(const beam::MixedSystem& sys,
                                                const std::vector<beam::MixedSystem>& dsys,
                                                double omega, const modal::ModalSettings& ms,
                                                const std::vector<modal::Mode>& modes,
                                                std::vector<std::vector<double>>* dgrowth,
                                                const std::vector<double>& domega_dx = {}) {
  const modal::EigenSensitivity sens(modal::pencil(sys, omega, ms), modes);
  std::vector<std::vector<double>> out(modes.size(), std::vector<double>(dsys.size(), 0.0));
  if (dgrowth) dgrowth->assign(modes.size(), std::vector<double>(dsys.size(), 0.0));
  for (std::size_t i = 0; i < dsys.size(); ++i) {
    const std::vector<modal::ModeSensitivity> d =
        sens.derivative(modal::pencil(dsys[i], omega, ms));
    for (std::size_t k = 0; k < modes.size(); ++k) {
      out[k][i] = d[k].domega;
      if (dgrowth) (*dgrowth)[k][i] = d[k].dlambda.real();
    }
  }
  if (std::any_of(domega_dx.begin(), domega_dx.end(), [](double v) { return v != 0.0; })) {
    const std::vector<modal::ModeSensitivity> d =
        sens.derivative(modal::pencil_rotor_speed_derivative(sys, omega, ms));
    for (std::size_t i = 0; i < dsys.size(); ++i) {
      for (std::size_t k = 0; k < modes.size(); ++k) {
        out[k][i] += d[k].domega * domega_dx[i];
        if (dgrowth) (*dgrowth)[k][i] += d[k].dlambda.real() * domega_dx[i];
      }
    }
  }
  return out;
}

/// Whether a rotor mode of label `label` (modal::label_rotor_mode) is of a family in `f`; a label
/// of no family ("none": a mode without kinetic energy) is constrained.
bool listed_family(const std::string& label, const RotorModeFamilies& f) {
  const auto starts = [&label](const char* p) { return label.rfind(p, 0) == 0; };
  if (starts("blade")) return f.blade;
  if (starts("tower")) return f.tower;
  if (starts("rotor torsion")) return f.drive_train;
  return true;
}

/// Index of the mode nearest in frequency to omega.
std::size_t nearest_mode(const std::vector<modal::Mode>& modes, double omega) {
  std::size_t b = 0;
  for (std::size_t k = 1; k < modes.size(); ++k) {
    if (std::abs(modes[k].omega - omega) < std::abs(modes[b].omega - omega)) b = k;
  }
  return b;
}

}  // namespace

Evaluation Problem::evaluate(const std::vector<double>& x, int combination, bool gradient) const {
  Evaluation e;
  e.x = x;
  e.combination = combination;
  e.g.assign(constraint_names().size(), 0.0);
  try {
    const Design c = design(x, combination);
    const Built b = build(c);
    const geometry::BladePathPtr& path = b.path;
    const beam::BeamModel& model = b.model;
    e.mass = c.blades * model.blade_mass;
    e.swept_area = path->swept_area();
    // a tower: the candidate's blades on the config's column, guys, drive train and joints
    std::unique_ptr<beam::RotorModel> rotor;
    if (c.rotor.enabled) {
      if (gradient) {
        throw std::logic_error(
            "optimize: gradients asked with rotor.tower (the Problem refuses "
            "gradient methods there)");
      }
      beam::RotorOptions ro = c.rotor;
      ro.blades = c.blades;
      rotor = std::make_unique<beam::RotorModel>(beam::build_rotor_model(model, ro));
      e.column_mass = rotor->column_mass;
      e.mass += e.column_mass;
    }
    const auto [lo, hi] = band(c.rotor_speed_rpm);
    const double top = std::max(hi, constraints.overspeed_rpm);
    const std::size_t nv = variables.size();
    // gradients: the rebuilt designs' systems, masses, areas and root stresses at x +- h e_i
    std::vector<beam::MixedSystem> dsys;
    std::vector<double> dmass(nv, 0.0), darea(nv, 0.0), dstress(nv, 0.0);
    // the band's ends and the highest speed as the variables move them (a rotor-speed variable
    // with the band following it) [rpm per unit]
    std::vector<double> dlo(nv, 0.0), dhi(nv, 0.0), dtop(nv, 0.0);
    beam::MixedSystem sys;
    if (gradient) {
      sys = beam::full_system(model);
      const double om_top = core::rpm_to_rad_s(top);
      for (std::size_t i = 0; i < nv; ++i) {
        const double h = kGradientStep * (variables[i].upper - variables[i].lower);
        std::vector<double> xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        const double w = 0.5 / h;
        const std::string what = "gradient of " + variables[i].key;
        if (variables[i].key.rfind("section.", 0) == 0) {
          // a section variable: only the section constants rebuilt, the model's derivative exact
          // (beam/model_derivative.hpp); the path, so the swept area, does not move. A variable
          // that moves a station (stations[i].z_m) takes the rebuilt models below.
          const section::SectionTable tp =
              section::build_sections(design(xp, combination).sections, *path);
          const section::SectionTable tm =
              section::build_sections(design(xm, combination).sections, *path);
          if (beam::same_stations(tp, model.sections) && beam::same_stations(tm, model.sections)) {
            const section::SectionTable dt =
                beam::difference_of_sections({w, -w}, {&tp, &tm}, what);
            const beam::ModelDerivative dd = beam::section_derivative(model, dt);
            dsys.push_back(beam::derivative_system(model, dd));
            dmass[i] = c.blades * dd.blade_mass;
            (void)root_stress(model, om_top, c.modal.terms, &dd, &dt, &dstress[i]);
            continue;
          }
        }
        const Design cp = design(xp, combination), cm = design(xm, combination);
        const Built bp = build(cp);
        const Built bm = build(cm);
        const beam::MixedSystem sp = beam::full_system(bp.model);
        const beam::MixedSystem sm = beam::full_system(bm.model);
        dsys.push_back(modal::difference_of_systems({w, -w}, {&sp, &sm}, sys, what));
        dmass[i] = c.blades * (bp.model.blade_mass - bm.model.blade_mass) * w;
        darea[i] = (bp.path->swept_area() - bm.path->swept_area()) * w;
        // band(), max() and the speed's setter are linear where they matter: these differences
        // are exact
        const auto [lo_p, hi_p] = band(cp.rotor_speed_rpm);
        const auto [lo_m, hi_m] = band(cm.rotor_speed_rpm);
        const double top_p = std::max(hi_p, constraints.overspeed_rpm);
        const double top_m = std::max(hi_m, constraints.overspeed_rpm);
        dlo[i] = (lo_p - lo_m) * w;
        dhi[i] = (hi_p - hi_m) * w;
        dtop[i] = (top_p - top_m) * w;
        dstress[i] = (root_stress(bp.model, core::rpm_to_rad_s(top_p), c.modal.terms) -
                      root_stress(bm.model, core::rpm_to_rad_s(top_m), c.modal.terms)) *
                     w;
      }
    }
    modal::CampbellSettings cs;
    const std::vector<double> band_rpm = band_speeds(c.rotor_speed_rpm);
    // d rpm_j / dx_i of each band speed: rpm_j = lo + (hi - lo) j / N with N fixed [rpm per unit]
    std::vector<std::vector<double>> drpm(band_rpm.size(), std::vector<double>(nv, 0.0));
    for (std::size_t j = 0; j < band_rpm.size(); ++j) {
      const double t = band_rpm.size() > 1
                           ? static_cast<double>(j) / static_cast<double>(band_rpm.size() - 1)
                           : 0.0;
      for (std::size_t i = 0; i < nv; ++i)
        drpm[j][i] = dlo[i] + t * (dhi[i] - dlo[i]);
    }
    auto rad_per_rpm = [](std::vector<double> v) {
      for (double& vi : v)
        vi = core::rpm_to_rad_s(vi);
      return v;
    };
    for (double rpm : band_rpm)
      cs.rotor_speeds.push_back(core::rpm_to_rad_s(rpm));
    cs.modal = c.modal;
    cs.modal.modes = constraints.modes;
    cs.extra_modes = 2;
    cs.keep_modes = gradient;  // the gradients need each band speed's modes, shapes included
    const modal::CampbellResult cr =
        rotor ? modal::rotor_campbell_sweep(*rotor, cs) : modal::campbell_sweep(model, cs);
    // with a tower: the tracked modes of a constrained family somewhere in the band
    std::vector<char> constrained(cr.tracked.size(), 1);
    if (rotor && !constraints.rotor_modes.all()) {
      for (std::size_t m = 0; m < cr.tracked.size(); ++m) {
        const auto& labels = cr.tracked[m].label;
        constrained[m] = std::any_of(labels.begin(), labels.end(), [this](const std::string& l) {
          return listed_family(l, constraints.rotor_modes);
        });
      }
    }
    // d omega / dx of each tracked mode at each band speed: domega[m][j][i]
    std::vector<std::vector<std::vector<double>>> domega;
    if (gradient) {
      modal::ModalSettings ms = c.modal;
      ms.modes = constraints.modes + cs.extra_modes;
      domega.assign(cr.tracked.size(), std::vector<std::vector<double>>(band_rpm.size()));
      for (std::size_t j = 0; j < band_rpm.size(); ++j) {
        const double om = cs.rotor_speeds[j];
        const modal::ModalResult& r = cr.modes[j];  // the sweep's solve at om, with ms's modes
        const auto dm = mode_gradients(sys, dsys, om, ms, r.modes, nullptr, rad_per_rpm(drpm[j]));
        for (std::size_t m = 0; m < cr.tracked.size(); ++m) {
          domega[m][j] = dm[nearest_mode(r.modes, cr.tracked[m].omega[j])];
        }
      }
    }
    auto zeros = [nv] { return std::vector<double>(nv, 0.0); };
    if (gradient) e.dg.assign(e.g.size(), zeros());
    std::vector<double> dmin_margin = zeros();
    // margins
    e.min_margin_percent = std::numeric_limits<double>::infinity();
    e.f1_min_hz = std::numeric_limits<double>::infinity();
    std::size_t j_f1 = 0;
    for (std::size_t j = 0; j < band_rpm.size(); ++j) {
      const double f = cr.tracked.front().omega[j] / core::two_pi;
      if (f < e.f1_min_hz) e.f1_min_hz = f, j_f1 = j;
    }
    const bool margin_constraint = constraint_enabled(0);
    std::size_t g0_pair = 0;
    if (constraints.harmonics > 0) {  // also for the min_margin objective without a constraint
      for (int m = 0; m < constraints.modes && m < static_cast<int>(cr.tracked.size()); ++m) {
        const auto& om = cr.tracked[static_cast<std::size_t>(m)].omega;
        for (int n = 1; n <= constraints.harmonics; ++n) {
          // r = f / (n Omega) - 1 over the band; its clearance from zero is r_min when the
          // mode stays above nP, -r_max when below, and negative (the depth of the crossing)
          // when it crosses: continuous in the design, unlike min |r|.
          double rmin = std::numeric_limits<double>::infinity(), rmax = -rmin;
          double rpm_min = 0.0, rpm_max = 0.0;
          std::size_t jmin = 0, jmax = 0;
          for (std::size_t j = 0; j < band_rpm.size(); ++j) {
            const double h = n * band_rpm[j] / 60.0;
            if (!(h > 0.0)) continue;
            const double r = om[j] / core::two_pi / h - 1.0;
            if (r < rmin) rmin = r, rpm_min = band_rpm[j], jmin = j;
            if (r > rmax) rmax = r, rpm_max = band_rpm[j], jmax = j;
          }
          if (!std::isfinite(rmin)) continue;
          const double clearance = 100.0 * std::max(rmin, -rmax);
          if (constrained[static_cast<std::size_t>(m)] == 0) {  // a family not listed: met
            if (margin_constraint) {
              e.margin_g.push_back(-1.0);
              if (gradient) e.dmargin_g.push_back(zeros());
            }
            continue;
          }
          std::vector<double> dclearance = zeros();
          if (gradient) {
            // r = omega / (2 pi h) - 1, h = n rpm_j / 60 at the extreme's band speed j: d r / dx
            // = (d omega / dx) / (2 pi h) - omega / (2 pi h^2) (n / 60) d rpm_j / dx, d omega / dx
            // the total derivative (the speed's share in it where a variable moves the band)
            const bool above = rmin >= -rmax;
            const std::size_t j = above ? jmin : jmax;
            const double h = n * band_rpm[j] / 60.0;
            for (std::size_t i = 0; i < nv; ++i) {
              const double dr = domega[static_cast<std::size_t>(m)][j][i] / core::two_pi / h -
                                om[j] / core::two_pi / (h * h) * (n / 60.0) * drpm[j][i];
              dclearance[i] = 100.0 * (above ? dr : -dr);
            }
          }
          if (margin_constraint) {
            e.margin_g.push_back((constraints.margin_percent - clearance) /
                                 constraints.margin_percent);
            if (gradient) {
              std::vector<double> d = zeros();
              for (std::size_t i = 0; i < nv; ++i)
                d[i] = -dclearance[i] / constraints.margin_percent;
              e.dmargin_g.push_back(d);
            }
          }
          if (clearance < e.min_margin_percent) {
            e.min_margin_percent = clearance;
            e.margin_mode = m + 1;
            e.margin_harmonic = n;
            e.margin_rpm = rmin >= -rmax ? rpm_min : rpm_max;
            if (rotor) {
              e.margin_label =
                  cr.tracked[static_cast<std::size_t>(m)].label[rmin >= -rmax ? jmin : jmax];
            }
            dmin_margin = dclearance;
            g0_pair = e.margin_g.empty() ? 0 : e.margin_g.size() - 1;
          }
        }
      }
      if (margin_constraint && rotor && !std::isfinite(e.min_margin_percent)) {
        e.g[0] = -1.0;  // none of the first k rotor modes is of a constrained family
      } else if (margin_constraint) {
        e.g[0] = (constraints.margin_percent - e.min_margin_percent) / constraints.margin_percent;
        if (gradient && !e.dmargin_g.empty()) e.dg[0] = e.dmargin_g[g0_pair];
      }
    }
    if (!std::isfinite(e.min_margin_percent)) e.min_margin_percent = 0.0;
    if (constraints.min_first_frequency_hz > 0.0) {
      e.g[1] = 1.0 - e.f1_min_hz / constraints.min_first_frequency_hz;
      if (gradient) {
        for (std::size_t i = 0; i < nv; ++i) {
          e.dg[1][i] = -domega.front()[j_f1][i] / core::two_pi / constraints.min_first_frequency_hz;
        }
      }
    }
    if (constraints.overspeed_rpm > 0.0) {
      // "up to the overspeed": the lowest first frequency at four speeds from the band's top to
      // the overspeed (the solver keeps a divergent mode's real eigenvalue)
      modal::ModalSettings ms = c.modal;
      ms.modes = 1;
      std::unique_ptr<modal::SparseModalSolver> blade_solver;
      std::unique_ptr<modal::RotorModalSolver> rotor_solver;
      if (rotor) {
        rotor_solver = std::make_unique<modal::RotorModalSolver>(*rotor);
      } else {
        blade_solver = std::make_unique<modal::SparseModalSolver>(model);
      }
      e.f1_overspeed_hz = std::numeric_limits<double>::infinity();
      std::vector<double> df_os = zeros();
      for (int k = 1; k <= 4; ++k) {
        const double rpm = hi + 0.25 * k * (top - hi);
        std::vector<double> drpm_k(nv);
        for (std::size_t i = 0; i < nv; ++i)
          drpm_k[i] = dhi[i] + 0.25 * k * (dtop[i] - dhi[i]);
        const double om = core::rpm_to_rad_s(rpm);
        const modal::ModalResult r =
            rotor_solver ? rotor_solver->solve(om, ms) : blade_solver->solve(om, ms);
        if (r.modes.empty())
          throw core::NumericalError("no first mode at " + format_number(rpm) + " rpm");
        // signed, so that the constraint is continuous through divergence: the frequency, or
        // minus the growth rate of a divergent (real, positive) eigenvalue
        const modal::Mode& m1 = r.modes.front();
        const bool oscillates = m1.omega > 1e-9 * std::abs(m1.lambda);
        const double f = oscillates ? m1.omega : -m1.lambda.real();
        if (f / core::two_pi < e.f1_overspeed_hz) {
          e.f1_overspeed_hz = f / core::two_pi;
          if (gradient) {
            std::vector<std::vector<double>> dgrowth;
            const auto dm = mode_gradients(sys, dsys, core::rpm_to_rad_s(rpm), ms, r.modes,
                                           &dgrowth, rad_per_rpm(drpm_k));
            for (std::size_t i = 0; i < nv; ++i)
              df_os[i] = (oscillates ? dm[0][i] : -dgrowth[0][i]) / core::two_pi;
          }
        }
      }
      const double f1_lo = cr.tracked.front().omega.front() / core::two_pi;
      e.g[2] = 1e-3 - e.f1_overspeed_hz / f1_lo;
      if (gradient) {
        for (std::size_t i = 0; i < nv; ++i) {
          const double df1 = domega.front().front()[i] / core::two_pi;
          e.dg[2][i] = -(df_os[i] * f1_lo - e.f1_overspeed_hz * df1) / (f1_lo * f1_lo);
        }
      }
    }
    {  // the root stress is always reported (verify prints it beside the vibratory stress)
      const double smax = root_stress(model, core::rpm_to_rad_s(top), c.modal.terms);
      e.root_stress_pa = smax;
      e.allowable_pa = constraints.allowable_stress_pa > 0.0 ? constraints.allowable_stress_pa
                                                             : material_yield(c);
      if (constraints.safety_factor > 0.0) {
        e.g[3] = constraints.safety_factor * smax / e.allowable_pa - 1.0;
        if (gradient) {
          for (std::size_t i = 0; i < nv; ++i)
            e.dg[3][i] = constraints.safety_factor * dstress[i] / e.allowable_pa;
        }
      }
    }
    if (gradient) {
      std::vector<double> d = zeros();
      for (std::size_t i = 0; i < nv; ++i) {
        switch (objective) {
          case Objective::kMass:
            d[i] = dmass[i];
            break;
          case Objective::kMassPerSweptArea:
            d[i] = (dmass[i] * e.swept_area - e.mass * darea[i]) / (e.swept_area * e.swept_area);
            break;
          case Objective::kMinMargin:
            d[i] = -dmin_margin[i];
            break;
          case Objective::kWeighted:
            d[i] = weight_mass * dmass[i] / objective_reference -
                   weight_margin * dmin_margin[i] / 100.0;
            break;
        }
        if (objective != Objective::kWeighted) d[i] /= std::abs(objective_reference);
      }
      e.dscaled = d;
      e.has_gradient = true;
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
  } catch (const core::Error& ex) {  // InputError: not buildable; NumericalError: not solved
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
  nlohmann::json j = {
      {"objective", objective_name(objective)},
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
  if (whole_rotor()) {  // only then (the blade-only summaries keep their keys)
    nlohmann::json families = nlohmann::json::array();
    if (k.rotor_modes.blade) families.push_back("blade");
    if (k.rotor_modes.tower) families.push_back("tower");
    if (k.rotor_modes.drive_train) families.push_back("drive_train");
    j["constraints"]["rotor_modes"] = families;
  }
  return j;
}

}  // namespace vawt::optimize
