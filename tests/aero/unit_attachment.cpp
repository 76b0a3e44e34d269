// How a blade is attached and what else turns with it: flow curvature (Migliore's virtual
// airfoil), the mount point, the pitch along the span (aero/flow_curvature.hpp) and the
// parasitic drag of struts, joints and the column (aero/parasitic.hpp), each against its closed
// form.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <memory>

#include "aero/element.hpp"
#include "aero/flow_curvature.hpp"
#include "aero/parasitic.hpp"
#include "aero/vortex_model.hpp"
#include "aero_cases.hpp"
#include "core/error.hpp"
#include "core/frames.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

using namespace vawt;
using Eigen::Vector3d;

namespace {

/// Migliore, Wolfe & Fanucci (1980), to first order in c/R: camber c/(8R), incidence of the
/// virtual chord (c/R)(1/2 - x_m/c), thin-airfoil total (c/R)(3/4 - x_m/c).
struct FirstOrder {
  double camber, incidence, total;
};
FirstOrder migliore_first_order(double c_over_r, double x_m) {
  return {c_over_r / 8.0, c_over_r * (0.5 - x_m), c_over_r * (0.75 - x_m)};
}

}  // namespace

TEST(FlowCurvature, VirtualAirfoilMatchesMiglioresFirstOrderResultAtThirdOrder) {
  // The mapped mean line xi = R atan(d/R), eta = (R/2) ln(1 + d^2/R^2) expands as
  // xi = d - d^3/(3 R^2), eta = d^2/(2R) - d^4/(4 R^3): the first-order closed forms are off by
  // O((c/R)^3) in the angles and by O((c/R)^2) relative in the camber. The test fits the
  // angles' error order (halving c/R must divide it by 8, +-15 % for the next term) and keeps
  // it below (c/R)^3 (the expansion's coefficients are 1/3 and less).
  for (double x_m : {0.0, 0.25, 0.5}) {
    double prev_inc = 0.0, prev_tot = 0.0;
    for (double cr : {0.2, 0.1, 0.05}) {
      const aero::VirtualAirfoil v = aero::migliore_virtual_airfoil(cr, x_m);
      const FirstOrder f = migliore_first_order(cr, x_m);
      const double e_inc = std::abs(v.incidence - f.incidence);
      const double e_tot = std::abs(v.total - f.total);
      EXPECT_LT(e_inc, cr * cr * cr) << "x_m " << x_m << " c/R " << cr;
      EXPECT_LT(e_tot, cr * cr * cr) << "x_m " << x_m << " c/R " << cr;
      // camber c/(8R): a circular arc of radius R has sagitta R - sqrt(R^2 - c^2/4)
      EXPECT_REL_NEAR(v.camber, f.camber, cr * cr, "camber c/(8R), O((c/R)^2) relative");
      if (prev_inc > 1e-12) {
        EXPECT_NEAR(prev_inc / e_inc, 8.0, 1.2) << "third order, x_m " << x_m;
      }
      if (prev_tot > 1e-12) {
        EXPECT_NEAR(prev_tot / e_tot, 8.0, 1.2) << "third order, x_m " << x_m;
      }
      prev_inc = e_inc;
      prev_tot = e_tot;
    }
  }
  // the 17-m rotor's equator: C/R = 0.61/8.365, quarter-chord mount: total 2.09 deg to first
  // order
  const double cr = 0.61 / 8.365;
  EXPECT_REL_NEAR(aero::migliore_virtual_airfoil(cr, 0.25).total, 0.5 * cr, cr * cr,
                  "(c/R)/2 at x_m = c/4, O((c/R)^2) relative");
  // odd in c/R (the axis on the other side mirrors every angle), none on a straight path
  const aero::VirtualAirfoil a = aero::migliore_virtual_airfoil(0.1, 0.3);
  const aero::VirtualAirfoil b = aero::migliore_virtual_airfoil(-0.1, 0.3);
  EXPECT_DOUBLE_EQ(a.total, -b.total);
  EXPECT_DOUBLE_EQ(a.camber, -b.camber);
  EXPECT_EQ(aero::migliore_virtual_airfoil(0.0, 0.3).total, 0.0);
}

TEST(FlowCurvature, ModelOffsetIsTheHalfChordCurvatureIndependentOfTheMount) {
  // total - atan((1/4 - x_m) c/R) = (c/R)/2 + O((c/R)^3) for any mount
  for (double x_m : {0.0, 0.25, 0.4, 0.75}) {
    const double cr = 0.05;
    EXPECT_NEAR(aero::curvature_alpha_offset(cr, x_m), 0.5 * cr, cr * cr * cr) << x_m;
  }
}

namespace {
/// A rigid straight vertical element at azimuth theta, radius r, the path running from the top
/// hub down (s = -j, n = s x c toward the axis, as the shipped paths).
struct Vertical {
  double theta, r;
  Vector3d a() const { return core::R_in_rot(theta) * Vector3d(r, 0.0, 3.0); }
  Vector3d b() const { return core::R_in_rot(theta) * Vector3d(r, 0.0, 1.0); }
  geometry::PathPoint mid() const {
    geometry::PathPoint p;
    p.r = r;
    p.z = 2.0;
    return p;
  }
};
}  // namespace

TEST(MountPoint, StillAirIncidenceOffsetIsMinusAtanOfTheQuarterChordOffsetOverRadius) {
  // In still air UR = Omega r c at the mount; the quarter chord, (x_m - 1/4) C ahead along -c,
  // moves on a circle whose tangent is turned from the chord: UR.n = Omega (x_m - 1/4) C (n.e_r)
  // and alpha = -atan((x_m - 1/4) C (n.e_r) / r) exactly (n.e_r = -1 here: n toward the axis).
  aero::AeroParams p;
  p.chord = 0.5;
  // still air: a vanishing wind, whose U/(Omega r) <= 1e-14 rad is below the tolerance below
  const aero::OperatingPoint op{10.0, 1e-13, 0.01};
  for (double r : {0.5, 1.0, 3.0}) {
    for (double x_m : {0.0, 0.25, 0.5, 1.0}) {
      p.mount_x_over_c = x_m;
      const Vertical el{core::deg_to_rad(40.0), r};
      const aero::ElementKinematics k =
          aero::element_kinematics(el.a(), el.b(), el.mid(), el.theta, p, op, nullptr, 0);
      const aero::ElementFlow f = aero::element_flow(k, Vector3d::Zero(), p);
      const double expected = aero::mount_alpha_offset(-p.chord / r, x_m);
      EXPECT_NEAR(f.alpha, expected, 1e-13) << "r " << r << " x_m " << x_m;  // round-off
      EXPECT_NEAR(expected, -std::atan((x_m - 0.25) * p.chord * -1.0 / r), 1e-15);
      EXPECT_EQ(k.alpha_offset, 0.0);  // no flow curvature unless asked for
    }
  }
}

TEST(FlowCurvature, ElementReadsItsTableAtTheVirtualIncidence) {
  aero::AeroParams p;
  p.chord = 0.5;
  p.flow_curvature = aero::FlowCurvature::kMigliore;
  const aero::OperatingPoint op{10.0, 4.0, 0.01};
  const Vertical el{core::deg_to_rad(100.0), 2.0};
  const aero::ElementKinematics k =
      aero::element_kinematics(el.a(), el.b(), el.mid(), el.theta, p, op, nullptr, 0);
  // n toward the axis: C (n.e_r)/r = -C/r; the lift turned toward the axis is a negative alpha
  EXPECT_DOUBLE_EQ(k.alpha_offset, aero::curvature_alpha_offset(-0.25, 0.25));
  EXPECT_LT(k.alpha_offset, 0.0);
  const aero::ElementFlow f = aero::element_flow(k, Vector3d::Zero(), p);
  EXPECT_DOUBLE_EQ(f.alpha_section, f.alpha + k.alpha_offset);
}

TEST(PitchAlongSpan, TableInterpolatesLinearlyAndHoldsItsEnds) {
  aero::AeroParams p;
  p.pitch = 0.3;
  EXPECT_EQ(aero::pitch_at(p, 0.4), 0.3);  // no table: the constant pitch
  p.pitch_s_over_length = {0.2, 0.6, 1.0};
  p.pitch_along_span = {0.0, 0.04, -0.02};
  EXPECT_EQ(aero::pitch_at(p, 0.0), 0.0);
  EXPECT_NEAR(aero::pitch_at(p, 0.4), 0.02, 1e-17);
  EXPECT_NEAR(aero::pitch_at(p, 0.9), 0.04 - 0.75 * 0.06, 1e-17);
  EXPECT_EQ(aero::pitch_at(p, 1.0), -0.02);
}

TEST(PitchAlongSpan, ConstantTableReproducesTheConstantPitchExactly) {
  // Same rotor, 3 degrees of pitch given once as pitch_deg and once as a table with the same
  // value at every station: every step's torque is bit-identical (the table's interpolation of
  // equal values returns the value itself).
  aero::AeroParams a = test::vdart3(false);
  a.pitch = core::deg_to_rad(3.0);
  aero::AeroParams b = a;
  b.pitch = 0.0;  // unused once a table is given
  b.pitch_s_over_length = {0.0, 0.3, 1.0};
  b.pitch_along_span = {a.pitch, a.pitch, a.pitch};
  aero::VortexModel ma(a, test::vdart3_op(16)), mb(b, test::vdart3_op(16));
  for (int n = 0; n < 20; ++n) {
    ma.step();
    mb.step();
    ASSERT_EQ(ma.torque(), mb.torque()) << "step " << n;
  }
  // and a linear twist does change the loads (the table is used)
  aero::AeroParams t = a;
  t.pitch_s_over_length = {0.0, 1.0};
  t.pitch_along_span = {0.0, 2.0 * a.pitch};
  aero::VortexModel mt(t, test::vdart3_op(16));
  for (int n = 0; n < 20; ++n)
    mt.step();
  EXPECT_NE(mt.torque(), ma.torque());
}

TEST(Parasitic, StrutPowerIsTheClosedFormOfARotatingDragForce) {
  // P = 1/2 rho CD c Omega^3 [(r_o^4 - r_i^4)/4 + (U/Omega)^2 (r_o^2 - r_i^2)/4] per strut
  // (aero/parasitic.hpp: crossflow principle, <(Omega r + U cos psi)^2> = (Omega r)^2 + U^2/2
  // for U < Omega r_inner); still air: the first term alone. The quadrature is exact for these
  // integrands (Simpson on a cubic, the trapezoid on a trigonometric quadratic): round-off.
  aero::ParasiticParams pp;
  pp.struts.push_back({2.0, 0.5, 3.0, 0.2, 0.05});
  const double rho = 1.2, omega = 6.0;
  const auto closed = [&](double u) {
    const double ri = 0.5, ro = 3.0;
    return 3 * 0.5 * rho * 0.05 * 0.2 * std::pow(omega, 3) *
           ((std::pow(ro, 4) - std::pow(ri, 4)) / 4 +
            (u / omega) * (u / omega) * (ro * ro - ri * ri) / 4);
  };
  for (double u : {1e-13, 1.0, 2.9}) {  // U < Omega r_inner = 3 m/s
    const aero::ParasiticLosses l = aero::parasitic_losses(pp, 3, {omega, u, 0.01}, rho, 1.5e-5);
    EXPECT_REL_NEAR(l.strut_power_w, closed(u), 1e-12, "closed form, exact quadrature");
    EXPECT_EQ(l.joint_power_w, 0.0);
    EXPECT_EQ(l.column_drag_n, 0.0);
  }
}

TEST(Parasitic, JointPowerInStillAirIsHalfRhoCdaOmegaCubedRCubed) {
  aero::ParasiticParams pp;
  pp.joints.push_back({1.0, 2.5, 0.01});
  const double rho = 1.225, omega = 5.0;
  const aero::ParasiticLosses l = aero::parasitic_losses(pp, 2, {omega, 1e-13, 0.01}, rho, 1.5e-5);
  EXPECT_REL_NEAR(l.joint_power_w, 2 * 0.5 * rho * 0.01 * std::pow(omega * 2.5, 3), 1e-12,
                  "|W| W_t = (Omega r)^2 in still air");
}

TEST(Parasitic, ColumnDragUsesTheCylinderCdAtItsReynoldsNumber) {
  // White (2006) eq. 3-225 below Re 2e5: CD = 1 + 10 Re^(-2/3); Re 1e4: 1.215
  EXPECT_NEAR(aero::cylinder_cd(1e4), 1.0 + 10.0 * std::pow(1e4, -2.0 / 3.0), 1e-15);
  EXPECT_NEAR(aero::cylinder_cd(2e5 * (1 + 1e-9)), 1.0029240, 1e-6);  // continuous at 2e5
  EXPECT_NEAR(aero::cylinder_cd(5e5), 0.3, 1e-12);                    // the crisis' minimum
  EXPECT_NEAR(aero::cylinder_cd(1e7), 0.7, 1e-12);                    // transcritical (Roshko 1961)
  aero::ParasiticParams pp;
  pp.column = {0.1, 0.0, 10.0, 0.0};
  const double u = 1.5, nu = 1.5e-5, rho = 1.2;  // Re = 1e4
  const aero::ParasiticLosses l = aero::parasitic_losses(pp, 2, {4.0, u, 0.01}, rho, nu);
  EXPECT_REL_NEAR(l.column_re, 1e4, 1e-12, "U D / nu");
  EXPECT_REL_NEAR(l.column_drag_n, 0.5 * rho * aero::cylinder_cd(1e4) * 0.1 * 10.0 * u * u, 1e-12,
                  "uniform wind: F = 1/2 rho CD D H U^2");
  EXPECT_EQ(l.column_power_w, 0.0);  // its drag absorbs no shaft power
  EXPECT_FALSE(l.column_shadow);     // and its wake's deficit is off unless asked for
}

TEST(PitchAlongSpan, ModelRefusesATableItCannotUse) {
  aero::AeroParams p = test::vdart3(false);
  p.pitch_s_over_length = {0.0, 1.0};
  p.pitch_along_span = {0.0};
  EXPECT_THROW(aero::validate(p, test::vdart3_op(16)), core::InputError);
  p.pitch_along_span = {0.0, 0.1};
  p.pitch_s_over_length = {0.5, 0.2};
  EXPECT_THROW(aero::validate(p, test::vdart3_op(16)), core::InputError);
  p.pitch_s_over_length = {0.2, 0.5};
  p.mount_x_over_c = 1.2;
  EXPECT_THROW(aero::validate(p, test::vdart3_op(16)), core::InputError);
  p.mount_x_over_c = 0.3;
  EXPECT_NO_THROW(aero::validate(p, test::vdart3_op(16)));
}

TEST(ColumnShadow, PowlesDeficitMatchesItsClosedFormAndVanishesOutsideTheWake) {
  // Powles (1983) in column radii xb, yb: CD / sqrt(rb) cos^2(pi/2 yb / sqrt(rb)), rb = |(xb, yb)|
  aero::Column c{0.2, 0.0, 10.0, 0.0};
  c.shadow = true;
  const double cd = 0.9;
  const double xb = 40.0, yb = 3.0;  // 4 m behind the axis, 0.3 m across
  const double rb = std::hypot(xb, yb);
  const double shape = std::cos(0.5 * core::pi * yb / std::sqrt(rb));
  EXPECT_NEAR(aero::column_shadow(c, cd, {4.0, 5.0, 0.3}), cd / std::sqrt(rb) * shape * shape,
              1e-15);
  EXPECT_NEAR(aero::column_shadow(c, cd, {4.0, 5.0, 0.0}), cd / std::sqrt(40.0), 1e-15);
  EXPECT_EQ(aero::column_shadow(c, cd, {-4.0, 5.0, 0.0}), 0.0);  // upwind of the column
  EXPECT_EQ(aero::column_shadow(c, cd, {4.0, 10.5, 0.0}), 0.0);  // above its top
  EXPECT_EQ(aero::column_shadow(c, cd, {4.0, -0.5, 0.0}), 0.0);  // below its bottom
  EXPECT_EQ(aero::column_shadow(c, cd, {4.0, 5.0, 0.64}), 0.0);  // outside the wake's width
  EXPECT_EQ(aero::column_shadow(c, cd, {0.05, 5.0, 0.0}), 0.5);  // capped close behind it
  c.shadow = false;
  EXPECT_EQ(aero::column_shadow(c, cd, {4.0, 5.0, 0.0}), 0.0);  // off unless asked for
}

TEST(ColumnShadow, DeficitIntegratedAcrossTheFarWakeIsTheDragsMomentumDeficit) {
  // Far behind the column (rb -> xb) int u_def dy = U CD (D/2) int_{-1}^{1} cos^2(pi t / 2) dt
  // sqrt(xb) / sqrt(xb) = U CD D / 2: the momentum flux deficit rho U^2 CD D / 2 is the drag per
  // length. Midpoint rule over the wake's width; the remainder is the rb = sqrt(xb^2 + yb^2)
  // correction, O(yb^2 / xb^2) = O(1 / xb) across a width yb ~ sqrt(xb).
  aero::Column c{0.3, 0.0, 10.0, 1.2};
  c.shadow = true;
  for (double xb : {100.0, 1000.0, 10000.0}) {
    const double x = xb * 0.15;
    const double half_width = 1.1 * std::sqrt(xb) * 0.15;
    constexpr int n = 20000;
    const double h = 2.0 * half_width / n;
    double sum = 0.0;
    for (int k = 0; k < n; ++k)
      sum += aero::column_shadow(c, c.cd, {x, 5.0, -half_width + (k + 0.5) * h}) * h;
    // measured 0.065 / xb at each xb (the correction's coefficient; the midpoint rule's own
    // error is below 1e-8 here): 0.1 / xb bounds it and holds its 1/xb decay
    EXPECT_NEAR(sum / (0.5 * c.cd * c.diameter), 1.0, 0.1 / xb) << "xb " << xb;
    std::printf("  xb %g: integral / (U CD D / 2) - 1 = %.3e, times xb %.3f\n", xb,
                sum / (0.5 * c.cd * c.diameter) - 1.0,
                (sum / (0.5 * c.cd * c.diameter) - 1.0) * xb);
  }
}

TEST(ColumnShadow, ShadesTheFreeStreamOfAnElementDownwindOfTheColumnOnly) {
  aero::AeroParams p;
  p.chord = 0.5;
  const aero::OperatingPoint op{4.0, 6.0, 0.01};
  aero::Column c{0.1, 0.0, 10.0, 0.0};  // cd auto: Re = 6 * 0.1 / nu
  c.shadow = true;
  const double cd = aero::column_drag_cd(c, 6.0, p.kinematic_viscosity);
  EXPECT_DOUBLE_EQ(cd, aero::cylinder_cd(6.0 * 0.1 / p.kinematic_viscosity));
  for (double theta_deg : {270.0, 90.0}) {  // x_in = -r sin(theta): downwind at 270 deg
    const Vertical el{core::deg_to_rad(theta_deg), 2.0};
    p.shadow_column = aero::Column{};
    const aero::ElementKinematics open =
        aero::element_kinematics(el.a(), el.b(), el.mid(), el.theta, p, op, nullptr, 0);
    p.shadow_column = c;
    const aero::ElementKinematics shaded =
        aero::element_kinematics(el.a(), el.b(), el.mid(), el.theta, p, op, nullptr, 0);
    // the midpoint 2 m behind the axis on the wake's centre line: xb = 40
    const double expected = theta_deg == 270.0 ? 6.0 * cd / std::sqrt(40.0) : 0.0;
    EXPECT_NEAR(open.u_kin_in.x() - shaded.u_kin_in.x(), expected, 1e-13) << theta_deg;
    EXPECT_EQ(open.u_kin_in.y(), shaded.u_kin_in.y());
    EXPECT_EQ(open.u_kin_in.z(), shaded.u_kin_in.z());
  }
}
