// Free-vortex wake benchmark (issue "Free-vortex aerodynamics", Speed):
//  1. the Biot-Savart kernel: filament-point interactions per second on 1 and 2 threads
//     (40 000 filaments x 20 000 targets, double precision), through the far-field interface the
//     model calls (aero/far_field.hpp; DirectSum, the only implementation so far: an accelerated
//     sum goes into the same loop);
//  2. the thesis's reference run: DOE-Sandia 17-m, 2 blades, 23 elements per blade, 40 steps per
//     revolution, 10 revolutions, full free wake (configs/sandia-17m.yaml, TSR 4.36): wall time,
//     interactions, CP and peak memory.
//   bench_wake [--kernel-only]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "aero/biot_savart.hpp"
#include "aero/far_field.hpp"
#include "core/units.hpp"
#include "drivers/rigid_study.hpp"
#include "io/config.hpp"

using clock_type = std::chrono::steady_clock;

int main(int argc, char** argv) {
  using namespace vawt;
  const bool kernel_only = argc > 1 && std::strcmp(argv[1], "--kernel-only") == 0;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  aero::FilamentSet f;
  const std::size_t nf = 40000, nt = 20000;
  for (std::size_t k = 0; k < nf; ++k) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng));
    f.add(a, a + 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng)), u(rng), 0.03);
  }
  std::vector<double> x(nt), y(nt), z(nt);
  for (std::size_t i = 0; i < nt; ++i) {
    x[i] = u(rng);
    y[i] = u(rng);
    z[i] = u(rng);
  }
  aero::DirectSum direct;
  direct.build(f);
  const aero::FarField& far = direct;
  std::printf("Biot-Savart kernel: %zu filaments x %zu targets, double precision\n", nf, nt);
  for (int threads : {1, 2}) {
    double best = 1e300, n = 0.0;
    for (int rep = 0; rep < 3; ++rep) {
      Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(nt));
      const auto t0 = clock_type::now();
      n = far.add_velocities(x.data(), y.data(), z.data(), nt, v, threads);
      best = std::min(best, std::chrono::duration<double>(clock_type::now() - t0).count());
    }
    std::printf("  threads %d: %.3g interactions/s (%.3f s for %.3g)\n", threads, n / best, best,
                n);
  }
  if (kernel_only) return 0;

  io::Case c = io::load_case(std::string(VAWT_SOURCE_DIR) + "/configs/sandia-17m.yaml");
  c.transient.revs = 10;
  c.transient.steps_per_rev = 40;
  c.aero.params.elements = 23;
  drivers::RigidSettings s = drivers::rigid_settings(c);
  s.progress = true;
  std::printf("\nReference run: %s, %d blades, %d elements, %d steps/rev, %d revs, TSR %.2f\n",
              c.name.c_str(), s.params.blades, s.params.elements, s.steps_per_rev, c.transient.revs,
              c.wind.tsr);
  std::fflush(stdout);
  const drivers::RigidRun run =
      drivers::run_rigid(s, io::operating_point(c, c.wind_speeds.front()), nullptr);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf(
      "  wall time %.1f s (%.2f min), %.3g interactions (%.3g/s), CP %.4f, final wake "
      "%zu nodes, peak memory %.0f MiB\n",
      run.seconds, run.seconds / 60.0, run.interactions, run.interactions / run.seconds, run.cp,
      run.final_wake_nodes, static_cast<double>(ru.ru_maxrss) / 1024.0);
  return 0;
}
