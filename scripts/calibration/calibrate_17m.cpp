// Calibration of the DOE-Sandia 17-m blade (issue: "sandia-17m" config, the thesis-calibrated
// blade). The 17-m blade's section properties are not published where we can reach them, and a
// uniform-wall NACA 0015 shell is stiffer for its mass than the thesis's blade, so two section
// parameters of the shell are fitted to the thesis's two frequencies at 50.6 rpm (Coriolis off,
// x_alpha = 0; thesis Fig. 2.6):
//   unknowns: section.nonstructural_mass_kg_m, section.edgewise_stiffness_factor
//   targets:  omega1/Omega = 1.81 (flatwise antisymmetric), omega2/Omega = 2.73 (edgewise
//   symmetric)
// Newton's method with a finite-difference Jacobian, starting from the values in the config.
//
//   calibrate_17m configs/sandia-17m.yaml
// prints the fitted values (to copy into the config) and the residuals.
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "beam/beam_model.hpp"
#include "core/units.hpp"
#include "io/config.hpp"
#include "modal/eigen_solver.hpp"

namespace {

Eigen::Vector2d ratios(const YAML::Node& root, const std::string& name) {
  std::ostringstream os;
  os << root;
  const vawt::io::Case c = vawt::io::load_case_from_string(os.str(), name);
  const auto model = vawt::beam::build_beam_model(c.path, c.sections, c.beam);
  vawt::modal::ModalSettings ms;
  ms.modes = 2;
  ms.coriolis = false;
  const double Om = vawt::core::rpm_to_rad_s(c.rotor_speed_rpm);
  vawt::modal::SparseModalSolver solver(model);
  const auto r = solver.solve(Om, ms);
  return {r.modes[0].omega / Om, r.modes[1].omega / Om};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: calibrate_17m CONFIG\n";
    return 2;
  }
  try {
    YAML::Node root = YAML::LoadFile(argv[1]);
    YAML::Node sec = root["section"];
    const Eigen::Vector2d target(1.81, 2.73);
    // unknowns x = (non-structural mass [kg/m], log(edgewise factor))
    Eigen::Vector2d x(sec["nonstructural_mass_kg_m"].as<double>(0.0),
                      std::log(sec["edgewise_stiffness_factor"].as<double>(1.0)));
    auto f = [&](const Eigen::Vector2d& v) {
      sec["nonstructural_mass_kg_m"] = v(0);
      sec["edgewise_stiffness_factor"] = std::exp(v(1));
      return Eigen::Vector2d(ratios(root, argv[1]) - target);
    };
    Eigen::Vector2d r = f(x);
    for (int it = 0; it < 20 && r.lpNorm<Eigen::Infinity>() > 1e-10; ++it) {
      Eigen::Matrix2d J;
      const double h[2] = {1e-4 * std::max(1.0, x(0)), 1e-6};
      for (int k = 0; k < 2; ++k) {
        Eigen::Vector2d xp = x;
        xp(k) += h[k];
        J.col(k) = (f(xp) - r) / h[k];
      }
      x -= J.partialPivLu().solve(r);
      r = f(x);
      std::printf(
          "iteration %d: nonstructural_mass_kg_m = %.9f, edgewise_stiffness_factor = %.9f,"
          " residual = (%.3e, %.3e)\n",
          it + 1, x(0), std::exp(x(1)), r(0), r(1));
    }
    std::printf("fit: nonstructural_mass_kg_m: %.6f\n     edgewise_stiffness_factor: %.6f\n", x(0),
                std::exp(x(1)));
    std::printf("gives omega1/Omega = %.6f, omega2/Omega = %.6f (targets 1.81, 2.73)\n",
                r(0) + target(0), r(1) + target(1));
    return r.lpNorm<Eigen::Infinity>() < 1e-8 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "calibrate_17m: " << e.what() << '\n';
    return 2;
  }
}
