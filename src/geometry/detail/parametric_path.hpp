#pragma once
/// \file
/// Base for blade paths known as a curve (r(p), z(p)) in a parameter p: builds an arc-length table
/// by Gauss-Legendre quadrature and inverts s -> p by Newton's method (round-off accurate).
#include <vector>

#include "geometry/blade_path.hpp"

namespace vawt::geometry::detail {

/// The curve and its parameter derivatives at one p.
struct CurveSample {
  double r = 0.0;     ///< [m]
  double z = 0.0;     ///< [m]
  double dr = 0.0;    ///< dr/dp
  double dz = 0.0;    ///< dz/dp (negative: p runs from the top hub down)
  double phi = 0.0;   ///< path angle [rad]
  double dphi = 0.0;  ///< dphi/dp
};

class ParametricPath : public BladePath {
 public:
  double length() const override { return s_.back(); }
  PathPoint at(double s) const override;

 protected:
  /// Call from the derived constructor once eval() works.
  void build_table(double p_begin, double p_end, int intervals);
  virtual CurveSample eval(double p) const = 0;

 private:
  double speed(double p) const;                    ///< ds/dp
  double arc_from(std::size_t k, double p) const;  ///< s(p) for p in interval k
  std::vector<double> p_;                          ///< parameter at the table nodes, ascending
  std::vector<double> s_;                          ///< arc length at the table nodes [m]
};

}  // namespace vawt::geometry::detail
