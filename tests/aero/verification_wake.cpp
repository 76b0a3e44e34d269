// The free-vortex wake: Kelvin's theorem, a translating wing against Prandtl's lifting line,
// thread independence, and Strickland's VDART3 case (thesis §3.3, Figs. 3.4-3.6).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "aero/vortex_model.hpp"
#include "aero_cases.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

/// Prandtl's lifting line for a rectangular wing (monoplane equation, odd Fourier terms,
/// collocation over the half span), lift slope per radian for section slope a0.
double lifting_line_slope(double aspect_ratio, double a0, int terms) {
  Eigen::MatrixXd M(terms, terms);
  Eigen::VectorXd rhs(terms);
  const double mu = a0 / (4.0 * aspect_ratio);  // a0 c / (4 b)
  for (int i = 0; i < terms; ++i) {
    const double th = (i + 0.5) * core::pi / (2.0 * terms);
    for (int k = 0; k < terms; ++k) {
      const int n = 2 * k + 1;
      M(i, k) = std::sin(n * th) * (mu * n + std::sin(th));
    }
    rhs(i) = mu * std::sin(th);
  }
  return core::pi * aspect_ratio * M.partialPivLu().solve(rhs)(0);
}

}  // namespace

TEST(Wake, KelvinShedVorticityIsMinusTheChangeOfTheLoadsBoundCirculation) {
  // Kelvin's theorem for the lattice (thesis eq. 3.8; Katz & Plotkin, Low-Speed Aerodynamics,
  // 2nd ed., §13.8): the vortex shed at each step is minus the change of the bound circulation,
  // so the whole wake of a column carries minus the current bound circulation. The bound
  // circulation is taken here independently of the wake's bookkeeping, from each step's loads by
  // Kutta-Joukowski (Gamma = C c_l |UR| / 2), and compared with what the lattice stores: ring k
  // must hold the loads' circulation of step k + 1 (wake.hpp), the spanwise filaments of row k
  // Gamma(k) - Gamma(k + 1), and their sum over the rows -Gamma(now). (The model's own residual,
  // bound plus shed summed from the same rings, is zero by construction and checked as well.)
  // A ring written a step late, a row's strength of the wrong sign, rings dropped from the old
  // wake or bound circulations that are not the loads' all fail here.
  const aero::AeroParams p = test::vdart3(true);
  aero::VortexModel m(p, test::vdart3_op(40));
  const int steps = 120;
  std::vector<std::vector<std::vector<double>>> history;  // [step][blade][element]
  for (int n = 0; n < steps; ++n) {
    m.step();
    EXPECT_LT(m.circulation_residual(), 1e-13) << "step " << n;  // round-off of ~240 terms
    std::vector<std::vector<double>> g;
    for (const auto& blade : m.loads()) {
      g.emplace_back();
      for (const auto& e : blade)
        g.back().push_back(0.5 * p.chord * e.cl * e.ur);
    }
    history.push_back(std::move(g));
  }
  double scale = 0.0;  // largest bound circulation of the run
  for (const auto& h : history) {
    for (const auto& b : h) {
      for (double g : b)
        scale = std::max(scale, std::abs(g));
    }
  }
  ASSERT_GT(scale, 0.0);
  // The circulations come from the same loads, so they agree to round-off of Gamma itself; the
  // Newton solve's tolerance (1e-10 of max |Gamma|) bounds any lag between iterate and loads.
  const double tol = 1e-9 * scale;
  const auto& state = m.state();
  for (std::size_t bi = 0; bi < state.blades.size(); ++bi) {
    const aero::BladeWake& b = state.blades[bi];
    ASSERT_EQ(b.rows.size(), static_cast<std::size_t>(steps));  // one row per step, none dropped
    ASSERT_EQ(b.ring.size(), static_cast<std::size_t>(steps - 1));
    for (std::size_t e = 0; e < b.gamma.size(); ++e) {
      EXPECT_NEAR(b.gamma[e], history[steps - 1][bi][e], tol) << "bound, blade " << bi;
      double wake_total = 0.0;
      for (std::size_t k = 0; k < b.rows.size(); ++k) {
        const double before = k == 0 ? 0.0 : history[k][bi][e];
        const double after = k + 1 < b.rows.size() ? history[k + 1][bi][e] : 0.0;
        if (k + 1 < b.rows.size()) {
          ASSERT_NEAR(b.ring[k][e], history[k + 1][bi][e], tol) << "ring " << k << ", column " << e;
        }
        // row k's spanwise strength: minus the bound change when it was shed. Step 0 has no
        // wake and no bound filament (impulsive start), so the first circulation in the lattice
        // is step 1's and the oldest row carries the starting vortex -Gamma(1); the newest row's
        // back edge, -Gamma_B, belongs to the bound ring (near set).
        ASSERT_NEAR(aero::shed_strength(b, k, e), before - after, 2 * tol) << "row " << k;
        wake_total += aero::shed_strength(b, k, e);
      }
      // the rows telescope to 0; the bound ring's back edge (-Gamma_B, in the near set) then
      // leaves the wake with minus the loads' bound circulation, cancelling the bound vortex
      EXPECT_NEAR(wake_total, 0.0, steps * tol);
    }
  }
}

TEST(Wake, TranslatingWingMatchesPrandtlsLiftingLine) {
  // A straight rectangular wing of aspect ratio 8 at alpha = 2 deg, no rotation, linear lift
  // table of slope 2 pi and no drag, 24 elements, free wake released every half chord of travel
  // and run for 30 chords (the starting vortex then induces < 0.1 % at the wing).
  const double chord = 1.0, span = 8.0, U = 10.0, alpha = core::deg_to_rad(2.0);
  aero::AeroParams p;
  p.path = geometry::make_straight_path({5.0, 5.0, span});
  p.blades = 1;
  p.elements = 24;
  p.chord = chord;
  p.pitch = alpha;  // at rest in the wind, the pitch is the geometric angle of attack
  p.airfoil = std::make_shared<aero::AirfoilTable>(test::linear_lift_table());
  p.fixed_reynolds = true;
  p.reynolds = 1e6;
  aero::VortexModel m(p, {0.0, U, 0.5 * chord / U});
  for (int n = 0; n < 60; ++n)
    m.step();
  double lift = 0.0;
  for (const auto& e : m.loads()[0])
    lift += e.cl * e.length;
  const double slope = lift / span / alpha;
  const double ll = lifting_line_slope(8.0, 2 * core::pi, 80);
  std::cout << "[ wing AR 8 ] lift slope " << slope << " /rad, lifting line " << ll
            << " /rad (elliptic 2pi/(1+2/AR) = " << 2 * core::pi / 1.25 << ")\n";
  EXPECT_NEAR(ll, 4.8377, 1e-4);  // monoplane equation converged (80 terms)
  // Issue: within 3 % of Prandtl's value for the planform (its "about 4.97" is the elliptic-ish
  // estimate; the monoplane solution for a rectangular AR-8 wing is 4.838). Ours: +2.0 %.
  EXPECT_REL_NEAR(slope, ll, 0.03, "lifting line, 24 uniform elements");
}

TEST(Wake, ResultsDoNotDependOnTheThreadCount) {
  auto p = test::vdart3(false);
  p.threads = 1;
  aero::VortexModel a(p, test::vdart3_op(40));
  p.threads = 2;
  aero::VortexModel b(p, test::vdart3_op(40));
  for (int n = 0; n < 80; ++n) {
    a.step();
    b.step();
    // each target's sum runs in the same order on any thread: equal to the last bit (the issue
    // asks 1e-12)
    EXPECT_EQ(a.torque(), b.torque()) << "step " << n;
  }
}

TEST(Wake, ReynoldsOutsideTheTableWithClampingOffIsAnError) {
  auto p = test::vdart3(false);
  aero::AirfoilTable narrow = *p.airfoil;
  std::vector<aero::AirfoilTable::Block> blocks;
  for (const auto& blk : narrow.blocks()) {
    if (blk.reynolds >= 7e5) blocks.push_back(blk);  // the rotor's Re (3-4e5) is below these
  }
  p.airfoil = std::make_shared<aero::AirfoilTable>("narrow", blocks);
  p.clamp_reynolds = false;
  aero::VortexModel m(p, test::vdart3_op(40));
  EXPECT_THROW(m.step(), core::InputError);
  p.clamp_reynolds = true;
  aero::VortexModel ok(p, test::vdart3_op(40));
  ok.step();
  EXPECT_GT(ok.re_clamped_low(), 0);
}

namespace {
struct Revolution {
  double ft_max = -1e9, ft_max_az = 0, ft_min = 1e9, fn_min = 1e9, fn_max = -1e9;
  double fn_upwind_mean = 0, fn_downwind_mean = 0;
  double alpha_peak = 0, re_at_alpha_peak = 0;
  int upwind = 0, downwind = 0;
};

std::vector<Revolution> equator_history(const aero::AeroParams& p, int steps_per_rev, int revs) {
  aero::VortexModel m(p, test::vdart3_op(steps_per_rev));
  std::vector<Revolution> out(static_cast<std::size_t>(revs));
  const std::size_t eq = static_cast<std::size_t>(p.elements) / 2;  // the equator element
  for (int n = 0; n < steps_per_rev * revs; ++n) {
    m.step();
    Revolution& r = out[static_cast<std::size_t>(n / steps_per_rev)];
    const auto& L = m.loads()[0][eq];
    const double az = std::fmod(core::rad_to_deg(m.azimuth()), 360.0);
    if (L.ft_plus > r.ft_max) {
      r.ft_max = L.ft_plus;
      r.ft_max_az = az;
    }
    r.ft_min = std::min(r.ft_min, L.ft_plus);
    r.fn_min = std::min(r.fn_min, L.fn_plus);
    r.fn_max = std::max(r.fn_max, L.fn_plus);
    if (az > 0.0 && az < 180.0) {
      r.fn_upwind_mean += L.fn_plus;
      ++r.upwind;
    } else if (az > 180.0) {
      r.fn_downwind_mean += L.fn_plus;
      ++r.downwind;
    }
    if (std::abs(L.alpha) > std::abs(r.alpha_peak)) {
      r.alpha_peak = L.alpha;
      r.re_at_alpha_peak = L.re;
    }
  }
  for (auto& r : out) {
    r.fn_upwind_mean /= std::max(r.upwind, 1);
    r.fn_downwind_mean /= std::max(r.downwind, 1);
  }
  return out;
}
}  // namespace

TEST(Vdart3, FixedReynoldsEquatorForcesLookLikeFig3_4) {
  // Thesis Fig. 3.4 (and configs/vdart3.yaml), 40 steps per revolution, five revolutions.
  // Ours, revolutions 1-5: F+T peaks 4.09, 3.42, 3.20, 3.09, 3.02 at azimuth 90-99 deg; minima
  // -0.28 ... -0.24 downwind; F+N between -20 and +27 in revolution 1, then -14 ... +25.
  // The first revolution is the impulsive start, with no wake yet in front of either blade: its
  // peak (4.1) is above Fig. 3.4's axis, so the range 2-3.5 is checked from the second
  // revolution on, once the wake has formed.
  const auto revs = equator_history(test::vdart3(true), 40, 5);
  for (std::size_t k = 0; k < revs.size(); ++k) {
    const auto& r = revs[k];
    std::cout << "[ vdart3 rev " << k + 1 << " ] F+T max " << r.ft_max << " at " << r.ft_max_az
              << " deg, min " << r.ft_min << "; F+N " << r.fn_min << " .. " << r.fn_max << "\n";
    EXPECT_GT(r.ft_max_az, 0.0);  // the peak is upwind (0 < theta < 180)
    EXPECT_LT(r.ft_max_az, 180.0);
    if (k >= 1) {
      EXPECT_GE(r.ft_max, 2.0);
      EXPECT_LE(r.ft_max, 3.5);
    }
    EXPECT_LT(r.ft_min, 0.0);  // dips slightly negative
    EXPECT_GT(r.ft_min, -0.5);
    EXPECT_GE(r.fn_min, -30.0);  // F+N within +-30
    EXPECT_LE(r.fn_max, 30.0);
    EXPECT_LT(r.fn_upwind_mean * r.fn_downwind_mean, 0.0);  // changes sign between the halves
  }
}

TEST(Vdart3, VariableReynoldsPeakAngleOfAttackAndItsReynoldsNumber) {
  // Fig. 3.6 with the multi-Re NACA 0015 table standing in for the 0012: the equator's peak AoA
  // 10 +- 2 deg at an Re between 0.4e6 and 0.55e6. Ours (last revolution): 8.9 deg at
  // Re = 0.402e6. Both are set by the kinematics: at the peak (azimuth ~ 95 deg) |UR| is about
  // R Omega = 45 m/s less the induction, and Re = |UR| C / nu with the ISA kinematic viscosity
  // 1.4607e-5 m^2/s; the thesis's 0.48e6 would need |UR| = 52 m/s (more than R Omega + U at that
  // azimuth) or a smaller viscosity, so our Re sits near the low end of the range.
  const auto revs = equator_history(test::vdart3(false), 40, 5);
  const auto& r = revs.back();
  std::cout << "[ vdart3 variable Re ] peak alpha " << core::rad_to_deg(std::abs(r.alpha_peak))
            << " deg at Re " << r.re_at_alpha_peak << "\n";
  EXPECT_NEAR(core::rad_to_deg(std::abs(r.alpha_peak)), 10.0, 2.0);
  EXPECT_GE(r.re_at_alpha_peak, 0.4e6);
  EXPECT_LE(r.re_at_alpha_peak, 0.55e6);
}

namespace {

/// Lift slope of the impulsively started AR-8 wing of TranslatingWingMatchesPrandtlsLiftingLine
/// (12 elements) after `chords` chords of travel, `per_chord` steps a chord [1/rad].
double started_wing_slope(aero::WakeOrigin origin, int per_chord, double chords) {
  const double chord = 1.0, span = 8.0, U = 10.0, alpha = core::deg_to_rad(2.0);
  aero::AeroParams p;
  p.path = geometry::make_straight_path({5.0, 5.0, span});
  p.blades = 1;
  p.elements = 12;
  p.chord = chord;
  p.pitch = alpha;
  p.airfoil = std::make_shared<aero::AirfoilTable>(test::linear_lift_table());
  p.fixed_reynolds = true;
  p.reynolds = 1e6;
  p.wake_origin = origin;
  aero::VortexModel m(p, {0.0, U, chord / (U * per_chord)});
  const int steps = static_cast<int>(std::lround(chords * per_chord)) + 1;
  for (int n = 0; n < steps; ++n)
    m.step();
  double lift = 0.0;
  for (const auto& e : m.loads()[0])
    lift += e.cl * e.length;
  return lift / span / alpha;
}

}  // namespace

TEST(Wake, ShedWakeFromTheTrailingEdgeConvergesInTheTimeStepFromTheBoundLineNot) {
  // The lift of a wing three chords after an impulsive start at 4, 8 and 16 steps a chord. The
  // newest shed filament lies one step's travel U dt behind the row it is released from and the
  // older ones at whole multiples of it, so the shed sheet's induced velocity at the load point
  // on the bound line is a sum (dGamma/dt)/(2 pi U) sum_k 1/k over the rows. Released on the
  // bound line (VDART3) the sum starts at k = 1 whatever dt is: each halving of dt adds about
  // (dGamma/dt) ln 2/(2 pi U), the lift drops by the same amount per refinement and has no limit
  // (until U dt reaches the core radius, 5 % chord). Released at the trailing edge, the rows
  // start 3/4 chord from the load point, the sum tends to an integral, and the lift converges
  // at the scheme's first order (the vorticity shed during a step is lumped at the end of that
  // step's travel). Measured (lift slope /rad): trailing edge 4.77279, 4.76881, 4.76672 (drops
  // 0.0040, 0.0021: order 0.93; 32 steps a chord: 4.76561, order 0.9), bound line 4.46270,
  // 4.33057, 4.21180 (drops 0.132, 0.119).
  const double te4 = started_wing_slope(aero::WakeOrigin::kTrailingEdge, 4, 3.0);
  const double te8 = started_wing_slope(aero::WakeOrigin::kTrailingEdge, 8, 3.0);
  const double te16 = started_wing_slope(aero::WakeOrigin::kTrailingEdge, 16, 3.0);
  const double bl4 = started_wing_slope(aero::WakeOrigin::kBoundLine, 4, 3.0);
  const double bl8 = started_wing_slope(aero::WakeOrigin::kBoundLine, 8, 3.0);
  const double bl16 = started_wing_slope(aero::WakeOrigin::kBoundLine, 16, 3.0);
  std::cout << "[ started wing ] lift slope at 4/8/16 steps a chord: trailing edge " << te4 << " "
            << te8 << " " << te16 << ", bound line " << bl4 << " " << bl8 << " " << bl16 << "\n";
  const double order = std::log2((te4 - te8) / (te8 - te16));
  // first order expected; 0.7 leaves room for the pre-asymptotic range without admitting the
  // bound line's order (about 0.15 here)
  EXPECT_GT(order, 0.7) << "observed order of the trailing-edge release";
  // the 8 -> 16 change is 0.04 %; 0.2 % is the 1 % target with margin for 3-D rotors
  EXPECT_LT(std::abs(te8 - te16) / te16, 2e-3);
  // the bound-line release does not converge: the second drop is at least 70 % of the first
  // (0.9 measured; a converging first-order scheme would give 50 %)
  EXPECT_GT(bl8 - bl16, 0.7 * (bl4 - bl8));
  EXPECT_GT(bl4 - bl8, 0.02 * bl8);  // and each drop is large: 3 % of the lift
}

TEST(Wake, UnconvectedTrailingEdgeReleaseConvergesToTheSameLift) {
  // aero.wake_origin: trailing_edge_unconvected leaves out the new row's first convection step,
  // an O(dt) change of where the vorticity shed during a step is lumped: it must converge at
  // first order too, to the lift of the convected release (both tend to the continuous shed
  // sheet from the trailing edge). The wing of the test above, 4, 8 and 16 steps a chord.
  const double te8 = started_wing_slope(aero::WakeOrigin::kTrailingEdge, 8, 3.0);
  const double te16 = started_wing_slope(aero::WakeOrigin::kTrailingEdge, 16, 3.0);
  const double uc4 = started_wing_slope(aero::WakeOrigin::kTrailingEdgeUnconvected, 4, 3.0);
  const double uc8 = started_wing_slope(aero::WakeOrigin::kTrailingEdgeUnconvected, 8, 3.0);
  const double uc16 = started_wing_slope(aero::WakeOrigin::kTrailingEdgeUnconvected, 16, 3.0);
  std::cout << "[ started wing ] lift slope at 4/8/16 steps a chord, trailing edge unconvected: "
            << uc4 << " " << uc8 << " " << uc16 << "\n";
  EXPECT_GT(std::log2((uc4 - uc8) / (uc8 - uc16)), 0.7) << "observed order";
  // Measured: 4.72688, 4.74668, 4.75583 (order 1.1): on this wing the error is larger than the
  // convected release's and of the other sign (the opposite of the 17-m rotor, README issue 10).
  // Richardson's first-order limits of the two releases agree: measured 4.76498 and 4.76463
  // (7e-5 apart; the trailing edge's 16 -> 32 extrapolation moves its own by 2e-5). 2e-4 is half
  // the convected release's 8 -> 16 change and a tenth of this one's, so a different limit
  // would show.
  const double lim_te = 2.0 * te16 - te8;
  const double lim_uc = 2.0 * uc16 - uc8;
  EXPECT_NEAR(lim_uc, lim_te, 2e-4 * lim_te);
}

TEST(Wake, UnconvectedReleaseMeetsTheStepTargetOnThe17mRotor) {
  // Issue 10's target (CP within 1 % from 40 to 80 steps per revolution) at reduced size: the
  // 17-m rotor, TSR 4.36, 12 elements, CP of the 3rd revolution. Measured: trailing edge
  // 0.4271 -> 0.4191 (-1.9 %), unconvected 0.4151 -> 0.4162 (+0.3 %; 23 elements -0.17 %,
  // README issue 10). The wake is not chaotic yet at 3 revolutions (a 2e-6 change of the TSR
  // moves CP by 3e-5), so the comparison is deterministic; the convected release's change is
  // printed, not asserted (it misses the target, the reason for the option).
  auto p = test::sandia17m(12);
  const double te40 = test::run_cp(p, 4.36, 40, 3);
  const double te80 = test::run_cp(p, 4.36, 80, 3);
  p.wake_origin = aero::WakeOrigin::kTrailingEdgeUnconvected;
  const double uc40 = test::run_cp(p, 4.36, 40, 3);
  const double uc80 = test::run_cp(p, 4.36, 80, 3);
  std::cout << "[ 17-m, 12 elements, 3 revs ] CP at 40/80 steps: trailing edge " << te40 << " "
            << te80 << ", unconvected " << uc40 << " " << uc80 << "\n";
  EXPECT_LT(std::abs(uc80 - uc40) / uc80, 0.01);
  // and it stays near the convected release's value at 80 steps (their limits agree, 0.41)
  EXPECT_NEAR(uc80, te80, 0.02 * te80);
}

namespace {

/// Lift slope of the AR-8 wing of TranslatingWingMatchesPrandtlsLiftingLine with `elements`
/// elements spaced as `spacing`, its wake released every half chord, after 30 chords [1/rad].
double wing_slope(int elements, aero::ElementSpacing spacing) {
  const double chord = 1.0, span = 8.0, U = 10.0, alpha = core::deg_to_rad(2.0);
  aero::AeroParams p;
  p.path = geometry::make_straight_path({5.0, 5.0, span});
  p.blades = 1;
  p.elements = elements;
  p.element_spacing = spacing;
  p.chord = chord;
  p.pitch = alpha;
  p.airfoil = std::make_shared<aero::AirfoilTable>(test::linear_lift_table());
  p.fixed_reynolds = true;
  p.reynolds = 1e6;
  aero::VortexModel m(p, {0.0, U, 0.5 * chord / U});
  for (int n = 0; n < 60; ++n)
    m.step();
  double lift = 0.0;
  for (const auto& e : m.loads()[0])
    lift += e.cl * e.length;
  return lift / span / alpha;
}

}  // namespace

TEST(Wake, CosineElementSpacingPutsTheNodesAtTheClosedFormAndHelpsACoarseWing) {
  // aero.element_spacing: cosine puts node k at s_k = L (1 - cos(pi k / NE)) / 2; on the AR-8
  // wing of TranslatingWingMatchesPrandtlsLiftingLine it brings the coarse lattice nearer the
  // lifting line (the tip elements resolve the tip vortex's downwash). Measured lift slope
  // (/rad; lifting line 4.8377): 6 / 12 / 24 / 48 elements uniform 5.1200 / 5.0070 / 4.9332 /
  // 4.8971, cosine 5.0693 / 4.9698 / 4.9448 / 4.9283. Cosine wins at 6 and 12 elements, not
  // beyond: its tip elements (8.6 mm at 48) get shorter than the fixed core (5 % chord, 50 mm),
  // which smears the tip vortex they shed and leaves the lift high (README issue 10, "What is
  // left of the step error"); on VDART3 the option does not meet the element target either.
  const double ll = lifting_line_slope(8.0, 2 * core::pi, 80);
  {
    auto p = test::vdart3(true);
    p.elements = 12;
    p.element_spacing = aero::ElementSpacing::kCosine;
    const aero::VortexModel m(p, test::vdart3_op(40));
    const std::vector<double>& s = m.node_arc_lengths();
    const double L = p.path->length();
    ASSERT_EQ(s.size(), 13u);
    for (std::size_t k = 0; k < s.size(); ++k) {
      EXPECT_NEAR(s[k], 0.5 * L * (1.0 - std::cos(core::pi * static_cast<double>(k) / 12.0)),
                  1e-14 * L)
          << "node " << k;
    }
    EXPECT_EQ(s.back(), L);  // cos(pi) is -1 exactly: the last node is the blade's end
  }
  for (int ne : {6, 12}) {
    const double uni = wing_slope(ne, aero::ElementSpacing::kUniform);
    const double cosine = wing_slope(ne, aero::ElementSpacing::kCosine);
    std::cout << "[ wing AR 8 ] " << ne << " elements: lift slope uniform " << uni << ", cosine "
              << cosine << " /rad (lifting line " << ll << ")\n";
    // the errors differ by 0.051 /rad at 6 elements and 0.037 at 12 (measured: 5.120 / 5.069 and
    // 5.007 / 4.970 /rad, about 1 % of the slope); 0.02 asks for over half of the smaller gain,
    // so a spacing that does nothing fails
    EXPECT_LT(cosine - ll, uni - ll - 0.02) << ne << " elements";
    EXPECT_GT(cosine, ll) << ne << " elements";  // from above, like the uniform lattice
  }
}

namespace {

/// Lift slope [1/rad] of the steady discrete lifting line that the lattice reduces to on the
/// AR-8 wing: NE uniform horseshoe vortices on the bound line (semi-infinite straight trailing
/// legs at the element ends, no core, no time stepping), each element's circulation
/// Gamma_i = a0 c (U alpha - w_i) / 2 with the downwash w_i taken at the element's midpoint, and
/// the lift summed over the elements. A leg of strength G at spanwise z_j induces
/// G / (4 pi (z_i - z_j)) at z_i (half the infinite line's; Katz & Plotkin, Low-Speed
/// Aerodynamics, 2nd ed., §12.2: the horseshoe element). Written independently of the model.
double discrete_lifting_line_slope(int ne, double aspect_ratio, double a0) {
  const double span = aspect_ratio, chord = 1.0, h = span / ne;
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(ne, ne);
  for (int i = 0; i < ne; ++i) {
    const double zc = (i + 0.5) * h;
    for (int j = 0; j < ne; ++j) {
      const double za = j * h, zb = (j + 1) * h;
      M(i, j) += 0.5 * chord * a0 / (4.0 * core::pi) * (1.0 / (zc - za) - 1.0 / (zc - zb));
    }
  }
  const Eigen::VectorXd gamma =
      M.partialPivLu().solve(Eigen::VectorXd::Constant(ne, 0.5 * chord * a0));  // per U alpha
  return 2.0 * gamma.sum() * h / (chord * span);
}

}  // namespace

TEST(Wake, FirstOrderElementConvergenceIsTheDiscreteLiftingLinesOwn) {
  // Issue 10 item 2: where the lattice's first-order convergence in the elements comes from.
  // The AR-8 wing's lift slope (wing_slope, free wake, Vatistas cores, time stepping) equals the
  // steady discrete horseshoe lifting line of the same elements (written here independently) to
  // 0.1 % at 6, 12 and 24 elements (measured: 5.1200 / 5.0070 / 4.9332 against 5.1248 / 5.0114 /
  // 4.9365), while one refinement changes it by 1.5-2.3 %: the element error is the discrete
  // lifting line's own (uniform elements, midpoint collocation, the tip's trailing vortex at the
  // last node), not the core, the wake's convection or the time step. Asserted at 0.3 %, a
  // fifth of the smallest refinement step, so a model whose element error had another source
  // of that size fails. The discrete lifting line itself converges at first order toward the
  // continuous one (errors 0.0539 / 0.0283 / 0.0146 /rad at 48 / 96 / 192 elements: ratios 1.90
  // and 1.94, order 0.93 and 0.96): asserted as an observed order within 0.8-1.2 (a second-order
  // scheme gives 2, a sqrt-tip error 0.5).
  const double a0 = 2 * core::pi;
  const double ll = lifting_line_slope(8.0, a0, 80);
  double previous = 0.0;
  for (int ne : {6, 12, 24}) {
    const double model = wing_slope(ne, aero::ElementSpacing::kUniform);
    const double discrete = discrete_lifting_line_slope(ne, 8.0, a0);
    std::cout << "[ wing AR 8 ] " << ne << " elements: lattice " << model
              << " /rad, discrete lifting line " << discrete << ", continuous " << ll << "\n";
    EXPECT_REL_NEAR(model, discrete, 0.003, "the lattice against the discrete lifting line");
    if (previous > 0.0) {
      // measured 2.26 and 1.49 % of the finer value: at least 4 times the tolerance above
      EXPECT_GT((previous - model) / model, 0.012) << ne << " elements";
    }
    previous = model;
  }
  const double e48 = discrete_lifting_line_slope(48, 8.0, a0) - ll;
  const double e96 = discrete_lifting_line_slope(96, 8.0, a0) - ll;
  const double e192 = discrete_lifting_line_slope(192, 8.0, a0) - ll;
  std::cout << "[ discrete lifting line ] errors at 48 / 96 / 192 elements " << e48 << " " << e96
            << " " << e192 << " /rad\n";
  for (const double order : {std::log2(e48 / e96), std::log2(e96 / e192)}) {
    EXPECT_GT(order, 0.8);
    EXPECT_LT(order, 1.2);
  }
}
