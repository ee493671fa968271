// The benchmark runner: every method on every instance, each plan verified,
// results as CSV rows and markdown tables.
//
// The runner does not know the planners: it gets a factory (the CLI passes
// its registry, app::make_planner), so bench/ does not depend on app/.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "spaplan/bench/generator.hpp"
#include "spaplan/mission/scenario.hpp"
#include "spaplan/schedule/planner.hpp"

namespace spaplan::bench {

using PlannerFactory = std::function<std::unique_ptr<schedule::Planner>(const std::string& method)>;

// One instance of a sweep: a scenario plus the family/size/seed it came
// from (zero/empty for a scenario whose name is not a generated one).
struct Instance {
  std::string name;
  std::string family;
  int vehicles = 0;
  int tasks = 0;
  std::uint64_t seed = 0;
  mission::Scenario scenario;
};
Instance make_instance(const InstanceSpec& spec);          // generates
Instance make_instance(mission::Scenario scenario);        // e.g. read from a file

// "1,2,5-8" -> {1,2,5,6,7,8}. Throws std::invalid_argument naming `what`.
std::vector<long long> parse_int_list(std::string_view text, std::string_view what);
// Comma-separated words, empty items dropped.
std::vector<std::string> parse_word_list(std::string_view text);

// Every combination, in the order family, vehicles, tasks, seed (sizes
// ascending as given), so a run proceeds from small to large.
std::vector<InstanceSpec> grid(const std::vector<std::string>& families, const std::vector<int>& vehicles,
                               const std::vector<int>& tasks, const std::vector<std::uint64_t>& seeds);

// `--shard I/N`, I in 1..N. Throws std::invalid_argument.
struct Shard {
  int index = 1;
  int count = 1;
};
Shard parse_shard(std::string_view text);
// The I-th of N disjoint slices: instances k with k % N == I - 1. Round
// robin, because the grid runs from small to large: each shard gets a
// similar mix of sizes. Every instance stays whole (all its methods).
template <class T>
std::vector<T> shard_slice(const std::vector<T>& all, Shard s) {
  std::vector<T> out;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(s.count)) == s.index - 1) out.push_back(all[k]);
  return out;
}

// One CSV row: one instance and one method.
struct Row {
  std::string instance;
  std::string family;
  int vehicles = 0;
  int tasks = 0;
  std::uint64_t seed = 0;
  int objectives = 0;  // atom x allowed-vehicle pairs
  std::string method;
  std::string status;  // schedule::to_string(Status); "error" also for a plan that failed verification
  std::optional<double> cost;         // of a verified plan
  std::optional<double> lower_bound;  // the method's own bound
  std::optional<double> gap;          // (cost - best bound of the instance) / cost
  double seconds = 0;
  std::optional<long long> nodes;     // stats "nodes" (enumerate: "candidates")
  std::string message;                // why error / infeasible, notes
  // The method's new best plans as (seconds, cost), from its stats
  // `trajectory_seconds` and `trajectory` (lns); not in the CSV
  // (convergence.hpp writes it).
  std::vector<std::pair<double, double>> trajectory;
};

// An outside program run on every instance (`bench --external`): a /bin/sh
// command whose {scenario}, {plan} and {time_limit} are replaced by a
// scenario file it reads, the plan file it must write (both shell-quoted)
// and the time limit in seconds (external.hpp).
struct External {
  std::string name;     // its method column
  std::string command;
};

// A row of `inst` with its instance columns filled (no method yet).
Row row_of(const Instance& inst);

struct BenchOptions {
  std::vector<std::string> methods;
  std::vector<External> externals;  // run after the methods, in this order
  double time_limit = 10;  // seconds per method and instance
  std::optional<mission::CostKind> objective;  // default: the scenario's
  PlannerFactory make;
  const std::atomic<bool>* stop = nullptr;  // e.g. SIGINT: stops the current solve and the sweep
  // Each solve runs in a forked child process: a crash (a segfault inside a
  // solver library) becomes an error row, and a method still running
  // `grace` seconds after its time limit is killed (a time_limit row
  // without a plan). false: solve in this process.
  bool isolate = true;
  double grace = 10;
  // Called before each solve: (1-based run number, total runs, instance, method).
  std::function<void(std::size_t, std::size_t, const std::string&, const std::string&)> progress;
  // Loud reports (a plan failing verification, a bound above a verified
  // cost, a crash, a kill).
  std::function<void(const std::string&)> report;
};

struct BenchSummary {
  std::vector<Row> rows;
  int verify_failures = 0;  // plans that failed schedule::verify (bugs)
  int bound_conflicts = 0;  // instances where a proven bound exceeds a verified cost (bugs)
  int crashes = 0;          // solves that died (signal, or no result): bugs
  bool interrupted = false;  // the stop flag was raised: rows hold the instances completed before
  int outside_invalid = 0;  // plans made elsewhere (external, gap) that failed verification: not ours
};

// The best proven bound of an instance's rows (max over the bounds of rows
// that are not errors; 0 when none), and the gap of a cost to it.
double best_bound(const std::vector<Row>& rows);
double gap_to(double cost, double bound);

// The gaps of an instance's rows to their best bound, and the cross-checks
// a correct set of methods never trips (a bound above a verified cost, an
// "infeasible" beside a verified plan). Rows from `first_outside` on hold
// plans made elsewhere: they prove no bound, and one whose verified cost
// meets the best proven bound says so in its message (its status stays
// feasible, as a built-in heuristic's does).
void finish_instance(std::vector<Row>& rows, std::size_t first_outside, const std::string& instance,
                     const BenchOptions& o, BenchSummary& sum);

// Runs every method, then every external, on one instance; rows in that order. `run0` numbers
// the progress calls.
std::vector<Row> run_instance(const Instance& inst, const BenchOptions& o, BenchSummary& sum, std::size_t run0 = 0,
                              std::size_t runs = 0);
BenchSummary run_bench(const std::vector<Instance>& instances, const BenchOptions& o);

// CSV (RFC 4180 quoting for the message). Every shard writes the header
// unless told not to, so `tail -n +2` (or --no-header) concatenates them.
const std::vector<std::string>& csv_columns();
std::string csv_header();
std::string csv_row(const Row& r);
std::string write_csv(const std::vector<Row>& rows, bool header = true);
// Reads what write_csv wrote (several files concatenated, repeated headers
// skipped). Throws std::invalid_argument naming `source` and the line.
std::vector<Row> read_csv(const std::string& text, const std::string& source = "csv");

// Markdown: a summary per method, the proven-optimal count per size, then
// per instance the cost of each method with its gap to the best bound, and
// time, nodes and status. `methods` fixes the column order (empty: the order
// of first appearance in rows).
std::string write_markdown(const std::vector<Row>& rows, std::vector<std::string> methods = {});

}  // namespace spaplan::bench
