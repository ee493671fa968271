// bnb: the full branch and bound (optimal when it completes).
#include <chrono>
#include <sstream>

#include "planner_util.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/colgen/route_bound.hpp"

namespace spaplan::bnb {

namespace {

// The share of the time left for the column-generation bound (option cg_bound).
constexpr double kCgShare = 0.25;

// A default number as written in the options table (no trailing zeros).
std::string smoothing_text(double a) {
  std::ostringstream os;
  os << a;
  return os.str();
}

}  // namespace

schedule::SolveResult BnbPlanner::solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                                        const schedule::Termination& stop) {
  SearchOptions so;
  // The option "dominance" (false) turns the dominance table off (for comparisons).
  if (auto d = o.values.get_bool("dominance")) so.dominance = *d;
  nlohmann::json cg = nlohmann::json::object();
  if (o.values.get_bool("cg_bound").value_or(false)) {
    // The column-generation bound as the search's floor (docs/algorithms.md).
    const auto t0 = std::chrono::steady_clock::now();
    schedule::Termination cs = stop;
    if (auto left = stop.time_left()) cs = stop | schedule::Termination::time_limit(stop.elapsed() + *left * kCgShare);
    // Seeded with the greedy dive's plan: its routes and, for minmax, its
    // cost as the cap bisection's upper end.
    colgen::RouteBoundOptions ro;
    ro.fixing_basis = false;  // no reduced-cost fixing here: no copy of the graphs
    if (auto n = o.values.get_int("cg_ng")) ro.ng_size = static_cast<int>(*n);
    if (auto n = o.values.get_int("cg_cuts")) ro.max_cuts = static_cast<int>(*n);
    if (auto a = o.values.get_double("cg_smoothing")) ro.smoothing = *a;
    if (auto a = o.values.get_double("cg_cap_smoothing")) ro.cap_smoothing = *a;
    if (auto a = o.values.get_bool("cg_smoothing_auto")) ro.smoothing_auto = *a;
    SearchOptions dive = so;
    dive.first_incumbent_only = true;
    const SearchResult d = tree_search(p, dive, cs);
    if (d.best && d.timing) {
      ro.initial = d.best;
      ro.upper_bound = d.timing->cost;
    }
    const colgen::RouteBoundResult r = colgen::route_bound(p, ro, cs);
    if (r.valid) so.floor = r.bound;
    colgen::write_stats(r, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), cg);
  }
  SearchResult r = tree_search(p, so, stop);
  nlohmann::json stats = detail::stats_json(r.stats);
  for (auto it = cg.begin(); it != cg.end(); ++it) stats[it.key()] = it.value();
  return detail::make_result(p, o, r.best, name(), r.call, r.status, r.lower_bound, stats, r.message);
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
  schedule::OptionSpec cgb;
  cgb.name = "cg_bound";
  cgb.flag = "--cg-bound";
  cgb.type = schedule::OptionType::Bool;
  cgb.default_text = "false";
  cgb.help =
      "first compute the column-generation bound (seeded with the greedy plan; a quarter of the time left) and stop "
      "once a plan meets it";
  const colgen::RouteBoundOptions cg_defaults;
  const schedule::OptionSpec ng{
      "cg_ng", "--cg-ng", schedule::OptionType::Int, {}, 1.0, 31.0, std::to_string(cg_defaults.ng_size),
      "with --cg-bound: the ng-neighbourhood size of its pricing (the atom included; 31: elementary up to 31 atoms)"};
  const schedule::OptionSpec cuts{
      "cg_cuts", "--cg-cuts", schedule::OptionType::Int, {}, 0.0, 64.0, std::to_string(cg_defaults.max_cuts),
      "with --cg-bound, minmax: at most this many subset-row cuts in its bisection over caps (0: none)"};
  const schedule::OptionSpec smoothing{
      "cg_smoothing", "--cg-smoothing", schedule::OptionType::Double, {}, 0.0, 0.99,
      smoothing_text(cg_defaults.smoothing),
      "with --cg-bound: the dual smoothing of its column generation (Wentges; 0: off, plain pricing)"};
  const schedule::OptionSpec cap_smoothing{
      "cg_cap_smoothing", "--cg-cap-smoothing", schedule::OptionType::Double, {}, 0.0, 0.99,
      smoothing_text(cg_defaults.cap_smoothing),
      "with --cg-bound, minmax: the dual smoothing in its bisection over caps (0: off)"};
  schedule::OptionSpec smoothing_auto;
  smoothing_auto.name = "cg_smoothing_auto";
  smoothing_auto.flag = "--cg-smoothing-auto";
  smoothing_auto.type = schedule::OptionType::Bool;
  smoothing_auto.default_text = cg_defaults.smoothing_auto ? "true" : "false";
  smoothing_auto.help = "with --cg-bound: adjust the smoothing every round from the subgradient's direction";
  s.options = {dom, cgb, ng, cuts, smoothing, cap_smoothing, smoothing_auto};
  s.stats = detail::search_stat_specs();
  for (auto& c : colgen::stat_specs()) s.stats.push_back(std::move(c));
  return s;
}

}  // namespace spaplan::bnb
