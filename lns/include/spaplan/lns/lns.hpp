// Adaptive large neighbourhood search (Ropke and Pisinger 2006, done for
// SPA): starting from the tree search's greedy plan, remove a related set of
// objectives and insert them again, keep what the exact timing says is
// better (or nearly as good), and adapt how often each way of removing is
// tried. docs/algorithms.md, "Large neighbourhood search (lns)", has the
// moves and why every plan it returns is one the semantics allows.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "spaplan/schedule/planner.hpp"

namespace spaplan::lns {

struct LnsOptions {
  std::uint64_t seed = 1;
  // Destroy-and-repair rounds at most; the run also ends when `stop` fires
  // (a node limit counts rounds).
  long long iterations = std::numeric_limits<long long>::max();
  // And after this many rounds in a row without a new best plan (0: never).
  long long stagnation = 2000;
  // Instead of ending there: restart from the best plan, kicked by a large
  // random removal and a noised greedy repair, and go on until `iterations`
  // or `stop` (LnsPlanner: under a time limit or a node limit).
  bool restart = false;
  // And end after this many restarts in a row that found no new best plan,
  // once the last new best plan is older than nine tenths of the rounds
  // run: the search has settled (a small instance would otherwise spin
  // until the limit, while a large one still improves late).
  int max_futile_restarts = 10;
  // A proven lower bound on the optimum: the rounds end when a plan meets it.
  std::optional<double> lower_bound;
  // Freed sets of at most this many objectives may be repaired exactly (the
  // best re-insertion into the kept plan, docs/algorithms.md); 0: never.
  int exact_size = 3;
  // Candidates the exact repair times at most, per repair.
  long long exact_leaves = 40;
  // The greedy repair estimates with the waits of the plan's last timing
  // (docs/algorithms.md), not by travel and task time alone. Unset: each
  // greedy round draws one of the two by adaptive weights where the term
  // makes objectives wait for others (an `S`, a `~`, a `.` under completion
  // order), and uses travel and task time elsewhere.
  std::optional<bool> waits;
  // Searches run at once, each from `start` with its own seed (the first
  // with `seed`), the cheapest plan kept (ties: the lowest worker).
  // Under a round budget or node limit each runs it out, so the plan is
  // the same on every run. Unset: under a time limit the machine's cores
  // (at most 4), else 1.
  std::optional<int> threads;
};

// One new best plan: when (wall clock, from the solve's start), after how
// many rounds, and its cost. The first entry is the starting plan.
struct TrajectoryPoint {
  double seconds = 0;
  long long round = 0;
  double cost = 0;
};

struct LnsStats {
  long long iterations = 0;   // rounds run
  long long improved = 0;     // rounds that found a new best plan
  long long accepted = 0;     // rounds whose plan became the current one
  long long untimed = 0;      // repaired plans the timing rejected (an order cycle, a window)
  double start_cost = 0;      // the plan it started from
  double seconds_to_best = 0;
  long long exact = 0;           // rounds repaired exactly
  long long exact_complete = 0;  // of those, the search ended within its budget (the best re-insertion)
  long long exact_better = 0;    // of those, the exact repair beat the greedy one
  long long exact_timed = 0;     // candidates the exact repairs timed
  long long exact_nodes = 0;     // placements the exact repairs looked at
  long long restarts = 0;        // restarts after stagnation (LnsOptions::restart)
  int threads = 1;               // searches run at once (LnsOptions::threads); the counts are their sums
  std::vector<TrajectoryPoint> trajectory;  // every new best plan, in order
};

struct LnsResult {
  schedule::Assignment best;
  double cost = 0;  // of `best`, by schedule::earliest_timing
  LnsStats stats;
  bool stopped = false;  // `stop` fired before the rounds were done
  bool met_bound = false;  // `best` costs no more than LnsOptions::lower_bound: optimal
};

// The futile restarts after which a run under a limit may end
// (LnsOptions::max_futile_restarts): atoms squared over 16, at least 2 (6
// atoms: 2; 12: 9; 24: 36; 60: 225). A tiny instance settles within a
// fraction of a second; from about 20 atoms on, where new best plans still
// come after many futile restarts, a run practically uses its limit (each
// restart costs a whole stagnation window of at least 5000 rounds).
int futile_restarts(const schedule::Problem& p);

// The rounds' end without a round budget (`--method lns` and exact's lns
// stage): a stagnation of 5000 rounds, or 100 per atom, without a new best
// plan; under a time or node limit (`limited`) a restart there instead,
// until the restarts settle (futile_restarts).
void set_anytime_rule(const schedule::Problem& p, bool limited, LnsOptions& o);

// When the trajectory first came within `fraction` of its last cost (0 when empty).
double seconds_to_within(const std::vector<TrajectoryPoint>& t, double fraction);

// Improves `start` (a plan of p: its atoms a selection of the term, timed
// feasible by schedule::earliest_timing). Never returns a plan costlier
// than `start`; the same inputs, options and budget give the same plan.
// With several threads (LnsOptions::threads), the cheapest of their runs.
LnsResult improve(const schedule::Problem& p, const schedule::Assignment& start, const LnsOptions& o,
                  const schedule::Termination& stop);
// The searches improve() runs at once under `stop`.
int lns_threads(const LnsOptions& o, const schedule::Termination& stop);

// `--method lns`: the greedy dive, then improve(); status feasible (or the
// stop's status; optimal only when the plan meets the bound),
// lower_bound = the tree search's root bound.
class LnsPlanner : public schedule::Planner {
 public:
  schedule::PlannerSpecs specs() const override;
  schedule::SolveResult solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                              const schedule::Termination& stop) override;
};

}  // namespace spaplan::lns
