#include "spaplan/formulation/planners.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "spaplan/formulation/milp.hpp"
#include "spaplan/formulation/refine.hpp"
#include "spaplan/schedule/timing.hpp"

#include "spaplan/bnb/tree_search.hpp"

#include "cg_stage.hpp"
#include "lns_stage.hpp"

namespace spaplan::formulation {

namespace {

using schedule::Plan;
using schedule::SolveResult;
using schedule::Status;

// The share of the time limit kept for the refinement NLP when one is asked
// for: the stages before it run under a limit this much shorter. Ipopt takes
// 0.06 s on 100 tasks, and the stages before it may end up to 0.1 s late
// (Cbc's last cut pass), so 10% of a 2 s limit was not always enough.
constexpr double kRefineShare = 0.2;
// The first tree search's share of the time limit.
constexpr double kFirstSearchShare = 0.5;

// No cap on a stopped final search's bound (it searched the whole problem).
constexpr double kNoCap = std::numeric_limits<double>::infinity();

double gap_of(double cost, double lb) { return cost > 0 ? std::max(0.0, (cost - lb) / cost) : 0.0; }

// Cbc/Ipopt poll this; the flag and the clock, never the caller's node
// budget (which should_stop(0) would read as exhausted when it is 0).
std::function<bool()> poll(const schedule::Termination& stop) {
  return [&stop] { return stop.should_stop(-1); };
}


// A status of a stop that came through poll(): the termination knows why.
Status stop_status(Status s, const schedule::Termination& stop) {
  return s == Status::Interrupted ? stop.reason() : s;
}

SolveResult error(std::string message) { return SolveResult::failure(std::move(message)); }

// Finishes a plan: waypoints, status, bounds, the optional refinement and
// the common stats.
SolveResult finish(const schedule::Problem& p, const schedule::SolveOptions& o, const schedule::Termination& stop,
                   Plan plan, Status status, double lower_bound, const char* proved_by, std::string message) {
  schedule::finish_plan(p, plan, status, lower_bound, o.loiter);
  plan.stats["proved_by"] = proved_by;
  std::string note = refine_plan(p, plan, o, stop);
  if (!note.empty()) message += (message.empty() ? "" : "; ") + note;
  // No bound, no gap (e.g. after a refinement without a bound for variable
  // speeds).
  if (!std::isfinite(plan.lower_bound))
    plan.stats.erase("gap");
  else
    plan.stats["gap"] = gap_of(plan.cost, plan.lower_bound);
  plan.stats["seconds"] = stop.elapsed();
  return schedule::result_of(std::move(plan), std::move(message));
}

struct Incumbent {
  std::optional<schedule::Assignment> best;
  std::optional<schedule::Timing> timing;
  schedule::CallStatus call = schedule::CallStatus::Ok;
  Status status = Status::Unknown;
  double lower_bound = 0;
  std::string message;
  nlohmann::json stats = nlohmann::json::object();
};

// The tree search (first incumbent only, or up to a node budget).
Incumbent tree_incumbent(const schedule::Problem& p, bool first_only, const schedule::Termination& stop) {
  Incumbent inc;
  bnb::SearchOptions so;
  so.first_incumbent_only = first_only;
  bnb::SearchResult sr = bnb::tree_search(p, so, stop);
  inc.call = sr.call;
  inc.status = sr.status;
  inc.lower_bound = sr.lower_bound;
  inc.message = sr.message;
  inc.stats = {{"bnb_status", schedule::status_word(sr.call, sr.status)},
               {"bnb_nodes", sr.stats.nodes},
               {"bnb_seconds", sr.stats.seconds}};
  if (sr.best) {
    // Trust but verify: the incumbent must time exactly as the contract says.
    schedule::Timing t = schedule::earliest_timing(p, *sr.best);
    if (t.feasible) {
      inc.best = std::move(sr.best);
      inc.timing = std::move(t);
      inc.stats["bnb_cost"] = inc.timing->cost;
    }
  }
  return inc;
}

// The tree search's proven bound (its root bound for a first incumbent), 0
// when it proved nothing.
double inc_bound(const Incumbent& inc) {
  return inc.best && inc.call == schedule::CallStatus::Ok ? inc.lower_bound : 0.0;
}

MilpSettings milp_settings(const schedule::SolveOptions& o, const schedule::Termination& stop) {
  MilpSettings ms;
  ms.time_limit = stop.time_left();
  ms.node_limit = stop.nodes_allowed();
  ms.stop_requested = poll(stop);
  ms.stop_reason = [&stop] { return stop.reason(); };
  ms.log = o.log;
  return ms;
}

void merge(nlohmann::json& into, const nlohmann::json& from) {
  for (auto it = from.begin(); it != from.end(); ++it) into[it.key()] = it.value();
}

}  // namespace

SolveResult MilpPlanner::solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                               const schedule::Termination& stop) {
  if (p.dot == mission::DotSemantics::Assignment)
    return error("milp: the MILP models completion semantics only; under `--dot assignment` use --method bnb or "
                 "enumerate");
  const RefineRequest req = refine_request(o);
  if (!req.error.empty()) return error(req.error);

  // With a refinement and a time limit, kRefineShare of the time is kept for it.
  schedule::Termination work = stop;
  if (auto left = stop.time_left(); left && req.options)
    work = stop | schedule::Termination::time_limit(stop.elapsed() + *left * (1 - kRefineShare));
  Incumbent inc = tree_incumbent(p, true, work);
  MilpSettings ms = milp_settings(o, work);
  ms.incumbent = inc.best;
  MilpOutcome mo = solve_milp(p, ms);
  mo.status = stop_status(mo.status, work);
  if (!mo.assignment) {
    SolveResult r;
    r.status = mo.status;
    r.lower_bound = mo.lower_bound;
    r.message = mo.message;
    if (inc.best && mo.status != Status::Infeasible) {
      // The MILP gave nothing better (time or an error): the incumbent stands.
      Plan plan = schedule::make_plan(p, *inc.best, *inc.timing);
      plan.method = name();
      plan.stats = mo.stats;
      merge(plan.stats, inc.stats);
      const Status st = mo.failed() ? Status::Feasible : mo.status;
      return finish(p, o, stop, std::move(plan), st, std::max(mo.lower_bound, inc_bound(inc)), "none", mo.message);
    }
    if (mo.failed()) return error(mo.message);
    return r;
  }
  // A solution from a call that failed is no plan to claim anything with.
  if (mo.failed()) return error(mo.message);
  Plan plan = schedule::make_plan(p, *mo.assignment, *mo.timing);
  plan.method = name();
  plan.stats = mo.stats;
  merge(plan.stats, inc.stats);
  const bool proved = mo.status == Status::Optimal;
  const double lb = proved ? mo.lower_bound : std::max(mo.lower_bound, inc_bound(inc));
  return finish(p, o, stop, std::move(plan), mo.status, lb, proved ? "milp" : "none", mo.message);
}

namespace {

bool external_stop(Status s) { return s == Status::TimeLimit || s == Status::Interrupted || s == Status::MemoryLimit; }

// What the stages of `exact` hold before its last one.
struct ExactSoFar {
  std::optional<schedule::Assignment> best;
  std::optional<schedule::Timing> best_timing;
  double lb = 0;
  std::string message;
  Status status = Status::Feasible;
  const char* proved_by = "none";
};

// The last stage: the tree search to completion (or the limit), pruning
// with the best cost so far. Returns why when it proved the problem
// infeasible with no plan in hand; otherwise updates `f`. `p` may be the
// problem without reduced-cost-fixed pairs: every plan it leaves out costs
// at least `lb_cap`, which then caps the bound a stopped search gives.
std::optional<std::string> final_tree_search(const schedule::Problem& p, const schedule::Termination& work,
                                             ExactSoFar& f, std::optional<double> floor, nlohmann::json& stats,
                                             double lb_cap, const colgen::Fixing* steps) {
  bnb::SearchOptions so;
  if (steps && steps->arcs > 0)
    so.fixed_arc = [steps](int v, int fa, int fo, int ta, int to) { return steps->arc_fixed(v, fa, fo, ta, to); };
  if (f.best_timing) so.upper_bound = f.best_timing->cost;
  so.floor = floor;
  bnb::SearchResult sr = bnb::tree_search(p, so, work);
  stats["stages"].push_back("bnb");
  stats["bnb2_status"] = schedule::status_word(sr.call, sr.status);
  stats["bnb2_nodes"] = sr.stats.nodes;
  stats["bnb2_seconds"] = sr.stats.seconds;
  if (sr.best) {
    schedule::Timing t = schedule::earliest_timing(p, *sr.best);
    if (t.feasible && (!f.best_timing || t.cost < f.best_timing->cost)) {
      f.best = sr.best;
      f.best_timing = std::move(t);
    }
  }
  const double tol = 1e-9 * std::max(1.0, f.best_timing ? std::abs(f.best_timing->cost) : 1.0);
  if (sr.status == Status::Optimal ||
      (sr.status == Status::Feasible && f.best_timing && sr.lower_bound >= f.best_timing->cost - tol)) {
    // Completed: nothing beats the best plan (with the upper bound given,
    // everything below it was searched).
    f.status = Status::Optimal;
    f.proved_by = "bnb";
    if (f.best_timing) f.lb = f.best_timing->cost;
  } else if (sr.status == Status::Infeasible) {
    if (!f.best_timing) return sr.message;
    // Everything below the best cost was searched and nothing found.
    f.status = Status::Optimal;
    f.proved_by = "bnb";
    f.lb = f.best_timing->cost;
  } else {
    const bool failed = sr.call == schedule::CallStatus::Error;
    if (!failed) f.lb = std::max(f.lb, std::min(sr.lower_bound, lb_cap));
    f.status = external_stop(sr.status) ? sr.status : f.status;
    if (failed && !sr.message.empty())
      f.message += (f.message.empty() ? "" : "; ") + ("exact: tree search: " + sr.message);
  }
  return std::nullopt;
}

// Stage 5 without the pairs and steps that reduced-cost fixing ruled out
// against the best cost (fixing.fix.against: the best plan costs at most
// that), or a proof when an atom every plan flies lost every vehicle.
std::optional<std::string> fixed_tree_search(const schedule::Problem& p, const schedule::Termination& work,
                                             ExactSoFar& f, std::optional<double> floor, const CgFixing& fixing,
                                             nlohmann::json& stats) {
  bool none_cheaper = false;
  long long removed = 0;
  const bool fixes = !fixing.fix.pairs.empty() && f.best_timing;
  const schedule::Problem q = fixes ? restricted_problem(p, fixing, none_cheaper, removed) : schedule::Problem{};
  stats["bnb2_fixed"] = removed;
  if (none_cheaper) {
    f.status = Status::Optimal;
    f.proved_by = "cg";
    f.lb = f.best_timing->cost;
    return std::nullopt;
  }
  // Every plan the search leaves out costs at least fixing.fix.against.
  const bool restricted = f.best_timing && (removed > 0 || fixing.fix.arcs > 0);
  return final_tree_search(removed > 0 ? q : p, work, f, floor, stats, restricted ? fixing.fix.against : kNoCap,
                           restricted ? &fixing.fix : nullptr);
}

// Stage 4 of exact: the MILP warm-started with `incumbent`, under its share.
MilpOutcome milp_stage(const schedule::Problem& p, const schedule::SolveOptions& o, const schedule::Termination& work,
                       const std::optional<schedule::Assignment>& incumbent, nlohmann::json& stats) {
  MilpSettings ms = milp_settings(o, work);
  if (ms.time_limit) {
    *ms.time_limit *= ExactPlanner::kMilpShare;
  } else {
    ms.node_limit = ms.node_limit ? std::min(*ms.node_limit, ExactPlanner::kMilpNodes) : ExactPlanner::kMilpNodes;
  }
  ms.incumbent = incumbent;
  MilpOutcome mo = solve_milp(p, ms);
  stats["stages"].push_back("milp");
  merge(stats, mo.stats);
  if (mo.status == Status::Interrupted && work.should_stop(-1)) mo.status = work.reason();
  return mo;
}

// Stage 1 of exact: the tree search within its node budget and, under a
// time limit, half of it: its first plan (the greedy dive's) comes before
// its costlier set-up, and on large instances the budget's nodes would
// otherwise take the whole limit from the stages after it.
Incumbent first_search(const schedule::Problem& p, const schedule::Termination& work, long long nodes) {
  schedule::Termination budget = work | schedule::Termination::node_limit(std::max(0LL, nodes));
  if (auto left = work.time_left())
    budget = budget | schedule::Termination::time_limit(work.elapsed() + *left * kFirstSearchShare);
  Incumbent inc = tree_incumbent(p, false, budget);
  if (inc.status == Status::TimeLimit && !work.should_stop(-1)) {
    // Its share of the time ran out, not the limit: like its node budget;
    // with no plan yet, the first plan within the whole limit.
    if (inc.best)
      inc.status = Status::NodeLimit;
    else
      inc = tree_incumbent(p, true, work);
  }
  return inc;
}

}  // namespace

SolveResult ExactPlanner::solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                                const schedule::Termination& stop) {
  const RefineRequest req = refine_request(o);
  if (!req.error.empty()) return error(req.error);
  const bool completion = p.dot == mission::DotSemantics::Completion;
  const bool refining = req.options.has_value();

  // A deterministic budget, so the same input always takes the same path.
  const long long nodes = o.values.get_int("node_budget").value_or(kNodeBudget);

  // With a refinement and a time limit, kRefineShare of the time is kept
  // for it: the stages run under `work`, the refinement under `stop`.
  schedule::Termination work = stop;
  if (auto left = stop.time_left(); left && refining)
    work = stop | schedule::Termination::time_limit(stop.elapsed() + *left * (1 - kRefineShare));

  Incumbent inc = first_search(p, work, nodes);
  nlohmann::json stats = inc.stats;
  stats["stages"] = nlohmann::json::array({"bnb"});
  // The answer with plan (a, t), as the stages' stats so far describe it.
  auto answer = [&](const schedule::Assignment& a, const schedule::Timing& t, Status st, double lb,
                    const char* by, const std::string& note) {
    Plan plan = schedule::make_plan(p, a, t);
    plan.method = name();
    plan.stats = stats;
    return finish(p, o, stop, std::move(plan), st, lb, by, note);
  };
  if (inc.status == Status::Infeasible && !inc.best) {
    SolveResult r;
    r.status = Status::Infeasible;
    r.message = inc.message.empty() ? "exact: the tree search proved the problem infeasible" : inc.message;
    return r;
  }
  if (inc.best && inc.status == Status::Optimal) {
    return answer(*inc.best, *inc.timing, Status::Optimal, inc.timing->cost, "bnb", "");
  }
  // Stage 2: the column-generation bound, seeded with the incumbent's routes
  // (a share of the time left; without a time limit, its own deterministic
  // budgets). It holds for both meanings of `.`.
  std::optional<double> cg;
  CgFixing fixing;
  if (!external_stop(inc.status) && o.values.get_bool("cg").value_or(true))
    cg = cg_stage(p, inc.best, inc.timing, work, stats, fixing);
  // A stop that fired during a stage ends `exact` there: no later stage
  // starts (a MILP's root could otherwise run on past a Ctrl-C).
  auto halted = [&] {
    if (!external_stop(inc.status) && work.should_stop(-1)) inc.status = work.reason();
    return external_stop(inc.status);
  };
  auto meets = [](double bound, double cost) { return bound >= cost - 1e-9 * std::max(1.0, std::abs(cost)); };
  // Stage 3: the incumbent improved by lns (a share of the time left, or a
  // fixed number of rounds), unless a bound already meets it.
  if (inc.best && !halted() && !(cg && meets(*cg, inc.timing->cost)) &&
      o.values.get_bool("lns_stage").value_or(true)) {
    const double bound = cg ? std::max(*cg, inc.lower_bound) : inc.lower_bound;
    const bool short_run = work.time_left() && *work.time_left() < kShortSeconds;
    lns_stage(p, inc.best, inc.timing, bound, work, stats,
              short_run && gap_of(inc.timing->cost, bound) > kFarGap ? kLnsFarShare : kLnsShare);
  }
  if (inc.best && cg && meets(*cg, inc.timing->cost)) {
    return answer(*inc.best, *inc.timing, Status::Optimal, inc.timing->cost, "cg", "");
  }
  if (halted() || (!completion && !inc.best)) {
    if (!inc.best) {
      if (!completion)
        return error(
            "exact: the tree search did not finish within its node budget and the MILP models completion semantics "
            "only; use --method bnb under `--dot assignment`");
      SolveResult r;
      r.status = inc.status;
      r.message = "exact: stopped before the tree search found a plan";
      return r;
    }
    const double lb0 = cg ? std::max(inc.lower_bound, std::min(*cg, inc.timing->cost)) : inc.lower_bound;
    return answer(*inc.best, *inc.timing, inc.status, lb0, "none", "");
  }

  // The best plan so far and the best proven bound.
  std::optional<schedule::Assignment> best = inc.best;
  std::optional<schedule::Timing> best_timing = inc.timing;
  double lb = inc.best ? inc.lower_bound : 0.0;
  if (cg) lb = std::max(lb, inc.best ? std::min(*cg, inc.timing->cost) : *cg);
  std::string message;

  // Stage 4 (completion semantics: the MILP models no other): the MILP,
  // warm-started with the incumbent. With a time limit it gets kMilpShare
  // of what is left, without one kMilpNodes nodes, so that the completed
  // tree search always gets its turn.
  MilpOutcome mo;
  mo.status = Status::Feasible;  // (skipped: no stop, no claim)
  if (completion) mo = milp_stage(p, o, work, inc.best, stats);
  if (mo.status == Status::Infeasible && !best) {
    SolveResult r;
    r.status = Status::Infeasible;
    r.message = mo.message;
    return r;
  }
  if (mo.assignment && (!best || mo.timing->cost < best_timing->cost)) {
    best = mo.assignment;
    best_timing = mo.timing;
  }
  if (!mo.failed() && mo.status != Status::Infeasible) lb = std::max(lb, mo.lower_bound);
  if (mo.failed() && !mo.message.empty()) message = mo.message;
  if (mo.status == Status::Optimal && mo.assignment) {
    return answer(*mo.assignment, *mo.timing, Status::Optimal, mo.lower_bound, "milp", message);
  }

  // Stage 5: the MILP stopped without a proof; the tree search runs to
  // completion (or the limit), pruning with the best cost so far and
  // stopping as soon as its plan meets the column-generation bound.
  ExactSoFar f{std::move(best), std::move(best_timing), lb, std::move(message),
               mo.failed() ? Status::Feasible : mo.status, "none"};
  const bool time_left = !work.time_left() || *work.time_left() > 0;
  if (!(mo.status == Status::Interrupted || (work.should_stop(-1) && work.reason() == Status::Interrupted)) &&
      time_left) {
    if (cg && f.best_timing && o.values.get_bool("cg_fixing").value_or(true))
      fix_pairs(fixing, f.best_timing->cost, work, stats);
    if (std::optional<std::string> why = fixed_tree_search(p, work, f, cg, fixing, stats)) {
      SolveResult r;
      r.status = Status::Infeasible;
      r.message = std::move(*why);
      return r;
    }
  }
  if (!f.best) {
    std::string why = f.message.empty() ? "exact: no plan was found within the limits" : f.message;
    // Nothing found and no stop to name: the stages failed.
    if (f.status == Status::Feasible) return error(std::move(why));
    SolveResult r;
    r.status = f.status;
    r.lower_bound = f.lb;
    r.message = std::move(why);
    return r;
  }
  if (f.best_timing && f.lb >= f.best_timing->cost - 1e-9 * std::max(1.0, std::abs(f.best_timing->cost)) &&
      f.status != Status::Optimal) {
    // The bounds of the stages meet the best plan: it is optimal.
    f.status = Status::Optimal;
    f.proved_by = "bounds";
  }
  return answer(*f.best, *f.best_timing, f.status, f.lb, f.proved_by, f.message);
}

namespace {

// The stats of the MILP stage and of the tree search's incumbent before it.
std::vector<schedule::StatSpec> milp_stat_specs() {
  using schedule::StatKind;
  std::vector<schedule::StatSpec> s = {
      {"bnb_status", StatKind::Text, "status of the tree search stage"},
      {"bnb_nodes", StatKind::Count, "nodes of the tree search stage"},
      {"bnb_seconds", StatKind::Seconds, "time in the tree search stage"},
      {"bnb_cost", StatKind::Number, "cost of the tree search's incumbent"},
      {"milp_status", StatKind::Text, "Cbc's status (not_built: stopped while the model was built)"},
      {"build_seconds", StatKind::Seconds, "time to build the model"},
      {"variables", StatKind::Count, "model columns"},
      {"binaries", StatKind::Count, "of those, binary"},
      {"rows", StatKind::Count, "model rows"},
      {"arcs", StatKind::Count, "order arcs in the model"},
      {"horizon", StatKind::Number, "the time horizon of the big-M constraints"},
      {"incumbent_cost", StatKind::Number, "cost of the start handed to Cbc"},
      {"start_violation", StatKind::Number, "the start's largest violation of the model"},
      {"start_valid", StatKind::Flag, "Cbc found the start feasible"},
      {"start_accepted", StatKind::Flag, "Cbc took the start"},
      {"cbc_start_objective", StatKind::Number, "the start's objective in Cbc"},
      {"start_outcome", StatKind::Text, "what became of the start"},
      {"nodes", StatKind::Count, "Cbc's branch-and-bound nodes"},
      {"milp_seconds", StatKind::Seconds, "time in Cbc"},
      {"milp_objective", StatKind::Number, "Cbc's objective"},
      {"milp_bound", StatKind::Number, "Cbc's bound"},
      {"retimed_cost", StatKind::Number, "cost of Cbc's solution timed exactly"},
      {"gap", StatKind::Number, "(cost - lower_bound) / cost"},
      {"proved_by", StatKind::Text, "what proved the bound: bnb, milp, cg, bounds or none"}};
  for (auto& r : refine_stat_specs()) s.push_back(std::move(r));
  return s;
}

}  // namespace

schedule::PlannerSpecs MilpPlanner::specs() const {
  schedule::PlannerSpecs s;
  s.name = "milp";
  s.summary = "the tree search's first plan, then the MILP (Cbc) warm-started with it; completion semantics only";
  s.exact_completion = true;
  s.dot_assignment = false;
  s.proves_infeasible = true;
  s.proves_bounds = true;
  s.refines = true;
  s.options = refine_option_specs();
  s.stats = milp_stat_specs();
  return s;
}

schedule::PlannerSpecs ExactPlanner::specs() const {
  schedule::PlannerSpecs s;
  s.name = "exact";
  s.summary =
      "staged: the tree search within a node budget, the column-generation bound, lns on its plan, the MILP, the tree "
      "search again with the best cost";
  s.exact_completion = s.exact_assignment = true;
  s.proves_infeasible = true;
  s.proves_bounds = true;
  s.refines = true;
  schedule::OptionSpec budget;
  budget.name = "node_budget";
  budget.type = schedule::OptionType::Int;
  budget.min = 0;
  budget.default_text = std::to_string(kNodeBudget);
  budget.help = "nodes of the first tree-search stage (deterministic, so the same input takes the same path)";
  // A stage that is on unless turned off.
  auto stage_switch = [](const char* name, const char* flag, const char* help) {
    schedule::OptionSpec on;
    on.name = name;
    on.flag = flag;
    on.type = schedule::OptionType::Bool;
    on.default_text = "true";
    on.help = help;
    return on;
  };
  s.options = {budget,
               stage_switch("cg", "--cg", "run the column-generation bound stage (docs/algorithms.md, "
                                          "\"Column-generation bound\")"),
               stage_switch("lns_stage", "--lns-stage",
                            "improve the first tree search's plan by lns before the MILP (docs/algorithms.md, \"exact\")"),
               stage_switch("cg_fixing", "--cg-fixing",
                            "leave out of the last tree search the (vehicle, atom) pairs that the column-generation "
                            "bound's reduced costs rule out (docs/algorithms.md, \"Reduced-cost fixing\")")};
  for (auto& r : refine_option_specs()) s.options.push_back(std::move(r));
  s.stats = milp_stat_specs();
  for (auto& c : cg_stat_specs()) s.stats.push_back(std::move(c));
  for (auto& c : lns_stat_specs()) s.stats.push_back(std::move(c));
  s.stats.push_back({"stages", schedule::StatKind::List, "the stages run, in order"});
  s.stats.push_back({"bnb2_status", schedule::StatKind::Text, "status of the second tree search"});
  s.stats.push_back({"bnb2_nodes", schedule::StatKind::Count, "nodes of the second tree search"});
  s.stats.push_back({"bnb2_seconds", schedule::StatKind::Seconds, "time in the second tree search"});
  s.stats.push_back({"bnb2_fixed", schedule::StatKind::Count,
                     "(vehicle, atom) pairs the second tree search leaves out by reduced-cost fixing"});
  return s;
}

}  // namespace spaplan::formulation
