#include "core/quadrature.hpp"

#include <array>
#include <cmath>
#include <mutex>

#include "core/error.hpp"
#include "core/units.hpp"

namespace vawt::core {

namespace {
constexpr int kMaxPoints = 16;

GaussRule build_rule(int n) {
  GaussRule rule;
  rule.points.resize(static_cast<std::size_t>(n));
  rule.weights.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    // Chebyshev-like first guess, then Newton on the Legendre recurrence.
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = pk;
      }
      const double pn = (n == 1) ? x : p1;
      const double pnm1 = (n == 1) ? 1.0 : p0;
      dp = n * (x * pn - pnm1) / (x * x - 1.0);
      const double dx = pn / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const auto idx = static_cast<std::size_t>(n - 1 - i);
    rule.points[idx] = x;
    rule.weights[idx] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}
}  // namespace

const GaussRule& gauss_legendre(int n) {
  if (n < 1 || n > kMaxPoints) {
    throw InputError("quadrature points", std::to_string(n), "1 to 16");
  }
  static std::array<GaussRule, kMaxPoints + 1> rules;
  static std::once_flag once;
  std::call_once(once, [] {
    for (int k = 1; k <= kMaxPoints; ++k)
      rules[static_cast<std::size_t>(k)] = build_rule(k);
  });
  return rules[static_cast<std::size_t>(n)];
}

}  // namespace vawt::core
