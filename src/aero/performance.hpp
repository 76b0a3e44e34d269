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
/// Floating point: the operations are written in the order most of the tools' call sites used
/// (rho/2 A_F first, then the speeds, U_inf^3 as std::pow(U_inf, 3)). Two call sites used
/// U_inf * U_inf * U_inf (the rigid run's per-step CP and its revolutions.csv), which can differ
/// in the last bit; their 10-digit CSV columns came out unchanged (scripts/regression --exact).
///
/// Usage:
///   const double cp = vawt::aero::power_coefficient(omega * torque, p.air_density,
///                                                   model.swept_area(), u_inf);
///   const double u = vawt::aero::wind_speed_for_tsr(path->max_radius(), omega, 4.36);
#include <cmath>

#include "core/operating_point.hpp"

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

/// TSR and its wind speed: defined with the operating point (core/operating_point.hpp).
using core::tip_speed_ratio;
using core::wind_speed_for_tsr;

}  // namespace vawt::aero
