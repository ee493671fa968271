// Internal to the verifier: its own reading of the term (docs/semantics.md,
// "Scheduling semantics" and "Timing constraints"). Deliberately separate
// from the planners' term structure (spaplan/schedule/structure.hpp): the
// verifier shares no code with what it checks, so a mistake in the shared
// structure makes plans fail verification instead of passing both
// (tests/schedule/test_independent.cpp builds the schedule library with a
// broken structure module and checks exactly that).
#pragma once

#include <string>
#include <vector>

#include "spaplan/schedule/problem.hpp"
#include "spaplan/spec/ast.hpp"

namespace spaplan::schedule::verifier {

// Between two consecutive operands of a `.` or `S[d]`: every selected
// objective of the later one starts after every one of the earlier one ends
// (`.` under completion semantics; plus d for `S`), and for `S` the initial
// objectives of the later one start at one instant.
struct Order {
  spec::SourceLoc loc;  // where the operator is written
  bool sync = false;
  double delay = 0;
  std::vector<int> before;
  std::vector<int> after;
  std::vector<int> after_init;  // S only
};

// `p ~ q`: every objective of q starts no earlier than the first start in p
// (for a ~ b ~ c, `before` of c is a and b).
struct StartAfter {
  spec::SourceLoc loc;
  std::vector<int> before;
  std::vector<int> after;
};

// A window on a subterm and its reference instant R.
struct Window {
  const spec::Term* node = nullptr;
  spec::Window window;
  std::vector<int> atoms;
  enum class From { MissionStart, EndOf, StartOf } from = From::MissionStart;
  std::vector<int> preceding;  // the objectives R is the latest end / first start of
  spec::SourceLoc from_loc;    // the operator of the sequence position
};

// The constraints of the term on the selected objectives, in written order
// (an operator before the operators inside its operands).
struct Reading {
  std::vector<Order> orders;
  std::vector<StartAfter> start_afters;
  std::vector<Window> windows;
};
Reading read_term(const spec::Term& t, const std::vector<bool>& selected);

// "window _[0,300] on `A@v1 . B@v2` at 1:5 (measured from ...)".
std::string describe(const Window& w);

}  // namespace spaplan::schedule::verifier
