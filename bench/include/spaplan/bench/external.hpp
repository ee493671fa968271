// Plans made elsewhere: an outside program run on bench instances
// (`bench --external`), and plan files scored against a proven bound
// (`spaplan gap`). Such a plan is verified like every other before it
// counts; its own claims (status, lower_bound) are ignored, because an
// outside program proves nothing here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "spaplan/bench/runner.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::bench {

// `--external` arguments: "NAME=CMD" names the column (NAME of letters,
// digits, '_', '-', '.'), a bare "CMD" is `external`, `external2`, ... in
// order. Throws std::invalid_argument for an empty command, a name used
// twice or taken by one of `methods`, or a command without {plan}.
std::vector<External> parse_externals(const std::vector<std::string>& args, const std::vector<std::string>& methods);

// 'text' for /bin/sh (a ' inside becomes '\'').
std::string shell_quote(const std::string& text);
// The command with {scenario}, {plan} (shell-quoted) and {time_limit}
// replaced; any other {word} is left as it is (a shell's ${VAR} too).
std::string substitute(const std::string& command, const std::string& scenario, const std::string& plan,
                       double time_limit);

// A plan made elsewhere, checked: `row` is `base` with status "feasible"
// and the plan's cost when the verifier finds nothing wrong; otherwise
// status "error", no cost, and `violations` holds the verifier's lines
// (the message its first three). The plan's objective must be the
// problem's: its cost is checked under that objective only.
struct OutsideResult {
  Row row;
  std::vector<std::string> violations;
  std::string report;  // a loud line for stderr (invalid plan, kill), or empty
};
OutsideResult score_plan(const schedule::Problem& p, const schedule::Plan& plan, const Row& base);

// Runs one external on one instance: writes `scenario` (with the
// problem's objective) to a fresh temporary folder, runs the command
// through /bin/sh in a process group of its own (stdin and stdout
// /dev/null, stderr kept for messages), kills the group when it runs
// past o.time_limit + o.grace or when *o.stop is raised, then reads and
// scores the plan file it wrote. A non-zero exit, no plan file or an
// unreadable one is an error row carrying the end of its stderr.
OutsideResult run_external(const External& e, const mission::Scenario& scenario, const schedule::Problem& p,
                           const Row& base, const BenchOptions& o);

// `spaplan gap`: plan files against the best bound proven on their scenario.
struct PlanFile {
  std::string path;
  schedule::Plan plan;
};
struct GapOptions {
  // Runs o.methods on the instance (as bench does, same isolation) and
  // takes the best bound they prove; o.externals must be empty.
  BenchOptions bench;
  std::optional<double> user_bound;  // instead: the user's bound, not proven here (no method runs)
};
struct GapReport {
  std::string instance;
  mission::CostKind objective = mission::CostKind::Cumulative;
  mission::DotSemantics dot = mission::DotSemantics::Completion;
  std::vector<Row> rows;             // the bounding methods' rows, then one per plan file
  std::vector<std::string> plans;    // per row: the plan file ("" for a bounding method)
  double bound = 0;
  bool user_bound = false;
  BenchSummary summary;              // crashes, conflicts, invalid plans, interrupted
};
// Throws what bind throws (the scenario's spec) and std::invalid_argument.
GapReport gap_report(const Instance& inst, const std::vector<PlanFile>& plans, const GapOptions& o);
// The report as markdown: what the bound is and where it comes from, then
// one line per row.
std::string write_gap_markdown(const GapReport& r);

}  // namespace spaplan::bench
