// Thin-walled section calculator against closed forms (thin-wall theory: Bredt-Batho torsion,
// shear flow q' = -t V eta / I). Polygonal networks of N panels approximate the curved sections;
// the polygon error is O(1/N^2) ~ 1e-5 for the N used, so tolerances are 1e-4 unless noted.
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.hpp"
#include "section/thin_walled.hpp"
#include "test_util.hpp"

using namespace vawt;
using section::WallNetwork;

namespace {

WallNetwork closed_polygon(const std::vector<std::pair<double, double>>& pts, double t) {
  WallNetwork net;
  for (const auto& p : pts)
    net.nodes.push_back({p.first, p.second});
  const int n = static_cast<int>(pts.size());
  for (int i = 0; i < n; ++i)
    net.panels.push_back({i, (i + 1) % n, t});
  return net;
}

/// Rectangle of midline width b (xi) and height h (eta), nodes every `step` metres, centred at
/// (xc, 0); optional internal web at xi = xc - b/2 + b1.
WallNetwork box(double b, double h, double t, int per_side, double xc = 0.0) {
  std::vector<std::pair<double, double>> pts;
  const double x0 = xc - b / 2;
  for (int i = 0; i < per_side; ++i)
    pts.push_back({x0 + b * i / per_side, h / 2});
  for (int i = 0; i < per_side; ++i)
    pts.push_back({x0 + b, h / 2 - h * i / per_side});
  for (int i = 0; i < per_side; ++i)
    pts.push_back({x0 + b - b * i / per_side, -h / 2});
  for (int i = 0; i < per_side; ++i)
    pts.push_back({x0, -h / 2 + h * i / per_side});
  return closed_polygon(pts, t);
}

}  // namespace

TEST(ThinWalled, CircularTube) {
  const double R = 0.2;
  const double t = 0.002;  // t/R = 0.01: thick-wall corrections ~ (t/R)^2 = 1e-4 of J
  const int N = 720;
  std::vector<std::pair<double, double>> pts;
  const double xc = 0.35;  // off the origin, so the shear centre is a real result
  for (int i = 0; i < N; ++i) {
    const double a = 2 * core::pi * i / N;
    pts.push_back({xc + R * std::cos(a), R * std::sin(a)});
  }
  const auto r = section::analyze(closed_polygon(pts, t));
  EXPECT_REL_NEAR(r.area, 2 * core::pi * R * t, 1e-4, "polygon perimeter");
  EXPECT_REL_NEAR(r.I_flat, core::pi * R * R * R * t, 1e-4, "I = pi R^3 t");
  EXPECT_REL_NEAR(r.I_edge, core::pi * R * R * R * t, 1e-4, "I = pi R^3 t");
  // exact tube pi/2 (Ro^4 - Ri^4) = 2 pi R^3 t (1 + t^2/(4R^2))
  EXPECT_REL_NEAR(r.J, 2 * core::pi * R * R * R * t * (1 + t * t / (4 * R * R)), 1e-4,
                  "Bredt J = 4 A^2 / (perimeter / t)");
  // Thin tube shear coefficient 1/2 (q = V sin(theta) / (pi R))
  EXPECT_REL_NEAR(r.shear_area_flat, 0.5 * r.area, 1e-4, "k = 1/2");
  EXPECT_REL_NEAR(r.shear_area_edge, 0.5 * r.area, 1e-4, "k = 1/2");
  EXPECT_NEAR(r.xi_shear_centre, xc, 1e-9 * R);  // symmetry: the centre
  EXPECT_NEAR(r.xi_centroid, xc, 1e-12);
}

TEST(ThinWalled, ThinEllipse) {
  const double a = 0.3;  // semi-axis along xi
  const double b = 0.1;  // along eta
  const double t = 0.001;
  const int N = 1440;
  std::vector<std::pair<double, double>> pts;
  for (int i = 0; i < N; ++i) {
    const double th = 2 * core::pi * i / N;
    pts.push_back({a * std::cos(th), b * std::sin(th)});
  }
  const auto r = section::analyze(closed_polygon(pts, t));
  const double e = std::sqrt(1 - b * b / (a * a));
  const double K = std::comp_ellint_1(e);
  const double E = std::comp_ellint_2(e);
  const double P = 4 * a * E;  // perimeter
  EXPECT_REL_NEAR(r.perimeter, P, 1e-5, "polygon perimeter, O(1/N^2)");
  EXPECT_REL_NEAR(r.area, t * P, 1e-5, "A = t P");
  // integral eta^2 ds = 4 a b^2 [(1 + e^2) E - (1 - e^2) K] / (3 e^2), and the xi analogue
  // (identities checked with mpmath quadrature to 30 digits)
  EXPECT_REL_NEAR(r.I_flat, 4 * t * a * b * b * ((1 + e * e) * E - (1 - e * e) * K) / (3 * e * e),
                  1e-4, "elliptic-integral closed form");
  EXPECT_REL_NEAR(r.I_edge,
                  4 * t * a * a * a * ((2 * e * e - 1) * E + (1 - e * e) * K) / (3 * e * e), 1e-4,
                  "elliptic-integral closed form");
  const double A = core::pi * a * b;
  EXPECT_REL_NEAR(r.J, 4 * A * A * t / P + P * t * t * t / 3, 1e-4, "Bredt + open-wall part");
  EXPECT_NEAR(r.xi_shear_centre, 0.0, 1e-9 * a);
}

TEST(ThinWalled, RectangularBox) {
  const double b = 0.4;
  const double h = 0.15;
  const double t = 0.003;
  const auto r = section::analyze(box(b, h, t, 100, 0.2));
  EXPECT_REL_NEAR(r.area, 2 * (b + h) * t, 1e-12, "straight walls are exact");
  EXPECT_REL_NEAR(r.I_flat, b * t * h * h / 2 + t * h * h * h / 6, 1e-12, "exact for a box");
  EXPECT_REL_NEAR(r.I_edge, h * t * b * b / 2 + t * b * b * b / 6, 1e-12, "exact for a box");
  EXPECT_REL_NEAR(r.J, 2 * b * b * h * h * t / (b + h) + 2 * (b + h) * t * t * t / 3, 1e-12,
                  "Bredt, exact for a box");
  // Vertical shear: q = -k t (h/2) x on the half flanges, q = -k t (hb/4 + h s/2 - s^2/2) on the
  // webs (k = 1/I); shear area = 1 / integral q^2/t ds.
  const double k = 1 / r.I_flat;
  const double al = h * b / 4;
  const double be = h / 2;
  const double web = al * al * h + al * be * h * h + (be * be - al) * h * h * h / 3 -
                     be * h * h * h * h / 4 + h * h * h * h * h / 20;
  const double flux = k * k * t * (h * h * b * b * b / 24 + 2 * web);
  EXPECT_REL_NEAR(r.shear_area_flat, 1 / flux, 1e-10, "piecewise-polynomial flow, exact");
  EXPECT_NEAR(r.xi_shear_centre, 0.2, 1e-12);
}

TEST(ThinWalled, TwoCellBoxTorsion) {
  // Two cells sharing a web (classical two-cell Bredt-Batho): with delta = integral ds/t,
  //   q1 delta1 - q2 delta12 = 2 A1 theta',  q2 delta2 - q1 delta12 = 2 A2 theta',  T = 2A1q1 +
  //   2A2q2
  const double b1 = 0.2, b2 = 0.3, h = 0.1, t = 0.002, tw = 0.004;
  WallNetwork net = box(b1 + b2, h, t, 50, 0.25);
  // web at xi = b1 from the left wall: add it between the flange nodes at that xi
  int top = -1, bot = -1;
  for (std::size_t i = 0; i < net.nodes.size(); ++i) {
    if (std::abs(net.nodes[i].xi - b1) < 1e-12 && net.nodes[i].eta > 0) top = static_cast<int>(i);
    if (std::abs(net.nodes[i].xi - b1) < 1e-12 && net.nodes[i].eta < 0) bot = static_cast<int>(i);
  }
  ASSERT_GE(top, 0);
  ASSERT_GE(bot, 0);
  net.panels.push_back({top, bot, tw});
  const auto r = section::analyze(net);
  const double d1 = (2 * b1 + h) / t + h / tw;
  const double d2 = (2 * b2 + h) / t + h / tw;
  const double d12 = h / tw;
  const double A1 = b1 * h, A2 = b2 * h;
  // solve the 2x2 system for theta' = 1
  const double det = d1 * d2 - d12 * d12;
  const double q1 = (2 * A1 * d2 + 2 * A2 * d12) / det;
  const double q2 = (2 * A2 * d1 + 2 * A1 * d12) / det;
  double open = 0;
  for (const auto& p : net.panels) {
    const auto& a = net.nodes[static_cast<std::size_t>(p.a)];
    const auto& c = net.nodes[static_cast<std::size_t>(p.b)];
    open += std::hypot(c.xi - a.xi, c.eta - a.eta) * std::pow(p.thickness, 3) / 3;
  }
  EXPECT_REL_NEAR(r.J, 2 * A1 * q1 + 2 * A2 * q2 + open, 1e-12, "two-cell closed form, exact");
}

TEST(NacaShell, TorsionMatchesBredtOnItsOwnMidline) {
  // Independent route for a single cell: Bredt's J from the shoelace area of the midline polygon.
  section::NacaShellSpec spec;
  spec.chord = 0.61;
  spec.thickness_ratio = 0.15;
  spec.wall_thickness = 0.005;
  spec.material = section::material_by_name("aluminium-6063-t6");
  const WallNetwork net = section::naca_shell_network(spec, "section");
  double A2 = 0.0, delta = 0.0, open = 0.0;
  for (const auto& p : net.panels) {
    const auto& a = net.nodes[static_cast<std::size_t>(p.a)];
    const auto& b = net.nodes[static_cast<std::size_t>(p.b)];
    // Panels run from the leading edge aft on both surfaces: the closed loop is upper forward and
    // lower reversed (the lower ones enter with the opposite sign).
    const double cross = a.xi * b.eta - b.xi * a.eta;
    A2 += (a.eta + b.eta >= 0.0) ? cross : -cross;
    const double l = std::hypot(b.xi - a.xi, b.eta - a.eta);
    delta += l / p.thickness;
    open += l * std::pow(p.thickness, 3) / 3;
  }
  const double A = std::abs(A2) / 2;
  const auto r = section::analyze(net);
  EXPECT_REL_NEAR(r.J, 4 * A * A / delta + open, 1e-10, "single closed cell");
  // The midline sits inside the profile: its enclosed area is below the NACA profile's area
  // 0.6851 t c^2 (integral of 2 y_t over the chord) by about half the wall times the perimeter.
  const double profile_area = 0.685 * spec.thickness_ratio * spec.chord * spec.chord;
  EXPECT_LT(A, profile_area);
  EXPECT_REL_NEAR(A, profile_area - 0.5 * spec.wall_thickness * r.perimeter, 0.02,
                  "offset-curve area, first order in the wall thickness");
}
