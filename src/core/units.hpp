#pragma once
/// \file
/// Physical constants and the few unit conversions allowed at the edges (SPEC.md: SI inside;
/// rpm, degrees and mph only in keys whose names say so).
#include <cmath>

namespace vawt::core {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double two_pi = 2.0 * pi;
/// Standard acceleration of gravity [m/s^2] (CGPM 1901, exact by definition).
inline constexpr double standard_gravity = 9.80665;

/// Rotor speed: revolutions per minute -> rad/s.
inline constexpr double rpm_to_rad_s(double rpm) {
  return rpm * two_pi / 60.0;
}
/// Rotor speed: rad/s -> revolutions per minute.
inline constexpr double rad_s_to_rpm(double omega) {
  return omega * 60.0 / two_pi;
}
inline constexpr double deg_to_rad(double deg) {
  return deg * pi / 180.0;
}
inline constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / pi;
}
/// Miles per hour -> m/s (exact: 1 mile = 1609.344 m).
inline constexpr double mph_to_mps(double mph) {
  return mph * 1609.344 / 3600.0;
}
/// Pascal -> pounds per square inch.
inline constexpr double pa_to_psi(double pa) {
  return pa / 6894.757293168;
}

}  // namespace vawt::core
