// Loads a scenario, solves it with `exact`, verifies the plan and prints its
// cost, the proven lower bound and the gap (docs/api.md, "A worked example").
#include <spaplan/spaplan.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: solve_exact SCENARIO\n";
    return 2;
  }
  try {
    const spaplan::Scenario s = spaplan::load_scenario(argv[1]);
    spaplan::SolveSettings settings;
    settings.method = "exact";
    settings.time_limit = 60;
    const spaplan::Solution sol = spaplan::solve(s, settings);
    if (!sol.ok()) {
      std::cerr << "error: " << sol.result.message << "\n";
      return 1;
    }
    const spaplan::Plan* plan = sol.plan();
    if (!plan) {
      std::printf("%s: status %s, no plan\n", s.name.c_str(), sol.result.word());
      return 1;
    }
    // solve() verified it already; verify() is what a caller uses on any plan.
    const std::vector<std::string> violations = spaplan::verify(s, *plan);
    for (const auto& v : violations) std::cerr << "violation: " << v << "\n";
    if (!violations.empty()) return 1;
    std::printf("%s: method %s, status %s, verified\n", s.name.c_str(), plan->method.c_str(), sol.result.word());
    std::printf("cost %.1f  lower bound %.1f  gap %.2f%%\n", plan->cost, sol.result.lower_bound,
                100 * spaplan::gap(plan->cost, sol.result.lower_bound));
    return 0;
  } catch (const spaplan::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
