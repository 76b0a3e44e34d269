// vawt-modal: Campbell (fan) diagram, mode shapes and resonance margins of a Darrieus rotor blade.
//   vawt-modal CONFIG --out DIR [--rpm-min A --rpm-max B --rpm-step C] [--modes N]
//              [--no-coriolis] [--no-stiffening] [--mesh-elements N] [--plot]
//              [--sensitivity KEY ... [--sensitivity-rpm LIST]] [--set KEY=VALUE ...]
//              [--refine [--refine-tol-rpm X]] [--no-continuation]
// Exit status: 0 done, 2 bad input, 3 numerical failure, 130 interrupted (the speeds solved are
// written, summary.json says partial).
#include <iostream>
#include <optional>

#include "cli_main.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "drivers/modal_study.hpp"
#include "drivers/progress.hpp"
#include "drivers/sensitivity.hpp"
#include "io/config.hpp"
#include "io/config_keys.hpp"

#ifdef VAWT_HAVE_OPENMP
#include <omp.h>
#endif

int main(int argc, char** argv) {
  using namespace vawt;
  CLI::App app{
      "vawt-modal: Campbell diagram, mode shapes and resonance margins of a "
      "Darrieus blade (mixed FEM, Spectra shift-invert on the sparse state-space system)"};
  std::string config;
  std::string out_dir;
  io::Overrides o;
  bool plot = false, quiet = false;
  std::vector<std::string> sensitivity_keys, set_texts;
  std::string sensitivity_rpm;
  app.add_option("config", config, "case config (YAML)")->required();
  app.add_option("--out", out_dir, "output directory")->required();
  app.add_option("--rpm-min", o.rpm_min, "first rotor speed of the sweep [rpm]");
  app.add_option("--rpm-max", o.rpm_max, "last rotor speed of the sweep [rpm]");
  app.add_option("--rpm-step", o.rpm_step, "speed step [rpm]");
  app.add_option("--modes", o.modes, "number of tracked modes");
  app.add_option("--mesh-elements", o.mesh_elements, "number of finite elements along the blade");
  app.add_option("--threads", o.threads, "OpenMP threads for the sweep");
  app.add_flag("--no-coriolis", o.no_coriolis, "drop the Coriolis matrix C");
  app.add_flag("--no-stiffening", o.no_stiffening, "drop the tension stiffening K_DD");
  app.add_flag("--no-softening", o.no_softening, "drop the centrifugal softening K_D");
  app.add_flag("--no-mass-offset", o.no_mass_offset, "set the mass-centre offset x_alpha to zero");
  app.add_flag("--gravity", o.gravity,
               "gravity along the axis (9.80665 m/s^2): its static load and tension");
  app.add_flag("--no-gravity", o.no_gravity, "no gravity, whatever structure.gravity_mps2 says");
  app.add_flag("--dense", o.dense, "use the dense reference eigensolver (small meshes)");
  app.add_flag("--no-continuation", o.no_continuation,
               "solve every speed of the sweep cold (no continuation from the previous speeds)");
  app.add_option("--sensitivity", sensitivity_keys,
                 "a numeric config key (e.g. section.chord_m, rotor.rotor_speed_rpm): the "
                 "derivatives of the operating modes' frequencies and damping ratios with respect "
                 "to it, in sensitivities.csv (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--sensitivity-rpm", sensitivity_rpm,
                 "A:B:STEP or X,Y,Z: the sensitivities of the modes at these rotor speeds [rpm] "
                 "(default: the operating speed)");
  app.add_option("--set", set_texts,
                 "KEY=VALUE: run with the number at a config key path replaced (e.g. "
                 "section.chord_m=0.6; repeatable)")
      ->allow_extra_args(false);
  bool refine = false;
  std::optional<double> refine_tol_rpm;
  app.add_flag("--refine", refine,
               "locate each crossing of a tracked mode with nP to a tolerance (eigen solves inside "
               "the sweep's bracket) and write crossings_refined.csv");
  app.add_option("--refine-tol-rpm", refine_tol_rpm,
                 "the refined crossings' bracket width [rpm] (default modal.refine_tol_rpm, 1e-6)");
  app.add_flag("--plot", plot, "write campbell.png and modes.png with gnuplot");
  app.add_flag("--quiet", quiet, "print nothing but errors");
  cli::parse(app, argc, argv, "vawt-modal");

  return cli::guarded("vawt-modal", [&] {
    std::vector<io::KeyValue> set;
    for (const std::string& t : set_texts) {
      set.push_back(io::parse_key_value(t, "--set"));
      try {
        io::config_number(config, set.back().key);
      } catch (const core::InputError& e) {
        throw core::InputError(std::string("--set: ") + e.what());
      }
    }
    io::Case c = drivers::load_case_set(config, set);
    io::validate_structure(c);
    io::apply_overrides(c, o);
    if (refine) c.modal.refine = true;
    if (refine_tol_rpm) {
      if (!c.modal.refine) {
        throw core::InputError("--refine-tol-rpm", core::format_number(*refine_tol_rpm),
                               "--refine (or modal.refine: true) with it");
      }
      c.modal.refine_tol_rpm = *refine_tol_rpm;
    }
    io::validate_modal(c.modal, [&](const std::string& key) -> std::string {
      if (key == "refine_tol_rpm" && refine_tol_rpm) return "--refine-tol-rpm";
      if (key == "rpm_step" && o.rpm_step) return "--rpm-step";
      return c.config_path + ": modal." + key;
    });
    io::check_limits(c, io::RunKind::kModal, o);
    io::check_output_dir(out_dir);
    drivers::check_sensitivity_keys(c, sensitivity_keys);
    std::vector<double> sens_rpm;
    if (!sensitivity_rpm.empty()) {
      if (sensitivity_keys.empty()) {
        throw core::InputError("--sensitivity-rpm", sensitivity_rpm, "--sensitivity KEY with it");
      }
      sens_rpm = io::parse_list(sensitivity_rpm, "--sensitivity-rpm");
      for (double r : sens_rpm) {
        if (r > io::kMaxRotorSpeedRpm) {
          throw core::InputError(
              "--sensitivity-rpm", sensitivity_rpm,
              "rotor speeds up to " + core::format_number(io::kMaxRotorSpeedRpm) + " rpm");
        }
      }
    }

    const std::atomic<bool>& stop = drivers::install_interrupt_handler();
    const drivers::ModalStudy study = drivers::run_modal_study(c, &stop);
    if (study.rpm.empty()) {
      std::cerr << "vawt-modal: interrupted before the first speed; nothing written\n";
      return drivers::kExitInterrupted;
    }
    io::Staging out(out_dir);
    drivers::write_modal_study(c, study, out, plot, std::cerr);
    drivers::SensitivityStudy sens;
    if (!sensitivity_keys.empty()) {
      sens = drivers::run_sensitivities(c, o, study, sensitivity_keys, set, sens_rpm);
      drivers::write_sensitivities_csv(sens, out.file("sensitivities.csv"));
    }
    out.commit();

    if (!quiet) {
      const double Om = io::rotor_speed(c);
      std::cout << c.name << ": " << c.path->describe() << "\n"
                << "  " << study.model.elements() << " elements, blade mass "
                << study.model.blade_mass << " kg, sweep " << c.modal.rpm_min << "-"
                << c.modal.rpm_max << " rpm (" << study.rpm.size() << " speeds) in "
                << study.seconds_sweep << " s\n"
                << "  modes at " << c.rotor_speed_rpm << " rpm (nearest harmonic, margin; margin "
                << c.modal.resonance_margin_percent << " %):\n";
      for (std::size_t i = 0; i < study.operating.modes.size(); ++i) {
        const auto& m = study.operating.modes[i];
        const auto& r = study.resonance[i];
        std::printf(
            "  %3zu  %-24s %8.4f Hz  w/W = %6.3f  %2dP %6.1f %%  (blade passing %2dP %6.1f %%)%s\n",
            i + 1, study.label(i).c_str(), m.omega / core::two_pi, m.omega / Om, r.nearest_n,
            r.margin_percent, r.nearest_bp_n, r.bp_margin_percent,
            r.flagged ? "  << within the resonance margin" : "");
      }
      if (study.refined) {
        int solves = 0, unconverged = 0;
        for (const auto& x : study.crossings) {
          solves += x.solves;
          unconverged += x.converged ? 0 : 1;
        }
        std::cout << "  " << study.crossings.size() << " mode-harmonic crossings refined to "
                  << c.modal.refine_tol_rpm << " rpm with " << solves << " solves in "
                  << study.seconds_refine << " s (crossings_refined.csv)";
        if (unconverged > 0) std::cout << ", " << unconverged << " not converged";
        std::cout << "\n";
      }
      if (!sensitivity_keys.empty()) {
        std::cout << "  sensitivities to " << sensitivity_keys.size() << " key(s) at "
                  << sens.speeds.size() << " speed(s) in " << sens.seconds
                  << " s (sensitivities.csv)\n";
      }
      if (study.rotor && study.rotor->system.rigid_body.size() > 0) {
        std::cout << "  rigid-body rotation about the axis (free drive train; inertia "
                  << beam::axial_inertia(*study.rotor)
                  << " kg m^2, generator included): zero frequency, not among the modes\n";
      }
      std::cout << "  results in " << out_dir << "\n";
    }
    if (study.partial) {
      std::cerr << "vawt-modal: interrupted: the sweep stops at " << study.rpm.back()
                << " rpm (summary.json says partial)\n";
      return drivers::kExitInterrupted;
    }
    return 0;
  });
}
