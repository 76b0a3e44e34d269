// Airfoil tables: the shipped files (../shared/data/airfoils, README's sanity table) and the
// readers' handling of their pitfalls.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "aero/airfoil.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

using namespace vawt;
using core::deg_to_rad;

namespace {
std::string table(const std::string& rel) {
  return test::shared_path("data/airfoils/" + rel);
}

std::string write_temp(const std::string& name, const std::string& text) {
  // in the test's working directory (its build folder), not a shared /tmp: suites of several
  // builds (ci, asan) may run at once
  const auto dir = std::filesystem::current_path() / "vawt_airfoil_tests";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string cactus_block(double re, const std::vector<std::array<double, 3>>& rows) {
  std::string s = "Reynolds Number: " + std::to_string(re) + "\nAOA (deg) CL CD Cm25\n";
  for (const auto& r : rows) {
    s += std::to_string(r[0]) + "\t" + std::to_string(r[1]) + "\t" + std::to_string(r[2]) + "\t0\n";
  }
  return s;
}
}  // namespace

TEST(Airfoil, CactusNaca0015MatchesTheDataReadme) {
  const auto t = aero::load_airfoil(table("cactus/NACA_0015.dat"));
  ASSERT_EQ(t.blocks().size(), 11u);
  EXPECT_DOUBLE_EQ(t.min_reynolds(), 1e4);
  EXPECT_DOUBLE_EQ(t.max_reynolds(), 1e7);
  for (const auto& b : t.blocks())
    EXPECT_EQ(b.alpha.size(), 117u);
  // README sanity table (linear in alpha, at the table's own Re): 3 decimals as printed
  EXPECT_NEAR(t.at(deg_to_rad(10), 3.6e5).cl, 0.944, 5e-4);
  EXPECT_NEAR(t.at(deg_to_rad(10), 3.6e5).cd, 0.0191, 5e-5);
  EXPECT_NEAR(t.at(deg_to_rad(10), 7e5).cl, 0.994, 5e-4);
  EXPECT_NEAR(t.at(deg_to_rad(10), 1e6).cl, 1.014, 5e-4);
  double clmax = 0.0, at = 0.0;
  for (int a = 0; a <= 30; ++a) {
    const double cl = t.at(deg_to_rad(a), 3.6e5).cl;
    if (cl > clmax) {
      clmax = cl;
      at = a;
    }
  }
  EXPECT_NEAR(clmax, 0.957, 5e-4);
  EXPECT_EQ(at, 11);
  // antisymmetric CL, symmetric CD about alpha = 0
  EXPECT_NEAR(t.at(deg_to_rad(-7), 1e6).cl, -t.at(deg_to_rad(7), 1e6).cl, 1e-12);
  EXPECT_NEAR(t.at(deg_to_rad(-7), 1e6).cd, t.at(deg_to_rad(7), 1e6).cd, 1e-12);
}

TEST(Airfoil, AeroDynV101TableEqualsTheCactusOne) {
  // README: NACA_0018_AllRe.dat's Cl/Cd equal cactus/NACA_0018.dat (checked at 3.6e5, 1e6, 10 deg)
  const auto a = aero::load_airfoil(table("owensaero/NACA_0018_AllRe.dat"));
  const auto c = aero::load_airfoil(table("cactus/NACA_0018.dat"));
  EXPECT_EQ(a.blocks().size(), 10u);
  for (double re : {3.6e5, 1e6}) {
    EXPECT_NEAR(a.at(deg_to_rad(10), re).cl, c.at(deg_to_rad(10), re).cl, 1e-9);
    EXPECT_NEAR(a.at(deg_to_rad(10), re).cd, c.at(deg_to_rad(10), re).cd, 1e-9);
  }
  EXPECT_NEAR(c.at(deg_to_rad(10), 3.6e5).cl, 0.898, 5e-4);  // README sanity table
}

TEST(Airfoil, Naca0012SingleTableWithItsStepAndMislabelledRe) {
  auto t = aero::load_airfoil(table("owensaero/NACA_0012.dat"));
  ASSERT_EQ(t.blocks().size(), 1u);
  EXPECT_DOUBLE_EQ(t.min_reynolds(), 3.6e6);  // as labelled
  t.override_reynolds(3.6e5);                 // README: the values are those of Re = 3.6e5
  EXPECT_DOUBLE_EQ(t.min_reynolds(), 3.6e5);
  EXPECT_NEAR(t.at(deg_to_rad(10), 3.6e5).cl, 0.981, 5e-4);
  // alpha = 15 deg appears twice (a step from 0.3306 to 0.3792): both sides, no division by zero
  const double below = t.at(deg_to_rad(15) - 1e-9, 3.6e5).cl;
  const double above = t.at(deg_to_rad(15) + 1e-9, 3.6e5).cl;
  EXPECT_NEAR(below, 0.3306, 1e-6);
  EXPECT_NEAR(above, 0.3792, 1e-6);
  EXPECT_TRUE(std::isfinite(t.at(deg_to_rad(15), 3.6e5).cl));
  EXPECT_NEAR(t.at(deg_to_rad(-15) + 1e-9, 3.6e5).cl, -0.3306, 1e-6);
  EXPECT_EQ(t.at(deg_to_rad(5), 3.6e5).cm, 0.0);  // no Cm column
}

TEST(Airfoil, LogLinearInReynoldsAndClamping) {
  const auto t = aero::load_airfoil(table("cactus/NACA_0015.dat"));
  const double a = deg_to_rad(9);
  // geometric mean of two blocks: the mean of their values (linear in log Re)
  const double re = std::sqrt(3.6e5 * 7e5);
  EXPECT_NEAR(t.at(a, re).cl, 0.5 * (t.at(a, 3.6e5).cl + t.at(a, 7e5).cl), 1e-12);
  EXPECT_EQ(t.at(a, re).re_clamped, 0);
  const auto lo = t.at(a, 5e3);
  EXPECT_EQ(lo.re_clamped, -1);
  EXPECT_DOUBLE_EQ(lo.cl, t.at(a, 1e4).cl);
  const auto hi = t.at(a, 2e7);
  EXPECT_EQ(hi.re_clamped, 1);
  EXPECT_DOUBLE_EQ(hi.cl, t.at(a, 1e7).cl);
  // alpha wraps around
  EXPECT_NEAR(t.at(a + 2 * core::pi, 1e6).cl, t.at(a, 1e6).cl, 1e-12);
}

TEST(Airfoil, BlocksOnTheirOwnAlphaGrids) {
  // Two blocks with different alpha grids: each is interpolated on its own grid first.
  const std::string text =
      "Title: grids\n" +
      cactus_block(1e5, {{-180, 0, 1}, {0, 0, 0.01}, {10, 1.0, 0.02}, {180, 0, 1}}) +
      cactus_block(1e6, {{-180, 0, 1}, {0, 0, 0.01}, {5, 0.6, 0.01}, {20, 1.2, 0.2}, {180, 0, 1}});
  const auto t = aero::load_airfoil(write_temp("grids.dat", text));
  const double a = deg_to_rad(5);
  EXPECT_NEAR(t.at(a, 1e5).cl, 0.5, 1e-12);  // on block 1's grid: half way to 10 deg
  EXPECT_NEAR(t.at(a, 1e6).cl, 0.6, 1e-12);  // a node of block 2
  EXPECT_NEAR(t.at(a, std::sqrt(1e11)).cl, 0.55, 1e-12);
}

TEST(Airfoil, SymmetricSectionGivenForPositiveAlphaIsMirrored) {
  const std::string text = cactus_block(1e6, {{0, 0, 0.01}, {10, 1.0, 0.02}, {180, 0, 0.5}});
  const auto t = aero::load_airfoil(write_temp("half.dat", text));
  EXPECT_NEAR(t.at(deg_to_rad(-5), 1e6).cl, -0.5, 1e-12);
  EXPECT_NEAR(t.at(deg_to_rad(-5), 1e6).cd, 0.015, 1e-12);
}

TEST(Airfoil, BadFilesNameTheFileAndLine) {
  EXPECT_THROW(aero::load_airfoil(write_temp("none.dat", "nothing here\n")), core::InputError);
  EXPECT_THROW(aero::load_airfoil("/nonexistent/vawt/table.dat"), core::InputError);
  const std::string bad =
      cactus_block(1e6, {{-180, 0, 1}, {5, 0.5, 0.01}, {2, 0.2, 0.01}, {180, 0, 1}});
  try {
    aero::load_airfoil(write_temp("descending.dat", bad));
    FAIL();
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("descending.dat:5"), std::string::npos) << m;
    EXPECT_NE(m.find("ascending"), std::string::npos) << m;
  }
}
