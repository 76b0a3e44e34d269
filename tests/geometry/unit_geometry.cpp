// Interface contracts of every blade path: dr/ds = cos(phi), dz/ds = -sin(phi), kappa = dphi/ds.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "geometry/blade_path.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {
std::vector<geometry::BladePathPtr> all_paths() {
  geometry::PointsSpec pts;
  for (int i = 0; i <= 20; ++i) {
    const double z = 10.0 * i / 20;
    pts.z.push_back(z);
    pts.r.push_back(4.0 * std::sin(core::pi * z / 10.0) + 0.3);
  }
  return {geometry::make_troposkien_path(geometry::TroposkienSpec{5.0, 4.0}),
          geometry::make_sandia_path({8.365, 5.64, 6.21}),
          geometry::make_straight_path({1.0, 2.0, 6.0}), geometry::make_points_path(pts)};
}
}  // namespace

TEST(BladePath, TangentAndCurvatureAreConsistentWithPositions) {
  for (const auto& path : all_paths()) {
    const double L = path->length();
    const double ds = 1e-5 * L;
    std::vector<double> breaks = path->breakpoints();
    for (int i = 1; i < 40; ++i) {
      const double s = L * i / 40.0;
      bool near_break = false;
      for (double b : breaks)
        near_break = near_break || std::abs(s - b) < 2 * ds;
      if (near_break) continue;
      const auto p = path->at(s);
      const auto a = path->at(s - ds);
      const auto b = path->at(s + ds);
      // central differences, O(ds^2) truncation
      EXPECT_NEAR((b.r - a.r) / (2 * ds), std::cos(p.phi), 1e-7) << path->describe() << " s=" << s;
      EXPECT_NEAR((b.z - a.z) / (2 * ds), -std::sin(p.phi), 1e-7) << path->describe();
      EXPECT_NEAR((b.phi - a.phi) / (2 * ds), p.kappa, 1e-6 * (1.0 + std::abs(p.kappa)))
          << path->describe() << " s=" << s;
      EXPECT_NEAR(p.s, s, 1e-12 * L);
    }
    // unit speed: the chord between close points has the arc's length
    const auto a = path->at(0.3 * L);
    const auto b = path->at(0.3 * L + ds);
    EXPECT_NEAR(std::hypot(b.r - a.r, b.z - a.z), ds, 1e-9 * ds) << path->describe();
  }
}

TEST(BladePath, StraightBlade) {
  auto path = geometry::make_straight_path({3.0, 3.0, 10.0});
  EXPECT_DOUBLE_EQ(path->length(), 10.0);
  EXPECT_DOUBLE_EQ(path->at(4.0).r, 3.0);
  EXPECT_DOUBLE_EQ(path->at(4.0).z, 6.0);
  EXPECT_NEAR(path->at(4.0).phi, 0.5 * core::pi, 1e-15);
  EXPECT_NEAR(path->swept_area(), 2 * 3.0 * 10.0, 1e-10);
}

TEST(BladePath, BadInputsNameTheKey) {
  geometry::PointsSpec bad;
  bad.z = {0, 1, 3, 2, 4};
  bad.r = {0, 1, 1, 1, 0};
  try {
    geometry::make_points_path(bad);
    FAIL() << "non-monotonic path accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("geometry.points[3].z"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("monotonic"), std::string::npos) << e.what();
  }
  EXPECT_THROW(geometry::make_sandia_path({5.0, 6.0, 3.0}), core::InputError);  // arc > R
  EXPECT_THROW(geometry::make_sandia_path({8.0, 5.0, -1.0}), core::InputError);
  EXPECT_THROW(geometry::make_troposkien_path(geometry::TroposkienLengthSpec{0.9, 1.0}),
               core::InputError);
  EXPECT_THROW(geometry::make_straight_path({1.0, 1.0, 0.0}), core::InputError);
}
