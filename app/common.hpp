// Shared plumbing of the CLI: the flags solve and replan share, printing,
// SIGINT. What a command does around a planner is in pipeline/.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "spaplan/mission/mission.hpp"
#include "spaplan/pipeline/pipeline.hpp"
#include "spaplan/pipeline/registry.hpp"
#include "spaplan/pipeline/scenario.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::app {

// Documented in README.md ("Exit codes"); pipeline/ owns them.
using pipeline::kBadInput;
using pipeline::kInfeasible;
using pipeline::kInternal;
using pipeline::kInterrupted;
using pipeline::kNoPlan;
using pipeline::kOk;
using pipeline::kVerifyFailed;

using pipeline::dot_or;
using pipeline::load_scenario;
using pipeline::loiter_of;
using pipeline::make_planner;
using pipeline::objective_or;
using pipeline::planner_names;
using pipeline::report_no_plan;
using pipeline::set_travel;
using pipeline::UxasChoice;
using pipeline::write_file_atomic;

// --uxas-cfg and --request on a subcommand.
void add_uxas_options(CLI::App& cmd, UxasChoice& uxas);

// The flags that solve and replan share, and their help texts (which say
// what each default is for that command) and validators.
struct PlanFlags {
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
  pipeline::Limits limits;
  UxasChoice uxas;
};
struct PlanFlagTexts {
  std::string method;     // --method
  std::string objective;  // --objective
  std::string dot;        // --dot
  std::string output;     // -o
  std::string travel;     // --travel
  std::string svg;        // --svg
  std::string gantt;      // --gantt
  CLI::Validator nodes, seconds, mib;
  // Called after -o (solve's --lmcp goes there).
  std::function<void(CLI::App&)> after_output;
};
void add_plan_flags(CLI::App& cmd, PlanFlags& f, const PlanFlagTexts& t);
// The solve options of those flags (loiter, verbose log to stderr).
schedule::SolveOptions solve_options(const PlanFlags& f);
// The plan on stdout: JSON with --json, else the summary unless --quiet.
void print_plan(const PlanFlags& f, const schedule::Plan& plan, const std::string& json,
                std::optional<double> replanned_at = std::nullopt);

// The whole file; an InputError at `path` saying `failure` when it cannot
// be opened.
std::string read_text(const std::string& path, const char* failure);

// Set by SIGINT while a solve runs.
std::atomic<bool>& interrupted();
void install_sigint_handler();

// The plan as text, one line per objective; after a replan at `replanned_at`
// each line says whether it is in the past or new.
void print_summary(const schedule::Plan& plan, std::ostream& os, std::optional<double> replanned_at = std::nullopt);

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
void add_gap_command(CLI::App& app, Runner& run);
void add_generate_command(CLI::App& app, Runner& run);
void add_replan_command(CLI::App& app, Runner& run);
void add_amase_commands(CLI::App& app, Runner& run);
void add_serve_command(CLI::App& app, Runner& run);
void add_options_command(CLI::App& app, Runner& run);

}  // namespace spaplan::app
