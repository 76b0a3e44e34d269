#pragma once
/// \file
/// The NLopt search behind `vawt-optimize`: per combination of the choice keys, a global stage
/// (DIRECT-L, ISRES or CRS2 on the penalized objective, or multistart: a seeded uniform sample,
/// or mlsl: a seeded scrambled Halton sample, the local runs started first from the samples no
/// better sample lies within MLSL's critical distance of, then from the others)
/// and then a local one from its best point (COBYLA with the constraints as such, or BOBYQA on
/// the penalized objective; with gradients (Problem::evaluate's, issue 12 item 2) SLSQP, MMA or
/// CCSAQ with the constraints as such, one per mode-harmonic pair; after multistart from each
/// sample in turn, best first, while the budget lasts), over the variables scaled to [0, 1].
/// Every evaluation is kept (in order) for history.csv; a gradient evaluation counts as one.
///
/// Penalized objective: scaled objective + 10 sum max(0, g_i); a design that cannot be built or
/// solved scores 1e3. The best design is the feasible one of smallest objective, or, if none is
/// feasible, the one of smallest total violation.
///
/// Usage:
///   vawt::optimize::SearchResult r = vawt::optimize::run_search(problem, &std::cerr, nullptr);
#include <atomic>
#include <iosfwd>
#include <string>
#include <vector>

#include "optimize/problem.hpp"

namespace vawt::optimize {

struct SearchResult {
  std::vector<Evaluation> history;  ///< every evaluation, in order
  std::vector<std::string> stage;   ///< "start", "global" or "local", per evaluation
  int best = -1;                    ///< index into history
  bool feasible = false;            ///< the best design meets every constraint
  bool stopped = false;             ///< ended early by `stop`
  double seconds = 0.0;             ///< wall time [s]
  const Evaluation& best_evaluation() const { return history.at(static_cast<std::size_t>(best)); }
};

/// Runs the search. `log` (may be null) gets a line per improvement of the best design.
/// Sets problem.objective_reference from the start design. Deterministic for a given seed.
SearchResult run_search(Problem& problem, std::ostream* log, const std::atomic<bool>* stop);

/// mlsl's sample (issue 12 item 2): `count` points of the randomly scrambled Halton sequence in
/// the unit box of n <= 26 dimensions (the radical inverse in the d-th prime base with its digits
/// permuted, 0 kept, one seeded permutation per dimension: Braaten & Weller 1979, J. Comput.
/// Phys. 33, 249), indices 1..count. A low-discrepancy sequence: the first b^m points put one
/// point in each of the b^m equal intervals of dimension d (base b), whatever the permutation;
/// another seed, other permutations. std::invalid_argument for n > 26.
std::vector<std::vector<double>> low_discrepancy_points(std::size_t n, int count, unsigned seed);

/// MLSL's critical distance in the unit box of n dimensions after `count` samples (Rinnooy Kan &
/// Timmer 1987, Math. Program. 39, 57, eq. for r_k with the box's measure 1):
/// r = pi^-1/2 (Gamma(1 + n/2) sigma ln N / N)^(1/n) with sigma = 4 (the ball of radius r holds
/// sigma ln N / N of the box's volume: about sigma ln N samples expected in it). 0 for count < 2.
double mlsl_critical_distance(std::size_t n, int count);

/// True if a is a better design than b (feasible first, then objective, then violation).
bool better(const Evaluation& a, const Evaluation& b);

}  // namespace vawt::optimize
