// vawt-modal: Campbell (fan) diagram, mode shapes and resonance margins of a Darrieus rotor blade.
//   vawt-modal CONFIG --out DIR [--rpm-min A --rpm-max B --rpm-step C] [--modes N]
//              [--no-coriolis] [--no-stiffening] [--mesh-elements N] [--plot]
#include <iostream>
#include <optional>

#include "app/modal_study.hpp"
#include "cli_main.hpp"
#include "core/units.hpp"
#include "io/config.hpp"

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
  std::optional<double> rpm_min, rpm_max, rpm_step;
  std::optional<int> modes, elements, threads;
  bool no_coriolis = false, no_stiffening = false, no_softening = false, plot = false;
  bool no_mass_offset = false;
  bool dense = false, quiet = false;
  app.add_option("config", config, "case config (YAML)")->required();
  app.add_option("--out", out_dir, "output directory")->required();
  app.add_option("--rpm-min", rpm_min, "first rotor speed of the sweep [rpm]");
  app.add_option("--rpm-max", rpm_max, "last rotor speed of the sweep [rpm]");
  app.add_option("--rpm-step", rpm_step, "speed step [rpm]");
  app.add_option("--modes", modes, "number of tracked modes");
  app.add_option("--mesh-elements", elements, "number of finite elements along the blade");
  app.add_option("--threads", threads, "OpenMP threads for the sweep");
  app.add_flag("--no-coriolis", no_coriolis, "drop the Coriolis matrix C");
  app.add_flag("--no-stiffening", no_stiffening, "drop the tension stiffening K_DD");
  app.add_flag("--no-softening", no_softening, "drop the centrifugal softening K_D");
  app.add_flag("--no-mass-offset", no_mass_offset, "set the mass-centre offset x_alpha to zero");
  app.add_flag("--dense", dense, "use the dense reference eigensolver (small meshes)");
  app.add_flag("--plot", plot, "write campbell.png and modes.png with gnuplot");
  app.add_flag("--quiet", quiet, "print nothing but errors");
  cli::parse(app, argc, argv, "vawt-modal");

  return cli::guarded("vawt-modal", [&] {
    io::Case c = io::load_case(config);
    if (!c.has_section) {
      throw core::InputError(config + ": section", "", "the blade's section for the structure");
    }
    auto& cs = c.modal.campbell;
    if (rpm_min) cs.rpm_min = *rpm_min;
    if (rpm_max) cs.rpm_max = *rpm_max;
    if (rpm_step) cs.rpm_step = *rpm_step;
    if (modes) cs.modal.modes = *modes;
    if (elements) {
      if (*elements < 2) {
        throw core::InputError("--mesh-elements", std::to_string(*elements), "at least 2 elements");
      }
      c.beam.elements = *elements;
    }
    if (threads) {
      if (*threads < 1) throw core::InputError("--threads", std::to_string(*threads), ">= 1");
      cs.threads = *threads;
    }
    if (no_coriolis) cs.modal.coriolis = false;
    if (no_stiffening) cs.modal.terms.stiffening = false;
    if (no_softening) cs.modal.terms.softening = false;
    if (no_mass_offset) c.beam.mass_offset = false;
    cs.dense = dense;
    io::validate_modal(c.modal, [&](const std::string& key) -> std::string {
      if (key == "rpm_min" && rpm_min) return "--rpm-min";
      if (key == "rpm_max" && rpm_max) return "--rpm-max";
      if (key == "rpm_step" && rpm_step) return "--rpm-step";
      if (key == "modes" && modes) return "--modes";
      return c.config_path + ": modal." + key;
    });

    const app::ModalStudy study = app::run_modal_study(c);
    io::Staging out(out_dir);
    app::write_modal_study(c, study, out, plot, std::cerr);
    out.commit();

    if (!quiet) {
      const double Om = core::rpm_to_rad_s(c.rotor_speed_rpm);
      std::cout << c.name << ": " << c.path->describe() << "\n"
                << "  " << study.model.elements() << " elements, blade mass "
                << study.model.blade_mass << " kg, sweep " << cs.rpm_min << "-" << cs.rpm_max
                << " rpm (" << study.campbell.rpm.size() << " speeds) in " << study.seconds_sweep
                << " s\n"
                << "  modes at " << c.rotor_speed_rpm << " rpm (nearest harmonic, margin; margin "
                << c.modal.resonance_margin_percent << " %):\n";
      for (std::size_t i = 0; i < study.operating.modes.size(); ++i) {
        const auto& m = study.operating.modes[i];
        const auto& r = study.resonance[i];
        std::printf(
            "  %3zu  %-24s %8.4f Hz  w/W = %6.3f  %2dP %6.1f %%  (blade passing %2dP %6.1f %%)%s\n",
            i + 1, study.operating_labels[i].text().c_str(), m.omega / core::two_pi, m.omega / Om,
            r.nearest_n, r.margin_percent, r.nearest_bp_n, r.bp_margin_percent,
            r.flagged ? "  << within the resonance margin" : "");
      }
      std::cout << "  results in " << out_dir << "\n";
    }
    return 0;
  });
}
