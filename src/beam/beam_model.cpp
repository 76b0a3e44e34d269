#include "beam/beam_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unsupported/Eigen/AutoDiff>

#include "beam/mixed_system.hpp"
#include "beam/model_derivative.hpp"
#include "beam/saddle_solver.hpp"
#include "core/error.hpp"
#include "core/quadrature.hpp"

namespace vawt::beam {

using core::InputError;
using core::NumericalError;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

section::SectionProperties BeamModel::section_at(double s) const {
  section::SectionProperties p = sections.at(s / length());
  if (!options.mass_offset) p.x_alpha = 0.0;
  return p;
}

namespace {

/// Node arc lengths: nodes on every breakpoint of the path and every step change of the sections
/// when the mesh is fine enough, elements shared among the smooth pieces in proportion to their
/// length (largest remainder).
std::vector<double> make_mesh(const geometry::BladePath& path,
                              const section::SectionTable& sections, int n) {
  std::vector<double> cuts{0.0};
  for (double b : path.breakpoints())
    cuts.push_back(b);
  for (double st : sections.steps())
    cuts.push_back(st * path.length());
  cuts.push_back(path.length());
  std::sort(cuts.begin(), cuts.end());
  // one cut for a step on a breakpoint; none inside the first or last 1e-9 of the blade
  std::vector<double> unique{0.0};
  for (double c : cuts) {
    if (c - unique.back() > 1e-9 * path.length()) unique.push_back(c);
  }
  if (path.length() - unique.back() <= 1e-9 * path.length()) unique.back() = path.length();
  cuts = unique;
  const auto pieces = static_cast<int>(cuts.size()) - 1;
  std::vector<int> count(static_cast<std::size_t>(pieces), 0);
  if (n >= 2 * pieces) {
    std::vector<double> exact(count.size());
    int used = 0;
    for (std::size_t k = 0; k < count.size(); ++k) {
      exact[k] = n * (cuts[k + 1] - cuts[k]) / path.length();
      count[k] = std::max(1, static_cast<int>(std::floor(exact[k])));
      used += count[k];
    }
    std::vector<std::size_t> order(count.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return exact[a] - count[a] > exact[b] - count[b];
    });
    for (std::size_t i = 0; used < n; i = (i + 1) % order.size(), ++used)
      ++count[order[i]];
    for (std::size_t i = 0; used > n; i = (i + 1) % order.size()) {
      if (count[order[order.size() - 1 - i]] > 1) {
        --count[order[order.size() - 1 - i]];
        --used;
      }
    }
    // Mirror-symmetric pieces (the usual blade) get equal counts, the remainder going to the
    // middle piece, so that the mesh is symmetric about mid-span.
    if (count.size() % 2 == 1) {
      const std::size_t mid = count.size() / 2;
      for (std::size_t k = 0; k < mid; ++k) {
        const std::size_t j = count.size() - 1 - k;
        const double lk = cuts[k + 1] - cuts[k];
        const double lj = cuts[j + 1] - cuts[j];
        if (std::abs(lk - lj) <= 1e-12 * path.length() && count[k] != count[j]) {
          const int low = std::min(count[k], count[j]);
          count[mid] += count[k] + count[j] - 2 * low;
          count[k] = count[j] = low;
        }
      }
    }
  } else {
    cuts = {0.0, path.length()};
    count = {n};
  }
  std::vector<double> s{0.0};
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    for (int e = 1; e <= count[k]; ++e) {
      s.push_back(cuts[k] + (cuts[k + 1] - cuts[k]) * e / count[k]);
    }
  }
  s.back() = path.length();
  return s;
}

/// The section constants the element matrices use, in a scalar type S: double, or a forward-mode
/// dual number carrying their derivative with respect to one parameter (section_derivative()).
template <class S>
struct SectionT {
  S EA, EI_flat, EI_edge, GJ, GA_flat, GA_edge, mass, x_alpha, x_n, r_alpha, lambda, chord;
  S semichord() const { return 0.5 * chord; }
};

using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

SectionT<double> plain(const section::SectionProperties& p) {
  return {p.EA,   p.EI_flat, p.EI_edge, p.GJ,      p.GA_flat, p.GA_edge,
          p.mass, p.x_alpha, p.x_n,     p.r_alpha, p.lambda,  p.chord};
}

/// p with the direction dp: every field a dual number (value, derivative).
SectionT<Dual> dual(const section::SectionProperties& p, const section::SectionProperties& dp) {
  auto d = [](double v, double dv) { return Dual(v, Eigen::Matrix<double, 1, 1>(dv)); };
  return {d(p.EA, dp.EA),           d(p.EI_flat, dp.EI_flat), d(p.EI_edge, dp.EI_edge),
          d(p.GJ, dp.GJ),           d(p.GA_flat, dp.GA_flat), d(p.GA_edge, dp.GA_edge),
          d(p.mass, dp.mass),       d(p.x_alpha, dp.x_alpha), d(p.x_n, dp.x_n),
          d(p.r_alpha, dp.r_alpha), d(p.lambda, dp.lambda),   d(p.chord, dp.chord)};
}

template <class S>
using Mat6T = Eigen::Matrix<S, 6, 6>;
template <class S>
using Vec6T = Eigen::Matrix<S, 6, 1>;

/// Z_FF of SPEC §2.2 (compliance, negative definite). SPEC writes it with EIyy about the shear
/// centre (the reference axis), EIyy = EIyy_c + EA e^2, where the section carries EIyy_c about
/// the neutral centre (section/properties.hpp). Then a0 = EIyy/EIyy_c, a0/EIyy = 1/EIyy_c and
/// a0/EA = 1/EA + e^2/EIyy_c: with no axial force the edgewise stiffness is the centroidal one.
template <class S>
Mat6T<S> z_ff(const SectionT<S>& p) {
  const S e = p.semichord() * p.x_n;
  const S inv_ei_c = 1.0 / p.EI_edge;  // a0 / EIyy
  Mat6T<S> Z = Mat6T<S>::Zero();
  Z(kQ1, kQ1) = -1.0 / p.GA_flat;
  Z(kM1, kM1) = -inv_ei_c;
  Z(kQ2, kQ2) = -1.0 / p.GA_edge;
  Z(kM2, kM2) = -1.0 / p.EI_flat;
  Z(kTau, kTau) = -(1.0 / p.EA + e * e * inv_ei_c);  // -a0 / EA
  Z(kM3, kM3) = -1.0 / p.GJ;
  Z(kM1, kTau) = e * inv_ei_c;
  Z(kTau, kM1) = e * inv_ei_c;
  return Z;
}

/// Z_FD of SPEC §2.2 (rows: equations 2.7a-f, columns: u chi1 v chi2 w alpha).
Mat6 z_fd(double kappa) {
  Mat6 Z = Mat6::Zero();
  Z(0, kChi2) = -1.0;
  Z(0, kW) = kappa;
  Z(1, kAlpha) = kappa;
  Z(2, kChi1) = 1.0;
  Z(4, kU) = -kappa;
  Z(5, kChi1) = -kappa;
  return Z;
}

template <class S>
struct Inertia {
  Mat6T<S> M;     ///< section mass matrix [kg/m ...]
  Mat6T<S> C1;    ///< Coriolis per unit Omega
  Mat6T<S> KD1;   ///< softening per unit Omega^2
  Vec6T<S> fss1;  ///< steady centrifugal f_ss per unit Omega^2 (eq. 2.19 with the v entry)
};

/// Section inertia matrices of SPEC §2.4.
template <class S>
Inertia<S> section_inertia(const SectionT<S>& p, const geometry::PathPoint& pt, bool thesis44) {
  const S m = p.mass;
  const S b = p.semichord();
  const S bx = b * p.x_alpha;
  const S br2 = b * b * p.r_alpha * p.r_alpha;
  const double sp = std::sin(pt.phi);
  const double cp = std::cos(pt.phi);
  Inertia<S> I;
  I.M.setZero();
  I.M(0, 0) = 1.0;
  I.M(0, 5) = -bx;
  I.M(5, 0) = -bx;
  I.M(1, 1) = bx * bx + br2;
  I.M(1, 4) = bx;
  I.M(4, 1) = bx;
  I.M(2, 2) = 1.0;
  I.M(3, 3) = (thesis44 ? S(1.0 - p.lambda * p.lambda) : S(1.0 - p.lambda)) * br2;
  I.M(4, 4) = 1.0;
  I.M(5, 5) = bx * bx + br2;
  I.M *= m;

  I.C1.setZero();
  I.C1(0, 2) = 2.0 * sp;
  I.C1(1, 2) = -2.0 * bx * cp;
  I.C1(1, 3) = br2 * sp;
  I.C1(2, 0) = -2.0 * sp;
  I.C1(2, 1) = 2.0 * bx * cp;
  I.C1(2, 4) = 2.0 * cp;
  I.C1(2, 5) = 2.0 * bx * sp;
  I.C1(3, 1) = -br2 * sp;
  I.C1(3, 5) = br2 * cp;
  I.C1(4, 2) = -2.0 * cp;
  I.C1(5, 2) = -2.0 * bx * sp;
  I.C1(5, 3) = -br2 * cp;
  I.C1 *= m;

  // K_D = -T^T P T: T maps yD to the mass-centre displacement, P = I - j j^T in <e1, e2, e3>.
  Eigen::Matrix<S, 3, 6> T = Eigen::Matrix<S, 3, 6>::Zero();
  T(0, kU) = 1.0;
  T(0, kAlpha) = -bx;
  T(1, kV) = 1.0;
  T(2, kChi1) = bx;
  T(2, kW) = 1.0;
  Eigen::Matrix<S, 3, 3> P;
  P << sp * sp, 0.0, -sp * cp,  //
      0.0, 1.0, 0.0,            //
      -sp * cp, 0.0, cp * cp;
  I.KD1 = -m * T.transpose() * P * T;
  if (thesis44) I.KD1(3, 3) = -m * bx * bx;

  I.fss1 << pt.r * sp, -bx * pt.r * cp, -bx, 0.0, -pt.r * cp, -bx * pt.r * sp;
  I.fss1 *= m;
  return I;
}

class Assembler {
 public:
  Assembler(Eigen::Index rows, Eigen::Index cols) : rows_(rows), cols_(cols) {}
  void add(Eigen::Index r0, Eigen::Index c0, const Mat6& block) {
    if (r0 < 0 || c0 < 0) return;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (block(i, j) != 0.0) trip_.emplace_back(r0 + i, c0 + j, block(i, j));
      }
    }
  }
  SparseMatrix finish() {
    SparseMatrix A(rows_, cols_);
    A.setFromTriplets(trip_.begin(), trip_.end());
    return A;
  }

 private:
  Eigen::Index rows_, cols_;
  std::vector<Eigen::Triplet<double>> trip_;
};

/// D index of a node's first component: interior nodes only (clamped ends), or every node (free
/// ends, node i at 6i).
Eigen::Index d_index(int node, int n_elem, bool free_ends = false) {
  if (free_ends) return 6 * static_cast<Eigen::Index>(node);
  return (node == 0 || node == n_elem) ? -1 : 6 * static_cast<Eigen::Index>(node - 1);
}
Eigen::Index f_index(int node) {
  return 6 * static_cast<Eigen::Index>(node);
}

/// Consistent gravity load of a section (the applied force per length at the shear centre, SPEC
/// §2.4's order f1 m1 f2 m2 f3 m3): m g (-j) with -j = cos(phi) e1 + sin(phi) e3, acting at the
/// mass centre b x_alpha e2, whose moment about the shear centre is b x_alpha e2 x (-m g j).
template <class S>
Vec6T<S> gravity_load(const SectionT<S>& p, const geometry::PathPoint& pt, double g) {
  const S bx = p.semichord() * p.x_alpha;
  const double sp = std::sin(pt.phi);
  const double cp = std::cos(pt.phi);
  Vec6T<S> f;
  f << S(cp), bx * sp, S(0.0), S(0.0), S(sp), -bx * cp;
  return (p.mass * g) * f;
}

/// Everything the element loop takes from a section at a quadrature point.
template <class S>
struct SectionBlocks {
  Mat6T<S> Zff;
  Inertia<S> in;
  Vec6T<S> fg;
  S mass;
};

template <class S>
SectionBlocks<S> section_blocks(const SectionT<S>& p, const geometry::PathPoint& pt,
                                const BeamOptions& options) {
  SectionBlocks<S> b{z_ff(p), section_inertia(p, pt, options.thesis_inertia44), Vec6T<S>::Zero(),
                     p.mass};
  if (options.gravity > 0.0) b.fg = gravity_load(p, pt, options.gravity);
  return b;
}

/// The derivative parts of dual blocks.
SectionBlocks<double> derivative_part(const SectionBlocks<Dual>& d) {
  auto der = [](const Dual& x) { return x.derivatives()(0); };
  SectionBlocks<double> b;
  b.Zff = d.Zff.unaryExpr(der);
  b.in.M = d.in.M.unaryExpr(der);
  b.in.C1 = d.in.C1.unaryExpr(der);
  b.in.KD1 = d.in.KD1.unaryExpr(der);
  b.in.fss1 = d.in.fss1.unaryExpr(der);
  b.fg = d.fg.unaryExpr(der);
  b.mass = der(d.mass);
  return b;
}

/// K_DD of a tension given at the nodes (SPEC §2.3: -int N^T Z_DD N ds with Z_DD = -tau0).
SparseMatrix tension_stiffening(const BeamModel& model, const Eigen::VectorXd& tau_node,
                                bool free_ends = false) {
  const int n = model.elements();
  const auto& rule = core::gauss_legendre(model.options.gauss_points);
  const Eigen::Index nd = free_ends ? 6 * static_cast<Eigen::Index>(n + 1) : model.nD();
  Assembler kdd(nd, nd);
  for (int e = 0; e < n; ++e) {
    const double h =
        model.s_node[static_cast<std::size_t>(e + 1)] - model.s_node[static_cast<std::size_t>(e)];
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const double xi = rule.points[q];
      const double w = rule.weights[q] * 0.5 * h;
      const double N[2] = {0.5 * (1.0 - xi), 0.5 * (1.0 + xi)};
      const double tau = N[0] * tau_node(e) + N[1] * tau_node(e + 1);
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          Mat6 B = Mat6::Zero();
          B(kChi1, kChi1) = w * N[i] * N[j] * tau;
          B(kChi2, kChi2) = w * N[i] * N[j] * tau;
          kdd.add(d_index(e + i, n, free_ends), d_index(e + j, n, free_ends), B);
        }
      }
    }
  }
  return kdd.finish();
}

/// The element loop: K_FF, K_FD, M, C1, KD1 and the loads, with clamped ends (D unknowns at the
/// interior nodes) or free ends (D unknowns at every node). With `dsections` given (the stations'
/// derivatives with respect to a parameter, at the model's stations) it assembles the exact
/// derivatives instead: the section constants at a point are linear in the stations'
/// (SectionTable::at), the blocks are differentiated in forward mode (dual numbers through z_ff,
/// section_inertia and gravity_load), and K_FD, which holds no section constant, is zero.
struct BladeMatrices {
  SparseMatrix K_FF, K_FD, M, C1, KD1;
  Eigen::VectorXd f_ss1, f_g;
  double mass = 0.0;
};

BladeMatrices assemble_blade(const BeamModel& model, bool free_ends, bool* uniform_mass,
                             const section::SectionTable* dsections = nullptr) {
  const BeamOptions& options = model.options;
  const int n = model.elements();
  const Eigen::Index nd = free_ends ? 6 * static_cast<Eigen::Index>(n + 1) : model.nD();
  const auto& rule = core::gauss_legendre(options.gauss_points);
  Assembler kff(model.nF(), model.nF()), kfd(model.nF(), nd);
  Assembler mass(nd, nd), cor(nd, nd), kd(nd, nd);
  BladeMatrices out;
  out.f_ss1 = Eigen::VectorXd::Zero(nd);
  out.f_g = Eigen::VectorXd::Zero(nd);
  const double mass0 = model.section_at(0.0).mass;

  for (int e = 0; e < n; ++e) {
    const double s0 = model.s_node[static_cast<std::size_t>(e)];
    const double h = model.s_node[static_cast<std::size_t>(e + 1)] - s0;
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const double xi = rule.points[q];
      const double w = rule.weights[q] * 0.5 * h;
      const double s = s0 + 0.5 * (1.0 + xi) * h;
      const geometry::PathPoint pt = model.path->at(s);
      const section::SectionProperties sp = model.section_at(s);
      if (uniform_mass != nullptr && std::abs(sp.mass - mass0) > 1e-12 * mass0)
        *uniform_mass = false;
      SectionBlocks<double> sb;
      if (dsections != nullptr) {
        section::SectionProperties dp = dsections->at(s / model.length());
        if (!options.mass_offset) dp.x_alpha = 0.0;
        sb = derivative_part(section_blocks(dual(sp, dp), pt, options));
      } else {
        sb = section_blocks(plain(sp), pt, options);
      }
      out.mass += w * sb.mass;
      const Mat6& Zff = sb.Zff;
      const Mat6 Zfd = dsections != nullptr ? Mat6(Mat6::Zero()) : z_fd(pt.kappa);
      const Mat6 I6 = dsections != nullptr ? Mat6(Mat6::Zero()) : Mat6(Mat6::Identity());
      const Inertia<double>& in = sb.in;
      const double N[2] = {0.5 * (1.0 - xi), 0.5 * (1.0 + xi)};
      const double dN[2] = {-1.0 / h, 1.0 / h};
      for (int i = 0; i < 2; ++i) {
        const Eigen::Index Fi = f_index(e + i);
        const Eigen::Index Di = d_index(e + i, n, free_ends);
        for (int j = 0; j < 2; ++j) {
          const Eigen::Index Fj = f_index(e + j);
          const Eigen::Index Dj = d_index(e + j, n, free_ends);
          const double nn = w * N[i] * N[j];
          kff.add(Fi, Fj, nn * Zff);
          kfd.add(Fi, Dj, w * N[i] * (dN[j] * I6 + N[j] * Zfd));
          mass.add(Di, Dj, nn * in.M);
          cor.add(Di, Dj, nn * in.C1);
          kd.add(Di, Dj, nn * in.KD1);
        }
        if (Di >= 0) out.f_ss1.segment<6>(Di) -= w * N[i] * in.fss1;
        if (Di >= 0 && options.gravity > 0.0) out.f_g.segment<6>(Di) += w * N[i] * sb.fg;
      }
    }
  }
  out.K_FF = kff.finish();
  out.K_FD = kfd.finish();
  out.M = mass.finish();
  out.C1 = cor.finish();
  out.KD1 = kd.finish();
  return out;
}

/// The saddle-point solve of the static problem with the D-block right-hand side given.
StaticSolution solve_static_rhs(const BeamModel& model, double omega, const StiffnessTerms& terms,
                                const Eigen::VectorXd& rhs_d) {
  const Eigen::Index nF = model.nF();
  const Eigen::Index nD = model.nD();
  const double w2 = omega * omega;
  SaddlePointSolver solver(model);
  SaddlePointSolver::Coefficients c;
  c.kd1 = terms.softening ? w2 : 0.0;
  c.kdd1 = terms.stiffening ? w2 : 0.0;
  c.kddg = terms.stiffening ? 1.0 : 0.0;
  solver.factorize(c, "static solution at Omega = " + core::format_number(omega) + " rad/s");
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nF + nD);
  rhs.tail(nD) = rhs_d;
  const Eigen::VectorXd x = solver.solve(rhs);
  if (!x.allFinite()) {
    throw NumericalError("static solution: non-finite displacements at Omega = " +
                         core::format_number(omega) + " rad/s");
  }
  const int n = model.elements();
  StaticSolution out;
  out.yF = x.head(nF);
  out.yD = Eigen::VectorXd::Zero(6 * (n + 1));
  out.yD.segment(6, nD) = x.tail(nD);
  return out;
}

}  // namespace

BeamModel build_beam_model(geometry::BladePathPtr path, section::SectionTable sections,
                           const BeamOptions& options) {
  if (options.elements < 2) {
    throw InputError("structure.mesh_elements", std::to_string(options.elements),
                     "at least 2 elements");
  }
  if (options.gauss_points < 2 || options.gauss_points > 8) {
    throw InputError("structure.gauss_points", std::to_string(options.gauss_points),
                     "2 to 8 quadrature points per element");
  }
  BeamModel model;
  model.path = std::move(path);
  model.sections = std::move(sections);
  model.options = options;
  model.s_node = make_mesh(*model.path, model.sections, options.elements);
  for (double s : model.s_node)
    model.node_point.push_back(model.path->at(s));

  if (!(options.gravity >= 0.0) || !std::isfinite(options.gravity)) {
    throw InputError("structure.gravity_mps2", core::format_number(options.gravity),
                     "a finite acceleration >= 0 in m/s^2 (0: no gravity)");
  }
  const int n = model.elements();
  bool uniform_mass = true;
  {
    BladeMatrices a = assemble_blade(model, false, &uniform_mass);
    model.K_FF = std::move(a.K_FF);
    model.K_FD = std::move(a.K_FD);
    model.M = std::move(a.M);
    model.C1 = std::move(a.C1);
    model.KD1 = std::move(a.KD1);
    model.f_ss1 = std::move(a.f_ss1);
    model.f_g = std::move(a.f_g);
    model.blade_mass = a.mass;
  }

  // Pre-tension per unit Omega^2.
  const geometry::TroposkienParameters* tropo = model.path->troposkien();
  TensionModel tm = options.tension;
  if (tm == TensionModel::kAuto) {
    tm = (tropo != nullptr && uniform_mass) ? TensionModel::kClosedForm : TensionModel::kStatic;
  }
  if (tm == TensionModel::kClosedForm && tropo == nullptr) {
    throw InputError("structure.tension", "closed_form",
                     "'static' or 'auto': the closed-form tension exists only for an exact "
                     "troposkien path");
  }
  model.tension_used = tm;
  model.KDD1 = SparseMatrix(model.nD(), model.nD());
  model.KDDg = SparseMatrix(model.nD(), model.nD());
  model.tau0_node1.resize(n + 1);
  if (tm == TensionModel::kClosedForm) {
    const double h_half = 0.5 * model.path->height();
    for (int i = 0; i <= n; ++i) {
      model.tau0_node1(i) = model.section_at(model.s_node[static_cast<std::size_t>(i)]).mass *
                            geometry::troposkien_tension_per_mass_omega2(
                                *tropo, h_half, model.node_point[static_cast<std::size_t>(i)].r);
    }
  } else {
    const StaticSolution st = solve_static_rhs(model, 1.0, {false, false}, model.f_ss1);
    for (int i = 0; i <= n; ++i)
      model.tau0_node1(i) = st.yF(6 * i + kTau);
  }
  model.KDD1 = tension_stiffening(model, model.tau0_node1);
  model.tau0_g = Eigen::VectorXd::Zero(n + 1);
  if (options.gravity > 0.0) {
    const StaticSolution st = solve_static_rhs(model, 0.0, {false, false}, model.f_g);
    for (int i = 0; i <= n; ++i)
      model.tau0_g(i) = st.yF(6 * i + kTau);
  }
  model.KDDg = tension_stiffening(model, model.tau0_g);
  return model;
}

SparseMatrix rotating_stiffness(const BeamModel& model, double omega, const StiffnessTerms& terms) {
  SparseMatrix K(model.nD(), model.nD());
  const double w2 = omega * omega;
  // Sum with both patterns always present so that the sparsity pattern does not depend on omega.
  K = (terms.softening ? w2 : 0.0) * model.KD1 + (terms.stiffening ? w2 : 0.0) * model.KDD1 +
      (terms.stiffening ? 1.0 : 0.0) * model.KDDg;
  return K;
}

SparseMatrix saddle_point(const SparseMatrix& K_FF, const SparseMatrix& K_FD,
                          const SparseMatrix& Kd) {
  const Eigen::Index nF = K_FF.rows();
  const Eigen::Index nD = Kd.rows();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(K_FF.nonZeros() + 2 * K_FD.nonZeros() + Kd.nonZeros()));
  for (int k = 0; k < K_FF.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(K_FF, k); it; ++it) {
      t.emplace_back(it.row(), it.col(), it.value());
    }
  }
  for (int k = 0; k < K_FD.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(K_FD, k); it; ++it) {
      t.emplace_back(it.row(), nF + it.col(), it.value());
      t.emplace_back(nF + it.col(), it.row(), it.value());
    }
  }
  for (int k = 0; k < Kd.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(Kd, k); it; ++it) {
      t.emplace_back(nF + it.row(), nF + it.col(), it.value());
    }
  }
  SparseMatrix S(nF + nD, nF + nD);
  S.setFromTriplets(t.begin(), t.end());
  return S;
}

StaticSolution solve_static(const BeamModel& model, double omega, const StiffnessTerms& terms,
                            const Eigen::VectorXd& extra_load) {
  Eigen::VectorXd rhs = omega * omega * model.f_ss1 + model.f_g;
  if (extra_load.size() == model.nD()) rhs += extra_load;
  return solve_static_rhs(model, omega, terms, rhs);
}

Eigen::MatrixXd condensed_stiffness_dense(const BeamModel& model, const SparseMatrix& Kd) {
  const Eigen::MatrixXd Kff = Eigen::MatrixXd(model.K_FF);
  const Eigen::MatrixXd Kfd = Eigen::MatrixXd(model.K_FD);
  const Eigen::MatrixXd X = (-Kff).ldlt().solve(Kfd);  // -K_FF is SPD
  Eigen::MatrixXd K = Eigen::MatrixXd(Kd) + Kfd.transpose() * X;
  return 0.5 * (K + K.transpose());
}

FreeEndMatrices free_end_matrices(const BeamModel& model) {
  BladeMatrices a = assemble_blade(model, true, nullptr);
  FreeEndMatrices out;
  out.K_FD = std::move(a.K_FD);
  out.M = std::move(a.M);
  out.C1 = std::move(a.C1);
  out.KD1 = std::move(a.KD1);
  out.f_ss1 = std::move(a.f_ss1);
  out.f_g = std::move(a.f_g);
  return out;
}

SparseMatrix free_end_tension_stiffening(const BeamModel& model, const Eigen::VectorXd& tau_node) {
  return tension_stiffening(model, tau_node, true);
}

double axial_strain(const section::SectionProperties& p, double tau, double M1, double M2, double x,
                    double y) {
  const double e = p.semichord() * p.x_n;
  const double k1 = (M1 - e * tau) / p.EI_edge;  // edgewise curvature chi1' + kappa alpha
  const double k2 = M2 / p.EI_flat;              // flatwise curvature chi2'
  return tau / p.EA + (x - e) * k1 - y * k2;
}

double axial_stress(const section::SectionProperties& p, double tau, double M1, double M2, double x,
                    double y) {
  return p.youngs_modulus * axial_strain(p, tau, M1, M2, x, y);
}

}  // namespace vawt::beam

namespace vawt::beam {

bool same_stations(const section::SectionTable& a, const section::SectionTable& b) {
  if (a.stations().size() != b.stations().size()) return false;
  for (std::size_t i = 0; i < a.stations().size(); ++i) {
    if (a.stations()[i].s_over_l != b.stations()[i].s_over_l) return false;
  }
  return true;
}

ModelDerivative section_derivative(const BeamModel& model, const section::SectionTable& dsections) {
  const auto& st = model.sections.stations();
  const auto& dst = dsections.stations();
  if (!same_stations(model.sections, dsections)) {
    throw InputError("section derivative", std::to_string(dst.size()) + " stations",
                     "the model's " + std::to_string(st.size()) + " stations at the same s/l");
  }
  const int n = model.elements();
  BladeMatrices a = assemble_blade(model, false, nullptr, &dsections);
  ModelDerivative d;
  d.K_FF = std::move(a.K_FF);
  d.K_FD = SparseMatrix(model.nF(), model.nD());
  d.M = std::move(a.M);
  d.C1 = std::move(a.C1);
  d.KD1 = std::move(a.KD1);
  d.f_ss1 = std::move(a.f_ss1);
  d.f_g = std::move(a.f_g);
  d.blade_mass = a.mass;

  d.tau0_node1 = Eigen::VectorXd::Zero(n + 1);
  d.tau0_g = Eigen::VectorXd::Zero(n + 1);
  const Eigen::Index nF = model.nF();
  const Eigen::Index nD = model.nD();
  // auto picked the closed form for a uniform mass; a derivative that is not uniform along the
  // blade makes every neighbouring model non-uniform, so they (and the derivative) take the
  // static tension
  bool uniform_dmass = true;
  for (const auto& ds : dst)
    uniform_dmass = uniform_dmass && ds.props.mass == dst.front().props.mass;
  const bool closed = model.tension_used == TensionModel::kClosedForm &&
                      (model.options.tension == TensionModel::kClosedForm || uniform_dmass);
  const bool gravity = model.options.gravity > 0.0;
  for (int i = 0; i <= n && closed; ++i) {
    const double s = model.s_node[static_cast<std::size_t>(i)];
    const double dmass = dsections.at(s / model.length()).mass;
    d.tau0_node1(i) = model.tau0_node1(i) * dmass / model.section_at(s).mass;
  }
  if (!closed || gravity) {
    // S0 [x] = [0; f]: the build's static solves (omega = 1 and 0 with no rotating term);
    // S0 dx = [-dK_FF xF; df] (S0's only section-dependent block is K_FF).
    SaddlePointSolver solver(model);
    SaddlePointSolver::Coefficients c;
    c.kddg = 0.0;
    solver.factorize(c, "derivative of the static prestress");
    auto dtension = [&](const Eigen::VectorXd& f, const Eigen::VectorXd& df) {
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nF + nD);
      rhs.tail(nD) = f;
      const Eigen::VectorXd x = solver.solve(rhs);
      rhs.head(nF) = -(d.K_FF * x.head(nF));
      rhs.tail(nD) = df;
      const Eigen::VectorXd dx = solver.solve(rhs);
      Eigen::VectorXd dtau(n + 1);
      for (int i = 0; i <= n; ++i)
        dtau(i) = dx(6 * i + kTau);
      return dtau;
    };
    if (!closed) d.tau0_node1 = dtension(model.f_ss1, d.f_ss1);
    if (gravity) d.tau0_g = dtension(model.f_g, d.f_g);
  }
  d.KDD1 = tension_stiffening(model, d.tau0_node1);
  d.KDDg = tension_stiffening(model, d.tau0_g);
  return d;
}

section::SectionTable difference_of_sections(
    const std::vector<double>& weights, const std::vector<const section::SectionTable*>& tables,
    const std::string& what) {
  std::vector<section::SectionTable::Station> out = tables.front()->stations();
  for (section::SectionTable::Station& st : out) {
    st.props = section::SectionProperties{};
    st.props.lambda = 0.0;  // a derivative: every field from 0 (the default lambda is 1)
  }
  using P = section::SectionProperties;
  for (std::size_t t = 0; t < tables.size(); ++t) {
    if (!same_stations(*tables[t], *tables.front())) {
      throw NumericalError(what + ": the perturbed sections' stations moved or changed in number");
    }
    const auto& in = tables[t]->stations();
    for (std::size_t i = 0; i < out.size(); ++i) {
      for (double P::*f : {&P::EA, &P::EI_flat, &P::EI_edge, &P::GJ, &P::GA_flat, &P::GA_edge,
                           &P::mass, &P::x_alpha, &P::x_n, &P::r_alpha, &P::lambda, &P::d0,
                           &P::chord, &P::youngs_modulus, &P::x_te}) {
        out[i].props.*f += weights[t] * in[i].props.*f;
      }
    }
  }
  return section::SectionTable(std::move(out));
}

StaticSolution static_solution_derivative(const BeamModel& model, const ModelDerivative& d,
                                          double omega, const StiffnessTerms& terms,
                                          const StaticSolution& st) {
  const Eigen::Index nF = model.nF();
  const Eigen::Index nD = model.nD();
  const double w2 = omega * omega;
  SaddlePointSolver::Coefficients c;
  c.kd1 = terms.softening ? w2 : 0.0;
  c.kdd1 = terms.stiffening ? w2 : 0.0;
  c.kddg = terms.stiffening ? 1.0 : 0.0;
  SaddlePointSolver solver(model);
  solver.factorize(c, "derivative of the static solution");
  const Eigen::VectorXd yD = st.yD.segment(6, nD);
  const SparseMatrix dKd = c.kd1 * d.KD1 + c.kdd1 * d.KDD1 + c.kddg * d.KDDg;
  Eigen::VectorXd rhs(nF + nD);
  rhs.head(nF) = -(d.K_FF * st.yF);
  rhs.tail(nD) = w2 * d.f_ss1 + d.f_g - dKd * yD;
  const Eigen::VectorXd dx = solver.solve(rhs);
  StaticSolution out;
  out.yF = dx.head(nF);
  out.yD = Eigen::VectorXd::Zero(6 * (model.elements() + 1));
  out.yD.segment(6, nD) = dx.tail(nD);
  return out;
}

MixedSystem derivative_system(const BeamModel& model, const ModelDerivative& d) {
  MixedSystem s = full_system(model);
  s.K_FF = d.K_FF;
  s.K_FD = d.K_FD;
  s.M = d.M;
  s.C1 = d.C1;
  s.KD1 = d.KD1;
  s.KDD1 = d.KDD1;
  s.KDDg = d.KDDg;
  return s;
}

}  // namespace vawt::beam
