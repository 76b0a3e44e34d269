#include "aero/wake_management.hpp"

namespace vawt::aero {

namespace {
bool far_row(const WakeRow& r, double x_far) {
  double sum = 0.0;
  for (const Eigen::Vector3d& x : r.x_in)
    sum += x.x();
  return sum > x_far * static_cast<double>(r.x_in.size());
}
}  // namespace

std::size_t manage_far_wake(WakeState& s, const AeroParams& p, double max_radius) {
  if (!(p.far_wake_diameters > 0.0)) return 0;
  const double x_far = p.far_wake_diameters * 2.0 * max_radius;
  std::size_t taken = 0;
  for (BladeWake& b : s.blades) {
    std::size_t k = b.frozen;
    while (k + 1 < b.rows.size() && far_row(b.rows[k], x_far))
      ++k;
    if (p.far_wake == FarWake::kFreeze) {
      taken += k - b.frozen;
      b.frozen = k;
    } else if (k > 0) {
      // rows [0, k) and rings [0, k) (ring j lies between rows j and j + 1)
      b.rows.erase(b.rows.begin(), b.rows.begin() + static_cast<std::ptrdiff_t>(k));
      b.ring.erase(b.ring.begin(), b.ring.begin() + static_cast<std::ptrdiff_t>(k));
      b.frozen = 0;
      taken += k;
    }
  }
  return taken;
}

}  // namespace vawt::aero
