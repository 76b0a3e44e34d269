#include "beam/mixed_system.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"

namespace vawt::beam {

namespace {

SparseMatrix identity(Eigen::Index n) {
  SparseMatrix I(n, n);
  I.setIdentity();
  return I;
}

bool close(double a, double b, double scale) {
  return std::abs(a - b) <= 1e-10 * scale;
}

}  // namespace

MixedSystem full_system(const BeamModel& model) {
  MixedSystem s;
  s.K_FF = model.K_FF;
  s.K_FD = model.K_FD;
  s.M = model.M;
  s.C1 = model.C1;
  s.KD1 = model.KD1;
  s.KDD1 = model.KDD1;
  s.KDDg = model.KDDg;
  const int n = model.elements();
  for (int i = 0; i <= n; ++i) {
    for (int c = 0; c < 6; ++c)
      s.f_node.push_back(i);
  }
  for (int i = 1; i < n; ++i) {
    for (int c = 0; c < 6; ++c)
      s.d_node.push_back(i);
  }
  s.expand_D = identity(model.nD());
  s.expand_F = identity(model.nF());
  return s;
}

bool is_mirror_symmetric(const BeamModel& model) {
  // Gravity pulls the upper half's tension above the lower half's: no mirror symmetry.
  if (model.options.gravity > 0.0) return false;
  const int n = model.elements();
  if (n % 2 != 0) return false;
  const double L = model.length();
  const double z_mid = 0.5 * (model.node_point.front().z + model.node_point.back().z);
  for (int i = 0; i <= n; ++i) {
    const auto& a = model.node_point[static_cast<std::size_t>(i)];
    const auto& b = model.node_point[static_cast<std::size_t>(n - i)];
    if (!close(model.s_node[static_cast<std::size_t>(i)] +
                   model.s_node[static_cast<std::size_t>(n - i)],
               L, L))
      return false;
    if (!close(a.r, b.r, L) || !close(a.z - z_mid, z_mid - b.z, L)) return false;
    // (kappa is not compared at nodes: on a breakpoint either side's value may be returned)
    if (!close(a.phi + b.phi, core::pi, 1.0)) return false;
  }
  // sections and path between nodes: element midpoints and Gauss-like interior points
  for (int e = 0; e < n; ++e) {
    for (double f : {0.21, 0.5, 0.83}) {
      const double s = model.s_node[static_cast<std::size_t>(e)] +
                       f * (model.s_node[static_cast<std::size_t>(e + 1)] -
                            model.s_node[static_cast<std::size_t>(e)]);
      const auto a = model.path->at(s);
      const auto b = model.path->at(L - s);
      if (!close(a.r, b.r, L) || !close(a.kappa, b.kappa, 1.0 / L + std::abs(a.kappa)))
        return false;
      const auto pa = model.section_at(s);
      const auto pb = model.section_at(L - s);
      const double vals_a[] = {pa.EA,   pa.EI_flat, pa.EI_edge, pa.GJ,      pa.GA_flat, pa.GA_edge,
                               pa.mass, pa.x_alpha, pa.x_n,     pa.r_alpha, pa.lambda,  pa.chord};
      const double vals_b[] = {pb.EA,   pb.EI_flat, pb.EI_edge, pb.GJ,      pb.GA_flat, pb.GA_edge,
                               pb.mass, pb.x_alpha, pb.x_n,     pb.r_alpha, pb.lambda,  pb.chord};
      for (std::size_t k = 0; k < std::size(vals_a); ++k) {
        if (!close(vals_a[k], vals_b[k], std::abs(vals_a[k]) + 1e-300)) return false;
      }
    }
  }
  return true;
}

MixedSystem mirror_system(const BeamModel& model, int parity) {
  if (!is_mirror_symmetric(model)) {
    throw core::NumericalError("mirror_system: the blade is not symmetric about mid-span");
  }
  const int n = model.elements();
  const int mid = n / 2;
  MixedSystem s;
  s.parity = parity;
  // D: interior nodes 1..mid; F: nodes 0..mid. Full D index of node i is 6(i-1)+c, F is 6i+c.
  std::vector<Eigen::Triplet<double>> pd, pf;
  Eigen::Index col = 0;
  for (int i = 1; i <= mid; ++i) {
    for (int c = 0; c < 6; ++c) {
      const int sign = parity * kDisplacementParity[c];
      if (i == mid && sign < 0) continue;  // component vanishes on the mirror plane
      pd.emplace_back(6 * (i - 1) + c, col, 1.0);
      if (i != mid) pd.emplace_back(6 * (n - i - 1) + c, col, static_cast<double>(sign));
      s.d_node.push_back(i);
      ++col;
    }
  }
  s.expand_D = SparseMatrix(model.nD(), col);
  s.expand_D.setFromTriplets(pd.begin(), pd.end());
  col = 0;
  for (int i = 0; i <= mid; ++i) {
    for (int c = 0; c < 6; ++c) {
      const int sign = parity * kForceParity[c];
      if (i == mid && sign < 0) continue;
      pf.emplace_back(6 * i + c, col, 1.0);
      if (i != mid) pf.emplace_back(6 * (n - i) + c, col, static_cast<double>(sign));
      s.f_node.push_back(i);
      ++col;
    }
  }
  s.expand_F = SparseMatrix(model.nF(), col);
  s.expand_F.setFromTriplets(pf.begin(), pf.end());
  const SparseMatrix PDt = s.expand_D.transpose();
  const SparseMatrix PFt = s.expand_F.transpose();
  s.K_FF = PFt * model.K_FF * s.expand_F;
  s.K_FD = PFt * model.K_FD * s.expand_D;
  s.M = PDt * model.M * s.expand_D;
  s.C1 = PDt * model.C1 * s.expand_D;
  s.KD1 = PDt * model.KD1 * s.expand_D;
  s.KDD1 = PDt * model.KDD1 * s.expand_D;
  s.KDDg = PDt * model.KDDg * s.expand_D;
  for (SparseMatrix* A : {&s.K_FF, &s.K_FD, &s.M, &s.C1, &s.KD1, &s.KDD1, &s.KDDg}) {
    A->prune(0.0);  // cancelled couplings of the other class
    A->makeCompressed();
  }
  return s;
}

}  // namespace vawt::beam
