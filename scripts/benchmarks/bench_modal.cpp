// Modal-engine benchmark (issue "Foundation and the modal engine", Speed):
//  1. the full 17-m Campbell sweep: configs/sandia-17m.yaml, 368 elements, 0-120 rpm in 1-rpm
//     steps, 10 tracked modes, Coriolis on, with 1 and 2 threads (5 runs each), cold Arnoldi at
//     every speed and with continuation (CampbellSettings::continuation, issue 12) alternated,
//     wall and CPU time per sweep and their ratio, each sweep compared with the 1-thread cold
//     one (frequencies, damping, labels, tracking);
//  2. the dense reference (condensed K, Eigen::EigenSolver on the 2n state matrix) against the
//     sparse engine at one speed, on growing meshes until a dense solve takes about a minute.
// Prints the figures that go into BENCHMARKS.md.
//   bench_modal [DENSE_BUDGET_S] [sweep | profile | products]   (sweep: only the 1-thread
//   sweeps, cold then continuation; profile: 10 continuation sweeps on 1 thread, nothing else,
//   for perf; products: the continuation's sparse block products, two layouts)
#include <sys/resource.h>
#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "beam/beam_model.hpp"
#include "beam/mixed_system.hpp"
#include "core/units.hpp"
#include "io/config.hpp"
#include "modal/campbell.hpp"
#include "modal/detail/block_product.hpp"
#include "modal/eigen_solver.hpp"

using clock_type = std::chrono::steady_clock;

namespace {
double seconds(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}
/// CPU time of the process so far (user + sys, all threads) [s].
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace vawt;
  const double dense_budget_s = argc > 1 ? std::atof(argv[1]) : 60.0;
  io::Case c = io::load_case(std::string(VAWT_SOURCE_DIR) + "/configs/sandia-17m.yaml");
  const beam::BeamModel model = beam::build_beam_model(c.path, c.sections, c.beam);
  modal::CampbellSettings cs;
  for (double r : modal::sweep_speeds(0, 120, 1))
    cs.rotor_speeds.push_back(core::rpm_to_rad_s(r));
  cs.modal.modes = 10;
  cs.modal.coriolis = true;
  cs.keep_modes = true;  // for the count of continued solves (no extra solve)
  std::printf("Campbell sweep: %d elements, %zu speeds, %d modes (+%d tracking), Coriolis on\n",
              model.elements(), modal::sweep_speeds(0, 120, 1).size(), cs.modal.modes,
              cs.extra_modes);
  // argv[2] == "sweep": the sweep only, 1 thread (cold, then continuation, back to back)
  const bool sweep_only = argc > 2 && std::string(argv[2]) == "sweep";
  // argv[2] == "products": the sparse-times-block products of the continuation (modal/detail/
  // block_product.hpp) on the symmetric mirror class, 18 columns, column-major block against the
  // row-major copy, 1000 repetitions each
  if (argc > 2 && std::string(argv[2]) == "products") {
    const beam::MixedSystem sys = beam::mirror_system(model, +1);
    const Eigen::MatrixXd U = Eigen::MatrixXd::Random(sys.M.rows(), 18);
    Eigen::MatrixXd Y(sys.M.rows(), 18);
    std::printf("mirror class: %ld D unknowns, M with %ld non-zeros, 18 columns\n",
                static_cast<long>(sys.M.rows()), static_cast<long>(sys.M.nonZeros()));
    auto t0 = clock_type::now();
    for (int r = 0; r < 1000; ++r)
      Y.noalias() = sys.M * U;
    std::printf("  M U, column-major block: %.1f us\n", seconds(t0) * 1e3);
    t0 = clock_type::now();
    for (int r = 0; r < 1000; ++r)
      Y = modal::detail::block_product(sys.M, U);
    std::printf("  M U, block_product (row-major copies included): %.1f us\n", seconds(t0) * 1e3);
    std::printf("  largest difference: %.1e\n", (Y - sys.M * U).cwiseAbs().maxCoeff());
    return 0;
  }
  if (argc > 2 && std::string(argv[2]) == "profile") {
    cs.threads = 1;
    cs.continuation = true;
    for (int rep = 0; rep < 10; ++rep)
      modal::campbell_sweep(model, cs);
    return 0;
  }
  const int reps = 5;
  modal::CampbellResult reference;
  // One configuration (threads, continuation): `reps` sweeps; wall times and process CPU times
  // (user + sys, all threads) per sweep, sorted.
  struct Timing {
    std::vector<double> wall, cpu;
    modal::CampbellResult res;
  };
  auto run = [&](int threads, bool continuation, Timing& t) {
    cs.threads = threads;
    cs.continuation = continuation;
    const auto t0 = clock_type::now();
    const double c0 = cpu_seconds();
    t.res = modal::campbell_sweep(model, cs);
    t.cpu.push_back(cpu_seconds() - c0);
    t.wall.push_back(seconds(t0));
    return t.res.tracked.size() == 10;
  };
  // against the 1-thread cold sweep: largest relative frequency difference, largest damping
  // difference, and whether every tracked mode has the same labels and indices
  auto compare = [&](const modal::CampbellResult& res) {
    double df = 0.0, dz = 0.0;
    bool same = true;
    for (std::size_t j = 0; j < res.tracked.size(); ++j) {
      const auto& a = res.tracked[j];
      const auto& b = reference.tracked[j];
      for (std::size_t k = 0; k < a.omega.size(); ++k) {
        df = std::max(df, std::abs(a.omega[k] - b.omega[k]) / b.omega[k]);
        dz = std::max(dz, std::abs(a.damping[k] - b.damping[k]));
      }
      same = same && a.label == b.label && a.index == b.index;
    }
    std::printf("; vs 1-thread cold: max rel. frequency diff %.1e, max damping diff %.1e, %s\n", df,
                dz, same ? "labels and tracking identical" : "LABELS OR TRACKING DIFFER");
  };
  for (int threads : sweep_only ? std::vector<int>{1} : std::vector<int>{1, 2}) {
    // cold and continuation sweeps alternated, so that both see the same machine load
    Timing t[2];
    for (int rep = 0; rep < reps; ++rep) {
      for (int path = 0; path < 2; ++path) {
        if (!run(threads, path == 1, t[path])) return 1;
      }
    }
    if (threads == 1) reference = t[0].res;
    for (int path = 0; path < 2; ++path) {
      std::sort(t[path].wall.begin(), t[path].wall.end());
      std::sort(t[path].cpu.begin(), t[path].cpu.end());
      std::printf("  %s, threads %d: wall best %.3f s, median %.3f s; CPU median %.3f s",
                  path == 1 ? "continuation" : "cold Arnoldi", threads, t[path].wall[0],
                  t[path].wall[reps / 2], t[path].cpu[reps / 2]);
      compare(t[path].res);
    }
    std::printf("  threads %d: continuation / cold, medians: wall %.2f, CPU %.2f\n", threads,
                t[1].wall[reps / 2] / t[0].wall[reps / 2], t[1].cpu[reps / 2] / t[0].cpu[reps / 2]);
    int continued = 0;
    for (const auto& r : t[1].res.modes)
      continued += r.continued;
    std::printf("  continuation: %d of %zu class solves continued\n", continued,
                2 * t[1].res.modes.size());
    std::fflush(stdout);
  }
  if (sweep_only) return 0;

  std::printf("\nDense reference vs sparse engine, one speed (50.6 rpm), 10 modes, Coriolis on\n");
  std::printf("  %8s %8s %12s %12s %10s %14s\n", "elements", "states", "dense [s]", "sparse [s]",
              "speedup", "max |dlambda|");
  const double omega = core::rpm_to_rad_s(50.6);
  modal::ModalSettings ms;
  ms.modes = 10;
  int last_elements = 0;
  double last_speedup = 0.0;
  for (int n : {24, 48, 96, 144, 192, 256, 320, 368}) {
    beam::BeamOptions o = c.beam;
    o.elements = n;
    const beam::BeamModel m = beam::build_beam_model(c.path, c.sections, o);
    auto t0 = clock_type::now();
    const auto de = modal::solve_dense(m, omega, ms);
    const double td = seconds(t0);
    modal::SparseModalSolver solver(m);
    double ts = 1e300;
    modal::ModalResult sp;
    for (int rep = 0; rep < 5; ++rep) {
      t0 = clock_type::now();
      sp = solver.solve(omega, ms);
      ts = std::min(ts, seconds(t0));
    }
    double dl = 0.0;
    for (std::size_t i = 0; i < sp.modes.size(); ++i) {
      dl = std::max(
          dl, std::abs(sp.modes[i].lambda - de.modes[i].lambda) / std::abs(de.modes[i].lambda));
    }
    std::printf("  %8d %8ld %12.3f %12.4f %10.0f %14.2e\n", n, static_cast<long>(2 * m.nD()), td,
                ts, td / ts, dl);
    std::fflush(stdout);
    last_elements = n;
    last_speedup = td / ts;
    if (td > dense_budget_s / 3.0) break;  // the next mesh (~x2.4 the states) would exceed it
  }
  std::printf("\nlargest dense mesh: %d elements, sparse engine %.0fx faster\n", last_elements,
              last_speedup);
  return 0;
}
