#include "modal/resonance.hpp"

#include <cmath>
#include <limits>

namespace vawt::modal {

namespace {
double margin(double f, double h) {
  return std::abs(f - h) / h * 100.0;
}
}  // namespace

double min_harmonic_margin(double freq_hz, double rotor_hz, int harmonics, int* nearest) {
  double best = std::numeric_limits<double>::infinity();
  for (int n = 1; n <= harmonics; ++n) {
    const double m = margin(freq_hz, n * rotor_hz);
    if (m < best) {
      best = m;
      if (nearest) *nearest = n;
    }
  }
  return best;
}

std::vector<ResonanceRow> resonance_table(const std::vector<double>& freq_hz, double rotor_hz,
                                          int blades, int harmonics, double threshold_percent) {
  std::vector<ResonanceRow> rows;
  for (std::size_t i = 0; i < freq_hz.size(); ++i) {
    ResonanceRow r;
    r.mode = static_cast<int>(i) + 1;
    r.freq_hz = freq_hz[i];
    r.margin_percent = min_harmonic_margin(freq_hz[i], rotor_hz, harmonics, &r.nearest_n);
    int k = 1;
    r.bp_margin_percent = min_harmonic_margin(freq_hz[i], blades * rotor_hz, harmonics, &k);
    r.nearest_bp_n = k * blades;
    r.flagged = r.margin_percent < threshold_percent || r.bp_margin_percent < threshold_percent;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace vawt::modal
