// A lower bound on the optimum from the LP relaxation of a set-partitioning
// model over vehicle routes, solved by column generation (docs/algorithms.md,
// "Column-generation bound"). Cross-vehicle timing (`.` between vehicles,
// `S`, windows, `~`) is relaxed except for static heads (earliest starts)
// and, for minmax, tails in the route costs: the bound holds for both
// meanings of `.` and at the vehicles' nominal speeds.
#pragma once

#include <nlohmann/json.hpp>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::colgen {

// Where a vehicle starts (as bnb::VehicleStart): position, earliest
// departure, and whether its completion counts from `ready` even when it
// flies nothing more (replanning).
struct RouteStart {
  mission::Point position;
  double ready = 0;
  bool has_flown = false;
};

struct RouteBoundOptions {
  // Per-vehicle starts; empty = the scenario's positions and start times.
  std::vector<RouteStart> starts;
  // Routes to start the master with (e.g. the greedy plan); optional.
  std::optional<schedule::Assignment> initial;
  // A known plan cost (upper bound on the optimum): caps the minmax Z.
  std::optional<double> upper_bound;
  // Heads (release times from the term's order) and, for minmax, tails in
  // the route costs (docs/algorithms.md); false: the plain relaxation.
  bool heads = true;
  // ng-neighbourhood size (the atom itself included).
  int ng_size = 8;
  // Deterministic budgets: master iterations, and labels per pricing of one
  // vehicle (past it that vehicle's round is priced by the weaker walk
  // relaxation, which still gives a valid Lagrangian bound).
  int max_iterations = 400;
  long long max_labels = 400000;
  // Labels over the whole run: past it no further round starts (a
  // deterministic work budget for runs without a time limit).
  long long max_total_labels = 40'000'000;
  // Negative columns added per vehicle and round, at most.
  int columns_per_round = 8;
  // Minmax with an upper bound, after convergence: bisection steps over a
  // cap T on route costs (0: none).
  int cap_steps = 10;
  // Minmax bisection, after a first pass without them: subset-row cuts
  // over triples of atoms (Jepsen et al. 2008), separated where a cap's LP
  // covers every atom fractionally; at most max_cuts in all (<= 64; 0:
  // none), cuts_per_round per separation.
  int max_cuts = 64;
  int cuts_per_round = 8;
  // Dual stabilization (Wentges smoothing, docs/algorithms.md): price at
  // alpha * centre + (1 - alpha) * the LP's duals, the centre being the
  // duals of the best Lagrangian bound so far; in [0, 0.99], 0: off (plain
  // pricing at the LP's duals). The converged bound is the same LP optimum.
  // 0.5: the best of 0.3, 0.5, 0.65 and 0.8 on parallel 2x26 and 3x22
  // (docs/results.md).
  double smoothing = 0.5;
  // The same in the minmax bisection's phase-1 masters.
  double cap_smoothing = 0;
  // Adjust alpha every round from the subgradient's direction (Pessoa et
  // al. 2018), starting from the value above; false: fixed.
  bool smoothing_auto = false;
  // A deadline before the run's own (its Termination's): past it no round
  // or cap starts unless the best bound is within soft_gap (relative) of
  // upper_bound, where a proof may be near (exact's CG stage). None: the
  // Termination alone.
  std::optional<schedule::Termination> soft;
  double soft_gap = 0.05;
  // Keep RouteBoundResult::basis for reduced-cost fixing (a copy of every
  // vehicle's leg table: about 20 MB at 16 x 400); false: none.
  bool fixing_basis = true;
};

namespace detail {
struct FixingBasis;
}

struct RouteBoundResult {
  bool valid = false;    // a pricing round completed: `bound` is proven
  double bound = 0;      // the best Lagrangian bound (safety margin taken off), 0 when !valid
  double lp_value = 0;   // the last master LP objective (artificials included)
  int iterations = 0;    // completed pricings (each a Lagrangian bound; with smoothing more than master rounds)
  int master_rounds = 0; // completed rounds outside the bisection: a master LP, then its pricings
  int mispricings = 0;   // smoothed pricings with no column improving the LP (bisection included)
  long long columns = 0; // route columns in the master at the end
  long long labels = 0;  // labels created by the pricing, over all rounds
  bool converged = false;  // exact pricing found no negative column: bound = LP optimum
  std::string status;      // converged / time_limit / iteration_limit / ... (a word)
  std::string message;     // why, when not converged
  std::vector<double> iteration_bounds;  // the Lagrangian bound of every completed round (uncapped)
  std::optional<double> cap_bound;       // minmax: the largest cap proven infeasible, when above them
  std::string cap_status;                // the bisection: done, or why it stopped (empty: not run)
  long long cap_rounds = 0;              // rounds at caps
  int cuts = 0;                          // subset-row cuts in the master at the end
  // Minmax bisection: the routes of an integral cover of a cap's master
  // (a candidate plan: one route per vehicle, every atom row covered once;
  // the timing decides whether it is a plan and what it costs), the cost of
  // its costliest route, and how the test just under the cheapest known
  // cost ended (proven, covered, stopped; empty: not run).
  std::optional<schedule::Assignment> plan;
  double plan_cost = 0;
  std::string cap_final;
  bool heads = false;                    // a second phase ran with heads and tails (they change some route)
  double plain_bound = 0;                // then: the best bound of the first phase (without them)
  std::string heads_status;              // then: how it ended (when not converged, status is the first phase's)
  // The round with the best Lagrangian bound, for reduced-cost fixing
  // (null: no round completed).
  std::shared_ptr<const detail::FixingBasis> basis;
};

// The bound for p. Polls `stop` (flag and clock) between rounds and inside
// pricing; a round cut short counts for nothing.
RouteBoundResult route_bound(const schedule::Problem& p, const RouteBoundOptions& o = {},
                             const schedule::Termination& stop = schedule::Termination());

// The stats a planner writes for a run (cg_bound, null when !valid;
// cg_status, cg_iterations, cg_columns, cg_cap_rounds, cg_cap_bound,
// cg_heads, cg_plain_bound and cg_seconds), and their declarations for PlannerSpecs::stats: one list
// for `exact` and `bnb --cg-bound`.
void write_stats(const RouteBoundResult& r, double seconds, nlohmann::json& stats);
std::vector<schedule::StatSpec> stat_specs();

// Reduced-cost fixing against a known plan cost U (docs/algorithms.md,
// "Reduced-cost fixing"): the (vehicle, atom) pairs and the steps (one
// objective right after another on a vehicle) that no plan costing less
// than U flies, by one labelling pass per vehicle at r.basis's duals.
// Tried only when that round's bound is within max_gap of U; polls `stop`.
struct Fixing {
  std::vector<std::pair<int, int>> pairs;  // sorted
  double against = 0;                      // U
  int vehicles = 0;                        // whose pass completed (the others fix nothing)
  long long labels = 0;
  long long arcs = 0;  // steps fixed (into and out of fixed pairs included)
  std::string status;  // done, gap (not tried: the bound is too far below U), stopped, no_basis
  // Whether no plan cheaper than U flies objective (to_atom, to_option)
  // right after (from_atom, from_option) on v (from_atom -1: first).
  bool arc_fixed(int v, int from_atom, int from_option, int to_atom, int to_option) const;

  struct VehicleSteps {
    std::vector<std::pair<int, int>> nodes;  // (atom, option), sorted; steps index them
    std::vector<char> fixed;                 // (from + 1) * nodes + to; empty: none fixed
  };
  std::vector<VehicleSteps> steps;  // by vehicle
};
Fixing fix_assignments(const RouteBoundResult& r, double upper_bound, const schedule::Termination& stop,
                       double max_gap = 0.02);

}  // namespace spaplan::colgen
