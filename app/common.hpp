// Shared plumbing of the CLI: exit codes, loading, atomic output.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::app {

// Documented in README.md ("Exit codes").
// 3 means a proven infeasibility and nothing else; 5 a solve that stopped
// (or ran out of a budget) before it found a plan, proving nothing.
enum Exit : int {
  kOk = 0,
  kVerifyFailed = 1,
  kBadInput = 2,
  kInfeasible = 3,
  kInternal = 4,
  kNoPlan = 5,
  kInterrupted = 130
};

// A solve that returned no plan: prints why on `err`, and when it merely
// stopped (exit 5) writes a record of it to `output` when given (a plan
// file with no vehicles, cost null, its status and the reason); returns the
// exit code for its status.
int report_no_plan(const schedule::Problem& p, const std::string& method, const schedule::SolveResult& r,
                   const std::string& output, std::ostream& err);

// Reads a scenario: a JSON file, or a folder of UxAS messages (imported
// with the default options; import warnings go to stderr, one line each).
// For a folder, *spec_origin is set to where its spec came from
// ("FILE: TaskRelationships"), to relocate spec errors there. Throws
// mission::InputError.
// `uxas`: the import's --uxas-cfg and --request (defaults: the cfg found
// beside the folder, the request it sends last); *node_limit receives the
// cfg's NumberNodesMaximum when there is one.
struct UxasChoice {
  std::string cfg;
  std::string request;
};
mission::Scenario load_scenario(const std::string& path, std::string* spec_origin = nullptr, const UxasChoice& uxas = {},
                                std::optional<long long>* node_limit = nullptr);
// The options above on a subcommand.
void add_uxas_options(CLI::App& cmd, UxasChoice& uxas);

// Writes via a temporary file in the same folder and a rename, so a killed
// run never leaves a half-written file. Throws mission::InputError.
void write_file_atomic(const std::string& path, const std::string& content);

// Set by SIGINT while a solve runs.
std::atomic<bool>& interrupted();
void install_sigint_handler();

// `--travel euclid|visibility|dubins` over the scenario's model ("" keeps it).
void set_travel(mission::Scenario& s, const std::string& travel);
// `--objective`, `--dot` ("" keeps the fallback) and `--loiter`.
mission::CostKind objective_or(const std::string& word, mission::CostKind fallback);
mission::DotSemantics dot_or(const std::string& word, mission::DotSemantics fallback);
schedule::LoiterPattern loiter_of(const std::string& word);

// The plan as text, one line per objective; after a replan at `replanned_at`
// each line says whether it is in the past or new.
void print_summary(const schedule::Plan& plan, std::ostream& os, std::optional<double> replanned_at = std::nullopt);

// `--deterministic`: the stats without wall-clock figures (those the
// method's specs declare as seconds).
void drop_wall_clock(nlohmann::json& stats, const std::string& method);

// The planner registry (planners.cpp): each planner's declared specs, in
// registry order; null / empty for an unknown method.
const std::vector<schedule::PlannerSpecs>& planner_specs();
const schedule::PlannerSpecs* find_planner(const std::string& method);
std::unique_ptr<schedule::Planner> make_planner(const std::string& method);
std::vector<std::string> planner_names();
std::vector<std::string> refining_methods();
// Every option a planner declares, once, with the methods that read it.
struct RegisteredOption {
  schedule::OptionSpec spec;
  std::vector<std::string> methods;
};
std::vector<RegisteredOption> planner_options();
const RegisteredOption* find_option(const std::vector<RegisteredOption>& all, const std::string& name);
// The generated tables of docs/algorithms.md ("Planners and their options").
std::string planners_markdown();
std::string options_markdown();
// The options that have a flag, on a subcommand, read into `values`.
void add_planner_options(CLI::App& cmd, const std::shared_ptr<schedule::OptionValues>& values);

// Subcommands register themselves on the app and return the flag telling
// whether they were chosen; run_* executes.
using Runner = std::function<int()>;
void add_parse_command(CLI::App& app, Runner& run);
void add_solve_command(CLI::App& app, Runner& run);
void add_verify_command(CLI::App& app, Runner& run);
void add_import_command(CLI::App& app, Runner& run);
void add_bench_command(CLI::App& app, Runner& run);
void add_generate_command(CLI::App& app, Runner& run);
void add_replan_command(CLI::App& app, Runner& run);
void add_amase_commands(CLI::App& app, Runner& run);
void add_serve_command(CLI::App& app, Runner& run);
void add_options_command(CLI::App& app, Runner& run);

}  // namespace spaplan::app
