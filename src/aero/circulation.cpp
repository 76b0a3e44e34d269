#include "aero/circulation.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace vawt::aero {

CirculationSolution solve_circulation(const Eigen::VectorXd& gamma0,
                                      const std::vector<Eigen::Matrix3Xd>& A,
                                      const CirculationMap& G_of, int max_iterations,
                                      double tolerance) {
  const Eigen::Index nel = gamma0.size();
  std::vector<Eigen::RowVector3d> dG_du(static_cast<std::size_t>(nel));
  CirculationSolution out;
  Eigen::VectorXd gamma = gamma0;
  Eigen::VectorXd G = G_of(gamma, &dG_du);
  Eigen::VectorXd R = gamma - G;
  auto converged = [&] {
    const double scale = std::max(G.cwiseAbs().maxCoeff(), 1e-300);
    return R.cwiseAbs().maxCoeff() <= tolerance * scale;
  };
  for (int it = 0; it < max_iterations; ++it) {
    if (converged()) break;
    Eigen::MatrixXd J = Eigen::MatrixXd::Identity(nel, nel);
    for (Eigen::Index k = 0; k < nel; ++k)
      J.row(k) -= dG_du[static_cast<std::size_t>(k)] * A[static_cast<std::size_t>(k)];
    const Eigen::VectorXd delta = J.partialPivLu().solve(-R);
    double lambda = 1.0;
    Eigen::VectorXd trial, Gt, Rt;
    for (int ls = 0; ls < 8; ++ls, lambda *= 0.5) {
      trial = gamma + lambda * delta;
      Gt = G_of(trial, &dG_du);
      Rt = trial - Gt;
      if (Rt.cwiseAbs().maxCoeff() < R.cwiseAbs().maxCoeff()) break;
    }
    gamma = trial;
    G = Gt;
    R = Rt;
    out.iterations = it + 2;
  }
  out.converged = converged();
  out.gamma = G;
  return out;
}

}  // namespace vawt::aero
