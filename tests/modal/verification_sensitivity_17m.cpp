// Sensitivities of the 17-m shell blade (configs/sandia-17m-shell.yaml at 48 elements, 6 modes at
// the operating 50.6 rpm) against central finite differences of the whole tool: the config value
// changed by +-1e-3 relative (io::load_case_with), the model rebuilt (sections, geometry,
// prestress) and the eigenproblem re-solved. One key of each kind: section (chord, wall), geometry
// (equator radius), material (Young's modulus, density) and rotor speed (the analytic path).
//
// Tolerance 0.5 % (issue 12) of the derivative, with a floor of 0.5 % of 1e-4 f/p for a derivative
// near zero (a log-sensitivity below 1e-4; on the blade none: the smallest, d f2 / d rpm, has
// 0.0026; on the rotor the shaft stiffness does not move the modes the blades' antisymmetry
// decouples from the drive train). The finite difference's own error: truncation (h/p)^2 = 1e-6
// relative, and the eigen solves' accuracy (about 1e-9 relative in f, their backward errors)
// over 2h: about 5e-7 f/p, the size of the floor's tolerance; below the floor the whole-tool
// difference is noise, not a check. Measured on the blade: agreement to 1.2e-6 or better on every
// row.
//
// The whole rotor (configs/rotor-17m-illustrative.yaml: the same shell blades, 24 elements each,
// on the guyed steel column with the drive shaft) the same way, with keys of the column, the guys
// and the drive train beside the blade's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/units.hpp"
#include "drivers/sensitivity.hpp"
#include "drivers/setup.hpp"
#include "io/config_keys.hpp"
#include "modal/eigen_solver.hpp"
#include "modal/rotor_modes.hpp"
#include "modal/sensitivity.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

const std::string kConfig = test::source_path("configs/sandia-17m-shell.yaml");

io::Overrides reduced() {
  io::Overrides o;
  o.mesh_elements = 48;
  o.modes = 6;
  return o;
}

io::Case prepared(io::Case c) {
  io::validate_structure(c);
  io::apply_overrides(c, reduced());
  return c;
}

modal::ModalResult solve(const io::Case& c) {
  const beam::BeamModel m = drivers::blade_model(c);
  if (c.rotor.enabled) {
    const beam::RotorModel r = beam::build_rotor_model(m, c.rotor);
    modal::RotorModalSolver solver(r);
    return solver.solve(io::rotor_speed(c), c.modal.modal);
  }
  modal::SparseModalSolver solver(m);
  return solver.solve(io::rotor_speed(c), c.modal.modal);
}

/// Every key's derivatives against the whole tool's central finite differences (file comment).
void check_against_finite_differences(const std::string& config,
                                      const std::vector<std::string>& keys) {
  const io::Case c = prepared(io::load_case(config));
  drivers::ModalStudy s;
  s.model = drivers::blade_model(c);
  if (c.rotor.enabled) {
    s.rotor = std::make_unique<beam::RotorModel>(beam::build_rotor_model(s.model, c.rotor));
  }
  s.operating = solve(c);
  drivers::check_sensitivity_keys(c, keys);
  const drivers::SensitivityStudy d = drivers::run_sensitivities(c, reduced(), s, keys);
  ASSERT_EQ(d.speeds[0].keys.size(), keys.size());
  const std::size_t n = s.operating.modes.size();
  for (const auto& k : d.speeds[0].keys) {
    const double p = io::config_number(config, k.key);
    const double h = 1e-3 * std::abs(p);
    const modal::ModalResult rp = solve(prepared(io::load_case_with(config, k.key, p + h)));
    const modal::ModalResult rm = solve(prepared(io::load_case_with(config, k.key, p - h)));
    ASSERT_EQ(rp.modes.size(), n);
    ASSERT_EQ(rm.modes.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      const double f = s.operating.modes[i].omega / core::two_pi;
      const double fd = (rp.modes[i].omega - rm.modes[i].omega) / (2.0 * h * core::two_pi);
      const double tol = 5e-3 * std::max(std::abs(fd), 1e-4 * f / std::abs(p));
      EXPECT_FALSE(k.degenerate[i]) << k.key << " mode " << i + 1;
      EXPECT_NEAR(k.dfreq_hz[i], fd, tol) << k.key << " mode " << i + 1 << " f = " << f << " Hz";
      std::printf("  %-44s mode %zu  f %8.5f Hz  exact %13.6e  fd %13.6e  diff/tol %.1e\n",
                  k.key.c_str(), i + 1, f, k.dfreq_hz[i], fd, std::abs(k.dfreq_hz[i] - fd) / tol);
    }
  }
}

}  // namespace

TEST(Sensitivity17m, EveryKeyKindAgainstWholeToolFiniteDifferences) {
  check_against_finite_differences(
      kConfig, {"section.chord_m", "section.wall_thickness_m", "geometry.equator_radius_m",
                "section.material.youngs_modulus_pa", "section.material.density_kg_m3",
                "rotor.rotor_speed_rpm"});
}

TEST(Sensitivity17m, StationKeysAgainstWholeToolFiniteDifferences) {
  // Keys of single stations (walls, chord, spar, a modulus) of a four-station blade: the analytic
  // path's interpolation of the stations' derivatives and its static prestress along the span.
  check_against_finite_differences(
      test::source_path("configs/optimize-17m-stations.yaml"),
      {"section.stations[1].wall_thickness_m", "section.stations[2].chord_m",
       "section.stations[0].spar.wall_thickness_m", "section.stations[3].spar.end_x_over_c",
       "section.stations[1].material.shear_modulus_pa"});
}

TEST(Sensitivity17m, AStationPositionKeyTakesTheRebuiltMatrices) {
  // A key that moves a station along the blade has no derivative of the section constants at
  // fixed stations (the analytic path's input): it must take the rebuilt matrices, not fail.
  const std::string config = test::source_path("configs/optimize-17m-stations.yaml");
  const io::Case c = prepared(io::load_case(config));
  drivers::ModalStudy s;
  s.model = drivers::blade_model(c);
  s.operating = solve(c);
  const drivers::SystemDerivative d =
      drivers::system_derivative(c, reduced(), s, "section.stations[1].s_over_length");
  EXPECT_EQ(d.method, "central_difference_of_matrices");
  check_against_finite_differences(config, {"section.stations[1].s_over_length"});
}

TEST(Sensitivity17m, AnalyticMatricesAgainstTheDifferenceOfRebuiltMatrices) {
  // dQ/dp of the analytic path (exact matrices and prestress of the section constants'
  // difference) against the central difference of the assembled matrices of rebuilt models (the
  // cross-check path), block by block, and the frequency derivatives of both. Both share the
  // section constants' difference; the rebuilt matrices add their own truncation (the blocks are
  // polynomial or rational in the constants: (h/p)^2 = 1e-8 of the block's derivative) and
  // round-off, eps ||X|| / (h/p) = 1e-12 ||X|| / |p| for an assembled block and, for the
  // prestress KDD1, the static solve's relative accuracy (about 1e-12, measured) over 2h/p:
  // 1e-8 ||X|| / |p| (what a modulus moves KDD1 by is at that floor: the tension of the blade
  // hardly depends on its stiffness). 1e-6 of each block (and of each frequency derivative)
  // bounds them. The spar's end: the shell's panels are cut where the spar ends, so the section
  // constants are only piecewise smooth in end_x_over_c and the rebuilt matrices' truncation
  // reaches 1.5e-6 (measured); 1e-5 there.
  struct Case {
    std::string config;
    std::vector<std::string> keys;
  };
  const std::vector<Case> cases = {
      {kConfig,
       {"section.chord_m", "section.wall_thickness_m", "section.thickness_ratio",
        "section.material.youngs_modulus_pa", "section.material.shear_modulus_pa",
        "section.material.density_kg_m3"}},
      {test::source_path("configs/optimize-17m-stations.yaml"),
       {"section.stations[1].wall_thickness_m", "section.stations[2].chord_m",
        "section.stations[0].spar.wall_thickness_m", "section.stations[3].spar.end_x_over_c"}}};
  for (const Case& cs : cases) {
    const io::Case c = prepared(io::load_case(cs.config));
    drivers::ModalStudy s;
    s.model = drivers::blade_model(c);
    s.operating = solve(c);
    const modal::Pencil q =
        modal::pencil(beam::full_system(s.model), io::rotor_speed(c), c.modal.modal);
    const modal::EigenSensitivity sens(q, s.operating.modes);
    for (const std::string& key : cs.keys) {
      const double rel = key.find("end_x_over_c") != std::string::npos ? 1e-5 : 1e-6;
      const drivers::SystemDerivative a = drivers::system_derivative(c, reduced(), s, key);
      const drivers::SystemDerivative m =
          drivers::system_derivative(c, reduced(), s, key, {}, true);
      EXPECT_EQ(a.method, "analytic_of_central_difference_of_sections") << key;
      EXPECT_EQ(m.method, "central_difference_of_matrices") << key;
      const beam::MixedSystem& base = beam::full_system(s.model);
      auto block = [&](const beam::SparseMatrix& x, const beam::SparseMatrix& y,
                       const beam::SparseMatrix& b, const char* name) {
        const double diff = Eigen::MatrixXd(x - y).norm();
        const double ref = Eigen::MatrixXd(y).norm();
        const double floor = (std::string(name) == "KDD1" ? 1e-8 : 1e-12);
        EXPECT_LE(diff, rel * ref + floor * Eigen::MatrixXd(b).norm() / std::abs(a.value))
            << key << " " << name << ": |d| = " << ref;
        std::printf("  %-44s %-5s |d| %10.3e  rel diff %.1e\n", key.c_str(), name, ref,
                    ref > 0.0 ? diff / ref : diff);
      };
      block(a.system.K_FF, m.system.K_FF, base.K_FF, "K_FF");
      block(a.system.K_FD, m.system.K_FD, base.K_FD, "K_FD");
      block(a.system.M, m.system.M, base.M, "M");
      block(a.system.C1, m.system.C1, base.C1, "C1");
      block(a.system.KD1, m.system.KD1, base.KD1, "KD1");
      block(a.system.KDD1, m.system.KDD1, base.KDD1, "KDD1");
      const std::vector<modal::ModeSensitivity> da =
          sens.derivative(modal::pencil(a.system, io::rotor_speed(c), c.modal.modal));
      const std::vector<modal::ModeSensitivity> dm =
          sens.derivative(modal::pencil(m.system, io::rotor_speed(c), c.modal.modal));
      for (std::size_t i = 0; i < da.size(); ++i) {
        EXPECT_REL_NEAR(da[i].domega, dm[i].domega, rel, "the blocks' agreement");
      }
    }
  }
}

TEST(Sensitivity17m, WholeRotorWithColumnAgainstWholeToolFiniteDifferences) {
  check_against_finite_differences(
      test::source_path("configs/rotor-17m-illustrative.yaml"),
      {"rotor.rotor_speed_rpm", "rotor.tower.tube.outer_diameter_m", "rotor.tower.top_m",
       "rotor.guys.EA_n", "rotor.guys.pretension_n", "rotor.drive_train.shaft_stiffness_nm_per_rad",
       "section.chord_m", "section.material.youngs_modulus_pa", "geometry.equator_radius_m"});
}

TEST(Sensitivity17m, AtRestTheFrequenciesScaleWithTheMaterialExactly) {
  // At rest (no prestress, no Coriolis, no centrifugal terms) every stiffness is proportional to
  // the moduli together (K_FF, the compliance, to 1/E and 1/G at once) and the mass to the density
  // (the shell config has no non-structural mass), so the discrete omega is a homogeneous function
  // of (E, G, rho): omega(s E, s G, rho) = sqrt(s) omega and omega(rho s) = omega / sqrt(s).
  // Euler's theorem: E df/dE + G df/dG = f / 2 and rho df/drho = -f / 2 exactly. The
  // semi-analytic path's central difference is then the only error: (h/p)^2 = 1e-8 relative.
  io::Case c = prepared(io::load_case(kConfig));
  c.rotor_speed_rpm = 0.0;
  drivers::ModalStudy s;
  s.model = drivers::blade_model(c);
  s.operating = solve(c);
  for (const auto& m : s.operating.modes)
    s.operating_labels.push_back(modal::label_mode(s.model, m.shape));
  const std::vector<std::string> keys = {"section.material.youngs_modulus_pa",
                                         "section.material.shear_modulus_pa",
                                         "section.material.density_kg_m3"};
  const drivers::SensitivityStudy d = drivers::run_sensitivities(c, reduced(), s, keys);
  const double E = io::config_number(kConfig, keys[0]);
  const double G = io::config_number(kConfig, keys[1]);
  const double rho = io::config_number(kConfig, keys[2]);
  for (std::size_t i = 0; i < s.operating.modes.size(); ++i) {
    const double f = s.operating.modes[i].omega / core::two_pi;
    EXPECT_REL_NEAR(E * d.speeds[0].keys[0].dfreq_hz[i] + G * d.speeds[0].keys[1].dfreq_hz[i],
                    0.5 * f, 1e-6, "f homogeneous of degree 1/2 in (E, G)");
    EXPECT_REL_NEAR(rho * d.speeds[0].keys[2].dfreq_hz[i], -0.5 * f, 1e-6,
                    "f proportional to 1/sqrt(rho)");
  }
}

TEST(Sensitivity17m, AValueOfZeroTakesTheOneSidedDifference) {
  // section.nonstructural_mass_kg_m: 0 (p - h would be refused): the one-sided second-order
  // difference of the matrices against the whole tool's one-sided second-order difference with
  // h = 0.01 kg/m (truncation (h / 17 kg/m)^2 = 3e-7 relative, the blade's own mass being about
  // 17 kg/m; solver noise 1e-9 f / 2h, about 2e-6 of the derivative), same 0.5 % bound.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "vawt_sensitivity_zero_mass.yaml";
  {
    std::ifstream is(kConfig);
    std::ofstream os(file);
    std::string line;
    while (std::getline(is, line)) {
      os << line << "\n";
      if (line == "  material: aluminium-6063-t6") os << "  nonstructural_mass_kg_m: 0\n";
    }
  }
  const std::string key = "section.nonstructural_mass_kg_m";
  const io::Case c = prepared(io::load_case(file.string()));
  drivers::ModalStudy s;
  s.model = drivers::blade_model(c);
  s.operating = solve(c);
  const drivers::SensitivityStudy d = drivers::run_sensitivities(c, reduced(), s, {key});
  const double h = 0.01;
  const modal::ModalResult r1 = solve(prepared(io::load_case_with(file.string(), key, h)));
  const modal::ModalResult r2 = solve(prepared(io::load_case_with(file.string(), key, 2.0 * h)));
  for (std::size_t i = 0; i < s.operating.modes.size(); ++i) {
    const double fd =
        (-3.0 * s.operating.modes[i].omega + 4.0 * r1.modes[i].omega - r2.modes[i].omega) /
        (2.0 * h * core::two_pi);
    EXPECT_LT(fd, 0.0);  // added mass lowers every frequency
    EXPECT_REL_NEAR(d.speeds[0].keys[0].dfreq_hz[i], fd, 5e-3, "issue 12's bound");
    std::printf("  %s mode %zu  exact %.6e  fd %.6e\n", key.c_str(), i + 1,
                d.speeds[0].keys[0].dfreq_hz[i], fd);
  }
  EXPECT_EQ(d.speeds[0].keys[0].step, drivers::kAbsoluteStep);
  std::filesystem::remove(file);
}

TEST(Sensitivity17m, AtListedSpeeds) {
  // --sensitivity-rpm: the matrices' derivatives made once serve every speed. At 50.6 rpm the
  // rows equal the operating-speed rows (the same solve; 1e-9: the engine's eigenvectors agree to
  // their backward error); at 30 rpm they match the whole tool's central difference (0.5 %).
  const io::Case c = prepared(io::load_case(kConfig));
  drivers::ModalStudy s;
  s.model = drivers::blade_model(c);
  s.operating = solve(c);
  const std::vector<std::string> keys = {"section.chord_m", "rotor.rotor_speed_rpm"};
  const drivers::SensitivityStudy op = drivers::run_sensitivities(c, reduced(), s, keys);
  const drivers::SensitivityStudy at =
      drivers::run_sensitivities(c, reduced(), s, keys, {}, {30.0, 50.6});
  ASSERT_EQ(at.speeds.size(), 2u);
  EXPECT_EQ(at.speeds[0].rpm, 30.0);
  for (std::size_t j = 0; j < keys.size(); ++j) {
    for (std::size_t i = 0; i < s.operating.modes.size(); ++i) {
      EXPECT_REL_NEAR(at.speeds[1].keys[j].dfreq_hz[i], op.speeds[0].keys[j].dfreq_hz[i], 1e-9,
                      "the same solve");
    }
  }
  io::Case c30 = c;
  c30.rotor_speed_rpm = 30.0;
  for (std::size_t j = 0; j < keys.size(); ++j) {
    const std::string& key = keys[j];
    const double p = key == "rotor.rotor_speed_rpm" ? 30.0 : io::config_number(kConfig, key);
    const double h = 1e-3 * p;
    auto at_speed = [&](double value) {
      io::Case x = prepared(
          key == "rotor.rotor_speed_rpm"
              ? io::load_case_with(kConfig, key, value)
              : io::load_case_with(kConfig, {{key, value}, {"rotor.rotor_speed_rpm", 30.0}}));
      return solve(x);
    };
    const modal::ModalResult rp = at_speed(p + h), rm = at_speed(p - h);
    for (std::size_t i = 0; i < rp.modes.size(); ++i) {
      const double fd = (rp.modes[i].omega - rm.modes[i].omega) / (2.0 * h * core::two_pi);
      EXPECT_REL_NEAR(at.speeds[0].keys[j].dfreq_hz[i], fd, 5e-3, "issue 12's bound");
    }
  }
}
