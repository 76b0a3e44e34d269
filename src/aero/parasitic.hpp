#pragma once
/// \file
/// Parasitic losses of a rotor's non-lifting parts (issue 10, item 5): the drag of struts and of
/// joints (blade-strut clamps, hub fittings given as equivalent drag areas) rotating with the
/// rotor, and the drag of the column. They are evaluated in the undisturbed free stream (the
/// wake's induction at the struts is neglected) and averaged over a revolution; the rotor's net
/// power is the wake model's less them (drivers/rigid_study.hpp: cp_gross, cp_struts,
/// cp_joints, cp_column, cp_net).
///
/// Struts (crossflow principle, Hoerner 1965, "Fluid-Dynamic Drag", ch. 3: a cylinder's section
/// drag depends on the velocity normal to its axis only): a radial strut from r_inner to r_outer
/// at height z, chord c_s and section drag coefficient CD_s sees the tangential relative speed
/// W_t = Omega r + U(z) cos(psi) (psi the strut's azimuth from upwind, the wind's radial part
/// runs along the strut). Its drag per length, 1/2 rho CD_s c_s |W_t| W_t, opposes the motion,
/// and the power it absorbs, averaged over psi, is
///     P_strut = 1/2 rho CD_s c_s Omega int_{r_inner}^{r_outer} r <|W_t| W_t>_psi dr,
/// for U < Omega r_inner in closed form <(Omega r + U cos psi)^2> = (Omega r)^2 + U^2 / 2:
///     P_strut = 1/2 rho CD_s c_s Omega^3 [(r_o^4 - r_i^4) / 4 + (U/Omega)^2 (r_o^2 - r_i^2) / 4],
/// in still air 1/2 rho CD_s c_s Omega^3 (r_o^4 - r_i^4) / 4. Computed here by quadrature (any
/// U, shear), one strut per blade for each entry.
///
/// Joints: a compact body of drag area (CD A) at radius r and height z sees the full relative
/// velocity W = U(z) i - Omega j x X; its drag 1/2 rho (CD A) |W| W absorbs
/// 1/2 rho (CD A) Omega r <|W| W_t>_psi (still air: 1/2 rho (CD A) Omega^3 r^3), one per blade.
///
/// Column: a circular cylinder of diameter D from z_bottom to z_top; its drag
/// F = int 1/2 rho CD D U(z)^2 dz with CD at Re = U D / nu (cylinder_cd) or given. The drag of
/// a column turning with the rotor acts along the wind and absorbs no shaft power (its skin
/// friction torque is negligible): its loss is the velocity deficit of its wake on the
/// downwind pass of the blades (column_power_w = 0 here; the drag is reported). With
/// Column::shadow that deficit is in the wake model's own loads (column_shadow, read by
/// aero/element.cpp), so its power loss is inside the gross CP, not a separate share.
///
/// Column shadow (Powles 1983, "The effects of tower shadow on the dynamics of a horizontal-axis
/// wind turbine", Wind Engineering 7(1) 26-42; the form of OpenFAST AeroDyn's TwrShadow = 1):
/// at a point x downstream of the axis and y across the wind, in column radii
/// xb = x / (D/2), yb = y / (D/2), rb = sqrt(xb^2 + yb^2),
///     u_deficit / U = CD / sqrt(rb) cos^2(pi/2 yb / sqrt(rb))     for xb > 0, |yb| < sqrt(rb),
/// 0 elsewhere and beyond the column's ends, capped at 1/2 (AeroDyn's limit against reversed
/// flow close behind the column). Far behind it (rb -> xb) the deficit integrated across the
/// wake is U CD D / 2: the momentum deficit rho U^2 CD D / 2 of the column's drag per length
/// (column_shadow's test). It is a far-wake fit: within a few diameters of the column it is
/// only the order of magnitude. Applied to the blade sections' free stream only; the vortex
/// wake convects in the undisturbed stream.
///
/// Units SI; heights z above the bottom hub (the blade path's z), as the free stream's U(z).
///
/// Usage:
///   vawt::aero::ParasiticParams pp;
///   pp.struts.push_back({3.0, 0.2, 3.0, 0.15, 0.02});
///   const vawt::aero::ParasiticLosses l = vawt::aero::parasitic_losses(pp, 3, op, 1.225, 1.46e-5);
#include <Eigen/Core>

#include "aero/parasitic_params.hpp"
#include "core/operating_point.hpp"

namespace vawt::aero {

/// The losses at one operating point, averaged over a revolution.
struct ParasiticLosses {
  double strut_power_w = 0.0;   ///< power absorbed by all struts [W]
  double joint_power_w = 0.0;   ///< by all joints [W]
  double column_power_w = 0.0;  ///< by the column: 0 (its drag absorbs no shaft power) [W]
  bool column_shadow = false;   ///< whether its wake's deficit is in the wake model's loads
  double column_drag_n = 0.0;   ///< the column's drag along the wind [N]
  double column_cd = 0.0;       ///< its drag coefficient [-]
  double column_re = 0.0;       ///< its Reynolds number at the reference wind speed [-]
  double total_power_w() const { return strut_power_w + joint_power_w + column_power_w; }
};

/// Drag coefficient of a smooth circular cylinder in crossflow at Reynolds number re [-]:
/// White (2006, "Viscous Fluid Flow", 3rd ed., eq. 3-225) CD = 1 + 10 Re^(-2/3) up to
/// Re = 2e5 (1.003 there); through the drag crisis, linear in log Re from it to approximate
/// smooth-cylinder values read from the measurements: 0.3 at 5e5 (Achenbach 1968, J. Fluid Mech.
/// 34(4) 625-639: the minimum, about 0.25, near Re 5e5), 0.5 at 1e6 and 0.7 at 3.5e6 (Roshko
/// 1961, J. Fluid Mech. 10(3) 345-356: about 0.7 in the transcritical range), constant above.
/// Accuracy: a few tenths in the crisis (surface roughness and turbulence move it); give the
/// column's cd where it matters.
double cylinder_cd(double re);

/// The column's wake deficit at inertial point x_in [m] (i downwind, j up, the column on the
/// axis), a fraction of the local free stream [-]; cd is the column's drag coefficient [-]
/// (column_drag_cd). 0 without Column::shadow.
double column_shadow(const Column& c, double cd, const Eigen::Vector3d& x_in);

/// The column's drag coefficient at reference wind speed u_ref [m/s] and kinematic viscosity nu
/// [m^2/s]: Column::cd, or cylinder_cd at Re = u_ref D / nu when it is 0 [-].
double column_drag_cd(const Column& c, double u_ref, double nu);

/// The losses of `pp` on a rotor of `blades` blades at operating point op (rotor speed, wind
/// profile), air density rho [kg/m^3] and kinematic viscosity nu [m^2/s].
ParasiticLosses parasitic_losses(const ParasiticParams& pp, int blades,
                                 const core::OperatingPoint& op, double rho, double nu);

}  // namespace vawt::aero
