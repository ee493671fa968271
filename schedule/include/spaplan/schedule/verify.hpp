// The verifier: the paper's Problem 3.6 as a checker of plans.
#pragma once

#include <string>
#include <vector>

#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::schedule {

struct VerifyOptions {
  double tolerance = 1e-6;  // seconds (relative to max(1, |t|))
};

// One line per violation; empty when the plan is valid. Checks: the executed
// objectives are exactly one selection of the spec's choices; durations;
// travel no faster than max_speed; loiter/arrive consistency; each vehicle's
// objectives do not overlap; every `.` and `S` order (completion or
// assignment semantics as p.dot says), S delays and common start instants;
// the reported completions and cost.
std::vector<std::string> verify(const Problem& p, const Plan& plan, const VerifyOptions& o = {});

// Only the selection and the order checks of `.` and `S` (with S delays, but
// not S's common start instants, which no observation shows), as used by
// the observation-equivalence property test.
std::vector<std::string> order_violations(const Problem& p, const Plan& plan, const VerifyOptions& o = {});

// Why the set of atoms is not exactly one resolution of the term's choices
// (empty when it is); the verifier's own reading (verify_term.cpp).
std::vector<std::string> selection_errors(const Problem& p, const std::vector<bool>& selected);

// Every linearization of the plan's intervals (its observations, Definition
// 3.5) is a trace of the term. Exponential: for small tests only.
bool every_observation_is_trace(const Problem& p, const Plan& plan);

}  // namespace spaplan::schedule
