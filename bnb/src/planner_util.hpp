// Internal: turning a search result into a planner result.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "spaplan/bnb/tree_search.hpp"

namespace spaplan::bnb::detail {

// The search statistics under their plan names.
nlohmann::json stats_json(const SearchStats& s);

// A planner result for an assignment: timed by schedule::earliest_timing over
// the whole problem (so it is exactly what `verify` recomputes), with method,
// status, bound, stats and waypoints. Without an assignment: no plan.
schedule::SolveResult make_result(const schedule::Problem& p, const schedule::SolveOptions& o,
                                  const std::optional<schedule::Assignment>& a, const std::string& method,
                                  schedule::CallStatus call, schedule::Status status, double lower_bound, const nlohmann::json& stats,
                                  const std::string& message);

// The stats of stats_json, declared (PlannerSpecs::stats).
std::vector<schedule::StatSpec> search_stat_specs();

}  // namespace spaplan::bnb::detail
