#include "optimize/search.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "core/units.hpp"

namespace vawt::optimize {

bool better(const Evaluation& a, const Evaluation& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (a.feasible) return a.scaled < b.scaled;
  const double va = a.violation(), vb = b.violation();
  if (va != vb) return va < vb;
  return a.scaled < b.scaled;
}

namespace {

constexpr double kPenalty = 10.0;
constexpr double kFailed = 1e3;

struct Context {
  Problem* problem = nullptr;
  SearchResult* result = nullptr;
  std::ostream* log = nullptr;
  const std::atomic<bool>* stop = nullptr;
  nlopt::opt* opt = nullptr;
  int combination = 0;
  std::string stage;
  bool gradient = false;  ///< a gradient stage: evaluations carry their derivatives
  int budget_left = 0;
  std::map<std::vector<double>, std::size_t> cache;  ///< scaled point -> history index
  /// An exception from an evaluation that is not a documented design failure (a bug): NLopt's
  /// wrapper would turn it into a generic failure, so it is kept here, the stage is stopped and
  /// it is rethrown after NLopt returns.
  std::exception_ptr bug;
};

std::vector<double> to_physical(const Problem& p, const std::vector<double>& u) {
  std::vector<double> x(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const Variable& v = p.variables[i];
    x[i] = v.lower + std::clamp(u[i], 0.0, 1.0) * (v.upper - v.lower);
  }
  return x;
}

std::vector<double> to_scaled(const Problem& p, const std::vector<double>& x) {
  std::vector<double> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Variable& v = p.variables[i];
    u[i] = (x[i] - v.lower) / (v.upper - v.lower);
  }
  return u;
}

void report(Context& c, const Evaluation& e, std::size_t index) {
  if (!c.log) return;
  auto& os = *c.log;
  os << "vawt-optimize: eval " << index + 1 << " (" << c.stage;
  if (c.problem->combinations().size() > 1) os << ", combination " << c.combination + 1;
  os << "): objective " << core::format_number(e.objective) << ", mass "
     << core::format_number(e.mass) << " kg, min margin "
     << core::format_number(e.min_margin_percent) << " %, "
     << (e.feasible ? std::string("feasible") : "violation " + core::format_number(e.violation()))
     << "\n";
}

const Evaluation& evaluate(Context& c, const std::vector<double>& u) {
  auto it = c.cache.find(u);
  if (it != c.cache.end()) {
    const Evaluation& old = c.result->history[it->second];
    // a point seen without gradients is evaluated again (and counted) when a gradient is needed
    if (!c.gradient || old.has_gradient || !old.ok) return old;
  }
  Evaluation e;
  try {
    e = c.problem->evaluate(to_physical(*c.problem, u), c.combination, c.gradient);
  } catch (...) {
    c.bug = std::current_exception();
    if (c.opt) c.opt->force_stop();
    throw;
  }
  const std::size_t index = c.result->history.size();
  const bool improved = c.result->best < 0 || better(e, c.result->best_evaluation());
  c.result->history.push_back(std::move(e));
  c.result->stage.push_back(c.stage);
  c.cache[u] = index;
  --c.budget_left;
  if (improved) {
    c.result->best = static_cast<int>(index);
    report(c, c.result->history[index], index);
  }
  if ((c.stop && c.stop->load()) || c.budget_left <= 0) {
    if (c.stop && c.stop->load()) c.result->stopped = true;
    if (c.opt) c.opt->force_stop();
  }
  return c.result->history[index];
}

double penalized(const Evaluation& e) {
  if (!e.ok) return kFailed;
  return e.scaled + kPenalty * e.violation();
}

double objective_fn(const std::vector<double>& u, std::vector<double>& /*grad*/, void* data) {
  return penalized(evaluate(*static_cast<Context*>(data), u));
}

double plain_objective_fn(const std::vector<double>& u, std::vector<double>& grad, void* data) {
  Context& c = *static_cast<Context*>(data);
  const Evaluation& e = evaluate(c, u);
  for (std::size_t i = 0; i < grad.size(); ++i) {  // d/du = d/dx (upper - lower)
    const Variable& v = c.problem->variables[i];
    grad[i] = e.has_gradient ? e.dscaled[i] * (v.upper - v.lower) : 0.0;
  }
  return e.ok ? e.scaled : kFailed;
}

/// COBYLA's constraints: the margin per mode and harmonic, then the other constraints.
std::size_t cobyla_constraint_count(const Problem& p) {
  const std::size_t pairs =
      p.constraint_enabled(0)
          ? static_cast<std::size_t>(p.constraints.modes * p.constraints.harmonics)
          : 1;
  return pairs + constraint_names().size() - 1;
}

void constraints_fn(unsigned m, double* result, unsigned n, const double* u, double* grad,
                    void* data) {
  Context& c = *static_cast<Context*>(data);
  const Evaluation& e = evaluate(c, std::vector<double>(u, u + n));
  const std::size_t others = constraint_names().size() - 1;
  const std::size_t pairs = m - others;
  const bool own = e.margin_g.size() == pairs;
  for (std::size_t i = 0; i < pairs; ++i) {
    // a design with fewer tracked modes than asked repeats the aggregate
    result[i] = !e.ok ? 1.0 : own ? e.margin_g[i] : e.g[0];
  }
  for (std::size_t i = 0; i < others; ++i)
    result[pairs + i] = e.ok ? e.g[1 + i] : 1.0;
  if (!grad) return;
  // row k of the Jacobian: d result[k] / du, d/du = d/dx (upper - lower)
  for (std::size_t k = 0; k < m; ++k) {
    const std::vector<double>* d = nullptr;
    if (e.has_gradient) {
      d = k < pairs ? (own ? &e.dmargin_g[k] : &e.dg[0]) : &e.dg[1 + k - pairs];
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Variable& v = c.problem->variables[i];
      grad[k * n + i] = d ? (*d)[i] * (v.upper - v.lower) : 0.0;
    }
  }
}

nlopt::algorithm local_algorithm(const std::string& name) {
  if (name == "cobyla") return nlopt::LN_COBYLA;
  if (name == "slsqp") return nlopt::LD_SLSQP;
  if (name == "mma") return nlopt::LD_MMA;
  if (name == "ccsaq") return nlopt::LD_CCSAQ;
  return nlopt::LN_BOBYQA;
}

/// Multistart's sample: `count` points uniform in the scaled box (a seeded Mersenne twister:
/// the same seed, the same points).
std::vector<std::vector<double>> sample_points(std::size_t n, int count, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<std::vector<double>> out(static_cast<std::size_t>(std::max(0, count)));
  for (auto& u : out) {
    u.resize(n);
    for (double& ui : u)
      ui = uni(gen);
  }
  return out;
}

/// The MLSL start order of `order` (the samples, sorted best first): the samples with no better
/// sample (better()) within `radius` of them in the scaled box, best first (Rinnooy Kan &
/// Timmer's rule: one local run per cluster), then the others, best first (the budget left after
/// the clusters' runs goes to them, as multistart's would).
std::vector<std::size_t> mlsl_order(const Problem& p, const std::vector<Evaluation>& history,
                                    const std::vector<std::size_t>& order, double radius) {
  std::vector<std::vector<double>> u;
  for (std::size_t i : order)
    u.push_back(to_scaled(p, history[i].x));
  std::vector<std::size_t> starts, rest;
  for (std::size_t k = 0; k < order.size(); ++k) {
    bool covered = false;
    for (std::size_t j = 0; j < k && !covered; ++j) {  // the better samples
      if (!better(history[order[j]], history[order[k]])) continue;
      double d2 = 0.0;
      for (std::size_t i = 0; i < u[k].size(); ++i)
        d2 += (u[k][i] - u[j][i]) * (u[k][i] - u[j][i]);
      covered = d2 < radius * radius;
    }
    (covered ? rest : starts).push_back(order[k]);
  }
  starts.insert(starts.end(), rest.begin(), rest.end());
  return starts;
}

nlopt::algorithm global_algorithm(const std::string& name) {
  if (name == "direct-l") return nlopt::GN_DIRECT_L;
  if (name == "isres") return nlopt::GN_ISRES;
  return nlopt::GN_CRS2_LM;
}

/// Runs one NLopt stage from u (updated to its result).
void run_stage(Context& c, nlopt::algorithm algo, bool native_constraints, int budget,
               std::vector<double>& u, double initial_step) {
  const unsigned n = static_cast<unsigned>(u.size());
  nlopt::opt opt(algo, n);
  c.opt = &opt;
  c.budget_left = budget;
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(budget + 1);  // a cached revisit does not count against ours
  if (native_constraints) {
    opt.set_min_objective(plain_objective_fn, &c);
    opt.add_inequality_mconstraint(constraints_fn, &c,
                                   std::vector<double>(cobyla_constraint_count(*c.problem), 1e-9));
  } else {
    opt.set_min_objective(objective_fn, &c);
  }
  if (algo == nlopt::LN_COBYLA || algo == nlopt::LN_BOBYQA) {
    opt.set_xtol_rel(c.problem->search.xtol);
    opt.set_initial_step(std::vector<double>(n, initial_step));
  }
  if (c.gradient) opt.set_xtol_rel(c.problem->search.xtol);
  double f = 0.0;
  try {
    opt.optimize(u, f);
  } catch (...) {
    c.opt = nullptr;
    if (c.bug) std::rethrow_exception(c.bug);  // our own bug, whatever NLopt made of it
    try {
      throw;
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::invalid_argument& e) {
      throw core::NumericalError(std::string("NLopt rejected the problem: ") + e.what());
    } catch (const std::runtime_error&) {
      // a generic NLopt failure: keep what was evaluated
    }
  }
  c.opt = nullptr;
}

}  // namespace

std::vector<std::vector<double>> low_discrepancy_points(std::size_t n, int count, unsigned seed) {
  static const int kPrimes[] = {2,  3,  5,  7,  11, 13, 17, 19, 23, 29, 31, 37, 41,
                                43, 47, 53, 59, 61, 67, 71, 73, 79, 83, 89, 97, 101};
  constexpr std::size_t kMost = sizeof(kPrimes) / sizeof(kPrimes[0]);
  static_assert(kMost == kMlslMostVariables, "one prime base per design variable");
  if (n > kMost) {
    throw std::invalid_argument("low_discrepancy_points: at most " + std::to_string(kMost) +
                                " dimensions");
  }
  // one digit permutation per dimension, 0 kept at 0 (a point's finite expansion stays finite)
  std::mt19937 gen(seed);
  std::vector<std::vector<int>> perm(n);
  for (std::size_t d = 0; d < n; ++d) {
    perm[d].resize(static_cast<std::size_t>(kPrimes[d]));
    for (int k = 0; k < kPrimes[d]; ++k)
      perm[d][static_cast<std::size_t>(k)] = k;
    std::shuffle(perm[d].begin() + 1, perm[d].end(), gen);
  }
  std::vector<std::vector<double>> out(static_cast<std::size_t>(std::max(0, count)));
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].resize(n);
    for (std::size_t d = 0; d < n; ++d) {
      const int b = kPrimes[d];
      double f = 1.0, v = 0.0;
      for (std::size_t i = k + 1; i > 0; i /= static_cast<std::size_t>(b)) {  // index 0 (the
        f /= b;                                                               // origin) skipped
        v += f * perm[d][i % static_cast<std::size_t>(b)];
      }
      out[k][d] = v;
    }
  }
  return out;
}

double mlsl_critical_distance(std::size_t n, int count) {
  if (count < 2) return 0.0;
  constexpr double kSigma = 4.0;
  const double dn = static_cast<double>(n), N = static_cast<double>(count);
  return std::pow(std::tgamma(1.0 + 0.5 * dn) * kSigma * std::log(N) / N, 1.0 / dn) /
         std::sqrt(core::pi);
}

SearchResult run_search(Problem& p, std::ostream* log, const std::atomic<bool>* stop) {
  const auto t0 = std::chrono::steady_clock::now();
  SearchResult r;
  const auto combos = p.combinations();
  const int per = std::max(2, p.search.max_evals / static_cast<int>(combos.size()));
  for (std::size_t ci = 0; ci < combos.size(); ++ci) {
    if (stop && stop->load()) {
      r.stopped = true;
      break;
    }
    Context c;
    c.problem = &p;
    c.result = &r;
    c.log = log;
    c.stop = stop;
    c.combination = static_cast<int>(ci);
    c.stage = "start";
    c.budget_left = per;
    std::vector<double> u = to_scaled(p, p.start());
    if (ci == 0) {
      // the objective's reference: the start design of the first combination
      p.objective_reference = 1.0;
      Evaluation e0 = p.evaluate(p.start(), 0);
      if (e0.ok) {
        p.objective_reference =
            p.objective == Objective::kWeighted ? e0.mass : std::max(std::abs(e0.objective), 1e-12);
        if (p.objective == Objective::kMinMargin) p.objective_reference = 100.0;
      }
    }
    const std::size_t first = r.history.size();
    evaluate(c, u);
    if (p.variables.empty()) continue;
    const int global_budget = p.search.global == "none" || p.search.local == "none"
                                  ? (p.search.global == "none" ? 0 : per - 1)
                                  : static_cast<int>(p.search.global_share * per);
    const bool mlsl = p.search.global == "mlsl";
    const bool multistart = p.search.global == "multistart" || mlsl;
    if (global_budget > 0 && !multistart) {
      c.stage = "global";
      nlopt::srand(p.search.seed + static_cast<unsigned>(ci));
      std::vector<double> ug = u;
      run_stage(c, global_algorithm(p.search.global), false, global_budget, ug, 0.0);
    } else if (global_budget > 0) {  // multistart / mlsl: a sample, scored without gradients
      c.stage = "global";
      const unsigned seed = p.search.seed + static_cast<unsigned>(ci);
      for (const auto& us : mlsl ? low_discrepancy_points(u.size(), global_budget, seed)
                                 : sample_points(u.size(), global_budget, seed)) {
        if ((stop && stop->load()) || c.budget_left <= 0) break;
        evaluate(c, us);
      }
    }
    const int used = static_cast<int>(r.history.size() - first);
    const int local_budget = per - used;
    if (p.search.local != "none" && local_budget > 0 && !(stop && stop->load())) {
      // from the best point of this combination (multistart: from each sample point in turn,
      // best first, while the budget lasts)
      std::vector<std::size_t> order;
      for (std::size_t i = first; i < r.history.size(); ++i)
        order.push_back(i);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return better(r.history[a], r.history[b]);
      });
      if (mlsl) {  // the samples: the start design and the global stage's points
        order = mlsl_order(p, r.history, order, mlsl_critical_distance(u.size(), used));
      }
      const std::size_t runs = multistart ? order.size() : 1;
      const bool native = p.search.local != "bobyqa";
      c.gradient = gradient_local(p.search.local);
      int left = local_budget;
      for (std::size_t k = 0; k < runs && left > 0 && !(stop && stop->load()); ++k) {
        std::vector<double> ul = to_scaled(p, r.history[order[k]].x);
        c.stage = "local";
        const std::size_t before = r.history.size();
        run_stage(c, local_algorithm(p.search.local), native, left, ul,
                  global_budget > 0 ? 0.01 : 0.1);
        left -= static_cast<int>(r.history.size() - before);
      }
      c.gradient = false;
    }
  }
  r.feasible = r.best >= 0 && r.best_evaluation().feasible;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace vawt::optimize
