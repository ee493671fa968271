// The registry of planners: the one place that maps a --method name to a
// planner (docs/architecture.md, "Adding a planner").
#include <fmt/format.h>

#include "common.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/formulation/planners.hpp"
#include "spaplan/schedule/enumerate.hpp"

namespace spaplan::app {

namespace {
struct Entry {
  const char* name;
  std::unique_ptr<schedule::Planner> (*make)();
};
const Entry kPlanners[] = {
    {"enumerate", [] { return std::unique_ptr<schedule::Planner>(new schedule::EnumeratePlanner()); }},
    {"greedy", [] { return std::unique_ptr<schedule::Planner>(new bnb::GreedyPlanner()); }},
    {"bnb", [] { return std::unique_ptr<schedule::Planner>(new bnb::BnbPlanner()); }},
    {"alg1", [] { return std::unique_ptr<schedule::Planner>(new bnb::Alg1Planner()); }},
    {"milp", [] { return std::unique_ptr<schedule::Planner>(new formulation::MilpPlanner()); }},
    {"exact", [] { return std::unique_ptr<schedule::Planner>(new formulation::ExactPlanner()); }},
};
}  // namespace

std::unique_ptr<schedule::Planner> make_planner(const std::string& method) {
  for (const auto& e : kPlanners)
    if (method == e.name) return e.make();
  return nullptr;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> out;
  for (const auto& e : kPlanners) out.emplace_back(e.name);
  return out;
}

}  // namespace spaplan::app
