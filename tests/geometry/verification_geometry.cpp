// Blade paths against closed forms and published dimensions (SPEC.md §1).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/units.hpp"
#include "geometry/blade_path.hpp"
#include "test_util.hpp"

using namespace vawt;

TEST(Troposkien, SpecCheckValues) {
  // SPEC §1 check values (computed independently, 6 digits given): tolerance half a unit of the
  // last printed digit.
  const auto a = geometry::troposkien_from_modulus(0.5);
  EXPECT_NEAR(a.length_over_height, 1.32136, 5e-6);
  EXPECT_NEAR(a.theta_t, 1.45990, 5e-6);
  EXPECT_NEAR(a.radius_over_height, 0.79094, 5e-6);
  const auto b = geometry::troposkien_from_modulus(0.8);
  EXPECT_NEAR(b.length_over_height, 2.55376, 5e-6);
  EXPECT_NEAR(b.theta_t, 1.19718, 5e-6);
  EXPECT_NEAR(b.radius_over_height, 2.22745, 5e-6);
  // tau0_max / tau0_min = (1 + c^2) / (1 - c^2)
  for (const auto& p : {a, b}) {
    const double h = 3.0;
    const double R = p.radius_over_height * h;
    const double t_hub = geometry::troposkien_tension_per_mass_omega2(p, h, 0.0);
    const double t_eq = geometry::troposkien_tension_per_mass_omega2(p, h, R);
    EXPECT_REL_NEAR(t_hub / t_eq, (1 + p.c * p.c) / (1 - p.c * p.c), 1e-13, "closed form");
  }
}

TEST(Troposkien, ReferenceTableFromSharedData) {
  // ../shared/reference/troposkien_check_values.csv: 20-digit quadrature (mpmath), printed with 9
  // decimals (6 for the angle): tolerance half a unit of the last printed decimal.
  std::ifstream is(test::shared_path("reference/troposkien_check_values.csv"));
  ASSERT_TRUE(is) << "missing ../shared/reference/troposkien_check_values.csv";
  std::string line;
  int rows = 0;
  while (std::getline(is, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'k') continue;
    std::stringstream ss(line);
    std::vector<double> v;
    std::string cell;
    bool named = false;
    while (std::getline(ss, cell, ',')) {
      // named cases start with "NAME k=value", k solved there from the (exact) h/R
      const auto eq = cell.find("k=");
      named = named || eq != std::string::npos;
      v.push_back(std::stod(eq == std::string::npos ? cell : cell.substr(eq + 2)));
    }
    ASSERT_EQ(v.size(), 8u);
    // k rows: our closed forms from the exact k. Named rows: k from the given h/R; the printed k
    // itself is rounded to 9 decimals, so the other columns get 4x the rounding tolerance.
    const auto p = named ? geometry::troposkien_from_radius_ratio(1.0 / v[2])
                         : geometry::troposkien_from_modulus(v[0]);
    const double half_ulp = named ? 2e-9 : 5.0001e-10;
    EXPECT_NEAR(p.c, v[0], 5.0001e-10);
    EXPECT_NEAR(p.radius_over_height, v[1], half_ulp);
    EXPECT_NEAR(1.0 / p.radius_over_height, v[2], half_ulp);
    EXPECT_NEAR(p.length_over_height, v[3], half_ulp);
    // the inverse problems recover c
    EXPECT_NEAR(geometry::troposkien_from_radius_ratio(p.radius_over_height).c, p.c, 1e-13);
    EXPECT_NEAR(geometry::troposkien_from_length_ratio(p.length_over_height).c, p.c, 1e-13);
    // hub angle from the axis: tan = 2k/(1-k^2); our path starts at phi = 90 deg - that angle
    const double h = 1.0;
    auto path = geometry::make_troposkien_path(geometry::TroposkienSpec{v[1] * h, h});
    EXPECT_NEAR(core::rad_to_deg(0.5 * core::pi - path->at(0.0).phi), v[5], 5.0001e-7);
    // tensions over mu Omega^2 R^2
    const double R = p.radius_over_height * h;
    EXPECT_NEAR(geometry::troposkien_tension_per_mass_omega2(p, h, R) / (R * R), v[6], half_ulp);
    EXPECT_NEAR(geometry::troposkien_tension_per_mass_omega2(p, h, 0.0) / (R * R), v[7], half_ulp);
    ++rows;
  }
  EXPECT_GE(rows, 15);
}

TEST(Troposkien, PathMatchesClosedForm) {
  const double R = 8.0;
  const double h = 7.0;
  auto path = geometry::make_troposkien_path(geometry::TroposkienSpec{R, h});
  const auto* p = path->troposkien();
  ASSERT_NE(p, nullptr);
  // arc length from the table integration vs the elliptic closed form l = 2h (l/2h)
  EXPECT_REL_NEAR(path->length(), 2 * h * p->length_over_height, 1e-12, "quadrature round-off");
  EXPECT_REL_NEAR(path->height(), 2 * h, 1e-14, "");
  const auto eq = path->at(0.5 * path->length());
  EXPECT_REL_NEAR(eq.r, R, 1e-12, "equator at mid-length");
  EXPECT_REL_NEAR(eq.z, h, 1e-12, "");
  EXPECT_NEAR(eq.phi, 0.5 * core::pi, 1e-10);
  // Swept area: A_F = 4 R h atanh(c) / (c K(c)) (integrating 2 r dz in closed form).
  const double K = std::comp_ellint_1(p->c);
  EXPECT_REL_NEAR(path->swept_area(), 4 * R * h * std::atanh(p->c) / (p->c * K), 1e-9,
                  "composite Gauss quadrature of a smooth integrand");
  // zeta/h = 1 - F(asin(r/R); c)/K at sampled points
  for (double f : {0.05, 0.2, 0.35, 0.49}) {
    const auto pt = path->at(f * path->length());
    const double zeta = pt.z - h;
    EXPECT_NEAR(zeta / h, 1.0 - std::ellint_1(p->c, std::asin(pt.r / R)) / K, 1e-10);
  }
}

TEST(Troposkien, StringEquilibriumWithClosedFormTension) {
  // For the troposkien, the closed-form tension and the path satisfy the string equations
  // (eq. 2.8a and 2.8e with Q1 = 0, f = centrifugal sigma A Omega^2 r e_r):
  //   kappa tau = sigma A Omega^2 r sin(phi),  d tau/ds = -sigma A Omega^2 r cos(phi).
  // This ties the path's phi and kappa to the tension closed form independently.
  const double h = 4.0;
  auto path = geometry::make_troposkien_path(geometry::TroposkienLengthSpec{1.6, h});
  const auto& p = *path->troposkien();
  const double ds = 1e-5 * path->length();
  for (double f : {0.08, 0.2, 0.33, 0.5, 0.61, 0.9}) {
    const auto pt = path->at(f * path->length());
    const double tau = geometry::troposkien_tension_per_mass_omega2(p, h, pt.r);
    EXPECT_REL_NEAR(pt.kappa * tau, pt.r * std::sin(pt.phi), 1e-9, "normal equilibrium");
    const double tp = geometry::troposkien_tension_per_mass_omega2(p, h, path->at(pt.s + ds).r);
    const double tm = geometry::troposkien_tension_per_mass_omega2(p, h, path->at(pt.s - ds).r);
    // central difference: O(ds^2) truncation
    EXPECT_NEAR((tp - tm) / (2 * ds), -pt.r * std::cos(pt.phi), 1e-6 * tau / path->length());
  }
}

TEST(Sandia17m, PublishedDimensions) {
  // SPEC §3 geometry checks for the 17-m (R = 8.365 m, arc radius 5.64 m, straights 6.21 m):
  // hub-to-hub 15.868 m, blade 24.469 m (arc 12.049 m), A_F = 181.2 m^2, arc meets the straights at
  // r = 5.442 m, 4.942 m above and below the equator. Tolerances: half a unit of the last digit.
  auto path = geometry::make_sandia_path({8.365, 5.64, 6.21});
  EXPECT_NEAR(path->height(), 15.868, 5e-4);
  EXPECT_NEAR(path->length(), 24.469, 5e-4);
  const auto bp = path->breakpoints();
  ASSERT_EQ(bp.size(), 2u);
  EXPECT_NEAR(bp[1] - bp[0], 12.049, 5e-4);
  EXPECT_NEAR(path->swept_area(), 181.2, 0.05);
  const double h = 0.5 * path->height();
  const auto j1 = path->at(bp[0]);
  const auto j2 = path->at(bp[1]);
  EXPECT_NEAR(j1.r, 5.442, 5e-4);
  EXPECT_NEAR(j1.z - h, 4.942, 5e-4);
  EXPECT_NEAR(j2.r, 5.442, 5e-4);
  EXPECT_NEAR(j2.z - h, -4.942, 5e-4);
  EXPECT_NEAR(path->max_radius(), 8.365, 1e-9);
  EXPECT_NEAR(path->at(0.0).r, 0.0, 1e-15);
  EXPECT_NEAR(path->at(path->length()).z, 0.0, 1e-12);
}

TEST(PointsPath, ConvergesToTheTroposkienAtFourthOrder) {
  // A troposkien sampled at n points and re-interpolated by the not-a-knot spline r(z): the error
  // in r at fixed z falls like n^-4 (cubic spline). Measured: 3.6e-7, 4.9e-8, 2.0e-9 for n = 40,
  // 80, 160 (orders 2.9 then 4.6: 40 points is still pre-asymptotic), so the rate is fitted on
  // 80 -> 160.
  const double R = 5.0;
  const double h = 6.0;
  auto exact = geometry::make_troposkien_path(geometry::TroposkienSpec{R, h});
  auto error_for = [&](int n) {
    geometry::PointsSpec spec;
    for (int i = 0; i <= n; ++i) {
      // sample uniformly in z (the spline's variable)
      const double z = 2 * h * i / n;
      // invert z(s) of the exact path by bisection on s
      double lo = 0.0, hi = exact->length();
      for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (lo + hi);
        (exact->at(mid).z > z ? lo : hi) = mid;
      }
      spec.z.push_back(z);
      spec.r.push_back(exact->at(0.5 * (lo + hi)).r);
    }
    auto path = geometry::make_points_path(spec);
    double err = 0.0;
    // interior check points away from the hubs, where dr/dz is finite and smooth
    for (double z : {3.07, 4.53, 6.11, 7.49, 9.02}) {  // between knots
      double lo = 0.0, hi = path->length();
      for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (lo + hi);
        (path->at(mid).z > z ? lo : hi) = mid;
      }
      const double r_spline = path->at(0.5 * (lo + hi)).r;
      lo = 0.0;
      hi = exact->length();
      for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (lo + hi);
        (exact->at(mid).z > z ? lo : hi) = mid;
      }
      err = std::max(err, std::abs(r_spline - exact->at(0.5 * (lo + hi)).r));
    }
    return err;
  };
  const double e40 = error_for(40);
  const double e80 = error_for(80);
  const double e160 = error_for(160);
  EXPECT_LT(e80, e40);
  const double order = std::log2(e80 / e160);
  EXPECT_GT(order, 3.5) << "errors " << e40 << ", " << e80 << ", " << e160;
  EXPECT_LT(e160, 1e-8 * R);
}
