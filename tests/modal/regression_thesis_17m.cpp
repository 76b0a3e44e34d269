// The calibrated DOE-Sandia 17-m (configs/sandia-17m.yaml) against the thesis (SPEC.md §2.5,
// thesis §2.5, Figs. 2.5-2.9, Table 2.1), 368 linear elements.
//
// Calibration (the issue allows it, of two named unknowns): the config's non-structural mass and
// edgewise-stiffness factor were fitted (scripts/calibration/calibrate_17m) to omega1/Omega = 1.81
// and omega2/Omega = 2.73 at 50.6 rpm, Coriolis off, x_alpha = 0. The first test only confirms the
// shipped fit; every other figure here is a check, not a fit.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/units.hpp"
#include "io/config.hpp"
#include "modal/campbell.hpp"
#include "modal/eigen_solver.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

const double kOmega = core::rpm_to_rad_s(50.6);

struct Calibrated {
  io::Case c = io::load_case(test::source_path("configs/sandia-17m.yaml"));
  beam::BeamModel model = beam::build_beam_model(c.path, c.sections, c.beam);
};

const Calibrated& calibrated() {
  static const Calibrated k;
  return k;
}

beam::BeamModel with_xalpha(double xa) {
  const auto& k = calibrated();
  std::vector<section::SectionTable::Station> st = k.c.sections.stations();
  for (auto& s : st)
    s.props.x_alpha = xa;
  return beam::build_beam_model(k.c.path, section::SectionTable(st), k.c.beam);
}

modal::ModalResult solve(const beam::BeamModel& m, double omega, bool coriolis, int modes = 4,
                         bool stiffening = true) {
  modal::ModalSettings ms;
  ms.modes = modes;
  ms.coriolis = coriolis;
  ms.terms.stiffening = stiffening;
  modal::SparseModalSolver solver(m);
  return solver.solve(omega, ms);
}

/// Coriolis-off modes at omega: real shapes on the D dofs, M-normalized (columns), and omega^2.
struct RealModes {
  Eigen::MatrixXd phi;    ///< nD x n
  Eigen::VectorXd omega;  ///< [rad/s]
};
RealModes real_modes(const beam::BeamModel& m, double omega, int n) {
  const auto r = solve(m, omega, false, n);
  RealModes out{Eigen::MatrixXd(m.nD(), n), Eigen::VectorXd(n)};
  for (int k = 0; k < n; ++k) {
    const auto& md = r.modes[static_cast<std::size_t>(k)];
    // normalize_shape made the largest translation 1: a real mode is then real to round-off
    Eigen::VectorXd x = md.shape.segment(6, m.nD()).real();
    EXPECT_LT(md.shape.segment(6, m.nD()).imag().norm(), 1e-9 * x.norm());
    x /= std::sqrt(x.dot(m.M * x));
    out.phi.col(k) = x;
    out.omega(k) = md.omega;
  }
  return out;
}

/// Modes used in the perturbation sums below. Measured: with 40 instead of 80 the x_alpha
/// estimate of mode 1 moves by 6 % (its coupling to high modes through dK decays slowly), the
/// Coriolis ones by under 0.1 %.
constexpr int kBasis = 80;

}  // namespace

TEST(Thesis17m, ShippedCalibrationReproducesItsTargets) {
  const auto r = solve(calibrated().model, kOmega, false);
  EXPECT_NEAR(r.modes[0].omega / kOmega, 1.81,
              1e-4);  // fitted to 1e-10; config rounded to 7 digits
  EXPECT_NEAR(r.modes[1].omega / kOmega, 2.73, 1e-4);
  EXPECT_EQ(calibrated().model.elements(), 368);
}

TEST(Thesis17m, CoriolisOn) {
  // Thesis Fig. 2.8: omega1/Omega = 1.78, omega2/Omega = 2.71 (x_alpha = 0, Coriolis on).
  // Ours: 1.787 (+0.4 %) and 2.698 (-0.4 %). Those windows alone cannot fail on the effect: they
  // hold the Coriolis-off values too (1.81, 2.73). So the shift itself is checked, against two
  // independent figures:
  //  - second-order perturbation of the gyroscopic system (e.g. Meirovitch, Computational
  //    Methods in Structural Dynamics, 1980, ch. 9; derived from the Schur complement of the
  //    modal equations (-w^2 + w_k^2) q_k + i w g_kj q_j = 0): in the M-normalized Coriolis-off
  //    modes, with g_kj = phi_k^T (Omega C1) phi_j (skew),
  //        omega_k^2 = omega_k0^2 (1 - sum_{j != k} g_kj^2 / (omega_j0^2 - omega_k0^2)),
  //    error O(g^4) (here g^2 / (omega_j^2 - omega_k^2) < 0.1): the modes above a mode push it
  //    down, those below push it up. It takes C1 straight from the model and none of the
  //    state-space engine;
  //  - the thesis's own two-digit values: shifts of -0.03 and -0.02 (each +-0.01 from rounding).
  const auto& m = calibrated().model;
  const auto r = solve(m, kOmega, true);
  EXPECT_REL_NEAR(r.modes[0].omega / kOmega, 1.78, 0.01, "issue: 1 %");
  EXPECT_REL_NEAR(r.modes[1].omega / kOmega, 2.71, 0.015, "issue: 1.5 %");
  const RealModes off = real_modes(m, kOmega, kBasis);
  const Eigen::MatrixXd g = kOmega * off.phi.transpose() * (m.C1 * off.phi);
  for (int k = 0; k < 2; ++k) {
    const double w0 = off.omega(k);
    double sum = 0.0;
    for (int j = 0; j < kBasis; ++j) {
      if (j != k) sum += g(k, j) * g(k, j) / (off.omega(j) * off.omega(j) - w0 * w0);
    }
    const double predicted = (w0 * std::sqrt(1.0 - sum) - w0) / kOmega;
    const double actual = (r.modes[static_cast<std::size_t>(k)].omega - w0) / kOmega;
    std::cout << "[ Coriolis ] mode " << k + 1 << ": omega/Omega shift " << actual
              << ", second-order perturbation " << predicted << "\n";
    EXPECT_LT(actual, -0.01) << "mode " << k + 1;  // the thesis: at least 0.01 down
    // the O(g^4) remainder: measured 2.9 % (mode 1) and 3.4 % (mode 2)
    EXPECT_REL_NEAR(actual, predicted, 0.05, "second-order gyroscopic perturbation");
  }
  // thesis mode 1: 1.81 -> 1.78, a shift in [-0.04, -0.02] after rounding; ours -0.023
  EXPECT_GT((r.modes[0].omega - off.omega(0)) / kOmega, -0.04);
  EXPECT_LT((r.modes[0].omega - off.omega(0)) / kOmega, -0.02);
}

TEST(Thesis17m, MassCentreTenPercentAft) {
  // Thesis Fig. 2.7: x_alpha = -0.1, Coriolis off: omega1/Omega = 1.81, omega2/Omega = 2.68.
  // Ours: 1.810 and 2.730. The first matches; the second misses by +1.9 %: in our model the
  // 3 cm aft offset barely moves the edgewise mode (omega2/Omega down by 9.0e-5), whereas the
  // thesis shows a 1.8 % drop. The offset couples v and alpha through M(1,6) = -b x_a and the polar
  // inertia b^2 (x_a^2 + r_a^2); with the shell's torsional stiffness the pitch is far stiffer than
  // the chordwise mode, so the coupling is weak. The thesis's blade has unpublished torsion and
  // inertia values that may make it stronger. Window kept at the 3 %.
  const beam::BeamModel m = with_xalpha(-0.1);
  const auto r = solve(m, kOmega, false);
  EXPECT_REL_NEAR(r.modes[0].omega / kOmega, 1.81, 0.01, "issue: 1 %");
  EXPECT_REL_NEAR(r.modes[1].omega / kOmega, 2.68, 0.03, "issue: 3 %");
  // That window holds the x_alpha = 0 value as well, so it cannot see the offset. The effect
  // itself is checked against an independent figure: Rayleigh-Schroedinger perturbation of the
  // symmetric pencil (K - omega^2 M) phi = 0 (e.g. Wilkinson, The Algebraic Eigenvalue Problem,
  // 1965, ch. 2; Meirovitch 1980, ch. 9) from the x_alpha = 0 modes, with dM = M(x_a) - M(0) and
  // dK = Omega^2 (dKD1 + dKDD1) (the elastic stiffness does not depend on x_alpha):
  //   l_k = w_k^2 + a_kk + sum_{j != k} a_jk^2 / (w_k^2 - w_j^2) - dM_kk a_kk,
  //   a_jk = phi_j^T (dK - w_k^2 dM) phi_k.
  // Its size and sign must match the full solve's change.
  const beam::BeamModel& m0 = calibrated().model;
  const RealModes base = real_modes(m0, kOmega, kBasis);
  const beam::SparseMatrix dM = m.M - m0.M;
  const beam::SparseMatrix dK = kOmega * kOmega * ((m.KD1 - m0.KD1) + (m.KDD1 - m0.KDD1));
  // and the offset must really be in the model: the u-alpha block of dM sums to
  // -sigmaA b x_a times the integral of (sum of the interior shape functions)^2, i.e. L minus
  // 2/3 of an element at each end (SPEC §2.4 M(1,6) = -b x_a, consistent linear mass)
  const auto& props = calibrated().c.sections.stations().front().props;
  double sum_u_alpha = 0.0;
  for (int k = 0; k < dM.outerSize(); ++k) {
    for (beam::SparseMatrix::InnerIterator it(dM, k); it; ++it) {
      if (it.row() % 6 == beam::kU && it.col() % 6 == beam::kAlpha) sum_u_alpha += it.value();
    }
  }
  const double h0 = m.s_node[1], h1 = m.length() - m.s_node[m.s_node.size() - 2];
  const double integral = m.length() - 2.0 / 3.0 * (h0 + h1);
  EXPECT_REL_NEAR(sum_u_alpha, -props.mass * props.semichord() * -0.1 * integral, 1e-9,
                  "SPEC M(1,6), consistent mass of linear elements");
  for (int k = 0; k < 2; ++k) {
    const double wk2 = base.omega(k) * base.omega(k);
    const Eigen::VectorXd pk = base.phi.col(k);
    const Eigen::VectorXd Apk = dK * pk - wk2 * (dM * pk);
    const double akk = pk.dot(Apk);
    double l = wk2 + akk - pk.dot(dM * pk) * akk;
    for (int j = 0; j < kBasis; ++j) {
      if (j == k) continue;
      const double ajk = base.phi.col(j).dot(Apk);
      l += ajk * ajk / (wk2 - base.omega(j) * base.omega(j));
    }
    const double predicted = (std::sqrt(l) - base.omega(k)) / kOmega;
    const double actual = (r.modes[static_cast<std::size_t>(k)].omega - base.omega(k)) / kOmega;
    std::cout << "[ x_alpha = -0.1 ] mode " << k + 1 << ": omega/Omega shift " << actual
              << ", perturbation " << predicted << "\n";
    EXPECT_LT(actual, -1e-5) << "mode " << k + 1;  // down, both: measured -7.5e-5, -9.0e-5
    // third-order remainder and the truncated basis: measured 4e-4 (mode 1), 1e-5 (mode 2)
    EXPECT_REL_NEAR(actual, predicted, 0.01, "second-order perturbation");
  }
}

TEST(Thesis17m, ModeShapesAndSymmetry) {
  // Thesis Fig. 2.6 (x_alpha = 0, Coriolis off): mode 1 antisymmetric plunge + symmetric spanwise
  // only; mode 2 symmetric chordwise + pitch only.
  const auto r = solve(calibrated().model, kOmega, false);
  const auto l1 = modal::label_mode(calibrated().model, r.modes[0].shape);
  const auto l2 = modal::label_mode(calibrated().model, r.modes[1].shape);
  EXPECT_EQ(l1.text(), "flatwise antisymmetric");
  EXPECT_EQ(l2.text(), "edgewise symmetric");
  EXPECT_LT(l1.parity, -0.999);
  EXPECT_GT(l2.parity, 0.999);
  // exact decoupling without the offset and Coriolis: the absent components vanish
  EXPECT_LT(l1.share[1] + l1.share[3], 1e-12);  // no v, alpha in mode 1
  EXPECT_LT(l2.share[0] + l2.share[2], 1e-12);  // no u, w in mode 2
  EXPECT_GT(l1.share[2], 0.05);                 // spanwise w present in mode 1
  EXPECT_GT(l2.share[3], 0.0);                  // pitch present in mode 2
  // spanwise w of mode 1 is symmetric in its components (physically antisymmetric, e3 flips), and
  // vanishes on the straights (kappa = 0 there): thesis Fig. 2.6(c) and its comment
  const auto& m = calibrated().model;
  const auto& x = r.modes[0].shape;
  double w_arc = 0.0, w_straight = 0.0;
  const double s1 = m.path->breakpoints()[0];
  for (int i = 0; i <= m.elements(); ++i) {
    const double s = m.s_node[static_cast<std::size_t>(i)];
    const double w = std::abs(x(6 * i + beam::kW));
    (s < s1 - 1e-9 || s > m.length() - s1 + 1e-9 ? w_straight : w_arc) =
        std::max(s < s1 - 1e-9 || s > m.length() - s1 + 1e-9 ? w_straight : w_arc, w);
  }
  EXPECT_LT(w_straight, 0.05 * w_arc);
}

TEST(Thesis17m, CoriolisPhasesOfTable2_1) {
  // Table 2.1 (Coriolis on): mode 1 has u, w at 0 deg and v, alpha at 90 deg; mode 2 the reverse.
  // Phases are taken modulo 180 deg (a sign change along the span is not a phase) and relative to
  // the dominant component.
  const auto r = solve(calibrated().model, kOmega, true);
  auto phase_of = [&](const Eigen::VectorXcd& x, int comp) {
    std::complex<double> best = 0.0;
    for (Eigen::Index i = 0; i < x.size() / 6; ++i) {
      if (std::abs(x(6 * i + comp)) > std::abs(best)) best = x(6 * i + comp);
    }
    double deg = core::rad_to_deg(std::arg(best));
    deg = std::fmod(std::fmod(deg, 180.0) + 180.0, 180.0);  // [0, 180)
    return std::min(deg, 180.0 - deg) < 1e-9 ? 0.0 : deg;
  };
  auto dist = [](double deg, double target) {
    const double d = std::fmod(std::abs(deg - target), 180.0);
    return std::min(d, 180.0 - d);
  };
  const auto& m1 = r.modes[0].shape;  // normalized: largest translation (u) real
  const auto& m2 = r.modes[1].shape;  // largest translation (v) real
  EXPECT_LT(dist(phase_of(m1, beam::kU), 0.0), 5.0);
  EXPECT_LT(dist(phase_of(m1, beam::kW), 0.0), 5.0);
  EXPECT_LT(dist(phase_of(m1, beam::kV), 90.0), 5.0);
  EXPECT_LT(dist(phase_of(m1, beam::kAlpha), 90.0), 5.0);
  EXPECT_LT(dist(phase_of(m2, beam::kV), 0.0), 5.0);
  EXPECT_LT(dist(phase_of(m2, beam::kAlpha), 0.0), 5.0);
  EXPECT_LT(dist(phase_of(m2, beam::kU), 90.0), 5.0);
  EXPECT_LT(dist(phase_of(m2, beam::kW), 90.0), 5.0);
}

TEST(Thesis17m, StiffeningAndSofteningTrends) {
  // Fig. 2.5(a): with K_DD both frequencies rise with the rotor speed. Fig. 2.5(b): without K_DD
  // they fall, and the first reaches zero near 100 rpm (thesis).
  const auto& m = calibrated().model;
  double prev1 = 0.0, prev2 = 0.0;
  for (double rpm = 0.0; rpm <= 120.0; rpm += 10.0) {
    const auto r = solve(m, core::rpm_to_rad_s(rpm), false, 2);
    EXPECT_GT(r.modes[0].omega, prev1) << rpm << " rpm";
    EXPECT_GT(r.modes[1].omega, prev2) << rpm << " rpm";
    prev1 = r.modes[0].omega;
    prev2 = r.modes[1].omega;
  }
  // Without K_DD: the speed where omega1 reaches zero, by bisection on the sign of omega1^2 from
  // the modal engine (a divergence appears as a real eigenvalue pair).
  auto omega1_sq = [&](const beam::BeamModel& mm, double rpm) {
    const auto r = solve(mm, core::rpm_to_rad_s(rpm), false, 2, false);
    const auto& l = r.modes[0].lambda;
    return std::abs(l.imag()) > std::abs(l.real()) ? l.imag() * l.imag() : -l.real() * l.real();
  };
  double prev = 1e300;
  for (double rpm = 0.0; rpm <= 120.0; rpm += 20.0) {
    const double w2 = omega1_sq(m, rpm);
    EXPECT_LT(w2, prev) << "omega1 must fall without K_DD, " << rpm << " rpm";
    prev = w2;
  }
  auto zero_speed = [&](const beam::BeamModel& mm) {
    double lo = 0.0, hi = 200.0;
    EXPECT_GT(omega1_sq(mm, lo), 0.0);
    EXPECT_LT(omega1_sq(mm, hi), 0.0) << "no divergence below 200 rpm";
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (omega1_sq(mm, mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double rpm_zero = zero_speed(m);
  // Independent route on a 60-element mesh: divergence is where K_elastic + Omega^2 K_D1 turns
  // singular, i.e. Omega^-2 is the largest eigenvalue of (-K_D1) x = nu K_elastic x (dense
  // condensed K_elastic, Eigen's generalized symmetric solver; no mass or Coriolis involved).
  beam::BeamOptions o = calibrated().c.beam;
  o.elements = 60;
  const beam::BeamModel m60 =
      beam::build_beam_model(calibrated().c.path, calibrated().c.sections, o);
  const Eigen::MatrixXd Ke =
      beam::condensed_stiffness_dense(m60, beam::SparseMatrix(m60.nD(), m60.nD()));
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(-Eigen::MatrixXd(m60.KD1),
                                                                      0.5 * (Ke + Ke.transpose()));
  const double rpm_zero_dense = core::rad_s_to_rpm(1.0 / std::sqrt(ges.eigenvalues().maxCoeff()));
  EXPECT_REL_NEAR(zero_speed(m60), rpm_zero_dense, 1e-6, "two routes, bisection to 2e-7 rpm");
  EXPECT_REL_NEAR(rpm_zero, rpm_zero_dense, 0.01, "60 vs 368 elements, O(h^4) convergence");
  // Thesis Fig. 2.5(b): "the first frequency becomes zero at about 100 rpm". Ours: 136 rpm, a 36 %
  // miss. The calibration fixes omega1 at 50.6 rpm with the tension included; the split between
  // the blade's elastic flatwise stiffness (which sets omega1 at rest: ours 1.08 Hz) and its
  // tension stiffening is not constrained by the two fitted targets, and the divergence speed
  // depends on it (Omega_div^2 = omega1(0)^2 / k, k the softening Rayleigh quotient of the mode).
  // A blade with a lower rest frequency and more tension stiffening, as the thesis's apparently
  // was, diverges earlier with the same 50.6-rpm frequencies. Reported, not fitted.
  std::cout << "[ K_DD dropped ] omega1 reaches zero at " << rpm_zero
            << " rpm (dense generalized eigenproblem, 60 elements: " << rpm_zero_dense
            << " rpm; thesis Fig. 2.5b: about 100 rpm)\n";
}

TEST(Thesis17m, Inertia44ChoicesChangeTheFirstTenFrequenciesByLessThanATenthPercent) {
  // SPEC §2.4: M(4,4) = (1 - lambda) b^2 r_a^2, K_D(4,4) = 0 (default) against the thesis's
  // printed (1 - lambda^2) b^2 r_a^2 and -b^2 x_a^2; x_alpha = -0.1 so that K_D(4,4) is nonzero.
  const beam::BeamModel a = with_xalpha(-0.1);
  beam::BeamOptions o = calibrated().c.beam;
  o.thesis_inertia44 = true;
  std::vector<section::SectionTable::Station> st = calibrated().c.sections.stations();
  for (auto& s : st)
    s.props.x_alpha = -0.1;
  const beam::BeamModel b =
      beam::build_beam_model(calibrated().c.path, section::SectionTable(st), o);
  const auto ra = solve(a, kOmega, true, 10);
  const auto rb = solve(b, kOmega, true, 10);
  double worst = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double d = std::abs(rb.modes[static_cast<std::size_t>(i)].omega -
                              ra.modes[static_cast<std::size_t>(i)].omega) /
                     ra.modes[static_cast<std::size_t>(i)].omega;
    worst = std::max(worst, d);
  }
  std::cout << "[ inertia44 ] largest change of the first ten frequencies: " << worst << "\n";
  EXPECT_LT(worst, 1e-3);
}

TEST(Thesis17m, CampbellTracksModesThroughACrossing) {
  // Without Coriolis and with x_alpha = 0 the flatwise {u, chi2, w} and edgewise {v, chi1, alpha}
  // families are exactly uncoupled, so their curves cross instead of veering. On the calibrated
  // blade the 4th (flatwise antisymmetric) and 5th (edgewise antisymmetric) modes cross near
  // 10 rpm. Tracked curves must keep their label through the crossing; sorting by frequency
  // would swap them.
  modal::CampbellSettings cs;
  const std::vector<double> rpm = modal::sweep_speeds(0, 60, 2);
  for (double r : rpm)
    cs.rotor_speeds.push_back(core::rpm_to_rad_s(r));
  cs.modal.modes = 6;
  cs.modal.coriolis = false;
  const auto res = modal::campbell_sweep(calibrated().model, cs);
  for (std::size_t j = 0; j < res.tracked.size(); ++j) {
    const auto& t = res.tracked[j];
    for (std::size_t k = 1; k < t.label.size(); ++k) {
      EXPECT_EQ(t.label[k], t.label[0]) << "mode " << j + 1 << " at " << rpm[k] << " rpm";
      EXPECT_GT(t.confidence[k], 0.99);
    }
  }
  const auto& a = res.tracked[3].omega;
  const auto& b = res.tracked[4].omega;
  int crossings = 0;
  for (std::size_t k = 1; k < a.size(); ++k) {
    if ((a[k] - b[k]) * (a[k - 1] - b[k - 1]) < 0) ++crossings;
  }
  EXPECT_EQ(crossings, 1);
  EXPECT_NE(res.tracked[3].label[0], res.tracked[4].label[0]);
}
