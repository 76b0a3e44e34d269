// The near-wake circulation solve on a problem with two roots (aero/circulation.hpp, physical
// bounds): a single element whose bound ring induces a velocity A Gamma strong enough that the
// closure Gamma = CL(alpha) C |UR| / 2 has a second root at a large Gamma, alpha beyond -90 deg and
// a relative speed five times the kinematic one (the kind of root a hub element fell into in the
// VDART3 case at 10 elements: 764 m/s, alpha -141 deg). Newton from a start in that root's basin
// ends there; with the bounds on |UR| it must return the physical root.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "aero/airfoil.hpp"
#include "aero/circulation.hpp"
#include "aero/element.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

/// CL = pi sin(2 alpha), no drag, every degree: the thin-airfoil slope 2 pi at zero lift, turning
/// over like a flat plate beyond 45 deg, so that CL > 0 again near alpha = -140 deg (the
/// non-monotonic closure the second root needs). One Reynolds number (1e6).
aero::AirfoilTable flat_plate_like_table() {
  aero::AirfoilTable::Block blk;
  blk.reynolds = 1e6;
  for (int d = -180; d <= 180; ++d) {
    const double a = core::deg_to_rad(d);
    blk.alpha.push_back(a);
    blk.cl.push_back(core::pi * std::sin(2.0 * a));
    blk.cd.push_back(0.0);
    blk.cm.push_back(0.0);
  }
  return aero::AirfoilTable("pi sin(2 alpha)", {blk});
}

struct TwoRootProblem {
  aero::AeroParams p;
  aero::AirfoilTable table = flat_plate_like_table();
  aero::ElementKinematics k;
  std::vector<Eigen::Matrix3Xd> A{Eigen::Matrix3Xd::Zero(3, 1)};
  double V = 10.0;  ///< kinematic speed [m/s]

  TwoRootProblem() {
    p.chord = 0.135;
    p.fixed_reynolds = true;
    p.reynolds = 1e6;
    const double beta = 0.1;  // geometric angle of attack [rad]
    k.c_in = Eigen::Vector3d(1.0, 0.0, 0.0);
    k.n_in = Eigen::Vector3d(0.0, 0.0, 1.0);
    k.u_kin_in = V * Eigen::Vector3d(std::cos(beta), 0.0, -std::sin(beta));
    // the ring's self-influence, 5.5 /m at 141 deg from c: downwash (alpha falls as Gamma grows)
    const double a = core::deg_to_rad(141.0);
    A[0].col(0) = 5.5 * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
  }
  aero::ElementFlow flow(double g) const { return aero::element_flow(k, A[0].col(0) * g, p); }
  double G(double g) const {
    const aero::ElementFlow f = flow(g);
    return aero::bound_circulation(table.at(f.alpha, f.re).cl, p.chord, f.ur);
  }
  aero::CirculationMap map() const {
    return [this](const Eigen::VectorXd& g, std::vector<Eigen::RowVector3d>* d) {
      const aero::ElementFlow f = flow(g(0));
      const double cl = table.at(f.alpha, f.re).cl;
      if (d) (*d)[0] = aero::circulation_gradient(k, f, cl, table, p.chord);
      return Eigen::VectorXd::Constant(1, aero::bound_circulation(cl, p.chord, f.ur));
    };
  }
  /// The root of Gamma - G(Gamma) in [lo, hi] by bisection (the residual changes sign there).
  double root(double lo, double hi) const {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      ((lo - G(lo)) * (mid - G(mid)) <= 0.0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

}  // namespace

TEST(CirculationBounds, TheBoundedSolveReturnsThePhysicalOfTwoRoots) {
  const TwoRootProblem pr;
  // The residual Gamma - G(Gamma) changes sign twice on [-1, 20] (scanned in steps of 0.01):
  // a physical root near Gamma = 0.17 m^2/s and a second one near 10.3 m^2/s.
  std::vector<double> sign_changes;
  for (double g = -1.0; g < 20.0; g += 0.01) {
    if ((g - pr.G(g)) * (g + 0.01 - pr.G(g + 0.01)) <= 0.0) sign_changes.push_back(g);
  }
  ASSERT_EQ(sign_changes.size(), 2U);
  const double physical = pr.root(sign_changes[0], sign_changes[0] + 0.01);
  const double other = pr.root(sign_changes[1], sign_changes[1] + 0.01);
  // the physical root sees about the kinematic speed at a small positive alpha; the other one
  // nearly five times it, alpha beyond -90 deg
  EXPECT_LT(pr.flow(physical).ur, 1.1 * pr.V);
  EXPECT_GT(pr.flow(physical).alpha, 0.0);
  EXPECT_GT(pr.flow(other).ur, 4.0 * pr.V);
  EXPECT_LT(pr.flow(other).alpha, -core::pi / 2);

  // Newton from Gamma = 2 (in the second root's basin) without bounds: it ends there.
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(1, 2.0);
  const aero::CirculationSolution unbounded =
      aero::solve_circulation(start, pr.A, pr.map(), 20, 1e-10);
  ASSERT_TRUE(unbounded.converged);
  // 1e-8: the solve's tolerance (1e-10 relative) with margin for the bisection's own round-off
  EXPECT_REL_NEAR(unbounded.gamma(0), other, 1e-8, "Newton converges on the non-physical root");

  // With the model's speed bound |UR| <= 3 V: the solve keeps out of that root and, from the
  // restart at the lagged value G(2) = -0.58 m^2/s, converges on the physical root.
  const aero::CirculationBounds bounds = [&](const Eigen::VectorXd& g, const Eigen::VectorXd&) {
    return (pr.k.u_kin_in + pr.A[0] * g).norm() <= 3.0 * pr.V;
  };
  const aero::CirculationSolution s =
      aero::solve_circulation(start, pr.A, pr.map(), 20, 1e-10, bounds);
  EXPECT_TRUE(s.admissible);
  EXPECT_TRUE(s.converged);
  EXPECT_TRUE(s.restarted);
  EXPECT_LE(s.residual, 1e-10);
  EXPECT_REL_NEAR(s.gamma(0), physical, 1e-8, "the bounded solve returns the physical root");
}

TEST(CirculationBounds, AStartInThePhysicalBasinNeedsNoRestart) {
  // From the previous step's physical value the bounded solve is plain Newton: same iterate
  // count and the same bits as without bounds (the bounds never bind).
  const TwoRootProblem pr;
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(1, 0.15);
  const aero::CirculationBounds bounds = [&](const Eigen::VectorXd& g, const Eigen::VectorXd&) {
    return (pr.k.u_kin_in + pr.A[0] * g).norm() <= 3.0 * pr.V;
  };
  const aero::CirculationSolution a = aero::solve_circulation(start, pr.A, pr.map(), 20, 1e-10);
  const aero::CirculationSolution b =
      aero::solve_circulation(start, pr.A, pr.map(), 20, 1e-10, bounds);
  EXPECT_TRUE(b.converged && b.admissible && !b.restarted);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.gamma(0), b.gamma(0));
}

TEST(CirculationBounds, NoAdmissibleRootIsReported) {
  // A bound no root meets (|UR| <= 0.5 V): the solve says so, and the caller falls back.
  const TwoRootProblem pr;
  const aero::CirculationBounds bounds = [&](const Eigen::VectorXd& g, const Eigen::VectorXd&) {
    return (pr.k.u_kin_in + pr.A[0] * g).norm() <= 0.5 * pr.V;
  };
  const aero::CirculationSolution s =
      aero::solve_circulation(Eigen::VectorXd::Constant(1, 2.0), pr.A, pr.map(), 20, 1e-10, bounds);
  EXPECT_FALSE(s.admissible && s.converged);
}
