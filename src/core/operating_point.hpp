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
#include <cmath>

#include "core/units.hpp"

namespace vawt::core {

/// Free-stream wind along +i, horizontal at every height: uniform, or sheared by a power law or
/// a logarithmic law from a reference height (atmospheric surface layer; e.g. Manwell, McGowan &
/// Rogers, Wind Energy Explained, 2nd ed. 2009, §2.3.3.2, eqs. 2.30 and 2.31):
///     power:  U(h) = U_ref (h / h_ref)^alpha                         alpha >= 0
///     log:    U(h) = U_ref ln(h / z0) / ln(h_ref / z0)                z0 > 0, h_ref > z0
/// with h the height above the ground. The rotor frame measures its height y from the bottom of
/// the axis (the bottom hub, SPEC.md §1): h = y + ground_clearance. At or below the ground (power)
/// or the roughness length (log) U = 0 (a wake node may sink there). U_ref, the speed at h_ref,
/// is the case's wind speed: the one TSR, CP and CQ are referred to.
///
/// Usage:
///   auto w = vawt::core::WindProfile::power_law(9.0, 10.0, 0.2, 2.0);  // U_ref 9 m/s at 10 m
///   double u = w.speed_at(y);  // y above the bottom hub [m]
class WindProfile {
 public:
  enum class Law { kUniform, kPower, kLog };

  WindProfile() = default;
  /// A uniform wind of `speed` [m/s] (implicit: an operating point reads {omega, U, dt}).
  WindProfile(double speed) : speed_(speed) {}  // NOLINT(google-explicit-constructor)
  /// U_ref [m/s] at reference_height [m] above the ground, exponent alpha [-], the bottom hub
  /// ground_clearance [m] above the ground. Preconditions (checked by io): alpha >= 0, heights > 0.
  static WindProfile power_law(double speed, double reference_height, double alpha,
                               double ground_clearance) {
    WindProfile w(speed);
    w.law_ = Law::kPower;
    w.h_ref_ = reference_height;
    w.alpha_ = alpha;
    w.clearance_ = ground_clearance;
    return w;
  }
  /// U_ref [m/s] at reference_height [m], roughness length z0 [m] (0 < z0 < reference_height),
  /// ground_clearance [m].
  static WindProfile log_law(double speed, double reference_height, double z0,
                             double ground_clearance) {
    WindProfile w(speed);
    w.law_ = Law::kLog;
    w.h_ref_ = reference_height;
    w.z0_ = z0;
    w.clearance_ = ground_clearance;
    return w;
  }

  /// U_inf at the reference height [m/s]: the speed of TSR, CP and CQ.
  double reference_speed() const { return speed_; }
  /// U_inf [m/s] at height y [m] above the bottom of the rotor axis (the inertial j coordinate).
  double speed_at(double y) const {
    switch (law_) {
      case Law::kUniform:
        return speed_;
      case Law::kPower: {
        const double h = y + clearance_;
        return h > 0.0 ? speed_ * std::pow(h / h_ref_, alpha_) : 0.0;
      }
      case Law::kLog: {
        const double h = y + clearance_;
        return h > z0_ ? speed_ * std::log(h / z0_) / std::log(h_ref_ / z0_) : 0.0;
      }
    }
    return speed_;
  }
  Law law() const { return law_; }
  double reference_height() const { return h_ref_; }      ///< above the ground [m] (sheared laws)
  double exponent() const { return alpha_; }              ///< power-law alpha [-]
  double roughness_length() const { return z0_; }         ///< log-law z0 [m]
  double ground_clearance() const { return clearance_; }  ///< bottom hub above the ground [m]

 private:
  double speed_ = 0.0;  ///< U_ref [m/s]
  Law law_ = Law::kUniform;
  double h_ref_ = 0.0;      ///< reference height above the ground [m]
  double alpha_ = 0.0;      ///< power-law exponent [-]
  double z0_ = 0.0;         ///< roughness length [m]
  double clearance_ = 0.0;  ///< bottom hub above the ground [m]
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
