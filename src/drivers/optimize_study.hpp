#pragma once
/// \file
/// The outputs of `vawt-optimize`: history.csv (every evaluation: variables, objective,
/// constraint values, feasible), best.yaml (the best design as a complete config), summary.json,
/// the best design's modal study in best-modal/ (Campbell diagram with --plot) and, with
/// --verify, the aeroelastic check of the best design at the verify wind speeds (verify.csv).
///
/// Usage:
///   auto problem = vawt::optimize::load_problem(config);
///   auto result = vawt::optimize::run_search(problem, &std::cerr, nullptr);
///   vawt::app::write_optimize_study(problem, result, verify_runs, out, plot, std::cerr);
#include <iosfwd>
#include <vector>

#include "io/output.hpp"
#include "optimize/problem.hpp"
#include "optimize/search.hpp"

namespace vawt::app {

struct VerifyRun {
  double wind_speed = 0.0, tsr = 0.0, cp = 0.0;
  double root_te_vibratory = 0.0;  ///< [Pa]
  double equator_u_mean = 0.0;     ///< [m]
  double root_tau_mean = 0.0;      ///< [N]
};

/// Runs the aeroelastic model on the best design at the verify wind speeds (the config's wind if
/// none are given). Throws core::InputError if the config has no aero section.
std::vector<VerifyRun> verify_design(const optimize::Problem& p, const optimize::Evaluation& best,
                                     bool progress);

/// Writes every output into `out`; the best design's modal study goes into `modal_out`.
void write_optimize_study(const optimize::Problem& p, const optimize::SearchResult& r,
                          const std::vector<VerifyRun>& verify, io::Staging& out,
                          io::Staging& modal_out, bool plot, std::ostream& log);

/// The one-line description of what limits the best design (for messages): the constraint with
/// the largest value, e.g. "margin: 7.3 % < 10 % (mode 2 against 3P at 55 rpm)".
std::string limiting_constraint(const optimize::Problem& p, const optimize::Evaluation& e);

}  // namespace vawt::app
