#include "section/thin_walled.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"

namespace vawt::section {

using core::format_number;
using core::InputError;
using core::NumericalError;

// ---------------------------------------------------------------------------------------------
// Materials

namespace {
struct NamedMaterial {
  const char* key;
  Material m;
};
// Handbook values (MIL-HDBK-5 / ASM for the aluminium alloys; a representative 0/+-45 glass-epoxy
// spar laminate, equivalent isotropic, for the composite entry).
const NamedMaterial kMaterials[] = {
    {"aluminium-6063-t6", {"6063-T6 aluminium", 68.9e9, 25.8e9, 2700.0, 214e6}},
    {"aluminium-6061-t6", {"6061-T6 aluminium", 68.9e9, 26.0e9, 2700.0, 276e6}},
    {"steel", {"structural steel", 200e9, 79.3e9, 7850.0, 250e6}},
    {"glass-epoxy", {"glass/epoxy laminate (equivalent)", 27e9, 5.0e9, 1900.0, 200e6}},
};
}  // namespace

Material material_by_name(const std::string& key) {
  for (const auto& nm : kMaterials) {
    if (key == nm.key) return nm.m;
  }
  std::string list;
  for (const auto& nm : kMaterials)
    list += std::string(list.empty() ? "" : ", ") + nm.key;
  throw InputError("material", key, "one of " + list);
}

std::vector<std::string> material_names() {
  std::vector<std::string> out;
  for (const auto& nm : kMaterials)
    out.emplace_back(nm.key);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Thin-walled analysis

namespace {

struct PanelGeom {
  double xa, ea, xb, eb;  // end coordinates (xi, eta) [m]
  double l, t;
};

std::vector<PanelGeom> panel_geometry(const WallNetwork& net) {
  std::vector<PanelGeom> out;
  out.reserve(net.panels.size());
  const auto n = static_cast<int>(net.nodes.size());
  for (std::size_t i = 0; i < net.panels.size(); ++i) {
    const auto& p = net.panels[i];
    if (p.a < 0 || p.b < 0 || p.a >= n || p.b >= n || p.a == p.b) {
      throw InputError("section panel " + std::to_string(i),
                       std::to_string(p.a) + "-" + std::to_string(p.b),
                       "two distinct existing node indices");
    }
    if (!(p.thickness > 0.0)) {
      throw InputError("section panel " + std::to_string(i) + " thickness",
                       format_number(p.thickness), "a positive wall thickness in metres");
    }
    const auto& A = net.nodes[static_cast<std::size_t>(p.a)];
    const auto& B = net.nodes[static_cast<std::size_t>(p.b)];
    PanelGeom g{A.xi, A.eta, B.xi, B.eta, std::hypot(B.xi - A.xi, B.eta - A.eta), p.thickness};
    if (!(g.l > 0.0)) {
      throw InputError("section panel " + std::to_string(i), "zero length", "distinct end nodes");
    }
    out.push_back(g);
  }
  return out;
}

/// Result of one shear-flow problem: flows q0 at the start of each panel for a unit shear force
/// along direction `dir` (0: xi, 1: eta).
struct ShearFlow {
  double resultant_xi = 0.0;
  double resultant_eta = 0.0;
  double moment = 0.0;           ///< about the origin, xi x eta positive [N m per N]
  double energy_integral = 0.0;  ///< integral q^2 / t ds (G = 1)
};

/// Solves min 1/2 q^T D q - q^T f subject to B q = c (flow balance, last node dropped) with
/// D diagonal, by the graph Laplacian B D^-1 B^T.
Eigen::VectorXd solve_balanced_flow(const WallNetwork& net, const Eigen::VectorXd& D,
                                    const Eigen::VectorXd& f, const Eigen::VectorXd& c) {
  const auto nn = static_cast<Eigen::Index>(net.nodes.size()) - 1;  // drop the last node row
  const auto np = static_cast<Eigen::Index>(net.panels.size());
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs = -c.head(nn);
  for (Eigen::Index p = 0; p < np; ++p) {
    const auto& pan = net.panels[static_cast<std::size_t>(p)];
    const double w = 1.0 / D(p);
    const Eigen::Index ia = pan.a;
    const Eigen::Index ib = pan.b;
    // row of B for node a is +1, for node b is -1
    if (ia < nn) {
      trip.emplace_back(ia, ia, w);
      rhs(ia) += w * f(p);
    }
    if (ib < nn) {
      trip.emplace_back(ib, ib, w);
      rhs(ib) -= w * f(p);
    }
    if (ia < nn && ib < nn) {
      trip.emplace_back(ia, ib, -w);
      trip.emplace_back(ib, ia, -w);
    }
  }
  Eigen::SparseMatrix<double> L(nn, nn);
  L.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(L);
  if (ldlt.info() != Eigen::Success || (ldlt.vectorD().array() <= 0.0).any()) {
    throw NumericalError(
        "thin-walled section: the wall network's flow problem is singular (is the network "
        "connected?)");
  }
  const Eigen::VectorXd mu = ldlt.solve(rhs);
  Eigen::VectorXd q(np);
  for (Eigen::Index p = 0; p < np; ++p) {
    const auto& pan = net.panels[static_cast<std::size_t>(p)];
    double btmu = 0.0;
    if (pan.a < nn) btmu += mu(pan.a);
    if (pan.b < nn) btmu -= mu(pan.b);
    q(p) = (f(p) - btmu) / D(p);
  }
  return q;
}

/// Shear flow for a unit shear force along xi (dir = 0) or eta (dir = 1), coordinates relative to
/// the centroid, second moment `I` about the matching axis.
ShearFlow shear_flow(const WallNetwork& net, const std::vector<PanelGeom>& geo, int dir,
                     double xi_c, double I) {
  const auto np = static_cast<Eigen::Index>(geo.size());
  const auto nnodes = static_cast<Eigen::Index>(net.nodes.size());
  const double k = 1.0 / I;
  // Gauss 3-point: exact for the quartic F^2.
  const double gp[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  Eigen::VectorXd D(np), f(np), m1(np), m2(np), Fl(np);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(nnodes);
  for (Eigen::Index p = 0; p < np; ++p) {
    const auto& g = geo[static_cast<std::size_t>(p)];
    const double ya = dir == 1 ? g.ea : g.xa - xi_c;
    const double yb = dir == 1 ? g.eb : g.xb - xi_c;
    auto F = [&](double sig) { return ya * sig + (yb - ya) * sig * sig / (2.0 * g.l); };
    double s1 = 0.0;
    double s2 = 0.0;
    for (int q = 0; q < 3; ++q) {
      const double sig = 0.5 * g.l * (1.0 + gp[q]);
      s1 += 0.5 * g.l * gw[q] * F(sig);
      s2 += 0.5 * g.l * gw[q] * F(sig) * F(sig);
    }
    m1(p) = s1;
    m2(p) = s2;
    Fl(p) = F(g.l);
    D(p) = g.l / g.t;
    f(p) = k * s1;
    c(net.panels[static_cast<std::size_t>(p)].b) -= k * g.t * Fl(p);
  }
  const Eigen::VectorXd q0 = solve_balanced_flow(net, D, f, c);
  ShearFlow out;
  for (Eigen::Index p = 0; p < np; ++p) {
    const auto& g = geo[static_cast<std::size_t>(p)];
    const double integral_q = q0(p) * g.l - k * g.t * m1(p);
    const double ex = (g.xb - g.xa) / g.l;
    const double ey = (g.eb - g.ea) / g.l;
    out.resultant_xi += ex * integral_q;
    out.resultant_eta += ey * integral_q;
    out.moment += (g.xa * ey - g.ea * ex) * integral_q;
    out.energy_integral +=
        (q0(p) * q0(p) * g.l - 2.0 * q0(p) * k * g.t * m1(p) + k * k * g.t * g.t * m2(p)) / g.t;
  }
  return out;
}

}  // namespace

ThinWalledResult analyze(const WallNetwork& net) {
  if (net.nodes.size() < 3 || net.panels.empty()) {
    throw InputError("section wall network", std::to_string(net.panels.size()) + " panels",
                     "at least one closed cell of panels");
  }
  const std::vector<PanelGeom> geo = panel_geometry(net);
  ThinWalledResult r;
  double s_xi = 0.0;
  double s_eta = 0.0;
  for (const auto& g : geo) {
    const double a = g.t * g.l;
    r.area += a;
    r.perimeter += g.l;
    s_xi += a * 0.5 * (g.xa + g.xb);
    s_eta += a * 0.5 * (g.ea + g.eb);
  }
  r.xi_centroid = s_xi / r.area;
  const double eta_c = s_eta / r.area;
  double I_xe = 0.0;
  for (const auto& g : geo) {
    const double xa = g.xa - r.xi_centroid;
    const double xb = g.xb - r.xi_centroid;
    const double ya = g.ea - eta_c;
    const double yb = g.eb - eta_c;
    r.I_flat += g.t * g.l * (ya * ya + ya * yb + yb * yb) / 3.0;
    r.I_edge += g.t * g.l * (xa * xa + xa * xb + xb * xb) / 3.0;
    I_xe += g.t * g.l * (2.0 * xa * ya + xa * yb + xb * ya + 2.0 * xb * yb) / 6.0;
  }
  const double scale = std::sqrt(r.area);
  if (std::abs(eta_c) > 1e-9 * scale || std::abs(I_xe) > 1e-9 * std::sqrt(r.I_flat * r.I_edge)) {
    throw InputError("section wall network", "centroid eta = " + format_number(eta_c),
                     "a network symmetric about the chord line eta = 0");
  }

  // Shear along eta (flatwise): shear centre and flatwise shear area.
  const ShearFlow fe = shear_flow(net, geo, 1, r.xi_centroid, r.I_flat);
  r.xi_shear_centre = fe.moment / fe.resultant_eta;
  r.shear_area_flat = fe.resultant_eta * fe.resultant_eta / fe.energy_integral;
  // Shear along xi (edgewise).
  const ShearFlow fx = shear_flow(net, geo, 0, r.xi_centroid, r.I_edge);
  r.shear_area_edge = fx.resultant_xi * fx.resultant_xi / fx.energy_integral;

  // Torsion at unit twist rate (G = 1): minimize 1/2 sum q^2 l/t - sum g q over balanced flows.
  const auto np = static_cast<Eigen::Index>(geo.size());
  Eigen::VectorXd D(np), f(np);
  for (Eigen::Index p = 0; p < np; ++p) {
    const auto& g = geo[static_cast<std::size_t>(p)];
    D(p) = g.l / g.t;
    f(p) = g.xa * g.eb - g.xb * g.ea;  // twice the area swept from the origin
  }
  const Eigen::VectorXd q = solve_balanced_flow(
      net, D, f, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.nodes.size())));
  r.J = f.dot(q);
  for (const auto& g : geo)
    r.J += g.l * g.t * g.t * g.t / 3.0;  // open-wall St Venant part
  return r;
}

// ---------------------------------------------------------------------------------------------
// NACA 00tt shell

double naca_half_thickness(double x, double tr) {
  x = std::clamp(x, 0.0, 1.0);
  return 5.0 * tr *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
          0.1036 * x * x * x * x);
}

namespace {
void require(bool ok, const std::string& key, double v, const std::string& expected) {
  if (!ok) throw InputError(key, format_number(v), expected);
}
}  // namespace

WallNetwork naca_shell_network(const NacaShellSpec& spec, const std::string& where) {
  require(spec.chord > 0.0 && std::isfinite(spec.chord), where + ".chord_m", spec.chord,
          "a positive chord in metres");
  require(spec.thickness_ratio > 0.0 && spec.thickness_ratio < 0.5, where + ".thickness_ratio",
          spec.thickness_ratio, "a thickness ratio in (0, 0.5), e.g. 0.15 for NACA 0015");
  require(spec.wall_thickness > 0.0, where + ".wall_thickness_m", spec.wall_thickness,
          "a positive wall thickness in metres");
  const double tmax = spec.thickness_ratio * spec.chord;
  require(spec.wall_thickness < 0.25 * tmax, where + ".wall_thickness_m", spec.wall_thickness,
          "a thin wall, under a quarter of the section thickness " + format_number(tmax) + " m");
  require(spec.spar_end_x_over_c >= 0.0 && spec.spar_end_x_over_c < 1.0,
          where + ".spar.end_x_over_c", spec.spar_end_x_over_c, "a chord fraction in [0, 1)");
  if (spec.spar_end_x_over_c > 0.0) {
    require(spec.spar_wall_thickness > 0.0 && spec.spar_wall_thickness < 0.25 * tmax,
            where + ".spar.wall_thickness_m", spec.spar_wall_thickness,
            "a positive spar skin thickness under a quarter of the section thickness");
  }
  for (std::size_t i = 0; i < spec.webs.size(); ++i) {
    const std::string key = where + ".webs[" + std::to_string(i) + "]";
    require(spec.webs[i].x_over_c > 0.02 && spec.webs[i].x_over_c < 0.9, key + ".x_over_c",
            spec.webs[i].x_over_c, "a web position between 0.02 and 0.9 of the chord");
    require(spec.webs[i].thickness > 0.0, key + ".thickness_m", spec.webs[i].thickness,
            "a positive web thickness in metres");
  }
  require(spec.panels_per_surface >= 16, where + ".panels_per_surface", spec.panels_per_surface,
          "at least 16 panels per surface");

  // Outer-surface parameter theta in [0, pi], x/c = (1 - cos theta)/2 (clusters at LE and TE),
  // with the web and spar positions inserted exactly.
  std::vector<double> theta;
  const int n = spec.panels_per_surface;
  for (int i = 0; i <= n; ++i)
    theta.push_back(core::pi * i / n);
  auto theta_of = [](double xc) { return std::acos(1.0 - 2.0 * xc); };
  for (const auto& w : spec.webs)
    theta.push_back(theta_of(w.x_over_c));
  if (spec.spar_end_x_over_c > 0.0) theta.push_back(theta_of(spec.spar_end_x_over_c));
  std::sort(theta.begin(), theta.end());
  theta.erase(std::unique(theta.begin(), theta.end(),
                          [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              theta.end());

  const double c = spec.chord;
  const double tr = spec.thickness_ratio;
  auto skin_t = [&](double xc) {
    return (spec.spar_end_x_over_c > 0.0 && xc < spec.spar_end_x_over_c) ? spec.spar_wall_thickness
                                                                         : spec.wall_thickness;
  };
  // Upper midline: outer point minus half the local thickness along the outward normal.
  struct Mid {
    double xi, eta, xc;
  };
  std::vector<Mid> upper;
  for (double th : theta) {
    const double xc = 0.5 * (1.0 - std::cos(th));
    const double dxdth = 0.5 * std::sin(th);
    // d(y_t)/d(theta) with the sqrt(x) singularity removed analytically at the leading edge
    const double sqx = std::sqrt(xc);
    const double dy_dx_reg =
        5.0 * tr *
        (-0.1260 - 2.0 * 0.3516 * xc + 3.0 * 0.2843 * xc * xc - 4.0 * 0.1036 * xc * xc * xc);
    const double dydth =
        5.0 * tr * 0.2969 * 0.5 * (sqx > 0.0 ? dxdth / sqx : 1.0) + dy_dx_reg * dxdth;
    const double nrm = std::hypot(dxdth, dydth);
    const double nx = -dydth / nrm;  // outward normal of the upper surface
    const double ny = dxdth / nrm;
    double t_here = skin_t(xc);
    if (spec.spar_end_x_over_c > 0.0 && std::abs(xc - spec.spar_end_x_over_c) < 1e-12) {
      t_here = 0.5 * (spec.spar_wall_thickness + spec.wall_thickness);
    }
    upper.push_back({c * (xc - 0.5 * t_here / c * nx),
                     c * naca_half_thickness(xc, tr) - 0.5 * t_here * ny, xc});
  }
  // Trailing edge: end where the midline reaches the chord line.
  std::size_t last = upper.size() - 1;
  for (std::size_t i = 1; i < upper.size(); ++i) {
    if (upper[i].eta <= 0.0) {
      last = i;
      break;
    }
  }
  const Mid& a = upper[last - 1];
  const Mid& b = upper[last];
  const double w = a.eta / (a.eta - b.eta);
  const Mid te{a.xi + w * (b.xi - a.xi), 0.0, a.xc + w * (b.xc - a.xc)};
  upper.resize(last);
  upper.push_back(te);
  upper.front().eta = 0.0;  // leading-edge midline node sits on the chord line

  WallNetwork net;
  // nodes: 0 = LE, then upper 1..m-1, TE = m, then lower mirrored
  const std::size_t m = upper.size() - 1;
  std::vector<int> upper_id(m + 1), lower_id(m + 1);
  for (std::size_t i = 0; i <= m; ++i) {
    upper_id[i] = static_cast<int>(net.nodes.size());
    net.nodes.push_back({upper[i].xi, upper[i].eta});
  }
  lower_id[0] = upper_id[0];
  lower_id[m] = upper_id[m];
  for (std::size_t i = 1; i < m; ++i) {
    lower_id[i] = static_cast<int>(net.nodes.size());
    net.nodes.push_back({upper[i].xi, -upper[i].eta});
  }
  for (std::size_t i = 0; i < m; ++i) {
    const double xmid = 0.5 * (upper[i].xc + upper[i + 1].xc);
    net.panels.push_back({upper_id[i], upper_id[i + 1], skin_t(xmid)});
    net.panels.push_back({lower_id[i], lower_id[i + 1], skin_t(xmid)});
  }
  for (const auto& web : spec.webs) {
    std::size_t i = 1;
    while (i < m && std::abs(upper[i].xc - web.x_over_c) > 1e-9)
      ++i;
    if (i >= m) {
      throw InputError(where + ".webs.x_over_c", format_number(web.x_over_c),
                       "a web position ahead of the trailing-edge closure");
    }
    constexpr int kWebPanels = 8;
    int prev = upper_id[i];
    for (int k = 1; k <= kWebPanels; ++k) {
      int id = lower_id[i];
      if (k < kWebPanels) {
        id = static_cast<int>(net.nodes.size());
        net.nodes.push_back({upper[i].xi, upper[i].eta * (1.0 - 2.0 * k / kWebPanels)});
      }
      net.panels.push_back({prev, id, web.thickness});
      prev = id;
    }
  }
  return net;
}

NacaShellResult compute_naca_shell(const NacaShellSpec& spec, const std::string& where) {
  const Material& mat = spec.material;
  require(mat.E > 0.0, where + ".material.youngs_modulus_pa", mat.E, "a positive modulus in Pa");
  require(mat.G > 0.0, where + ".material.shear_modulus_pa", mat.G, "a positive modulus in Pa");
  require(mat.density > 0.0, where + ".material.density_kg_m3", mat.density,
          "a positive density in kg/m^3");
  require(spec.nonstructural_mass >= 0.0, where + ".nonstructural_mass_kg_m",
          spec.nonstructural_mass, "a non-negative mass per length in kg/m");
  require(spec.edgewise_stiffness_factor > 0.0, where + ".edgewise_stiffness_factor",
          spec.edgewise_stiffness_factor, "a positive factor");
  require(spec.flatwise_stiffness_factor > 0.0, where + ".flatwise_stiffness_factor",
          spec.flatwise_stiffness_factor, "a positive factor");

  NacaShellResult out;
  out.walls = analyze(naca_shell_network(spec, where));
  const ThinWalledResult& w = out.walls;
  SectionProperties& p = out.props;
  const double c = spec.chord;
  const double b = 0.5 * c;
  p.chord = c;
  p.EA = mat.E * w.area;
  p.EI_flat = mat.E * w.I_flat * spec.flatwise_stiffness_factor;
  p.EI_edge = mat.E * w.I_edge * spec.edgewise_stiffness_factor;
  p.GJ = mat.G * w.J;
  p.GA_flat = mat.G * w.shear_area_flat;
  p.GA_edge = mat.G * w.shear_area_edge;
  const double m_struct = mat.density * w.area;
  const double x_nsm =
      spec.nonstructural_x_over_c >= 0.0 ? spec.nonstructural_x_over_c * c : w.xi_centroid;
  p.mass = m_struct + spec.nonstructural_mass;
  const double xi_m = (m_struct * w.xi_centroid + spec.nonstructural_mass * x_nsm) / p.mass;
  const double dc = w.xi_centroid - xi_m;
  const double dn = x_nsm - xi_m;
  const double I_e1 =
      mat.density * (w.I_edge + w.area * dc * dc) + spec.nonstructural_mass * dn * dn;
  const double I_polar = I_e1 + mat.density * w.I_flat;
  p.lambda = I_e1 / I_polar;
  p.r_alpha = std::sqrt(I_polar / p.mass) / b;
  p.x_alpha = (w.xi_shear_centre - xi_m) / b;
  p.x_n = (w.xi_shear_centre - w.xi_centroid) / b;
  p.d0 = w.xi_shear_centre - 0.25 * c;
  p.youngs_modulus = mat.E;
  p.x_te = w.xi_shear_centre - c;
  return out;
}

}  // namespace vawt::section
