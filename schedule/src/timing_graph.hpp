// The constraint graph behind earliest_timing (timing.cpp): nodes are the
// mission start, the atoms and auxiliary points (block ends, synchronized
// instants, window references); an edge from -> to with weight w says
// x_to >= x_from + w (docs/semantics.md, "Timing"). Private to schedule/.
#pragma once

#include <string>
#include <vector>

#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/structure.hpp"

namespace spaplan::schedule::detail {

enum class EdgeKind {
  Origin,
  Travel,
  BeforeEnd,
  AfterStart,
  Delay,
  SyncStart,
  SyncEqual,
  WindowLo,     // 0 -> k: k starts at or after the window's opening
  WindowHi,     // k -> 0: k ends by the window's closing
  RefEnd,       // j -> R: the reference point is the latest end of the preceding term
  RefFirst,     // j -> M (a min node): the reference point is its earliest start
  RefLo,        // R|M -> k: k starts at or after the reference + lo
  RefHiEnd,     // k -> R: the reference must be late enough for k's end
  RefHiStart,   // k -> j: k ends within hi of the start of j
  Witness,      // R -> j: j is the latest-ending objective before the window
  StartAfter,   // M -> k: k starts once the operands before it have started
};

struct Edge {
  int from = 0;
  int to = 0;
  double w = 0;
  EdgeKind kind = EdgeKind::Origin;
  int vehicle = -1;
  const structure::Gap* gap = nullptr;
  const structure::WindowUse* window = nullptr;
  const structure::StartAfterGap* after = nullptr;
};

// A relative window measured from the end of a preceding term: its reference
// node R must not exceed the latest end of `ref_atoms` (a disjunction, hence
// the branching in solve_graph).
struct MaxCheck {
  int node = -1;
  const structure::WindowUse* window = nullptr;
};

struct Graph {
  // Node 0 is the mission start; nodes 1..A are atoms; then auxiliary nodes.
  int nodes = 1;
  std::vector<Edge> edges;
  std::vector<std::string> aux_name;  // by node - (A + 1)
  std::vector<char> is_min;           // by node: value = min over its in-edges (else max)
  std::vector<MaxCheck> checks;
};

struct Fixpoint {
  bool feasible = false;
  std::vector<double> dist;
  std::vector<int> pred;  // edge index
  int trigger = -1;       // infeasible: a node on the offending cycle
  bool exhausted = false;  // the pass budget ran out: nothing was proven
};

// Least solution of x_to >= x_from + w (max nodes) and x_to >= min over
// in-edges (min nodes), x_0 = 0. Values only rise, so iterating to a fixpoint
// gives the least solution. Every constraint set here is closed under
// componentwise minimum, so the least solution is the earliest schedule.
// When no min node exists this is Bellman-Ford (a change in the n-th pass
// proves a positive cycle); otherwise a solution exists iff no value exceeds
// the sum of the positive weights (the least solution is then a longest path
// of a graph without positive cycles, choosing one in-edge per min node).
Fixpoint fixpoint(const Graph& g, const std::vector<Edge>& edges, const std::vector<std::vector<int>>& min_in);

// The graph of one assignment: selection, durations, then the edges of
// travel, `.`/`S` gaps, windows and `~`, in a fixed order (the search and
// its messages depend on it).
class TimingGraph {
 public:
  TimingGraph(const Problem& problem, const Assignment& assignment, const TimingStart* start,
              const LegTimes* leg_time = nullptr);
  TimingGraph(const TimingGraph&) = delete;  // edges point into its gap and window lists
  TimingGraph& operator=(const TimingGraph&) = delete;
  // Builds every edge; a non-empty result: the flight orders break `.` as
  // assignment order (no graph is needed then).
  std::string build();
  // Why a fixpoint failed, in words: the cycle of constraints it found.
  std::string explain(const std::vector<Edge>& edges, const Fixpoint& f) const;
  static int atom_node(int atom) { return atom + 1; }
  mission::Point start_pos(int v) const;
  double start_ready(int v) const;
  // The time v takes to reach the entry of its i-th objective from `pos`.
  double leg(int v, std::size_t i, const mission::Point& pos, const mission::Point& entry) const;
  bool flown(int v) const;
  std::string name_of(int atom) const;

  const Problem& p;
  const Assignment& a;
  const TimingStart* from;
  const LegTimes* leg_time;
  const mission::Mission& m;
  const int A;
  std::vector<bool> selected;
  std::vector<int> vehicle_of;
  std::vector<double> dur;
  Graph g;

 private:
  int add_aux(std::string name);
  void origin_edges();
  void travel_edges();
  void gap_edges();
  void window_edges();

  std::vector<structure::Gap> all_gaps_;
  std::vector<structure::StartAfterGap> after_gaps_;
  std::vector<structure::WindowUse> wins_;
};

}  // namespace spaplan::schedule::detail
