#include <gtest/gtest.h>

#include "core/error.hpp"
#include "section/properties.hpp"
#include "section/thin_walled.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {
section::NacaShellSpec naca15() {
  section::NacaShellSpec spec;
  spec.chord = 0.61;
  spec.thickness_ratio = 0.15;
  spec.wall_thickness = 0.005;
  spec.material = section::material_by_name("aluminium-6063-t6");
  return spec;
}
}  // namespace

TEST(NacaShell, UniformWallScalesStiffnessAndMassTogether) {
  // The brief's observation: with a uniform wall, stiffnesses and mass scale with the wall
  // thickness, so omega/Omega cannot depend on it. Halving t halves EA, EI, GJ, mass (to the
  // midline corrections: the skin sits inside the profile, and the trailing edge closes where the
  // half thickness reaches t/2, a chord loss of ~2 % at t = 5 mm that moves I_edge ~ c^3 by ~3 %).
  auto a = naca15();
  auto b = naca15();
  b.wall_thickness = 0.0025;
  const auto pa = section::compute_naca_shell(a, "section").props;
  const auto pb = section::compute_naca_shell(b, "section").props;
  EXPECT_REL_NEAR(pa.mass / pb.mass, 2.0, 0.03, "midline offset moves with t");
  EXPECT_REL_NEAR((pa.EI_edge / pa.mass) / (pb.EI_edge / pb.mass), 1.0, 0.05,
                  "trailing-edge closure moves with t");
  EXPECT_REL_NEAR((pa.EI_flat / pa.mass) / (pb.EI_flat / pb.mass), 1.0, 0.07,
                  "flatwise I is more sensitive to the inward offset of a thin profile");
}

TEST(NacaShell, SparAndWebsStiffenAndNonstructuralMassAddsMass) {
  auto base = naca15();
  auto spar = base;
  spar.spar_end_x_over_c = 0.3;
  spar.spar_wall_thickness = 0.010;
  spar.webs.push_back({0.3, 0.006});
  const auto p0 = section::compute_naca_shell(base, "section").props;
  const auto p1 = section::compute_naca_shell(spar, "section").props;
  EXPECT_GT(p1.EA, p0.EA);
  EXPECT_GT(p1.GJ, p0.GJ);
  EXPECT_GT(p1.mass, p0.mass);
  // a thicker nose moves the mass centre forward (x_alpha toward the leading edge is +)
  EXPECT_GT(p1.x_alpha, p0.x_alpha);
  auto nsm = base;
  nsm.nonstructural_mass = 5.0;
  const auto p2 = section::compute_naca_shell(nsm, "section").props;
  EXPECT_NEAR(p2.mass - p0.mass, 5.0, 1e-12);
  EXPECT_NEAR(p2.x_alpha, p0.x_alpha, 1e-12);  // placed at the wall centroid by default
  EXPECT_EQ(p2.EA, p0.EA);
}

TEST(NacaShell, OffsetsFollowTheThesisSigns) {
  const auto r = section::compute_naca_shell(naca15(), "section");
  const double b = 0.305;
  // x measured from the shear centre, positive toward the leading edge (Fig. 2.4)
  EXPECT_NEAR(r.props.x_n * b, r.walls.xi_shear_centre - r.walls.xi_centroid, 1e-14);
  EXPECT_NEAR(r.props.d0, r.walls.xi_shear_centre - 0.25 * 0.61, 1e-14);
  EXPECT_NEAR(r.props.x_te, r.walls.xi_shear_centre - 0.61, 1e-14);
  EXPECT_GT(r.props.lambda, 0.9);  // a thin airfoil: nearly all polar inertia is chordwise
  EXPECT_LT(r.props.lambda, 1.0);
}

TEST(Sections, ValidationNamesTheField) {
  section::SectionProperties p = section::compute_naca_shell(naca15(), "section").props;
  p.EI_flat = -1.0;
  try {
    section::validate(p, "section");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("section.EI_flatwise_nm2"), std::string::npos);
  }
  auto bad = naca15();
  bad.wall_thickness = 0.05;  // thicker than a quarter of the 0.09 m section
  EXPECT_THROW(section::compute_naca_shell(bad, "section"), core::InputError);
  EXPECT_THROW(section::material_by_name("unobtainium"), core::InputError);
}

TEST(Sections, TableInterpolatesLinearly) {
  section::SectionProperties a = section::compute_naca_shell(naca15(), "s").props;
  section::SectionProperties b = a;
  b.mass = 3 * a.mass;
  b.EA = 2 * a.EA;
  section::SectionTable t({{0.0, a}, {1.0, b}});
  EXPECT_NEAR(t.at(0.25).mass, 1.5 * a.mass, 1e-12 * a.mass);
  EXPECT_NEAR(t.at(0.5).EA, 1.5 * a.EA, 1e-12 * a.EA);
  EXPECT_THROW(section::SectionTable({{0.0, a}, {0.5, b}}), core::InputError);  // not covering
}
