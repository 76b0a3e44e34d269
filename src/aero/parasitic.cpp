#include "aero/parasitic.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace vawt::aero {

double cylinder_cd(double re) {
  if (!(re > 0.0)) return 0.0;
  if (re <= 2e5) return 1.0 + 10.0 * std::pow(re, -2.0 / 3.0);
  struct Point {
    double re, cd;
  };
  // from White's value at 2e5 (continuous) down through the crisis
  const Point table[] = {
      {2e5, 1.0 + 10.0 * std::pow(2e5, -2.0 / 3.0)}, {5e5, 0.3}, {1e6, 0.5}, {3.5e6, 0.7}};
  for (std::size_t i = 1; i < std::size(table); ++i) {
    if (re <= table[i].re) {
      const double t = std::log(re / table[i - 1].re) / std::log(table[i].re / table[i - 1].re);
      return table[i - 1].cd + t * (table[i].cd - table[i - 1].cd);
    }
  }
  return table[std::size(table) - 1].cd;
}

double column_drag_cd(const Column& c, double u_ref, double nu) {
  return c.cd > 0.0 ? c.cd : cylinder_cd(u_ref * c.diameter / nu);
}

double column_shadow(const Column& c, double cd, const Eigen::Vector3d& x_in) {
  if (!c.shadow || !(c.diameter > 0.0) || x_in.x() <= 0.0) return 0.0;
  if (x_in.y() < c.z_bottom || x_in.y() > c.z_top) return 0.0;
  constexpr double kMaxDeficit = 0.5;
  const double radius = 0.5 * c.diameter;
  const double xb = x_in.x() / radius;
  const double yb = x_in.z() / radius;
  const double root_rb = std::sqrt(std::hypot(xb, yb));
  if (std::abs(yb) >= root_rb) return 0.0;
  const double shape = std::cos(0.5 * core::pi * yb / root_rb);
  return std::min(kMaxDeficit, cd / root_rb * shape * shape);
}

namespace {
// Azimuths of the mean over a revolution: the integrands are smooth and periodic in psi, so the
// trapezoidal rule converges spectrally (exact for the still-air and U < Omega r cases).
constexpr int kAzimuths = 360;
// Simpson intervals along a strut (exact for the cubic integrand of U < Omega r_inner).
constexpr int kRadii = 64;

/// <|W_t| W_t>_psi of a point at radius r in wind u: W_t = Omega r + u cos(psi) [m^2/s^2].
double mean_tangential(double omega, double r, double u) {
  double sum = 0.0;
  for (int k = 0; k < kAzimuths; ++k) {
    const double wt = omega * r + u * std::cos(core::two_pi * k / kAzimuths);
    sum += std::abs(wt) * wt;
  }
  return sum / kAzimuths;
}

/// <|W| W_t>_psi with the full relative velocity (joints) [m^2/s^2].
double mean_full(double omega, double r, double u) {
  double sum = 0.0;
  for (int k = 0; k < kAzimuths; ++k) {
    const double psi = core::two_pi * k / kAzimuths;
    const double wt = omega * r + u * std::cos(psi);
    const double wr = u * std::sin(psi);
    sum += std::hypot(wt, wr) * wt;
  }
  return sum / kAzimuths;
}
}  // namespace

ParasiticLosses parasitic_losses(const ParasiticParams& pp, int blades,
                                 const core::OperatingPoint& op, double rho, double nu) {
  ParasiticLosses out;
  const double omega = op.omega;
  for (const Strut& s : pp.struts) {
    const double u = op.wind.speed_at(s.z);
    const double h = (s.r_outer - s.r_inner) / kRadii;
    double sum = 0.0;
    for (int k = 0; k <= kRadii; ++k) {
      const double r = s.r_inner + k * h;
      const double w = (k == 0 || k == kRadii) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
      sum += w * r * mean_tangential(omega, r, u);
    }
    out.strut_power_w += blades * 0.5 * rho * s.cd * s.chord * omega * sum * h / 3.0;
  }
  for (const Joint& j : pp.joints) {
    out.joint_power_w += blades * 0.5 * rho * j.drag_area * omega * j.r *
                         mean_full(omega, j.r, op.wind.speed_at(j.z));
  }
  const Column& c = pp.column;
  if (c.diameter > 0.0) {
    out.column_re = op.wind.reference_speed() * c.diameter / nu;
    out.column_cd = column_drag_cd(c, op.wind.reference_speed(), nu);
    out.column_shadow = c.shadow;
    constexpr int n = 64;
    const double h = (c.z_top - c.z_bottom) / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double u = op.wind.speed_at(c.z_bottom + k * h);
      const double w = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
      sum += w * u * u;
    }
    out.column_drag_n = 0.5 * rho * out.column_cd * c.diameter * sum * h / 3.0;
  }
  return out;
}

}  // namespace vawt::aero
