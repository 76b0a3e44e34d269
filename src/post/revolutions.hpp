#pragma once
/// \file
/// Statistics of a rotor's time series revolution by revolution, and when they settle: the
/// post-processing of a transient run (thesis §4.3: "the start-up transient is gone after about
/// two revolutions"). Fatigue (rainflow, Miner) will live beside it.
///
/// A window is one revolution's samples x_0 .. x_{n-1}: mean sum x_i / n, range max - min, and
/// the vibratory amplitude (max - min) / 2 of a stress.
///
/// Settling: the revolutions before the one from which every later revolution is "close" to the
/// last. Two criteria:
///   means:      equator plunge u within 3 %, root tension within 2 % of the last revolution's
///               mean, chordwise mean v within 10 % of the last revolution's range of v;
///   amplitudes: peak-to-peak equator u and v within 15 % (lightly damped modes take longer).
///
/// Usage:
///   vawt::post::WindowStats w = vawt::post::window_stats(torque.data() + k0, steps_per_rev);
///   int n = vawt::post::means_settled_after(revolutions);
#include <cstddef>
#include <vector>

namespace vawt::post {

struct WindowStats {
  double mean = 0.0;  ///< sum x_i / n (each sample divided by n, then summed) [unit of x]
  double min = 0.0;   ///< smallest sample [unit of x]
  double max = 0.0;   ///< largest sample [unit of x]
  double range() const { return max - min; }
  double amplitude() const { return 0.5 * (max - min); }  ///< (max - min) / 2
};

/// Statistics of the n samples at x (n >= 1).
WindowStats window_stats(const double* x, std::size_t n);
/// The mean (sum x_i) / n of the n samples at x (summed first, then divided: the rounding of the
/// rigid run's revolution means) [unit of x].
double mean(const double* x, std::size_t n);

/// One revolution of an aeroelastic run (blade 1).
struct RevolutionStats {
  int revolution = 0;                        ///< 1 for the first [-]
  double cp = 0.0;                           ///< from the mean torque [-]
  double torque_mean = 0.0;                  ///< [N m]
  double eq_u_mean = 0.0, eq_u_range = 0.0;  ///< equator plunge [m]
  double eq_v_mean = 0.0, eq_v_range = 0.0;  ///< equator chordwise displacement [m]
  double root_tau_mean = 0.0;                ///< root tension [N]
  double root_te_vibratory = 0.0;  ///< (max - min)/2 of the root trailing-edge stress [Pa]
};

/// The number of leading entries after which every entry i satisfies ok(i); -1 if even the last
/// one does not.
template <class Pred>
int settled_after(std::size_t n, Pred ok) {
  for (std::size_t i = 0; i < n; ++i) {
    bool all = true;
    for (std::size_t j = i; j < n; ++j)
      all = all && ok(j);
    if (all) return static_cast<int>(i);
  }
  return -1;
}

/// Revolutions before the means settle (criterion above); -1 if never.
int means_settled_after(const std::vector<RevolutionStats>& revs);
/// Revolutions before the amplitudes settle; -1 if never.
int amplitudes_settled_after(const std::vector<RevolutionStats>& revs);

}  // namespace vawt::post
