#include "coupling/kinematics.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "core/frames.hpp"

namespace vawt::coupling {

AcKinematics ac_kinematics(const geometry::PathPoint& p, double theta, double omega, double d0,
                           const Vec6& y, const Vec6& v) {
  // yD order: u chi1 v chi2 w alpha
  const Eigen::Vector3d eps(y(0) - d0 * y(5), y(2), y(4) + d0 * y(1));
  const Eigen::Vector3d eps_rate(v(0) - d0 * v(5), v(2), v(4) + d0 * v(1));
  const Eigen::Vector3d chord_sec(y(5), -1.0, -y(1));
  const Eigen::Matrix3d R_in_rot = core::R_in_rot(theta);
  const Eigen::Matrix3d R_in_sec = R_in_rot * core::R_rot_sec(p.phi);
  AcKinematics k;
  k.dx = R_in_sec * eps;
  k.x = R_in_rot * Eigen::Vector3d(p.r, d0, p.z) + k.dx;
  k.rate = R_in_sec * eps_rate;
  k.velocity = Eigen::Vector3d(0.0, omega, 0.0).cross(k.x) + k.rate;
  k.chord = R_in_sec * chord_sec;
  return k;
}

Eigen::Vector3d ac_position_finite_rotation(const geometry::PathPoint& p, double theta, double d0,
                                            const Vec6& y) {
  const Eigen::Vector3d rot(y(1), y(3), y(5));  // chi1 e1 + chi2 e2 + alpha e3
  const double angle = rot.norm();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (angle > 0.0) R = Eigen::AngleAxisd(angle, rot / angle).toRotationMatrix();
  const Eigen::Vector3d ea(y(0), y(2), y(4));
  const Eigen::Vector3d ac_sec = ea + R * Eigen::Vector3d(0.0, d0, 0.0);  // section frame
  const Eigen::Matrix3d R_in_rot = core::R_in_rot(theta);
  // d0 e2 is the rigid offset; ac_sec contains it rotated
  return R_in_rot * Eigen::Vector3d(p.r, 0.0, p.z) + R_in_rot * core::R_rot_sec(p.phi) * ac_sec;
}

}  // namespace vawt::coupling
