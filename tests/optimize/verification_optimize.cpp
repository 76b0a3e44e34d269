// vawt-optimize's search against answers known without it:
//   - a straight clamped-clamped blade at rest whose first (flatwise) frequency must reach a
//     target: the lightest wall thickness is the one where the Euler-Bernoulli closed form
//     f_1 = (beta_1 L)^2 / (2 pi L^2) sqrt(EI_flat / m), beta_1 L = 4.730040745 (Blevins,
//     Formulas for Natural Frequency and Mode Shape, Table 8-1), meets the target, with EI_flat
//     and m from the section calculator (a non-structural mass makes f_1 rise with the wall);
//   - a rotating blade whose margin from 2P must be active at the optimum: the optimum wall is
//     the root of clearance(t) = required margin, found by bisection on the problem's own
//     evaluation (a check of the search, not of the modal engine);
//   - the best design written as a config and re-read from that file meets every constraint
//     when analysed by the modal engine directly;
//   - same seed, same search; an impossible problem reports the least-violating design;
//   - with rotor.tower (the whole rotor): a rigid column gives the blade-only evaluation, and a
//     tower mode on a harmonic fails the margin computed by hand from the rotor Campbell sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "beam/beam_model.hpp"
#include "beam/rotor_model.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "drivers/optimize_study.hpp"
#include "geometry/blade_path.hpp"
#include "io/config.hpp"
#include "io/problem_config.hpp"
#include "modal/campbell.hpp"
#include "modal/rotor_modes.hpp"
#include "optimize/problem.hpp"
#include "optimize/search.hpp"
#include "section/spec.hpp"
#include "test_util.hpp"

using namespace vawt;
namespace fs = std::filesystem;

namespace {

constexpr double kL = 12.0;
constexpr double kBeta1L = 4.730040745;

/// A straight clamped blade with a 6063-T6 NACA 0015 shell and 8 kg/m of non-structural mass.
/// Overrides make it the closed form's beam while EI_flat and m still follow the wall: the mass
/// offset zero (flatwise bending uncoupled from torsion), the flatwise shear stiffness huge and
/// lambda = 1 - 1e-9 (no flatwise rotary inertia). The shell's own GA_flat (3e6 N) would lower
/// f_1 by (beta L)^2 EI / (2 GA L^2) ~ 0.5 %, which the flat f_1(t) near its top turns into ~4 %
/// on the wall.
std::string blade_yaml(double rpm, const std::string& optimize) {
  return "name: clamped\n"
         "rotor: {blades: 3, rotor_speed_rpm: " +
         std::to_string(rpm) +
         "}\n"
         "geometry: {type: straight, radius_m: 3.0, height_m: 12.0}\n"
         "section:\n"
         "  type: naca_shell\n"
         "  chord_m: 0.5\n"
         "  thickness_ratio: 0.15\n"
         "  wall_thickness_m: 0.004\n"
         "  material: aluminium-6063-t6\n"
         "  nonstructural_mass_kg_m: 8.0\n"
         "  overrides: {mass_offset_xalpha: 0.0, GA_flatwise_n: 1.0e14, lambda: 0.999999999}\n"
         "structure: {mesh_elements: 40}\n"
         "modal: {modes: 4, rpm_min: 0, rpm_max: 60, rpm_step: 5}\n" +
         optimize;
}

/// Writes a config into the test's working directory (its build folder, not a shared /tmp:
/// suites of several builds may run at once) and returns its path.
std::string write_config(const std::string& name, const std::string& text) {
  const fs::path dir = fs::current_path() / "vawt_test_optimize";
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

section::SectionProperties section_with_wall(double t,
                                             const std::string& material = "aluminium-6063-t6") {
  std::string y = blade_yaml(0.0, "");
  const std::string mat = "material: aluminium-6063-t6";
  y.replace(y.find(mat), mat.size(), "material: " + material);
  const std::string key = "wall_thickness_m: 0.004";
  std::ostringstream value;
  value << std::setprecision(17) << t;
  y.replace(y.find(key), key.size(), "wall_thickness_m: " + value.str());
  return io::load_case_from_string(y, "clamped.yaml").sections.at(0.0);
}

double euler_bernoulli_f1(double t, const std::string& material = "aluminium-6063-t6") {
  const section::SectionProperties p = section_with_wall(t, material);
  return kBeta1L * kBeta1L / (core::two_pi * kL * kL) * std::sqrt(p.EI_flat / p.mass);
}

/// Bisection for g(t) = 0 on [a, b], g(a) < 0 < g(b) (or the reverse).
template <class F>
double bisect(F g, double a, double b) {
  double ga = g(a);
  for (int i = 0; i < 40; ++i) {  // bracket 5 mm / 2^40: below 1e-14 relative
    const double m = 0.5 * (a + b);
    const double gm = g(m);
    if ((gm < 0.0) == (ga < 0.0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// The bounds keep to walls where f_1 rises with the wall: past ~8 mm the profile's outer surface,
// fixed, makes EI_flat grow more slowly than the mass and f_1 falls again.
const char* kTargetSection =
    "optimize:\n"
    "  objective: mass\n"
    "  variables: {section.wall_thickness_m: [0.002, 0.007]}\n"
    "  constraints: {modes: 1, harmonics: 0, band_rpm: [0, 0], min_first_frequency_hz: 2.5}\n";

struct Algorithms {
  const char* global;
  const char* local;
};
void PrintTo(const Algorithms& a, std::ostream* os) {
  *os << a.global << "+" << a.local;
}

class TargetFrequency : public ::testing::TestWithParam<Algorithms> {};

TEST_P(TargetFrequency, OptimumWallMatchesEulerBernoulli) {
  const double target = 2.5;
  // the closed form's optimum: the wall at which f_1(t) = target
  const double t_exact =
      bisect([&](double t) { return euler_bernoulli_f1(t) - target; }, 0.002, 0.007);
  const std::string cfg = write_config(
      std::string("target_") + GetParam().global + "_" + GetParam().local,
      blade_yaml(0.0, std::string(kTargetSection) + "  search: {global: " + GetParam().global +
                          ", local: " + GetParam().local + ", max_evals: 120, xtol: 1e-8}\n"));
  optimize::Problem p = drivers::load_design_search(cfg).problem;
  const optimize::SearchResult r = optimize::run_search(p, nullptr, nullptr);
  ASSERT_TRUE(r.feasible);
  const optimize::Evaluation& best = r.best_evaluation();
  // 0.5 %: the tolerance. What remains besides the search's own convergence is the
  // mixed FEM's discretization (O(h^4), ~1e-6 at 40 elements) and the shear and rotary-inertia
  // corrections the closed form leaves out, (beta L)^2 r^2 / L^2 ~ 1e-4 for r ~ 3 cm.
  EXPECT_REL_NEAR(best.x[0], t_exact, 0.005, "issue 5's tolerance on the optimum wall");
  // and the frequency constraint is active there (the mass grows with the wall)
  EXPECT_NEAR(best.f1_min_hz, target, 2e-3 * target);
  EXPECT_LT(best.x[0], 0.007);
  EXPECT_GT(best.x[0], 0.002);
  std::cout << "optimum wall " << best.x[0] * 1e3 << " mm vs closed form " << t_exact * 1e3
            << " mm (" << r.history.size() << " evaluations)\n";
}

INSTANTIATE_TEST_SUITE_P(
    Algorithms, TargetFrequency,
    ::testing::Values(Algorithms{"none", "cobyla"}, Algorithms{"direct-l", "cobyla"},
                      Algorithms{"crs2", "bobyqa"}, Algorithms{"isres", "cobyla"},
                      Algorithms{"none", "slsqp"}, Algorithms{"none", "mma"},
                      Algorithms{"multistart", "ccsaq"}, Algorithms{"mlsl", "slsqp"}),
    [](const auto& param_info) {
      std::string n = std::string(param_info.param.global) + "_" + param_info.param.local;
      for (char& c : n) {
        if (c == '-') c = '_';
      }
      return n;
    });

TEST(Choices, EachMaterialSearchedTheLightestChosen) {
  // Per material the lightest wall reaching 2.5 Hz from the closed form; the search must pick
  // the material whose closed-form optimum is lightest, with its wall. Over the 2-7 mm walls
  // f_1 spans 2.13-2.60 Hz in 6063-T6 (optimum inside), 2.72-2.90 Hz in steel (optimum at the
  // 2 mm bound, heavier) and 1.42-1.83 Hz in glass-epoxy (E / rho 14e6 m^2/s^2 against 25e6
  // for the metals: infeasible).
  const std::vector<std::string> materials = {"aluminium-6063-t6", "steel", "glass-epoxy"};
  std::string best_material;
  double best_mass = std::numeric_limits<double>::infinity(), best_t = 0.0;
  for (const std::string& m : materials) {
    const auto g = [&](double t) { return euler_bernoulli_f1(t, m) - 2.5; };
    if (g(0.007) < 0.0) continue;  // not even the thickest wall reaches the target
    // the thinnest wall that does (the lower bound if that already does)
    const double t = g(0.002) >= 0.0 ? 0.002 : bisect(g, 0.002, 0.007);
    const double mass = 3.0 * kL * section_with_wall(t, m).mass;
    if (mass < best_mass) best_material = m, best_mass = mass, best_t = t;
  }
  ASSERT_FALSE(best_material.empty());
  std::cout << "closed form: " << best_material << ", wall " << best_t * 1e3 << " mm, " << best_mass
            << " kg\n";
  const std::string cfg = write_config(
      "choices", blade_yaml(0.0, std::string(kTargetSection) +
                                     "  choices: {section.material: [aluminium-6063-t6, steel, "
                                     "glass-epoxy]}\n"
                                     "  search: {global: none, local: cobyla, max_evals: 150, "
                                     "xtol: 1e-8}\n"));
  optimize::Problem p = drivers::load_design_search(cfg).problem;
  ASSERT_EQ(p.combinations().size(), 3u);
  const optimize::SearchResult r = optimize::run_search(p, nullptr, nullptr);
  ASSERT_TRUE(r.feasible);
  const optimize::Evaluation& best = r.best_evaluation();
  EXPECT_EQ(p.combination_values(best.combination)[0], best_material);
  EXPECT_REL_NEAR(best.x[0], best_t, 0.005, "issue 5's tolerance on the optimum wall");
  EXPECT_REL_NEAR(best.mass, best_mass, 0.005, "follows from the wall");
  // every combination was searched
  std::vector<int> seen(3, 0);
  for (const auto& e : r.history)
    seen[static_cast<std::size_t>(e.combination)] = 1;
  EXPECT_EQ(seen, std::vector<int>({1, 1, 1}));
}

TEST(OverspeedConstraint, DivergenceSpeedMeetsTheOverspeed) {
  // On the straight blade the flatwise direction is radial, and the centrifugal field softens
  // it by m Omega^2 without changing its mode shape: omega^2 = omega_0^2 - Omega^2 (the Coriolis
  // coupling with the much stiffer edgewise motion vanishes at zero frequency), so the first mode
  // diverges at Omega = omega_0. The lightest wall that does not diverge below 140 rpm has
  // f_0 = 140 / 60 Hz by the Euler-Bernoulli closed form.
  const double f_target = 140.0 / 60.0;
  const double t_exact =
      bisect([&](double t) { return euler_bernoulli_f1(t) - f_target; }, 0.002, 0.007);
  const std::string cfg = write_config(
      "overspeed", blade_yaml(0.0,
                              "optimize:\n"
                              "  objective: mass\n"
                              "  variables: {section.wall_thickness_m: [0.002, 0.007]}\n"
                              "  constraints: {modes: 1, harmonics: 0, band_rpm: [0, 0], "
                              "overspeed_rpm: 140}\n"
                              "  search: {global: none, local: cobyla, max_evals: 100, "
                              "xtol: 1e-10}\n"));
  optimize::Problem p = drivers::load_design_search(cfg).problem;
  const optimize::SearchResult r = optimize::run_search(p, nullptr, nullptr);
  ASSERT_TRUE(r.feasible);
  const optimize::Evaluation& best = r.best_evaluation();
  std::cout << "wall " << best.x[0] * 1e3 << " mm vs closed form " << t_exact * 1e3
            << " mm; f1 at 140 rpm " << best.f1_overspeed_hz << " Hz\n";
  // 0.5 %: as for the target-frequency test (the constraint's floor, f_1(140 rpm) >= 1e-3 f_1(0),
  // moves f_0 by ~ (1e-3)^2 / 2 relative: nothing at this tolerance). Measured: 1.4e-5.
  EXPECT_REL_NEAR(best.x[0], t_exact, 0.005, "issue 5's tolerance on the optimum wall");
  // just thinner diverges: the constraint is what sets the wall
  EXPECT_GT(p.evaluate({0.99 * best.x[0]}, 0).g[2], 0.0);
}

/// At 55-65 rpm the blade's first (flatwise) mode sits just above 2P; a thin wall (more of the
/// mass non-structural) brings it down onto 2P, so the lightest blade is the one whose margin
/// from 2P is exactly the required 4 % (the most the 7 mm upper bound gives is 4.8 %).
drivers::DesignSearch margin_search(const std::string& name, const std::string& search,
                                    double margin = 4.0) {
  return drivers::load_design_search(write_config(
      name, blade_yaml(60.0,
                       "optimize:\n"
                       "  objective: mass\n"
                       "  variables: {section.wall_thickness_m: [0.002, 0.007]}\n"
                       "  constraints: {modes: 1, harmonics: 6, margin_percent: " +
                           std::to_string(margin) +
                           ", band_rpm: [55, 65], overspeed_rpm: 80, safety_factor: 2}\n"
                           "  search: {" +
                           search + "}\n")));
}

optimize::Problem margin_problem(const std::string& name, const std::string& search,
                                 double margin = 4.0) {
  return margin_search(name, search, margin).problem;
}

TEST(MarginConstraint, ActiveAtTheOptimum) {
  optimize::Problem p = margin_problem("margin",
                                       "global: direct-l, local: cobyla, max_evals: 100, "
                                       "xtol: 1e-8");
  const optimize::SearchResult r = optimize::run_search(p, nullptr, nullptr);
  ASSERT_TRUE(r.feasible);
  const optimize::Evaluation& best = r.best_evaluation();
  // the lower bound is infeasible, so the margin is what limits the design
  const optimize::Evaluation lo = p.evaluate({0.002}, 0);
  ASSERT_LT(lo.min_margin_percent, 4.0);
  EXPECT_EQ(best.margin_harmonic, 2);
  EXPECT_NEAR(best.min_margin_percent, 4.0, 1e-4) << "margin not active at the optimum";
  // the root of clearance(t) = 4 %, by bisection on the same evaluation
  const double t_root =
      bisect([&](double t) { return p.evaluate({t}, 0).min_margin_percent - 4.0; }, 0.002, 0.007);
  // 1e-4: COBYLA stops on xtol 1e-8 of the scaled variable; the margin's slope is smooth here
  EXPECT_REL_NEAR(best.x[0], t_root, 1e-4, "search converged onto the active margin");
}

TEST(MarginConstraint, BestDesignReanalysedFromItsConfigMeetsEveryConstraint) {
  drivers::DesignSearch ds =
      margin_search("reanalysis", "global: none, local: cobyla, max_evals: 60");
  const optimize::SearchResult r = optimize::run_search(ds.problem, nullptr, nullptr);
  ASSERT_TRUE(r.feasible);
  const optimize::Evaluation& best = r.best_evaluation();
  const std::string path = write_config("reanalysis-best", ds.best_yaml(best));
  // from the written file, with the modal engine alone
  const io::Case c = io::load_case(path);
  EXPECT_NEAR(c.sections.at(0.0).mass, section_with_wall(best.x[0]).mass, 1e-9);
  const beam::BeamModel model = beam::build_beam_model(c.path, c.sections, c.beam);
  modal::CampbellSettings cs;
  cs = c.modal.campbell();
  const std::vector<double> rpm = c.modal.rpm_speeds();
  ASSERT_EQ(c.modal.rpm_min, 55.0);  // the band ...
  ASSERT_EQ(c.modal.rpm_max, 80.0);  // ... and the overspeed
  const modal::CampbellResult cr = modal::campbell_sweep(model, cs);
  double min_margin = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < rpm.size(); ++j) {
    const double f1 = cr.tracked.front().omega[j] / core::two_pi;
    EXPECT_GT(f1, 0.1) << "first frequency gone at " << rpm[j] << " rpm";
    if (rpm[j] > 65.0) continue;
    for (int n = 1; n <= 6; ++n) {
      min_margin = std::min(min_margin, 100.0 * std::abs(f1 / (n * rpm[j] / 60.0) - 1.0));
    }
  }
  // 1e-6 %: the constraint tolerance COBYLA works to (1e-9 on g = (4 - c) / 4)
  EXPECT_GE(min_margin, 4.0 - 1e-6);
  // root stress at the overspeed, static centrifugal solution
  const beam::StaticSolution st =
      beam::solve_static(model, core::rpm_to_rad_s(80.0), c.modal.modal.terms);
  double smax = 0.0;
  for (int node : {0, model.elements()}) {
    const auto sp = model.section_at(model.s_node[static_cast<std::size_t>(node)]);
    for (double x : {0.0, sp.x_te}) {
      smax = std::max(smax, std::abs(beam::axial_stress(sp, st.yF(6 * node + beam::kTau),
                                                        st.yF(6 * node + beam::kM1),
                                                        st.yF(6 * node + beam::kM2), x, 0.0)));
    }
  }
  EXPECT_GT(smax, 0.0);
  EXPECT_LE(2.0 * smax, 214e6) << "6063-T6 yield 214 MPa over a safety factor 2";
}

TEST(RotorSpeed, LargestMarginBetweenTwoHarmonicsIsOneOverTwoNPlusOne) {
  // The rotor speed as the variable, the band following it (band_percent 0: the speed alone),
  // the smallest margin of mode 1 from 1P..6P maximized, no constraints. Between nP and (n+1)P
  // the best speed puts the mode equally far from both, f / (n Omega) = 1 + m and
  // f / ((n+1) Omega) = 1 - m, so m = 1 / (2n + 1) whatever f is, at Omega = f (2n + 1) /
  // (2n (n+1)). With f_1 ~ 2.3 Hz the answer inside 45-70 rpm is n = 2: m = 20 % at ~57 rpm
  // (70 rpm is on 2P, 45 rpm 9 % above 3P).
  const std::string cfg = write_config(
      "rotor_speed", blade_yaml(60.0,
                                "optimize:\n"
                                "  objective: min_margin\n"
                                "  variables: {rotor.rotor_speed_rpm: [45, 70]}\n"
                                "  constraints: {modes: 1, harmonics: 6, margin_percent: 0, "
                                "band_percent: 0}\n"
                                "  search: {global: direct-l, local: cobyla, max_evals: 80}\n"));
  optimize::Problem p = drivers::load_design_search(cfg).problem;
  const optimize::SearchResult r = optimize::run_search(p, nullptr, nullptr);
  const optimize::Evaluation& best = r.best_evaluation();
  EXPECT_EQ(best.margin_rpm, best.x[0]);  // the band is the design's own speed
  // 1e-3 %: COBYLA on the kink of a max-min stops within its step tolerance (1e-6 of the range)
  EXPECT_NEAR(best.min_margin_percent, 100.0 / 5.0, 1e-3);
  EXPECT_REL_NEAR(best.x[0], 60.0 * best.f1_min_hz * 5.0 / 12.0, 1e-5,
                  "the speed of equal margins from 2P and 3P, for the blade's own f_1 there");
  // no better speed elsewhere: a scan of the same evaluation (0.5 rpm steps)
  for (int i = 0; i <= 50; ++i) {
    const double rpm = 45.0 + 0.5 * i;
    EXPECT_LE(p.evaluate({rpm}, 0).min_margin_percent, best.min_margin_percent + 1e-9) << rpm;
  }
}

TEST(Search, SameSeedSameHistoryOtherSeedOther) {
  const std::string search = "global: isres, local: none, max_evals: 40, seed: ";
  const auto run = [&](int seed) {
    optimize::Problem p =
        margin_problem("seed" + std::to_string(seed), search + std::to_string(seed));
    return optimize::run_search(p, nullptr, nullptr);
  };
  const optimize::SearchResult a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].x, b.history[i].x) << "evaluation " << i + 1;
    EXPECT_EQ(a.history[i].objective, b.history[i].objective);
  }
  EXPECT_EQ(a.best, b.best);
  // another seed explores other points (the first is the start design in both)
  int differ = 0;
  for (std::size_t i = 1; i < std::min(a.history.size(), c.history.size()); ++i) {
    differ += a.history[i].x != c.history[i].x ? 1 : 0;
  }
  EXPECT_GT(differ, 10);
}

TEST(Search, ImpossibleMarginReportsTheLeastViolatingDesign) {
  // 40 % from every harmonic 1P..6P over 55-65 rpm: no frequency is that far from all of them
  optimize::Problem p =
      margin_problem("impossible", "global: direct-l, local: cobyla, max_evals: 40", 40.0);
  const optimize::SearchResult r = optimize::run_search(p, nullptr, nullptr);
  EXPECT_FALSE(r.feasible);
  const optimize::Evaluation& best = r.best_evaluation();
  EXPECT_FALSE(best.feasible);
  for (const auto& e : r.history) {
    EXPECT_FALSE(e.feasible);
    EXPECT_GE(e.violation(), best.violation());
  }
  EXPECT_GT(best.g[0], 0.0);  // the margin is what fails
  EXPECT_LE(best.g[3], 0.0);  // the stress is met
}

TEST(Problem, BadOptimizeSectionsNameTheKey) {
  const auto expect_error = [](const std::string& opt, const std::string& key) {
    const std::string cfg = write_config("bad", blade_yaml(60.0, "optimize:\n" + opt));
    try {
      (void)drivers::load_design_search(cfg);
      ADD_FAILURE() << "accepted: " << opt;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expect_error("  variables: {section.wall_thickness_m: [0.01, 0.002]}\n",
               "optimize.variables.section.wall_thickness_m");
  expect_error("  variables: {section.no_such_key: [1, 2]}\n",
               "optimize.variables.section.no_such_key");
  expect_error("  variables: {section.chord_m: [0.4, 0.6]}\n  objective: lightest\n",
               "optimize.objective");
  expect_error("  variables: {section.chord_m: [0.4, 0.6]}\n  search: {global: simplex}\n",
               "optimize.search.global");
  expect_error("  variables: {section.chord_m: [0.4, 0.6]}\n  constraints: {modes: 0}\n",
               "optimize.constraints.modes");
  expect_error("  choices: {section.material: [aluminium-6063-t6, unobtainium]}\n",
               "section.material");
  expect_error("  objective: mass\n", "optimize.variables");
}

}  // namespace

// Issue 9: variables are accessors on the design's Params, not YAML edits.
TEST(Binding, VariablesSetTheDesignParamsAndTheBladeIsBuiltFromThem) {
  const drivers::DesignSearch ds = drivers::load_design_search(write_config(
      "binding", blade_yaml(60.0,
                            "optimize:\n"
                            "  variables: {section.wall_thickness_m: [0.002, 0.007], "
                            "geometry.radius_m: [2.0, 4.0], section.overrides.lambda: [0.5, 1.0], "
                            "rotor.rotor_speed_rpm: [40, 80]}\n"
                            "  choices: {rotor.blades: [2, 3], section.material: "
                            "[aluminium-6063-t6, steel]}\n")));
  const optimize::Problem& p = ds.problem;
  ASSERT_EQ(p.variables.size(), 4u);
  // start values are the config's
  EXPECT_EQ(p.start(), (std::vector<double>{0.004, 3.0, 0.999999999, 60.0}));
  const optimize::Design d = p.design({0.005, 2.5, 0.9, 70.0}, 3);  // blades 3, steel
  const auto& shell = d.sections.front().shell;
  EXPECT_EQ(shell.wall_thickness, 0.005);
  EXPECT_EQ(*d.sections.front().overrides.lambda, 0.9);
  const auto& straight = std::get<geometry::StraightSpec>(d.path);
  EXPECT_EQ(straight.radius_top, 2.5);  // radius_m sets both ends
  EXPECT_EQ(straight.radius_bottom, 2.5);
  EXPECT_EQ(d.rotor_speed_rpm, 70.0);
  EXPECT_EQ(d.blades, 3);
  EXPECT_EQ(shell.material.name, section::material_by_name("steel").name);
  // the base design is untouched
  EXPECT_EQ(p.base.sections.front().shell.wall_thickness, 0.004);
  // the design built from the Params is the one a config with those values gives
  const optimize::Evaluation e = p.evaluate({0.005, 2.5, 0.9, 70.0}, 3);
  ASSERT_TRUE(e.ok) << e.error;
  std::string y = blade_yaml(70.0, "");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"wall_thickness_m: 0.004", "wall_thickness_m: 0.005"},
           {"radius_m: 3.0", "radius_m: 2.5"},
           {"lambda: 0.999999999", "lambda: 0.9"},
           {"aluminium-6063-t6", "steel"}}) {
    y.replace(y.find(from), from.size(), to);
  }
  const io::Case c = io::load_case_from_string(y, "binding-check.yaml");
  const beam::BeamModel m = beam::build_beam_model(c.path, c.sections, c.beam);
  // same inputs, same arithmetic: the mass agrees to the last bit
  EXPECT_EQ(e.mass, c.blades * m.blade_mass);
  // and best.yaml, written by setting the same keys in the config's YAML, is that design
  const io::Case b = ds.best_case(e);
  const beam::BeamModel mb = beam::build_beam_model(b.path, b.sections, b.beam);
  EXPECT_EQ(e.mass, b.blades * mb.blade_mass);
  EXPECT_EQ(b.rotor_speed_rpm, 70.0);
}

TEST(Binding, KeysTheConfigDoesNotGiveAreRefused) {
  // radius_top_m is a field of the straight blade, but the config gives radius_m: best.yaml,
  // written by setting radius_top_m, would be read back with radius_m overriding it.
  const auto message = [](const std::string& opt) {
    try {
      (void)drivers::load_design_search(write_config("refused", blade_yaml(60.0, opt)));
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("optimize:\n  variables: {geometry.radius_top_m: [2, 4]}\n")
                .find("optimize.variables.geometry.radius_top_m"),
            std::string::npos);
  EXPECT_NE(message("optimize:\n  variables: {section.spar.wall_thickness_m: [0.002, 0.006]}\n")
                .find("optimize.variables.section.spar.wall_thickness_m"),
            std::string::npos);
  // switches present in the config are choices
  EXPECT_EQ(message("optimize:\n  choices: {structure.mesh_elements: [20, 40]}\n"), "");
  EXPECT_NE(message("optimize:\n  choices: {structure.mesh_elements: [20, 1]}\n")
                .find("optimize.choices.structure.mesh_elements"),
            std::string::npos);
  // a switch the config does not give is not a design key of this config
  EXPECT_NE(message("optimize:\n  choices: {structure.tension: [auto, static]}\n")
                .find("present in the config"),
            std::string::npos);
}

TEST(Binding, ABugInsideTheSearchStopsIt) {
  // NLopt's C++ wrapper turns an exception in the objective into a generic failure; the search
  // must not take that for the end of a stage.
  drivers::DesignSearch ds = drivers::load_design_search(
      write_config("bug", blade_yaml(60.0,
                                     "optimize:\n"
                                     "  variables: {section.wall_thickness_m: [0.002, 0.007]}\n"
                                     "  search: {global: none, local: cobyla, max_evals: 20}\n")));
  optimize::Problem& p = ds.problem;
  const auto set = p.variables[0].set;
  p.variables[0].set = [set](optimize::Design& d, double v) {
    if (v != 0.004) throw std::logic_error("bug away from the start");
    set(d, v);
  };
  EXPECT_THROW((void)optimize::run_search(p, nullptr, nullptr), std::logic_error);
}

TEST(Binding, OnlyDocumentedFailuresMakeADesignInfeasible) {
  drivers::DesignSearch ds = drivers::load_design_search(write_config(
      "failures", blade_yaml(60.0,
                             "optimize:\n"
                             "  variables: {section.wall_thickness_m: [0.002, 0.2]}\n")));
  optimize::Problem& p = ds.problem;
  // a wall thicker than the 75 mm profile cannot be built: an input error, so infeasible
  const optimize::Evaluation bad = p.evaluate({0.2}, 0);
  EXPECT_FALSE(bad.ok);
  EXPECT_FALSE(bad.feasible);
  EXPECT_NE(bad.error.find("section"), std::string::npos) << bad.error;
  // anything else is a bug and stops the search
  p.variables[0].set = [](optimize::Design&, double) { throw std::logic_error("bug"); };
  EXPECT_THROW((void)p.evaluate({0.004}, 0), std::logic_error);
}

// The gradient search's derivatives (Problem::evaluate with gradients: exact eigenvalue
// derivatives chained through semi-analytic matrix derivatives) against central differences of
// the whole evaluation (models rebuilt, Campbell sweep and overspeed solves re-run) on the 17-m
// search of configs/optimize-17m.yaml, at a design inside the bounds away from the start.
TEST(Gradients, MatchCentralDifferencesOfTheEvaluation) {
  optimize::Problem p =
      drivers::load_design_search(test::source_path("configs/optimize-17m.yaml")).problem;
  p.objective_reference = 1.0;  // the scaled objective is then the mass [kg]
  const std::vector<double> x = {0.62, 0.17, 0.0045, 0.009};
  const optimize::Evaluation e = p.evaluate(x, 0, true);
  ASSERT_TRUE(e.ok) << e.error;
  ASSERT_TRUE(e.has_gradient);
  ASSERT_EQ(e.dmargin_g.size(), e.margin_g.size());
  ASSERT_EQ(e.margin_g.size(), 24u);  // 4 modes x 6 harmonics
  {  // the gradient path leaves the values as the plain evaluation makes them, bit for bit
    const optimize::Evaluation plain = p.evaluate(x, 0);
    EXPECT_EQ(plain.scaled, e.scaled);
    EXPECT_EQ(plain.g, e.g);
    EXPECT_EQ(plain.margin_g, e.margin_g);
    EXPECT_FALSE(plain.has_gradient);
  }
  // Step 1e-3 of each range: the differenced quantities are smooth (each pair's band extreme
  // stays at its band end), so the difference's truncation error is of order (1e-3)^2 relative
  // to the curvature scale; the eigen solver's converged frequencies (residual ~1e-12) add
  // 1e-12 / 1e-3 = 1e-9. The exact-pencil derivative itself carries the matrices' difference
  // error, (1e-4)^2. 2e-4 of each row's largest entry (plus an absolute floor for rows that are
  // nearly zero) leaves room for the truncation error while a wrong chain factor (a missing
  // 2 pi, the band's harmonic frequency, the range scaling) would miss by orders of magnitude.
  std::vector<std::vector<double>> fd_margin(e.margin_g.size()), fd_g(e.g.size());
  std::vector<double> fd_obj;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double h = 1e-3 * (p.variables[i].upper - p.variables[i].lower);
    std::vector<double> xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const optimize::Evaluation ep = p.evaluate(xp, 0), em = p.evaluate(xm, 0);
    ASSERT_TRUE(ep.ok && em.ok);
    fd_obj.push_back((ep.scaled - em.scaled) / (2 * h));
    for (std::size_t k = 0; k < e.margin_g.size(); ++k)
      fd_margin[k].push_back((ep.margin_g[k] - em.margin_g[k]) / (2 * h));
    for (std::size_t k = 0; k < e.g.size(); ++k)
      fd_g[k].push_back((ep.g[k] - em.g[k]) / (2 * h));
  }
  double worst = 0.0;  // largest |analytic - difference| / the row's scale
  auto check = [&worst](const std::vector<double>& an, const std::vector<double>& fd,
                        const std::string& what) {
    double scale = 0.0;
    for (double v : fd)
      scale = std::max(scale, std::abs(v));
    for (std::size_t i = 0; i < fd.size(); ++i) {
      EXPECT_NEAR(an[i], fd[i], 2e-4 * scale + 1e-9) << what << ", variable " << i;
      if (scale > 0.0) worst = std::max(worst, std::abs(an[i] - fd[i]) / scale);
    }
  };
  check(e.dscaled, fd_obj, "mass");
  for (std::size_t k = 0; k < e.margin_g.size(); ++k)
    check(e.dmargin_g[k], fd_margin[k], "margin pair " + std::to_string(k));
  for (std::size_t k = 1; k < e.g.size(); ++k)  // g[0] is the max of the pairs (checked above)
    check(e.dg[k], fd_g[k], optimize::constraint_names()[k]);
  EXPECT_GT(std::abs(e.dscaled[0]), 1.0);  // the mass does depend on the chord [kg/m]
  std::cout << "gradients: worst |analytic - central difference| / row scale " << worst << "\n";
}

// Issue 15 item 6: with rotor.tower each candidate is analysed on the whole rotor. On a rigid
// column with a rigid drive train the rotor is N clamped blades (beam/rotor_model.hpp): every
// blade frequency N-fold, from the same element matrices and the same static prestress solve in
// another unknown order, so they agree to the eigen engine's accuracy (Ritz tolerance 1e-11;
// modal.verification Rotor.RigidColumnGivesEachClampedBladeFrequencyNFold holds them to 1e-8).
// So the rotor evaluation with k N modes gives the blade-only evaluation with k modes: the same
// objective, first frequencies and root stress to 1e-8 relative, and each (mode, harmonic)
// clearance c = 100 r [%], r = f / (n Omega) - 1, to 1e-8 relative on f, i.e. 1e-6 (1 + r) % on
// c and 1e-6 (1 + r) / margin on the normalized pair constraints (each rotor pair N times).
TEST(RotorModes, RigidColumnGivesTheBladeOnlyEvaluation) {
  optimize::Problem rotor =
      drivers::load_design_search(test::source_path("configs/optimize-rotor-17m.yaml")).problem;
  ASSERT_TRUE(rotor.whole_rotor());
  rotor.base.rotor.tower.rigid = true;
  const int n_blades = rotor.base.blades, k = 4;
  rotor.constraints.modes = n_blades * k;
  optimize::Problem blade = rotor;
  blade.base.rotor.enabled = false;
  blade.constraints.modes = k;
  const int harmonics = rotor.constraints.harmonics;
  const double margin = rotor.constraints.margin_percent;
  for (const std::vector<double>& x :
       {rotor.start(), std::vector<double>{0.0035, 1e8}, std::vector<double>{0.007, 3e7}}) {
    const optimize::Evaluation er = rotor.evaluate(x, 0), eb = blade.evaluate(x, 0);
    ASSERT_TRUE(er.ok && eb.ok) << er.error << eb.error;
    EXPECT_EQ(er.column_mass, 0.0);  // a rigid column has no model (and no mass counted)
    EXPECT_NEAR(er.objective / eb.objective, 1.0, 1e-8);
    EXPECT_NEAR(er.f1_min_hz / eb.f1_min_hz, 1.0, 1e-8);
    EXPECT_NEAR(er.f1_overspeed_hz / eb.f1_overspeed_hz, 1.0, 1e-8);
    EXPECT_NEAR(er.root_stress_pa / eb.root_stress_pa, 1.0, 1e-8);
    const double tol_c = 1e-6 * (1.0 + eb.min_margin_percent / 100.0);
    EXPECT_NEAR(er.min_margin_percent, eb.min_margin_percent, tol_c);
    EXPECT_NEAR(er.g[0], eb.g[0], tol_c / margin);
    EXPECT_EQ(er.feasible, eb.feasible);
    ASSERT_EQ(er.margin_g.size(), static_cast<std::size_t>(n_blades * k * harmonics));
    ASSERT_EQ(eb.margin_g.size(), static_cast<std::size_t>(k * harmonics));
    for (int m = 0; m < k; ++m) {
      for (int copy = 0; copy < n_blades; ++copy) {
        for (int n = 0; n < harmonics; ++n) {
          const double gb = eb.margin_g[static_cast<std::size_t>(m * harmonics + n)];
          const double gr =
              er.margin_g[static_cast<std::size_t>((n_blades * m + copy) * harmonics + n)];
          // 1 + r = 1 + (margin (1 - g)) / 100 for the pair's clearance
          EXPECT_NEAR(gr, gb, 1e-6 * (1.0 + margin * (1.0 - gb) / 100.0) / margin)
              << "blade mode " << m + 1 << " copy " << copy << " harmonic " << n + 1;
        }
      }
    }
    EXPECT_EQ(er.margin_harmonic, eb.margin_harmonic);
    EXPECT_EQ((er.margin_mode - 1) / n_blades + 1, eb.margin_mode);
    std::cout << "rigid column: objective ratio - 1 " << er.objective / eb.objective - 1.0
              << ", min margin difference " << er.min_margin_percent - eb.min_margin_percent
              << " %\n";
  }
}

namespace {

/// The margin constraint of a design computed by hand from the rotor Campbell sweep: the rotor
/// built from the design as vawt-modal builds it (blade model, then the rotor with the design's
/// blades), modal::rotor_campbell_sweep over the band's speeds, and per tracked mode of a listed
/// family (at some band speed) and harmonic the clearance max(r_min, -r_max) of
/// r = f / (n Omega) - 1 (optimize/problem.hpp). Returns g = (margin - min c) / margin and the
/// label of the limiting mode there.
std::pair<double, std::string> margin_by_hand(const optimize::Problem& p,
                                              const std::vector<double>& x,
                                              const std::vector<std::string>& families) {
  const optimize::Design d = p.design(x, 0);
  const geometry::BladePathPtr path = geometry::make_path(d.path);
  const beam::BeamModel blade =
      beam::build_beam_model(path, section::build_sections(d.sections, *path), d.beam);
  beam::RotorOptions ro = d.rotor;
  ro.blades = d.blades;
  const beam::RotorModel rotor = beam::build_rotor_model(blade, ro);
  modal::CampbellSettings cs;
  std::vector<double> rpm;
  for (double w = p.constraints.band_lo_rpm; w <= p.constraints.band_hi_rpm + 1e-9;
       w += p.constraints.band_step_rpm) {
    rpm.push_back(w);
    cs.rotor_speeds.push_back(core::rpm_to_rad_s(w));
  }
  cs.modal = d.modal;
  cs.modal.modes = p.constraints.modes;
  cs.extra_modes = 2;
  const modal::CampbellResult cr = modal::rotor_campbell_sweep(rotor, cs);
  double worst = std::numeric_limits<double>::infinity();
  std::string label;
  for (const modal::TrackedMode& t : cr.tracked) {
    bool listed = false;
    for (const std::string& l : t.label) {
      for (const std::string& f : families)
        listed = listed || l.rfind(f, 0) == 0;
    }
    if (!listed) continue;
    for (int n = 1; n <= p.constraints.harmonics; ++n) {
      double rmin = 1e300, rmax = -1e300;
      std::size_t jmin = 0, jmax = 0;
      for (std::size_t j = 0; j < rpm.size(); ++j) {
        const double r = t.omega[j] / core::two_pi / (n * rpm[j] / 60.0) - 1.0;
        if (r < rmin) rmin = r, jmin = j;
        if (r > rmax) rmax = r, jmax = j;
      }
      const double c = 100.0 * std::max(rmin, -rmax);
      if (c < worst) worst = c, label = t.label[rmin >= -rmax ? jmin : jmax];
    }
  }
  const double m = p.constraints.margin_percent;
  return {(m - worst) / m, label};
}

}  // namespace

// A tower mode on a harmonic: at the start of configs/optimize-rotor-17m.yaml the column's first
// bending whirl (2.55-2.60 Hz in the rotating frame) crosses 3P (2.40-2.60 Hz) inside the band. The
// blade-only evaluation of that design (the same blades, clamped) is feasible; the rotor's is not,
// and its margin constraint is the one computed by hand from the rotor Campbell sweep: the same
// sweep and the same arithmetic, so to round-off (1e-10 on g, of order 1). Listing only the blade
// and drive train families (rotor_modes: [blade, drive_train]) leaves the tower mode out: the
// constraint is then the hand value over those families, and the tower pairs are -1 (met).
TEST(RotorModes, TowerModeOnAHarmonicRejectsWhatTheBladeOnlySearchAccepts) {
  const optimize::Problem rotor =
      drivers::load_design_search(test::source_path("configs/optimize-rotor-17m.yaml")).problem;
  const std::vector<double> x = rotor.start();
  optimize::Problem blade = rotor;
  blade.base.rotor.enabled = false;
  const optimize::Evaluation eb = blade.evaluate(x, 0);
  ASSERT_TRUE(eb.ok) << eb.error;
  EXPECT_TRUE(eb.feasible) << eb.g[0];
  EXPECT_TRUE(eb.margin_label.empty());
  const optimize::Evaluation er = rotor.evaluate(x, 0);
  ASSERT_TRUE(er.ok) << er.error;
  EXPECT_FALSE(er.feasible);
  EXPECT_GT(er.g[0], 0.0);
  EXPECT_LE(er.g[3], 0.0);  // the blade's own root stress is met: the margin is what fails
  const auto [g_hand, label] = margin_by_hand(rotor, x, {"blade", "tower", "rotor torsion"});
  EXPECT_NEAR(er.g[0], g_hand, 1e-10);
  std::cout << "rotor margin g " << er.g[0] << ", by hand " << g_hand << " (difference "
            << er.g[0] - g_hand << "), blade-only g " << eb.g[0] << "\n";
  EXPECT_EQ(er.margin_label, label);
  EXPECT_EQ(label.rfind("tower bending", 0), 0u) << label;
  EXPECT_GT(er.column_mass, 1000.0);  // 17.5 m of 96.18 kg/m
  EXPECT_NEAR(er.mass - er.column_mass, eb.mass, 1e-9 * eb.mass);

  optimize::Problem no_tower = rotor;
  no_tower.constraints.rotor_modes.tower = false;
  const optimize::Evaluation en = no_tower.evaluate(x, 0);
  ASSERT_TRUE(en.ok) << en.error;
  const auto [g_blade, label_blade] = margin_by_hand(rotor, x, {"blade", "rotor torsion"});
  EXPECT_NEAR(en.g[0], g_blade, 1e-10);
  EXPECT_EQ(en.margin_label, label_blade);
  EXPECT_LT(en.g[0], er.g[0]);
  ASSERT_EQ(en.margin_g.size(), er.margin_g.size());
  int met = 0;
  for (std::size_t i = 0; i < en.margin_g.size(); ++i) {
    if (en.margin_g[i] == -1.0) {
      ++met;
    } else {
      EXPECT_EQ(en.margin_g[i], er.margin_g[i]) << "pair " << i;
    }
  }
  // the tower modes among the first 8 (two forward whirls and a backward one) x 4 harmonics
  EXPECT_GE(met, 4);
}

// A whole-rotor search with a gradient method is refused (the gradients are the blade model's),
// naming the flag or the key (the other bad rotor keys: tests/tools/bad_inputs_optimize.sh).
TEST(RotorModes, GradientMethodsAreRefusedWithATower) {
  const std::string cfg = test::source_path("configs/optimize-rotor-17m.yaml");
  io::Overrides o;
  o.algorithm = "direct-l+slsqp";
  try {
    (void)drivers::load_design_search(cfg, {}, o);
    ADD_FAILURE() << "accepted a gradient method with a tower";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--algorithm"), std::string::npos) << e.what();
  }
  io::ProblemConfig pc = io::load_problem(cfg);
  pc.settings.search.local = "mma";
  try {
    (void)optimize::Problem(pc.settings, pc.design, pc.config_path);
    ADD_FAILURE() << "accepted a gradient method with a tower";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("optimize.search.local"), std::string::npos) << e.what();
  }
}

// Issue 12 item 2: design variables of one section station (section.stations[i].<key>), on
// configs/optimize-17m-stations.yaml (the 17-m blade, 4 stations, chord and walls at each).
namespace {

/// The largest |analytic - central difference| of a gradient evaluation of `p` at x, each row
/// over its own scale (see Gradients.MatchCentralDifferencesOfTheEvaluation for the tolerance),
/// and failures where a row misses 2e-4 of its scale.
double expect_gradients_match(const optimize::Problem& p, const std::vector<double>& x) {
  const optimize::Evaluation e = p.evaluate(x, 0, true);
  EXPECT_TRUE(e.ok && e.has_gradient) << e.error;
  if (!e.ok || !e.has_gradient) return 1.0;
  std::vector<std::vector<double>> fd_margin(e.margin_g.size()), fd_g(e.g.size());
  std::vector<double> fd_obj;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double h = 1e-3 * (p.variables[i].upper - p.variables[i].lower);
    std::vector<double> xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const optimize::Evaluation ep = p.evaluate(xp, 0), em = p.evaluate(xm, 0);
    EXPECT_TRUE(ep.ok && em.ok) << p.variables[i].key;
    fd_obj.push_back((ep.scaled - em.scaled) / (2 * h));
    for (std::size_t k = 0; k < e.margin_g.size(); ++k)
      fd_margin[k].push_back((ep.margin_g[k] - em.margin_g[k]) / (2 * h));
    for (std::size_t k = 0; k < e.g.size(); ++k)
      fd_g[k].push_back((ep.g[k] - em.g[k]) / (2 * h));
  }
  double worst = 0.0;
  auto check = [&](const std::vector<double>& an, const std::vector<double>& fd,
                   const std::string& what) {
    double scale = 0.0;
    for (double v : fd)
      scale = std::max(scale, std::abs(v));
    for (std::size_t i = 0; i < fd.size(); ++i) {
      EXPECT_NEAR(an[i], fd[i], 2e-4 * scale + 1e-9) << what << ", " << p.variables[i].key;
      if (scale > 0.0) worst = std::max(worst, std::abs(an[i] - fd[i]) / scale);
    }
  };
  check(e.dscaled, fd_obj, "mass");
  for (std::size_t k = 0; k < e.margin_g.size(); ++k)
    check(e.dmargin_g[k], fd_margin[k], "margin pair " + std::to_string(k));
  for (std::size_t k = 1; k < e.g.size(); ++k)
    check(e.dg[k], fd_g[k], optimize::constraint_names()[k]);
  return worst;
}

/// A straight blade of three stations, the middle one a step (above/below); `below` is the
/// below side's spec (a flow map, or an alias *mid of the above side), `variables` the
/// optimize section's variables (block style: the keys hold brackets).
std::string stepped_yaml(const std::string& below, const std::string& variables) {
  const std::string shell =
      "type: naca_shell, chord_m: 0.5, thickness_ratio: 0.15, material: aluminium-6063-t6";
  return "name: stepped\n"
         "rotor: {blades: 3, rotor_speed_rpm: 60}\n"
         "geometry: {type: straight, radius_m: 3.0, height_m: 12.0}\n"
         "section:\n"
         "  stations:\n"
         "    - {s_over_length: 0, " +
         shell +
         ", wall_thickness_m: 0.004}\n"
         "    - s_over_length: 0.5\n"
         "      above: &mid {" +
         shell +
         ", wall_thickness_m: 0.005}\n"
         "      below: " +
         below +
         "\n"
         "    - {s_over_length: 1, " +
         shell +
         ", wall_thickness_m: 0.004}\n"
         "structure: {mesh_elements: 40}\n"
         "modal: {modes: 4, rpm_min: 0, rpm_max: 60, rpm_step: 5}\n"
         "optimize:\n"
         "  variables:\n" +
         variables;
}

}  // namespace

// The station variables' gradients against central differences of the whole evaluation, as
// Gradients.MatchCentralDifferencesOfTheEvaluation does for the uniform section (same step,
// same tolerance and its reasoning: 2e-4 of each row's scale), at a tapered design inside the
// bounds away from the start.
TEST(Gradients, StationVariablesMatchCentralDifferencesOfTheEvaluation) {
  optimize::Problem p =
      drivers::load_design_search(test::source_path("configs/optimize-17m-stations.yaml")).problem;
  p.objective_reference = 1.0;
  ASSERT_EQ(p.variables.size(), 12u);
  EXPECT_EQ(p.variables[3].key, "section.stations[1].chord_m");
  // chord, skin wall, spar wall at s/l = 0, 1/3, 2/3, 1
  const std::vector<double> x = {0.70, 0.0045, 0.009, 0.55, 0.004, 0.007,
                                 0.50, 0.0035, 0.006, 0.62, 0.005, 0.010};
  const double worst = expect_gradients_match(p, x);
  std::cout << "station gradients: worst |analytic - central difference| / row scale " << worst
            << "\n";
}

// The rotor speed as a variable (configs/optimize-17m-stations-speed.yaml: the 12 station
// variables and rotor.rotor_speed_rpm, the band the speed -+ 4 %): its derivatives chain the
// exact d omega / d Omega of each mode with the band speeds' and the harmonics' motion, against
// central differences of the whole evaluation (same step and tolerance as the station variables;
// the speed's step, 1e-3 of 20 rpm, keeps the band's 4 intervals). At 46.5 rpm the band is
// 44.64-48.36 rpm, not a whole number of steps (equal intervals of 0.93 rpm). Then with the
// overspeed set below the band (the highest speed is the band's top, which the speed moves): the
// overspeed constraint and the root stress depend on the speed too.
TEST(Gradients, RotorSpeedVariableMatchesCentralDifferencesOfTheEvaluation) {
  optimize::Problem p =
      drivers::load_design_search(test::source_path("configs/optimize-17m-stations-speed.yaml"))
          .problem;
  p.objective_reference = 1.0;
  ASSERT_EQ(p.variables.size(), 13u);
  ASSERT_EQ(p.variables[12].key, "rotor.rotor_speed_rpm");
  EXPECT_EQ(p.band_intervals(46.5), 4);
  const std::vector<double> x = {0.70,   0.0045, 0.009, 0.55,  0.004, 0.007, 0.50,
                                 0.0035, 0.006,  0.62,  0.005, 0.010, 46.5};
  const double worst = expect_gradients_match(p, x);
  // the speed's own column is not trivially zero: the margins move with it [per rpm]
  const optimize::Evaluation e = p.evaluate(x, 0, true);
  double largest = 0.0;
  for (const auto& row : e.dmargin_g)
    largest = std::max(largest, std::abs(row[12]));
  EXPECT_GT(largest, 0.05);  // a 5 % margin, r ~ 1/Omega: d r / d rpm ~ 1 / 46.5 ~ 2 % per rpm
  // The speed's column on its own scale: expect_gradients_match's row scale is set by the walls'
  // entries (per metre, about 1000x the speed's per rpm), which would let a wrong speed column
  // pass. The same central difference and the same 2e-4 (its truncation at h = 1e-3 of the range),
  // of the largest speed entry.
  const double h = 1e-3 * (p.variables[12].upper - p.variables[12].lower);
  std::vector<double> xp = x, xm = x;
  xp[12] += h;
  xm[12] -= h;
  const optimize::Evaluation ep = p.evaluate(xp, 0), em = p.evaluate(xm, 0);
  for (std::size_t k = 0; k < e.margin_g.size(); ++k) {
    EXPECT_NEAR(e.dmargin_g[k][12], (ep.margin_g[k] - em.margin_g[k]) / (2 * h),
                2e-4 * largest + 1e-9)
        << "margin pair " << k << ", d / d rpm";
  }
  EXPECT_EQ(e.dscaled[12], 0.0);  // the mass does not depend on the speed
  p.constraints.overspeed_rpm = 40.0;
  const optimize::Evaluation e2 = p.evaluate(x, 0, true);
  EXPECT_NE(e2.dg[3][12], 0.0);  // the root stress at the band's top [per rpm]
  const double worst2 = expect_gradients_match(p, x);
  std::cout << "rotor-speed gradients: worst |analytic - central difference| / row scale " << worst
            << ", with the overspeed below the band " << worst2 << "\n";
}

// mlsl's sample: each 1-D projection of the first b^2 points of base b is stratified (one point
// in each interval of width b^-2) whatever the seed, which a uniform random sample of the same
// size misses with near certainty; seeds give other points. MLSL's critical distance: the ball
// of radius r holds sigma ln N / N of the unit box (n-ball volume pi^(n/2) r^n / Gamma(1 + n/2)).
TEST(Search, MlslSampleIsStratifiedAndItsRadiusTheBallOfItsRule) {
  const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41};
  for (unsigned seed : {1u, 2u}) {
    for (std::size_t d = 0; d < 13; ++d) {
      const int b = primes[d], n = b * b;
      const auto pts = optimize::low_discrepancy_points(13, n, seed);
      std::vector<int> hits(static_cast<std::size_t>(n), 0);
      for (const auto& u : pts) {
        ASSERT_GE(u[d], 0.0);
        ASSERT_LT(u[d], 1.0);
        // the first b^2 - 1 points lie on the grid k / b^2 itself: 1e-9 keeps a point that
        // round-off puts just below its grid value in its own interval
        ++hits[static_cast<std::size_t>(std::floor(u[d] * n + 1e-9))];
      }
      EXPECT_EQ(*std::min_element(hits.begin(), hits.end()), 1) << "base " << b;
      EXPECT_EQ(*std::max_element(hits.begin(), hits.end()), 1) << "base " << b;
    }
  }
  EXPECT_EQ(optimize::low_discrepancy_points(4, 50, 3), optimize::low_discrepancy_points(4, 50, 3));
  EXPECT_NE(optimize::low_discrepancy_points(4, 50, 3), optimize::low_discrepancy_points(4, 50, 4));
  EXPECT_THROW((void)optimize::low_discrepancy_points(27, 5, 1), std::invalid_argument);
  for (std::size_t n : {1u, 2u, 3u, 4u, 13u}) {
    const int count = 60;
    const double r = optimize::mlsl_critical_distance(n, count);
    const double dn = static_cast<double>(n);
    const double ball =
        std::pow(core::pi, 0.5 * dn) * std::pow(r, dn) / std::tgamma(1.0 + 0.5 * dn);
    EXPECT_NEAR(ball, 4.0 * std::log(60.0) / 60.0, 1e-12) << n;
  }
  EXPECT_EQ(optimize::mlsl_critical_distance(4, 1), 0.0);
}

// Every station set to the same section is the uniform blade: the stations config at x equals
// configs/optimize-17m.yaml (the same rotor, mesh and constraints, one section) at the same
// chord, thickness ratio and walls, and the station derivatives of each quantity sum to the
// uniform key's (chain rule: the uniform key moves every station at once).
TEST(Binding, StationsAllAlikeAreTheUniformSection) {
  const drivers::DesignSearch ds =
      drivers::load_design_search(test::source_path("configs/optimize-17m-stations.yaml"));
  optimize::Problem ps = ds.problem;
  optimize::Problem pu =
      drivers::load_design_search(test::source_path("configs/optimize-17m.yaml")).problem;
  ps.objective_reference = pu.objective_reference = 1.0;
  const double chord = 0.55, wall = 0.004, spar = 0.008;
  std::vector<double> xs;
  for (int i = 0; i < 4; ++i)
    xs.insert(xs.end(), {chord, wall, spar});
  const std::vector<double> xu = {chord, 0.18, wall, spar};  // the stations' thickness ratio
  const optimize::Evaluation es = ps.evaluate(xs, 0, true), eu = pu.evaluate(xu, 0, true);
  ASSERT_TRUE(es.ok && eu.ok) << es.error << eu.error;
  // Round-off: the table interpolates equal stations (exact, or within an ulp of each constant)
  // and the eigen solves see the same matrices to that ulp; 1e-12 relative on the mass and
  // 1e-10 on the normalized constraints (frequencies of condition ~ 1e2 in the constants)
  // leave room for that and catch any real difference (a station left out moves the mass by
  // percent).
  EXPECT_REL_NEAR(es.mass, eu.mass, 1e-12, "the blade mass, stations vs uniform");
  ASSERT_EQ(es.margin_g.size(), eu.margin_g.size());
  for (std::size_t k = 0; k < es.margin_g.size(); ++k)
    EXPECT_NEAR(es.margin_g[k], eu.margin_g[k], 1e-10) << "margin pair " << k;
  for (std::size_t k = 0; k < es.g.size(); ++k)
    EXPECT_NEAR(es.g[k], eu.g[k], 1e-10) << optimize::constraint_names()[k];
  // Gradients: each side a central difference of the assembled systems with steps 1e-4 of
  // different ranges (truncation (1e-4)^2 ~ 1e-8 of the row's scale) summed over 4 stations;
  // 1e-6 of the row's scale. A station not reached by its key (the setter writing station 0)
  // would break the sum by the other stations' share.
  const std::vector<std::size_t> uniform_of = {0, 2, 3};  // chord, wall, spar in pu
  auto check_sum = [&](const std::vector<double>& ds_row, const std::vector<double>& du_row,
                       const std::string& what, double rel = 1e-6) {
    double scale = 0.0;
    for (double v : du_row)
      scale = std::max(scale, std::abs(v));
    for (std::size_t k = 0; k < 3; ++k) {
      double sum = 0.0;
      for (std::size_t i = 0; i < 4; ++i)
        sum += ds_row[3 * i + k];
      EXPECT_NEAR(sum, du_row[uniform_of[k]], rel * scale + 1e-12) << what << ", variable " << k;
    }
  };
  check_sum(es.dscaled, eu.dscaled, "mass");
  for (std::size_t k = 0; k < es.margin_g.size(); ++k)
    check_sum(es.dmargin_g[k], eu.dmargin_g[k], "margin pair " + std::to_string(k));
  for (std::size_t k = 1; k < 3; ++k)
    check_sum(es.dg[k], eu.dg[k], optimize::constraint_names()[k]);
  // The root stress is the max over the two hubs, which this blade (symmetric about the
  // equator, centrifugal load only) has at the same stress: a kink, where a station's central
  // difference carries an O(h) error (measured: the root station's wall derivative moves 1e-3
  // relative per decade of the step near 1e-5 m, and the sum converges to the uniform value as
  // the step falls). 1e-3 of the row's scale; measured with the problem's steps: 2e-4.
  ASSERT_EQ(optimize::constraint_names()[3], "root_stress");
  check_sum(es.dg[3], eu.dg[3], "root_stress", 1e-3);
  // no station is the mean: the root station's chord moves the mass by a share of the blade's
  EXPECT_GT(es.dscaled[0], 0.0);
  EXPECT_LT(es.dscaled[0], 0.6 * eu.dscaled[0]);
  // best.yaml sets section.stations[i].<key>: read back, it is this design to the last bit
  const io::Case b = ds.best_case(es);
  const beam::BeamModel mb = beam::build_beam_model(b.path, b.sections, b.beam);
  EXPECT_EQ(es.mass, b.blades * mb.blade_mass);
}

// A step station's sides are keys of their own; a station index past the list, a step's key
// without its side and a YAML alias of another station are refused naming the variable.
TEST(Binding, StationKeysOfStepsIndicesAndAliases) {
  const auto load = [](const std::string& name, const std::string& yaml) {
    return drivers::load_design_search(write_config(name, yaml)).problem;
  };
  const auto message = [&](const std::string& name, const std::string& yaml) {
    try {
      (void)load(name, yaml);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string own_below =
      "{type: naca_shell, chord_m: 0.5, thickness_ratio: 0.15, material: aluminium-6063-t6, "
      "wall_thickness_m: 0.006}";
  const optimize::Problem p =
      load("step", stepped_yaml(own_below,
                                "    section.stations[1].below.wall_thickness_m: [0.002, "
                                "0.007]\n    section.stations[2].chord_m: [0.3, 0.7]\n"));
  ASSERT_EQ(p.variables.size(), 2u);
  EXPECT_EQ(p.start(), (std::vector<double>{0.006, 0.5}));
  // specs as read: station 0, station 1 above, station 1 below, station 2
  const optimize::Design d = p.design({0.003, 0.45}, 0);
  ASSERT_EQ(d.sections.size(), 4u);
  EXPECT_EQ(d.sections[0].shell.wall_thickness, 0.004);
  EXPECT_EQ(d.sections[1].shell.wall_thickness, 0.005);
  EXPECT_EQ(d.sections[2].shell.wall_thickness, 0.003);
  EXPECT_EQ(d.sections[3].shell.chord, 0.45);
  EXPECT_EQ(d.sections[1].shell.chord, 0.5);
  const std::string index =
      message("index", stepped_yaml(own_below, "    section.stations[3].chord_m: [0.3, 0.7]\n"));
  EXPECT_NE(index.find("optimize.variables.section.stations[3].chord_m: got '3'"),
            std::string::npos)
      << index;
  EXPECT_NE(index.find("0 to 2"), std::string::npos) << index;
  const std::string side = message(
      "side",
      stepped_yaml(own_below, "    section.stations[1].wall_thickness_m: [0.002, 0.007]\n"));
  EXPECT_NE(side.find("optimize.variables.section.stations[1].wall_thickness_m"), std::string::npos)
      << side;
  EXPECT_NE(side.find("is a step"), std::string::npos) << side;
  const std::string alias = message(
      "alias",
      stepped_yaml("*mid", "    section.stations[1].above.wall_thickness_m: [0.002, 0.007]\n"));
  EXPECT_NE(alias.find("optimize.variables.section.stations[1].above.wall_thickness_m"),
            std::string::npos)
      << alias;
  EXPECT_NE(alias.find("alias"), std::string::npos) << alias;
  // a uniform key on a blade of stations is no design key of it (which station?)
  EXPECT_NE(message("uniform", stepped_yaml(own_below, "    section.chord_m: [0.3, 0.7]\n"))
                .find("optimize.variables.section.chord_m"),
            std::string::npos);
}

// mlsl's low-discrepancy sample has one prime base per variable (optimize::kMlslMostVariables):
// more variables are refused when the search is read, naming the flag, not by the sampler later.
TEST(Mlsl, MoreVariablesThanTheSampleTakesAreAnInputError) {
  io::ProblemConfig pc = io::load_problem(test::source_path("configs/optimize-17m.yaml"));
  ASSERT_LT(pc.settings.variables.size(), optimize::kMlslMostVariables);
  io::Overrides o;
  o.algorithm = "mlsl+slsqp";
  io::apply_overrides(pc, o);  // 4 variables: accepted
  EXPECT_EQ(pc.settings.search.global, "mlsl");
  while (pc.settings.variables.size() <= optimize::kMlslMostVariables)
    pc.settings.variables.push_back(pc.settings.variables.front());
  try {
    io::apply_overrides(pc, o);
    ADD_FAILURE() << "accepted mlsl with " << pc.settings.variables.size() << " variables";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--algorithm"), std::string::npos) << m;
    EXPECT_NE(m.find("27 design variables"), std::string::npos) << m;
  }
}
