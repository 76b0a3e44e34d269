#pragma once
/// \file
/// The outputs of `vawt-optimize`: history.csv (every evaluation: variables, objective,
/// constraint values, feasible), best.yaml (the best design as a complete config), summary.json,
/// the best design's modal study in best-modal/ (Campbell diagram with --plot) and, with
/// --verify, the aeroelastic check of the best design at the verify wind speeds (verify.csv).
///
/// Usage:
///   vawt::drivers::DesignSearch ds = vawt::drivers::load_design_search(config);
///   auto result = vawt::optimize::run_search(ds.problem, &std::cerr, nullptr);
///   vawt::drivers::write_optimize_study(ds, result, verify_runs, out, modal_out, plot, std::cerr);
#include <atomic>
#include <iosfwd>
#include <vector>

#include "io/config.hpp"
#include "io/output.hpp"
#include "io/problem_config.hpp"
#include "optimize/problem.hpp"
#include "optimize/search.hpp"

namespace vawt::drivers {

/// A design search read from a config: its Params (io) and the problem built on them.
struct DesignSearch {
  io::ProblemConfig config;      ///< the Params as read (and the case they came from)
  optimize::Problem problem;     ///< the problem built on them
  io::LoadOptions load_options;  ///< where the config's data files are looked for
  /// best.yaml of an evaluated design: the config with its variables and choices set, the modal
  /// sweep over the band and overspeed (io::design_yaml).
  std::string best_yaml(const optimize::Evaluation& e) const;
  /// That config, read back as a case (what vawt-modal and vawt-transient would run).
  io::Case best_case(const optimize::Evaluation& e) const;
};

/// Reads the config's optimize section (io::load_problem), applies the command line's search
/// options (io::apply_overrides) and builds the problem.
DesignSearch load_design_search(const std::string& config_path, const io::LoadOptions& options = {},
                                const io::Overrides& overrides = {});

struct VerifyRun {
  double wind_speed = 0.0;         ///< U_inf [m/s]
  double tsr = 0.0;                ///< R Omega / U_inf [-]
  double cp = 0.0;                 ///< after the start-up revolutions [-]
  double root_te_vibratory = 0.0;  ///< [Pa]
  double equator_u_mean = 0.0;     ///< [m]
  double root_tau_mean = 0.0;      ///< [N]
  bool partial = false;            ///< stopped by SIGINT before the end of the run
};

/// Runs the aeroelastic model on the best design at the verify wind speeds (the config's wind if
/// none are given). Throws core::InputError if the config has no aero section. `stop` (may be
/// null) ends the current run after its step and skips the remaining speeds; the runs done are
/// returned, the last one marked partial.
std::vector<VerifyRun> verify_design(const DesignSearch& ds, const optimize::Evaluation& best,
                                     bool progress, const std::atomic<bool>* stop = nullptr);

/// Writes every output into `out`; the best design's modal study goes into `modal_out`.
void write_optimize_study(const DesignSearch& ds, const optimize::SearchResult& r,
                          const std::vector<VerifyRun>& verify, io::Staging& out,
                          io::Staging& modal_out, bool plot, std::ostream& log);

/// The one-line description of what limits the best design (for messages): the constraint with
/// the largest value, e.g. "margin: 7.3 % < 10 % (mode 2 against 3P at 55 rpm)".
std::string limiting_constraint(const optimize::Problem& p, const optimize::Evaluation& e);

}  // namespace vawt::drivers
