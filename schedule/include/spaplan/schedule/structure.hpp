// The ordering structure of a term: the one reading of the term's order
// that the timing, the planners (bnb, the MILP, the refinement NLP), render
// and replan share (issue 11). The verifier does NOT use it: it reads the
// term on its own (schedule/src/verify_term.cpp), so a mistake here shows up
// as a rejected plan instead of being agreed on by both sides.
//
// Every list comes in two forms: under a selection (the atoms a plan
// executes, one branch of every `+` that runs), and over the whole term
// (every branch; the MILP's structural rows, where intersecting a list with
// the selected atoms gives the list of the selected resolution).
#pragma once

#include <string>
#include <vector>

#include "spaplan/spec/ast.hpp"

namespace spaplan::schedule::structure {

// ------------------------------------------------ the rules, per operator
// (docs/semantics.md, "Operational semantics" and "Timing constraints").
// Readers that compile the term into their own arrays (bnb's engine)
// dispatch on these instead of restating them.

// Which operands make up init() of a node.
enum class InitFrom {
  Self,    // an atom: itself
  Branch,  // `+`: the branch that runs
  All,     // `||`: every operand
  First,   // `.`, `S`, `~`: the first operand
};
constexpr InitFrom init_from(spec::Op op) {
  switch (op) {
    case spec::Op::Atom: return InitFrom::Self;
    case spec::Op::Alt: return InitFrom::Branch;
    case spec::Op::Par: return InitFrom::All;
    case spec::Op::Seq:
    case spec::Op::Sync:
    case spec::Op::StartAfter: return InitFrom::First;
  }
  return InitFrom::Self;
}

// Whether consecutive operands have a gap (`.`, `S`): every atom after it
// waits for every atom before it.
constexpr bool has_gaps(spec::Op op) { return op == spec::Op::Seq || op == spec::Op::Sync; }

// Where a window is measured from: the mission start (absolute windows and
// relative ones with no preceding term), the end of the preceding operands
// of a `.` or `S` (the latest end of `ref_atoms`), or the start of the
// preceding operands of a `~` (the earliest start of `ref_atoms`).
enum class WindowRef { Origin, EndOf, StartOf };

// What a later operand (index >= 1) of an `op` node measures a relative
// window from; Origin: the search goes on to the enclosing node.
constexpr WindowRef later_operand_ref(spec::Op op) {
  if (op == spec::Op::Seq || op == spec::Op::Sync) return WindowRef::EndOf;
  if (op == spec::Op::StartAfter) return WindowRef::StartOf;
  return WindowRef::Origin;
}

// ------------------------------------------------------------ the lists

// The atoms of a subterm, in written order: the selected ones, or all.
void collect_selected(const spec::Term& t, const std::vector<bool>& selected, std::vector<int>& out);
void atoms_under(const spec::Term& t, std::vector<int>& out);
// init() of the selected resolution of t; over the whole term, the union
// over every branch of every `+`.
void init_selected(const spec::Term& t, const std::vector<bool>& selected, std::vector<int>& out);
void init_all(const spec::Term& t, std::vector<int>& out);

// One gap of a `.` or `S` node: every atom of `after` waits for every atom
// of `before` (completion semantics); for `S` the atoms of `after_init`
// start at one instant, at least `delay` after the last end of `before`.
struct Gap {
  const spec::Term* node = nullptr;
  int index = 0;        // the gap between kids[index] and kids[index + 1]
  spec::SourceLoc loc;  // where its operator is written
  bool sync = false;
  double delay = 0;
  std::vector<int> before;
  std::vector<int> after;
  std::vector<int> after_init;
};

// All gaps of `.` and `S` nodes that lie in the selected part of the term
// (of a selection, both sides of each are non-empty), or in the whole term.
std::vector<Gap> gaps(const spec::Term& t, const std::vector<bool>& selected);
std::vector<Gap> gaps(const spec::Term& t);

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
std::vector<StartAfterGap> start_after_gaps(const spec::Term& t);

// A window on a subterm: every atom of `atoms` starts at or after ref + lo
// and ends by ref + hi.
struct WindowUse {
  const spec::Term* node = nullptr;
  spec::Window window;
  std::vector<int> atoms;  // the (selected) atoms of the windowed subterm
  WindowRef ref = WindowRef::Origin;
  std::vector<int> ref_atoms;
  spec::SourceLoc ref_loc;  // the `.`, `S` or `~` it is measured from
};
std::vector<WindowUse> windows(const spec::Term& t, const std::vector<bool>& selected);
std::vector<WindowUse> windows(const spec::Term& t);

// "window _[0,300] on `A@v1 . B@v2` at 1:5" (the term shortened when long).
std::string describe(const WindowUse& w);

}  // namespace spaplan::schedule::structure
