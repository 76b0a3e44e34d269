#pragma once
/// \file
/// Gauss-Legendre rules on [-1, 1], exact for polynomials of degree 2n-1.
///
/// Usage:
///   const auto& rule = vawt::core::gauss_legendre(3);
///   for (std::size_t q = 0; q < rule.points.size(); ++q) sum += rule.weights[q] *
///   f(rule.points[q]);
#include <vector>

namespace vawt::core {

struct GaussRule {
  std::vector<double> points;   ///< abscissae on [-1, 1], ascending, size n
  std::vector<double> weights;  ///< weights, sum to 2, size n
};

/// The n-point rule, 1 <= n <= 16 (computed once by Newton on P_n and cached).
const GaussRule& gauss_legendre(int n);

}  // namespace vawt::core
