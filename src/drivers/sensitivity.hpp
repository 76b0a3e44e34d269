#pragma once
/// \file
/// Eigenvalue sensitivities behind `vawt-modal --sensitivity KEY`: the derivative of every mode at
/// the operating speed with respect to numeric config values (io/config_keys.hpp), written to
/// sensitivities.csv (issue 12, item 1).
///
/// Method (modal/sensitivity.hpp): the exact eigenvalue derivative of the quadratic pencil from
/// the right and left eigenvectors of the operating-speed solve, with dQ/dp
/// - analytic for the rotor speed (rotor.rotor_speed_rpm): dC/dOmega = C1, dKd/dOmega =
///   2 Omega (KD1 + KDD1), times dOmega/drpm = 2 pi / 60;
/// - for a section key (section.*: material, wall, chord, spar, stations[i].*, direct constants
///   and overrides) of a blade: exact derivatives of the assembled matrices, the loads and the
///   static prestress for given derivatives of the section constants (beam/model_derivative.hpp:
///   forward mode through the element blocks, the static solve differentiated directly, one
///   solve per key), the section constants' derivatives themselves the central difference of the
///   section calculator alone (section::build_sections at p +- h, no model built, no static
///   solve): method analytic_of_central_difference_of_sections. Its error: the constants'
///   truncation (h/p)^2 = 1e-8 relative, none for constants linear or quadratic in the key (a
///   modulus, a direct stiffness or mass), round-off 1e-16 / 1e-4 = 1e-12;
/// - semi-analytic for every other key (geometry, structure values, a whole rotor's
///   keys, section keys of a rotor): the central difference of the ASSEMBLED matrices of two
///   models rebuilt from the config with the value at p +- h (sections, geometry, mesh, mass and
///   the re-solved static prestress KDD1 all rebuilt), h = kRelativeStep |p|; for p = 0 (the edge
///   of a range, e.g. a non-structural mass) the one-sided second-order difference from p, p + h,
///   p + 2h with h = kAbsoluteStep (in the key's unit: meant for keys of order 1, m, kg/m or a
///   ratio). One pair of assemblies per key, no eigen solve: the matrices are smooth in p, so the
///   difference's truncation error is of order (h/p)^2 = 1e-8 relative and its round-off of order
///   1e-16 / 1e-4 = 1e-12; the eigenvalue formula itself is exact.
/// A whole rotor (rotor.tower) is differentiated the same way on its mixed system (the rotor
/// model rebuilt from the perturbed blade and rotor options, its prestress re-solved).
/// Crossings and repeated eigenvalues: modal::kDegenerateGap; such rows carry the mean of the
/// cluster's derivative and degenerate = 1.
///
/// Usage:
///   vawt::drivers::SensitivityStudy d = vawt::drivers::run_sensitivities(config, overrides, c,
///                                                                        study,
///                                                                        {"section.chord_m"});
///   vawt::drivers::write_sensitivities_csv(d, out.file("sensitivities.csv"));
#include <string>
#include <vector>

#include "beam/mixed_system.hpp"
#include "drivers/modal_study.hpp"
#include "io/config.hpp"
#include "io/config_keys.hpp"

namespace vawt::drivers {

/// Relative step of the matrices' central difference [-] and the step for a value of 0 [the
/// key's unit] (see the file comment).
inline constexpr double kRelativeStep = 1e-4;
inline constexpr double kAbsoluteStep = 1e-6;

struct KeySensitivity {
  std::string key;
  double value = 0.0;  ///< the config's value [the key's unit]
  double step = 0.0;   ///< h of the matrices' or the section constants' difference (0: analytic)
                       ///< [the key's unit]
  /// analytic, analytic_of_central_difference_of_sections (analytic_of_forward_... for a value
  /// of 0), central_difference_of_matrices, forward_difference_of_matrices
  std::string method;
  std::vector<double> dfreq_hz;  ///< d f / d value per mode [Hz per the key's unit]
  std::vector<double> ddamping;  ///< d zeta / d value per mode [- per the key's unit]
  std::vector<bool> degenerate;  ///< the mode is in a cluster (the cluster mean's derivative)
};

/// The sensitivities at one rotor speed: its modes (numbered by frequency, as resonance.csv) and
/// every key's derivatives.
struct SpeedSensitivity {
  double rpm = 0.0;             ///< [rpm]
  std::vector<double> freq_hz;  ///< [Hz]
  std::vector<std::string> label;
  std::vector<KeySensitivity> keys;
};

struct SensitivityStudy {
  std::vector<SpeedSensitivity> speeds;
  double seconds = 0.0;  ///< wall time of the sensitivities [s]
};

/// Checks the keys before a run: each a number of the structural model (io::config_number), no
/// key twice (core::InputError naming --sensitivity and the key).
void check_sensitivity_keys(const io::Case& c, const std::vector<std::string>& keys);

/// The case of `config_path` with the values of `set` (--set KEY=VALUE) in place of the config's
/// (io::load_case_with; load_case when `set` is empty).
io::Case load_case_set(const std::string& config_path, const std::vector<io::KeyValue>& set);

/// The sensitivities of the study's operating modes, or, with `rpm` given (--sensitivity-rpm),
/// of the modes solved at each of those speeds [rpm] (the operating-speed solve's settings).
/// `c` is the case as run (overrides applied), `o` the overrides and `set` the values set on the
/// command line (--set), applied to the perturbed cases as well. The matrices' derivatives are
/// made once per key and serve every speed.
SensitivityStudy run_sensitivities(const io::Case& c, const io::Overrides& o, const ModalStudy& s,
                                   const std::vector<std::string>& keys,
                                   const std::vector<io::KeyValue>& set = {},
                                   const std::vector<double>& rpm = {});

/// The derivative of the speed-independent matrices for one key (see the file comment): the
/// analytic path where it exists, or with `difference_of_matrices` the central (one-sided at 0)
/// difference of the assembled matrices of rebuilt models for any key (the cross-check). The
/// rotor speed gives method "analytic" and an empty system (modal::pencil_rotor_speed_derivative
/// takes its place).
struct SystemDerivative {
  beam::MixedSystem system;  ///< d/dp of the study's system's blocks [per the key's unit]
  std::string method;
  double value = 0.0;  ///< [the key's unit]
  double step = 0.0;   ///< [the key's unit]
};
SystemDerivative system_derivative(const io::Case& c, const io::Overrides& o, const ModalStudy& s,
                                   const std::string& key,
                                   const std::vector<io::KeyValue>& set = {},
                                   bool difference_of_matrices = false);

/// sensitivities.csv: one row per speed, key and mode.
void write_sensitivities_csv(const SensitivityStudy& d, const std::string& path);

}  // namespace vawt::drivers
