#pragma once
/// \file
/// The settings of a fatigue assessment (plain data, built by io from a config's `fatigue`
/// section; post/fatigue.hpp computes with them): the S-N curve, the mean-stress correction, the
/// wind distribution and the stations.
///
/// S-N curve (stress amplitude S_a [Pa] of a fully reversed cycle against cycles to failure N):
///   power law  N(S_a) = N_ref (S_ref / S_a)^m                       (Basquin)
///   table      (N_i, S_a,i) points, log-log interpolation, extrapolated with the end slopes
/// Default: extruded 6063-T6 aluminium (see default_6063_t6() for the provenance of its numbers).
///
/// Wind distribution of the hub-height wind speed U:
///   Weibull    F(U) = 1 - exp(-(U / c)^k), c = U_mean / Gamma(1 + 1/k); Rayleigh is k = 2
///   table      hours per year at each wind speed of a sweep
///
/// Usage:
///   vawt::post::FatigueSettings f;                  // 6063-T6, Goodman, Rayleigh 6 m/s
///   f.wind.mean_mps = 7.0;
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace vawt::post {

enum class MeanStress { kNone, kGoodman, kGerber };

struct SnCurve {
  enum class Kind { kPowerLaw, kTable } kind = Kind::kPowerLaw;
  // power law
  double s_ref = 0.0;  ///< stress amplitude at n_ref cycles (fully reversed, R = -1) [Pa]
  double n_ref = 0.0;  ///< cycles to failure at s_ref [-]
  double m = 0.0;      ///< inverse slope of log N against log S_a [-]
  // table
  std::vector<std::pair<double, double>> table;  ///< (N [-], S_a [Pa]), N ascending, S_a falling
  std::string source;                            ///< where the numbers come from (for summaries)
};

/// Extruded 6063-T6 aluminium, fully reversed, as a power law through two published points:
///   S_a = 68.9 MPa (10 ksi) at N = 5e8 (R. R. Moore rotating beam; Aluminum Association,
///        "Aluminum Standards and Data", typical properties of 6063-T6, also ASM Handbook vol. 2);
///   S_a = 0.9 S_u = 0.9 x 241 MPa at N = 1e3 (S_u: the same typical properties; the 0.9 S_u
///        point at 1e3 cycles is the usual estimate of Shigley's Mechanical Engineering Design,
///        ch. 6, for the low-cycle end of a wrought metal's curve).
/// Hence m = log(5e8 / 1e3) / log(216.9 / 68.9) = 11.44. The Sandia VAWT blade-fatigue data for
/// this alloy (Van Den Avyle & Sutherland 1989; the LIFE code, SAND87-0792, Sutherland, Ashwill &
/// Slack 1987; Veers, SAND82-2543) could not be consulted when this was written: use them (as a
/// `fatigue.sn` table) for design. Typical (not minimum, not 95/95) values: a mean curve.
inline SnCurve default_6063_t6() {
  SnCurve c;
  c.s_ref = 68.9e6;
  c.n_ref = 5e8;
  c.m = std::log(5e8 / 1e3) / std::log(0.9 * 241e6 / 68.9e6);
  c.source =
      "6063-T6 typical: 68.9 MPa at 5e8 cycles (Aluminum Association / ASM), 0.9 x 241 MPa at "
      "1e3 (Shigley); not Sandia's 6063-T6 VAWT data";
  return c;
}
/// Typical ultimate tensile strength of 6063-T6 (Aluminum Association, as above) [Pa].
inline constexpr double kUltimate6063T6 = 241e6;

struct WindDistribution {
  enum class Kind { kWeibull, kTable } kind = Kind::kWeibull;
  double mean_mps = 6.0;  ///< mean wind speed at the rotor's height [m/s] (Weibull)
  double shape = 2.0;     ///< Weibull shape k [-] (2: Rayleigh)
  std::vector<std::pair<double, double>> hours;  ///< (wind speed [m/s], hours per year [h]) table
  double hours_per_year = 8766.0;                ///< 365.25 days [h]
};

struct FatigueSettings {
  bool enabled = false;  ///< the config has a `fatigue` section
  SnCurve sn = default_6063_t6();
  MeanStress mean_stress = MeanStress::kGoodman;
  double ultimate_strength = kUltimate6063T6;  ///< S_u of the mean-stress correction [Pa]
  WindDistribution wind;
};

}  // namespace vawt::post
