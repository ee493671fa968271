// Shared by the tests of lns/'s private parts (parts.hpp).
#pragma once

#include "parts.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::testing {

// The greedy plan of p as a timed lns Solution (false: none).
inline bool greedy_solution(const schedule::Problem& p, lns::detail::Solution& s) {
  bnb::GreedyPlanner g;
  const auto r = g.solve(p, {}, schedule::Termination());
  if (!r.plan) return false;
  s.seq.assign(static_cast<std::size_t>(p.m().vehicle_count()), {});
  s.selected.assign(static_cast<std::size_t>(p.atom_count()), 0);
  for (std::size_t v = 0; v < r.plan->vehicles.size(); ++v)
    for (const auto& so : r.plan->vehicles[v].schedule) {
      s.seq[v].push_back({so.atom, so.option});
      s.selected[static_cast<std::size_t>(so.atom)] = 1;
    }
  const auto t = schedule::earliest_timing(p, schedule::Assignment{s.seq});
  if (!t.feasible) return false;
  s.cost = t.cost;
  s.start = t.start;
  return true;
}

}  // namespace spaplan::testing
