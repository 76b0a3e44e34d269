#include "aero/element.hpp"

#include <cmath>

#include "aero/airfoil.hpp"
#include "aero/flow_curvature.hpp"
#include "aero/parasitic.hpp"
#include "core/frames.hpp"

namespace vawt::aero {

namespace {
/// The free stream a blade section sees: the wind profile's, less the column's shadow.
Eigen::Vector3d free_stream(const OperatingPoint& op, const AeroParams& p,
                            const Eigen::Vector3d& x_in) {
  double u = op.wind.speed_at(x_in.y());
  if (p.shadow_column.shadow) {
    const double cd =
        column_drag_cd(p.shadow_column, op.wind.reference_speed(), p.kinematic_viscosity);
    u *= 1.0 - column_shadow(p.shadow_column, cd, x_in);
  }
  return {u, 0.0, 0.0};
}
}  // namespace

ElementKinematics element_kinematics(const Eigen::Vector3d& x_a_in, const Eigen::Vector3d& x_b_in,
                                     const geometry::PathPoint& mid, double theta,
                                     const AeroParams& p, const OperatingPoint& op,
                                     const BladeDeflection* deflection, std::size_t e) {
  const Eigen::Vector3d omega_vec(0.0, op.omega, 0.0);
  const Eigen::Vector3d& a = x_a_in;
  const Eigen::Vector3d& b = x_b_in;
  const Eigen::Vector3d sv = (b - a).normalized();
  // the deflected section's chord, made normal to the deflected element
  Eigen::Vector3d c0 =
      deflection ? deflection->chord[e] : Eigen::Vector3d(std::cos(theta), 0.0, -std::sin(theta));
  c0 = (c0 - c0.dot(sv) * sv).normalized();
  const Eigen::Vector3d n0 = sv.cross(c0);
  ElementKinematics k;
  const double pitch =
      p.pitch_s_over_length.empty() ? p.pitch : pitch_at(p, mid.s / p.path->length());
  k.c_in = std::cos(pitch) * c0 + std::sin(pitch) * n0;
  k.n_in = sv.cross(k.c_in);
  if (p.velocity_point == VelocityPoint::kElementEnds) {
    // The grouping ((f_a - w x a) + f_b) - w x b is the one the outputs were produced with.
    k.u_kin_in = 0.5 * (free_stream(op, p, a) - omega_vec.cross(a) + free_stream(op, p, b) -
                        omega_vec.cross(b));
    if (deflection) {
      k.u_kin_in -= 0.5 * (deflection->node_dv[e] + deflection->node_dv[e + 1]);
    }
  } else {
    // Kinematics of the blade section at mid-element on the blade path (radius r(s_mid)); the
    // induced velocity is taken on the straight bound filament's midpoint, its sagitta away (a
    // point off the filament would pick up its own singular near field).
    Eigen::Vector3d m = core::R_in_rot(theta) * Eigen::Vector3d(mid.r, 0.0, mid.z);
    if (deflection) m += deflection->mid_dx[e];
    k.u_kin_in = free_stream(op, p, m) - omega_vec.cross(m);
    if (deflection) k.u_kin_in -= deflection->mid_dv[e];
  }
  const double ahead = (p.mount_x_over_c - 0.25) * p.chord;  // quarter chord ahead of the mount
  if (ahead != 0.0) k.u_kin_in += op.omega * ahead * Eigen::Vector3d::UnitY().cross(k.c_in);
  if (p.flow_curvature == FlowCurvature::kMigliore && mid.r > 0.0) {
    // the path's curvature in the section plane: the horizontal circle's, 1/r, toward the axis,
    // seen along n
    const Eigen::Vector3d e_r = core::R_in_rot(theta).col(0);
    const double c_over_r = p.chord * k.n_in.dot(e_r) / mid.r;
    k.alpha_offset = curvature_alpha_offset(c_over_r, p.mount_x_over_c);
  }
  return k;
}

ElementFlow element_flow(const ElementKinematics& k, const Eigen::Vector3d& u_ind_in,
                         const AeroParams& p) {
  const Eigen::Vector3d ur = k.u_kin_in + u_ind_in;
  ElementFlow f;
  f.un = ur.dot(k.n_in);
  f.uc = ur.dot(k.c_in);
  f.alpha = std::atan2(-f.un, f.uc);
  f.ur = std::hypot(f.un, f.uc);
  f.alpha_section = f.alpha + k.alpha_offset;
  f.re = p.fixed_reynolds ? p.reynolds : f.ur * p.chord / p.kinematic_viscosity;
  return f;
}

Eigen::RowVector3d circulation_gradient(const ElementKinematics& k, const ElementFlow& f, double cl,
                                        const AirfoilTable& table, double chord) {
  constexpr double h = 1e-4;
  const double a = f.alpha_section;
  const double dcl = (table.at(a + h, f.re).cl - table.at(a - h, f.re).cl) / (2.0 * h);
  return circulation_gradient(k, f, cl, dcl, chord);
}

Eigen::RowVector3d circulation_gradient(const ElementKinematics& k, const ElementFlow& f, double cl,
                                        double dcl, double chord) {
  const double u2 = f.ur * f.ur;
  const Eigen::Vector3d dalpha = (f.un * k.c_in - f.uc * k.n_in) / u2;
  const Eigen::Vector3d dmag = (f.un * k.n_in + f.uc * k.c_in) / f.ur;
  return (0.5 * chord * (dcl * f.ur * dalpha + cl * dmag)).transpose();
}

SectionLoads section_loads(double cl, double cd, double alpha, double ur, double length,
                           double chord, double air_density, double wind_speed) {
  SectionLoads s;
  const double sa = std::sin(alpha);
  const double ca = std::cos(alpha);
  s.ct = cl * sa - cd * ca;
  s.cn = -cl * ca - cd * sa;
  const double q = 0.5 * air_density * chord * length * ur * ur;
  s.ft = q * s.ct;
  s.fn = q * s.cn;
  s.ft_plus = s.ct * ur * ur / (wind_speed * wind_speed);
  s.fn_plus = s.cn * ur * ur / (wind_speed * wind_speed);
  return s;
}

}  // namespace vawt::aero
