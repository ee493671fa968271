// The MILP of a whole planning problem under completion semantics (see
// docs/algorithms.md, "Exact methods"): choices, assignment, per-vehicle
// sequencing, timing, `.`/`S` precedence, synchronized starts and the cost,
// in one model solved by Cbc.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::formulation {

struct MilpSettings {
  // A feasible assignment (e.g. the tree search's incumbent): Cbc's first
  // incumbent, and its cost bounds the horizon of every big-M.
  std::optional<schedule::Assignment> incumbent;
  // false: the incumbent only bounds the horizon and is not handed to Cbc
  // (to measure what the start itself is worth: bench/warm_start.cpp).
  bool start_to_cbc = true;
  std::optional<double> time_limit;  // seconds
  std::optional<long long> node_limit;
  std::function<bool()> stop_requested;          // e.g. SIGINT (may include the caller's clock)
  // Why stop_requested fired (e.g. Termination::reason); null: Interrupted.
  std::function<schedule::Status()> stop_reason;
  std::function<void(const std::string&)> log;   // Cbc's log; null: quiet
};

struct MilpOutcome {
  // Error: the call failed (message says why; status is Unknown, though a
  // solution Cbc had may still be given).
  schedule::CallStatus call = schedule::CallStatus::Ok;
  // Optimal, Feasible, TimeLimit, NodeLimit, Interrupted (with or without a
  // solution), Infeasible.
  schedule::Status status = schedule::Status::Unknown;
  bool failed() const { return call == schedule::CallStatus::Error; }
  // The best solution, re-timed by earliest_timing (so exactly consistent).
  std::optional<schedule::Assignment> assignment;
  std::optional<schedule::Timing> timing;
  double objective = 0;    // the MILP's objective of that solution
  double lower_bound = 0;  // proven
  std::string message;
  // variables, binaries, rows, horizon, nodes, seconds, start_accepted, ...
  nlohmann::json stats = nlohmann::json::object();
};

// Builds and solves the MILP. Under DotSemantics::Assignment the call fails
// (the model encodes completion semantics only).
MilpOutcome solve_milp(const schedule::Problem& p, const MilpSettings& s);

}  // namespace spaplan::formulation
