// The column-generation stage of `exact` (docs/algorithms.md,
// "Column-generation bound"): the route bound of the whole problem, seeded
// with the incumbent's routes, under a share of the time limit.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::formulation {

// Its share of the time left, when there is a time limit.
inline constexpr double kCgShare = 0.25;

// The proven bound (nullopt: none), with colgen's stats and cg_plan_cost
// written to `stats`. Seeded with the incumbent (`best`, its `timing`),
// which it replaces when the bisection's integral cover is a cheaper plan.
std::optional<double> cg_stage(const schedule::Problem& p, std::optional<schedule::Assignment>& best,
                               std::optional<schedule::Timing>& timing, const schedule::Termination& work,
                               nlohmann::json& stats);

// Their declarations (PlannerSpecs::stats).
std::vector<schedule::StatSpec> cg_stat_specs();

}  // namespace spaplan::formulation
