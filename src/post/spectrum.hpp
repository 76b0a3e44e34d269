#pragma once
/// \file
/// Amplitude spectra of uniformly sampled time series (FFTW's real-to-complex transform).
///
/// For x_0 .. x_{n-1} sampled at dt, X_k = sum_m x_m exp(-2 pi i k m / n), k = 0 .. n/2, the
/// single-sided amplitude is A_k = 2 |X_k| / n, with A_0 = |X_0| / n (the mean) and, for even n,
/// A_{n/2} = |X_{n/2}| / n; A_k is the amplitude of a cosine at f_k = k / (n dt). A whole number of
/// periods in the window gives the exact amplitude of each harmonic (no leakage).
///
/// Usage:
///   auto lines = vawt::post::amplitude_spectrum(samples, dt);  // (f [Hz], amplitude) pairs
#include <utility>
#include <vector>

namespace vawt::post {

/// (frequency [Hz], amplitude [unit of x]) for k = 0 .. n/2; empty for fewer than 2 samples.
std::vector<std::pair<double, double>> amplitude_spectrum(const std::vector<double>& x, double dt);

}  // namespace vawt::post
