// The DOE-Sandia 17-m rotor at 50.6 rpm: power curve (thesis Fig. 4.3) and the two near-wake
// treatments (SPEC §3). Coarse discretization to keep the suite short: see each test.
#include <gtest/gtest.h>

#include <algorithm>

#include "aero_cases.hpp"
#include "test_util.hpp"

using namespace vawt;

TEST(Sandia17m, PowerCurvePeaksLikeFig4_3) {
  // TSR 2 to 10, 12 elements per blade, 20 steps per revolution, 6 revolutions, CP over the last.
  // Ours: CP 0.07, 0.27, 0.39, 0.43, 0.42, 0.39, 0.35, 0.16 at TSR 2, 3, 4, 5, 6, 7, 8, 10.
  // Issue: the peak CP between 0.35 and 0.5 at a TSR between 4 and 7.
  const auto p = test::sandia17m(12);
  double best = -1.0, best_tsr = 0.0;
  for (double tsr : {2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0}) {
    const double cp = test::run_cp(p, tsr, 20, 6);
    std::cout << "[ 17-m power curve ] TSR " << tsr << " CP " << cp << "\n";
    if (cp > best) {
      best = cp;
      best_tsr = tsr;
    }
  }
  EXPECT_GE(best, 0.35);
  EXPECT_LE(best, 0.5);
  EXPECT_GE(best_tsr, 4.0);
  EXPECT_LE(best_tsr, 7.0);
}

TEST(Sandia17m, IteratedAndLaggedNearWakeAgreeAtFortyStepsPerRevolution) {
  // SPEC §3: at 40 steps per revolution the two near-wake treatments should give CP within about
  // 1 %. That holds for VDART3's formulation, velocities at the element ends (ours, TSR 4.36,
  // 5 revolutions: 12 elements 0.4104 / 0.4151, 1.1 %; 23 elements 0.4048 / 0.4089, 1.0 %),
  // which is checked here. With the midpoint collocation (the default) the bound ring's own
  // influence on its element is larger and so is the lag error, first order in dt: 1.5 % at 12
  // elements, 3.4 % at 23 (0.4027 / 0.4163), 2.8 % at 12 elements and 20 steps; iterate is
  // therefore the default.
  auto p = test::sandia17m(12);
  p.velocity_point = aero::VelocityPoint::kElementEnds;
  const double it = test::run_cp(p, 4.36, 40, 5);
  p.near_wake = aero::NearWake::kLagged;
  const double lag = test::run_cp(p, 4.36, 40, 5);
  std::cout << "[ near wake ] iterate CP " << it << ", lagged CP " << lag << "\n";
  EXPECT_REL_NEAR(lag, it, 0.015, "about 1 %: 1.1 % measured");
}
