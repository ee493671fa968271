// What every command does around a planner: the termination from its
// limits, the solve, the verification every plan passes before it is
// printed, the finishing of its stats, the files written, and the record
// and exit code of a solve without a plan.
#pragma once

#include <atomic>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "spaplan/schedule/planner.hpp"

namespace spaplan::pipeline {

// The exit codes (README.md, "Exit codes"; a certificate like the statuses).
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

// The limits of a solve as the commands take them (negative: none).
// cfg_nodes: a UxAS cfg's NumberNodesMaximum, used when node_limit is none.
struct Limits {
  double time_limit = -1;
  long long node_limit = -1;
  double memory_limit_mb = -1;
  std::optional<long long> cfg_nodes;
};
schedule::Termination termination(const Limits& l, const std::atomic<bool>* stop);
// Whether the node limit in force is the cfg's.
bool node_limit_from_cfg(const Limits& l);

// A solve and the verification of its plan: `violations` lists what the
// verifier found wrong with the plan (empty: it may be printed).
struct Verified {
  schedule::SolveResult result;
  std::vector<std::string> violations;
  double seconds = 0;  // the solve's wall-clock time (the verification not included)
};
Verified solve_verified(schedule::Planner& planner, const schedule::Problem& p, const schedule::SolveOptions& o,
                        const schedule::Termination& stop);

// A plan that failed verification: says so on `err` (`what`: "the bnb
// plan"), one line per violation; returns kInternal.
int report_violations(const std::string& what, const std::vector<std::string>& violations, std::ostream& err);

// The stats as written: the solve's "seconds", and with `deterministic`
// without the wall-clock figures the method's specs declare.
void finish_stats(schedule::Plan& plan, const schedule::Termination& stop, bool deterministic);
void drop_wall_clock(nlohmann::json& stats, const std::string& method);

// The files of a verified plan (empty path: not written), each written
// atomically; returns the plan's JSON text.
struct Outputs {
  std::string plan;   // -o
  std::string lmcp;   // an AutomationResponse
  std::string svg;    // the map
  std::string gantt;  // the timeline
};
std::string write_outputs(const schedule::Problem& p, const schedule::Plan& plan, const Outputs& out);

// A solve that returned no plan: prints why on `err`, and when it merely
// stopped (exit 5) writes a record of it to `output` when given (a plan
// file with no vehicles, cost null, its status and the reason); returns the
// exit code for its status.
int report_no_plan(const schedule::Problem& p, const std::string& method, const schedule::SolveResult& r,
                   const std::string& output, std::ostream& err);

// Writes via a temporary file in the same folder and a rename, so a killed
// run never leaves a half-written file. Throws mission::InputError.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace spaplan::pipeline
