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
  colgen::write_stats(r, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), stats);
  if (!r.valid) return std::nullopt;
  return r.bound;
}

std::vector<schedule::StatSpec> cg_stat_specs() { return colgen::stat_specs(); }

}  // namespace spaplan::formulation
