#pragma once
/// \file
/// The operating point of a run, built once from the validated case (io::operating_point) and
/// read by every engine: rotor speed, wind, time step. SI units; the rpm, mph and per-revolution
/// forms the user writes are converted at the edge (io) and nowhere else. The tip-speed ratio
/// that relates them is defined here once (aero/performance.hpp uses the same functions).
///
/// Frames: inertial <i, j, k> with i downwind and j up the rotor axis (SPEC.md §1); the rotor
/// turns at +omega about j, so a blade at azimuth theta = omega t.
///
/// Time step: a rotating rotor is marched in steps of one revolution over steps_per_rev,
///     dt = 2 pi / (omega steps_per_rev)                                        (time_step())
/// and a rotor at rest (omega = 0: a fixed blade in the wind) in a time step given directly.
///
/// Usage:
///   vawt::core::OperatingPoint op{vawt::core::rpm_to_rad_s(50.6), 10.0,
///                                 vawt::core::time_step(vawt::core::rpm_to_rad_s(50.6), 40)};
///   double u = op.wind.speed_at(z);
#include "core/units.hpp"

namespace vawt::core {

/// Free-stream wind along +i. Uniform today: one speed at every height; the place where a
/// sheared profile U(z) goes (speed_at takes the height above the ground).
class WindProfile {
 public:
  WindProfile() = default;
  /// A uniform wind of `speed` [m/s] (implicit: an operating point reads {omega, U, dt}).
  WindProfile(double speed) : speed_(speed) {}  // NOLINT(google-explicit-constructor)
  /// U_inf at the reference (equator) height [m/s]: the speed of TSR, CP and CQ.
  double reference_speed() const { return speed_; }
  /// U_inf at height z [m] (along j) [m/s].
  double speed_at(double /*z*/) const { return speed_; }

 private:
  double speed_ = 0.0;  ///< [m/s]
};

struct OperatingPoint {
  double omega = 0.0;  ///< rotor speed Omega about +j [rad/s] (0: a rotor at rest)
  WindProfile wind;    ///< free stream along +i
  double dt = 0.0;     ///< time step of the aerodynamic march [s]
};

/// The time step of steps_per_rev steps per revolution at rotor speed omega [rad/s] -> [s].
inline double time_step(double omega, int steps_per_rev) {
  return two_pi / (omega * steps_per_rev);
}

/// TSR = radius omega / wind_speed [-]; radius [m], omega [rad/s], wind_speed [m/s].
inline double tip_speed_ratio(double radius, double omega, double wind_speed) {
  return radius * omega / wind_speed;
}

/// U_inf = radius omega / tsr [m/s]; radius [m], omega [rad/s], tsr [-].
inline double wind_speed_for_tsr(double radius, double omega, double tsr) {
  return radius * omega / tsr;
}

}  // namespace vawt::core
