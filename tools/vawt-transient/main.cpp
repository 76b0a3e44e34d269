// vawt-transient: a Darrieus rotor marched in time: aeroelastic (elastic blades, the default) or
// rigid-rotor aerodynamics (--rigid).
//   vawt-transient CONFIG --out DIR [--rigid] [--tsr X | --wind-speed U | --wind-speed-mph U]
//                  [--revs N] [--steps-per-rev N] [--elements N] [--threads N] [--dynamic-stall M]
//                  [--substeps N]
//                  [--tsr-sweep A:B:STEP|X,Y,Z] [--wind-speed-sweep A:B:STEP|X,Y,Z]
//                  [--wind-speed-sweep-mph A:B:STEP|X,Y,Z] [--data-dir DIR] [--plot] [--quiet]
//                  [--wake-sum direct|tree] [--wake-theta X] [--wake-theta-loads X]
//                  [--far-wake-diameters D] [--far-wake drop|freeze]
#include <atomic>
#include <cstdio>
#include <iostream>
#include <optional>

#include "cli_main.hpp"
#include "core/units.hpp"
#include "drivers/aeroelastic_study.hpp"
#include "drivers/progress.hpp"
#include "drivers/rigid_study.hpp"
#include "drivers/setup.hpp"
#include "io/config.hpp"

namespace {

/// Ctrl-C before the first step of the first run: nothing to write.
int nothing_computed() {
  std::cerr << "vawt-transient: interrupted before the first step; nothing written\n";
  return vawt::drivers::kExitInterrupted;
}

/// The aeroelastic run(s): one per wind speed; SIGINT stops after the current step and keeps
/// what was computed (summary.json says partial), skipping the remaining speeds.
int run_elastic(const vawt::io::Case& c, bool progress, const std::string& out_dir, bool plot,
                bool quiet, const std::atomic<bool>& stop) {
  using namespace vawt;
  drivers::AeroelasticSettings s = drivers::aeroelastic_settings(c);
  s.run.progress = progress;
  const beam::BeamModel model = drivers::blade_model(c);
  io::Staging out(out_dir);
  std::vector<drivers::AeroelasticRun> runs;
  for (double u : c.wind_speeds) {
    if (stop.load()) break;
    runs.push_back(drivers::run_aeroelastic(model, s, io::operating_point(c, u), &out, &stop));
    if (runs.back().records.empty()) runs.pop_back();  // stopped before its first step
    if (stop.load()) break;
  }
  if (runs.empty()) return nothing_computed();
  drivers::write_aeroelastic_study(c, model, s, runs, out, plot, std::cerr);
  out.commit();
  if (!quiet) {
    std::cout << c.name << ": aeroelastic, " << s.run.params.blades << " blades, "
              << s.run.params.elements << " aerodynamic and " << model.elements()
              << " structural elements each, " << c.transient.revs << " revolutions x "
              << c.transient.steps_per_rev << " steps x " << s.coupling.substeps << " substeps\n";
    for (const auto& r : runs) {
      std::printf(
          "  TSR %6.3f  U %7.3f m/s  CP %7.4f  equator u %8.2f mm  root tension %9.1f kN  "
          "root stress %7.2f MPa (EA), vibratory %7.2f MPa (TE)  settled after %d revs (amplitudes "
          "%d)  (%.1f s)%s\n",
          r.tsr, r.wind_speed, r.cp, r.equator_u_mean * 1e3, r.root_tau_mean * 1e-3,
          r.root_stress_ea_mean * 1e-6, r.root_te_vibratory * 1e-6, r.settled_after_revs,
          r.amplitudes_settled_after_revs, r.seconds, r.partial ? "  [stopped: partial]" : "");
    }
    std::cout << "  results in " << out_dir << "\n";
  }
  return stop.load() ? drivers::kExitInterrupted : 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vawt;
  CLI::App app{
      "vawt-transient: free-vortex aerodynamics of a Darrieus rotor marched in time "
      "(torque, power, CP, blade loads, wake)"};
  std::string config, out_dir, sweep, wind_sweep, wind_sweep_mph, data_dir;
  bool rigid = false, plot = false, quiet = false;
  io::Overrides o;
  app.add_option("config", config, "case config (YAML)")->required();
  app.add_option("--out", out_dir, "output directory")->required();
  app.add_flag("--rigid", rigid, "rigid blades: aerodynamics only");
  app.add_option("--tsr", o.tsr, "tip-speed ratio R Omega / U at the config's rotor speed");
  app.add_option("--wind-speed", o.wind_speed_mps, "wind speed [m/s]");
  app.add_option("--wind-speed-mph", o.wind_speed_mph, "wind speed [mph]");
  app.add_option("--tsr-sweep", sweep, "power curve: A:B:STEP or a list X,Y,Z of TSRs");
  app.add_option("--wind-speed-sweep", wind_sweep, "wind speeds A:B:STEP or X,Y,Z [m/s]");
  app.add_option("--wind-speed-sweep-mph", wind_sweep_mph, "wind speeds A:B:STEP or X,Y,Z [mph]");
  app.add_option("--substeps", o.substeps, "structural steps per aerodynamic step");
  std::string revs_text;
  app.add_option("--revs", revs_text,
                 "revolutions, or auto: per point, the wake's transient.wake_length_diameters");
  app.add_option("--steps-per-rev", o.steps_per_rev, "aerodynamic time steps per revolution");
  app.add_option("--elements", o.aero_elements, "aerodynamic elements per blade");
  app.add_option("--threads", o.threads, "OpenMP threads for the wake");
  app.add_option("--wake-sum", o.wake_sum, "the wake's velocity sum: direct | tree");
  app.add_option("--wake-theta", o.wake_theta, "the tree code's opening parameter (0: exact)");
  app.add_option("--wake-theta-loads", o.wake_theta_loads,
                 "the tree code's opening parameter at the blade's load points (0: exact)");
  app.add_option("--far-wake-diameters", o.far_wake_diameters,
                 "manage the wake beyond this many diameters downstream (0: full wake)");
  app.add_option("--far-wake", o.far_wake, "the far wake: drop | freeze");
  app.add_option(
      "--dynamic-stall", o.dynamic_stall,
      "none | boeing-vertol | leishman-beddoes (default: the config's aero.dynamic_stall)");
  app.add_flag("--gravity", o.gravity, "gravity along the axis (9.80665 m/s^2) on the blades");
  app.add_flag("--no-gravity", o.no_gravity, "no gravity, whatever structure.gravity_mps2 says");
  app.add_option("--data-dir", data_dir, "folder searched for airfoil tables");
  app.add_flag("--plot", plot, "torque, element-load and power-curve PNGs (gnuplot)");
  app.add_flag("--quiet", quiet, "no progress bar, no summary on stdout");
  cli::parse(app, argc, argv, "vawt-transient");

  return cli::guarded("vawt-transient", [&] {
    const std::atomic<bool>& stop = drivers::install_interrupt_handler();
    if (!sweep.empty()) o.tsr_sweep = io::parse_list(sweep, "--tsr-sweep");
    if (!wind_sweep.empty()) o.wind_sweep_mps = io::parse_list(wind_sweep, "--wind-speed-sweep");
    if (!wind_sweep_mph.empty()) {
      o.wind_sweep_mph = io::parse_list(wind_sweep_mph, "--wind-speed-sweep-mph");
    }
    if (revs_text == "auto") {
      o.revs_auto = true;
    } else if (!revs_text.empty()) {
      std::size_t used = 0;
      int n = 0;
      try {
        n = std::stoi(revs_text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != revs_text.size()) {
        throw core::InputError("--revs", revs_text, "an integer number of revolutions or auto");
      }
      o.revs = n;
    }
    io::LoadOptions lo;
    lo.data_dir = data_dir;
    io::Case c = io::load_case(config, lo);
    o.rigid = rigid;
    io::apply_overrides(c, o);
    io::check_limits(c, rigid ? io::RunKind::kRigid : io::RunKind::kAeroelastic, o);
    io::check_output_dir(out_dir);
    if (!rigid && c.rotor.enabled) {
      throw core::InputError(
          c.config_path + ": rotor.tower", "given",
          "a blade-only structure: the aeroelastic run models the blades clamped at their ends "
          "(the whole-rotor model is vawt-modal's; --rigid has no structure and runs)");
    }
    if (!rigid) return run_elastic(c, !quiet, out_dir, plot, quiet, stop);
    drivers::RigidSettings s = drivers::rigid_settings(c);
    s.progress = !quiet;
    io::Staging out(out_dir);
    std::vector<drivers::RigidRun> runs;
    for (double u : c.wind_speeds) {
      if (stop.load()) break;
      runs.push_back(drivers::run_rigid(s, io::operating_point(c, u), &out, &stop));
      if (runs.back().steps.empty()) runs.pop_back();  // stopped before its first step
      if (stop.load()) break;
    }
    if (runs.empty()) return nothing_computed();
    drivers::write_rigid_study(c, s, runs, out, plot, std::cerr);
    out.commit();
    if (!quiet) {
      std::cout << c.name << ": " << s.params.blades << " blades, " << s.params.elements
                << " elements each, " << (c.transient.revs_auto ? "up to " : "") << c.transient.revs
                << " revolutions x " << c.transient.steps_per_rev << " steps\n";
      for (const auto& r : runs) {
        std::printf(
            "  TSR %6.3f  U %7.3f m/s  CP %7.4f  CQ %7.4f  torque %10.1f N m  (%.1f s, %.3g "
            "interactions/s, Re clamped %ld/%ld)%s\n",
            r.tsr, r.wind_speed, r.cp, r.cq, r.mean_torque, r.seconds,
            r.seconds > 0 ? r.interactions / r.seconds : 0.0, r.re_clamped_low, r.re_clamped_high,
            r.partial ? "  [stopped: partial]" : "");
      }
      std::cout << "  results in " << out_dir << "\n";
    }
    return stop.load() ? drivers::kExitInterrupted : 0;
  });
}
