// bnb: the full branch and bound (optimal when it completes).
#include "planner_util.hpp"
#include "spaplan/bnb/planners.hpp"

namespace spaplan::bnb {

schedule::SolveResult BnbPlanner::solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                                        const schedule::Termination& stop) {
  SearchOptions so;
  // The option "dominance" (false) turns the dominance table off (for comparisons).
  if (auto d = o.values.get_bool("dominance")) so.dominance = *d;
  SearchResult r = tree_search(p, so, stop);
  return detail::make_result(p, o, r.best, name(), r.call, r.status, r.lower_bound, detail::stats_json(r.stats), r.message);
}

schedule::PlannerSpecs BnbPlanner::specs() const {
  schedule::PlannerSpecs s;
  s.name = "bnb";
  s.summary = "branch and bound over partial traces: optimal when it completes, anytime otherwise";
  s.exact_completion = s.exact_assignment = true;
  s.proves_infeasible = true;
  s.proves_bounds = true;
  schedule::OptionSpec dom;
  dom.name = "dominance";
  dom.type = schedule::OptionType::Bool;
  dom.default_text = "true";
  dom.help = "prune nodes dominated by a stored one (false: off, for comparisons)";
  s.options = {dom};
  s.stats = detail::search_stat_specs();
  return s;
}

}  // namespace spaplan::bnb
