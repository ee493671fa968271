// A mission bound to its SPA term: what every solver and the verifier read.
#pragma once

#include <string>
#include <vector>

#include "spaplan/mission/mission.hpp"
#include "spaplan/spec/ast.hpp"

namespace spaplan::schedule {

using mission::CostKind;
using mission::DotSemantics;

struct AtomInfo {
  int task = -1;
  std::vector<int> vehicles;  // the vehicles that may fly this atom (sorted)
  spec::SourceLoc loc;
  std::string text;           // as written, e.g. "A@v1" or "A"
};

// Raised when the term names unknown tasks or vehicles, ineligible pairs, or
// uses operators the solvers do not support yet. Carries the spec location.
class BindError : public std::runtime_error {
 public:
  BindError(spec::SourceLoc loc, const std::string& what);
  const spec::SourceLoc& loc() const { return loc_; }

 private:
  spec::SourceLoc loc_;
};

struct Problem {
  const mission::Mission* mission = nullptr;
  spec::Term term;
  std::vector<AtomInfo> atoms;  // by atom index
  CostKind cost = CostKind::Cumulative;
  DotSemantics dot = DotSemantics::Completion;
  // The term has windows or `~` (set by bind): timing then needs more than
  // difference constraints, and searches re-time their leaves exactly.
  bool timed = false;
  // How many branches the timing may try over which objective a relative
  // deadline after `.` is measured from (a guard against hostile specs);
  // past it the timing says so (Timing::truncated) and proves nothing.
  long long timing_branch_budget = 20000;

  const mission::Mission& m() const { return *mission; }
  int atom_count() const { return static_cast<int>(atoms.size()); }
};

// Whether a term has any window (`_[a,b]`, `-[a,b]`, `within`) or `~`.
bool has_timing_constraints(const spec::Term& t);

// Parses the scenario's spec (auto syntax) and binds it. Throws
// spec::ParseError or BindError.
Problem bind(const mission::Mission& m, CostKind cost, DotSemantics dot);
Problem bind(const mission::Mission& m, spec::Term term, CostKind cost, DotSemantics dot);

}  // namespace spaplan::schedule
