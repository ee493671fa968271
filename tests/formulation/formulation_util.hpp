// Helpers of the formulation tests (exact, refine, their certificates).
#pragma once

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spaplan/formulation/planners.hpp"
#include "spaplan/formulation/refine.hpp"
#include "spaplan/schedule/enumerate.hpp"

namespace spaplan::testing {

// The options as text, read by exact's declarations (milp's are a subset).
inline schedule::SolveOptions with(const std::vector<std::pair<std::string, std::string>>& extra) {
  schedule::SolveOptions o;
  const auto specs = formulation::ExactPlanner().specs().options;
  for (const auto& [k, v] : extra) {
    INFO(k << " = " << v);
    REQUIRE(schedule::set_from_text(o.values, specs, k, v) == "");
  }
  return o;
}

inline formulation::RefineOptions refine_options(const char* backend, std::optional<double> weight = std::nullopt) {
  formulation::RefineOptions o;
  o.backend = backend;
  o.energy_weight = weight;
  return o;
}

inline double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

// The optimal assignment of an instance (from the oracle).
inline schedule::Assignment optimal_assignment(const schedule::Problem& p) {
  auto r = schedule::EnumeratePlanner().solve(p, {}, {});
  REQUIRE(r.plan);
  return formulation::assignment_of(p, *r.plan);
}

}  // namespace spaplan::testing
