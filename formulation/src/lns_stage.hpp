// The improvement stage of `exact` (docs/algorithms.md, "exact"): when the
// first tree search stopped without a proof, its plan improved by the large
// neighbourhood search of lns/ before the bounds of the later stages are
// set against it. It proves nothing itself; a cheaper incumbent makes the
// MILP's warm start and the last tree search's pruning stronger, and it is
// what a stopped `exact` returns at sizes where the tree search barely
// moves from its first dive.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::formulation {

// Its share of the time left, when there is a time limit; without one, a
// fixed number of rounds (deterministic, so the same input takes the same
// path).
inline constexpr double kLnsShare = 0.25;
inline constexpr long long kLnsRounds = 2000;
// Under a time limit of which less than kShortSeconds are left, when the
// best bound so far is more than kFarGap below the incumbent: the later
// stages rarely close such a gap in that time and the plan is what the
// time buys, so lns takes this share instead. (With more time they do:
// with half of a minute for lns, `chain` 4 x 24 lost its proof at 55 s.)
// 0.75 against 0.5 on the 48 instances of docs/results.md: within 1% at
// 10 s on 47 against 41, within 2% at 1 s on 34 against 30.
inline constexpr double kFarGap = 0.1;
inline constexpr double kShortSeconds = 30;
inline constexpr double kLnsFarShare = 0.75;

// Replaces `best` and `timing` by a cheaper plan when the search finds one
// (`lower_bound`: a proven bound; the rounds end at a plan that meets it).
// Writes the stats lns_cost, lns_rounds and lns_seconds and appends "lns"
// to stats["stages"].
void lns_stage(const schedule::Problem& p, std::optional<schedule::Assignment>& best,
               std::optional<schedule::Timing>& timing, std::optional<double> lower_bound,
               const schedule::Termination& work, nlohmann::json& stats, double share = kLnsShare);

// Their declarations (PlannerSpecs::stats).
std::vector<schedule::StatSpec> lns_stat_specs();

}  // namespace spaplan::formulation
