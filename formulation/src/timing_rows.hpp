// Internal: the refinement's linear view of an assignment's timing (the
// windows and `~` as difference rows) and its leg lengths. The term's
// structure itself comes from spaplan/schedule/structure.hpp.
#pragma once

#include <string>
#include <vector>

#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::formulation::detail {

// A difference constraint t_to >= t_from + w between start times, -1 standing
// for the mission start (time 0; a row into it is a deadline).
struct Difference {
  int from = -1;
  int to = -1;
  double w = 0;
};

// The windows and `~` of an assignment as difference constraints, each min
// (first start) and max (latest end) replaced by the atom that attains it in
// `start` (a feasible timing of the assignment): any timing that satisfies
// them satisfies the windows and `~`, and `start` does.
std::vector<Difference> timing_differences(const schedule::Problem& p, const schedule::Assignment& a,
                                           const std::vector<double>& start);

// Length of each leg of an assignment, by vehicle and position: the
// verifier's (Mission::travel_distance for that vehicle, so Dubins legs
// at its turn radius).
std::vector<std::vector<double>> leg_distances(const schedule::Problem& p, const schedule::Assignment& a);

}  // namespace spaplan::formulation::detail
