#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "common.hpp"
#include "spaplan/spec/parser.hpp"

namespace spaplan::app {

namespace {

struct SolveArgs {
  std::string scenario;
  std::string lmcp;
  PlanFlags f;
  std::shared_ptr<schedule::OptionValues> values = std::make_shared<schedule::OptionValues>();
};

int run_solve(const SolveArgs& a) {
  const PlanFlags& f = a.f;
  std::string spec_origin;
  pipeline::Limits limits = f.limits;
  mission::Scenario s = load_scenario(a.scenario, &spec_origin, f.uxas, &limits.cfg_nodes);
  set_travel(s, f.travel);
  mission::Mission m(std::move(s));
  std::optional<schedule::Problem> bound;
  try {
    bound = schedule::bind(m, objective_or(f.objective, m.scenario().objective), dot_or(f.dot, m.scenario().dot));
  } catch (const std::runtime_error& e) {
    // A spec from a UxAS folder: point at the request file, not "spec".
    const bool spec_error = dynamic_cast<const spec::ParseError*>(&e) || dynamic_cast<const schedule::BindError*>(&e);
    if (!spec_error || spec_origin.empty()) throw;
    std::string msg = e.what();
    if (msg.rfind("spec:", 0) == 0) msg = spec_origin + msg.substr(4);
    std::cerr << msg << "\n";
    return kBadInput;
  }
  schedule::Problem& p = *bound;
  auto planner = make_planner(f.method);
  if (!planner) throw mission::InputError("--method", fmt::format("unknown method \"{}\"", f.method));

  const schedule::Termination stop = pipeline::termination(limits, &interrupted());
  if (pipeline::node_limit_from_cfg(limits) && !f.quiet)
    std::cerr << "note: node limit " << *limits.cfg_nodes
              << " from the UxAS cfg's NumberNodesMaximum (override with --node-limit, or --uxas-cfg none)\n";
  schedule::SolveOptions opts = solve_options(f);
  opts.values = *a.values;

  install_sigint_handler();
  pipeline::Verified v = pipeline::solve_verified(*planner, p, opts, stop);
  schedule::SolveResult& r = v.result;
  if (!r.plan) return report_no_plan(p, f.method, r, f.output, std::cerr);
  schedule::Plan& plan = *r.plan;
  pipeline::finish_stats(plan, stop, f.deterministic);
  if (!v.violations.empty()) return pipeline::report_violations("the " + plan.method + " plan", v.violations, std::cerr);
  const std::string text = pipeline::write_outputs(p, plan, {f.output, a.lmcp, f.svg, f.gantt});
  print_plan(f, plan, text);
  if (!r.message.empty()) std::cerr << "note: " << r.message << "\n";
  if ((opts.values.has("refine") || opts.values.has("energy_weight")) && !plan.stats.contains("refine"))
    std::cerr << "note: --method " << f.method << " does not refine; --refine applies to "
              << fmt::format("{}", fmt::join(pipeline::refining_methods(), " and ")) << "\n";
  return plan.status == schedule::Status::Interrupted ? kInterrupted : kOk;
}

// CLI11's NonNegativeNumber and PositiveNumber let NaN through (every
// comparison with NaN is false: `--time-limit nan` meant no limit) and print
// DBL_MAX in full when they fail.
CLI::Validator finite_number(bool positive) {
  return CLI::Validator(
      [positive](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v < 0 || (positive && v == 0))
          return fmt::format("expected a {} finite number, got \"{}\"", positive ? "positive" : "non-negative", text);
        return {};
      },
      positive ? "POSITIVE" : "NONNEGATIVE");
}

}  // namespace

void add_solve_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("solve", "Plan a mission: assign, order and time the objectives");
  auto a = std::make_shared<SolveArgs>();
  cmd->add_option("SCENARIO", a->scenario, "Scenario file (JSON) or folder of UxAS messages")->required();
  PlanFlagTexts t;
  t.method = "Planner";
  t.objective = "Cost (default: the scenario's)";
  t.dot = "Meaning of `.` (default: the scenario's, else completion)";
  t.output = "Write the plan (JSON) here";
  t.travel =
      "Travel between tasks: straight lines, shortest paths around keep-out zones, or those with Dubins turns "
      "(default: the scenario's; visibility when there are zones, else euclid)";
  t.svg = "Write a map of the plan (SVG) here";
  t.gantt = "Write a timeline of the plan (SVG) here";
  t.nodes = t.seconds = finite_number(false);
  t.mib = finite_number(true);
  t.after_output = [a](CLI::App& c) {
    c.add_option("--lmcp", a->lmcp, "Write the plan as a UxAS AutomationResponse (LMCP XML) here");
  };
  add_plan_flags(*cmd, a->f, t);
  // The planners' declared options that have a flag (--refine, --energy-weight).
  add_planner_options(*cmd, a->values);
  cmd->callback([&run, a] { run = [a] { return run_solve(*a); }; });
}

}  // namespace spaplan::app
