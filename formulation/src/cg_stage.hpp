// The column-generation stage of `exact` (docs/algorithms.md,
// "Column-generation bound"): the route bound of the whole problem, seeded
// with the incumbent's routes, under a share of the time limit.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "spaplan/colgen/route_bound.hpp"
#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::formulation {

// Its share of the time left, when there is a time limit. With at least
// kCgNearSeconds left it may go on to kCgNearShare while its bound is
// within kCgNearGap of the incumbent's cost: there a proof may be near,
// which the later stages rarely bring past the tree search's frontier,
// and the bisection's integral covers are plans (parallel 2 x 26 minmax
// needs about 14 s of CG on an idle core, at the edge of a minute's
// quarter: under load the quarter ended at 2.6%; docs/results.md).
inline constexpr double kCgShare = 0.25;
inline constexpr double kCgNearShare = 0.5;
inline constexpr double kCgNearGap = 0.05;
inline constexpr double kCgNearSeconds = 30;

// What reduced-cost fixing needs of the stage (docs/algorithms.md,
// "Reduced-cost fixing"); and its outcome: pairs and steps that no plan
// cheaper than fix.against flies.
struct CgFixing {
  colgen::RouteBoundResult bound;
  colgen::Fixing fix;
};

// The proven bound (nullopt: none), with colgen's stats and cg_plan_cost
// written to `stats`. Seeded with the incumbent (`best`, its `timing`),
// which it replaces when the bisection's integral cover is a cheaper plan.
std::optional<double> cg_stage(const schedule::Problem& p, std::optional<schedule::Assignment>& best,
                               std::optional<schedule::Timing>& timing, const schedule::Termination& work,
                               nlohmann::json& stats, CgFixing& fixing);

// Fixes pairs and steps against the known cost U (fixing.fix; stats
// cg_fix_status, cg_fixed, cg_fixed_steps, cg_fix_seconds), under `work`.
void fix_pairs(CgFixing& fixing, double U, const schedule::Termination& work, nlohmann::json& stats);

// The problem without the fixed pairs, for a search for plans cheaper than
// fixing.fix.against: every plan it leaves out costs at least that much. An
// atom under `+` that would lose every vehicle keeps them all (its branch
// is not pruned here); `none_cheaper` is set when an atom every plan flies
// loses every vehicle: then no plan is cheaper. `removed`: pairs taken out.
schedule::Problem restricted_problem(const schedule::Problem& p, const CgFixing& fixing, bool& none_cheaper,
                                     long long& removed);

// Their declarations (PlannerSpecs::stats).
std::vector<schedule::StatSpec> cg_stat_specs();

}  // namespace spaplan::formulation
