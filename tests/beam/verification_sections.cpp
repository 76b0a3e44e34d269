// The section -> beam hand-over (SPEC §2.2: every stiffness about the shear centre, the reference
// axis) on a straight clamped-clamped blade at rest, against closed forms.
//
// Offset neutral axis: a beam whose neutral (tension) centre and mass centre both lie a distance e
// from its reference axis is the same beam as one described about its centroid, so its edgewise
// bending frequencies are Euler-Bernoulli's with the centroidal stiffness,
//     omega_n = (beta_n L)^2 sqrt(EIyy_c / (m L^4)),  beta_1 L = 4.730040745, beta_2 L
//     = 7.853204624
// (Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1), for every e. (Pure bending
// about the centroid leaves the centroid's fibre unstretched: w = -e chi1 at the reference axis,
// and with the mass centre there too the mode carries no axial inertia.) Feeding EIyy_c where
// SPEC wants EIyy = EIyy_c + EA e^2 would give sqrt(1 - e^2 EA/EIyy_c) of it: 0.45 at the largest
// e here.
//
// Strain recovery: beam::axial_strain (from the generalized forces) equals the strain of the
// displacement field, eps = (w' - kappa u) + x (chi1' + kappa alpha) - y chi2', at element
// midpoints of a statically loaded blade.
#include <gtest/gtest.h>

#include <cmath>

#include "beam/beam_model.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "modal/campbell.hpp"
#include "modal/eigen_solver.hpp"
#include "section/spec.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

constexpr double kL = 10.0;
constexpr double kBetaL[2] = {4.730040745, 7.853204624};

/// A section whose neutral and mass centres sit x_n semichords from the reference axis, with a
/// centroidal edgewise stiffness EI_c; shear and rotary inertia out of the way (as in
/// tests/modal/verification_straight_beam.cpp: their effects are below 1e-7).
section::SectionProperties offset_section(double x_n) {
  section::SectionProperties p;
  p.chord = 0.4;  // b = 0.2
  p.mass = 20.0;
  p.EA = 2e8;
  p.EI_flat = 1e5;
  p.EI_edge = 4e5;  // centroidal (section/properties.hpp)
  p.GJ = 5e4;
  p.GA_flat = p.GA_edge = 1e14;
  p.r_alpha = 0.001;
  p.lambda = 1.0 - 1e-6;
  p.x_n = x_n;
  p.x_alpha = x_n;
  p.youngs_modulus = 70e9;
  return p;
}

std::vector<double> edgewise_frequencies(const section::SectionProperties& p) {
  beam::BeamOptions o;
  o.elements = 200;
  const beam::BeamModel m = beam::build_beam_model(geometry::make_straight_path({2.0, 2.0, kL}),
                                                   section::SectionTable({{0.0, p}}), o);
  modal::ModalSettings ms;
  ms.modes = 8;
  ms.tolerance = 1e-13;
  const modal::ModalResult r = modal::SparseModalSolver(m).solve(0.0, ms);
  std::vector<double> edge;
  for (const auto& mode : r.modes) {
    if (modal::label_mode(m, mode.shape).family == "edgewise") edge.push_back(mode.omega);
  }
  return edge;
}

}  // namespace

TEST(OffsetNeutralAxis, EdgewiseFrequencyIsEulerBernoulliWithTheCentroidalStiffness) {
  // e = b x_n up to 4 cm: EA e^2 = 0.8 EIyy_c at the largest, where the old hand-over gave 0.45x.
  for (double x_n : {0.0, 0.1, -0.1, 0.2, -0.2}) {
    const section::SectionProperties p = offset_section(x_n);
    const std::vector<double> edge = edgewise_frequencies(p);
    ASSERT_GE(edge.size(), 2u) << "x_n = " << x_n;
    for (std::size_t n = 0; n < 2; ++n) {
      const double exact =
          kBetaL[n] * kBetaL[n] * std::sqrt(p.EI_edge / (p.mass * std::pow(kL, 4)));
      // 0.1 %: the 200-element mesh's converged accuracy on the same beam at e = 0
      // (tests/modal/verification_straight_beam.cpp).
      EXPECT_REL_NEAR(edge[n], exact, 1e-3, "edgewise mode") << "x_n = " << x_n;
    }
  }
}

TEST(OffsetNeutralAxis, DirectSectionAboutTheShearCentreIsMovedToTheNeutralCentre) {
  const double x_n = -0.2;
  const section::SectionProperties c = offset_section(x_n);
  const double e = c.semichord() * x_n;
  section::SectionSpec spec;
  spec.kind = section::SectionSpec::Kind::kDirect;
  spec.where = "section";
  spec.direct.props = c;
  spec.direct.props.EI_edge = c.EI_edge + c.EA * e * e;  // the same stiffness about the SC
  spec.direct.radius_of_gyration = c.r_alpha * c.semichord();
  const section::SectionProperties built = section::build_section(spec).props;
  EXPECT_REL_NEAR(built.EI_edge, c.EI_edge, 1e-12, "EIyy_c = EIyy - EA e^2");
  // ... and given about the neutral centre, it is taken as it is
  spec.edgewise_axis = section::StiffnessAxis::kNeutralCentre;
  spec.direct.props.EI_edge = c.EI_edge;
  EXPECT_EQ(section::build_section(spec).props.EI_edge, c.EI_edge);
  // an edgewise stiffness about the shear centre below the parallel-axis term is no section
  spec.edgewise_axis = section::StiffnessAxis::kShearCentre;
  spec.direct.props.EI_edge = 0.5 * c.EA * e * e;
  EXPECT_THROW(section::build_section(spec), core::InputError);
}

TEST(StrainRecovery, EqualsTheStrainOfTheDisplacementField) {
  // A straight clamped-clamped blade (kappa = 0) under uniform loads along e1, e2 and e3, with the
  // neutral centre off the reference axis so that tau and M1 couple.
  section::SectionProperties p = offset_section(-0.2);
  p.GA_flat = p.GA_edge = 1e10;
  beam::BeamOptions o;
  o.elements = 400;
  const beam::BeamModel m = beam::build_beam_model(geometry::make_straight_path({2.0, 2.0, kL}),
                                                   section::SectionTable({{0.0, p}}), o);
  const int n = m.elements();
  const double h = kL / n;
  Eigen::VectorXd load = Eigen::VectorXd::Zero(m.nD());
  for (int i = 1; i < n; ++i) {  // consistent nodal loads of uniform f1, f2, f3 [N/m]
    load(6 * (i - 1) + beam::kU) = 300.0 * h;
    load(6 * (i - 1) + beam::kV) = 800.0 * h;
    load(6 * (i - 1) + beam::kW) = 500.0 * std::sin(core::pi * (i * h) / kL) * h;
  }
  const beam::StaticSolution st = beam::solve_static(m, 0.0, {false, false}, load);
  const double y = 0.03;
  double worst = 0.0, scale = 0.0;
  for (int k = 0; k < n; ++k) {
    auto d = [&](int comp) { return (st.yD(6 * (k + 1) + comp) - st.yD(6 * k + comp)) / h; };
    auto f = [&](int comp) { return 0.5 * (st.yF(6 * (k + 1) + comp) + st.yF(6 * k + comp)); };
    for (double x : {p.x_te, 0.0, p.x_te + p.chord}) {
      const double kinematic = d(beam::kW) + x * d(beam::kChi1) - y * d(beam::kChi2);
      const double recovered =
          beam::axial_strain(p, f(beam::kTau), f(beam::kM1), f(beam::kM2), x, y);
      worst = std::max(worst, std::abs(recovered - kinematic));
      scale = std::max(scale, std::abs(kinematic));
    }
  }
  std::cout << "[ strain recovery ] max |recovered - kinematic| = " << worst << " of max " << scale
            << "\n";
  // Both are O(h^2)-accurate midpoint values of the same field (linear yF and yD): at h = 2.5 cm
  // they agree to far better than 1 % of the largest strain, while a wrong sign of either bending
  // term is an error of the order of the strain itself.
  EXPECT_LT(worst, 1e-2 * scale);
}
