#include "post/fatigue.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace vawt::post {

std::vector<double> reversals(const std::vector<double>& x) {
  std::vector<double> r;
  for (double v : x) {
    if (!r.empty() && v == r.back()) continue;  // plateau
    // the last point is no reversal if it lies between its neighbours (same direction)
    if (r.size() >= 2 && (r.back() - r[r.size() - 2]) * (v - r.back()) > 0.0)
      r.back() = v;
    else
      r.push_back(v);
  }
  return r;
}

std::vector<Cycle> rainflow(const std::vector<double>& x) {
  const std::vector<double> rev = reversals(x);
  std::vector<Cycle> out;
  // reversals not yet counted; st[0] is always the starting point S (it moves on with each half
  // cycle), so "Y holds S" is "Y is the first range of the stack"
  std::vector<double> st;
  auto add = [&](double a, double b, double n) {
    out.push_back({std::abs(a - b), 0.5 * (a + b), n});
  };
  for (double v : rev) {
    st.push_back(v);
    while (st.size() >= 3) {
      const std::size_t k = st.size();
      const double X = std::abs(st[k - 1] - st[k - 2]);
      const double Y = std::abs(st[k - 2] - st[k - 3]);
      if (X < Y) break;
      if (k == 3) {
        // Y holds the starting point: a half cycle, and its first reversal goes
        add(st[0], st[1], 0.5);
        st.erase(st.begin());
      } else {
        add(st[k - 3], st[k - 2], 1.0);
        st.erase(st.begin() + static_cast<long>(k) - 3, st.begin() + static_cast<long>(k) - 1);
      }
    }
  }
  for (std::size_t i = 0; i + 1 < st.size(); ++i)
    add(st[i], st[i + 1], 0.5);
  return out;
}

double corrected_amplitude(double amplitude, double mean, MeanStress kind, double ultimate) {
  if (kind == MeanStress::kNone || mean <= 0.0) return amplitude;
  const double r = mean / ultimate;
  if (!(r < 1.0)) {
    throw core::NumericalError("fatigue: a cycle's mean stress " + core::format_number(mean) +
                               " Pa reaches the ultimate strength " +
                               core::format_number(ultimate) + " Pa (static failure)");
  }
  return kind == MeanStress::kGoodman ? amplitude / (1.0 - r) : amplitude / (1.0 - r * r);
}

double cycles_to_failure(const SnCurve& sn, double amplitude) {
  if (!(amplitude > 0.0)) return std::numeric_limits<double>::infinity();
  if (sn.kind == SnCurve::Kind::kPowerLaw) return sn.n_ref * std::pow(sn.s_ref / amplitude, sn.m);
  // log-log interpolation on the (N, S) table; S falls with N; extrapolate with the end slopes
  const auto& t = sn.table;
  std::size_t i = 0;
  while (i + 2 < t.size() && amplitude < t[i + 1].second)
    ++i;
  const double ls0 = std::log(t[i].second), ls1 = std::log(t[i + 1].second);
  const double ln0 = std::log(t[i].first), ln1 = std::log(t[i + 1].first);
  const double ln = ln0 + (std::log(amplitude) - ls0) * (ln1 - ln0) / (ls1 - ls0);
  return std::exp(ln);
}

double miner_damage(const std::vector<Cycle>& cycles, const FatigueSettings& f) {
  double d = 0.0;
  for (const Cycle& c : cycles) {
    const double sa =
        corrected_amplitude(0.5 * c.range, c.mean, f.mean_stress, f.ultimate_strength);
    d += c.count / cycles_to_failure(f.sn, sa);
  }
  return d;
}

double sn_slope(const SnCurve& sn) {
  if (sn.kind == SnCurve::Kind::kPowerLaw) return sn.m;
  const auto& a = sn.table.front();
  const auto& b = sn.table.back();
  return -std::log(b.first / a.first) / std::log(b.second / a.second);
}

double damage_equivalent_amplitude(const std::vector<Cycle>& cycles, const FatigueSettings& f,
                                   double n_eq, double m) {
  double sum = 0.0;
  for (const Cycle& c : cycles) {
    const double sa =
        corrected_amplitude(0.5 * c.range, c.mean, f.mean_stress, f.ultimate_strength);
    sum += c.count * std::pow(sa, m);
  }
  return n_eq > 0.0 ? std::pow(sum / n_eq, 1.0 / m) : 0.0;
}

double weibull_scale(const WindDistribution& w) {
  return w.mean_mps / std::tgamma(1.0 + 1.0 / w.shape);
}

double weibull_cdf(const WindDistribution& w, double u) {
  if (!(u > 0.0)) return 0.0;
  return 1.0 - std::exp(-std::pow(u / weibull_scale(w), w.shape));
}

std::vector<WindBin> wind_bins(const std::vector<double>& speeds, const WindDistribution& w) {
  std::vector<WindBin> bins;
  const std::size_t n = speeds.size();
  for (std::size_t i = 0; i < n; ++i) {
    WindBin b;
    b.wind_speed = speeds[i];
    const double lo_half = i > 0 ? 0.5 * (speeds[i] - speeds[i - 1])
                                 : (n > 1 ? 0.5 * (speeds[1] - speeds[0]) : 0.5 * speeds[0]);
    const double hi_half = i + 1 < n ? 0.5 * (speeds[i + 1] - speeds[i]) : lo_half;
    b.low = std::max(0.0, speeds[i] - lo_half);
    b.high = speeds[i] + hi_half;
    if (w.kind == WindDistribution::Kind::kWeibull) {
      b.hours_per_year = w.hours_per_year * (weibull_cdf(w, b.high) - weibull_cdf(w, b.low));
    } else {
      bool found = false;
      for (const auto& [u, h] : w.hours) {
        // the table's speeds are those of the sweep, written by hand: equal to 1e-9 relative
        if (std::abs(u - speeds[i]) <= 1e-9 * std::max(1.0, std::abs(u))) {
          b.hours_per_year = h;
          found = true;
        }
      }
      if (!found) {
        throw core::InputError("fatigue.wind.hours", core::format_number(speeds[i]),
                               "an entry [wind speed m/s, hours per year] for every wind speed "
                               "of the sweep");
      }
    }
    bins.push_back(b);
  }
  return bins;
}

}  // namespace vawt::post
