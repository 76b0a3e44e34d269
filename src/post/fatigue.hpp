#pragma once
/// \file
/// Fatigue of a stress history: rainflow counting, mean-stress correction, S-N curves, Miner's
/// damage, the damage-equivalent stress, and damage per year over a wind distribution.
///
/// Rainflow (ASTM E1049-85 (2017), §5.4.4, "rainflow counting"): the history is reduced to its
/// reversals (peaks and valleys), then with X the range of the last two reversals and Y the one
/// before it: X < Y reads the next reversal; X >= Y and Y not holding the starting point counts Y
/// as one cycle and drops its two reversals; X >= Y and Y holding the starting point counts Y as
/// a half cycle and drops its first reversal. The ranges left at the end (the residue) are
/// counted as half cycles (§5.4.4 step 6): no closing or re-ordering of the history, so a short
/// window of a periodic history is slightly non-conservative (its largest cycle may count as two
/// halves of smaller ones). Each cycle carries its range and mean.
///
/// Mean stress (stress amplitude S_a, mean S_m, ultimate strength S_u), the fully reversed
/// amplitude of equal life:
///   Goodman  S_ar = S_a / (1 - S_m / S_u)
///   Gerber   S_ar = S_a / (1 - (S_m / S_u)^2)
/// A compressive mean (S_m < 0) is given no credit (S_ar = S_a), the usual conservative choice;
/// S_m >= S_u is a static failure (NumericalError naming the mean).
///
/// Miner (Palmgren-Miner): D = sum_i n_i / N(S_ar,i), failure at D = 1.
/// Damage-equivalent stress: the constant amplitude S_eq that does the same damage in n_eq cycles
/// on the power law of slope m: S_eq = (sum_i n_i S_ar,i^m / n_eq)^(1/m) [Pa]; for a table curve
/// m is given.
///
/// Wind bins: the wind speeds U_1 < ... < U_n of a sweep stand for bins whose edges lie halfway
/// between them, the outer bins as wide as their inner halves (the lowest edge no less than 0);
/// bin i holds P_i = F(e_i) - F(e_{i-1}) of the year. Outside the swept range no damage is counted
/// (below cut-in or parked above cut-out).
///
/// Usage:
///   auto cycles = vawt::post::rainflow(stress);               // ASTM E1049 §5.4.4
///   double d = vawt::post::miner_damage(cycles, settings);     // [-]
///   auto bins = vawt::post::wind_bins({5, 7, 9}, settings.wind);
#include <vector>

#include "post/fatigue_params.hpp"

namespace vawt::post {

struct Cycle {
  double range = 0.0;  ///< max - min of the cycle [unit of the history]
  double mean = 0.0;   ///< (max + min) / 2 [unit of the history]
  double count = 0.0;  ///< 1 (a full cycle) or 0.5 (a half cycle) [-]
};

/// The reversals (peaks and valleys) of a history: the first and last samples, and every sample
/// where the direction changes (plateaus collapse to one point).
std::vector<double> reversals(const std::vector<double>& x);
/// Rainflow cycles of a history (ASTM E1049-85 §5.4.4; residue as half cycles), in the order
/// counted.
std::vector<Cycle> rainflow(const std::vector<double>& x);

/// The fully reversed amplitude of equal life (correction above) [Pa].
double corrected_amplitude(double amplitude, double mean, MeanStress kind, double ultimate);
/// Cycles to failure at a fully reversed amplitude [-]; infinite for a zero amplitude.
double cycles_to_failure(const SnCurve& sn, double amplitude);
/// Miner's damage of the cycles (stress in Pa) [-].
double miner_damage(const std::vector<Cycle>& cycles, const FatigueSettings& f);
/// Damage-equivalent amplitude in n_eq cycles with slope m [Pa] (corrected amplitudes).
double damage_equivalent_amplitude(const std::vector<Cycle>& cycles, const FatigueSettings& f,
                                   double n_eq, double m);
/// The slope used for the damage-equivalent stress: the power law's m, or the table's slope
/// between its first and last points.
double sn_slope(const SnCurve& sn);

/// Weibull scale c = U_mean / Gamma(1 + 1/k) [m/s].
double weibull_scale(const WindDistribution& w);
/// Weibull cumulative probability F(U) [-].
double weibull_cdf(const WindDistribution& w, double u);

struct WindBin {
  double wind_speed = 0.0;       ///< the bin's (swept) wind speed [m/s]
  double low = 0.0, high = 0.0;  ///< bin edges [m/s]
  double hours_per_year = 0.0;   ///< [h]
};
/// Bins around ascending wind speeds (see above); a table distribution gives its hours for each
/// speed (InputError naming fatigue.wind.hours if a speed has no entry).
std::vector<WindBin> wind_bins(const std::vector<double>& speeds, const WindDistribution& w);

}  // namespace vawt::post
