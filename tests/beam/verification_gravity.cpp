// Gravity along the rotation axis (beam::BeamOptions::gravity): the static load of the blade's
// weight and the tension it causes, against closed forms.
//
// Inclined straight blade, clamped at both ends, x_alpha = 0: the weight per length m g splits
// into q_perp = m g cos(phi) along e1 and q_par = m g sin(phi) along e3 (-j = cos(phi) e1 +
// sin(phi) e3, SPEC §1). Clamped-clamped under a uniform load (Timoshenko & Gere; Roark, Table
// 8.1 case 2e): mid-span deflection q_perp L^4 / (384 EI), end shear q_perp L / 2, end moment
// q_perp L^2 / 12; the axial bar clamped at both ends carries q_par L / 2 at each end.
//
// Troposkien (Sandia 17-m shape): the hubs carry the blade's weight. The vertical component of the
// internal force (Q1 e1 + tau e3, j = -cos(phi) e1 - sin(phi) e3) at the top hub minus that at the
// bottom hub equals the weight, whatever the rotor speed (centrifugal loads are horizontal).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "beam/beam_model.hpp"
#include "beam/mixed_system.hpp"
#include "core/units.hpp"
#include "modal/eigen_solver.hpp"
#include "models.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

section::SectionProperties plain_section() {
  section::SectionProperties p;
  p.chord = 0.4;
  p.mass = 20.0;
  p.EA = 2e8;
  p.EI_flat = 1e5;
  p.EI_edge = 4e5;
  p.GJ = 5e4;
  p.GA_flat = p.GA_edge = 1e14;  // Euler-Bernoulli: shear deflection ~ 8 EI/(GA L^2) ~ 1e-10
  p.r_alpha = 0.3;
  p.lambda = 0.5;
  p.youngs_modulus = 70e9;
  return p;
}

}  // namespace

TEST(Gravity, InclinedClampedBladeSagsAndLoadsItsEndsAsTheClosedForms) {
  const section::SectionProperties p = plain_section();
  beam::BeamOptions o;
  o.elements = 400;
  o.gravity = core::standard_gravity;
  // From (r 2, z 10) to (r 6, z 0): 10.77 m long, 21.8 deg from the vertical.
  const beam::BeamModel m = beam::build_beam_model(geometry::make_straight_path({2.0, 6.0, 10.0}),
                                                   section::SectionTable({{0.0, p}}), o);
  const double L = m.length();
  const double phi = m.node_point[0].phi;
  const double q_perp = p.mass * o.gravity * std::cos(phi);
  const double q_par = p.mass * o.gravity * std::sin(phi);
  const beam::StaticSolution st = beam::solve_static(m, 0.0, {false, false});
  const int mid = m.elements() / 2;
  const double u_mid = st.yD(6 * mid + beam::kU);
  std::cout << "[ gravity sag ] phi " << core::rad_to_deg(phi) << " deg, u_mid " << u_mid * 1e3
            << " mm (closed form " << q_perp * std::pow(L, 4) / (384.0 * p.EI_flat) * 1e3
            << "), Q1(0) " << st.yF(beam::kQ1) << " N, tau(0) " << st.yF(beam::kTau) << " N\n";
  // The mixed element's nodal values converge as h^2: the sag is off by 1.3e-4 at 200 elements
  // and 3.3e-5 at 400 (measured), so 1e-4 holds at 400 and is far below a wrong factor (a
  // missing cos(phi) is 170 %, a load at the wrong point or end of the order of the load itself).
  EXPECT_REL_NEAR(u_mid, q_perp * std::pow(L, 4) / (384.0 * p.EI_flat), 1e-4, "mid-span sag");
  EXPECT_REL_NEAR(std::abs(st.yF(beam::kQ1)), 0.5 * q_perp * L, 1e-4, "end shear");
  EXPECT_REL_NEAR(std::abs(st.yF(beam::kM2)), q_perp * L * L / 12.0, 1e-4, "end moment");
  EXPECT_REL_NEAR(std::abs(st.yF(beam::kTau)), 0.5 * q_par * L, 1e-4, "end axial force");
  const int n = m.elements();
  EXPECT_REL_NEAR(st.yF(6 * n + beam::kTau), -st.yF(beam::kTau), 1e-4, "axial: antisymmetric");
  // The upper half is in tension (gravity pulls the blade down from the top hub).
  EXPECT_GT(st.yF(beam::kTau), 0.0);
  // Without gravity the same model has no load at rest.
  beam::BeamOptions none = o;
  none.gravity = 0.0;
  const beam::BeamModel m0 = beam::build_beam_model(geometry::make_straight_path({2.0, 6.0, 10.0}),
                                                    section::SectionTable({{0.0, p}}), none);
  EXPECT_EQ(beam::solve_static(m0, 0.0, {false, false}).yD.norm(), 0.0);
}

TEST(Gravity, TroposkienHubsCarryTheBladeWeight) {
  // Equilibrium error of the discrete solution against the mesh: the nodal forces of linear mixed
  // elements on the arc converge as h^2, so the error must fall about 4x per halving of h.
  std::vector<double> errors;
  for (int elements : {184, 368, 736}) {
    beam::BeamOptions o;
    o.elements = elements;
    o.gravity = core::standard_gravity;
    const beam::BeamModel m =
        beam::build_beam_model(geometry::make_sandia_path({8.365, 5.64, 6.21}),
                               section::SectionTable({{0.0, test::shell_17m()}}), o);
    const double weight = m.blade_mass * o.gravity;
    const int n = m.elements();
    auto vertical = [&](const beam::StaticSolution& st, int node) {
      const double phi = m.node_point[static_cast<std::size_t>(node)].phi;
      return st.yF(6 * node + beam::kQ1) * std::cos(phi) +
             st.yF(6 * node + beam::kTau) * std::sin(phi);
    };
    double worst = 0.0;
    for (double rpm : {0.0, 50.6}) {
      const beam::StaticSolution st = beam::solve_static(m, core::rpm_to_rad_s(rpm), {true, true});
      const double carried = vertical(st, 0) - vertical(st, n);
      std::cout << "[ gravity hubs ] " << elements << " elements, " << rpm << " rpm: weight "
                << weight << " N, top - bottom " << carried << " N, tension top "
                << st.yF(beam::kTau) << " N, bottom " << st.yF(6 * n + beam::kTau) << " N\n";
      worst = std::max(worst, std::abs(carried - weight) / weight);
    }
    errors.push_back(worst);
  }
  EXPECT_LT(errors[1], 2e-4);  // measured 8.7e-5 at the thesis's 368 elements
  EXPECT_GT(errors[0] / errors[1], 3.0);
  EXPECT_GT(errors[1] / errors[2], 3.0);
}

TEST(Gravity, BreaksTheMirrorSymmetryAndStiffensTheUpperHalf) {
  beam::BeamOptions o;
  o.elements = 64;
  const auto path = geometry::make_sandia_path({8.365, 5.64, 6.21});
  const section::SectionTable t({{0.0, test::shell_17m()}});
  const beam::BeamModel off = beam::build_beam_model(path, t, o);
  o.gravity = core::standard_gravity;
  const beam::BeamModel on = beam::build_beam_model(path, t, o);
  EXPECT_GT(off.tau0_node1.norm(), 0.0);
  EXPECT_EQ(off.tau0_g.norm(), 0.0);
  // The gravity tension: above the equator larger than below (the upper half hangs from the
  // top hub, the lower one is pressed onto the bottom hub).
  const int n = on.elements();
  EXPECT_GT(on.tau0_g(n / 4), on.tau0_g(3 * n / 4));
  EXPECT_NEAR(on.tau0_g(n / 4) + on.tau0_g(3 * n / 4), 0.0,
              1e-6 * std::abs(on.tau0_g(n / 4)));  // antisymmetric about the equator
}

TEST(Gravity, SparseEngineEqualsTheDenseReferenceWithThePrestress) {
  // Gravity's tension enters the stiffness (KDDg) through both engines' own paths: the saddle-point
  // solver's coefficient (sparse) and rotating_stiffness (dense). The whole blade is solved (no
  // mirror classes). 1e-8: the engines' agreement without gravity (tests/modal).
  beam::BeamOptions o;
  o.elements = 24;
  o.gravity = core::standard_gravity;
  const beam::BeamModel m =
      beam::build_beam_model(geometry::make_sandia_path({8.365, 5.64, 6.21}),
                             section::SectionTable({{0.0, test::shell_17m()}}), o);
  ASSERT_FALSE(beam::is_mirror_symmetric(m));
  modal::ModalSettings ms;
  ms.modes = 8;
  ms.tolerance = 1e-13;
  const double omega = core::rpm_to_rad_s(50.6);
  const modal::ModalResult sp = modal::SparseModalSolver(m).solve(omega, ms);
  const modal::ModalResult de = modal::solve_dense(m, omega, ms);
  ASSERT_EQ(sp.modes.size(), de.modes.size());
  for (std::size_t i = 0; i < sp.modes.size(); ++i) {
    EXPECT_LT(std::abs(sp.modes[i].lambda - de.modes[i].lambda),
              1e-8 * std::abs(de.modes[i].lambda))
        << "mode " << i + 1;
  }
  // ... and gravity's effect on the frequencies is small but not nil for a 17-m blade: its
  // tension (+-1.6 kN) is 5 % of the centrifugal one at 50.6 rpm and antisymmetric along the blade,
  // so its first-order effect cancels (measured: 2.3e-5 at most).
  o.gravity = 0.0;
  const beam::BeamModel m0 =
      beam::build_beam_model(geometry::make_sandia_path({8.365, 5.64, 6.21}),
                             section::SectionTable({{0.0, test::shell_17m()}}), o);
  const modal::ModalResult sp0 = modal::SparseModalSolver(m0).solve(omega, ms);
  double largest = 0.0;
  for (std::size_t i = 0; i < sp.modes.size(); ++i) {
    largest = std::max(largest, std::abs(sp.modes[i].omega / sp0.modes[i].omega - 1.0));
  }
  std::cout << "[ gravity modal ] largest relative frequency change of 8 modes: " << largest
            << "\n";
  EXPECT_GT(largest, 1e-9);
  EXPECT_LT(largest, 1e-2);
}
