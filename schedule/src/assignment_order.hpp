// Internal: `.` as assignment order, for the timing (timing_graph.cpp).
#pragma once

#include <string>
#include <vector>

#include "spaplan/schedule/problem.hpp"

namespace spaplan::schedule::detail {

// Whether the vehicles' flight orders (by_vehicle[v]: the atoms v flies, in
// order; together a selection) admit one global sequence of assignments
// that is a trace of the term's order (docs/semantics.md). Empty when they
// do; otherwise the reason, naming a cycle.
std::string assignment_order_conflict(const Problem& p, const std::vector<std::vector<int>>& by_vehicle);

}  // namespace spaplan::schedule::detail
