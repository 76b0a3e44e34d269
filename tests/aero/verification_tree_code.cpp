// The tree code (aero/tree_code.hpp) against the direct sum (aero/biot_savart.hpp): random
// segment clouds and real wakes, exactness at theta = 0, its error bound, thread-count
// independence, and the free-vortex model's CP and loads with the tree against the direct sum.
// Also the far-wake management (aero/wake_management.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "aero/tree_code.hpp"
#include "aero/vortex_model.hpp"
#include "aero/wake_management.hpp"
#include "aero_cases.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

using namespace vawt;
using Eigen::Vector3d;

namespace {

struct Cloud {
  aero::FilamentSet f;
  std::vector<double> x, y, z;
};

/// Segments of length up to 0.5 m in a 20 m cube, cores 0.03 m, targets in the same cube.
Cloud random_cloud(std::size_t nf, std::size_t nt, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  Cloud c;
  for (std::size_t k = 0; k < nf; ++k) {
    const Vector3d a(u(rng), u(rng), u(rng));
    c.f.add(a, a + 0.025 * Vector3d(u(rng), u(rng), u(rng)), u(rng), 0.03);
  }
  for (std::size_t i = 0; i < nt; ++i) {
    c.x.push_back(u(rng));
    c.y.push_back(u(rng));
    c.z.push_back(u(rng));
  }
  return c;
}

Eigen::Matrix3Xd sum(const aero::FarField& far, const std::vector<double>& x,
                     const std::vector<double>& y, const std::vector<double>& z, int threads) {
  Eigen::Matrix3Xd u = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(x.size()));
  far.add_velocities(x.data(), y.data(), z.data(), x.size(), u, threads);
  return u;
}

/// Largest error over the targets relative to the largest velocity.
double max_rel(const Eigen::Matrix3Xd& u, const Eigen::Matrix3Xd& ref) {
  return (u - ref).colwise().norm().maxCoeff() / ref.colwise().norm().maxCoeff();
}

/// A model's wake: the far field's filaments (a direct sum) and the wake's nodes.
Cloud cloud_of(const aero::VortexModel& m) {
  Cloud c;
  c.f = dynamic_cast<const aero::DirectSum&>(m.far_field()).filaments();
  for (const auto& b : m.state().blades) {
    for (const auto& r : b.rows) {
      for (const Vector3d& q : r.x_in) {
        c.x.push_back(q.x());
        c.y.push_back(q.y());
        c.z.push_back(q.z());
      }
    }
  }
  return c;
}

/// A VDART3 wake after `steps` steps (direct sum), as the far field's filaments and its nodes.
Cloud vdart3_wake(int steps) {
  aero::AeroParams p = test::vdart3(false);
  p.wake_sum = aero::WakeSum::kDirect;
  aero::VortexModel m(p, test::vdart3_op(36));
  for (int n = 0; n < steps; ++n)
    m.step();
  return cloud_of(m);
}

}  // namespace

TEST(TreeCode, ExactAtThetaZero) {
  const Cloud c = random_cloud(3000, 500, 7);
  aero::DirectSum direct;
  direct.build(c.f);
  const Eigen::Matrix3Xd ref = sum(direct, c.x, c.y, c.z, 2);
  for (int order : {0, 1, 2}) {
    aero::TreeSum tree({0.0, order, 24, 32});
    tree.build(c.f);
    // theta = 0 opens every cell: the direct sum over the leaves in tree order, the same kernel;
    // 3000 terms of mixed sign in another order: round-off ~ 3000 * 1e-16 of the largest term
    EXPECT_LT(max_rel(sum(tree, c.x, c.y, c.z, 2), ref), 1e-12) << "order " << order;
    EXPECT_EQ(tree.stats().expansions, 0.0);
  }
}

// Long segments are cut into pieces for the tree (TreeOptions::split): the regularized kernel
// of a straight segment is the sum of its pieces' (the Vatistas factor depends on the distance
// to the line alone), so at theta = 0 the split tree is the direct sum to round-off, targets on
// the segments' lines and inside their cores included.
TEST(TreeCode, SplitIntoPiecesIsExact) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-10.0, 10.0), w(0.0, 1.0);
  aero::FilamentSet f;
  std::vector<double> x, y, z;
  for (int k = 0; k < 400; ++k) {
    const Vector3d a(u(rng), u(rng), u(rng));
    const Vector3d e = Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double len = 0.05 * std::pow(400.0, w(rng));  // 0.05 to 20 m, log-uniform
    const double rc = 0.03 + 0.3 * w(rng);
    f.add(a, a + len * e, u(rng), rc);
    // a target on the segment, one on its line beyond the end, one half a core off the line
    const Vector3d n = e.unitOrthogonal();
    for (const Vector3d& q : {Vector3d(a + 0.3 * len * e), Vector3d(a + 1.2 * len * e),
                              Vector3d(a + 0.7 * len * e + 0.5 * rc * n)}) {
      x.push_back(q.x());
      y.push_back(q.y());
      z.push_back(q.z());
    }
  }
  aero::DirectSum direct;
  direct.build(f);
  const Eigen::Matrix3Xd ref = sum(direct, x, y, z, 2);
  for (double split : {0.5, 2.0}) {
    aero::TreeOptions o;
    o.theta = 0.0;
    o.split = split;
    aero::TreeSum tree(o);
    tree.build(f);
    EXPECT_GT(tree.pieces(), f.size()) << split;  // some segments were cut
    EXPECT_EQ(tree.size(), f.size());
    // a few thousand terms of mixed sign, and pieces of a segment summed apart: round-off
    EXPECT_LT(max_rel(sum(tree, x, y, z, 2), ref), 1e-12) << "split " << split;
  }
}

TEST(TreeCode, ErrorFallsWithThetaAndStaysBelowTheBound) {
  const Cloud c = random_cloud(20000, 2000, 3);
  aero::DirectSum direct;
  direct.build(c.f);
  const Eigen::Matrix3Xd ref = sum(direct, c.x, c.y, c.z, 2);
  std::printf("random cloud, 20 000 segments x 2000 targets: max |du| / max |u|\n");
  std::printf("theta   order 0    order 1    order 2    (work / direct, order 1)\n");
  double prev[3] = {1e300, 1e300, 1e300};
  for (double theta : {0.8, 0.6, 0.5, 0.4, 0.3, 0.2}) {
    std::printf("%.2f ", theta);
    double work = 0.0;
    for (int order : {0, 1, 2}) {
      aero::TreeSum tree({theta, order, 24, 32});
      tree.build(c.f);
      const Eigen::Matrix3Xd u = sum(tree, c.x, c.y, c.z, 2);
      const double e = max_rel(u, ref);
      std::printf("  %.2e", e);
      // the error falls as theta falls (each order separately)
      EXPECT_LT(e, prev[order]) << "theta " << theta << " order " << order;
      prev[order] = e;
      // and stays under the a-priori bound at every target (Salmon and Warren 1994 + core term)
      const std::vector<double> bound = tree.error_bound(c.x.data(), c.y.data(), c.z.data(), 2000);
      for (std::size_t i = 0; i < 2000; ++i) {
        const auto col = static_cast<Eigen::Index>(i);
        ASSERT_LE((u.col(col) - ref.col(col)).norm(), bound[i] * (1 + 1e-9) + 1e-13)
            << "theta " << theta << " order " << order << " target " << i;
      }
      if (order == 1) work = tree.stats().pairs + tree.stats().expansions;
    }
    std::printf("   %.3f\n", work / (20000.0 * 2000.0));
  }
  // TreeOptions' default theta and order (0.5, 2): below 1e-3 of the largest velocity on this
  // cloud; the model's default at the wake nodes (AeroParams::wake_theta 0.85): below 1e-2
  aero::TreeSum tree;
  tree.build(c.f);
  EXPECT_LT(max_rel(sum(tree, c.x, c.y, c.z, 2), ref), 1e-3);
  aero::TreeOptions o;
  o.theta = aero::AeroParams{}.wake_theta;
  aero::TreeSum model_default(o);
  model_default.build(c.f);
  const double e_default = max_rel(sum(model_default, c.x, c.y, c.z, 2), ref);
  std::printf("the model's default (theta %.2f, leaves of %zu): %.2e\n", o.theta, o.leaf_size,
              e_default);
  EXPECT_LT(e_default, 1e-2);
}

TEST(TreeCode, ThreadCountIndependent) {
  const Cloud c = random_cloud(10000, 3000, 11);
  aero::TreeSum tree;
  tree.build(c.f);
  const Eigen::Matrix3Xd u1 = sum(tree, c.x, c.y, c.z, 1);
  const Eigen::Matrix3Xd u2 = sum(tree, c.x, c.y, c.z, 2);
  const Eigen::Matrix3Xd u3 = sum(tree, c.x, c.y, c.z, 3);
  EXPECT_EQ((u1 - u2).cwiseAbs().maxCoeff(), 0.0);  // bit for bit
  EXPECT_EQ((u1 - u3).cwiseAbs().maxCoeff(), 0.0);
}

// The load points' sum (FarField::add_velocities_accurate, TreeOptions::theta_accurate): 0 is
// the direct sum over the tree's pieces, to round-off, and independent of the thread count; the
// default 0.3 is well below the wake nodes' error at theta 0.8 (measured on this cloud: 1.0e-4
// and 3.6e-3 of the largest velocity).
TEST(TreeCode, AccurateSumAtTheLoadPoints) {
  const Cloud c = random_cloud(20000, 94, 5);
  aero::DirectSum direct;
  direct.build(c.f);
  const Eigen::Matrix3Xd ref = sum(direct, c.x, c.y, c.z, 2);
  auto accurate = [&](const aero::TreeSum& t, int threads) {
    Eigen::Matrix3Xd u = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(c.x.size()));
    t.add_velocities_accurate(c.x.data(), c.y.data(), c.z.data(), c.x.size(), u, threads);
    return u;
  };
  aero::TreeOptions o;
  o.theta = 0.8;
  o.theta_accurate = 0.0;
  aero::TreeSum exact(o);
  exact.build(c.f);
  const Eigen::Matrix3Xd u1 = accurate(exact, 1);
  // 20 000 terms of mixed sign in tree order: round-off ~ 1e-16 x terms of the largest term
  EXPECT_LT(max_rel(u1, ref), 1e-12);
  EXPECT_EQ((u1 - accurate(exact, 3)).cwiseAbs().maxCoeff(), 0.0);  // bit for bit
  EXPECT_EQ(exact.stats().expansions, 0.0);
  o.theta_accurate = 0.3;
  aero::TreeSum tree(o);
  tree.build(c.f);
  const double e_loads = max_rel(accurate(tree, 2), ref);
  const double e_wake = max_rel(sum(tree, c.x, c.y, c.z, 2), ref);
  std::printf("94 targets: theta_accurate 0.3 error %.2e, theta 0.8 error %.2e\n", e_loads, e_wake);
  EXPECT_GT(e_loads, 0.0);  // an approximation, not the exact path
  EXPECT_LT(e_loads, 1e-3);
  EXPECT_LT(e_loads, 0.1 * e_wake);
}

// The tree keeps its work buffers from build to build (TreeSum::Scratch, ThreadScratch): a tree
// rebuilt on a smaller set and then on the first again gives, bit for bit, what fresh trees give.
TEST(TreeCode, RebuildsReuseTheirBuffersExactly) {
  const Cloud a = random_cloud(12000, 700, 21), b = random_cloud(9000, 400, 22);
  auto fresh = [](const Cloud& c) {
    aero::TreeSum t;
    t.build(c.f);
    return sum(t, c.x, c.y, c.z, 2);
  };
  const Eigen::Matrix3Xd ua = fresh(a), ub = fresh(b);
  aero::TreeSum t;
  for (const Cloud* c : {&a, &b, &a}) {
    t.build(c->f);
    const Eigen::Matrix3Xd u = sum(t, c->x, c->y, c->z, 2);
    EXPECT_EQ((u - (c == &a ? ua : ub)).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(TreeCode, RealWake) {
  // VDART3, 36 steps per revolution, 6 revolutions: 2 x 217 rows of 6 nodes
  const Cloud c = vdart3_wake(216);
  aero::DirectSum direct;
  direct.build(c.f);
  const Eigen::Matrix3Xd ref = sum(direct, c.x, c.y, c.z, 2);
  std::printf("VDART3 wake, %zu filaments x %zu nodes, order %d: max |du| / max |u|\n", c.f.size(),
              c.x.size(), aero::TreeOptions{}.order);
  double prev = 1e300;
  for (double theta : {0.85, 0.8, 0.6, 0.5, 0.4, 0.3, 0.2, 0.0}) {
    aero::TreeOptions o;  // the default order and criterion
    o.theta = theta;
    aero::TreeSum tree(o);
    tree.build(c.f);
    const Eigen::Matrix3Xd u = sum(tree, c.x, c.y, c.z, 2);
    const double e = max_rel(u, ref);
    // the stated bound (tree_code.hpp) at every node of the real wake
    const std::vector<double> bound =
        tree.error_bound(c.x.data(), c.y.data(), c.z.data(), c.x.size());
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      const auto col = static_cast<Eigen::Index>(i);
      ASSERT_LE((u.col(col) - ref.col(col)).norm(), bound[i] * (1 + 1e-9) + 1e-13)
          << "theta " << theta << " node " << i;
    }
    std::printf("  theta %.2f: %.2e, work / direct %.3f\n", theta, e,
                (tree.stats().pairs + tree.stats().expansions) /
                    (static_cast<double>(c.f.size()) * static_cast<double>(c.x.size())));
    EXPECT_LT(e, prev) << theta;
    prev = e;
    if (theta == 0.5) {
      EXPECT_LT(e, 1e-3);  // TreeOptions' default: its stated bound on a real wake (5.1e-4)
    }
    if (theta == aero::AeroParams{}.wake_theta) {
      EXPECT_LT(e, 1e-2);  // the model's default at the wake nodes: its stated bound (8.1e-3)
    }
  }
  EXPECT_LT(prev, 1e-12);  // theta 0: round-off
}

namespace {
/// The 17-m reference case's operating point: 50.6 rpm, TSR 4.36, 40 steps per revolution.
aero::OperatingPoint sandia17m_op(const aero::AeroParams& p) {
  const double omega = core::rpm_to_rad_s(50.6);
  return {omega, p.path->max_radius() * omega / 4.36, core::two_pi / (omega * 40)};
}

/// A 17-m wake at reduced size (12 elements, 40 steps per revolution) after `steps` steps (direct
/// sum), as the far field's filaments and its nodes.
Cloud sandia17m_wake(int steps) {
  aero::AeroParams p = test::sandia17m(12);
  p.wake_sum = aero::WakeSum::kDirect;
  aero::VortexModel m(p, sandia17m_op(p));
  for (int n = 0; n < steps; ++n)
    m.step();
  return cloud_of(m);
}
}  // namespace

// The strength criterion (TreeOptions::criterion, tree_code.hpp) against the geometric one on two
// real wakes. At the model's default theta (0.85): less work (pair and expansion evaluations), a
// largest error no larger, an rms error within 5 % (measured: work 0.86 and 0.92 of the geometric
// criterion's, largest error 0.53 and 0.86 of it, rms 0.90 and 0.92 of it), and the stated
// bounds (README): 1e-2 of the largest velocity on VDART3's wake, 2e-2 on the 17-m's. At the load
// points' theta (0.3) and TreeOptions' default (0.5) the figures are printed for BENCHMARKS.md.
TEST(TreeCode, StrengthCriterionTakesLessWorkForTheSameError) {
  for (int which = 0; which < 2; ++which) {
    const Cloud c = which == 0 ? vdart3_wake(216) : sandia17m_wake(200);
    const char* name = which == 0 ? "VDART3" : "17-m";
    aero::DirectSum direct;
    direct.build(c.f);
    const Eigen::Matrix3Xd ref = sum(direct, c.x, c.y, c.z, 2);
    const double n2 = static_cast<double>(c.f.size()) * static_cast<double>(c.x.size());
    for (double theta : {aero::AeroParams{}.wake_theta, 0.5, 0.3}) {
      double work[2], emax[2], erms[2];
      for (int crit = 0; crit < 2; ++crit) {
        aero::TreeOptions o;
        o.theta = theta;
        o.criterion =
            crit == 0 ? aero::OpeningCriterion::kGeometric : aero::OpeningCriterion::kStrength;
        aero::TreeSum tree(o);
        tree.build(c.f);
        const Eigen::Matrix3Xd u = sum(tree, c.x, c.y, c.z, 2);
        work[crit] = (tree.stats().pairs + tree.stats().expansions) / n2;
        emax[crit] = max_rel(u, ref);
        erms[crit] = (u - ref).norm() / ref.norm();
        std::printf(
            "%s wake, %s criterion, theta %.2f: max error %.2e, rms %.2e, work / direct "
            "%.3f\n",
            name, crit == 0 ? "geometric" : "strength", theta, emax[crit], erms[crit], work[crit]);
      }
      if (theta == aero::AeroParams{}.wake_theta) {
        EXPECT_LT(work[1], 0.95 * work[0]) << name;
        EXPECT_LE(emax[1], emax[0]) << name;
        EXPECT_LT(erms[1], 1.05 * erms[0]) << name;
        EXPECT_LT(emax[1], which == 0 ? 1e-2 : 2e-2) << name;
      }
    }
  }
}

// Near groups and local expansions (TreeOptions::near_group, local_size; tree_code.hpp): at theta
// 0 nothing is accepted, so both are the direct sum to round-off; on a real wake the local
// expansions' error falls with theta and stays near the plain tree's (the Taylor remainder of a
// cell accepted with rho + c rc + r_t < theta |X - Y| is of order theta^3, as the expansion's own
// truncation); the result does not depend on the thread count, bit for bit.
TEST(TreeCode, LocalExpansionsAndNearGroups) {
  const Cloud rc = random_cloud(3000, 700, 5);
  aero::DirectSum d0;
  d0.build(rc.f);
  const Eigen::Matrix3Xd r0 = sum(d0, rc.x, rc.y, rc.z, 2);
  for (std::size_t local : {std::size_t{0}, std::size_t{128}, std::size_t{512}}) {
    for (std::size_t ng : {std::size_t{0}, std::size_t{4}, std::size_t{8}}) {
      aero::TreeOptions o;
      o.theta = 0.0;
      o.local_size = local;
      o.near_group = ng;
      aero::TreeSum tree(o);
      tree.build(rc.f);
      EXPECT_LT(max_rel(sum(tree, rc.x, rc.y, rc.z, 2), r0), 1e-12)
          << "local " << local << " near group " << ng;  // round-off, as ExactAtThetaZero
      EXPECT_EQ(tree.stats().expansions, 0.0);
    }
  }
  const Cloud c = vdart3_wake(216);
  aero::DirectSum direct;
  direct.build(c.f);
  const Eigen::Matrix3Xd ref = sum(direct, c.x, c.y, c.z, 2);
  std::printf("VDART3 wake, %zu filaments x %zu nodes: max |du| / max |u|, plain / local 256\n",
              c.f.size(), c.x.size());
  double prev = 1e300;
  for (double theta : {0.8, 0.6, 0.5, 0.4, 0.3}) {
    aero::TreeOptions o;
    o.theta = theta;
    o.group_size = 8;  // cells of 8, 32, 128 targets: a small wake's local expansions
    aero::TreeSum plain(o);
    plain.build(c.f);
    o.local_size = 256;
    aero::TreeSum local(o);
    local.build(c.f);
    const double ep = max_rel(sum(plain, c.x, c.y, c.z, 2), ref);
    const Eigen::Matrix3Xd ul = sum(local, c.x, c.y, c.z, 2);
    const double el = max_rel(ul, ref);
    std::printf("  theta %.1f: %.2e / %.2e\n", theta, ep, el);
    EXPECT_LT(el, prev) << theta;
    prev = el;
    // the local expansions change the result (they are used) ...
    EXPECT_GT((ul - sum(plain, c.x, c.y, c.z, 2)).cwiseAbs().maxCoeff(), 0.0) << theta;
    // ... and stay within 3x the plain tree's error (theta^3 both; measured ratio 1.2-1.9)
    EXPECT_LT(el, 3.0 * ep) << theta;
    if (theta == 0.5) {
      // bit for bit on 1, 2, 3 threads
      EXPECT_EQ((ul - sum(local, c.x, c.y, c.z, 1)).cwiseAbs().maxCoeff(), 0.0);
      EXPECT_EQ((ul - sum(local, c.x, c.y, c.z, 3)).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

namespace {
struct RunRecord {
  std::vector<double> cp_rev;   ///< CP of each revolution [-]
  std::vector<double> cp_step;  ///< each step's power over q [-]
  std::vector<double> ft_eq;    ///< F_T of blade 1's equator element at each step of the last [N]
  std::vector<double> fn_eq;
  double scale_t = 0.0, scale_n = 0.0;  ///< max |F_T|, |F_N| there [N]
  std::vector<int> fallback_steps;      ///< steps that took the lagged near wake
};

RunRecord record(aero::AeroParams p, const aero::OperatingPoint& op, int steps_per_rev, int revs) {
  aero::VortexModel m(p, op);
  RunRecord r;
  r.fallback_steps.clear();
  const std::size_t eq = static_cast<std::size_t>(p.elements) / 2;
  const double q = 0.5 * p.air_density * m.swept_area() * std::pow(op.wind.reference_speed(), 3);
  for (int k = 0; k < revs; ++k) {
    double e = 0.0;
    for (int n = 0; n < steps_per_rev; ++n) {
      m.step();
      e += m.power();
      r.cp_step.push_back(m.power() / q);
      if (m.last_fallback()) r.fallback_steps.push_back(m.steps_done());
      if (k == revs - 1) {
        r.ft_eq.push_back(m.loads()[0][eq].ft);
        r.fn_eq.push_back(m.loads()[0][eq].fn);
        r.scale_t = std::max(r.scale_t, std::abs(r.ft_eq.back()));
        r.scale_n = std::max(r.scale_n, std::abs(r.fn_eq.back()));
      }
    }
    r.cp_rev.push_back(e / steps_per_rev / q);
  }
  return r;
}

void compare_tree_direct(const aero::AeroParams& p, const aero::OperatingPoint& op, int spr,
                         int revs, const char* name) {
  aero::AeroParams pd = p, pt = p;
  pd.wake_sum = aero::WakeSum::kDirect;
  pt.wake_sum = aero::WakeSum::kTree;  // default theta
  const RunRecord d = record(pd, op, spr, revs), t = record(pt, op, spr, revs);
  auto list = [](const std::vector<int>& v) {
    std::string o;
    for (int k : v)
      o += " " + std::to_string(k);
    return o;
  };
  std::printf("%s steps that fell back: direct%s, tree%s\n", name, list(d.fallback_steps).c_str(),
              list(t.fallback_steps).c_str());
  auto fell = [](const std::vector<int>& v, int step) {
    return std::find(v.begin(), v.end(), step) != v.end();
  };
  for (std::size_t k = 0; k < d.cp_rev.size(); ++k) {
    const double rel = std::abs(t.cp_rev[k] - d.cp_rev[k]) / std::abs(d.cp_rev[k]);
    // the same revolution's CP over the steps where both runs took the same branch of the
    // circulation solve (a step that fell back in one run only is the switch described above)
    double cd = 0.0, ct = 0.0;
    int switched = 0;
    for (int n = 0; n < spr; ++n) {
      const int step = static_cast<int>(k) * spr + n + 1;
      if (fell(d.fallback_steps, step) != fell(t.fallback_steps, step)) {
        ++switched;
        continue;
      }
      cd += d.cp_step[static_cast<std::size_t>(step - 1)];
      ct += t.cp_step[static_cast<std::size_t>(step - 1)];
    }
    const double rel_same = std::abs(ct - cd) / std::abs(cd);
    std::printf(
        "%s rev %zu: CP direct %.5f tree %.5f (%.2e); %d switched step(s), without them "
        "%.2e\n",
        name, k + 1, d.cp_rev[k], t.cp_rev[k], rel, switched, rel_same);
    // the acceptance: CP of every revolution within 0.5 % of the direct sum's (where a
    // step switched, over the others: the switch alone moves a revolution's CP by up to 0.4 %)
    EXPECT_LT(switched == 0 ? rel : rel_same, 5e-3) << name << " revolution " << k + 1;
    // and the whole revolution's within 0.5 % plus what the switched steps can move it by
    EXPECT_LT(rel, 5e-3 + 4e-3 * switched) << name << " revolution " << k + 1;
    EXPECT_LE(switched, 2) << name << " revolution " << k + 1;  // as the loads' below
  }
  // loads at the steps of the last revolution where neither run fell back (a fallback in one run
  // only is the switch described above, not the sum's error)
  double et = 0.0, en = 0.0;
  const int first = spr * (revs - 1) + 1;
  int left_out = 0;
  for (std::size_t n = 0; n < d.ft_eq.size(); ++n) {
    const int step = first + static_cast<int>(n);
    if (fell(d.fallback_steps, step) || fell(t.fallback_steps, step)) {
      ++left_out;
      continue;
    }
    et = std::max(et, std::abs(t.ft_eq[n] - d.ft_eq[n]));
    en = std::max(en, std::abs(t.fn_eq[n] - d.fn_eq[n]));
  }
  EXPECT_LE(left_out, 2) << name;  // the comparison covers nearly the whole revolution
  std::printf("%s equator loads, last revolution: max |dF_T| / max |F_T| %.2e, F_N %.2e\n", name,
              et / d.scale_t, en / d.scale_n);
  // blade loads at the equator within 1 % (of their largest magnitude over the revolution)
  EXPECT_LT(et / d.scale_t, 1e-2) << name;
  EXPECT_LT(en / d.scale_n, 1e-2) << name;
}
}  // namespace

// The circulation solve's fallback to the lagged near wake (aero/vortex_model.hpp) is a switch:
// a step that falls back in one run and not in the other changes that step's torque by up to 15 %
// whatever the cause (VDART3 at 36 steps per revolution, 5 elements, variable Re: a run with the
// tree at theta 0.25, 1e-5 from the direct sum's power before it, fell back at step 61 where the
// direct sum did not, and CP per revolution differed by 1 % from then on). The cases below are
// ones with few fallbacks; the steps where either run fell back are printed and left out of the
// load comparison; a revolution's CP is compared over the steps where both runs took the same
// branch (the whole revolution's within 0.5 % plus 0.4 % per switched step: 15 % of one step's
// torque in 40).
TEST(TreeCode, Vdart3CpAndLoadsMatchTheDirectSum) {
  // VDART3 as configs/vdart3.yaml (thesis §3.3: fixed Re 3e5, 5 elements, 40 steps per
  // revolution, 5 revolutions)
  compare_tree_direct(test::vdart3(true), test::vdart3_op(40), 40, 5, "VDART3");
}

TEST(TreeCode, Sandia17mCpAndLoadsMatchTheDirectSum) {
  // The 17-m reference run at reduced size: 12 elements, 40 steps per revolution, 4 revolutions
  // (the full size, 23 elements, 10 revolutions, is in scripts/bench-wake)
  aero::AeroParams p = test::sandia17m(12);
  compare_tree_direct(p, sandia17m_op(p), 40, 4, "17-m");
}

TEST(FarWake, DropKeepsKelvinAndBoundsTheWake) {
  aero::AeroParams p = test::vdart3(false);
  p.far_wake_diameters = 1.0;
  p.far_wake = aero::FarWake::kDrop;
  aero::VortexModel m(p, test::vdart3_op(36));
  std::size_t most = 0;
  for (int n = 0; n < 240; ++n) {
    m.step();
    // Kelvin: the dropped wake is whole rings, bound + shed stays zero per column (round-off
    // of sums of ~100 circulations of order 1)
    EXPECT_LT(m.circulation_residual(), 1e-12) << n;
    if (n >= 160) most = std::max(most, m.wake_nodes());
  }
  // VDART3's wake moves at somewhat less than U = 9 m/s: a row's mean reaches 2 m (1 diameter)
  // after ~0.3-0.4 s, ~80-100 steps of 2 pi / (45 * 36), so the rows kept stay well below the
  // 240 + 1 of the full wake: 150 per blade allows for rows that lag
  for (const auto& b : m.state().blades) {
    ASSERT_GT(b.rows.size(), 1u);
    double mean = 0.0;
    for (const Vector3d& x : b.rows.front().x_in)
      mean += x.x() / static_cast<double>(b.rows.front().x_in.size());
    EXPECT_LE(mean, 2.0);  // the oldest row kept is not far (wake_management.hpp)
  }
  EXPECT_LT(most, 2u * 6u * 150u);
}

TEST(FarWake, FrozenRowsMoveWithTheFreeStream) {
  aero::AeroParams p = test::vdart3(false);
  p.far_wake_diameters = 1.0;
  p.far_wake = aero::FarWake::kFreeze;
  const aero::OperatingPoint op = test::vdart3_op(36);
  aero::VortexModel m(p, op);
  for (int n = 0; n < 130; ++n)
    m.step();
  const aero::WakeState before = m.state();
  ASSERT_GT(before.blades[0].frozen, 0u);
  m.step();
  const aero::WakeState& after = m.state();
  for (std::size_t b = 0; b < before.blades.size(); ++b) {
    for (std::size_t k = 0; k < before.blades[b].frozen; ++k) {
      for (std::size_t j = 0; j < before.blades[b].rows[k].x_in.size(); ++j) {
        const Vector3d dx = after.blades[b].rows[k].x_in[j] - before.blades[b].rows[k].x_in[j];
        // exactly U dt along i (uniform wind), no induced motion
        EXPECT_NEAR(dx.x(), 9.0 * op.dt, 1e-12);
        EXPECT_EQ(dx.y(), 0.0);
        EXPECT_EQ(dx.z(), 0.0);
      }
    }
  }
}
