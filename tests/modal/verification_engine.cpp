// The sparse shift-invert engine against the dense reference, and the structure of the
// spectrum (SPEC.md §2.5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "beam/mixed_system.hpp"
#include "core/units.hpp"
#include "modal/campbell.hpp"
#include "modal/eigen_solver.hpp"
#include "models.hpp"
#include "test_util.hpp"

using namespace vawt;

TEST(Engine, SparseEqualsDenseReference) {
  // All terms on, x_alpha and x_n from the shell (every coupling present), 50.6 rpm.
  const beam::BeamModel m = test::sandia_shell_model(24);
  modal::ModalSettings ms;
  ms.modes = 10;
  ms.tolerance = 1e-13;
  const double omega = core::rpm_to_rad_s(50.6);
  for (bool coriolis : {false, true}) {
    ms.coriolis = coriolis;
    modal::SparseModalSolver solver(m);
    const modal::ModalResult sp = solver.solve(omega, ms);
    const modal::ModalResult de = modal::solve_dense(m, omega, ms);
    ASSERT_EQ(sp.modes.size(), de.modes.size());
    for (std::size_t i = 0; i < sp.modes.size(); ++i) {
      // issue: 1e-8 relative
      EXPECT_LT(std::abs(sp.modes[i].lambda - de.modes[i].lambda),
                1e-8 * std::abs(de.modes[i].lambda))
          << "mode " << i + 1 << " coriolis " << coriolis;
      // same shape (MAC 1 to round-off of the dense solver)
      EXPECT_GT(modal::mac(m, sp.modes[i].shape, de.modes[i].shape), 1.0 - 1e-8);
    }
  }
}

TEST(Engine, UndampedEigenvaluesArePurelyImaginary) {
  const beam::BeamModel m = test::sandia_shell_model(368);
  modal::ModalSettings ms;
  ms.modes = 10;
  modal::SparseModalSolver solver(m);
  for (double rpm : {0.0, 25.0, 50.6, 120.0}) {
    const modal::ModalResult r = solver.solve(core::rpm_to_rad_s(rpm), ms);
    for (const auto& mode : r.modes) {
      EXPECT_LT(std::abs(mode.lambda.real()), 1e-8 * std::abs(mode.lambda)) << rpm << " rpm";
      EXPECT_LT(std::abs(mode.damping_ratio), 1e-8);
    }
  }
}

TEST(Engine, ShiftDoesNotChangeTheAnswer) {
  // A real shift sigma changes only the operator (A - sigma E)^-1 E, not the eigenvalues.
  const beam::BeamModel m = test::sandia_shell_model(60);
  modal::ModalSettings a;
  a.modes = 6;
  a.tolerance = 1e-13;
  modal::ModalSettings b = a;
  b.shift = -3.0;  // rad/s; with Coriolis this takes the unsymmetric UMFPACK path
  modal::SparseModalSolver s1(m), s2(m);
  const double omega = core::rpm_to_rad_s(50.6);
  const auto ra = s1.solve(omega, a);
  const auto rb = s2.solve(omega, b);
  for (std::size_t i = 0; i < ra.modes.size(); ++i) {
    EXPECT_LT(std::abs(ra.modes[i].lambda - rb.modes[i].lambda),
              1e-9 * std::abs(ra.modes[i].lambda));
  }
}

TEST(Campbell, ResultsDoNotDependOnTheThreadCount) {
  const beam::BeamModel m = test::sandia_shell_model(80);
  modal::CampbellSettings cs;
  for (double r : modal::sweep_speeds(0, 60, 5))
    cs.rotor_speeds.push_back(core::rpm_to_rad_s(r));
  cs.modal.modes = 6;
  cs.threads = 1;
  const auto one = modal::campbell_sweep(m, cs);
  cs.threads = 2;
  const auto two = modal::campbell_sweep(m, cs);
  for (std::size_t j = 0; j < one.tracked.size(); ++j) {
    for (std::size_t k = 0; k < one.rotor_speed.size(); ++k) {
      // each speed is solved identically whatever thread takes it: bitwise equal
      EXPECT_EQ(one.tracked[j].omega[k], two.tracked[j].omega[k]);
      EXPECT_EQ(one.tracked[j].label[k], two.tracked[j].label[k]);
    }
  }
}

TEST(Engine, MirrorClassesEqualTheWholeBlade) {
  // beam/mixed_system.hpp: the symmetric and antisymmetric subspaces are invariant, so solving
  // them separately must give the whole blade's eigenpairs. Shell section with its own offsets
  // (every coupling present), Coriolis on.
  const beam::BeamModel m = test::sandia_shell_model(120);
  ASSERT_TRUE(beam::is_mirror_symmetric(m));
  modal::ModalSettings whole;
  whole.modes = 12;
  whole.tolerance = 1e-13;
  whole.use_symmetry = false;
  modal::ModalSettings split = whole;
  split.use_symmetry = true;
  modal::SparseModalSolver s1(m), s2(m);
  for (double rpm : {0.0, 50.6, 110.0}) {
    const double omega = core::rpm_to_rad_s(rpm);
    const auto a = s1.solve(omega, whole);
    const auto b = s2.solve(omega, split);
    ASSERT_EQ(a.modes.size(), b.modes.size());
    for (std::size_t i = 0; i < a.modes.size(); ++i) {
      EXPECT_LT(std::abs(a.modes[i].lambda - b.modes[i].lambda),
                1e-10 * std::abs(a.modes[i].lambda))
          << rpm << " rpm, mode " << i + 1;
      EXPECT_GT(modal::mac(m, a.modes[i].shape, b.modes[i].shape), 1.0 - 1e-9);
      // each split mode is exactly symmetric or antisymmetric
      EXPECT_GT(std::abs(modal::label_mode(m, b.modes[i].shape).parity), 1.0 - 1e-9);
    }
  }
}

TEST(Engine, AsymmetricBladeUsesTheWholeSystem) {
  // A blade whose section changes along the span is not mirror-symmetric: the solver must not
  // split it, and its answer must still match the dense reference.
  beam::BeamOptions o;
  o.elements = 24;
  section::SectionProperties a = test::shell_17m(), b = a;
  b.mass *= 1.5;
  b.EI_flat *= 0.7;
  const beam::BeamModel m = beam::build_beam_model(geometry::make_sandia_path({8.365, 5.64, 6.21}),
                                                   section::SectionTable({{0.0, a}, {1.0, b}}), o);
  EXPECT_FALSE(beam::is_mirror_symmetric(m));
  modal::ModalSettings ms;
  ms.modes = 6;
  ms.tolerance = 1e-13;
  modal::SparseModalSolver solver(m);
  const double omega = core::rpm_to_rad_s(50.6);
  const auto sp = solver.solve(omega, ms);
  const auto de = modal::solve_dense(m, omega, ms);
  for (std::size_t i = 0; i < sp.modes.size(); ++i) {
    EXPECT_LT(std::abs(sp.modes[i].lambda - de.modes[i].lambda),
              1e-8 * std::abs(de.modes[i].lambda));
  }
}

TEST(Campbell, ContinuationEqualsTheColdSweep) {
  // The continuation path (eigen_solver.cpp, continue_at: block shift-invert steps from the
  // previous speeds' modes, Rayleigh-Ritz, residual checks) against the cold Arnoldi path on the
  // same sweep: the shell blade with every coupling and Coriolis on, 100-180 rpm by 2 (one run of
  // 41 speeds, CampbellSettings::continuation_chunk = 61: all but the first may come from the
  // continuation; two tracked modes cross at 148 rpm and two at 176), 10 tracked modes + 2.
  // Issue 12: equal to 1e-8. The continuation stops at a backward error of 1e-6, whose eigenvalue
  // error is about its square (Hermitian structure at lambda = i omega); the 1e-8 here is the
  // issue's bound and holds with a margin (3.3e-12 measured on 368 elements). A wrong subspace (a
  // mode missed, another one taken in its place) shifts a frequency by the mode spacing, percents.
  const beam::BeamModel m = test::sandia_shell_model(96);
  modal::CampbellSettings cs;
  for (double r : modal::sweep_speeds(100, 180, 2))
    cs.rotor_speeds.push_back(core::rpm_to_rad_s(r));
  cs.modal.modes = 10;
  cs.threads = 1;
  cs.keep_modes = true;
  const auto cold = modal::campbell_sweep(m, cs);
  cs.continuation = true;
  cs.continuation_chunk = 15;  // 41 speeds: 3 runs, so that the thread check below crosses them
  const auto warm = modal::campbell_sweep(m, cs);
  ASSERT_EQ(cold.tracked.size(), warm.tracked.size());
  for (std::size_t j = 0; j < cold.tracked.size(); ++j) {
    for (std::size_t k = 0; k < cold.rotor_speed.size(); ++k) {
      EXPECT_NEAR(warm.tracked[j].omega[k], cold.tracked[j].omega[k],
                  1e-8 * cold.tracked[j].omega[k])
          << "mode " << j + 1 << " speed " << k;
      // both undamped: round-off of the cold Arnoldi pairs (kUnstableRatio's comment: < 1e-9)
      EXPECT_LT(std::abs(warm.tracked[j].damping[k] - cold.tracked[j].damping[k]), 1e-8);
      EXPECT_EQ(warm.tracked[j].label[k], cold.tracked[j].label[k]);
      EXPECT_EQ(warm.tracked[j].kind[k], cold.tracked[j].kind[k]);
    }
  }
  // The range must hold a crossing of two tracked modes (their order in frequency swaps), or the
  // comparison would not show that the continuation follows modes through one.
  bool crossing = false;
  for (std::size_t a = 0; a < cold.tracked.size(); ++a) {
    for (std::size_t b = a + 1; b < cold.tracked.size(); ++b) {
      const auto& wa = cold.tracked[a].omega;
      const auto& wb = cold.tracked[b].omega;
      for (std::size_t k = 1; k < wa.size(); ++k)
        crossing = crossing || (wa[k - 1] - wb[k - 1]) * (wa[k] - wb[k]) < 0.0;
    }
  }
  EXPECT_TRUE(crossing);
  // and the fast path must be what answered: of the 2 x 38 class solves after the runs' cold
  // starts, 76 were continued (measured); 90 % leaves room for a few fallbacks
  int continued = 0;
  for (const auto& r : warm.modes)
    continued += r.continued;
  for (const auto& r : cold.modes)
    EXPECT_EQ(r.continued, 0);
  std::printf("continued class solves: %d of 76\n", continued);
  EXPECT_GE(continued, 68);
  // and the continuation runs are independent of the thread count: bitwise equal
  for (int threads : {2, 3}) {
    cs.threads = threads;
    const auto warm2 = modal::campbell_sweep(m, cs);
    for (std::size_t j = 0; j < warm.tracked.size(); ++j) {
      for (std::size_t k = 0; k < warm.rotor_speed.size(); ++k)
        EXPECT_EQ(warm.tracked[j].omega[k], warm2.tracked[j].omega[k]) << threads << " threads";
    }
  }
}

TEST(Engine, ContinuationFallsBackToTheColdSolveAtADivergence) {
  // Past the softening divergence (tests/modal/verification_validity.cpp) K is indefinite: the
  // continuation declines (its projected stiffness must be positive definite, and its Ritz values
  // lie on the imaginary axis) and the cold solve, with its classification, answers. The result
  // must be the cold result: same kinds, same eigenvalues.
  const beam::BeamModel m = test::sandia_shell_model(24);
  modal::ModalSettings ms;
  ms.modes = 6;
  modal::SparseModalSolver cold(m), warm(m);
  warm.set_continuation(true);
  bool saw_unstable = false;
  int continued = 0;
  for (double rpm = 0.0; rpm <= 3000.0; rpm += 100.0) {
    const double omega = core::rpm_to_rad_s(rpm);
    const auto a = cold.solve(omega, ms);
    const auto b = warm.solve(omega, ms);
    ASSERT_EQ(a.modes.size(), b.modes.size());
    for (std::size_t i = 0; i < a.modes.size(); ++i) {
      // as sets: the two members of a flutter quadruple kept (-a + i b, a + i b) tie in
      // |lambda - sigma| and may come in either order
      double best = 1e300;
      std::size_t at = 0;
      for (std::size_t j = 0; j < b.modes.size(); ++j) {
        const double d = std::abs(a.modes[i].lambda - b.modes[j].lambda);
        if (d < best) {
          best = d;
          at = j;
        }
      }
      EXPECT_EQ(a.modes[i].kind, b.modes[at].kind) << rpm << " rpm, mode " << i + 1;
      // 1e-8: the bound (see ContinuationEqualsTheColdSweep)
      EXPECT_LT(best, 1e-8 * std::abs(a.modes[i].lambda)) << rpm << " rpm, mode " << i + 1;
      saw_unstable = saw_unstable || a.modes[i].kind != modal::ModeKind::oscillatory;
    }
    // an unstable mode is never the continuation's (its Ritz values lie on the imaginary axis):
    // at an unstable speed the mirror class holding it fell back to the cold solve (the other
    // class may be continued), so at most one of the two classes was continued
    if (a.status() != modal::ModeKind::oscillatory) {
      EXPECT_LT(b.continued, 2) << rpm << " rpm";
    }
    continued += b.continued;
  }
  EXPECT_TRUE(saw_unstable) << "the sweep must reach the divergence for this test to mean anything";
  EXPECT_GT(continued, 0)
      << "the continuation must answer somewhere for this test to mean anything";
}
