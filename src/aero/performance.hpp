#pragma once
/// \file
/// Rotor performance coefficients, defined once (SPEC.md §3 "Loads and performance", thesis
/// eqs. 3.16-3.17):
///     CP  = P / (rho/2 A_F U_inf^3)                 power coefficient
///     CQ  = Q / (rho/2 A_F R U_inf^2)               torque coefficient
///     TSR = R Omega / U_inf                         tip-speed ratio
///     U_inf = R Omega / TSR                         the wind speed of a tip-speed ratio
/// with P = Omega Q the power [W], Q the torque about the rotor axis [N m], rho the air density
/// [kg/m^3], A_F the swept (projected) area [m^2], R the rotor's (largest) radius [m], Omega the
/// rotor speed [rad/s] and U_inf the reference (equator) wind speed [m/s],
/// core::WindProfile::reference_speed(). Revolution averages are the caller's: pass the mean power
/// or torque.
///
/// Floating point: the operations are written in the order the tools' outputs were produced with
/// (rho/2 A_F first, then the speeds, U_inf^3 as std::pow(U_inf, 3)), so that switching a call
/// site to these functions leaves its output files byte-identical. Do not "simplify" them.
///
/// Usage:
///   const double cp = vawt::aero::power_coefficient(omega * torque, p.air_density,
///                                                   model.swept_area(), u_inf);
///   const double u = vawt::aero::wind_speed_for_tsr(path->max_radius(), omega, 4.36);
#include <cmath>

namespace vawt::aero {

/// CP = power / (0.5 rho A_F U^3) [-]; power [W], air_density [kg/m^3], swept_area [m^2],
/// wind_speed [m/s].
inline double power_coefficient(double power, double air_density, double swept_area,
                                double wind_speed) {
  return power / (0.5 * air_density * swept_area * std::pow(wind_speed, 3));
}

/// CQ = torque / (0.5 rho A_F R U^2) [-]; torque [N m], air_density [kg/m^3], swept_area [m^2],
/// radius [m], wind_speed [m/s].
inline double torque_coefficient(double torque, double air_density, double swept_area,
                                 double radius, double wind_speed) {
  return torque / (0.5 * air_density * swept_area * radius * wind_speed * wind_speed);
}

/// TSR = radius omega / wind_speed [-]; radius [m], omega [rad/s], wind_speed [m/s].
inline double tip_speed_ratio(double radius, double omega, double wind_speed) {
  return radius * omega / wind_speed;
}

/// U_inf = radius omega / tsr [m/s]; radius [m], omega [rad/s], tsr [-].
inline double wind_speed_for_tsr(double radius, double omega, double tsr) {
  return radius * omega / tsr;
}

}  // namespace vawt::aero
