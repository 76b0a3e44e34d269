// Straight clamped-clamped blade at rest (kappa = 0, Omega = 0) against closed forms:
//   bending (Euler-Bernoulli, clamped-clamped): omega_n = (beta_n L)^2 sqrt(EI / (m L^4)),
//     beta_n L = 4.730040745, 7.853204624, 10.995607838 (Blevins, Formulas for Natural Frequency
//     and Mode Shape, Table 8-1);
//   torsion: omega_n = (n pi / L) sqrt(GJ / I_p), I_p = m b^2 (x_a^2 + r_a^2);
//   axial: omega_n = (n pi / L) sqrt(EA / m).
// Euler-Bernoulli is approached with a very large GA and a tiny rotary inertia (their effects are
// below 1e-7 here, see the comments at the section), and the mesh convergence rate is fitted.
//
// Expected order: the eigenvalue error of a mixed Galerkin method is bounded by the squares of the
// L2 errors of its two fields (Babuska & Osborn, "Eigenvalue problems", Handbook of Numerical
// Analysis II, 1991, for mixed methods); with continuous linear yD and yF each is O(h^2), so the
// frequencies converge as O(h^4), twice the O(h^2) of a displacement element with linear
// interpolation. Measured (mode 1..3 errors halve by ~16 per mesh doubling) it is 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "beam/beam_model.hpp"
#include "core/units.hpp"
#include "modal/campbell.hpp"
#include "modal/eigen_solver.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

constexpr double kL = 10.0;
const double kBetaL[3] = {4.730040745, 7.853204624, 10.995607838};

section::SectionProperties straight_section() {
  section::SectionProperties p;
  p.chord = 0.4;  // b = 0.2
  p.mass = 20.0;
  p.EA = 2e8;
  p.EI_flat = 1e5;
  p.EI_edge = 4e5;
  p.GJ = 5e4;
  // Shear: the Timoshenko correction is ~ (beta L)^2 EI / (GA L^2) / 2 ~ 3e-9 for mode 3 edgewise.
  p.GA_flat = p.GA_edge = 1e14;
  // Rotary inertia: b^2 r_a^2 = 4e-8 m^2 (r_a b = 0.2 mm): the edgewise correction is
  // ~ (beta L)^2 (r_a b / L)^2 / 2 ~ 2.4e-8 for mode 3; flatwise rotary inertia (1 - lambda) is
  // 1e-6.
  p.r_alpha = 0.0002 / 0.2;
  p.lambda = 1.0 - 1e-6;
  p.x_alpha = 0.0;
  p.x_n = 0.0;
  p.youngs_modulus = 70e9;
  return p;
}

struct Families {
  std::vector<double> flat, edge, torsion, axial;
};

Families straight_modes(int elements) {
  beam::BeamOptions o;
  o.elements = elements;
  const section::SectionProperties p = straight_section();
  const beam::BeamModel m = beam::build_beam_model(geometry::make_straight_path({2.0, 2.0, kL}),
                                                   section::SectionTable({{0.0, p}}), o);
  modal::ModalSettings ms;
  ms.modes = 16;
  ms.tolerance = 1e-13;
  modal::SparseModalSolver solver(m);
  const modal::ModalResult r = solver.solve(0.0, ms);
  Families f;
  for (const auto& mode : r.modes) {
    const modal::ModeLabel lab = modal::label_mode(m, mode.shape);
    std::vector<double>* fam = lab.family == "flatwise"    ? &f.flat
                               : lab.family == "edgewise"  ? &f.edge
                               : lab.family == "torsional" ? &f.torsion
                                                           : &f.axial;
    // the families are uncoupled on a straight blade at rest
    EXPECT_GT(*std::max_element(lab.share, lab.share + 4), 1.0 - 1e-9);
    fam->push_back(mode.omega);
  }
  return f;
}

struct Exact {
  std::vector<double> flat, edge, axial;
};

Exact exact_modes() {
  const section::SectionProperties p = straight_section();
  Exact e;
  for (int n = 0; n < 3; ++n) {
    e.flat.push_back(kBetaL[n] * kBetaL[n] * std::sqrt(p.EI_flat / (p.mass * std::pow(kL, 4))));
    e.edge.push_back(kBetaL[n] * kBetaL[n] * std::sqrt(p.EI_edge / (p.mass * std::pow(kL, 4))));
    e.axial.push_back((n + 1) * core::pi / kL * std::sqrt(p.EA / p.mass));
  }
  return e;
}

}  // namespace

TEST(StraightBlade, FrequenciesMatchClosedFormsAtConvergence) {
  const Families f = straight_modes(200);
  const Exact e = exact_modes();
  ASSERT_GE(f.flat.size(), 3u);
  ASSERT_GE(f.edge.size(), 3u);
  for (int n = 0; n < 3; ++n) {
    EXPECT_REL_NEAR(f.flat[static_cast<std::size_t>(n)], e.flat[static_cast<std::size_t>(n)], 1e-3,
                    "issue: 0.1 % at convergence");
    EXPECT_REL_NEAR(f.edge[static_cast<std::size_t>(n)], e.edge[static_cast<std::size_t>(n)], 1e-3,
                    "issue: 0.1 % at convergence");
  }
  // Torsion and axial modes sit far above the bending ones: solve them on the same blade with
  // bending stiffened out of the way (the families are uncoupled, so this changes nothing else).
  section::SectionProperties stiff = straight_section();
  stiff.EI_flat = stiff.EI_edge = 1e12;
  stiff.r_alpha = 0.01 / 0.2;  // a torsional inertia of its own: b r_a = 1 cm
  beam::BeamOptions o;
  o.elements = 200;
  const beam::BeamModel ms_model = beam::build_beam_model(
      geometry::make_straight_path({2.0, 2.0, kL}), section::SectionTable({{0.0, stiff}}), o);
  modal::ModalSettings ms;
  ms.modes = 8;
  ms.tolerance = 1e-13;
  modal::SparseModalSolver solver(ms_model);
  const modal::ModalResult r = solver.solve(0.0, ms);
  std::vector<double> tors, ax;
  for (const auto& mode : r.modes) {
    const auto lab = modal::label_mode(ms_model, mode.shape);
    if (lab.family == "torsional") tors.push_back(mode.omega);
    if (lab.family == "axial") ax.push_back(mode.omega);
  }
  ASSERT_GE(tors.size(), 3u);
  ASSERT_GE(ax.size(), 2u);
  const double b = stiff.semichord();
  const double Ip = stiff.mass * b * b * stiff.r_alpha * stiff.r_alpha;
  for (std::size_t n = 0; n < 3; ++n) {
    const double exact = (static_cast<double>(n) + 1) * core::pi / kL * std::sqrt(stiff.GJ / Ip);
    EXPECT_REL_NEAR(tors[n], exact, 1e-3, "issue: 0.1 % at convergence");
  }
  for (std::size_t n = 0; n < 2; ++n) {
    EXPECT_REL_NEAR(ax[n], e.axial[n], 1e-3, "issue: 0.1 % at convergence");
  }
}

TEST(StraightBlade, ConvergenceRateIsFourthOrder) {
  // Fitted log-log slope over 10, 20, 40, 80 elements for the third flatwise and edgewise modes
  // (the most demanding of the first three); finer meshes reach the 1e-8 floor of the shear and
  // rotary-inertia terms left in the model.
  const Exact e = exact_modes();
  std::vector<double> h, err_flat, err_edge;
  for (int n : {10, 20, 40, 80}) {
    const Families f = straight_modes(n);
    h.push_back(kL / n);
    err_flat.push_back(std::abs(f.flat[2] - e.flat[2]) / e.flat[2]);
    err_edge.push_back(std::abs(f.edge[2] - e.edge[2]) / e.edge[2]);
  }
  auto slope = [&](const std::vector<double>& err) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) {
      const double x = std::log(h[i]);
      const double y = std::log(err[i]);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
  };
  const double pf = slope(err_flat);
  const double pe = slope(err_edge);
  std::cout << "[ convergence ] flatwise 3rd-mode errors";
  for (double x : err_flat)
    std::cout << ' ' << x;
  std::cout << " -> order " << pf << "; edgewise order " << pe << "\n";
  EXPECT_NEAR(pf, 4.0, 0.2);  // theory 4 (see the header); a four-mesh fit is good to ~5 %
  EXPECT_NEAR(pe, 4.0, 0.2);
}
