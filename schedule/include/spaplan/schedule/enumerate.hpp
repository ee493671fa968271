// The exhaustive reference solver: every resolution of the choices, every
// option, every per-vehicle order, earliest timing. The oracle that the tree
// search and the MILP are tested against.
#pragma once

#include "spaplan/schedule/planner.hpp"

namespace spaplan::schedule {

class EnumeratePlanner : public Planner {
 public:
  // Instances with more candidate schedules than this are refused.
  static constexpr double kMaxCandidates = 2e6;
  PlannerSpecs specs() const override;
  SolveResult solve(const Problem& p, const SolveOptions& o, const Termination& stop) override;
};

// The number of candidate schedules enumerate would evaluate (may be inf).
double enumerate_candidates(const Problem& p);

}  // namespace spaplan::schedule
