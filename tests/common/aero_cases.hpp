#pragma once
/// \file
/// Aerodynamic cases shared by the tests.
#include <memory>

#include "aero/vortex_model.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

namespace vawt::test {

/// Strickland's VDART3 rotor (thesis §3.3): troposkien H = 2 m, R = 1 m, C = 0.135 m, 2 blades,
/// 5 elements, Omega = 45 rad/s, U = 9 m/s.
inline aero::AeroParams vdart3(bool fixed_reynolds) {
  aero::AeroParams p;
  p.path = geometry::make_troposkien_path(geometry::TroposkienSpec{1.0, 1.0});
  p.blades = 2;
  p.elements = 5;
  p.chord = 0.135;
  if (fixed_reynolds) {
    auto t = std::make_shared<aero::AirfoilTable>(
        aero::load_airfoil(shared_path("data/airfoils/owensaero/NACA_0012.dat")));
    t->override_reynolds(3.6e5);  // mislabelled 3.6e6 (data README)
    p.airfoil = t;
    p.fixed_reynolds = true;
    p.reynolds = 3e5;
  } else {
    p.airfoil = std::make_shared<aero::AirfoilTable>(
        aero::load_airfoil(shared_path("data/airfoils/cactus/NACA_0015.dat")));
  }
  return p;
}

/// A thin-airfoil table: CL = 2 pi alpha, no drag, no moment, every degree from -180 to 180, one
/// Reynolds number (1e6): its lift slope is exact, so lifting-line and gradient checks have a
/// closed form.
inline aero::AirfoilTable linear_lift_table() {
  aero::AirfoilTable::Block blk;
  blk.reynolds = 1e6;
  for (int d = -180; d <= 180; ++d) {
    blk.alpha.push_back(core::deg_to_rad(d));
    blk.cl.push_back(2 * core::pi * core::deg_to_rad(d));
    blk.cd.push_back(0.0);
    blk.cm.push_back(0.0);
  }
  return aero::AirfoilTable("linear 2 pi", {blk});
}

inline aero::OperatingPoint vdart3_op(int steps_per_rev) {
  return {45.0, 9.0, core::two_pi / (45.0 * steps_per_rev)};
}

/// The DOE-Sandia 17-m rotor, NACA 0015, at 50.6 rpm.
inline aero::AeroParams sandia17m(int elements) {
  aero::AeroParams p;
  p.path = geometry::make_sandia_path({8.365, 5.64, 6.21});
  p.blades = 2;
  p.elements = elements;
  p.chord = 0.61;
  p.airfoil = std::make_shared<aero::AirfoilTable>(
      aero::load_airfoil(shared_path("data/airfoils/cactus/NACA_0015.dat")));
  return p;
}

/// CP averaged over the last revolution.
inline double run_cp(const aero::AeroParams& p, double tsr, int steps_per_rev, int revs) {
  const double omega = core::rpm_to_rad_s(50.6);
  const double u = p.path->max_radius() * omega / tsr;
  aero::VortexModel m(p, {omega, u, core::two_pi / (omega * steps_per_rev)});
  double sum = 0.0;
  for (int n = 0; n < steps_per_rev * revs; ++n) {
    m.step();
    if (n >= steps_per_rev * (revs - 1)) sum += m.power();
  }
  return sum / steps_per_rev / (0.5 * p.air_density * m.swept_area() * u * u * u);
}

}  // namespace vawt::test
