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

// The proven bound (nullopt: none), with the stats cg_bound, cg_status,
// cg_iterations, cg_columns and cg_seconds written to `stats`.
std::optional<double> cg_stage(const schedule::Problem& p, const std::optional<schedule::Assignment>& incumbent,
                               std::optional<double> incumbent_cost, const schedule::Termination& work,
                               nlohmann::json& stats);

// Their declarations (PlannerSpecs::stats).
std::vector<schedule::StatSpec> cg_stat_specs();

}  // namespace spaplan::formulation
