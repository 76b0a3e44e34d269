// The blade-element steps of the free-vortex model, each on its own (aero/element.hpp,
// aero/circulation.hpp) and the performance coefficients (aero/performance.hpp): hand-computed
// cases of SPEC.md §3 / thesis eqs. 3.3-3.6, 3.14-3.17.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "aero/airfoil.hpp"
#include "aero/circulation.hpp"
#include "aero/element.hpp"
#include "aero/performance.hpp"
#include "aero_cases.hpp"
#include "core/frames.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

using namespace vawt;
using Eigen::Vector3d;

namespace {

// Round-off of a handful of operations on O(1-100) numbers (a few ulp, relative).
constexpr double kRoundOff = 1e-13;

/// A rigid, straight vertical element of a blade at azimuth theta, radius r, between heights
/// z_top (node a, the path runs from the top hub down) and z_bottom (node b).
struct VerticalElement {
  double theta, r, z_top, z_bottom;
  Vector3d a() const { return core::R_in_rot(theta) * Vector3d(r, 0.0, z_top); }
  Vector3d b() const { return core::R_in_rot(theta) * Vector3d(r, 0.0, z_bottom); }
  geometry::PathPoint mid() const {
    geometry::PathPoint p;
    p.r = r;
    p.z = 0.5 * (z_top + z_bottom);
    return p;
  }
};

aero::AeroParams element_params() {
  aero::AeroParams p;
  p.chord = 0.5;
  p.kinematic_viscosity = 1.5e-5;
  return p;
}

}  // namespace

TEST(Element, KinematicsOfARigidVerticalElementMatchTheClosedForm) {
  // Hand computation (SPEC §3 eqs. 3.1-3.4). At azimuth theta the section sits at
  // X = (-r sin(theta), z, -r cos(theta)); c = (cos(theta), 0, -sin(theta)); s = -j (top to
  // bottom), so n = s x c = (sin(theta), 0, cos(theta)) (toward the axis). With u_ind = 0,
  //   UR = U i - Omega j x X = (U + r Omega cos(theta), 0, -r Omega sin(theta)),
  //   UR.c = U cos(theta) + r Omega,   UR.n = U sin(theta),
  // so tan(alpha) = -U sin(theta) / (U cos(theta) + r Omega) and
  // |UR|^2 = U^2 + 2 U r Omega cos(theta) + (r Omega)^2.
  // Case: theta = 60 deg, r = 2 m, Omega = 10 rad/s (r Omega = 20 m/s), U = 8 m/s:
  //   UR.c = 4 + 20 = 24 m/s, UR.n = 8 sin(60) = 6.92820 m/s, alpha = -atan(6.92820/24)
  //   = -16.10211 deg, |UR| = sqrt(64 + 160 + 400) = sqrt(624) = 24.97999 m/s,
  //   Re = |UR| C / nu = 24.97999 * 0.5 / 1.5e-5 = 8.32666e5.
  const VerticalElement el{core::deg_to_rad(60.0), 2.0, 3.0, 1.0};
  const aero::OperatingPoint op{10.0, 8.0, 0.01};
  for (auto vp : {aero::VelocityPoint::kMidpoint, aero::VelocityPoint::kElementEnds}) {
    aero::AeroParams p = element_params();
    p.velocity_point = vp;  // both ends at the same radius: the mean is the midpoint's value
    const aero::ElementKinematics k =
        aero::element_kinematics(el.a(), el.b(), el.mid(), el.theta, p, op, nullptr, 0);
    const double th = el.theta;
    EXPECT_LT((k.c_in - Vector3d(std::cos(th), 0.0, -std::sin(th))).norm(), kRoundOff);
    EXPECT_LT((k.n_in - Vector3d(std::sin(th), 0.0, std::cos(th))).norm(), kRoundOff);
    EXPECT_LT((k.u_kin_in - Vector3d(8.0 + 20.0 * std::cos(th), 0.0, -20.0 * std::sin(th))).norm(),
              kRoundOff * 20.0);
    const aero::ElementFlow f = aero::element_flow(k, Vector3d::Zero(), p);
    EXPECT_REL_NEAR(f.uc, 24.0, kRoundOff, "U cos(theta) + r Omega");
    EXPECT_REL_NEAR(f.un, 8.0 * std::sqrt(3.0) / 2.0, kRoundOff, "U sin(theta)");
    EXPECT_REL_NEAR(core::rad_to_deg(f.alpha), -16.102113751986014, kRoundOff, "-atan(6.928/24)");
    EXPECT_REL_NEAR(f.ur, std::sqrt(624.0), kRoundOff, "|UR| = sqrt(624) m/s");
    EXPECT_REL_NEAR(f.re, std::sqrt(624.0) * 0.5 / 1.5e-5, kRoundOff, "Re = |UR| C / nu");
  }
}

TEST(Element, InducedVelocityAndPitchEnterTheAngleOfAttackAsExpected) {
  const VerticalElement el{core::deg_to_rad(60.0), 2.0, 3.0, 1.0};
  const aero::OperatingPoint op{10.0, 8.0, 0.01};
  aero::AeroParams p = element_params();
  const aero::ElementKinematics k =
      aero::element_kinematics(el.a(), el.b(), el.mid(), el.theta, p, op, nullptr, 0);
  // An induced velocity of -2 m/s along i is a wind of 6 m/s: UR.c = 3 + 20, UR.n = 6 sin(60).
  const aero::ElementFlow f = aero::element_flow(k, Vector3d(-2.0, 0.0, 0.0), p);
  EXPECT_REL_NEAR(f.alpha, std::atan2(-6.0 * std::sin(el.theta), 23.0), kRoundOff, "U = 6 m/s");
  EXPECT_REL_NEAR(f.ur, std::hypot(6.0 * std::sin(el.theta), 23.0), kRoundOff, "U = 6 m/s");
  // The pitch turns c toward n by beta: c' = cos(beta) c + sin(beta) n, n' = cos(beta) n -
  // sin(beta) c, so UR.c' = |UR| cos(alpha + beta), UR.n' = -|UR| sin(alpha + beta): alpha grows
  // by beta, |UR| is unchanged.
  const aero::ElementFlow f0 = aero::element_flow(k, Vector3d::Zero(), p);
  p.pitch = 0.05;
  const aero::ElementKinematics kp =
      aero::element_kinematics(el.a(), el.b(), el.mid(), el.theta, p, op, nullptr, 0);
  const aero::ElementFlow fp = aero::element_flow(kp, Vector3d::Zero(), p);
  EXPECT_REL_NEAR(fp.alpha, f0.alpha + 0.05, kRoundOff, "alpha + pitch");
  EXPECT_REL_NEAR(fp.ur, f0.ur, kRoundOff, "in-plane speed unchanged by the pitch");
  // Fixed-Re mode (VDART3) ignores |UR|.
  p.fixed_reynolds = true;
  p.reynolds = 3e5;
  EXPECT_EQ(aero::element_flow(kp, Vector3d::Zero(), p).re, 3e5);
}

TEST(Element, SectionLoadsMatchEquations3_5And3_14To3_15ByHand) {
  // CL = 1.1, CD = 0.05, alpha = 12 deg, |UR| = 30 m/s, le = 0.4 m, C = 0.6 m, rho = 1.225,
  // U_inf = 9 m/s. sin 12 = 0.2079117, cos 12 = 0.9781476:
  //   CT = 1.1 (0.2079117) - 0.05 (0.9781476) = 0.2287029 - 0.0489074 = 0.1797955      (3.5)
  //   CN = -1.1 (0.9781476) - 0.05 (0.2079117) = -1.0759624 - 0.0103956 = -1.0863579   (3.5)
  //   q = rho C le UR^2 / 2 = 0.5 (1.225)(0.6)(0.4)(900) = 132.3 N
  //   F_T = q CT = 23.78694 N, F_N = q CN = -143.72516 N                             (3.14)
  //   F+T = CT (30/9)^2 = 1.997728, F+N = CN (30/9)^2 = -12.07064                    (§3)
  const aero::SectionLoads s =
      aero::section_loads(1.1, 0.05, core::deg_to_rad(12.0), 30.0, 0.4, 0.6, 1.225, 9.0);
  // the hand values to 7 digits; 15-digit references from the same formulas
  EXPECT_REL_NEAR(s.ct, 0.179795479862845, kRoundOff, "CT, eq. 3.5");
  EXPECT_REL_NEAR(s.cn, -1.0863579453480745, kRoundOff, "CN, eq. 3.5");
  EXPECT_REL_NEAR(s.ft, 23.786941985854394, kRoundOff, "F_T, eq. 3.14");
  EXPECT_REL_NEAR(s.fn, -143.72515616955027, kRoundOff, "F_N, eq. 3.14");
  EXPECT_REL_NEAR(s.ft_plus, 1.9977275540316113, kRoundOff, "F+T");
  EXPECT_REL_NEAR(s.fn_plus, -12.07064383720083, kRoundOff, "F+N");
  EXPECT_NEAR(s.ct, 0.1797955, 1e-7);  // the hand arithmetic above
  EXPECT_NEAR(s.fn, -143.72516, 1e-5);
}

TEST(Element, BoundCirculationIsHalfClChordSpeed) {
  // eq. 3.6: 0.5 (0.8)(0.6)(40) = 9.6 m^2/s
  EXPECT_REL_NEAR(aero::bound_circulation(0.8, 0.6, 40.0), 9.6, kRoundOff, "eq. 3.6");
}

TEST(Element, CirculationGradientMatchesAFiniteDifference) {
  // dGamma/du by the formula against a central difference of Gamma(u_ind) through the table
  // (a linear lift table: CL = 2 pi alpha, so CL' is exact).
  const aero::AirfoilTable table = test::linear_lift_table();
  const VerticalElement el{core::deg_to_rad(75.0), 2.0, 3.0, 1.0};
  const aero::OperatingPoint op{10.0, 8.0, 0.01};
  aero::AeroParams p = element_params();
  p.fixed_reynolds = true;
  p.reynolds = 1e6;
  const aero::ElementKinematics k =
      aero::element_kinematics(el.a(), el.b(), el.mid(), el.theta, p, op, nullptr, 0);
  const Vector3d u0(-1.0, 0.3, 0.5);
  auto gamma = [&](const Vector3d& u) {
    const aero::ElementFlow f = aero::element_flow(k, u, p);
    return aero::bound_circulation(table.at(f.alpha, f.re).cl, p.chord, f.ur);
  };
  const aero::ElementFlow f = aero::element_flow(k, u0, p);
  const Eigen::RowVector3d g =
      aero::circulation_gradient(k, f, table.at(f.alpha, f.re).cl, table, p.chord);
  constexpr double h = 1e-5;  // central difference, error O(h^2 |Gamma'''|) ~ 1e-9
  for (int i = 0; i < 3; ++i) {
    const Vector3d d = h * Vector3d::Unit(i);
    const double fd = (gamma(u0 + d) - gamma(u0 - d)) / (2.0 * h);
    EXPECT_NEAR(g(i), fd, 1e-6 * (1.0 + std::abs(fd))) << "component " << i;
  }
}

TEST(Circulation, NewtonSolvesALinearSystemInOneStep) {
  // G(Gamma) = g0 + W A Gamma (W A: 2 x 2) is affine: one Newton step lands on
  // (I - W A)^-1 g0, the second evaluation confirms it (iterations = 2).
  std::vector<Eigen::Matrix3Xd> A(2, Eigen::Matrix3Xd::Zero(3, 2));
  A[0] << 0.2, -0.1, 0.0, 0.3, 0.1, 0.0;
  A[1] << -0.3, 0.4, 0.2, 0.0, 0.0, 0.1;
  const std::vector<Eigen::RowVector3d> W = {Eigen::RowVector3d(1.0, 0.5, -0.2),
                                             Eigen::RowVector3d(-0.4, 1.0, 0.3)};
  const Eigen::Vector2d g0(2.0, -1.0);
  Eigen::VectorXd last;
  const aero::CirculationMap G = [&](const Eigen::VectorXd& g, std::vector<Eigen::RowVector3d>* d) {
    last = g;
    Eigen::VectorXd out(2);
    for (std::size_t k = 0; k < 2; ++k) {
      out(static_cast<Eigen::Index>(k)) = g0(static_cast<Eigen::Index>(k)) + W[k] * (A[k] * g);
      if (d) (*d)[k] = W[k];
    }
    return out;
  };
  const aero::CirculationSolution s =
      aero::solve_circulation(Eigen::VectorXd::Zero(2), A, G, 20, 1e-12);
  Eigen::Matrix2d M;
  M << W[0] * A[0], W[1] * A[1];
  const Eigen::Vector2d exact = (Eigen::Matrix2d::Identity() - M).inverse() * g0;
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.iterations, 2);
  EXPECT_LT((s.gamma - exact).cwiseAbs().maxCoeff(), 1e-12);  // round-off of a 2 x 2 solve
  // the map's last evaluation is at the returned iterate (the model's loads belong to it)
  EXPECT_LT((G(last, nullptr) - s.gamma).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Circulation, NewtonConvergesOnANonlinearMapAndReportsFailure) {
  // G_k = 1 + 0.8 sin(u_k,x), u = A Gamma: a fixed point exists (|dG| < 1); Newton meets the
  // tolerance. With no iteration allowed it must say it did not converge.
  std::vector<Eigen::Matrix3Xd> A(2, Eigen::Matrix3Xd::Zero(3, 2));
  A[0](0, 0) = 1.0;
  A[0](0, 1) = 0.5;
  A[1](0, 0) = -0.7;
  A[1](0, 1) = 1.0;
  const aero::CirculationMap G = [&](const Eigen::VectorXd& g, std::vector<Eigen::RowVector3d>* d) {
    Eigen::VectorXd out(2);
    for (std::size_t k = 0; k < 2; ++k) {
      const double ux = (A[k] * g)(0);
      out(static_cast<Eigen::Index>(k)) = 1.0 + 0.8 * std::sin(ux);
      if (d) (*d)[k] = Eigen::RowVector3d(0.8 * std::cos(ux), 0.0, 0.0);
    }
    return out;
  };
  const aero::CirculationSolution s =
      aero::solve_circulation(Eigen::VectorXd::Zero(2), A, G, 20, 1e-12);
  EXPECT_TRUE(s.converged);
  EXPECT_LT(s.iterations, 10);  // quadratic convergence: a handful of steps
  EXPECT_LT((G(s.gamma, nullptr) - s.gamma).cwiseAbs().maxCoeff(), 1e-11);  // the fixed point
  const aero::CirculationSolution none =
      aero::solve_circulation(Eigen::VectorXd::Zero(2), A, G, 0, 1e-12);
  EXPECT_FALSE(none.converged);
  EXPECT_EQ(none.iterations, 1);
}

TEST(Performance, CoefficientsMatchTheirDefinitions) {
  // SPEC §3: CP = P/(rho/2 A U^3), CQ = Q/(rho/2 A R U^2), TSR = R Omega/U.
  const double rho = 1.225, A = 181.2, R = 8.365, omega = core::rpm_to_rad_s(50.6), U = 9.7;
  const double q_area = 0.5 * rho * A;
  const double Q = 0.4 * q_area * R * U * U;  // CQ = 0.4 by construction
  EXPECT_REL_NEAR(aero::torque_coefficient(Q, rho, A, R, U), 0.4, kRoundOff, "CQ by construction");
  const double tsr = aero::tip_speed_ratio(R, omega, U);
  EXPECT_REL_NEAR(tsr, R * omega / U, kRoundOff, "TSR");
  // CP = TSR CQ (P = Omega Q)
  EXPECT_REL_NEAR(aero::power_coefficient(omega * Q, rho, A, U), tsr * 0.4, kRoundOff,
                  "CP = TSR CQ");
  EXPECT_REL_NEAR(aero::wind_speed_for_tsr(R, omega, tsr), U, kRoundOff, "inverse of the TSR");
}

TEST(Performance, OperationOrderIsTheToolsOne) {
  // Bit-for-bit the expressions most of the tools' outputs were produced with before these
  // functions existed (q_area = 0.5 rho A, CP = Omega Q / (q_area pow(U, 3)), CQ = Q / (q_area R
  // U U), TSR = R Omega / U, U = R Omega / TSR): a change of grouping would change the last bits
  // of the outputs (performance.hpp names the two call sites that used U U U).
  const double rho = 1.225, A = 3.7, R = 1.3, omega = 45.0;
  for (double U : {3.1, 7.3, 9.0, 12.7}) {
    for (double Q : {-3.3, 17.9, 123.4}) {
      const double q_area = 0.5 * rho * A;
      EXPECT_EQ(aero::power_coefficient(omega * Q, rho, A, U),
                omega * Q / (q_area * std::pow(U, 3)));
      EXPECT_EQ(aero::torque_coefficient(Q, rho, A, R, U), Q / (q_area * R * U * U));
      EXPECT_EQ(aero::tip_speed_ratio(R, omega, U), R * omega / U);
      EXPECT_EQ(aero::wind_speed_for_tsr(R, omega, U), R * omega / U);
    }
  }
}
