// The eigen engine outside its validity (issue 13, item 3; README "Validity limits of the eigen
// engine"): divergence and flutter reported as such, both engines selecting the same eigenvalues at
// extreme speeds, no lost modes, and no unconverged pair passed off as a frequency.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "modal/campbell.hpp"
#include "modal/eigen_solver.hpp"
#include "models.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

/// The 17-m shell blade, 24 elements (a dense solve takes ~0.05 s).
const beam::BeamModel& blade24() {
  static const beam::BeamModel m = test::sandia_shell_model(24);
  return m;
}

}  // namespace

TEST(Validity, DivergenceIsARealPairAsTheSymmetricEigenproblemPredicts) {
  // Coriolis off, the system is M y'' + K y = 0 with K symmetric: lambda^2 = -mu for the
  // eigenvalues mu of K phi = mu M phi (Eigen's generalized self-adjoint solver on the dense
  // condensed K: a route with no state space, no Arnoldi and no shift-invert). A negative mu is a
  // divergence: lambda = +-sqrt(-mu) real, reported as omega = 0 with the growth rate |lambda|.
  // The 17-m shell blade diverges from about 1000 rpm (centrifugal softening beyond the elastic
  // and tension stiffness); at 5000 rpm most of the lowest modes have.
  const beam::BeamModel& m = blade24();
  const double omega = core::rpm_to_rad_s(5000.0);
  modal::ModalSettings ms;
  ms.modes = 8;
  ms.coriolis = false;
  ms.tolerance = 1e-13;
  const Eigen::MatrixXd K =
      beam::condensed_stiffness_dense(m, beam::rotating_stiffness(m, omega, ms.terms));
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(0.5 * (K + K.transpose()),
                                                                      Eigen::MatrixXd(m.M));
  std::vector<double> mu(ges.eigenvalues().data(),
                         ges.eigenvalues().data() + ges.eigenvalues().size());
  std::sort(mu.begin(), mu.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  int negative = 0;
  for (int i = 0; i < ms.modes; ++i)
    negative += mu[static_cast<std::size_t>(i)] < 0.0;
  ASSERT_GE(negative, 2) << "the case must contain divergences";
  ASSERT_LT(negative, ms.modes) << "and oscillating modes";

  modal::SparseModalSolver solver(m);
  for (const modal::ModalResult& r : {solver.solve(omega, ms), modal::solve_dense(m, omega, ms)}) {
    ASSERT_EQ(r.modes.size(), static_cast<std::size_t>(ms.modes));
    EXPECT_NE(r.status(), modal::ModeKind::oscillatory);
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
      const modal::Mode& md = r.modes[i];
      const double expect = std::sqrt(std::abs(mu[i]));
      // measured: sparse 1e-10, the dense unsymmetric EigenSolver on A 2.6e-8 (its error grows
      // with |A| ~ Omega^2 and the non-normality of A; 1.05e-7 with the edgewise stiffness about
      // the shear centre), so 5e-7: the engines' agreement measured from 2000 to 6000 rpm
      EXPECT_REL_NEAR(std::abs(md.lambda), expect, 5e-7, "two routes, dense round-off");
      if (mu[i] < 0.0) {
        EXPECT_EQ(md.kind, modal::ModeKind::divergence) << "mode " << i + 1;
        EXPECT_EQ(md.omega, 0.0);
        EXPECT_NEAR(md.damping_ratio, -1.0, 1e-9);  // lambda = +a: growing
      } else {
        EXPECT_EQ(md.kind, modal::ModeKind::oscillatory) << "mode " << i + 1;
        EXPECT_REL_NEAR(md.omega, expect, 5e-7, "two routes, dense round-off");
      }
      std::cout << "[ 5000 rpm ] mode " << i + 1 << " " << modal::to_string(md.kind) << " |lambda| "
                << std::abs(md.lambda) << " 1/s, residual " << md.residual << "\n";
    }
  }
}

TEST(Validity, SparseAndDenseSelectTheSameEigenvaluesAtExtremeSpeeds) {
  // Issue 13: at 5000 rpm and above `--dense` and the sparse engine disagreed. Cause: the dense
  // reference took the eigenvalues of smallest |Im lambda|, so every real pair (omega = 0), however
  // far from the origin, came first, while shift-invert Arnoldi converges to the eigenvalues
  // nearest the shift in |lambda - sigma|. Now both select by |lambda - sigma|. With Coriolis the
  // spectrum also holds flutter quadruples +-a +-i b (two modes merged).
  const beam::BeamModel& m = blade24();
  modal::ModalSettings ms;
  ms.modes = 8;
  ms.tolerance = 1e-13;
  modal::SparseModalSolver solver(m);
  int unstable = 0;
  for (double rpm : {2000.0, 5000.0, 6000.0}) {
    for (bool coriolis : {false, true}) {
      ms.coriolis = coriolis;
      const double omega = core::rpm_to_rad_s(rpm);
      const modal::ModalResult sp = solver.solve(omega, ms);
      const modal::ModalResult de = modal::solve_dense(m, omega, ms);
      ASSERT_EQ(sp.modes.size(), de.modes.size());
      for (std::size_t i = 0; i < sp.modes.size(); ++i) {
        // The same set of eigenvalues (the two members a + i b, -a + i b of a flutter quadruple
        // have equal |lambda| and come in either order): to the dense solver's round-off, which
        // grows with |A| ~ Omega^2 (measured 1.4e-7 relative at 6000 rpm; BENCHMARKS.md: 1e-9 at
        // 50.6 rpm).
        const std::complex<double> l = sp.modes[i].lambda;
        const auto near = std::min_element(de.modes.begin(), de.modes.end(),
                                           [&](const modal::Mode& a, const modal::Mode& b) {
                                             return std::abs(a.lambda - l) < std::abs(b.lambda - l);
                                           });
        EXPECT_LT(std::abs(near->lambda - l), 5e-7 * std::abs(l))
            << rpm << " rpm, coriolis " << coriolis << ", mode " << i + 1 << ": sparse " << l
            << ", dense " << near->lambda;
        EXPECT_EQ(sp.modes[i].kind, near->kind) << rpm << " rpm, mode " << i + 1;
        EXPECT_REL_NEAR(std::abs(de.modes[i].lambda), std::abs(l), 5e-7, "the same order");
        unstable += sp.modes[i].kind != modal::ModeKind::oscillatory;
      }
    }
  }
  EXPECT_GT(unstable, 0);
}

TEST(Validity, FlutterIsAQuadrupleReportedAsTwoUnstableModes) {
  // Coriolis on, 3000 rpm: two modes merge into lambda = +-a +-i b (the undamped gyroscopic system
  // is Hamiltonian: its spectrum is symmetric under lambda -> -lambda and conjugation). Both
  // members with Im > 0 are kept, with the same omega and opposite damping ratios.
  modal::ModalSettings ms;
  ms.modes = 6;
  modal::SparseModalSolver solver(blade24());
  const modal::ModalResult r = solver.solve(core::rpm_to_rad_s(3000.0), ms);
  std::vector<const modal::Mode*> fl;
  for (const auto& md : r.modes) {
    if (md.kind == modal::ModeKind::flutter) fl.push_back(&md);
  }
  ASSERT_EQ(fl.size(), 2u);
  EXPECT_REL_NEAR(fl[0]->omega, fl[1]->omega, 1e-9, "one quadruple");
  EXPECT_NEAR(fl[0]->damping_ratio + fl[1]->damping_ratio, 0.0, 1e-9);
  EXPECT_GT(std::abs(fl[0]->damping_ratio), 0.1);
  EXPECT_EQ(r.status(), modal::ModeKind::divergence);  // mode 1 has diverged at 3000 rpm
}

TEST(Validity, NoModeIsLostWhenAShiftSplitsARealPair) {
  // With a real shift sigma the two members of a real pair +-a lie at different distances
  // |a - sigma| and |a + sigma|: the nearest 2 nev Ritz values can hold -a without +a, and keeping
  // one member per pair (the one with Im >= 0, or a >= 0) then lost that mode without a word.
  // Both engines must return the modes asked for, the same ones.
  const beam::BeamModel& m = blade24();
  modal::ModalSettings ms;
  ms.modes = 6;
  ms.coriolis = false;
  ms.tolerance = 1e-13;
  const double omega = core::rpm_to_rad_s(5000.0);
  modal::SparseModalSolver solver(m);
  int tried = 0;
  for (double shift : {-40.0, -120.0, -300.0}) {
    ms.shift = shift;
    const modal::ModalResult sp = solver.solve(omega, ms);
    const modal::ModalResult de = modal::solve_dense(m, omega, ms);
    ASSERT_EQ(sp.modes.size(), static_cast<std::size_t>(ms.modes)) << "shift " << shift;
    ASSERT_EQ(de.modes.size(), static_cast<std::size_t>(ms.modes)) << "shift " << shift;
    for (std::size_t i = 0; i < sp.modes.size(); ++i) {
      EXPECT_LT(std::abs(sp.modes[i].lambda - de.modes[i].lambda),
                5e-7 * std::abs(de.modes[i].lambda))
          << "shift " << shift << ", mode " << i + 1;  // dense round-off, as above
    }
    ++tried;
  }
  EXPECT_EQ(tried, 3);
}

TEST(Validity, AnUnconvergedPairIsRejectedNotReported) {
  // A tolerance of 0.5 with a small subspace lets Spectra stop on Ritz pairs far from converged:
  // before the residual check this 120-element blade came back with two spurious 0 Hz "modes" and
  // every frequency above them shifted by one or two places (measured: 31.5 rad/s reported for
  // 51.3). Whatever the engine returns must be right (to 1e-6 of the converged frequencies) or be
  // refused with a NumericalError that names the speed: the residual check of every pair against
  // the unshifted descriptor equations.
  const beam::BeamModel m = test::sandia_shell_model(120);
  modal::ModalSettings good;
  good.modes = 10;
  modal::ModalSettings loose = good;
  loose.tolerance = 0.5;
  loose.subspace = 22;
  const double omega = core::rpm_to_rad_s(50.6);
  modal::SparseModalSolver solver(m);
  const modal::ModalResult ref = solver.solve(omega, good);
  for (const auto& md : ref.modes)
    EXPECT_LT(md.residual, 1e-8) << "a converged pair";  // measured up to 1.5e-9
  try {
    const modal::ModalResult r = solver.solve(omega, loose);
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
      EXPECT_REL_NEAR(r.modes[i].omega, ref.modes[i].omega, 1e-6, "an accepted pair is right");
    }
  } catch (const core::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("residual"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Omega = 5.29"), std::string::npos) << e.what();
  }
}

TEST(Validity, CampbellMarksUnstableSpeeds) {
  // The status per speed and tracked mode that campbell.csv writes.
  modal::CampbellSettings cs;
  for (double rpm : {50.0, 5000.0})
    cs.rotor_speeds.push_back(core::rpm_to_rad_s(rpm));
  cs.modal.modes = 4;
  const modal::CampbellResult r = modal::campbell_sweep(blade24(), cs);
  int unstable_at[2] = {0, 0};
  for (const auto& t : r.tracked) {
    ASSERT_EQ(t.kind.size(), 2u);
    for (int k = 0; k < 2; ++k)
      unstable_at[k] += t.kind[static_cast<std::size_t>(k)] != modal::ModeKind::oscillatory;
  }
  EXPECT_EQ(unstable_at[0], 0);
  EXPECT_GT(unstable_at[1], 0);
}
