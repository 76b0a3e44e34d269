#pragma once
/// \file
/// `vawt-optimize --verify-top K`: the K best distinct feasible designs of a search as a case
/// list (io/cases.hpp) for the aeroelastic transient, one case per design and verify wind speed
/// (optimize.verify: wind_speeds_mps, revs, steps_per_rev, as --verify; the config's wind if no
/// speeds are given), run and gathered by the same code as `vawt-cases`.
///
/// Distinct: two feasible evaluations are the same design when they have the same choice
/// combination and every variable within 1e-6 of its bounds' span (the local stage's xtol
/// revisits points); the better (smaller objective, then earlier) is kept.
///
/// Usage:
///   auto top = vawt::drivers::top_designs(result, ds.problem, 3);  // history indices, best first
///   io::CaseList l = vawt::drivers::verify_top_cases(ds, result, top, out_dir + "/verify-top");
#include <string>
#include <vector>

#include "drivers/optimize_study.hpp"
#include "io/cases.hpp"

namespace vawt::drivers {

/// Indices into r.history of the k best distinct feasible designs, best first (fewer if the
/// search has fewer).
std::vector<int> top_designs(const optimize::SearchResult& r, const optimize::Problem& p, int k);

/// Writes the case list (axes "design" = evaluation numbers, 1-based as in history.csv, and
/// wind.wind_speed_mps) into `dir`.
io::CaseList verify_top_cases(const DesignSearch& ds, const optimize::SearchResult& r,
                              const std::vector<int>& top, const std::string& dir);

}  // namespace vawt::drivers
