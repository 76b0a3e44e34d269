#include "geometry/blade_path.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <type_traits>

#include "core/error.hpp"
#include "core/quadrature.hpp"
#include "core/units.hpp"
#include "geometry/detail/cubic_spline.hpp"
#include "geometry/detail/parametric_path.hpp"

namespace vawt::geometry {

using core::format_number;
using core::InputError;
using core::pi;

// ---------------------------------------------------------------------------------------------
// Path-wide integrals

double BladePath::height() const {
  return at(0.0).z - at(length()).z;
}

double BladePath::max_radius() const {
  constexpr int kSamples = 4000;
  double rmax = 0.0;
  for (int i = 0; i <= kSamples; ++i)
    rmax = std::max(rmax, at(length() * i / kSamples).r);
  return rmax;
}

double BladePath::swept_area() const {
  // A_F = integral of 2 r |dz/ds| ds, with |dz/ds| = sin(phi) on a path monotonic in z. Each
  // smooth piece (between breakpoints) gets its own composite Gauss rule.
  std::vector<double> cuts{0.0};
  for (double b : breakpoints())
    cuts.push_back(b);
  cuts.push_back(length());
  const auto& rule = core::gauss_legendre(8);
  constexpr int kPieces = 64;
  double area = 0.0;
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const double h = (cuts[c + 1] - cuts[c]) / kPieces;
    for (int k = 0; k < kPieces; ++k) {
      const double a = cuts[c] + k * h;
      for (std::size_t q = 0; q < rule.points.size(); ++q) {
        const PathPoint p = at(a + 0.5 * h * (1.0 + rule.points[q]));
        area += 0.5 * h * rule.weights[q] * 2.0 * p.r * std::abs(std::sin(p.phi));
      }
    }
  }
  return area;
}

// ---------------------------------------------------------------------------------------------
// Troposkien closed forms (Blackwell & Reis; SPEC §1)

namespace {

void require_positive(const char* key, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw InputError(key, format_number(v), "a positive finite number");
  }
}

/// Bisection for f(c) = target with f increasing on (0, 1).
template <class F>
double solve_increasing(F f, double target) {
  double lo = 1e-12;
  double hi = 1.0 - 1e-15;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) < target) {
      lo = mid;
    } else {
      hi = mid;
    }
    if (hi - lo < 1e-16) break;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TroposkienParameters troposkien_from_modulus(double c) {
  if (!(c > 0.0 && c < 1.0)) {
    throw InputError("troposkien modulus c", format_number(c), "a value in (0, 1)");
  }
  const double K = std::comp_ellint_1(c);
  const double E = std::comp_ellint_2(c);
  TroposkienParameters p;
  p.c = c;
  p.theta_t = std::sqrt(1.0 - c * c) * K;
  p.radius_over_height = 2.0 * c / (p.theta_t * std::sqrt(1.0 - c * c));
  p.length_over_height = 2.0 * E / ((1.0 - c * c) * K) - 1.0;
  return p;
}

TroposkienParameters troposkien_from_radius_ratio(double radius_over_height) {
  require_positive("geometry.equator_radius_m / geometry.half_height_m", radius_over_height);
  const double c = solve_increasing(
      [](double cc) { return troposkien_from_modulus(cc).radius_over_height; }, radius_over_height);
  return troposkien_from_modulus(c);
}

TroposkienParameters troposkien_from_length_ratio(double length_over_height) {
  if (!(length_over_height > 1.0) || !std::isfinite(length_over_height)) {
    throw InputError("geometry.length_over_height", format_number(length_over_height),
                     "a blade length over height l/(2h) greater than 1");
  }
  const double c = solve_increasing(
      [](double cc) { return troposkien_from_modulus(cc).length_over_height; }, length_over_height);
  return troposkien_from_modulus(c);
}

double troposkien_tension_per_mass_omega2(const TroposkienParameters& p, double half_height,
                                          double r) {
  const double R = p.radius_over_height * half_height;
  const double tau_min = half_height * half_height / (p.theta_t * p.theta_t);
  const double beta = p.radius_over_height;
  return tau_min * (1.0 - 0.5 * p.theta_t * p.theta_t * beta * beta * (r * r / (R * R) - 1.0));
}

// ---------------------------------------------------------------------------------------------
// Implementations

namespace {

/// Exact troposkien, parameter p in [0, pi]: p = t on the upper half (t the troposkien angle, r = R
/// sin t), p = pi - t on the lower half.
class TroposkienPath final : public detail::ParametricPath {
 public:
  TroposkienPath(const TroposkienParameters& params, double half_height)
      : params_(params),
        h_(half_height),
        R_(params.radius_over_height * half_height),
        K_(std::comp_ellint_1(params.c)) {
    build_table(0.0, pi, 512);
  }
  const TroposkienParameters* troposkien() const override { return &params_; }
  std::string describe() const override {
    std::ostringstream os;
    os << "exact troposkien: R = " << R_ << " m, H = " << 2.0 * h_ << " m, c = " << params_.c
       << ", l/2h = " << params_.length_over_height;
    return os.str();
  }

 protected:
  detail::CurveSample eval(double p) const override {
    const bool upper = p <= 0.5 * pi;
    const double t = upper ? p : pi - p;
    const double c = params_.c;
    const double a = h_ / K_;  // dz/dF
    const double st = std::sin(t);
    const double ct = std::cos(t);
    const double delta = std::sqrt(1.0 - c * c * st * st);
    const double F = std::ellint_1(c, t);
    detail::CurveSample cs;
    cs.r = R_ * st;
    cs.z = upper ? 2.0 * h_ - a * F : a * F;
    cs.dr = upper ? R_ * ct : -R_ * ct;
    cs.dz = -a / delta;
    // g(t) = atan2(a/delta, R cos t) is phi on the upper half and pi - phi on the lower one; in
    // both halves dphi/dp = g'(t).
    const double x = R_ * ct;
    const double y = a / delta;
    const double dx = -R_ * st;
    const double dy = a * c * c * st * ct / (delta * delta * delta);
    const double g = std::atan2(y, x);
    cs.phi = upper ? g : pi - g;
    cs.dphi = (x * dy - y * dx) / (x * x + y * y);
    return cs;
  }

 private:
  TroposkienParameters params_;
  double h_, R_, K_;
};

/// Sandia arc-and-line shape, analytic in s.
class SandiaPath final : public BladePath {
 public:
  explicit SandiaPath(const SandiaSpec& spec) : spec_(spec) {
    rc_ = spec.equator_radius - spec.arc_radius;
    const double h2 =
        spec.straight_length * spec.straight_length + spec.arc_radius * spec.arc_radius - rc_ * rc_;
    if (!(rc_ >= 0.0)) {
      throw InputError("geometry.arc_radius_m", format_number(spec.arc_radius),
                       "an arc radius no larger than the equator radius " +
                           format_number(spec.equator_radius) + " m");
    }
    if (!(h2 > 0.0)) {
      throw InputError("geometry.straight_length_m", format_number(spec.straight_length),
                       "straights long enough to reach the axis from the arc");
    }
    h_ = std::sqrt(h2);
    phi_s_ = std::atan2(h_, rc_) - std::atan2(spec.arc_radius, spec.straight_length);
    if (!(phi_s_ > 0.0 && phi_s_ < 0.5 * pi)) {
      throw InputError("geometry", describe(),
                       "straights that descend from the hub toward the arc (0 < phi < 90 deg)");
    }
    arc_ = spec.arc_radius * (pi - 2.0 * phi_s_);
  }
  double length() const override { return 2.0 * spec_.straight_length + arc_; }
  std::vector<double> breakpoints() const override {
    return {spec_.straight_length, spec_.straight_length + arc_};
  }
  std::string describe() const override {
    std::ostringstream os;
    os << "Sandia arc-and-line: R = " << spec_.equator_radius << " m, arc radius "
       << spec_.arc_radius << " m, straights " << spec_.straight_length << " m, H = " << 2.0 * h_
       << " m";
    return os.str();
  }
  PathPoint at(double s) const override {
    const double L = length();
    s = std::clamp(s, 0.0, L);
    const double Ls = spec_.straight_length;
    PathPoint p;
    p.s = s;
    if (s <= Ls) {
      p.phi = phi_s_;
      p.r = s * std::cos(phi_s_);
      p.z = 2.0 * h_ - s * std::sin(phi_s_);
      p.kappa = 0.0;
    } else if (s < Ls + arc_) {
      p.phi = phi_s_ + (s - Ls) / spec_.arc_radius;
      // position = arc centre - rho e1(phi), e1 = (-sin phi, -cos phi) in (r, z)
      p.r = rc_ + spec_.arc_radius * std::sin(p.phi);
      p.z = h_ + spec_.arc_radius * std::cos(p.phi);
      p.kappa = 1.0 / spec_.arc_radius;
    } else {
      p.phi = pi - phi_s_;
      p.r = (L - s) * std::cos(phi_s_);
      p.z = (L - s) * std::sin(phi_s_);
      p.kappa = 0.0;
    }
    return p;
  }

 private:
  SandiaSpec spec_;
  double rc_ = 0.0;     ///< radius of the arc centre [m]
  double h_ = 0.0;      ///< half height [m]
  double phi_s_ = 0.0;  ///< path angle of the upper straight [rad]
  double arc_ = 0.0;    ///< arc length of the circular part [m]
};

class StraightPath final : public BladePath {
 public:
  explicit StraightPath(const StraightSpec& spec) : spec_(spec) {
    const double dr = spec.radius_bottom - spec.radius_top;
    length_ = std::hypot(dr, spec.height);
    phi_ = std::atan2(spec.height, dr);
  }
  double length() const override { return length_; }
  std::string describe() const override {
    std::ostringstream os;
    os << "straight blade: r from " << spec_.radius_top << " m (top) to " << spec_.radius_bottom
       << " m (bottom), H = " << spec_.height << " m";
    return os.str();
  }
  PathPoint at(double s) const override {
    s = std::clamp(s, 0.0, length_);
    PathPoint p;
    p.s = s;
    p.r = spec_.radius_top + s * std::cos(phi_);
    p.z = spec_.height - s * std::sin(phi_);
    p.phi = phi_;
    p.kappa = 0.0;
    return p;
  }

 private:
  StraightSpec spec_;
  double length_ = 0.0;
  double phi_ = 0.0;
};

/// Path through points: spline r(z), parameter p = z_top - z.
class PointsPath final : public detail::ParametricPath {
 public:
  PointsPath(std::vector<double> z_ascending, std::vector<double> r)
      : z_top_(z_ascending.back()),
        z_bottom_(z_ascending.front()),
        n_(z_ascending.size()),
        spline_(std::move(z_ascending), std::move(r)) {
    build_table(0.0, z_top_ - z_bottom_, 1024);
  }
  std::string describe() const override {
    std::ostringstream os;
    os << "spline through " << n_ << " points, H = " << z_top_ - z_bottom_ << " m";
    return os.str();
  }

 protected:
  detail::CurveSample eval(double p) const override {
    const double z = z_top_ - p;
    const auto v = spline_.eval(z);
    detail::CurveSample cs;
    cs.r = v.y;
    cs.z = z;
    cs.dr = -v.dy;
    cs.dz = -1.0;
    cs.phi = std::atan2(1.0, -v.dy);
    cs.dphi = -v.d2y / (1.0 + v.dy * v.dy);
    return cs;
  }

 private:
  double z_top_, z_bottom_;
  std::size_t n_;
  detail::CubicSpline spline_;
};

}  // namespace

BladePathPtr make_troposkien_path(const TroposkienSpec& spec) {
  require_positive("geometry.equator_radius_m", spec.equator_radius);
  require_positive("geometry.half_height_m", spec.half_height);
  const auto params = troposkien_from_radius_ratio(spec.equator_radius / spec.half_height);
  return std::make_shared<TroposkienPath>(params, spec.half_height);
}

BladePathPtr make_troposkien_path(const TroposkienLengthSpec& spec) {
  require_positive("geometry.half_height_m", spec.half_height);
  const auto params = troposkien_from_length_ratio(spec.length_over_height);
  return std::make_shared<TroposkienPath>(params, spec.half_height);
}

BladePathPtr make_sandia_path(const SandiaSpec& spec) {
  require_positive("geometry.equator_radius_m", spec.equator_radius);
  require_positive("geometry.arc_radius_m", spec.arc_radius);
  require_positive("geometry.straight_length_m", spec.straight_length);
  return std::make_shared<SandiaPath>(spec);
}

BladePathPtr make_straight_path(const StraightSpec& spec) {
  require_positive("geometry.height_m", spec.height);
  if (!(spec.radius_top >= 0.0)) {
    throw InputError("geometry.radius_top_m", format_number(spec.radius_top),
                     "a non-negative radius");
  }
  if (!(spec.radius_bottom >= 0.0)) {
    throw InputError("geometry.radius_bottom_m", format_number(spec.radius_bottom),
                     "a non-negative radius");
  }
  return std::make_shared<StraightPath>(spec);
}

BladePathPtr make_points_path(const PointsSpec& spec) {
  const std::size_t n = spec.z.size();
  if (spec.r.size() != n) {
    throw InputError("geometry.points",
                     std::to_string(spec.r.size()) + " radii for " + std::to_string(n) + " heights",
                     "one radius per height");
  }
  if (n < 4) {
    throw InputError("geometry.points", std::to_string(n) + " points",
                     "at least 4 points (r, z) for the cubic spline");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(spec.r[i]) || spec.r[i] < 0.0) {
      throw InputError("geometry.points[" + std::to_string(i) + "].r", format_number(spec.r[i]),
                       "a non-negative radius in metres");
    }
    if (!std::isfinite(spec.z[i])) {
      throw InputError("geometry.points[" + std::to_string(i) + "].z", format_number(spec.z[i]),
                       "a finite height in metres");
    }
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  const bool ascending = spec.z[1] > spec.z[0];
  for (std::size_t i = 1; i < n; ++i) {
    const double dz = spec.z[i] - spec.z[i - 1];
    if (!(ascending ? dz > 0.0 : dz < 0.0)) {
      throw InputError("geometry.points[" + std::to_string(i) + "].z", format_number(spec.z[i]),
                       std::string("heights strictly ") +
                           (ascending ? "increasing" : "decreasing") +
                           " along the list (a blade path monotonic in height), previous z = " +
                           format_number(spec.z[i - 1]));
    }
  }
  if (!ascending) std::reverse(order.begin(), order.end());
  std::vector<double> z(n), r(n);
  for (std::size_t i = 0; i < n; ++i) {
    z[i] = spec.z[order[i]];
    r[i] = spec.r[order[i]];
  }
  return std::make_shared<PointsPath>(std::move(z), std::move(r));
}

BladePathPtr make_path(const PathSpec& spec) {
  return std::visit(
      [](const auto& s) -> BladePathPtr {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, SandiaSpec>) {
          return make_sandia_path(s);
        } else if constexpr (std::is_same_v<T, StraightSpec>) {
          return make_straight_path(s);
        } else if constexpr (std::is_same_v<T, PointsSpec>) {
          return make_points_path(s);
        } else {
          return make_troposkien_path(s);
        }
      },
      spec);
}

}  // namespace vawt::geometry
