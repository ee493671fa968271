// What the MILP and NLP interfaces share: the outcome of a solve and where
// solver logs go.
#pragma once

#include <functional>
#include <limits>
#include <string>

namespace spaplan::solvers {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// The model status of a solve. Whether the call itself worked is reported
// apart from this (a solver that ran fine may still say Infeasible).
enum class SolveStatus {
  Optimal,      // proven optimal (MILP) / a KKT point within tolerance (NLP)
  Feasible,     // a feasible solution, optimality not proven
  Infeasible,   // proven infeasible (MILP) / locally infeasible (NLP)
  TimeLimit,    // stopped by the time limit (a solution may be present)
  NodeLimit,    // stopped by the node limit (MILP; a solution may be present)
  Interrupted,  // stopped by the caller's flag (a solution may be present)
  Error,        // the solver failed; see the message
};
const char* to_string(SolveStatus s);

// One line of solver output (no trailing newline). A null sink keeps the
// solver quiet: nothing is printed to stdout or stderr.
using LogSink = std::function<void(const std::string&)>;

// Polled by the solver while it runs (between nodes or iterations); true
// stops it with SolveStatus::Interrupted. Null: never.
using StopRequest = std::function<bool()>;

// The interface of a backend (the MILP and the NLP ones): its name, and a
// solve of a model under options.
template <class Model, class Options, class Result>
class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual Result solve(const Model& model, const Options& options) = 0;
};

}  // namespace spaplan::solvers
