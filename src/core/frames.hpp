#pragma once
/// \file
/// The three frames of SPEC.md §1 and the rotations between them.
///
/// - inertial <i, j, k>: origin at the bottom of the rotor axis, i downwind, j up the axis,
///   k = i x j;
/// - rotating <e_r, e_theta, e_zeta> at a blade section of azimuth theta: e_r radially out,
///   e_theta along the blade velocity, e_zeta = j;
/// - section <e1, e2, e3> on the elastic axis: e1 toward the centre of curvature, e2 along the
/// chord
///   toward the leading edge, e3 = e1 x e2 tangent to the blade path (pointing from the top hub to
///   the bottom hub). phi is the path angle: e3 = cos(phi) e_r - sin(phi) e_zeta.
///
/// Naming (STYLE.md): R_a_b turns b-frame components into a-frame components, x_a = R_a_b x_b.
/// Columns of R_rot_sec are e1, e2, e3 written in the rotating frame; columns of R_in_rot are
/// e_r, e_theta, e_zeta written in the inertial frame.
///
/// Usage:
///   const Eigen::Matrix3d R = vawt::core::R_in_rot(theta) * vawt::core::R_rot_sec(phi);
///   const Eigen::Vector3d e3_in = R.col(2);
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace vawt::core {

/// Section -> rotating frame (thesis A.2, A.3): e1 = -sin(phi) e_r - cos(phi) e_zeta, e2 = e_theta,
/// e3 = cos(phi) e_r - sin(phi) e_zeta.
inline Eigen::Matrix3d R_rot_sec(double phi) {
  const double s = std::sin(phi);
  const double c = std::cos(phi);
  Eigen::Matrix3d R;
  R << -s, 0.0, c,    //
      0.0, 1.0, 0.0,  //
      -c, 0.0, -s;
  return R;
}

/// Rotating -> inertial frame at blade azimuth theta [rad] (eq. 3.2): e_r = -sin(theta) i -
/// cos(theta) k, e_theta = -cos(theta) i + sin(theta) k, e_zeta = j.
inline Eigen::Matrix3d R_in_rot(double theta) {
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  Eigen::Matrix3d R;
  R << -s, -c, 0.0,   //
      0.0, 0.0, 1.0,  //
      -c, s, 0.0;
  return R;
}

}  // namespace vawt::core
