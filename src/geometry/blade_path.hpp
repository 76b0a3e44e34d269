#pragma once
/// \file
/// The blade path in the meridional plane (SPEC.md §1): one object that every module (structure,
/// aerodynamics, coupling) asks for r, height, phi and kappa as functions of arc length s.
///
/// Conventions: s runs along the elastic axis from the top hub (s = 0) to the bottom hub
/// (s = length()). The height z is measured up the rotor axis from the bottom hub attachment (the
/// inertial origin). phi is the angle of the tangent e3 below the horizontal,
/// e3 = cos(phi) e_r - sin(phi) e_zeta, so phi < 90 deg in the upper half, 90 deg at the equator of
/// a symmetric blade and > 90 deg in the lower half. The curvature kappa = d(phi)/ds is positive
/// when the centre of curvature lies on the +e1 side (toward the axis for a bowed blade), and dr/ds
/// = cos(phi), dz/ds = -sin(phi).
///
/// Implementations (factory functions below): the exact troposkien (Blackwell & Reis,
/// eqs. 2.1-2.6), the Sandia arc-and-line approximation (Fig. 2.1.b), a straight blade, and a path
/// given as points (r, z) interpolated by a not-a-knot cubic spline r(z).
///
/// Usage:
///   auto path = vawt::geometry::make_sandia_path({8.365, 5.64, 6.21});
///   const vawt::geometry::PathPoint p = path->at(0.5 * path->length());  // the equator
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace vawt::geometry {

/// One point of the blade path.
struct PathPoint {
  double s = 0.0;      ///< arc length from the top hub [m]
  double r = 0.0;      ///< radius from the rotor axis [m]
  double z = 0.0;      ///< height above the bottom hub [m]
  double phi = 0.0;    ///< path angle, e3 = cos(phi) e_r - sin(phi) e_zeta [rad]
  double kappa = 0.0;  ///< curvature d(phi)/ds, centre of curvature on +e1 [1/m]
};

struct TroposkienParameters;

/// Abstract blade path, immutable after construction and safe to share between threads.
class BladePath {
 public:
  virtual ~BladePath() = default;
  /// Total arc length hub to hub [m].
  virtual double length() const = 0;
  /// Point at arc length s in [0, length()] (clamped to that range).
  virtual PathPoint at(double s) const = 0;
  /// Interior arc lengths where kappa is discontinuous (mesh nodes should sit there) [m].
  virtual std::vector<double> breakpoints() const { return {}; }
  /// One-line description for summaries.
  virtual std::string describe() const = 0;
  /// The closed-form parameters if this is an exact troposkien, else nullptr.
  virtual const TroposkienParameters* troposkien() const { return nullptr; }

  /// Hub-to-hub height z(0) - z(length()) [m].
  double height() const;
  /// Largest radius along the path [m] (sampled densely).
  double max_radius() const;
  /// Swept (projected) area of one revolution A_F = integral of 2 r |dz| [m^2].
  double swept_area() const;
};

using BladePathPtr = std::shared_ptr<const BladePath>;

/// Exact troposkien from equator radius R and half-height h (SPEC §1).
struct TroposkienSpec {
  double equator_radius = 0.0;  ///< R [m]
  double half_height = 0.0;     ///< h [m]
};
/// Exact troposkien from the length ratio l/(2h) and half-height h.
struct TroposkienLengthSpec {
  double length_over_height = 0.0;  ///< l / (2h), > 1 [-]
  double half_height = 0.0;         ///< h [m]
};
/// Sandia arc-and-line shape: straights run from the hubs on the axis, tangent to a circular arc.
struct SandiaSpec {
  double equator_radius = 0.0;   ///< R [m]
  double arc_radius = 0.0;       ///< radius of the middle circular arc [m]
  double straight_length = 0.0;  ///< length of each straight segment [m]
};
/// Straight blade from the top attachment (r_top, z = height) to the bottom one (r_bottom, 0).
struct StraightSpec {
  double radius_top = 0.0;     ///< [m]
  double radius_bottom = 0.0;  ///< [m]
  double height = 0.0;         ///< [m]
};
/// Blade path through points (r, z), strictly monotonic in z (either order).
struct PointsSpec {
  std::vector<double> r;  ///< radii [m], size n >= 4
  std::vector<double> z;  ///< heights [m], size n, strictly monotonic
};

/// Closed-form troposkien parameters (SPEC §1, eqs. 2.1-2.6), elliptic modulus c.
struct TroposkienParameters {
  double c = 0.0;                   ///< elliptic modulus [-]
  double theta_t = 0.0;             ///< sqrt(1 - c^2) K(c) [-]
  double radius_over_height = 0.0;  ///< beta = R/h [-]
  double length_over_height = 0.0;  ///< l/(2h) [-]
};
/// Parameters from the modulus c in (0, 1).
TroposkienParameters troposkien_from_modulus(double c);
/// Solves beta(c) = R/h for c (monotonic; bisection to round-off).
TroposkienParameters troposkien_from_radius_ratio(double radius_over_height);
/// Solves l/(2h)(c) for c.
TroposkienParameters troposkien_from_length_ratio(double length_over_height);
/// Closed-form tension tau0(r) of the troposkien per unit (mass per length * Omega^2) [m^2]:
/// tau0 = (h/theta_t)^2 (1 - theta_t^2 beta^2/2 (r^2/R^2 - 1)) (eqs. 2.5, 2.6).
double troposkien_tension_per_mass_omega2(const TroposkienParameters& p, double half_height,
                                          double r);

BladePathPtr make_troposkien_path(const TroposkienSpec& spec);
BladePathPtr make_troposkien_path(const TroposkienLengthSpec& spec);
BladePathPtr make_sandia_path(const SandiaSpec& spec);
BladePathPtr make_straight_path(const StraightSpec& spec);
BladePathPtr make_points_path(const PointsSpec& spec);

/// Any of the blade shapes, as a value (a config's "geometry" section; a design variable of
/// vawt-optimize changes one of its fields and the path is made again).
using PathSpec =
    std::variant<SandiaSpec, TroposkienSpec, TroposkienLengthSpec, StraightSpec, PointsSpec>;
/// The path of any spec (the make_*_path above).
BladePathPtr make_path(const PathSpec& spec);

}  // namespace vawt::geometry
