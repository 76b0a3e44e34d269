// Fatigue: rainflow against ASTM E1049's worked example, Miner against constant-amplitude closed
// forms, Goodman and Gerber against hand calculations, the Weibull bins against their closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "core/error.hpp"
#include "post/fatigue.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

/// Cycle counts by range (ranges here are whole numbers).
std::map<int, double> counts_by_range(const std::vector<post::Cycle>& cycles) {
  std::map<int, double> m;
  for (const auto& c : cycles)
    m[static_cast<int>(std::lround(c.range))] += c.count;
  return m;
}

post::FatigueSettings power_law(double s_ref, double n_ref, double m) {
  post::FatigueSettings f;
  f.sn.kind = post::SnCurve::Kind::kPowerLaw;
  f.sn.s_ref = s_ref;
  f.sn.n_ref = n_ref;
  f.sn.m = m;
  f.mean_stress = post::MeanStress::kNone;
  return f;
}

}  // namespace

TEST(Rainflow, AstmE1049WorkedExample) {
  // ASTM E1049-85 (reapproved 2017), §5.4.4 and its Fig. 6 / Table 4 ("rainflow counting"): the
  // history A..I = -2, 1, -3, 5, -1, 3, -4, 4, -2 (load units) counts as
  //   range 3: 0.5 (A-B, half: holds the start), 4: 1.5 (B-C half, E-F full),
  //   range 6: 0.5 (H-I, residue), 8: 1.0 (C-D half, G-H residue half), 9: 0.5 (D-G, residue);
  //   ranges 1, 2, 5, 7, 10: none.
  // Traced by hand through steps 1-6 of §5.4.4 (the residue D, G, H, I counts as half cycles).
  // Counts are sums of 0.5 and 1: exact.
  const auto cycles = post::rainflow({-2, 1, -3, 5, -1, 3, -4, 4, -2});
  const auto m = counts_by_range(cycles);
  const std::map<int, double> expected = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(m, expected);
  // the one full cycle E-F (-1, 3) has mean 1
  int full = 0;
  for (const auto& c : cycles) {
    if (c.count == 1.0 && std::lround(c.range) == 4) {
      EXPECT_EQ(c.mean, 1.0);
      ++full;
    }
  }
  EXPECT_EQ(full, 1);
}

TEST(Rainflow, ReversalsDropPlateausAndIntermediatePoints) {
  // 0, 1, 2, 2, 1, -1, 0 -> reversals 0, 2, -1, 0 (the ramps' inner samples and the plateau go)
  EXPECT_EQ(post::reversals({0, 1, 2, 2, 1, -1, 0}), (std::vector<double>{0, 2, -1, 0}));
  EXPECT_TRUE(post::rainflow({}).empty());
  EXPECT_TRUE(post::rainflow({3.0}).empty());
}

TEST(Rainflow, SampledSineCountsWholeCycles) {
  // n periods of a sine of amplitude a about a mean sm, sampled 24 times per period from a
  // peak: every inner period closes as a full cycle of range 2a; the first and last half periods
  // are the residue. Total count n (sum of all counts), every range 2a, every mean sm: exact up to
  // the round-off of sin (1e-12 relative).
  const double a = 3.0, sm = 10.0;
  const int n = 5, per = 24;
  std::vector<double> x;
  for (int i = 0; i <= n * per; ++i)
    x.push_back(sm + a * std::cos(2.0 * M_PI * i / per));
  const auto cycles = post::rainflow(x);
  double total = 0.0;
  for (const auto& c : cycles) {
    total += c.count;
    EXPECT_REL_NEAR(c.range, 2 * a, 1e-12, "cos round-off");
    EXPECT_REL_NEAR(c.mean, sm, 1e-12, "cos round-off");
  }
  EXPECT_REL_NEAR(total, n, 1e-15, "sums of 0.5 and 1 are exact");
}

TEST(Miner, ConstantAmplitudeClosedForm) {
  // n cycles at amplitude S on N = N_ref (S_ref / S)^m: D = n / N = n (S / S_ref)^m / N_ref.
  // S = 40 MPa, S_ref = 68.9 MPa at 5e8, m = 11.43: N = 5e8 (68.9/40)^11.43, evaluated
  // independently below; relative 1e-12 allows pow's round-off.
  const auto f = power_law(68.9e6, 5e8, 11.43);
  std::vector<post::Cycle> c(1, post::Cycle{80e6, 0.0, 1000.0});
  const double N = 5e8 * std::pow(68.9 / 40.0, 11.43);
  EXPECT_REL_NEAR(post::miner_damage(c, f), 1000.0 / N, 1e-12, "closed form n / N");
  // two blocks: D adds (linear rule), and n = N cycles is failure (D = 1)
  c.push_back({80e6, 0.0, N - 1000.0});
  EXPECT_REL_NEAR(post::miner_damage(c, f), 1.0, 1e-12, "n = N gives D = 1");
  // a half cycle does half the damage of a full one
  EXPECT_REL_NEAR(post::miner_damage({{80e6, 0.0, 0.5}}, f), 0.5 / N, 1e-12, "half cycle");
  // the damage-equivalent amplitude of constant-amplitude cycles in as many cycles is S itself
  EXPECT_REL_NEAR(post::damage_equivalent_amplitude({{80e6, 0.0, 7.0}}, f, 7.0, 11.43), 40e6, 1e-12,
                  "S_eq of a constant amplitude");
  // and in n_eq cycles: S (n / n_eq)^(1/m)
  EXPECT_REL_NEAR(post::damage_equivalent_amplitude({{80e6, 0.0, 70.0}}, f, 7.0, 4.0),
                  40e6 * std::pow(10.0, 0.25), 1e-12, "S_eq scales as (n / n_eq)^(1/m)");
}

TEST(Miner, TableCurveInterpolatesLogLog) {
  // table (1e3, 200 MPa), (1e6, 100 MPa), (1e8, 50 MPa): between the first two points the line in
  // log-log has slope m = log(1e3) / log(2) = 9.966; at 141.42 MPa (= 200 / sqrt 2) it gives
  // N = 1e3 * 1e3^(1/2) = 31623; beyond the last point the end slope m = log(100)/log(2).
  post::SnCurve sn;
  sn.kind = post::SnCurve::Kind::kTable;
  sn.table = {{1e3, 200e6}, {1e6, 100e6}, {1e8, 50e6}};
  EXPECT_REL_NEAR(post::cycles_to_failure(sn, 200e6 / std::sqrt(2.0)), 1e3 * std::sqrt(1e3), 1e-12,
                  "log-log interpolation");
  EXPECT_REL_NEAR(post::cycles_to_failure(sn, 100e6), 1e6, 1e-12, "a table point");
  EXPECT_REL_NEAR(post::cycles_to_failure(sn, 25e6), 1e10, 1e-12, "end slope extrapolation");
  EXPECT_REL_NEAR(post::cycles_to_failure(sn, 400e6),
                  1e3 / std::pow(2.0, std::log(1e3) / std::log(2.0)), 1e-12,
                  "first slope extrapolation");
  EXPECT_TRUE(std::isinf(post::cycles_to_failure(sn, 0.0)));
}

TEST(Miner, DefaultAluminiumCurvePassesThroughItsPoints) {
  // default_6063_t6: 68.9 MPa at 5e8 and 0.9 x 241 MPa at 1e3 (its provenance is in the header)
  const post::SnCurve sn = post::default_6063_t6();
  EXPECT_REL_NEAR(post::cycles_to_failure(sn, 68.9e6), 5e8, 1e-12, "anchor point");
  EXPECT_REL_NEAR(post::cycles_to_failure(sn, 0.9 * 241e6), 1e3, 1e-10, "anchor point");
  EXPECT_NEAR(sn.m, 11.443, 0.001);  // log(5e5) / log(216.9 / 68.9), to the digits written
}

TEST(MeanStress, GoodmanAndGerberByHand) {
  // S_a = 30 MPa, S_m = 60 MPa, S_u = 240 MPa: Goodman 30 / (1 - 0.25) = 40 MPa;
  // Gerber 30 / (1 - 0.0625) = 32 MPa. Exact in binary up to one rounding: 1e-15.
  using post::MeanStress;
  EXPECT_REL_NEAR(post::corrected_amplitude(30e6, 60e6, MeanStress::kGoodman, 240e6), 40e6, 1e-15,
                  "hand calculation");
  EXPECT_REL_NEAR(post::corrected_amplitude(30e6, 60e6, MeanStress::kGerber, 240e6), 32e6, 1e-15,
                  "hand calculation");
  // no credit for a compressive mean, none asked for
  EXPECT_EQ(post::corrected_amplitude(30e6, -60e6, MeanStress::kGoodman, 240e6), 30e6);
  EXPECT_EQ(post::corrected_amplitude(30e6, 60e6, MeanStress::kNone, 240e6), 30e6);
  EXPECT_THROW(post::corrected_amplitude(30e6, 240e6, MeanStress::kGoodman, 240e6),
               core::NumericalError);
  // and through Miner: a cycle of range 60 MPa about 60 MPa does the damage of 40 MPa reversed
  auto f = power_law(68.9e6, 5e8, 11.43);
  f.mean_stress = MeanStress::kGoodman;
  f.ultimate_strength = 240e6;
  EXPECT_REL_NEAR(post::miner_damage({{60e6, 60e6, 1.0}}, f),
                  1.0 / (5e8 * std::pow(68.9 / 40.0, 11.43)), 1e-12, "Goodman then Miner");
}

TEST(WindBins, WeibullAgainstClosedForm) {
  // Rayleigh (k = 2) of mean 6 m/s: c = 6 / Gamma(1.5) = 12 / sqrt(pi) = 6.770 m/s.
  post::WindDistribution w;
  w.mean_mps = 6.0;
  w.shape = 2.0;
  EXPECT_REL_NEAR(post::weibull_scale(w), 12.0 / std::sqrt(M_PI), 1e-14, "Gamma(3/2) = sqrt(pi)/2");
  // bins 1..30 m/s by 1 m/s cover 0.5..30.5 m/s: their hours add to 8766 (F(30.5) - F(0.5)),
  // and the binned mean sum U_i P_i is the midpoint rule for the integral of U f(U), whose closed
  // form is c Gamma(1 + 1/k) = 6 m/s (minus the tails below 0.5 and above 30.5, 1e-3 m/s and
  // less). The midpoint rule's error with h = 1 m/s is h^2/24 |int U f''| ~ 1e-3 relative.
  std::vector<double> u;
  for (int i = 1; i <= 30; ++i)
    u.push_back(i);
  const auto bins = post::wind_bins(u, w);
  double hours = 0.0, mean = 0.0;
  for (const auto& b : bins) {
    hours += b.hours_per_year;
    mean += b.wind_speed * b.hours_per_year / w.hours_per_year;
  }
  const double c = post::weibull_scale(w);
  const double covered = std::exp(-std::pow(0.5 / c, 2)) - std::exp(-std::pow(30.5 / c, 2));
  EXPECT_REL_NEAR(hours, 8766.0 * covered, 1e-13, "the bins telescope to F(30.5) - F(0.5)");
  EXPECT_REL_NEAR(mean, 6.0, 3e-3, "midpoint rule, h = 1 m/s, and the tail below 0.5 m/s");
  // a Weibull of shape 3: mean recovered the same way (closed form U_mean by construction)
  w.shape = 3.0;
  mean = 0.0;
  for (const auto& b : post::wind_bins(u, w))
    mean += b.wind_speed * b.hours_per_year / w.hours_per_year;
  EXPECT_REL_NEAR(mean, 6.0, 3e-3, "midpoint rule, h = 1 m/s");
  // edges: halfway between speeds, outer bins as wide as their inner halves
  const auto b3 = post::wind_bins({5, 7, 11}, w);
  EXPECT_EQ(b3[0].low, 4.0);
  EXPECT_EQ(b3[0].high, 6.0);
  EXPECT_EQ(b3[2].low, 9.0);
  EXPECT_EQ(b3[2].high, 13.0);
}

TEST(WindBins, TableGivesItsHoursAndNamesAMissingSpeed) {
  post::WindDistribution w;
  w.kind = post::WindDistribution::Kind::kTable;
  w.hours = {{5.0, 1000.0}, {7.0, 500.0}};
  const auto b = post::wind_bins({5.0, 7.0}, w);
  EXPECT_EQ(b[1].hours_per_year, 500.0);
  EXPECT_THROW(post::wind_bins({5.0, 9.0}, w), core::InputError);
}
