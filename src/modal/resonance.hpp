#pragma once
/// \file
/// Resonance check of natural frequencies against the rotor harmonics nP (n Omega) and the
/// blade-passing harmonics (k NB) P.
///
/// Margin of a mode of frequency f against a harmonic h: |f - h| / h * 100 [%].
///
/// Usage:
///   auto rows = vawt::modal::resonance_table(freqs_hz, rotor_hz, 2, 6, 10.0);
#include <vector>

namespace vawt::modal {

struct ResonanceRow {
  int mode = 0;                    ///< mode number (1-based)
  double freq_hz = 0.0;            ///< natural frequency [Hz]
  int nearest_n = 0;               ///< nearest nP, n in 1..harmonics [-]
  double margin_percent = 0.0;     ///< margin to that harmonic [%]
  int nearest_bp_n = 0;            ///< nearest blade-passing harmonic, a multiple of NB [-]
  double bp_margin_percent = 0.0;  ///< margin to it [%]
  bool flagged = false;            ///< a margin under the threshold
};

/// \param harmonics  n runs over 1..harmonics; blade-passing over k NB, k = 1..harmonics
std::vector<ResonanceRow> resonance_table(const std::vector<double>& freq_hz, double rotor_hz,
                                          int blades, int harmonics, double threshold_percent);

/// Smallest margin of frequency f against every nP, n = 1..harmonics [%].
double min_harmonic_margin(double freq_hz, double rotor_hz, int harmonics, int* nearest = nullptr);

}  // namespace vawt::modal
