#pragma once
/// \file
/// The far-field velocity sum of the free-vortex model behind one interface, so that an
/// accelerated Biot-Savart sum (a tree code, a fast multipole method) can replace the direct one
/// without touching the model.
///
/// Each step the model collects the filaments of the older wake (every wake row's spanwise and
/// trailing filaments, not the bound ring of the current step, which aero/circulation.hpp solves
/// for) as a FilamentSet (aero/biot_savart.hpp: start points, r0, Gamma, core radius) and calls
/// build() once; add_velocities() then adds the induced velocity
///     u(P) = sum over filaments of u_reg(P; A, B, Gamma, rc)        (SPEC.md §3 eq. 3.13)
/// at the blade's load points and at every wake node. Inertial frame <i, j, k>, positions [m],
/// velocities [m/s].
///
/// Contract for an implementation: build() may keep a copy or a structure derived from the
/// filaments; take() (what the model calls) may instead take the set's storage; add_velocities() is
/// const and called from one thread, using up to `threads` OpenMP threads itself; it adds into u
/// (never overwrites) and returns the filament-point interactions it evaluated (for an approximate
/// sum, the pair interactions plus the expansions' evaluations: a work count for the benchmarks).
/// An approximation must say its error bound in its header; the model's results are then not
/// bit-identical to DirectSum's.
///
/// DirectSum is the exact sum, each target's sum taken in filament order whatever the thread
/// count (results independent of it, bit for bit), the reference; TreeSum (aero/tree_code.hpp)
/// the Barnes-Hut tree code. VortexModel owns the one AeroParams::wake_sum names.
///
/// Usage:
///   auto far = std::make_unique<vawt::aero::DirectSum>();
///   far->build(filaments);
///   far->add_velocities(x, y, z, n, u, threads);
///   vawt::aero::VortexModel model(params, op, std::move(far));
#include <Eigen/Core>
#include <chrono>
#include <cstddef>
#include <memory>
#include <utility>

#include "aero/biot_savart.hpp"

namespace vawt::aero {

/// What a far field has done since it was made (summed over builds and calls).
struct FarFieldStats {
  double build_seconds = 0.0;  ///< wall time in build()/take() [s]
  double sum_seconds = 0.0;    ///< wall time in add_velocities() [s]
  double pairs = 0.0;          ///< filament-point kernel evaluations [-]
  double expansions = 0.0;     ///< cell-expansion evaluations (tree code) [-]
  long builds = 0;             ///< build()/take() calls [-]
  FarFieldStats& operator+=(const FarFieldStats& o) {
    build_seconds += o.build_seconds;
    sum_seconds += o.sum_seconds;
    pairs += o.pairs;
    expansions += o.expansions;
    builds += o.builds;
    return *this;
  }
};

class FarField {
 public:
  virtual ~FarField() = default;
  /// Takes this step's far-wake filaments (replacing the previous step's).
  virtual void build(const FilamentSet& filaments) = 0;
  /// The same, allowed to take the set's storage (the model's own set, refilled every step: no
  /// copy). The set is left valid but unspecified. Default: build(filaments).
  virtual void take(FilamentSet&& filaments) { build(filaments); }
  /// Adds the induced velocity at n targets (x, y, z arrays [m]) into u (3 x n [m/s], a column
  /// per target) with `threads` OpenMP threads (0: default); returns the interactions evaluated.
  virtual double add_velocities(const double* x, const double* y, const double* z, std::size_t n,
                                Eigen::Matrix3Xd& u, int threads) const = 0;
  /// The same sum for the few targets whose velocities enter the model's results directly (the
  /// blade's load points: VortexModel), which an approximation may sum more accurately than the
  /// wake's nodes (TreeSum: at TreeOptions::theta_accurate). Default: add_velocities.
  virtual double add_velocities_accurate(const double* x, const double* y, const double* z,
                                         std::size_t n, Eigen::Matrix3Xd& u, int threads) const {
    return add_velocities(x, y, z, n, u, threads);
  }
  /// Filaments held.
  virtual std::size_t size() const = 0;
  /// A copy of this far field, filaments included (VortexModel is copyable).
  virtual std::unique_ptr<FarField> clone() const = 0;
  /// Work and time since construction (default: none recorded).
  virtual FarFieldStats stats() const { return {}; }

 protected:
  FarField() = default;
  FarField(const FarField&) = default;
  FarField& operator=(const FarField&) = default;
};

/// The direct O(targets x filaments) sum of FilamentSet::add_velocities.
class DirectSum final : public FarField {
 public:
  void build(const FilamentSet& filaments) override {
    filaments_ = filaments;
    ++stats_.builds;
  }
  /// Swaps the storage: no copy, and the caller keeps the previous step's buffers to refill.
  void take(FilamentSet&& filaments) override {
    std::swap(filaments_, filaments);
    ++stats_.builds;
  }
  double add_velocities(const double* x, const double* y, const double* z, std::size_t n,
                        Eigen::Matrix3Xd& u, int threads) const override {
    const auto t0 = std::chrono::steady_clock::now();
    const double k = filaments_.add_velocities(x, y, z, n, u, threads);
    stats_.sum_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats_.pairs += k;
    return k;
  }
  std::size_t size() const override { return filaments_.size(); }
  std::unique_ptr<FarField> clone() const override { return std::make_unique<DirectSum>(*this); }
  FarFieldStats stats() const override { return stats_; }
  const FilamentSet& filaments() const { return filaments_; }

 private:
  FilamentSet filaments_;
  mutable FarFieldStats stats_;  ///< add_velocities is const and called from one thread
};

}  // namespace vawt::aero
