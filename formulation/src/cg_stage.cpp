#include "cg_stage.hpp"

#include <chrono>

#include "spaplan/colgen/route_bound.hpp"

namespace spaplan::formulation {

std::optional<double> cg_stage(const schedule::Problem& p, const std::optional<schedule::Assignment>& incumbent,
                               std::optional<double> incumbent_cost, const schedule::Termination& work,
                               nlohmann::json& stats) {
  const auto t0 = std::chrono::steady_clock::now();
  schedule::Termination stop = work;
  if (auto left = work.time_left()) stop = work | schedule::Termination::time_limit(work.elapsed() + *left * kCgShare);
  colgen::RouteBoundOptions o;
  o.initial = incumbent;
  o.upper_bound = incumbent_cost;
  const colgen::RouteBoundResult r = colgen::route_bound(p, o, stop);
  stats["stages"].push_back("cg");
  stats["cg_status"] = r.status;
  stats["cg_iterations"] = r.iterations;
  stats["cg_columns"] = r.columns;
  stats["cg_cap_rounds"] = r.cap_rounds;
  stats["cg_cap_bound"] = r.cap_bound ? nlohmann::json(*r.cap_bound) : nlohmann::json(nullptr);
  stats["cg_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.valid) {
    stats["cg_bound"] = nullptr;
    return std::nullopt;
  }
  stats["cg_bound"] = r.bound;
  return r.bound;
}

std::vector<schedule::StatSpec> cg_stat_specs() {
  using schedule::StatKind;
  return {{"cg_bound", StatKind::Number, "the column-generation bound (null: no round completed)"},
          {"cg_status", StatKind::Text, "how column generation ended: converged, time_limit, iteration_limit, ..."},
          {"cg_iterations", StatKind::Count, "completed column-generation rounds"},
          {"cg_columns", StatKind::Count, "route columns in the master at the end"},
          {"cg_cap_rounds", StatKind::Count, "minmax: rounds of the bisection over caps on route costs"},
          {"cg_cap_bound", StatKind::Number, "minmax: the largest cap proven infeasible, when it raised the bound"},
          {"cg_seconds", StatKind::Seconds, "time in the column-generation stage"}};
}

}  // namespace spaplan::formulation
