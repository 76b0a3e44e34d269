#include "drivers/wake_summary.hpp"

namespace vawt::drivers {

nlohmann::json wake_sum_json(const aero::AeroParams& p, const aero::FarFieldStats& far, long steps,
                             double interactions, double seconds) {
  const bool tree = p.wake_sum == aero::WakeSum::kTree;
  const double t = far.build_seconds + far.sum_seconds;
  return {{"method", tree ? "tree" : "direct"},
          {"theta", tree ? p.wake_theta : 0.0},
          {"far_wake", p.far_wake == aero::FarWake::kFreeze ? "freeze" : "drop"},
          {"far_wake_diameters", p.far_wake_diameters},
          {"interactions_per_step", steps > 0 ? interactions / static_cast<double>(steps) : 0.0},
          {"pair_interactions", far.pairs},
          {"expansion_evaluations", far.expansions},
          {"theta_loads", tree ? p.wake_theta_loads : 0.0},
          {"build_time_s", far.build_seconds},
          {"sum_time_s", far.sum_seconds},
          {"time_s", t},
          {"time_share", seconds > 0.0 ? t / seconds : 0.0}};
}

double wake_work_exponent(const aero::AeroParams& p) {
  if (p.far_wake_diameters > 0.0) return 1.0;
  return p.wake_sum == aero::WakeSum::kTree ? 2.0 : 3.0;
}

}  // namespace vawt::drivers
