#pragma once
/// \file
/// Structure -> aerodynamics kinematics of a deflected blade section (SPEC.md §4, thesis App. A,
/// derived from the frame relations of §1 rather than the printed closed forms).
///
/// A section of the elastic axis at path point (r, z, phi) on a blade of azimuth theta carries the
/// generalized displacements yD = {u, chi1, v, chi2, w, alpha} and their rates (section frame,
/// rates seen in the rotating frame). The section turns by the small rotation
/// theta_s = chi1 e1 + chi2 e2 + alpha e3, so with the aerodynamic centre a distance d0 ahead of
/// the elastic axis along e2:
///     eps_ac = (u - d0 alpha) e1 + v e2 + (w + d0 chi1) e3,
///     c'     = alpha e1 - e2 - chi1 e3       (chordwise unit vector toward the trailing edge),
///     X_ac   = R_in_rot(theta) ((r, d0, z) + R_rot_sec(phi) eps_ac),
///     V_ac   = Omega j x X_ac + R_in_rot(theta) R_rot_sec(phi) eps_ac'      (eq. A.12).
///
/// Usage:
///   vawt::coupling::AcKinematics k = vawt::coupling::ac_kinematics(p, theta, omega, d0, y, v);
#include <Eigen/Core>

#include "geometry/blade_path.hpp"

namespace vawt::coupling {

using Vec6 = Eigen::Matrix<double, 6, 1>;

struct AcKinematics {
  Eigen::Vector3d x;  ///< deflected AC position, inertial [m]
  /// X_ac minus the undeflected AC position, R eps_ac [m]. The aerodynamic model takes the path
  /// as its AC line and the structure as its elastic axis; the offset d0 between the two enters
  /// the moment and the rotation coupling, not the mean geometry (a shift of d0 / r in azimuth).
  Eigen::Vector3d dx;
  Eigen::Vector3d velocity;  ///< inertial velocity of the AC [m/s]
  Eigen::Vector3d rate;      ///< the elastic part R eps_ac' (inertial components) [m/s]
  Eigen::Vector3d chord;     ///< c', toward the trailing edge, inertial (first order) [-]
};

/// \param y  section displacements yD at the point [m, rad]
/// \param v  their rates in the rotating frame [m/s, rad/s]
AcKinematics ac_kinematics(const geometry::PathPoint& p, double theta, double omega, double d0,
                           const Vec6& y, const Vec6& v);

/// The same position by an exact finite rotation of the section (Rodrigues' formula): for tests
/// of the small-angle limit.
Eigen::Vector3d ac_position_finite_rotation(const geometry::PathPoint& p, double theta, double d0,
                                            const Vec6& y);

}  // namespace vawt::coupling
