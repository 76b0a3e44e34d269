// Post-processing of time series: spectra of known signals, window statistics, settling.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/units.hpp"
#include "post/revolutions.hpp"
#include "post/spectrum.hpp"
#include "test_util.hpp"

using namespace vawt;

TEST(Spectrum, RecoversTheAmplitudesOfWholePeriodHarmonics) {
  // x(t) = 0.3 + 2 cos(2 pi 3 t / T) + 0.5 sin(2 pi 7 t / T) over one window T, n = 64 samples:
  // every harmonic has a whole number of periods in the window, so the DFT has no leakage and the
  // single-sided amplitudes are exactly 0.3 (mean), 2 (line 3) and 0.5 (line 7), zero elsewhere.
  const int n = 64;
  const double T = 2.0, dt = T / n;
  std::vector<double> x;
  for (int m = 0; m < n; ++m) {
    const double t = m * dt;
    x.push_back(0.3 + 2.0 * std::cos(core::two_pi * 3 * t / T) +
                0.5 * std::sin(core::two_pi * 7 * t / T));
  }
  const auto s = post::amplitude_spectrum(x, dt);
  ASSERT_EQ(s.size(), static_cast<std::size_t>(n / 2 + 1));
  EXPECT_NEAR(s[3].first, 3.0 / T, 1e-12);  // f_k = k / (n dt)
  // round-off of a 64-point FFT: a few 1e-16 per unit amplitude
  EXPECT_NEAR(s[0].second, 0.3, 1e-13);
  EXPECT_NEAR(s[3].second, 2.0, 1e-13);
  EXPECT_NEAR(s[7].second, 0.5, 1e-13);
  for (std::size_t k = 1; k < s.size(); ++k) {
    if (k != 3 && k != 7) {
      EXPECT_LT(s[k].second, 1e-13) << "line " << k;
    }
  }
  EXPECT_TRUE(post::amplitude_spectrum({1.0}, dt).empty());
}

TEST(Spectrum, NyquistLineIsNotDoubled) {
  // x_m = cos(pi m) = (-1)^m: amplitude 1 at the Nyquist line n/2, which has no mirror image.
  std::vector<double> x;
  for (int m = 0; m < 16; ++m)
    x.push_back(m % 2 == 0 ? 1.0 : -1.0);
  const auto s = post::amplitude_spectrum(x, 0.1);
  EXPECT_NEAR(s.back().second, 1.0, 1e-14);
  EXPECT_NEAR(s.back().first, 5.0, 1e-12);  // 1 / (2 dt)
}

TEST(WindowStats, MeanRangeAmplitude) {
  const std::vector<double> x = {1.0, -3.0, 2.0, 4.0};
  const post::WindowStats w = post::window_stats(x.data(), x.size());
  EXPECT_DOUBLE_EQ(w.mean, 1.0);
  EXPECT_DOUBLE_EQ(w.min, -3.0);
  EXPECT_DOUBLE_EQ(w.max, 4.0);
  EXPECT_DOUBLE_EQ(w.range(), 7.0);
  EXPECT_DOUBLE_EQ(w.amplitude(), 3.5);
}

TEST(Settling, CountsTheRevolutionsBeforeEveryLaterOneIsClose) {
  EXPECT_EQ(post::settled_after(5, [](std::size_t i) { return i >= 2; }), 2);
  // a late excursion resets it: revolution 4 (index 3) is off, so only the last one counts
  EXPECT_EQ(post::settled_after(5, [](std::size_t i) { return i != 3 && i >= 1; }), 4);
  EXPECT_EQ(post::settled_after(3, [](std::size_t) { return false; }), -1);
  EXPECT_EQ(post::settled_after(0, [](std::size_t) { return true; }), -1);

  // means: u within 3 %, tension within 2 %, v within 10 % of the last range of v
  std::vector<post::RevolutionStats> revs(4);
  for (std::size_t i = 0; i < revs.size(); ++i) {
    revs[i].revolution = static_cast<int>(i) + 1;
    revs[i].eq_u_mean = 0.10;
    revs[i].root_tau_mean = 1e5;
    revs[i].eq_v_mean = 0.0;
    revs[i].eq_v_range = 0.01;
    revs[i].eq_u_range = 0.02;
  }
  revs[0].eq_u_mean = 0.05;   // the start-up revolution is off by 50 %
  revs[1].eq_u_mean = 0.102;  // 2 %: inside 3 %
  EXPECT_EQ(post::means_settled_after(revs), 1);
  revs[2].root_tau_mean = 1.03e5;  // 3 %: outside 2 %
  EXPECT_EQ(post::means_settled_after(revs), 3);
  // amplitudes: within 15 %
  revs[0].eq_u_range = 0.03;    // 50 % off
  revs[1].eq_v_range = 0.0112;  // 12 %: inside
  EXPECT_EQ(post::amplitudes_settled_after(revs), 1);
}
