#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "common.hpp"
#include "spaplan/interop/lmcp.hpp"
#include "spaplan/render/render.hpp"
#include "spaplan/spec/parser.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"

namespace spaplan::app {

namespace {

struct SolveArgs {
  std::string scenario;
  std::string method = "bnb";
  std::string objective;
  std::string dot;
  std::string output;
  std::string lmcp;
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
  std::shared_ptr<schedule::OptionValues> values = std::make_shared<schedule::OptionValues>();
  UxasChoice uxas;
};

int run_solve(const SolveArgs& a) {
  std::string spec_origin;
  std::optional<long long> cfg_nodes;
  mission::Scenario s = load_scenario(a.scenario, &spec_origin, a.uxas, &cfg_nodes);
  set_travel(s, a.travel);
  mission::Mission m(std::move(s));
  const auto cost = objective_or(a.objective, m.scenario().objective);
  const auto dot = dot_or(a.dot, m.scenario().dot);
  std::optional<schedule::Problem> bound;
  try {
    bound = schedule::bind(m, cost, dot);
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
  auto planner = make_planner(a.method);
  if (!planner) throw mission::InputError("--method", fmt::format("unknown method \"{}\"", a.method));

  schedule::Termination stop = schedule::Termination::flag(&interrupted());
  if (a.time_limit >= 0) stop = stop | schedule::Termination::time_limit(a.time_limit);
  if (a.node_limit >= 0) {
    stop = stop | schedule::Termination::node_limit(a.node_limit);
  } else if (cfg_nodes && *cfg_nodes >= 0) {
    // UxAS's NumberNodesMaximum: stop once that many nodes were searched and
    // a plan exists (spaplan's node limit means the same; 0: the first plan).
    stop = stop | schedule::Termination::node_limit(*cfg_nodes);
    if (!a.quiet)
      std::cerr << "note: node limit " << *cfg_nodes
                << " from the UxAS cfg's NumberNodesMaximum (override with --node-limit, or --uxas-cfg none)\n";
  }
  if (a.memory_limit_mb > 0)
    stop = stop | schedule::Termination::memory_limit(static_cast<std::size_t>(a.memory_limit_mb * 1024 * 1024));
  schedule::SolveOptions opts;
  opts.loiter = loiter_of(a.loiter);
  opts.verbose = a.verbose;
  if (a.verbose) opts.log = [](const std::string& line) { std::cerr << line << "\n"; };
  opts.values = *a.values;

  install_sigint_handler();
  schedule::SolveResult r = planner->solve(p, opts, stop);
  if (!r.plan) return report_no_plan(p, a.method, r, a.output, std::cerr);
  schedule::Plan& plan = *r.plan;
  plan.stats["seconds"] = stop.elapsed();
  if (a.deterministic) drop_wall_clock(plan.stats, a.method);
  // Every plan is checked against the semantics before it is printed.
  auto errs = schedule::verify(p, plan);
  if (!errs.empty()) {
    std::cerr << fmt::format("internal error: the {} plan fails verification ({} violations):\n", plan.method,
                             errs.size());
    for (const auto& e : errs) std::cerr << "  " << e << "\n";
    return kInternal;
  }
  std::string text = schedule::write_plan_json(plan);
  if (!a.output.empty()) write_file_atomic(a.output, text);
  if (!a.lmcp.empty()) write_file_atomic(a.lmcp, interop::write_automation_response(m.scenario(), plan));
  // Pictures only of a verified plan (we are past the verification above).
  if (!a.svg.empty()) write_file_atomic(a.svg, render::render_svg_map(p, plan));
  if (!a.gantt.empty()) write_file_atomic(a.gantt, render::render_gantt(p, plan));
  if (a.json)
    std::cout << text;
  else if (!a.quiet)
    print_summary(plan, std::cout);
  if (!r.message.empty()) std::cerr << "note: " << r.message << "\n";
  if ((opts.values.has("refine") || opts.values.has("energy_weight")) && !plan.stats.contains("refine"))
    std::cerr << "note: --method " << a.method << " does not refine; --refine applies to "
              << fmt::format("{}", fmt::join(refining_methods(), " and ")) << "\n";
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
  cmd->add_option("--method", a->method, "Planner")->check(CLI::IsMember(planner_names()))->capture_default_str();
  cmd->add_option("--objective", a->objective, "Cost (default: the scenario's)")
      ->check(CLI::IsMember({"cumulative", "minmax"}));
  cmd->add_option("--dot", a->dot, "Meaning of `.` (default: the scenario's, else completion)")
      ->check(CLI::IsMember({"completion", "assignment"}));
  cmd->add_option("-o,--output", a->output, "Write the plan (JSON) here");
  cmd->add_option("--lmcp", a->lmcp, "Write the plan as a UxAS AutomationResponse (LMCP XML) here");
  cmd->add_option("--travel", a->travel,
                  "Travel between tasks: straight lines, shortest paths around keep-out zones, or those with Dubins "
                  "turns (default: the scenario's; visibility when there are zones, else euclid)")
      ->check(CLI::IsMember({"euclid", "visibility", "dubins"}));
  cmd->add_option("--svg", a->svg, "Write a map of the plan (SVG) here");
  cmd->add_option("--gantt", a->gantt, "Write a timeline of the plan (SVG) here");
  cmd->add_flag("--json", a->json, "Print the plan as JSON instead of a summary");
  cmd->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  cmd->add_flag("--deterministic", a->deterministic, "Leave wall-clock figures out of stats (bit-for-bit output)");
  cmd->add_flag("--verbose", a->verbose, "Show solver logs on stderr");
  cmd->add_option("--node-limit", a->node_limit, "Stop the search after N nodes (0: first incumbent)")
      ->check(finite_number(false));
  cmd->add_option("--time-limit", a->time_limit, "Stop after S seconds with the best plan so far")
      ->check(finite_number(false));
  cmd->add_option("--memory-limit", a->memory_limit_mb, "Search memory ceiling in MiB")->check(finite_number(true));
  cmd->add_option("--loiter", a->loiter, "Loiter pattern drawn in waypoints")
      ->check(CLI::IsMember({"hexagon", "circle"}))
      ->capture_default_str();
  add_uxas_options(*cmd, a->uxas);
  // The planners' declared options that have a flag (--refine, --energy-weight).
  add_planner_options(*cmd, a->values);
  cmd->callback([&run, a] { run = [a] { return run_solve(*a); }; });
}

}  // namespace spaplan::app
