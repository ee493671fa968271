// Helpers of the formulation tests (exact, refine, their certificates).
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <exception>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spaplan/formulation/planners.hpp"
#include "spaplan/formulation/refine.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/scenarios.hpp"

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

// Every shipped scenario that loads and binds (a scenario with operators a
// solver does not take yet is left out, with a note) and that enumerate can
// solve whole (at most 2e5 candidates), with the objectives of
// objectives_for and each meaning of `.` in `dots`: fn(label, instance),
// which returns whether it checked the instance. Returns how many it did.
template <class Fn>
int for_each_shipped_instance(std::initializer_list<mission::DotSemantics> dots, Fn&& fn) {
  int checked = 0;
  const auto paths = scenario_paths();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (auto cost : objectives_for(i)) {
      for (auto dot : dots) {
        std::optional<Instance> in;
        try {
          in = instance_from_scenario(pipeline::load_scenario(paths[i]), cost, dot);
        } catch (const std::exception& e) {
          UNSCOPED_INFO(paths[i] << ": skipped: " << e.what());
          continue;
        }
        if (!(schedule::enumerate_candidates(in->problem) <= 2e5)) continue;
        const auto label = fmt::format("{} ({}, `.` as {})", paths[i], mission::to_string(cost), mission::to_string(dot));
        if (fn(label, *in)) ++checked;
      }
    }
  }
  return checked;
}

}  // namespace spaplan::testing
