#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/frames.hpp"
#include "core/quadrature.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

using namespace vawt;

TEST(Quadrature, GaussLegendreIsExactToDegree2nMinus1) {
  for (int n = 1; n <= 16; ++n) {
    const auto& r = core::gauss_legendre(n);
    for (int deg = 0; deg <= 2 * n - 1; ++deg) {
      double sum = 0.0;
      for (std::size_t q = 0; q < r.points.size(); ++q)
        sum += r.weights[q] * std::pow(r.points[q], deg);
      const double exact = (deg % 2 == 1) ? 0.0 : 2.0 / (deg + 1);
      // round-off of a sum of n terms of order 1
      EXPECT_NEAR(sum, exact, 1e-14) << "n = " << n << ", degree " << deg;
    }
  }
  EXPECT_THROW(core::gauss_legendre(0), core::InputError);
  EXPECT_THROW(core::gauss_legendre(17), core::InputError);
}

TEST(Frames, SectionFrameIsRightHandedAndMatchesSpec) {
  for (double phi : {0.3, core::pi / 2, 2.5}) {
    const Eigen::Matrix3d R = core::R_rot_sec(phi);
    // orthonormal, e3 = e1 x e2 (SPEC §1)
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-15);
    EXPECT_LT((R.col(0).cross(R.col(1)) - R.col(2)).norm(), 1e-15);
    // e_zeta = -cos(phi) e1 - sin(phi) e3, e_r = -sin(phi) e1 + cos(phi) e3
    const Eigen::Vector3d e_zeta_sec = R.transpose() * Eigen::Vector3d(0, 0, 1);
    EXPECT_NEAR(e_zeta_sec(0), -std::cos(phi), 1e-15);
    EXPECT_NEAR(e_zeta_sec(2), -std::sin(phi), 1e-15);
    const Eigen::Vector3d e_r_sec = R.transpose() * Eigen::Vector3d(1, 0, 0);
    EXPECT_NEAR(e_r_sec(0), -std::sin(phi), 1e-15);
    EXPECT_NEAR(e_r_sec(2), std::cos(phi), 1e-15);
  }
}

TEST(Frames, RotatingFrameMovesWithTheBlade) {
  // A point at radius r has X = -r sin(theta), Z = -r cos(theta) (eq. 3.2), and its velocity
  // d/dt (r e_r) = r Omega e_theta with Omega along +j.
  const double r = 2.0;
  const double theta = 0.7;
  const double h = 1e-6;
  const Eigen::Vector3d x = core::R_in_rot(theta) * Eigen::Vector3d(r, 0, 0);
  EXPECT_NEAR(x(0), -r * std::sin(theta), 1e-15);
  EXPECT_NEAR(x(2), -r * std::cos(theta), 1e-15);
  const Eigen::Vector3d xp = core::R_in_rot(theta + h) * Eigen::Vector3d(r, 0, 0);
  const Eigen::Vector3d xm = core::R_in_rot(theta - h) * Eigen::Vector3d(r, 0, 0);
  const Eigen::Vector3d v_fd = (xp - xm) / (2 * h);
  const Eigen::Vector3d v = r * core::R_in_rot(theta).col(1);
  EXPECT_LT((v_fd - v).norm(), 1e-9);  // central difference, O(h^2) ~ 1e-12 plus round-off
  EXPECT_LT((Eigen::Vector3d(0, 1, 0).cross(x) - v).norm(), 1e-14);  // Omega = +j
  // right-handed: e_r x e_theta = e_zeta
  const Eigen::Matrix3d R = core::R_in_rot(theta);
  EXPECT_LT((R.col(0).cross(R.col(1)) - R.col(2)).norm(), 1e-15);
}

TEST(Units, Conversions) {
  EXPECT_NEAR(core::rpm_to_rad_s(60.0), 2 * core::pi, 1e-15);
  EXPECT_NEAR(core::rad_s_to_rpm(core::rpm_to_rad_s(50.6)), 50.6, 1e-13);
  EXPECT_NEAR(core::mph_to_mps(22.0), 9.83488, 1e-5);
}

TEST(Errors, InputErrorNamesKeyValueAndExpectation) {
  const core::InputError e("geometry.arc_radius_m", "-1", "a positive length");
  EXPECT_STREQ(e.what(), "geometry.arc_radius_m: got '-1', expected a positive length");
  const core::InputError m("rotor.blades", "", "an integer");
  EXPECT_STREQ(m.what(), "rotor.blades: missing; expected an integer");
}
