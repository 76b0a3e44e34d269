// Newmark average-acceleration integration of the mixed-FEM blade (SPEC.md §4, thesis §4.2.1),
// checked against properties of the exact scheme and closed-form solutions:
//  - energy: for M y'' + C y' + K y = 0 with C skew (Coriolis) the trapezoidal rule conserves
//    1/2 y'^T M y' + 1/2 y^T K y exactly (E_{n+1} - E_n = -h v_mid^T C v_mid = 0), so only
//    round-off may change it (Hughes, The Finite Element Method, §9.1.3);
//  - a damped mode under a harmonic load: the steady modal amplitude
//    p / sqrt((w^2 - W^2)^2 + (2 zeta w W)^2) of a single-degree-of-freedom oscillator, with
//    zeta = beta w / 2 for the stiffness-proportional damping beta K;
//  - a constant load: the damped response converges to the static solution.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "beam/newmark.hpp"
#include "core/units.hpp"
#include "modal/eigen_solver.hpp"
#include "models.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

/// Real, M-normalized shape of mode k on the D dofs (the model at rest, no Coriolis: real modes).
Eigen::VectorXd real_mode(const beam::BeamModel& m, int k, double* omega) {
  modal::ModalSettings ms;
  ms.modes = k + 1;
  ms.coriolis = false;
  const modal::ModalResult r = modal::SparseModalSolver(m).solve(0.0, ms);
  const Eigen::VectorXcd& full = r.modes[static_cast<std::size_t>(k)].shape;
  Eigen::Index big = 0;
  full.cwiseAbs().maxCoeff(&big);
  Eigen::VectorXd phi =
      (full.segment(6, m.nD()) * std::conj(full(big) / std::abs(full(big)))).real();
  phi /= std::sqrt(phi.dot(m.M * phi));
  *omega = r.modes[static_cast<std::size_t>(k)].omega;
  return phi;
}

}  // namespace

TEST(Newmark, UndampedUnforcedKeepsItsEnergyWithCoriolis) {
  const beam::BeamModel m = test::sandia_shell_model(46);
  const double omega = core::rpm_to_rad_s(50.6);
  beam::NewmarkSettings ns;
  ns.omega = omega;
  ns.dt = 0.005;
  ns.beta = 0.0;
  ns.coriolis = true;
  beam::NewmarkIntegrator nm(m, ns);
  // Set the structure vibrating with a general load held for 20 steps (all six components loaded),
  // then let it go.
  Eigen::VectorXd load = Eigen::VectorXd::Zero(m.nD());
  for (Eigen::Index i = 0; i < m.nD(); ++i)
    load(i) = 100.0 * std::sin(0.37 * static_cast<double>(i) + 1.0);
  beam::NewmarkState s = nm.initial_state(Eigen::VectorXd::Zero(m.nD()));
  for (int n = 0; n < 20; ++n)
    nm.step(s, load);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nD());
  nm.step(s, zero);  // the step over which the load drops does work; energy is kept after it
  const double e0 = nm.kinetic_energy(s) + nm.strain_energy(s);
  double worst = 0.0, min_kinetic_share = 1.0, max_kinetic_share = 0.0;
  for (int n = 0; n < 1000; ++n) {
    nm.step(s, zero);
    const double ke = nm.kinetic_energy(s);
    const double e = ke + nm.strain_energy(s);
    worst = std::max(worst, std::abs(e - e0) / e0);
    min_kinetic_share = std::min(min_kinetic_share, ke / e);
    max_kinetic_share = std::max(max_kinetic_share, ke / e);
  }
  std::cout << "[ newmark energy ] E0 = " << e0 << " J, max |E - E0|/E0 over 1000 steps = " << worst
            << ", kinetic share " << min_kinetic_share << " .. " << max_kinetic_share << "\n";
  // The energy really moves between kinetic and strain (the check is not trivially satisfied).
  EXPECT_LT(min_kinetic_share, 0.3);
  EXPECT_GT(max_kinetic_share, 0.7);
  // Round-off: each step solves a saddle-point system of condition ~1e8 (compliances next to
  // masses/h^2); 1000 steps of 1e-12-level errors.
  EXPECT_LT(worst, 1e-9);
}

TEST(Newmark, DampedModeUnderHarmonicLoadMatchesTheClosedFormSteadyAmplitude) {
  const beam::BeamModel m = test::sandia_shell_model(46);
  double w = 0.0;
  const Eigen::VectorXd phi = real_mode(m, 0, &w);
  const double zeta = 0.05;
  const double W = 0.9 * w;  // forcing below resonance: amplification ~ 4.4
  beam::NewmarkSettings ns;
  ns.omega = 0.0;  // at rest: the modes are real and M, K-orthogonal
  ns.dt = (core::two_pi / W) / 400.0;
  ns.beta = beam::stiffness_damping(zeta, w);
  beam::NewmarkIntegrator nm(m, ns);
  // F = p M phi sin(W t): only mode 1 is forced (phi_j^T M phi = 0 for j != 1).
  const double p = 1.0;
  const Eigen::VectorXd shape = m.M * phi;
  beam::NewmarkState s = nm.initial_state(Eigen::VectorXd::Zero(m.nD()));
  const int periods = 40;  // the free transient decays as exp(-2 pi zeta w/W n): 1e-6 after 40
  const int steps = 400 * periods;
  double qmax = 0.0, leak = 0.0;
  for (int n = 1; n <= steps; ++n) {
    nm.step(s, p * std::sin(W * n * ns.dt) * shape);
    if (n > steps - 800) {  // the last two periods
      const double q = phi.dot(m.M * s.y);
      qmax = std::max(qmax, std::abs(q));
      leak = std::max(leak, (s.y - q * phi).norm() / s.y.norm());
    }
  }
  const double exact = p / std::sqrt(std::pow(w * w - W * W, 2) + std::pow(2 * zeta * w * W, 2));
  std::cout << "[ newmark harmonic ] omega1 = " << w << " rad/s, steady amplitude " << qmax
            << " vs closed form " << exact << ", other modes " << leak << "\n";
  // Average acceleration's period error is (W h)^2 / 12 = 2e-5 at 400 steps per period and
  // sampling the peak costs at most 1 - cos(pi/400) = 3e-5: 1e-3 leaves a margin of 30.
  EXPECT_REL_NEAR(qmax, exact, 1e-3, "steady modal amplitude");
  EXPECT_LT(leak, 1e-6);  // round-off of the M-orthogonality
}

TEST(Newmark, ConstantLoadConvergesToTheStaticSolution) {
  const beam::BeamModel m = test::sandia_shell_model(46);
  const double omega = core::rpm_to_rad_s(50.6);
  double w1 = 0.0;
  (void)real_mode(m, 0, &w1);
  beam::NewmarkSettings ns;
  ns.omega = omega;
  ns.dt = 0.01;
  ns.beta = beam::stiffness_damping(0.5, w1);  // heavy damping: settles within 1000 steps
  beam::NewmarkIntegrator nm(m, ns);
  const Eigen::VectorXd load = omega * omega * m.f_ss1;  // the steady centrifugal load
  beam::NewmarkState s = nm.initial_state(load);
  for (int n = 0; n < 1000; ++n)
    nm.step(s, load);
  const beam::StaticSolution st = beam::solve_static(m, omega, {});
  const Eigen::VectorXd ref = st.yD.segment(6, m.nD());
  const double err = (s.y - ref).norm() / ref.norm();
  const double ferr = (s.f - st.yF).norm() / st.yF.norm();
  std::cout << "[ newmark static ] |y - y_static|/|y_static| = " << err << ", forces " << ferr
            << "\n";
  // exp(-zeta w1 t) = exp(-0.5 * 11.7 * 10) ~ 1e-25 for the slowest mode. What is left is the
  // stiff axial modes' start-up: average acceleration has no algorithmic dissipation, and for
  // beta w^2 h >> 1 the trapezoidal rule's spectral radius (1 - beta w^2 h / 2)/(1 + ...) tends
  // to -1, so those components decay only as 1 - 4 / (beta w^2 h) per step. They carry axial
  // force more than displacement (measured: 2.4e-9 in y, 2.4e-7 in the forces).
  EXPECT_LT(err, 1e-8);
  EXPECT_LT(ferr, 1e-6);
}
