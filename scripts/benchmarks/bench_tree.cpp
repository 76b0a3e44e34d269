// Tree-code variants on a real wake (issue 14): the 17-m reference case (configs/sandia-17m.yaml,
// 23 elements, 40 steps per revolution) run for N revolutions with the tree (theta 0.3), its wake
// saved to a file; then the wake's filaments summed at its nodes by the direct sum and by the tree
// at each variant, timed in CPU time of one thread (robust to a loaded machine), with the error
// against the direct sum.
//   bench_tree --dump FILE [REVS]          run the case (default 10 revolutions), save the wake
//   bench_tree FILE [theta order leaf group split core_factor local_size]...
//     (7 numbers per variant; NEAR_GROUP=N in the environment: TreeOptions::near_group)
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "aero/biot_savart.hpp"
#include "aero/far_field.hpp"
#include "aero/tree_code.hpp"
#include "drivers/rigid_study.hpp"
#include "io/config.hpp"

namespace {
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
vawt::aero::TreeOptions accurate() {
  vawt::aero::TreeOptions o;
  o.theta = 0.3;
  return o;
}

/// The tree, keeping a copy of the last filaments it was given (to save the wake).
class Keeper final : public vawt::aero::FarField {
 public:
  void build(const vawt::aero::FilamentSet& f) override {
    last_ = f;
    tree_.build(f);
  }
  double add_velocities(const double* x, const double* y, const double* z, std::size_t n,
                        Eigen::Matrix3Xd& u, int threads) const override {
    return tree_.add_velocities(x, y, z, n, u, threads);
  }
  double add_velocities_accurate(const double* x, const double* y, const double* z, std::size_t n,
                                 Eigen::Matrix3Xd& u, int threads) const override {
    return tree_.add_velocities_accurate(x, y, z, n, u, threads);
  }
  std::size_t size() const override { return tree_.size(); }
  std::unique_ptr<vawt::aero::FarField> clone() const override {
    return std::make_unique<Keeper>(*this);
  }
  vawt::aero::TreeSum tree_{accurate()};
  vawt::aero::FilamentSet last_;
};
}  // namespace

int main(int argc, char** argv) {
  using namespace vawt;
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_tree --dump FILE [REVS] | bench_tree FILE [7 numbers]...\n");
    return 2;
  }
  if (std::strcmp(argv[1], "--dump") == 0 && argc >= 3) {
    const int revs = argc > 3 ? std::atoi(argv[3]) : 10;
    io::Case c = io::load_case(std::string(VAWT_SOURCE_DIR) + "/configs/sandia-17m.yaml");
    c.transient.steps_per_rev = 40;
    c.aero.params.elements = 23;
    const drivers::RigidSettings s = drivers::rigid_settings(c);
    aero::AeroParams p = s.params;
    aero::VortexModel m(p, io::operating_point(c, c.wind_speeds.front()),
                        std::make_unique<Keeper>());
    for (int n = 0; n < 40 * revs; ++n)
      m.step();
    std::FILE* f = std::fopen(argv[2], "wb");
    if (!f) return 2;
    const aero::FilamentSet& wf = dynamic_cast<const Keeper&>(m.far_field()).last_;
    const aero::FilamentView v = wf.view();
    std::vector<double> x;
    for (const auto& b : m.state().blades) {
      for (const auto& r : b.rows) {
        for (const auto& q : r.x_in) {
          x.push_back(q.x());
          x.push_back(q.y());
          x.push_back(q.z());
        }
      }
    }
    const std::size_t n = v.n, nt = x.size() / 3;
    std::fwrite(&n, sizeof n, 1, f);
    for (const double* a : {v.ax, v.ay, v.az, v.dx, v.dy, v.dz, v.g, v.rcl})
      std::fwrite(a, sizeof(double), n, f);
    std::fwrite(&nt, sizeof nt, 1, f);
    std::fwrite(x.data(), sizeof(double), x.size(), f);
    std::fclose(f);
    std::printf("saved %zu filaments, %zu nodes after %d revolutions\n", n, nt, revs);
    return 0;
  }
  std::FILE* f = std::fopen(argv[1], "rb");
  if (!f) return 2;
  std::size_t n = 0, nt = 0;
  if (std::fread(&n, sizeof n, 1, f) != 1) return 2;
  std::vector<double> a[8];
  for (auto& q : a) {
    q.resize(n);
    if (std::fread(q.data(), sizeof(double), n, f) != n) return 2;
  }
  if (std::fread(&nt, sizeof nt, 1, f) != 1) return 2;
  std::vector<double> p(3 * nt), x(nt), y(nt), z(nt);
  if (std::fread(p.data(), sizeof(double), p.size(), f) != p.size()) return 2;
  std::fclose(f);
  for (std::size_t i = 0; i < nt; ++i) {
    x[i] = p[3 * i];
    y[i] = p[3 * i + 1];
    z[i] = p[3 * i + 2];
  }
  aero::FilamentSet wf;
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector3d s(a[0][j], a[1][j], a[2][j]), d(a[3][j], a[4][j], a[5][j]);
    wf.add(s, s + d, a[6][j] * 4.0 * M_PI, std::sqrt(a[7][j]) / d.norm());
  }
  aero::DirectSum direct;
  direct.build(wf);
  Eigen::Matrix3Xd ref = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(nt));
  double t0 = cpu_seconds();
  direct.add_velocities(x.data(), y.data(), z.data(), nt, ref, 1);
  const double t_dir = cpu_seconds() - t0;
  std::printf("%zu filaments x %zu nodes, direct %.3f s CPU (1 thread)\n", n, nt, t_dir);
  std::printf(
      "theta order leaf group split core local  build s  sum s  speed-up  pairs  expansions  max "
      "err  "
      "rms err\n");
  for (int k = 2; k + 7 <= argc; k += 7) {
    aero::TreeOptions o;
    o.theta = std::atof(argv[k]);
    o.order = std::atoi(argv[k + 1]);
    o.leaf_size = static_cast<std::size_t>(std::atoi(argv[k + 2]));
    o.group_size = static_cast<std::size_t>(std::atoi(argv[k + 3]));
    o.split = std::atof(argv[k + 4]);
    o.core_factor = std::atof(argv[k + 5]);
    o.local_size = static_cast<std::size_t>(std::atoi(argv[k + 6]));
    if (const char* e = std::getenv("NEAR_GROUP"))
      o.near_group = static_cast<std::size_t>(std::atoi(e));
    aero::TreeSum tree(o);
    t0 = cpu_seconds();
    tree.build(wf);
    const double tb = cpu_seconds() - t0;
    Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(nt));
    t0 = cpu_seconds();
    tree.add_velocities(x.data(), y.data(), z.data(), nt, v, 1);
    const double ts = cpu_seconds() - t0;
    const double emax = (v - ref).colwise().norm().maxCoeff() / ref.colwise().norm().maxCoeff();
    const double erms = (v - ref).norm() / ref.norm();
    const aero::FarFieldStats st = tree.stats();
    std::printf(
        "%.2f  %d  %3zu  %3zu  %.2f  %.1f  %4zu  %.4f  %.4f  %5.2fx  %.3g  %.3g  %.2e  %.2e\n",
        o.theta, o.order, o.leaf_size, o.group_size, o.split, o.core_factor, o.local_size, tb, ts,
        t_dir / (tb + ts), st.pairs, st.expansions, emax, erms);
    std::fflush(stdout);
  }
  return 0;
}
