#include "lns_stage.hpp"

#include <chrono>

#include "spaplan/lns/lns.hpp"

namespace spaplan::formulation {

void lns_stage(const schedule::Problem& p, std::optional<schedule::Assignment>& best,
               std::optional<schedule::Timing>& timing, std::optional<double> lower_bound,
               const schedule::Termination& work, nlohmann::json& stats, double share) {
  const auto t0 = std::chrono::steady_clock::now();
  stats["stages"].push_back("lns");
  lns::LnsOptions o;
  o.lower_bound = lower_bound;
  schedule::Termination stop = work;
  if (auto left = work.time_left()) {
    // As `--method lns` under a time limit: a stagnation restarts, so the
    // share is used.
    stop = work | schedule::Termination::time_limit(work.elapsed() + *left * share);
    lns::set_anytime_rule(p, true, o);
  } else {
    o.iterations = kLnsRounds;
    o.stagnation = 0;
  }
  const lns::LnsResult r = lns::improve(p, *best, o, stop);
  stats["lns_rounds"] = r.stats.iterations;
  stats["lns_threads"] = r.stats.threads;
  stats["lns_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double tol = 1e-9 * std::max(1.0, std::abs(timing->cost));
  if (r.cost < timing->cost - tol) {
    schedule::Timing t = schedule::earliest_timing(p, r.best);
    // lns times its plans with the same timing; a truncated or failed
    // retiming keeps the incumbent (nothing is claimed from it).
    if (t.feasible && !t.truncated && t.cost < timing->cost - tol) {
      best = r.best;
      timing = std::move(t);
    }
  }
  stats["lns_cost"] = timing->cost;
}

std::vector<schedule::StatSpec> lns_stat_specs() {
  using schedule::StatKind;
  return {{"lns_cost", StatKind::Number, "cost of the incumbent after the lns stage"},
          {"lns_rounds", StatKind::Count, "destroy-and-repair rounds of the lns stage (of all its searches)"},
          {"lns_threads", StatKind::Count, "searches the lns stage ran at once (under a time limit: the machine's cores, at most 4)"},
          {"lns_seconds", StatKind::Seconds, "time in the lns stage"}};
}

}  // namespace spaplan::formulation
