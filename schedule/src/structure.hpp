// Internal: the ordering structure of a term under a fixed selection.
#pragma once

#include <string>
#include <vector>

#include "spaplan/schedule/problem.hpp"
#include "spaplan/spec/ast.hpp"

namespace spaplan::schedule::detail {

// The selected atoms of a subterm, in written order.
void collect_selected(const spec::Term& t, const std::vector<bool>& selected, std::vector<int>& out);
// init() of the selected resolution of t.
void init_selected(const spec::Term& t, const std::vector<bool>& selected, std::vector<int>& out);

// One gap of a `.` or `S` node: every atom of `after` waits for every atom
// of `before` (completion semantics); for `S` the atoms of `after_init`
// start at one instant, at least `delay` after the last end of `before`.
struct Gap {
  const spec::Term* node = nullptr;
  int index = 0;  // the gap between kids[index] and kids[index + 1]
  spec::SourceLoc loc;  // where its operator is written
  bool sync = false;
  double delay = 0;
  std::vector<int> before;
  std::vector<int> after;
  std::vector<int> after_init;
};

// All gaps of `.` and `S` nodes that lie in the selected part of the term.
std::vector<Gap> gaps(const spec::Term& t, const std::vector<bool>& selected);

// One operand of a `~` node after the first: its atoms (`after`) may start
// once the earliest of the atoms of the operands before it (`before`) has
// started (docs/semantics.md, "Timing constraints").
struct StartAfterGap {
  const spec::Term* node = nullptr;
  int index = 0;  // `after` is kids[index + 1]
  spec::SourceLoc loc;
  std::vector<int> before;
  std::vector<int> after;
};
std::vector<StartAfterGap> start_after_gaps(const spec::Term& t, const std::vector<bool>& selected);

// Where a window is measured from: the mission start (absolute windows and
// relative ones with no preceding term), the end of the preceding operands
// of a `.` or `S` (the latest end of `ref_atoms`), or the start of the
// preceding operands of a `~` (the earliest start of `ref_atoms`).
enum class WindowRef { Origin, EndOf, StartOf };

// A window on a subterm in the selected part of the term.
struct WindowUse {
  const spec::Term* node = nullptr;
  spec::Window window;
  std::vector<int> atoms;  // the selected atoms of the windowed subterm
  WindowRef ref = WindowRef::Origin;
  std::vector<int> ref_atoms;
  spec::SourceLoc ref_loc;  // the `.`, `S` or `~` it is measured from
};
std::vector<WindowUse> windows(const spec::Term& t, const std::vector<bool>& selected);

// "window _[0,300] on `A@v1 . B@v2` at 1:5" (the term shortened when long).
std::string describe(const WindowUse& w);

// `.` as assignment order (docs/semantics.md): whether the vehicles' flight
// orders (by_vehicle[v]: the atoms v flies, in order; together a selection)
// admit one global sequence of assignments that is a trace of the term's
// order. Empty when they do; otherwise the reason, naming a cycle.
std::string assignment_order_conflict(const Problem& p, const std::vector<std::vector<int>>& by_vehicle);

}  // namespace spaplan::schedule::detail
