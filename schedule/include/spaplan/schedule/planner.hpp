// The planner contract (docs/architecture.md, "Adding a planner", says what a planner must keep).
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::schedule {

// Combinable termination conditions (OMPL style): a planner polls
// `should_stop()`; the first condition that fires names the status.
class Termination {
 public:
  Termination() = default;
  static Termination time_limit(double seconds);
  static Termination node_limit(long long nodes);
  static Termination flag(const std::atomic<bool>* stop);  // e.g. SIGINT
  static Termination memory_limit(std::size_t bytes);       // search memory ceiling
  Termination operator|(const Termination& other) const;

  // nodes: the planner's own counter; bytes: its live search memory.
  bool should_stop(long long nodes = 0, std::size_t bytes = 0) const;
  // Why it stopped (after should_stop returned true).
  Status reason() const { return *reason_; }
  double elapsed() const;
  std::optional<double> time_left() const;  // seconds, for solvers with their own limit
  std::optional<long long> nodes_allowed() const;

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::optional<double> seconds_;
  std::optional<long long> nodes_;
  std::optional<std::size_t> bytes_;
  const std::atomic<bool>* flag_ = nullptr;
  std::shared_ptr<Status> reason_ = std::make_shared<Status>(Status::Feasible);
};

struct SolveOptions {
  LoiterPattern loiter = LoiterPattern::Hexagon;
  bool verbose = false;
  std::function<void(const std::string&)> log;  // solver log sink; null: quiet
  // Method-specific settings by name (e.g. "refine" -> "ipopt").
  std::vector<std::pair<std::string, std::string>> extra;
  std::optional<std::string> get(const std::string& key) const;
};

struct SolveResult {
  Status status = Status::Error;
  std::optional<Plan> plan;  // the best plan found (absent: none)
  double lower_bound = 0;
  std::string message;       // why infeasible / what failed
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual SolveResult solve(const Problem& p, const SolveOptions& o, const Termination& stop) = 0;
};

}  // namespace spaplan::schedule
