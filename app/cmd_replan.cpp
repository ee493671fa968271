// `spaplan replan`: plan the rest of a mission from time T (replan/).
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "common.hpp"
#include "spaplan/replan/replan.hpp"
#include "spaplan/schedule/verify.hpp"

namespace spaplan::app {

namespace {

struct ReplanArgs {
  std::string scenario;
  std::string plan;
  std::string states;
  double at = 0;
  PlanFlags f;
};

int run_replan(const ReplanArgs& a) {
  const PlanFlags& f = a.f;
  mission::Scenario s = load_scenario(a.scenario, nullptr, f.uxas);
  set_travel(s, f.travel);
  mission::Mission m(std::move(s));
  schedule::Plan old = schedule::read_plan_file(a.plan);
  replan::Request rq;
  rq.at = a.at;
  rq.plan_source = a.plan;
  if (!a.states.empty()) rq.states = replan::read_states_file(a.states);
  // The mission being flown: by default the old plan's cost and `.`.
  schedule::Problem p = schedule::bind(m, objective_or(f.objective, old.objective), dot_or(f.dot, old.dot));
  auto planner = make_planner(f.method);
  if (!planner) throw mission::InputError("--method", fmt::format("unknown method \"{}\"", f.method));

  const schedule::Termination stop = pipeline::termination(f.limits, &interrupted());
  install_sigint_handler();
  replan::Outcome r = replan::replan(p, old, rq, *planner, solve_options(f), stop);
  for (const std::string& n : r.notes) std::cerr << "note: " << n << "\n";
  if (!r.plan) {
    if (r.internal) {
      std::cerr << "internal error: " << r.message << "\n";
      return kInternal;
    }
    schedule::SolveResult none;
    none.call = r.call;
    none.status = r.status;
    none.message = r.message;
    return report_no_plan(p, f.method, none, f.output, std::cerr);
  }
  schedule::Plan& plan = *r.plan;
  if (!r.unchanged) pipeline::finish_stats(plan, stop, f.deterministic);
  // The whole plan, past and future, is checked before it is written.
  auto errs = schedule::verify(p, plan);
  if (!errs.empty()) return pipeline::report_violations("the replanned plan", errs, std::cerr);
  const std::string text = pipeline::write_outputs(p, plan, {f.output, "", f.svg, f.gantt});
  print_plan(f, plan, text, a.at);
  if (!r.message.empty()) std::cerr << "note: " << r.message << "\n";
  return plan.status == schedule::Status::Interrupted ? kInterrupted : kOk;
}

CLI::Validator nonnegative(const char* what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v < 0)
          return fmt::format("expected a non-negative finite number ({}), got \"{}\"", what, text);
        return {};
      },
      "NONNEGATIVE");
}

}  // namespace

void add_replan_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "replan", "Plan the rest of a mission from time T, keeping its past (late, early or lost vehicles)");
  cmd->footer(
      "Objectives that started before T (finished, or under way) are kept exactly; the rest is planned again from "
      "where the vehicles are at T: along PLAN's waypoints, or as --state reports, e.g.\n"
      "  {\"vehicles\": [{\"id\": \"v3\", \"time\": 400}, {\"id\": \"v2\", \"position\": [4100, 3650]}, "
      "{\"id\": \"v1\", \"lost\": true}]}\n"
      "A lost vehicle leaves the team: its objectives go to other eligible vehicles where the spec allows, else exit 3 "
      "names them. The new plan is verified as a whole before it is written (docs/semantics.md, \"Replanning\").");
  auto a = std::make_shared<ReplanArgs>();
  cmd->add_option("SCENARIO", a->scenario, "Scenario file (JSON) or folder of UxAS messages")->required();
  cmd->add_option("PLAN", a->plan, "The plan being flown (JSON)")->required();
  cmd->add_option("--at", a->at,
                  "Replanning time T, seconds from mission start: objectives that started before T "
                  "are kept, the others planned again")
      ->required()
      ->check(nonnegative("seconds"));
  cmd->add_option("--state", a->states,
                  "Reported vehicle states (JSON, docs/formats.md \"Replanning\"): position, ready time, heading, "
                  "or lost");
  PlanFlagTexts t;
  t.method = "Planner for the rest";
  t.objective = "Cost (default: the plan's)";
  t.dot = "Meaning of `.` (default: the plan's)";
  t.output = "Write the new plan (JSON) here";
  t.travel = "Travel between tasks, as for solve (default: the scenario's)";
  t.svg = "Write a map of the whole new plan (SVG) here";
  t.gantt = "Write a timeline of the whole new plan (SVG) here";
  t.nodes = nonnegative("nodes");
  t.seconds = nonnegative("seconds");
  t.mib = nonnegative("MiB");
  add_plan_flags(*cmd, a->f, t);
  cmd->callback([&run, a] { run = [a] { return run_replan(*a); }; });
}

}  // namespace spaplan::app
