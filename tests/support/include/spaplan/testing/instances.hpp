// Small missions for the tests: built from JSON text or a scenario, and the
// benchmark-style parallel point tasks.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <random>
#include <string>

#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::testing {

// Two costs equal up to the searches' relative tolerance.
inline bool same_cost(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); }

// A mission and the problem bound to it (the problem points into the
// mission, hence the unique_ptr).
struct Instance {
  std::string name;
  std::unique_ptr<mission::Mission> mission;
  schedule::Problem problem;
};

inline Instance instance_from_scenario(mission::Scenario s, mission::CostKind cost,
                                       mission::DotSemantics dot = mission::DotSemantics::Completion) {
  Instance in;
  in.name = s.name;
  in.mission = std::make_unique<mission::Mission>(std::move(s));
  in.problem = schedule::bind(*in.mission, cost, dot);
  return in;
}

inline Instance instance_from_json(const std::string& text, mission::CostKind cost,
                                   mission::DotSemantics dot = mission::DotSemantics::Completion) {
  return instance_from_scenario(mission::parse_scenario_json(text), cost, dot);
}

// With the scenario's own objective and `.`; null when the text is not a
// valid scenario (a random draw with a point inside a zone, say: such draws
// are discarded).
inline std::unique_ptr<Instance> instance_as_written(const std::string& text) {
  auto in = std::make_unique<Instance>();
  try {
    in->mission = std::make_unique<mission::Mission>(mission::parse_scenario_json(text));
    in->problem = schedule::bind(*in->mission, in->mission->scenario().objective, in->mission->scenario().dot);
  } catch (const std::exception&) {
    return nullptr;
  }
  in->name = in->mission->scenario().name;
  return in;
}

// A scenario named "t" from its parts: vehicles and tasks as JSON array text.
inline Instance make_instance(const std::string& vehicles_json, const std::string& tasks_json, const std::string& spec,
                              mission::CostKind cost = mission::CostKind::Cumulative,
                              mission::DotSemantics dot = mission::DotSemantics::Completion) {
  return instance_from_json("{\"name\": \"t\", \"vehicles\": " + vehicles_json + ", \"tasks\": " + tasks_json +
                                ", \"spec\": \"" + spec + "\"}",
                            cost, dot);
}

// V vehicles and n point tasks at seeded random places in a square of `side`
// metres, all tasks in parallel, each open to every vehicle.
inline Instance parallel_points(int V, int n, unsigned seed, mission::CostKind cost, double side = 10000,
                                double duration = 60) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, side);
  std::string vs = "[", ts = "[", spec;
  for (int v = 0; v < V; ++v)
    vs += fmt::format("{}{{\"id\": \"v{}\", \"position\": [{:.1f}, {:.1f}], \"speed\": 20}}", v ? "," : "", v + 1,
                      u(rng), u(rng));
  for (int i = 0; i < n; ++i) {
    ts += fmt::format("{}{{\"id\": \"T{}\", \"position\": [{:.1f}, {:.1f}], \"duration\": {}}}", i ? "," : "", i,
                      u(rng), u(rng), duration);
    spec += fmt::format("{}T{}", i ? " || " : "", i);
  }
  return make_instance(vs + "]", ts + "]", spec, cost);
}

}  // namespace spaplan::testing
