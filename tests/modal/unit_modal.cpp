#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <complex>
#include <numeric>
#include <random>

#include "modal/detail/hungarian.hpp"
#include "modal/detail/skew_eigen.hpp"
#include "modal/eigen_solver.hpp"
#include "modal/resonance.hpp"
#include "test_util.hpp"

using namespace vawt;

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 6;
    const int m = n + trial % 3;
    Eigen::MatrixXd c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j)
        c(i, j) = u(rng);
    const auto a = modal::detail::min_cost_assignment(c);
    double cost = 0.0;
    std::vector<int> used;
    for (int i = 0; i < n; ++i) {
      cost += c(i, a[static_cast<std::size_t>(i)]);
      used.push_back(a[static_cast<std::size_t>(i)]);
    }
    std::sort(used.begin(), used.end());
    EXPECT_TRUE(std::adjacent_find(used.begin(), used.end()) == used.end());
    // brute force over injections
    std::vector<int> cols(static_cast<std::size_t>(m));
    std::iota(cols.begin(), cols.end(), 0);
    double best = 1e300;
    do {
      double s = 0.0;
      for (int i = 0; i < n; ++i)
        s += c(i, cols[static_cast<std::size_t>(i)]);
      best = std::min(best, s);
    } while (std::next_permutation(cols.begin(), cols.end()));
    EXPECT_NEAR(cost, best, 1e-12);
  }
}

TEST(Resonance, MarginsAndFlags) {
  // rotor 1 Hz, two blades: a 2.05 Hz mode is 2.5 % from 2P (and from the blade-passing 2P)
  const auto rows = modal::resonance_table({2.05, 3.5, 7.0}, 1.0, 2, 6, 10.0);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].nearest_n, 2);
  EXPECT_NEAR(rows[0].margin_percent, 2.5, 1e-12);
  EXPECT_EQ(rows[0].nearest_bp_n, 2);
  EXPECT_TRUE(rows[0].flagged);
  // 3.5 Hz: 16.7 % from 3P, 12.5 % from 4P (margins are relative to the harmonic)
  EXPECT_NEAR(rows[1].margin_percent, 12.5, 1e-12);
  EXPECT_EQ(rows[1].nearest_n, 4);
  EXPECT_FALSE(rows[1].flagged);
  EXPECT_EQ(rows[2].nearest_n, 6);
  EXPECT_NEAR(rows[2].margin_percent, 100.0 / 6.0, 1e-12);
  EXPECT_EQ(rows[2].nearest_bp_n, 8);  // 7 Hz against 2, 4, 6, 8 ... P: 6P and 8P tie; 1/8 < 1/6
  EXPECT_NEAR(rows[2].bp_margin_percent, 12.5, 1e-12);
}

TEST(NormalizeShape, LargestTranslationBecomesOneAndRotationsAreIgnored) {
  // Two nodes (u chi1 v chi2 w alpha each). The rotations chi1 and alpha are the largest entries
  // but only u, v, w count; of the translations w at node 1 is largest (|3 - 4i| = 5), and the
  // tie with u at node 0 (|-5| = 5, found first) keeps the first: the mirror images of a
  // symmetric mode have equal magnitudes, so the choice must not depend on round-off.
  using C = std::complex<double>;
  Eigen::VectorXcd x(12);
  x << C(-5, 0), C(40, 0), C(1, 1), C(0, 0), C(2, 0), C(0, 90),   // node 0
      C(0.5, 0), C(0, 0), C(0, -2), C(0, 0), C(3, -4), C(70, 0);  // node 1
  const Eigen::VectorXcd y0 = x;
  modal::normalize_shape(x);
  // divided by x(0) = -5 exactly: every entry is the original over -5 (exact in binary here)
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x(i), y0(i) / C(-5, 0)) << "entry " << i;
  }
  EXPECT_EQ(x(0), C(1, 0));
  // with the tie broken the other way (u smaller), w at node 1 is the reference: phase 0 there
  x = y0;
  x(0) = C(-4.9, 0);
  modal::normalize_shape(x);
  EXPECT_NEAR(std::abs(x(10) - C(1, 0)), 0.0, 1e-15);  // round-off of one complex division
  for (const int i : {0, 2, 4, 6, 8, 10})
    EXPECT_LE(std::abs(x(i)), 1.0 + 1e-15);
}

// detail::SkewEigen (the continuation's projected problem): the eigenvalues of i H for a real
// skew-symmetric H equal those of Eigen's complex Hermitian solver, come in pairs +-mu, and each
// vector satisfies i H z = mu z with |z| = 1, on a random H (even order), an odd order (an exact
// zero eigenvalue), a block-diagonal H (exact zeros in the tridiagonal: the reflections' skipped
// branches) and a repeated pair (+-w three times). Tolerance 1e-12 |H|: backward-stable
// reductions of order 36 or less.
TEST(SkewEigen, EqualsTheComplexHermitianSolver) {
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  auto random_skew = [&](Eigen::Index n) {
    Eigen::MatrixXd a(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        a(i, j) = nd(rng);
    return Eigen::MatrixXd(a - a.transpose());
  };
  std::vector<Eigen::MatrixXd> cases{random_skew(36), random_skew(7)};
  Eigen::MatrixXd blocks = Eigen::MatrixXd::Zero(10, 10);
  blocks.topLeftCorner(4, 4) = random_skew(4);
  blocks.bottomRightCorner(6, 6) = random_skew(6);
  cases.push_back(blocks);
  Eigen::MatrixXd pairs = Eigen::MatrixXd::Zero(6, 6);
  for (int k = 0; k < 3; ++k) {
    pairs(2 * k, 2 * k + 1) = 2.5;
    pairs(2 * k + 1, 2 * k) = -2.5;
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(random_skew(6) + Eigen::MatrixXd::Identity(6, 6));
  const Eigen::MatrixXd Q = qr.householderQ();
  cases.push_back(Q * pairs * Q.transpose());
  for (const Eigen::MatrixXd& H : cases) {
    const Eigen::Index n = H.rows();
    const double scale = H.norm();
    const modal::detail::SkewEigen es(H);
    ASSERT_TRUE(es.ok()) << n;
    const Eigen::MatrixXcd iH = std::complex<double>(0.0, 1.0) * H.cast<std::complex<double>>();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> ref(iH);
    for (Eigen::Index q = 0; q < n; ++q) {
      const double mu = es.values()(q);
      EXPECT_NEAR(mu, ref.eigenvalues()(q), 1e-12 * scale) << n << " " << q;
      EXPECT_NEAR(mu, -es.values()(n - 1 - q), 1e-12 * scale) << n << " " << q;
      const Eigen::VectorXcd z = es.vector(q);
      EXPECT_NEAR(z.norm(), 1.0, 1e-12) << n << " " << q;
      EXPECT_LT((iH * z - mu * z).norm(), 1e-12 * scale) << n << " " << q;
    }
  }
}
