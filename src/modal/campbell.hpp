#pragma once
/// \file
/// Campbell (fan) diagrams: modal solves over a range of rotor speeds, mode tracking across speeds
/// and mode labels (SPEC.md §2.5, thesis Figs. 2.5, 2.9).
///
/// Tracking: the modes at one speed are matched to those at the previous speed by the optimal
/// assignment (Hungarian algorithm) that maximizes the total mass-weighted modal assurance
/// criterion MAC(a, b) = |a^H M b|^2 / (a^H M a b^H M b). The tracking confidence of a step is the
/// MAC of the chosen pair (1: same shape). A few extra modes are solved at every speed so that a
/// tracked mode can be followed across a crossing with a mode above the wanted set.
///
/// Labels: the dominant family by kinetic-energy share (flatwise u, edgewise v, axial w, torsional
/// alpha) and the symmetry of the physical deformation about the mid-span (equator) plane: under
/// that mirror u, v, alpha keep their sign at s -> L - s and w, chi1, chi2 flip it (e3 reverses,
/// rotations are pseudovectors).
///
/// Usage:
///   vawt::modal::CampbellSettings cs;
///   cs.rotor_speeds = vawt::modal::sweep_speeds(0.0, 12.0, 0.1);  // [rad/s]
///   vawt::modal::CampbellResult res = vawt::modal::campbell_sweep(model, cs);
#include <string>
#include <vector>

#include "modal/eigen_solver.hpp"

namespace vawt::modal {

struct TrackedMode {
  std::vector<double> omega;       ///< natural frequency per speed [rad/s]
  std::vector<double> damping;     ///< damping ratio per speed [-]
  std::vector<double> confidence;  ///< MAC with the previous speed's shape (1 at the first) [-]
  std::vector<std::string> label;  ///< label per speed
  std::vector<ModeKind> kind;      ///< oscillatory, divergence or flutter per speed
  std::vector<int> index;          ///< per speed: its position in that speed's solved modes [-]
};

struct CampbellResult {
  std::vector<double> rotor_speed;  ///< Omega of each sweep point [rad/s]
  std::vector<TrackedMode>
      tracked;           ///< one per tracked mode, numbered by frequency at the first speed
  bool stopped = false;  ///< CampbellSettings::stop ended the sweep: fewer speeds than asked
  /// Systems (mirror classes, or the whole blade) answered by the continuation over all speeds
  /// (ModalResult::continued; 0 without CampbellSettings::continuation) [-].
  int continued = 0;
  /// With CampbellSettings::keep_modes: each speed's solve (modal.modes + extra_modes modes, with
  /// their shapes), one per rotor_speed; tracked[j] at speed k is modes[k].modes[index[k]].
  /// Empty otherwise.
  std::vector<ModalResult> modes;
};

/// Runs the sweep. Results do not depend on the thread count (each speed, or with
/// settings.continuation each fixed run of speeds, is solved independently and
/// deterministically; tracking runs serially afterwards). A speed where fewer modes converge
/// than tracked, or where an eigenpair fails its residual check, throws core::NumericalError
/// naming the speed; unstable modes (divergence, flutter) are kept and marked in
/// TrackedMode::kind.
CampbellResult campbell_sweep(const beam::BeamModel& model, const CampbellSettings& settings);

/// Mass-weighted MAC of two shapes (full 6(N+1) node vectors) [-].
double mac(const beam::BeamModel& model, const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

struct ModeLabel {
  std::string family;              ///< "flatwise", "edgewise", "axial" or "torsional"
  std::string symmetry;            ///< "symmetric", "antisymmetric" or "mixed"
  double share[4] = {0, 0, 0, 0};  ///< kinetic-energy share of u, v, w, alpha [-]
  double parity = 0.0;             ///< +1 symmetric ... -1 antisymmetric [-]
  std::string text() const { return family + " " + symmetry; }
};
ModeLabel label_mode(const beam::BeamModel& model, const Eigen::VectorXcd& shape);

}  // namespace vawt::modal
