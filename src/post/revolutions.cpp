#include "post/revolutions.hpp"

#include <algorithm>
#include <cmath>

namespace vawt::post {

WindowStats window_stats(const double* x, std::size_t n) {
  WindowStats w;
  w.min = 1e300;
  w.max = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    w.mean += x[i] / static_cast<double>(n);
    w.min = std::min(w.min, x[i]);
    w.max = std::max(w.max, x[i]);
  }
  return w;
}

double mean(const double* x, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    sum += x[i];
  return sum / static_cast<double>(n);
}

int means_settled_after(const std::vector<RevolutionStats>& revs) {
  if (revs.empty()) return -1;
  const RevolutionStats& last = revs.back();
  return settled_after(revs.size(), [&](std::size_t i) {
    const RevolutionStats& q = revs[i];
    return std::abs(q.eq_u_mean - last.eq_u_mean) <= 0.03 * std::abs(last.eq_u_mean) &&
           std::abs(q.root_tau_mean - last.root_tau_mean) <= 0.02 * std::abs(last.root_tau_mean) &&
           std::abs(q.eq_v_mean - last.eq_v_mean) <= 0.1 * last.eq_v_range;
  });
}

int amplitudes_settled_after(const std::vector<RevolutionStats>& revs) {
  if (revs.empty()) return -1;
  const RevolutionStats& last = revs.back();
  return settled_after(revs.size(), [&](std::size_t i) {
    const RevolutionStats& q = revs[i];
    return std::abs(q.eq_u_range - last.eq_u_range) <= 0.15 * last.eq_u_range &&
           std::abs(q.eq_v_range - last.eq_v_range) <= 0.15 * last.eq_v_range;
  });
}

}  // namespace vawt::post
