#include "aero/circulation.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace vawt::aero {

namespace {

struct Attempt {
  Eigen::VectorXd gamma, G, R;  ///< the final iterate, G there, R = gamma - G
  int iterations = 1;
  bool converged = false, admissible = true;
  double residual = 0.0;  ///< max |R| / max(max |G|, 1e-300)
};

double relative(const Eigen::VectorXd& R, const Eigen::VectorXd& G) {
  return R.cwiseAbs().maxCoeff() / std::max(G.cwiseAbs().maxCoeff(), 1e-300);
}

/// Newton with step halving from gamma0; trial iterates outside the bounds are halved, and the
/// iteration stops at the last admissible iterate when no admissible step remains.
Attempt newton(const Eigen::VectorXd& gamma0, const std::vector<Eigen::Matrix3Xd>& A,
               const CirculationMap& G_of, int max_iterations, double tolerance,
               const CirculationBounds& admissible) {
  const Eigen::Index nel = gamma0.size();
  std::vector<Eigen::RowVector3d> dG_du(static_cast<std::size_t>(nel));
  auto ok = [&](const Eigen::VectorXd& g, const Eigen::VectorXd& Gg) {
    return !admissible || admissible(g, Gg);
  };
  Attempt a;
  a.gamma = gamma0;
  a.G = G_of(a.gamma, &dG_du);
  a.R = a.gamma - a.G;
  auto converged = [&] {
    return a.R.cwiseAbs().maxCoeff() <= tolerance * std::max(a.G.cwiseAbs().maxCoeff(), 1e-300);
  };
  for (int it = 0; it < max_iterations; ++it) {
    if (converged()) break;
    Eigen::MatrixXd J = Eigen::MatrixXd::Identity(nel, nel);
    for (Eigen::Index k = 0; k < nel; ++k)
      J.row(k) -= dG_du[static_cast<std::size_t>(k)] * A[static_cast<std::size_t>(k)];
    const Eigen::VectorXd delta = J.partialPivLu().solve(-a.R);
    double lambda = 1.0;
    Eigen::VectorXd trial, Gt, Rt;
    bool trial_ok = false;
    for (int ls = 0; ls < 8; ++ls, lambda *= 0.5) {
      trial = a.gamma + lambda * delta;
      Gt = G_of(trial, &dG_du);
      Rt = trial - Gt;
      trial_ok = ok(trial, Gt);
      if (trial_ok && Rt.cwiseAbs().maxCoeff() < a.R.cwiseAbs().maxCoeff()) break;
    }
    if (!trial_ok) {
      // no admissible step: stay at the last admissible iterate (G evaluated there again, so that
      // the map's side effects belong to it)
      a.G = G_of(a.gamma, &dG_du);
      a.R = a.gamma - a.G;
      break;
    }
    // the last trial is taken even when no halving reduced max |R| (a short step onward)
    a.gamma = trial;
    a.G = Gt;
    a.R = Rt;
    a.iterations = it + 2;
  }
  a.converged = converged();
  a.residual = relative(a.R, a.G);
  a.admissible = ok(a.gamma, a.G);
  return a;
}

}  // namespace

CirculationSolution solve_circulation(const Eigen::VectorXd& gamma0,
                                      const std::vector<Eigen::Matrix3Xd>& A,
                                      const CirculationMap& G_of, int max_iterations,
                                      double tolerance, const CirculationBounds& admissible) {
  Attempt a = newton(gamma0, A, G_of, max_iterations, tolerance, admissible);
  bool restarted = false;
  if (admissible && !(a.converged && a.admissible)) {
    // From the lagged value G(gamma0) (one explicit pass from the start): inside the physical
    // region whenever the start's flow was.
    Eigen::VectorXd lagged = G_of(gamma0, nullptr);
    Attempt b = newton(lagged, A, G_of, max_iterations, tolerance, admissible);
    const bool b_better = (b.admissible && !a.admissible) ||
                          (b.admissible == a.admissible && b.residual < a.residual);
    if (b_better) {
      b.iterations += a.iterations;
      a = std::move(b);
      restarted = true;
    } else {
      G_of(a.gamma, nullptr);  // the side effects back at the returned iterate
      a.iterations += b.iterations;
    }
  }
  CirculationSolution out;
  out.gamma = a.G;
  out.iterations = a.iterations;
  out.converged = a.converged;
  out.residual = a.residual;
  out.admissible = a.admissible;
  out.restarted = restarted;
  return out;
}

}  // namespace vawt::aero
