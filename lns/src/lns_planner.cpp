// `--method lns`: the greedy dive's plan, improved by improve().
#include <algorithm>
#include <cmath>

#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/lns/lns.hpp"

namespace spaplan::lns {

namespace {
constexpr long long kStagnation = 5000;
}  // namespace

int futile_restarts(const schedule::Problem& p) {
  const long long n = p.atom_count();
  return static_cast<int>(std::clamp<long long>(n * n / 16, 2, 1000000));
}

void set_anytime_rule(const schedule::Problem& p, bool limited, LnsOptions& o) {
  o.stagnation = std::max<long long>(kStagnation, 100LL * p.atom_count());
  o.restart = limited;
  o.max_futile_restarts = futile_restarts(p);
}

double seconds_to_within(const std::vector<TrajectoryPoint>& t, double fraction) {
  if (t.empty()) return 0;
  const double final_cost = t.back().cost;
  for (const TrajectoryPoint& x : t)
    if (x.cost <= final_cost * (1 + fraction) + 1e-9 * std::max(1.0, std::abs(final_cost))) return x.seconds;
  return t.back().seconds;
}

schedule::SolveResult LnsPlanner::solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                                        const schedule::Termination& stop) {
  bnb::SearchOptions dive;
  dive.first_incumbent_only = true;
  const bnb::SearchResult start = bnb::tree_search(p, dive, stop);
  if (!start.best) {
    // No plan to improve: the dive's verdict (a proof of infeasibility, a
    // stop, a failure) is the answer.
    if (start.call == schedule::CallStatus::Error) return schedule::SolveResult::failure(start.message);
    schedule::SolveResult none;
    none.status = start.status == schedule::Status::Optimal ? schedule::Status::Feasible : start.status;
    none.lower_bound = start.lower_bound;
    none.message = start.message;
    return none;
  }
  LnsOptions lo;
  if (auto s = o.values.get_int("seed")) lo.seed = static_cast<std::uint64_t>(*s);
  // A budget of rounds is exactly that many; without one, the rounds go on
  // until they stagnate (kStagnation, or 100 per atom, in a row without a
  // new best plan) or a limit fires. Under a time limit a stagnation
  // restarts from the best plan instead (a kick), so that the time given is
  // used; under a node limit alike, so that a node budget runs what a time
  // limit would, deterministically (scripts/lns-ab.sh compares variants so).
  if (auto n = o.values.get_int("lns_iterations")) {
    lo.iterations = *n;
    lo.stagnation = 0;
  } else {
    set_anytime_rule(p, stop.time_left().has_value() || stop.nodes_allowed().has_value(), lo);
  }
  if (auto n = o.values.get_int("lns_exact")) lo.exact_size = static_cast<int>(*n);
  if (auto n = o.values.get_int("lns_waits")) lo.waits = *n != 0;  // else improve() decides
  if (auto n = o.values.get_int("lns_threads")) lo.threads = static_cast<int>(*n);  // else improve() decides
  // A dive the stop cut short keeps its status; its plan is still improved
  // only if time is left (improve polls the same stop).
  lo.lower_bound = start.lower_bound;
  const LnsResult r = improve(p, *start.best, lo, stop);
  schedule::Status status = schedule::Status::Feasible;
  if (r.stopped) status = stop.reason();
  if (start.status != schedule::Status::Optimal && start.status != schedule::Status::Feasible) status = start.status;
  // The plan meets a proven bound: that is a proof, whatever stopped what.
  if (r.met_bound) status = schedule::Status::Optimal;

  // The new best plans: by round and cost (the same on every run), and the
  // wall-clock time of each (not: --deterministic drops it).
  nlohmann::json rounds = nlohmann::json::array(), when = nlohmann::json::array();
  for (const TrajectoryPoint& t : r.stats.trajectory) {
    rounds.push_back({t.round, t.cost});
    when.push_back(t.seconds);
  }
  const nlohmann::json stats = {{"iterations", r.stats.iterations}, {"improved", r.stats.improved},
                                {"accepted", r.stats.accepted},     {"untimed", r.stats.untimed},
                                {"start_cost", r.stats.start_cost}, {"seconds_to_best", r.stats.seconds_to_best},
                                {"dive_nodes", start.stats.nodes},  {"root_bound", start.stats.root_bound},
                                {"met_bound", r.met_bound},         {"exact_repairs", r.stats.exact},
                                {"exact_complete", r.stats.exact_complete}, {"exact_better", r.stats.exact_better},
                                {"exact_timed", r.stats.exact_timed}, {"exact_nodes", r.stats.exact_nodes},
                                {"restarts", r.stats.restarts},     {"threads", r.stats.threads},
                                {"trajectory", rounds},
                                {"trajectory_seconds", when},
                                {"seconds_to_1pct", seconds_to_within(r.stats.trajectory, 0.01)}};
  // The dive's bound is the tree search's root bound: proven, whatever the
  // improvement does; `optimal` only where the plan meets it.
  return schedule::result_of_assignment(p, r.best, "lns", status, start.lower_bound, stats, o.loiter);
}

schedule::PlannerSpecs LnsPlanner::specs() const {
  schedule::PlannerSpecs s;
  s.name = "lns";
  s.summary = "the greedy plan improved by adaptive large neighbourhood search: anytime; optimal only when it meets the root bound";
  s.proves_infeasible = true;  // as greedy: an empty root is a proof
  s.proves_bounds = true;      // the root bound
  s.options.push_back({"seed", "--seed", schedule::OptionType::Int, {}, 0.0, 9.0e15, "1",
                       "lns: the seed of its random choices (the same seed and budget give the same plan)"});
  s.options.push_back({"lns_iterations", "--lns-iterations", schedule::OptionType::Int, {}, 1.0, 1.0e9, "none",
                       "lns: exactly this many destroy-and-repair rounds (unset: until 5000, or 100 per atom, in a row bring no new best plan; under --time-limit or --node-limit such a stagnation restarts from the best plan, kicked, until the limit, or until atoms squared over 16 (at least 2) restarts in a row bring no new best plan and the last one is older than nine tenths of the rounds run)"});
  s.options.push_back({"lns_exact", "--lns-exact", schedule::OptionType::Int, {}, 0.0, 6.0, "3",
                       "lns: freed sets of up to this many objectives may be re-inserted exactly (0: greedy repair only)"});
  s.options.push_back({"lns_waits", "--lns-waits", schedule::OptionType::Int, {}, 0.0, 1.0, "none",
                       "lns: the greedy repair's estimate: 1: with the waits of the last timing and the delays a place causes on other vehicles; 0: travel and task time (unset: each round draws one by adaptive weights where the term makes objectives wait, through an S, a ~ or a . under completion order; elsewhere 0)"});
  s.options.push_back({"lns_threads", "--lns-threads", schedule::OptionType::Int, {}, 1.0, 64.0, "none",
                       "lns: searches run at once, each from the greedy plan with its own seed (the first with --seed), the cheapest plan kept; under a round or node budget each runs all of it, so the plan is the same on every run (unset: under --time-limit the machine's cores, at most 4; else 1)"});
  using schedule::StatKind;
  s.stats = {{"iterations", StatKind::Count, "lns: rounds run"},
             {"improved", StatKind::Count, "lns: rounds that found a new best plan"},
             {"accepted", StatKind::Count, "lns: rounds whose plan became the current one"},
             {"untimed", StatKind::Count, "lns: repaired plans without a timing (an order cycle, a window)"},
             {"start_cost", StatKind::Number, "lns: the cost of the greedy plan it started from"},
             {"seconds_to_best", StatKind::Seconds, "time to the best plan"},
             {"dive_nodes", StatKind::Count, "lns: nodes of the greedy dive"},
             {"root_bound", StatKind::Number, "the lower bound at the root"},
             {"met_bound", StatKind::Flag, "lns: the plan costs the root bound, so it is optimal"},
             {"exact_repairs", StatKind::Count, "lns: rounds repaired exactly (the best re-insertion of a small freed set)"},
             {"exact_complete", StatKind::Count, "lns: exact repair searches that ended within their budget"},
             {"exact_better", StatKind::Count, "lns: exact repairs that beat the greedy repair of the same freed set"},
             {"exact_timed", StatKind::Count, "lns: candidates the exact repairs timed"},
             {"exact_nodes", StatKind::Count, "lns: placements the exact repairs looked at"},
             {"restarts", StatKind::Count, "lns: restarts from the best plan after stagnation (under a time limit)"},
             {"threads", StatKind::Count, "lns: searches run at once (the counts above are their sums)"},
             {"trajectory", StatKind::List, "lns: [round, cost] of the starting plan and of every new best plan"},
             {"trajectory_seconds", StatKind::Seconds, "lns: when each entry of trajectory was found (list)"},
             {"seconds_to_1pct", StatKind::Seconds, "lns: time to the first plan within 1% of the final one"}};
  return s;
}

}  // namespace spaplan::lns
