#include "geometry/detail/parametric_path.hpp"

#include <algorithm>
#include <cmath>

#include "core/quadrature.hpp"

namespace vawt::geometry::detail {

namespace {
constexpr int kGaussPoints = 10;
}

double ParametricPath::speed(double p) const {
  const CurveSample c = eval(p);
  return std::hypot(c.dr, c.dz);
}

double ParametricPath::arc_from(std::size_t k, double p) const {
  const auto& rule = core::gauss_legendre(kGaussPoints);
  const double a = p_[k];
  const double half = 0.5 * (p - a);
  double sum = 0.0;
  for (std::size_t q = 0; q < rule.points.size(); ++q) {
    sum += rule.weights[q] * speed(a + half * (1.0 + rule.points[q]));
  }
  return s_[k] + half * sum;
}

void ParametricPath::build_table(double p_begin, double p_end, int intervals) {
  p_.resize(static_cast<std::size_t>(intervals) + 1);
  s_.assign(p_.size(), 0.0);
  for (std::size_t k = 0; k < p_.size(); ++k) {
    p_[k] = p_begin + (p_end - p_begin) * static_cast<double>(k) / intervals;
  }
  for (std::size_t k = 0; k + 1 < p_.size(); ++k)
    s_[k + 1] = arc_from(k, p_[k + 1]);
}

PathPoint ParametricPath::at(double s) const {
  s = std::clamp(s, 0.0, s_.back());
  auto it = std::upper_bound(s_.begin() + 1, s_.end() - 1, s);
  const auto k = static_cast<std::size_t>(it - s_.begin()) - 1;
  // Newton on s(p) - s = 0 starting from linear interpolation in the table.
  const double frac = (s - s_[k]) / (s_[k + 1] - s_[k]);
  double p = p_[k] + frac * (p_[k + 1] - p_[k]);
  for (int iter = 0; iter < 20; ++iter) {
    const double ds = speed(p);
    const double dp = (arc_from(k, p) - s) / ds;
    p = std::clamp(p - dp, p_[k], p_[k + 1]);
    if (std::abs(dp) < 1e-15 * (1.0 + std::abs(p))) break;
  }
  const CurveSample c = eval(p);
  PathPoint pt;
  pt.s = s;
  pt.r = c.r;
  pt.z = c.z;
  pt.phi = c.phi;
  pt.kappa = c.dphi / std::hypot(c.dr, c.dz);
  return pt;
}

}  // namespace vawt::geometry::detail
