#pragma once
/// \file
/// Not-a-knot cubic spline y(x) through n >= 4 points with strictly ascending x: C2, exact for
/// cubics. Used for blade paths given as points.
#include <vector>

namespace vawt::geometry::detail {

class CubicSpline {
 public:
  CubicSpline() = default;
  /// \pre x strictly ascending, x.size() == y.size() >= 4
  CubicSpline(std::vector<double> x, std::vector<double> y);

  struct Value {
    double y = 0.0;    ///< y(x)
    double dy = 0.0;   ///< dy/dx
    double d2y = 0.0;  ///< d2y/dx2
  };
  /// Value and derivatives at x, extrapolating the end cubic outside [x0, x_{n-1}].
  Value eval(double x) const;

 private:
  std::vector<double> x_, y_, m_;  ///< knots, values, second derivatives at the knots
};

}  // namespace vawt::geometry::detail
