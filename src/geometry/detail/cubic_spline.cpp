#include "geometry/detail/cubic_spline.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace vawt::geometry::detail {

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  const auto n = static_cast<Eigen::Index>(x_.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  auto h = [&](Eigen::Index i) {
    return x_[static_cast<std::size_t>(i + 1)] - x_[static_cast<std::size_t>(i)];
  };
  auto yv = [&](Eigen::Index i) { return y_[static_cast<std::size_t>(i)]; };
  for (Eigen::Index i = 1; i + 1 < n; ++i) {
    A(i, i - 1) = h(i - 1);
    A(i, i) = 2.0 * (h(i - 1) + h(i));
    A(i, i + 1) = h(i);
    rhs(i) = 6.0 * ((yv(i + 1) - yv(i)) / h(i) - (yv(i) - yv(i - 1)) / h(i - 1));
  }
  // Not-a-knot: the third derivative is continuous across the second and the second-last knots.
  A(0, 0) = h(1);
  A(0, 1) = -(h(0) + h(1));
  A(0, 2) = h(0);
  A(n - 1, n - 3) = h(n - 2);
  A(n - 1, n - 2) = -(h(n - 3) + h(n - 2));
  A(n - 1, n - 1) = h(n - 3);
  const Eigen::VectorXd m = A.partialPivLu().solve(rhs);
  m_.assign(m.data(), m.data() + n);
}

CubicSpline::Value CubicSpline::eval(double x) const {
  const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
  const auto i = static_cast<std::size_t>(it - x_.begin()) - 1;
  const double h = x_[i + 1] - x_[i];
  const double t = x - x_[i];
  const double slope = (y_[i + 1] - y_[i]) / h - h * (2.0 * m_[i] + m_[i + 1]) / 6.0;
  const double d3 = (m_[i + 1] - m_[i]) / h;
  Value v;
  v.y = y_[i] + t * (slope + t * (0.5 * m_[i] + t * d3 / 6.0));
  v.dy = slope + t * (m_[i] + 0.5 * t * d3);
  v.d2y = m_[i] + t * d3;
  return v;
}

}  // namespace vawt::geometry::detail
