#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "common.hpp"
#include "spaplan/schedule/verify.hpp"

namespace spaplan::app {

void add_verify_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("verify", "Check a plan against a scenario's SPA semantics (exit 0 valid, 1 not)");
  struct Args {
    std::string scenario, plan, dot, travel;
    UxasChoice uxas;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SCENARIO", a->scenario, "Scenario file")->required();
  cmd->add_option("PLAN", a->plan, "Plan file (JSON)")->required();
  cmd->add_option("--dot", a->dot, "Meaning of `.` (default: the scenario's, else completion)")
      ->check(CLI::IsMember({"completion", "assignment"}));
  cmd->add_option("--travel", a->travel,
                  "Travel model the plan was made with (default: the scenario's); travel no faster than max speed "
                  "along it is accepted")
      ->check(CLI::IsMember({"euclid", "visibility", "dubins"}));
  add_uxas_options(*cmd, a->uxas);
  cmd->callback([&run, a] {
    run = [a] {
      mission::Scenario s = load_scenario(a->scenario, nullptr, a->uxas);
      schedule::Plan plan = schedule::read_plan_file(a->plan);
      set_travel(s, a->travel);
      mission::Mission m(std::move(s));
      const auto dot = dot_or(a->dot, m.scenario().dot);
      schedule::Problem p = schedule::bind(m, plan.objective, dot);
      if (plan.vehicles.empty() && !std::isfinite(plan.cost)) {
        // The record a solve writes when it found no plan.
        std::cout << fmt::format("{}: no plan: the file records a solve by {} that found none (status {})\n", a->plan,
                                 plan.method, schedule::to_string(plan.status));
        return kVerifyFailed;
      }
      auto errs = schedule::verify(p, plan);
      if (errs.empty()) {
        std::cout << fmt::format("valid: {} plan of {} ({} cost {:.6g}, `.` as {})\n", plan.method, plan.scenario,
                                 mission::to_string(plan.objective), plan.cost, mission::to_string(dot));
        return kOk;
      }
      for (const auto& e : errs) std::cout << e << "\n";
      std::cerr << fmt::format("invalid: {} violation{}\n", errs.size(), errs.size() == 1 ? "" : "s");
      return kVerifyFailed;
    };
  });
}

}  // namespace spaplan::app
