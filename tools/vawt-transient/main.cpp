// vawt-transient: a Darrieus rotor marched in time: aeroelastic (elastic blades, the default) or
// rigid-rotor aerodynamics (--rigid).
//   vawt-transient CONFIG --out DIR [--rigid] [--tsr X | --wind-speed U | --wind-speed-mph U]
//                  [--revs N] [--steps-per-rev N] [--elements N] [--threads N] [--substeps N]
//                  [--tsr-sweep A:B:STEP|X,Y,Z] [--wind-speed-sweep A:B:STEP|X,Y,Z]
//                  [--wind-speed-sweep-mph A:B:STEP|X,Y,Z] [--data-dir DIR] [--plot] [--quiet]
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/aeroelastic_study.hpp"
#include "app/rigid_study.hpp"
#include "beam/beam_model.hpp"
#include "cli_main.hpp"
#include "core/units.hpp"
#include "io/config.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) {
  g_stop.store(true);
}

/// "A:B:STEP" or "X,Y,Z" -> values; throws InputError naming the flag.
std::vector<double> parse_sweep(const std::string& text, const std::string& flag = "--tsr-sweep") {
  using vawt::core::InputError;
  std::vector<double> out;
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !(v > 0.0)) {
      throw InputError(flag, text, "A:B:STEP or a comma-separated list of positive values");
    }
    return v;
  };
  if (text.find(':') != std::string::npos) {
    std::stringstream ss(text);
    std::string a, b, c;
    std::getline(ss, a, ':');
    std::getline(ss, b, ':');
    std::getline(ss, c, ':');
    const double lo = number(a), hi = number(b), step = number(c);
    if (hi < lo) throw InputError(flag, text, "A <= B in A:B:STEP");
    for (int k = 0; lo + k * step <= hi * (1 + 1e-12); ++k)
      out.push_back(lo + k * step);
  } else {
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
      out.push_back(number(item));
  }
  if (out.empty() || out.size() > 200) {
    throw InputError(flag, text, "between 1 and 200 values");
  }
  return out;
}

/// The aeroelastic run(s): one per wind speed; SIGINT stops after the current step and keeps
/// what was computed (summary.json says partial).
int run_elastic(const vawt::io::Case& c, const vawt::app::RigidSettings& rs,
                const std::vector<double>& winds, const std::optional<int>& substeps,
                const std::string& out_dir, bool plot, bool quiet) {
  using namespace vawt;
  app::AeroelasticSettings s = app::aeroelastic_settings(c);
  s.run = rs;
  if (substeps) {
    if (*substeps < 1) {
      throw core::InputError("--substeps", std::to_string(*substeps), "at least 1");
    }
    s.coupling.substeps = *substeps;
  }
  const beam::BeamModel model = beam::build_beam_model(c.path, c.sections, c.beam);
  io::Staging out(out_dir);
  std::signal(SIGINT, on_sigint);
  std::vector<app::AeroelasticRun> runs;
  for (double u : winds) {
    runs.push_back(app::run_aeroelastic(model, s, u, &out, &g_stop));
    if (runs.back().partial) break;
  }
  std::signal(SIGINT, SIG_DFL);
  app::write_aeroelastic_study(c, model, s, runs, out, plot, std::cerr);
  out.commit();
  if (!quiet) {
    std::cout << c.name << ": aeroelastic, " << s.run.params.blades << " blades, "
              << s.run.params.elements << " aerodynamic and " << model.elements()
              << " structural elements each, " << s.run.revs << " revolutions x "
              << s.run.steps_per_rev << " steps x " << s.coupling.substeps << " substeps\n";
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
  return !runs.empty() && runs.back().partial ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vawt;
  CLI::App app{
      "vawt-transient: free-vortex aerodynamics of a Darrieus rotor marched in time "
      "(torque, power, CP, blade loads, wake)"};
  std::string config, out_dir, sweep, wind_sweep, wind_sweep_mph, data_dir;
  bool rigid = false, plot = false, quiet = false;
  std::optional<double> tsr, wind, wind_mph;
  std::optional<int> revs, spr, elements, threads, substeps;
  app.add_option("config", config, "case config (YAML)")->required();
  app.add_option("--out", out_dir, "output directory")->required();
  app.add_flag("--rigid", rigid, "rigid blades: aerodynamics only");
  app.add_option("--tsr", tsr, "tip-speed ratio R Omega / U at the config's rotor speed");
  app.add_option("--wind-speed", wind, "wind speed [m/s]");
  app.add_option("--wind-speed-mph", wind_mph, "wind speed [mph]");
  app.add_option("--tsr-sweep", sweep, "power curve: A:B:STEP or a list X,Y,Z of TSRs");
  app.add_option("--wind-speed-sweep", wind_sweep, "wind speeds A:B:STEP or X,Y,Z [m/s]");
  app.add_option("--wind-speed-sweep-mph", wind_sweep_mph, "wind speeds A:B:STEP or X,Y,Z [mph]");
  app.add_option("--substeps", substeps, "structural steps per aerodynamic step");
  app.add_option("--revs", revs, "revolutions");
  app.add_option("--steps-per-rev", spr, "aerodynamic time steps per revolution");
  app.add_option("--elements", elements, "aerodynamic elements per blade");
  app.add_option("--threads", threads, "OpenMP threads for the wake");
  app.add_option("--data-dir", data_dir, "folder searched for airfoil tables");
  app.add_flag("--plot", plot, "torque, element-load and power-curve PNGs (gnuplot)");
  app.add_flag("--quiet", quiet, "no progress bar, no summary on stdout");
  cli::parse(app, argc, argv, "vawt-transient");

  return cli::guarded("vawt-transient", [&] {
    const int given = (tsr ? 1 : 0) + (wind ? 1 : 0) + (wind_mph ? 1 : 0) +
                      (sweep.empty() ? 0 : 1) + (wind_sweep.empty() ? 0 : 1) +
                      (wind_sweep_mph.empty() ? 0 : 1);
    if (given > 1) {
      throw core::InputError(
          "--tsr, --wind-speed, --wind-speed-mph, --tsr-sweep, --wind-speed-sweep, "
          "--wind-speed-sweep-mph",
          std::to_string(given) + " given", "at most one of them");
    }
    if (substeps && rigid) {
      throw core::InputError("--substeps", std::to_string(*substeps),
                             "no --substeps with --rigid (there is no structure)");
    }
    io::LoadOptions lo;
    lo.data_dir = data_dir;
    io::Case c = io::load_case(config, lo);
    app::RigidSettings s = app::rigid_settings(c);
    if (revs) {
      if (*revs < 1) throw core::InputError("--revs", std::to_string(*revs), "at least 1");
      s.revs = *revs;
    }
    if (spr) {
      if (*spr < 1) {
        throw core::InputError("--steps-per-rev", std::to_string(*spr),
                               "at least 1 (a positive time step)");
      }
      s.steps_per_rev = *spr;
    }
    if (elements) {
      if (*elements < 1)
        throw core::InputError("--elements", std::to_string(*elements), "at least 1");
      s.params.elements = *elements;
    }
    if (threads) {
      if (*threads < 1) throw core::InputError("--threads", std::to_string(*threads), "at least 1");
      s.params.threads = *threads;
    }
    s.progress = !quiet;
    // operating points
    std::vector<double> winds;
    auto check_rotating = [&](const char* flag) {
      if (!(s.omega > 0.0)) {
        throw core::InputError(flag, "", "a rotating rotor (rotor.rotor_speed_rpm > 0) for a TSR");
      }
    };
    if (!sweep.empty()) {
      check_rotating("--tsr-sweep");
      for (double t : parse_sweep(sweep))
        winds.push_back(app::wind_for_tsr(s, t));
    } else if (!wind_sweep.empty()) {
      winds = parse_sweep(wind_sweep, "--wind-speed-sweep");
    } else if (!wind_sweep_mph.empty()) {
      for (double u : parse_sweep(wind_sweep_mph, "--wind-speed-sweep-mph"))
        winds.push_back(core::mph_to_mps(u));
    } else if (tsr) {
      check_rotating("--tsr");
      if (!(*tsr > 0.0))
        throw core::InputError("--tsr", core::format_number(*tsr), "a positive TSR");
      winds.push_back(app::wind_for_tsr(s, *tsr));
    } else if (wind || wind_mph) {
      const double u = wind ? *wind : core::mph_to_mps(*wind_mph);
      if (!(u > 0.0)) {
        throw core::InputError(wind ? "--wind-speed" : "--wind-speed-mph",
                               core::format_number(wind ? *wind : *wind_mph), "a positive speed");
      }
      winds.push_back(u);
    } else if (c.wind.tsr > 0.0) {
      check_rotating("wind.tsr");
      winds.push_back(app::wind_for_tsr(s, c.wind.tsr));
    } else if (c.wind.wind_speed_mps > 0.0) {
      winds.push_back(c.wind.wind_speed_mps);
    } else {
      throw core::InputError(c.config_path + ": wind", "",
                             "a wind section (wind_speed_mps or tsr), or --tsr / --wind-speed");
    }
    // Validate the model once before any output exists (bad blades, time step, ...).
    {
      aero::OperatingPoint op{
          s.omega, winds.front(),
          s.omega > 0.0 ? core::two_pi / (s.omega * s.steps_per_rev) : s.time_step};
      aero::VortexModel probe(s.params, op);
      (void)probe;
    }
    if (!rigid) return run_elastic(c, s, winds, substeps, out_dir, plot, quiet);
    io::Staging out(out_dir);
    std::vector<app::RigidRun> runs;
    for (double u : winds)
      runs.push_back(app::run_rigid(s, u, &out));
    app::write_rigid_study(c, s, runs, out, plot, std::cerr);
    out.commit();
    if (!quiet) {
      std::cout << c.name << ": " << s.params.blades << " blades, " << s.params.elements
                << " elements each, " << s.revs << " revolutions x " << s.steps_per_rev
                << " steps\n";
      for (const auto& r : runs) {
        std::printf(
            "  TSR %6.3f  U %7.3f m/s  CP %7.4f  CQ %7.4f  torque %10.1f N m  (%.1f s, %.3g "
            "interactions/s, Re clamped %ld/%ld)\n",
            r.tsr, r.wind_speed, r.cp, r.cq, r.mean_torque, r.seconds,
            r.seconds > 0 ? r.interactions / r.seconds : 0.0, r.re_clamped_low, r.re_clamped_high);
      }
      std::cout << "  results in " << out_dir << "\n";
    }
    return 0;
  });
}
