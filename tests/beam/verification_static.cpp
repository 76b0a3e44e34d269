// Static centrifugal solution of an exact troposkien (SPEC.md §1-2): a perfectly flexible string
// spinning about its axis carries the centrifugal load by tension alone, so the beam's linear
// static solution must give the closed-form tension (Blackwell & Reis, eqs. 2.5-2.6) and only
// small bending stresses (from the clamped ends and the blade's stretch).
#include <gtest/gtest.h>

#include <cmath>

#include "beam/beam_model.hpp"
#include "core/units.hpp"
#include "models.hpp"
#include "test_util.hpp"

using namespace vawt;

TEST(TroposkienStatic, TensionMatchesClosedFormAndBendingIsSmall) {
  beam::BeamOptions o;
  o.elements = 200;
  o.tension = beam::TensionModel::kStatic;
  // 17-m-sized troposkien, the centred 17-m shell section (x_alpha = 0: no moment loads)
  auto path = geometry::make_troposkien_path(geometry::TroposkienSpec{8.365, 7.934});
  const section::SectionProperties p = test::shell_17m(true);
  const beam::BeamModel m = beam::build_beam_model(path, section::SectionTable({{0.0, p}}), o);
  const double omega = core::rpm_to_rad_s(50.6);
  const beam::StaticSolution st = beam::solve_static(m, omega, {false, false});
  const auto& tp = *path->troposkien();
  const double h = 0.5 * path->height();
  double worst_tau = 0.0, max_axial = 0.0, max_bending = 0.0;
  const double y_max = 0.5 * 0.15 * p.chord;  // half thickness
  for (int i = 0; i <= m.elements(); ++i) {
    const double tau = st.yF(6 * i + beam::kTau);
    const double closed = p.mass * omega * omega *
                          geometry::troposkien_tension_per_mass_omega2(
                              tp, h, m.node_point[static_cast<std::size_t>(i)].r);
    worst_tau = std::max(worst_tau, std::abs(tau - closed) / closed);
    const double M1 = st.yF(6 * i + beam::kM1);
    const double M2 = st.yF(6 * i + beam::kM2);
    max_axial = std::max(max_axial, std::abs(p.youngs_modulus * tau / p.EA));
    for (double x : {p.x_te, p.x_te + p.chord}) {
      for (double y : {-y_max, y_max}) {
        max_bending = std::max(max_bending, std::abs(beam::axial_stress(p, 0.0, M1, M2, x, y)));
      }
    }
  }
  std::cout << "[ troposkien static ] max |tau - closed form| / closed form = " << worst_tau
            << ", max axial stress " << max_axial / 1e6 << " MPa, max bending stress "
            << max_bending / 1e6 << " MPa\n";
  EXPECT_LT(worst_tau, 0.01);  // the 1 %
  EXPECT_LT(max_bending, 0.1 * max_axial);
  // The model's own pre-tension (kAuto picks the closed form for an exact troposkien) agrees.
  beam::BeamOptions a = o;
  a.tension = beam::TensionModel::kAuto;
  const beam::BeamModel ma = beam::build_beam_model(path, section::SectionTable({{0.0, p}}), a);
  EXPECT_EQ(ma.tension_used, beam::TensionModel::kClosedForm);
  for (int i = 0; i <= m.elements(); i += 20) {
    EXPECT_REL_NEAR(m.tau0_node1(i), ma.tau0_node1(i), 0.01, "static vs closed-form tension");
  }
}

TEST(TroposkienStatic, TensionConvergesWithTheMesh) {
  // The tension error falls as the mesh is refined (linear elements: O(h^2) in the interior).
  auto path = geometry::make_troposkien_path(geometry::TroposkienSpec{5.0, 5.0});
  const section::SectionProperties p = test::shell_17m(true);
  const auto& tp = *path->troposkien();
  auto err = [&](int n) {
    beam::BeamOptions o;
    o.elements = n;
    o.tension = beam::TensionModel::kStatic;
    const beam::BeamModel m = beam::build_beam_model(path, section::SectionTable({{0.0, p}}), o);
    const double mid = m.tau0_node1(n / 2);
    const double closed = p.mass * geometry::troposkien_tension_per_mass_omega2(tp, 5.0, 5.0);
    return std::abs(mid - closed) / closed;
  };
  const double e20 = err(20), e80 = err(80);
  std::cout << "[ equator tension error ] 20 elements " << e20 << ", 80 elements " << e80 << "\n";
  EXPECT_LT(e80, e20);
  EXPECT_LT(e80, 2e-3);
}
