// The planner contract (docs/architecture.md, "Adding a planner", says what a
// planner must keep; docs/formats.md, "Certificates", what each status claims).
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spaplan/schedule/options.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/stats.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::schedule {

// Combinable termination conditions (OMPL style): a planner polls
// `should_stop()`. Every condition that has fired is kept (`reasons()`);
// the first of those that held on the stopping poll names the status.
class Termination {
 public:
  Termination() = default;
  static Termination time_limit(double seconds);
  static Termination node_limit(long long nodes);
  static Termination flag(const std::atomic<bool>* stop);  // e.g. SIGINT
  static Termination memory_limit(std::size_t bytes);       // search memory ceiling
  // Both conditions: the tighter limit of each kind, every flag.
  Termination operator|(const Termination& other) const;

  // nodes: the planner's own counter; bytes: its live search memory.
  bool should_stop(long long nodes = 0, std::size_t bytes = 0) const;
  // Why it stopped (after should_stop returned true): of the conditions
  // that held on that poll, the first in the order flag, nodes, memory, time.
  Status reason() const { return *last_; }
  // Every condition that has held on some poll so far, each once, in the
  // order they were first seen.
  const std::vector<Status>& reasons() const { return *reasons_; }
  double elapsed() const;
  std::optional<double> time_left() const;  // seconds, for solvers with their own limit
  std::optional<long long> nodes_allowed() const;

 private:
  void fired(Status s) const;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::optional<double> seconds_;
  std::optional<long long> nodes_;
  std::optional<std::size_t> bytes_;
  std::vector<const std::atomic<bool>*> flags_;
  std::shared_ptr<std::vector<Status>> reasons_ = std::make_shared<std::vector<Status>>();
  std::shared_ptr<Status> last_ = std::make_shared<Status>(Status::Feasible);
};

struct SolveOptions {
  LoiterPattern loiter = LoiterPattern::Hexagon;
  bool verbose = false;
  std::function<void(const std::string&)> log;  // solver log sink; null: quiet
  // The method's own settings, typed and declared in its PlannerSpecs::options
  // (e.g. "refine" -> "ipopt").
  OptionValues values;
};

// What a planner can do, declared once: the CLI, `bench`, the docs and the
// tests read it instead of lists of names.
struct PlannerSpecs {
  std::string name;     // the --method name
  std::string summary;  // one line for --help and the docs
  // Proves the optimum (status optimal) when it runs to completion, under
  // completion / assignment semantics of `.`.
  bool exact_completion = false;
  bool exact_assignment = false;
  // Plans under `--dot assignment` at all (else the call fails).
  bool dot_assignment = true;
  // Takes time windows and `~` (every planner does: the timing is shared).
  bool windows = true;
  // Proves `infeasible` whenever the problem is (when run without limits).
  bool proves_infeasible = false;
  // Reports a finite lower_bound when it stops early.
  bool proves_bounds = false;
  // Honours the refinement options (`--refine`, `--energy-weight`).
  bool refines = false;
  std::vector<OptionSpec> options;  // the options it reads
  std::vector<StatSpec> stats;      // the stats it writes (besides the common ones)

  bool exact(mission::DotSemantics dot) const {
    return dot == mission::DotSemantics::Completion ? exact_completion : exact_assignment;
  }
};

// The outcome of a call. As in HiGHS (HighsStatus vs HighsModelStatus),
// whether the call worked is kept apart from what it established about the
// problem: `call` is Error exactly when the call failed (`message` says
// why; no plan, no claim, `status` means nothing). Otherwise `status` is the
// model status; docs/formats.md, "Certificates", says for each which come
// with a plan and what cost, lower_bound and gap then mean.
struct SolveResult {
  CallStatus call = CallStatus::Ok;
  Status status = Status::Unknown;
  std::optional<Plan> plan;  // the best plan found (absent: none)
  double lower_bound = 0;    // proven bound on the optimum (-inf: none)
  std::string message;       // why infeasible / what failed / a note
  bool ok() const { return call == CallStatus::Ok; }
  const char* word() const { return status_word(call, status); }
  static SolveResult failure(std::string why);
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlannerSpecs specs() const = 0;
  std::string name() const { return specs().name; }
  virtual SolveResult solve(const Problem& p, const SolveOptions& o, const Termination& stop) = 0;
};

// The one way a planner finishes a plan it found: status, the bound clamped
// to the cost (a bound above the cost is no bound: min; NaN: none),
// waypoints, and the result carrying both.
void finish_plan(const Problem& p, Plan& plan, Status status, double lower_bound, LoiterPattern loiter);
SolveResult result_of(Plan plan, std::string message = {});
// The result for the assignment a planner found: timed by earliest_timing
// over the whole problem (exactly what `verify` recomputes), with method,
// stats, status and bound (the bound is the cost when optimal), finished
// by finish_plan. A timing that hit its budget keeps the plan but not an
// `optimal`; an assignment without a timing is an internal error (a failed
// call, never a printed plan).
SolveResult result_of_assignment(const Problem& p, const Assignment& a, const std::string& method, Status status,
                                 double lower_bound, nlohmann::json stats, LoiterPattern loiter,
                                 std::string message = {});

}  // namespace spaplan::schedule
