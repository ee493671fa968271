// greedy: the tree search's first incumbent only (UxAS's default mode).
#include "planner_util.hpp"
#include "spaplan/bnb/planners.hpp"

namespace spaplan::bnb {

schedule::SolveResult GreedyPlanner::solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                                           const schedule::Termination& stop) {
  SearchOptions so;
  so.first_incumbent_only = true;
  SearchResult r = tree_search(p, so, stop);
  // The dive's plan is never claimed optimal, even when it happens to be.
  schedule::Status status = r.status == schedule::Status::Optimal ? schedule::Status::Feasible : r.status;
  return detail::make_result(p, o, r.best, name(), r.call, status, r.lower_bound, detail::stats_json(r.stats), r.message);
}

schedule::PlannerSpecs GreedyPlanner::specs() const {
  schedule::PlannerSpecs s;
  s.name = "greedy";
  s.summary = "the tree search's first dive: one plan, fast, never claimed optimal";
  s.proves_infeasible = true;  // an empty root (nothing to dive into) is a proof
  s.proves_bounds = true;      // the root bound
  s.stats = detail::search_stat_specs();
  return s;
}

}  // namespace spaplan::bnb
