// The planners built on the tree search (registered in pipeline/src/registry.cpp).
#pragma once

#include "spaplan/schedule/planner.hpp"

namespace spaplan::bnb {

// The greedy dive only: one incumbent, fast; status feasible, lower_bound =
// the root bound.
class GreedyPlanner : public schedule::Planner {
 public:
  schedule::PlannerSpecs specs() const override;
  schedule::SolveResult solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                              const schedule::Termination& stop) override;
};

// The full branch and bound: optimal when it completes, anytime otherwise.
class BnbPlanner : public schedule::Planner {
 public:
  schedule::PlannerSpecs specs() const override;
  schedule::SolveResult solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                              const schedule::Termination& stop) override;
};

// Algorithm 1 of Nguyen et al. (ADHS 2018): split at the top-level `S`,
// solve the segments one after another, synchronize with loiters. Myopic:
// status feasible; stats "psi" is the paper's completion-time figure.
class Alg1Planner : public schedule::Planner {
 public:
  schedule::PlannerSpecs specs() const override;
  schedule::SolveResult solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                              const schedule::Termination& stop) override;
};

}  // namespace spaplan::bnb
