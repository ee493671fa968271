// `spaplan gap SCENARIO PLAN...`: plan files made elsewhere, verified and
// scored against the best bound proven on the scenario (bench/external.hpp).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "common.hpp"
#include "spaplan/bench/external.hpp"

namespace spaplan::app {

namespace {

struct GapArgs {
  std::string scenario;
  std::vector<std::string> plans;
  std::vector<std::string> bound_methods;
  double time_limit = 10;
  double grace = 10;
  double bound = 0;
  std::string objective, dot, travel, csv;
  bool deterministic = false;
  UxasChoice uxas;
};

int run_gap_cmd(const GapArgs& a, bool user_bound) {
  mission::Scenario s = load_scenario(a.scenario, nullptr, a.uxas);
  set_travel(s, a.travel);
  s.dot = dot_or(a.dot, s.dot);
  if (s.name.empty()) s.name = a.scenario;
  // Every plan file is read before any bound is computed: a bad path is
  // bad input at once.
  std::vector<bench::PlanFile> plans;
  for (const auto& f : a.plans) plans.push_back({f, schedule::read_plan_file(f)});

  bench::GapOptions o;
  bench::BenchOptions& b = o.bench;
  if (user_bound) {
    if (!std::isfinite(a.bound) || a.bound < 0)
      throw mission::InputError("--bound", fmt::format("expected a finite number >= 0, got {}", a.bound));
    o.user_bound = a.bound;
  } else {
    for (const auto& item : a.bound_methods)
      for (auto& m : bench::parse_word_list(item)) b.methods.push_back(m);
    if (b.methods.empty()) b.methods = {"exact"};
    const auto known = planner_names();
    for (const auto& m : b.methods)
      if (!pipeline::find_planner(m))
        throw mission::InputError("--bound-method",
                                  fmt::format("unknown method \"{}\" (known: {})", m, fmt::join(known, ", ")));
  }
  b.make = [](const std::string& m) { return make_planner(m); };
  b.time_limit = a.time_limit;
  b.grace = a.grace;
  b.objective = mission::cost_kind_from_string(a.objective);
  b.report = [](const std::string& text) { std::cerr << text << "\n"; };
  install_sigint_handler();
  b.stop = &interrupted();

  bench::GapReport rep;
  try {
    rep = bench::gap_report(bench::make_instance(std::move(s)), plans, o);
  } catch (const std::invalid_argument& e) {
    throw mission::InputError("gap", e.what());
  }
  if (rep.summary.interrupted) {
    std::cerr << "gap: interrupted while bounding; no report\n";
    return kInterrupted;
  }
  if (a.deterministic)
    for (auto& r : rep.rows) r.seconds = 0;
  if (!a.csv.empty()) {
    if (a.csv == "-")
      std::cout << bench::write_csv(rep.rows);
    else
      write_file_atomic(a.csv, bench::write_csv(rep.rows));
  }
  if (a.csv != "-") std::cout << bench::write_gap_markdown(rep);
  const auto& sum = rep.summary;
  if (sum.verify_failures || sum.bound_conflicts || sum.crashes) {
    std::cerr << fmt::format("gap: {} verification failures, {} bound conflicts, {} crashes in the bounding methods\n",
                             sum.verify_failures, sum.bound_conflicts, sum.crashes);
    return kInternal;
  }
  if (sum.outside_invalid) {
    std::cerr << fmt::format("invalid: {} of {} plan{}\n", sum.outside_invalid, plans.size(),
                             plans.size() == 1 ? "" : "s");
    return kVerifyFailed;
  }
  return kOk;
}

}  // namespace

void add_gap_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "gap", "Verify plan files made elsewhere and report their cost and gap to the best proven lower bound "
             "(exit 0 all valid, 1 not)");
  auto a = std::make_shared<GapArgs>();
  cmd->add_option("SCENARIO", a->scenario, "Scenario file (or UxAS folder)")->required();
  cmd->add_option("PLAN", a->plans, "Plan files (JSON)")->required();
  auto* methods = cmd->add_option("--bound-method", a->bound_methods,
                                  "Methods run to prove the bound, comma-separated or repeated; the best bound "
                                  "any proves counts (default: exact)")
                     ->allow_extra_args(false);  // plan files may follow
  cmd->add_option("--time-limit", a->time_limit, "Seconds per bounding method")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--grace", a->grace, "Kill a bounding method still running this many seconds after its time limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  auto* bound = cmd->add_option("--bound", a->bound,
                                "A lower bound you already have, used instead of running a method (the report says "
                                "it is yours, not proven here)");
  bound->excludes(methods);
  cmd->add_option("--objective", a->objective, "Cost the plans are scored with (default: the scenario's)")
      ->check(CLI::IsMember({"cumulative", "minmax"}));
  cmd->add_option("--dot", a->dot, "Meaning of `.` (default: the scenario's, else completion)")
      ->check(CLI::IsMember({"completion", "assignment"}));
  cmd->add_option("--travel", a->travel,
                  "Travel model the plans were made with (default: the scenario's); travel no faster than max "
                  "speed along it is accepted")
      ->check(CLI::IsMember({"euclid", "visibility", "dubins"}));
  add_uxas_options(*cmd, a->uxas);
  cmd->add_option("--csv", a->csv, "Also write the rows as bench's CSV here (- for stdout, instead of the table)");
  cmd->add_flag("--deterministic", a->deterministic, "Write every wall-clock time as 0");
  cmd->callback([&run, a, bound] {
    const bool user_bound = bound->count() > 0;
    run = [a, user_bound] { return run_gap_cmd(*a, user_bound); };
  });
}

}  // namespace spaplan::app
