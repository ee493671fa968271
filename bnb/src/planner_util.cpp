#include "planner_util.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spaplan::bnb::detail {

nlohmann::json stats_json(const SearchStats& s) {
  return {{"nodes", s.nodes},
          {"pruned", s.pruned},
          {"incumbents", s.incumbents},
          {"seconds_to_first", s.seconds_to_first},
          {"seconds_to_best", s.seconds_to_best},
          {"seconds", s.seconds},
          {"max_depth", s.max_depth},
          {"dominated", s.dominated},
          {"infeasible_leaves", s.infeasible_leaves},
          {"truncated_leaves", s.truncated_leaves},
          {"root_bound", s.root_bound}};
}

schedule::SolveResult make_result(const schedule::Problem& p, const schedule::SolveOptions& o,
                                  const std::optional<schedule::Assignment>& a, const std::string& method,
                                  schedule::CallStatus call, schedule::Status status, double lower_bound,
                                  const nlohmann::json& stats, const std::string& message) {
  if (call == schedule::CallStatus::Error) return schedule::SolveResult::failure(message);
  schedule::SolveResult res;
  res.status = status;
  res.message = message;
  res.lower_bound = lower_bound;
  if (!a) return res;
  return schedule::result_of_assignment(p, *a, method, status, lower_bound, stats, o.loiter, message);
}

std::vector<schedule::StatSpec> search_stat_specs() {
  using schedule::StatKind;
  return {{"nodes", StatKind::Count, "search nodes expanded"},
          {"pruned", StatKind::Count, "nodes cut by the bound or by dominance"},
          {"incumbents", StatKind::Count, "improving plans found"},
          {"seconds_to_first", StatKind::Seconds, "time to the first plan"},
          {"seconds_to_best", StatKind::Seconds, "time to the best plan"},
          {"max_depth", StatKind::Count, "deepest partial trace"},
          {"dominated", StatKind::Count, "of the pruned nodes, the cuts by dominance"},
          {"infeasible_leaves", StatKind::Count, "complete traces without a timing"},
          {"truncated_leaves", StatKind::Count, "leaves timed only up to the timing's budget"},
          {"root_bound", StatKind::Number, "the lower bound at the root"}};
}

}  // namespace spaplan::bnb::detail
