// What the NLP backends (ipopt.cpp, nlopt.cpp) share.
#pragma once

#include <string>

#include "spaplan/solvers/nlp.hpp"

namespace spaplan::solvers::detail {

// True, with `res` saying so, when the time limit leaves `solver` no time:
// the run stops before it starts (ok, TimeLimit, no point).
inline bool no_time_left(const NlpOptions& o, const char* solver, NlpResult& res) {
  if (!o.time_limit || *o.time_limit > 0) return false;
  res.ok = true;
  res.status = SolveStatus::TimeLimit;
  res.message = std::string("no time left for ") + solver;
  return true;
}

}  // namespace spaplan::solvers::detail
