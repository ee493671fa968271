// `spaplan replan`: plan the rest of a mission from time T (replan/).
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "common.hpp"
#include "spaplan/render/render.hpp"
#include "spaplan/replan/replan.hpp"
#include "spaplan/schedule/verify.hpp"

namespace spaplan::app {

namespace {

struct ReplanArgs {
  std::string scenario;
  std::string plan;
  std::string states;
  double at = 0;
  std::string method = "bnb";
  std::string objective;
  std::string dot;
  std::string output;
  std::string travel;
  std::string svg;
  std::string gantt;
  std::string loiter = "hexagon";
  bool json = false;
  bool quiet = false;
  bool deterministic = false;
  bool verbose = false;
  long long node_limit = -1;
  double time_limit = -1;
  double memory_limit_mb = -1;
  UxasChoice uxas;
};

int run_replan(const ReplanArgs& a) {
  mission::Scenario s = load_scenario(a.scenario, nullptr, a.uxas);
  set_travel(s, a.travel);
  mission::Mission m(std::move(s));
  schedule::Plan old = schedule::read_plan_file(a.plan);
  replan::Request rq;
  rq.at = a.at;
  rq.plan_source = a.plan;
  if (!a.states.empty()) rq.states = replan::read_states_file(a.states);
  // The mission being flown: by default the old plan's cost and `.`.
  const auto cost = objective_or(a.objective, old.objective);
  const auto dot = dot_or(a.dot, old.dot);
  schedule::Problem p = schedule::bind(m, cost, dot);
  auto planner = make_planner(a.method);
  if (!planner) throw mission::InputError("--method", fmt::format("unknown method \"{}\"", a.method));

  schedule::Termination stop = schedule::Termination::flag(&interrupted());
  if (a.time_limit >= 0) stop = stop | schedule::Termination::time_limit(a.time_limit);
  if (a.node_limit >= 0) stop = stop | schedule::Termination::node_limit(a.node_limit);
  if (a.memory_limit_mb > 0)
    stop = stop | schedule::Termination::memory_limit(static_cast<std::size_t>(a.memory_limit_mb * 1024 * 1024));
  schedule::SolveOptions opts;
  opts.loiter = loiter_of(a.loiter);
  opts.verbose = a.verbose;
  if (a.verbose) opts.log = [](const std::string& line) { std::cerr << line << "\n"; };

  install_sigint_handler();
  replan::Outcome r = replan::replan(p, old, rq, *planner, opts, stop);
  for (const std::string& n : r.notes) std::cerr << "note: " << n << "\n";
  if (!r.plan) {
    if (r.internal) {
      std::cerr << "internal error: " << r.message << "\n";
      return kInternal;
    }
    schedule::SolveResult none;
    none.status = r.status;
    none.message = r.message;
    return report_no_plan(p, a.method, none, a.output, std::cerr);
  }
  schedule::Plan& plan = *r.plan;
  if (!r.unchanged) {
    plan.stats["seconds"] = stop.elapsed();
    if (a.deterministic) drop_wall_clock(plan.stats, a.method);
  }
  // The whole plan, past and future, is checked before it is written.
  auto errs = schedule::verify(p, plan);
  if (!errs.empty()) {
    std::cerr << fmt::format("internal error: the replanned plan fails verification ({} violations):\n", errs.size());
    for (const auto& e : errs) std::cerr << "  " << e << "\n";
    return kInternal;
  }
  std::string text = schedule::write_plan_json(plan);
  if (!a.output.empty()) write_file_atomic(a.output, text);
  if (!a.svg.empty()) write_file_atomic(a.svg, render::render_svg_map(p, plan));
  if (!a.gantt.empty()) write_file_atomic(a.gantt, render::render_gantt(p, plan));
  if (a.json)
    std::cout << text;
  else if (!a.quiet)
    print_summary(plan, std::cout, a.at);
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
  cmd->add_option("--method", a->method, "Planner for the rest")
      ->check(CLI::IsMember(planner_names()))
      ->capture_default_str();
  cmd->add_option("--objective", a->objective, "Cost (default: the plan's)")
      ->check(CLI::IsMember({"cumulative", "minmax"}));
  cmd->add_option("--dot", a->dot, "Meaning of `.` (default: the plan's)")
      ->check(CLI::IsMember({"completion", "assignment"}));
  cmd->add_option("-o,--output", a->output, "Write the new plan (JSON) here");
  cmd->add_option("--travel", a->travel, "Travel between tasks, as for solve (default: the scenario's)")
      ->check(CLI::IsMember({"euclid", "visibility", "dubins"}));
  cmd->add_option("--svg", a->svg, "Write a map of the whole new plan (SVG) here");
  cmd->add_option("--gantt", a->gantt, "Write a timeline of the whole new plan (SVG) here");
  cmd->add_flag("--json", a->json, "Print the plan as JSON instead of a summary");
  cmd->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  cmd->add_flag("--deterministic", a->deterministic, "Leave wall-clock figures out of stats (bit-for-bit output)");
  cmd->add_flag("--verbose", a->verbose, "Show solver logs on stderr");
  cmd->add_option("--node-limit", a->node_limit, "Stop the search after N nodes (0: first incumbent)")
      ->check(nonnegative("nodes"));
  cmd->add_option("--time-limit", a->time_limit, "Stop after S seconds with the best plan so far")
      ->check(nonnegative("seconds"));
  cmd->add_option("--memory-limit", a->memory_limit_mb, "Search memory ceiling in MiB")->check(nonnegative("MiB"));
  cmd->add_option("--loiter", a->loiter, "Loiter pattern drawn in waypoints")
      ->check(CLI::IsMember({"hexagon", "circle"}))
      ->capture_default_str();
  add_uxas_options(*cmd, a->uxas);
  cmd->callback([&run, a] { run = [a] { return run_replan(*a); }; });
}

}  // namespace spaplan::app
