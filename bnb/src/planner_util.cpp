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
                                  schedule::Status status, double lower_bound, const nlohmann::json& stats,
                                  const std::string& message) {
  schedule::SolveResult res;
  res.status = status;
  res.message = message;
  res.lower_bound = lower_bound;
  if (!a) return res;
  schedule::Timing t = schedule::earliest_timing(p, *a);
  if (!t.feasible) {
    // The search only builds schedules that satisfy the semantics; reaching
    // this is a bug, reported rather than printed as a plan.
    res.status = schedule::Status::Error;
    res.message = method + ": internal error: the plan found has no timing: " + t.reason;
    return res;
  }
  // A re-timing that hit the timing's budget may be later than the search's
  // own: the plan stands, a proof of its optimality does not.
  if (t.truncated && status == schedule::Status::Optimal) status = schedule::Status::Feasible;
  schedule::Plan plan = schedule::make_plan(p, *a, t);
  plan.method = method;
  plan.status = status;
  plan.optimal = status == schedule::Status::Optimal;
  // The cost is recomputed from the schedule; a proven bound never exceeds it
  // (and equals it when optimal).
  plan.lower_bound = plan.optimal ? plan.cost : std::min(lower_bound, plan.cost);
  if (std::isnan(plan.lower_bound)) plan.lower_bound = -std::numeric_limits<double>::infinity();
  plan.stats = stats;
  schedule::add_waypoints(p, plan, o.loiter);
  res.lower_bound = plan.lower_bound;
  res.plan = std::move(plan);
  return res;
}

}  // namespace spaplan::bnb::detail
