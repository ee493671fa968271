// Internal: the ordering structure of a term, the helpers shared by the MILP
// and the refinement NLP.
#pragma once

#include <string>
#include <vector>

#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::formulation::detail {

// One gap of a `.` or `S` node, over the whole term (no selection): every
// atom of `after` waits for every atom of `before`; for `S` the atoms of
// `after_init` (those reachable from kids[index + 1] through the first kid
// of `.`/`S` and any kid of `||`/`+`) start at one instant. Under a
// selection, intersecting the lists with the selected atoms gives exactly
// the gap of the selected resolution.
struct Gap {
  const spec::Term* node = nullptr;
  int index = 0;
  bool sync = false;
  double delay = 0;
  std::vector<int> before;
  std::vector<int> after;
  std::vector<int> after_init;
};

std::vector<Gap> structural_gaps(const spec::Term& root);
void structural_init(const spec::Term& t, std::vector<int>& out);
void atoms_under(const spec::Term& t, std::vector<int>& out);

// The gaps of the selected resolution: the lists restricted to the selected
// atoms, gaps of unexecuted nodes dropped.
std::vector<Gap> selected_gaps(const spec::Term& root, const std::vector<bool>& selected);

// One later operand of a `~` node (docs/semantics.md, "Timing
// constraints"), over the whole term: every atom of `after` (kids[index + 1])
// starts no earlier than the first start among the atoms of `before`
// (kids[0..index]).
struct StartAfterGap {
  const spec::Term* node = nullptr;
  int index = 0;
  std::vector<int> before;
  std::vector<int> after;
};
std::vector<StartAfterGap> structural_start_after(const spec::Term& root);

// Where a window is measured from: the mission start (absolute windows, and
// relative ones that nothing precedes), the latest end of `ref_atoms` (the
// operands before the nearest enclosing later operand of a `.` or `S`), or
// their first start (of a `~`).
enum class WindowRef { Origin, EndOf, StartOf };

// A window on a subterm, over the whole term: every atom of `atoms` starts
// at or after ref + lo and ends by ref + hi.
struct WindowUse {
  const spec::Term* node = nullptr;
  spec::Window window;
  std::vector<int> atoms;
  WindowRef ref = WindowRef::Origin;
  std::vector<int> ref_atoms;
};
std::vector<WindowUse> structural_windows(const spec::Term& root);

// A difference constraint t_to >= t_from + w between start times, -1 standing
// for the mission start (time 0; a row into it is a deadline).
struct Difference {
  int from = -1;
  int to = -1;
  double w = 0;
};

// The windows and `~` of an assignment as difference constraints, each min
// (first start) and max (latest end) replaced by the atom that attains it in
// `start` (a feasible timing of the assignment): any timing that satisfies
// them satisfies the windows and `~`, and `start` does.
std::vector<Difference> timing_differences(const schedule::Problem& p, const schedule::Assignment& a,
                                           const std::vector<double>& start);

// Earliest timing of an assignment, like schedule::earliest_timing, but with
// the travel time of every leg given: leg_time[v][i] is the time vehicle v
// takes to reach the entry of its i-th objective (from its start position
// or the previous exit). `arrive` reflects those times.
// `extra` adds difference constraints (timing_differences), so that windows
// and `~` hold.
schedule::Timing timing_with_legs(const schedule::Problem& p, const schedule::Assignment& a,
                                  const std::vector<std::vector<double>>& leg_time,
                                  const std::vector<Difference>& extra = {});

// Length of each leg of an assignment, by vehicle and position: the
// verifier's (Mission::travel_distance for that vehicle, so Dubins legs
// at its turn radius).
std::vector<std::vector<double>> leg_distances(const schedule::Problem& p, const schedule::Assignment& a);

}  // namespace spaplan::formulation::detail
