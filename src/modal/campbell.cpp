#include "modal/campbell.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>

#ifdef VAWT_HAVE_OPENMP
#include <omp.h>
#endif

#include "core/error.hpp"
#include "core/units.hpp"
#include "modal/detail/block_product.hpp"
#include "modal/detail/hungarian.hpp"

namespace vawt::modal {

namespace {
/// M x for a complex x on the interior (D) dofs, with the real sparse M.
Eigen::VectorXcd mass_times(const beam::BeamModel& model, const Eigen::VectorXcd& x_full) {
  const Eigen::Index nD = model.nD();
  Eigen::VectorXcd out(nD);
  out.real() = model.M * x_full.segment(6, nD).real();
  out.imag() = model.M * x_full.segment(6, nD).imag();
  return out;
}
double mac_with(const Eigen::VectorXcd& a, const Eigen::VectorXcd& Ma, const Eigen::VectorXcd& b,
                const Eigen::VectorXcd& Mb) {
  const std::complex<double> ab = a.dot(Mb);  // a^H M b
  return std::norm(ab) / (a.dot(Ma).real() * b.dot(Mb).real());
}
}  // namespace

double mac(const beam::BeamModel& model, const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const Eigen::Index nD = model.nD();
  return mac_with(a.segment(6, nD), mass_times(model, a), b.segment(6, nD), mass_times(model, b));
}

namespace {
/// What label_mode needs of a model besides the shape, computed once per sweep: the lumped
/// (diagonal) masses per node and component, and each node's mirror image s -> L - s as a node
/// k and a linear weight w between nodes k and k + 1.
struct LabelTables {
  Eigen::VectorXd mdiag;         ///< consistent-mass diagonal at all 6(N+1) dofs (0 at the hubs)
  std::vector<int> mirror_k;     ///< per node: the element the mirror point lies in [-]
  std::vector<double> mirror_w;  ///< per node: its position in that element, 0 to 1 [-]
  explicit LabelTables(const beam::BeamModel& model) {
    const int n = model.elements();
    const double L = model.length();
    mdiag = Eigen::VectorXd::Zero(6 * (n + 1));
    mdiag.segment(6, model.nD()) = model.M.diagonal();
    // On a mesh symmetric about mid-span the mirror of node i is node N - i; otherwise
    // interpolate linearly.
    const auto& sn = model.s_node;
    mirror_k.resize(static_cast<std::size_t>(n + 1));
    mirror_w.resize(mirror_k.size());
    for (int i = 0; i <= n; ++i) {
      const double s = L - sn[static_cast<std::size_t>(i)];
      if (std::abs(sn[static_cast<std::size_t>(n - i)] - s) <= 1e-12 * L) {
        mirror_k[static_cast<std::size_t>(i)] = std::min(n - i, n - 1);
        mirror_w[static_cast<std::size_t>(i)] = n - i == n ? 1.0 : 0.0;
        continue;
      }
      auto it = std::upper_bound(sn.begin() + 1, sn.end() - 1, s);
      const auto k = static_cast<int>(it - sn.begin()) - 1;
      mirror_k[static_cast<std::size_t>(i)] = k;
      mirror_w[static_cast<std::size_t>(i)] =
          (s - sn[static_cast<std::size_t>(k)]) /
          (sn[static_cast<std::size_t>(k + 1)] - sn[static_cast<std::size_t>(k)]);
    }
  }
};

ModeLabel label_with(const LabelTables& tab, const Eigen::VectorXcd& shape) {
  const auto n = static_cast<int>(tab.mirror_k.size()) - 1;
  const Eigen::VectorXd& mdiag = tab.mdiag;
  const int comps[4] = {beam::kU, beam::kV, beam::kW, beam::kAlpha};
  const double parity_sign[6] = {+1.0, -1.0, +1.0, -1.0, -1.0, +1.0};  // u chi1 v chi2 w alpha
  ModeLabel lab;
  double total = 0.0;
  for (int c = 0; c < 4; ++c) {
    double e = 0.0;
    for (int i = 0; i <= n; ++i)
      e += mdiag(6 * i + comps[c]) * std::norm(shape(6 * i + comps[c]));
    lab.share[c] = e;
    total += e;
  }
  int best = 0;
  for (int c = 0; c < 4; ++c) {
    lab.share[c] /= total;
    if (lab.share[c] > lab.share[best]) best = c;
  }
  static const char* kFamily[4] = {"flatwise", "edgewise", "axial", "torsional"};
  lab.family = kFamily[best];
  // Parity: correlate each component with its mirror image s -> L - s.
  std::complex<double> corr = 0.0;
  double norm = 0.0;
  for (int i = 0; i <= n; ++i) {
    const int k = tab.mirror_k[static_cast<std::size_t>(i)];
    const double w = tab.mirror_w[static_cast<std::size_t>(i)];
    for (int c = 0; c < 6; ++c) {
      const double m = mdiag(6 * i + c);
      const std::complex<double> x = shape(6 * i + c);
      const std::complex<double> xm = (1.0 - w) * shape(6 * k + c) + w * shape(6 * (k + 1) + c);
      corr += m * parity_sign[c] * x * std::conj(xm);
      norm += m * std::norm(x);
    }
  }
  lab.parity = norm > 0.0 ? corr.real() / norm : 0.0;
  lab.symmetry = lab.parity > 0.5 ? "symmetric" : (lab.parity < -0.5 ? "antisymmetric" : "mixed");
  return lab;
}
}  // namespace

ModeLabel label_mode(const beam::BeamModel& model, const Eigen::VectorXcd& shape) {
  return label_with(LabelTables(model), shape);
}

CampbellResult campbell_sweep(const beam::BeamModel& model, const CampbellSettings& settings) {
  CampbellResult out;
  out.rotor_speed = settings.rotor_speeds;
  const auto ns = static_cast<long>(out.rotor_speed.size());
  std::vector<ModalResult> results(out.rotor_speed.size());
  std::vector<std::vector<std::string>> labels(out.rotor_speed.size());
  std::vector<char> finished(out.rotor_speed.size(), 0);
  ModalSettings ms = settings.modal;
  ms.modes = settings.modal.modes + settings.extra_modes;

  // Work items: single speeds, or with continuation runs of continuation_chunk speeds (fixed
  // boundaries, each run started cold: the thread count only decides who solves which run).
  const long chunk =
      settings.continuation && !settings.dense ? std::max(1, settings.continuation_chunk) : 1;
  const long items = (ns + chunk - 1) / chunk;
  std::exception_ptr failure;
  const LabelTables label_tables(model);
#ifdef VAWT_HAVE_OPENMP
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
#pragma omp parallel num_threads(threads)
#endif
  {
    std::unique_ptr<SparseModalSolver> solver;
    if (!settings.dense) solver = std::make_unique<SparseModalSolver>(model);
#ifdef VAWT_HAVE_OPENMP
#pragma omp for schedule(dynamic, 1)
#endif
    for (long item = 0; item < items; ++item) {
      if (settings.stop != nullptr && settings.stop->load()) continue;
      try {
        if (solver) solver->set_continuation(chunk > 1);  // forgets the previous run
        for (long k = item * chunk; k < std::min(ns, (item + 1) * chunk); ++k) {
          const double omega = out.rotor_speed[static_cast<std::size_t>(k)];
          ModalResult& r = results[static_cast<std::size_t>(k)];
          r = settings.dense ? solve_dense(model, omega, ms) : solver->solve(omega, ms);
          for (const Mode& m : r.modes) {
            labels[static_cast<std::size_t>(k)].push_back(label_with(label_tables, m.shape).text());
          }
          finished[static_cast<std::size_t>(k)] = 1;
        }
      } catch (...) {
#ifdef VAWT_HAVE_OPENMP
#pragma omp critical
#endif
        if (!failure) failure = std::current_exception();
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
  if (settings.stop != nullptr && settings.stop->load()) {
    // Stopped: keep the speeds before the first one left unsolved (the loop's dynamic schedule
    // may have solved a few beyond it; tracking needs an unbroken run of speeds).
    long done = 0;
    while (done < ns && finished[static_cast<std::size_t>(done)] != 0)
      ++done;
    results.resize(static_cast<std::size_t>(done));
    out.rotor_speed.resize(static_cast<std::size_t>(done));
    out.stopped = true;
  }
  const auto solved = static_cast<long>(results.size());

  const int nt = settings.modal.modes;
  for (const auto& r : results) {
    if (static_cast<int>(r.modes.size()) < nt) {
      throw core::NumericalError("Campbell sweep: only " + std::to_string(r.modes.size()) +
                                 " modes converged at " +
                                 core::format_number(core::rad_s_to_rpm(r.rotor_speed)) + " rpm, " +
                                 std::to_string(nt) + " wanted");
    }
  }
  out.tracked.resize(static_cast<std::size_t>(nt));
  // The MACs of a speed as block products (one sparse product with the candidates' real and
  // imaginary parts side by side, one complex GEMM with the previous tracked shapes) instead of
  // one product and dot per pair: the same sums, rounded in another order.
  const Eigen::Index nD = model.nD();
  Eigen::MatrixXd prev(nD, 2 * nt);  // [Re, Im] of the tracked shapes' D rows, previous speed
  Eigen::VectorXd prev_n(nt);        // their x^H M x
  Eigen::MatrixXd parts, Mparts;
  for (long k = 0; k < solved; ++k) {
    const ModalResult& r = results[static_cast<std::size_t>(k)];
    std::vector<int> pick(static_cast<std::size_t>(nt));
    std::vector<double> conf(static_cast<std::size_t>(nt), 1.0);
    const auto nc = static_cast<Eigen::Index>(r.modes.size());
    parts.resize(nD, 2 * nc);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const auto x = r.modes[static_cast<std::size_t>(c)].shape.segment(6, nD);
      parts.col(c) = x.real();
      parts.col(nc + c) = x.imag();
    }
    Mparts = detail::block_product(model.M, parts);
    Eigen::VectorXd cand_n(nc);  // x^H M x = xr^T M xr + xi^T M xi
    for (Eigen::Index c = 0; c < nc; ++c)
      cand_n(c) = parts.col(c).dot(Mparts.col(c)) + parts.col(nc + c).dot(Mparts.col(nc + c));
    if (k == 0) {
      for (int j = 0; j < nt; ++j)
        pick[static_cast<std::size_t>(j)] = j;
    } else {
      // a^H M b from one real product of the parts: [ar ai]^T [Mbr Mbi]
      const Eigen::MatrixXd W = prev.transpose() * Mparts;
      Eigen::MatrixXd macs(nt, nc);
      for (int j = 0; j < nt; ++j) {
        for (Eigen::Index c = 0; c < nc; ++c) {
          const std::complex<double> ab(W(j, c) + W(nt + j, nc + c), W(j, nc + c) - W(nt + j, c));
          macs(j, c) = std::norm(ab) / (prev_n(j) * cand_n(c));
        }
      }
      pick = detail::min_cost_assignment(1.0 - macs.array());
      for (int j = 0; j < nt; ++j)
        conf[static_cast<std::size_t>(j)] = macs(j, pick[static_cast<std::size_t>(j)]);
    }
    for (int j = 0; j < nt; ++j) {
      const int c = pick[static_cast<std::size_t>(j)];
      const Mode& m = r.modes[static_cast<std::size_t>(c)];
      TrackedMode& t = out.tracked[static_cast<std::size_t>(j)];
      t.omega.push_back(m.omega);
      t.damping.push_back(m.damping_ratio);
      t.confidence.push_back(conf[static_cast<std::size_t>(j)]);
      t.kind.push_back(m.kind);
      t.label.push_back(labels[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)]);
      t.index.push_back(c);
      prev.col(j) = parts.col(c);
      prev.col(nt + j) = parts.col(nc + c);
      prev_n(j) = cand_n(c);
    }
  }
  for (const ModalResult& r : results)
    out.continued += r.continued;
  if (settings.keep_modes) out.modes = std::move(results);
  return out;
}

}  // namespace vawt::modal
