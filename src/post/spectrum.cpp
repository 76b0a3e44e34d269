#include "post/spectrum.hpp"

#include <fftw3.h>

#include <cmath>

namespace vawt::post {

std::vector<std::pair<double, double>> amplitude_spectrum(const std::vector<double>& x, double dt) {
  const int n = static_cast<int>(x.size());
  std::vector<std::pair<double, double>> out;
  if (n < 2) return out;
  std::vector<double> in(x);
  std::vector<fftw_complex> X(static_cast<std::size_t>(n / 2 + 1));
  fftw_plan plan = fftw_plan_dft_r2c_1d(n, in.data(), X.data(), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  for (int k = 0; k <= n / 2; ++k) {
    const double mag =
        std::hypot(X[static_cast<std::size_t>(k)][0], X[static_cast<std::size_t>(k)][1]);
    const bool edge = k == 0 || (n % 2 == 0 && k == n / 2);
    out.emplace_back(k / (n * dt), (edge ? 1.0 : 2.0) * mag / n);
  }
  return out;
}

}  // namespace vawt::post
