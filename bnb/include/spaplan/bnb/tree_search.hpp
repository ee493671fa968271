// Branch-and-bound tree search over partial traces (Rasmussen & Shima style,
// done for SPA): the fast incumbent and, run to completion, a proof of the
// optimum. docs/algorithms.md ("Tree search (bnb)") has the arguments.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::bnb {

// Where each vehicle starts a search: position, earliest departure time, and
// the objectives it has already flown (for Algorithm 1's segments and for
// replanning).
struct VehicleStart {
  mission::Point position;
  double ready = 0;
  bool has_flown = false;  // completion counts from `ready` when true
};

struct SearchOptions {
  // Stop after the greedy dive's first incumbent (UxAS's default).
  bool first_incumbent_only = false;
  // A known upper bound (e.g. from another method): prunes from the start.
  std::optional<double> upper_bound;
  // A proven lower bound on the optimum of this same problem (same starts,
  // release and synchronized start), e.g. the column-generation bound: the
  // search stops with `optimal` as soon as its incumbent meets it, and a
  // stopped search reports max(its bound, floor) (never above its plan).
  std::optional<double> floor;
  // Per-vehicle start states; empty = the scenario's positions/start times.
  std::vector<VehicleStart> starts;
  // Greedy only: pick each child by its own cost, no backtracking.

  // Every objective starts at or after this instant (Algorithm 1: the end of
  // the previous segment plus the S delay).
  std::optional<double> release;
  // The term's initial objectives start at one common instant, as if the
  // term were the block after an `S` (Algorithm 1's later segments).
  bool synchronized_start = false;
  // Relative windows with nothing before them in the term are measured from
  // this instant (Algorithm 1: the end of the previous segment).
  std::optional<double> window_origin;
  // The synchronized-chain bound (docs/algorithms.md, "Synchronized
  // chains"); off only to measure or test what it adds.
  bool chain_bound = true;
  // At a node, the steps through the running block's open objectives are
  // walked up to this many (objective, initial atom) pairs; past it each
  // vehicle's least step, computed once (tests set 0 to check that path).
  std::size_t chain_node_work = 4096;
  // Dominance pruning with a bounded table of partial schedules (see
  // docs/algorithms.md); only used on instances of at most 64 atoms.
  bool dominance = true;
  std::size_t dominance_bytes = std::size_t{96} << 20;
  // The joint start of an `S` block with at most this many joint choices
  // (initial sets times a vehicle/option per objective) is offered as that
  // many whole moves, each bounded on its full placement; a wider one is
  // branched one objective per level, in canonical order (docs/algorithms.md,
  // "Joint starts after S"). Both are exact; 0 branches every block (tests).
  std::size_t joint_eager = 4096;
  // The same for the greedy dive, which takes the cheapest whole joint move
  // where it can list them (the search below would list them at every node).
  std::size_t joint_eager_dive = 1'000'000;
  // Testing: called once when the greedy dive has ended, before the bound's
  // tables are built (e.g. to raise a stop flag exactly there).
  std::function<void()> after_dive;
  // Reduced-cost fixing (docs/algorithms.md, "Reduced-cost fixing"): true
  // when no plan cheaper than `upper_bound` flies objective (to_atom,
  // to_option) right after (from_atom, from_option) on vehicle v (from_atom
  // -1: as v's first). A node that a single move along such a step reaches
  // is entered (for the dominance table, as without the fixing) but never
  // expanded; joint starts after `S` are not filtered (a superset stays
  // searched). Only sound for plans cheaper than `upper_bound`. Empty: none.
  std::function<bool(int v, int from_atom, int from_option, int to_atom, int to_option)> fixed_arc;
};

struct SearchStats {
  long long nodes = 0;        // nodes visited
  long long pruned = 0;       // nodes cut by the bound or by dominance
  long long incumbents = 0;   // improving solutions found
  double seconds_to_first = 0;
  double seconds_to_best = 0;
  double seconds = 0;
  int max_depth = 0;
  long long dominated = 0;    // of `pruned`, the cuts by dominance
  long long infeasible_leaves = 0;  // complete traces whose exact timing (windows, `~`) failed
  long long truncated_leaves = 0;   // of those timed exactly, the ones whose timing hit its budget
  double root_bound = 0;
};

struct SearchResult {
  schedule::CallStatus call = schedule::CallStatus::Ok;  // Error: the search failed (message says why)
  schedule::Status status = schedule::Status::Unknown;  // optimal / node_limit / time_limit / infeasible / ...
  std::optional<schedule::Assignment> best;
  std::optional<schedule::Timing> timing;  // of `best`
  double lower_bound = 0;                  // proven
  SearchStats stats;
  std::string message;
};

SearchResult tree_search(const schedule::Problem& p, const SearchOptions& o, const schedule::Termination& stop);

// The search's lower bound at the root (0 when the problem cannot be
// searched, or when `stop` fires while the tables are set up): a proven
// lower bound on the optimum.
double root_lower_bound(const schedule::Problem& p, const SearchOptions& o = {},
                        const schedule::Termination& stop = schedule::Termination());

namespace testing {
// The atom sets of the moves the search offers after playing `prefix` (each
// move an atom set, played with its first feasible vehicle/option choice),
// sorted; nullopt when a move of the prefix is not offered. For checking the
// compiled enabling and joint-move logic against spec::moves().
// `o` chooses how joint starts are branched (SearchOptions::joint_eager).
std::optional<std::vector<std::vector<int>>> offered_moves(const schedule::Problem& p,
                                                           const std::vector<std::vector<int>>& prefix,
                                                           const SearchOptions& o = {});
}  // namespace testing

}  // namespace spaplan::bnb
