// The Biot-Savart kernel against closed forms and quadrature (SPEC.md §3 step 6).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aero/biot_savart.hpp"
#include "core/quadrature.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

using namespace vawt;
using Eigen::Vector3d;

namespace {
/// u = Gamma/(4 pi) integral dl x r / |r|^3 by composite Gauss-Legendre (independent route).
Vector3d quadrature(const Vector3d& a, const Vector3d& b, double gamma, const Vector3d& p) {
  const auto& rule = core::gauss_legendre(16);
  const int pieces = 400;
  Vector3d u = Vector3d::Zero();
  const Vector3d dl = (b - a) / pieces;
  for (int k = 0; k < pieces; ++k) {
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const Vector3d x = a + dl * (k + 0.5 * (1.0 + rule.points[q]));
      const Vector3d r = p - x;
      u += 0.5 * rule.weights[q] * dl.cross(r) / std::pow(r.norm(), 3);
    }
  }
  return gamma / (4.0 * core::pi) * u;
}
}  // namespace

TEST(BiotSavart, StraightSegmentEqualsQuadrature) {
  const Vector3d a(0.2, -0.3, 0.1), b(1.1, 0.4, -0.5);
  for (const Vector3d& p :
       {Vector3d(0.5, 1.0, 0.3), Vector3d(-1.0, 0.2, 2.0), Vector3d(0.6, 0.1, -0.1)}) {
    const Vector3d exact = quadrature(a, b, 2.5, p);
    const Vector3d u = aero::segment_velocity(a, b, 2.5, 0.0, p);
    EXPECT_LT((u - exact).norm(), 1e-11 * exact.norm()) << p.transpose();
    aero::FilamentSet f;
    f.add(a, b, 2.5, 0.0);
    EXPECT_LT((f.velocity_at(p) - exact).norm(), 1e-11 * exact.norm());  // SoA kernel
  }
}

TEST(BiotSavart, InfiniteLineLimit) {
  // A segment of half-length L at distance d: u = Gamma/(2 pi d) L / sqrt(L^2 + d^2) -> Gamma/(2 pi
  // d).
  const double d = 0.7, gamma = 3.0;
  for (double L : {1.0, 10.0, 1e4}) {
    aero::FilamentSet f;
    f.add(Vector3d(0, 0, -L), Vector3d(0, 0, L), gamma, 0.0);
    const Vector3d u = f.velocity_at(Vector3d(d, 0, 0));
    EXPECT_NEAR(u.y(), gamma / (2 * core::pi * d) * L / std::hypot(L, d), 1e-13);
    EXPECT_NEAR(u.x(), 0.0, 1e-15);
  }
  aero::FilamentSet f;
  f.add(Vector3d(0, 0, -1e5), Vector3d(0, 0, 1e5), gamma, 0.0);
  EXPECT_REL_NEAR(f.velocity_at(Vector3d(d, 0, 0)).y(), gamma / (2 * core::pi * d), 1e-10,
                  "L/d = 1.4e5: the finite-length factor is 1 - 2.5e-11");
}

TEST(BiotSavart, PolygonalRingCentre) {
  // Regular N-gon of circumradius R: each side gives Gamma/(4 pi a) 2 sin(pi/N), a = R cos(pi/N);
  // the sum N Gamma tan(pi/N) / (2 pi R) tends to Gamma/(2R) (circular ring).
  const double R = 1.3, gamma = 2.0;
  double prev_err = 1e300;
  for (int N : {8, 64, 720}) {
    aero::FilamentSet f;
    for (int k = 0; k < N; ++k) {
      const double t0 = 2 * core::pi * k / N, t1 = 2 * core::pi * (k + 1) / N;
      f.add(Vector3d(R * std::cos(t0), R * std::sin(t0), 0),
            Vector3d(R * std::cos(t1), R * std::sin(t1), 0), gamma, 0.0);
    }
    const Vector3d u = f.velocity_at(Vector3d::Zero());
    EXPECT_REL_NEAR(u.z(), N * gamma * std::tan(core::pi / N) / (2 * core::pi * R), 1e-13,
                    "exact polygon formula");
    const double err = std::abs(u.z() - gamma / (2 * R)) / (gamma / (2 * R));
    EXPECT_LT(err, prev_err);
    prev_err = err;
  }
  EXPECT_LT(prev_err, 1e-5);  // N = 720: tan(x)/x - 1 ~ x^2/3 = 6.3e-6
}

TEST(BiotSavart, RegularizedKernelIsFiniteOnTheFilamentAndPlainFarAway) {
  const Vector3d a(0, 0, -1), b(0, 0, 1);
  const double gamma = 1.0, rc = 0.05;
  // On the filament (mid-point and an end): finite (zero on the axis)
  EXPECT_TRUE(aero::segment_velocity(a, b, gamma, rc, Vector3d(0, 0, 0.3)).allFinite());
  aero::FilamentSet f;
  f.add(a, b, gamma, rc);
  EXPECT_EQ(f.velocity_at(Vector3d(0, 0, 0.3)).norm(), 0.0);
  EXPECT_EQ(f.velocity_at(a).norm(), 0.0);
  // Vatistas n = 2: u_reg / u_plain = h^2 / sqrt(h^4 + rc^4) at distance h from the line
  double max_speed = 0.0;
  for (double h : {1e-4, 1e-3, 0.01, 0.05, 0.2, 1.0}) {
    const Vector3d p(h, 0, 0.1);
    const double reg = f.velocity_at(p).norm();
    const double plain = aero::segment_velocity(a, b, gamma, 0.0, p).norm();
    EXPECT_REL_NEAR(reg / plain, h * h / std::sqrt(std::pow(h, 4) + std::pow(rc, 4)), 1e-12,
                    "core profile");
    max_speed = std::max(max_speed, reg);
  }
  EXPECT_LT(max_speed, gamma / (2 * core::pi * rc));  // bounded by the core scale
  // far away (h = 100 rc): equal to the plain kernel to (rc/h)^4 / 2 = 5e-9
  const Vector3d far(5.0, 0, 0.2);
  EXPECT_REL_NEAR(f.velocity_at(far).norm(), aero::segment_velocity(a, b, gamma, 0.0, far).norm(),
                  1e-8, "(rc/h)^4/2");
}

// The kernel's guards (aero/biot_savart_kernel.hpp: kTiny2, kTinyDen) without a core: on the
// filament, at an end, on its line beyond the end and on a zero-length filament the velocity is
// zero (the cross product vanishes), never NaN, for a circulation up to 1e200; one core radius
// off the line it is the plain kernel's (Vatistas factor h^2 / sqrt(h^4 + rc^4) = 1 / sqrt(2)).
TEST(BiotSavart, UnregularizedSingularPointsGiveZeroNotNaN) {
  const Vector3d a(0, 0, -1), b(0, 0, 1);
  for (double gamma : {1.0, 1e100, 1e200}) {
    aero::FilamentSet f, point;
    f.add(a, b, gamma, 0.0);
    point.add(Vector3d(1, 2, 3), Vector3d(1, 2, 3), gamma, 0.0);  // zero length
    for (const Vector3d& p : {a, b, Vector3d(0, 0, 0.3), Vector3d(0, 0, 2.5)}) {
      const Vector3d u = f.velocity_at(p);
      EXPECT_TRUE(u.allFinite()) << gamma << " at " << p.transpose();
      EXPECT_EQ(u.cwiseAbs().maxCoeff(), 0.0) << gamma << " at " << p.transpose();
    }
    for (const Vector3d& p : {Vector3d(1, 2, 3), Vector3d(0, 0, 0)}) {
      EXPECT_EQ(point.velocity_at(p).cwiseAbs().maxCoeff(), 0.0) << gamma << " zero length";
    }
  }
  aero::FilamentSet f;
  f.add(a, b, 1.0, 0.05);
  const Vector3d p(0.05, 0, 0.1);
  EXPECT_REL_NEAR(f.velocity_at(p).norm(),
                  aero::segment_velocity(a, b, 1.0, 0.0, p).norm() / std::sqrt(2.0), 1e-12,
                  "one core radius off the line");
}

TEST(BiotSavart, BatchedEqualsDirectAndDoesNotDependOnThreads) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  aero::FilamentSet f;
  std::vector<std::array<Vector3d, 2>> segs;
  std::vector<double> g;
  for (int k = 0; k < 500; ++k) {
    const Vector3d a(u(rng), u(rng), u(rng));
    const Vector3d b = a + 0.3 * Vector3d(u(rng), u(rng), u(rng));
    segs.push_back({a, b});
    g.push_back(u(rng));
    f.add(a, b, g.back(), 0.02);
  }
  const std::size_t n = 300;
  std::vector<double> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = u(rng);
    y[i] = u(rng);
    z[i] = u(rng);
  }
  Eigen::Matrix3Xd u1 = Eigen::Matrix3Xd::Zero(3, n), u2 = u1;
  EXPECT_EQ(f.add_velocities(x.data(), y.data(), z.data(), n, u1, 1), 500.0 * 300.0);
  f.add_velocities(x.data(), y.data(), z.data(), n, u2, 2);
  EXPECT_EQ((u1 - u2).cwiseAbs().maxCoeff(), 0.0);  // same sum order per target: bitwise
  for (std::size_t i = 0; i < n; i += 37) {
    Vector3d ref = Vector3d::Zero();
    for (std::size_t k = 0; k < segs.size(); ++k) {
      ref += aero::segment_velocity(segs[k][0], segs[k][1], g[k], 0.02, Vector3d(x[i], y[i], z[i]));
    }
    EXPECT_LT((u1.col(static_cast<Eigen::Index>(i)) - ref).norm(), 1e-11 * (1.0 + ref.norm()));
  }
}
