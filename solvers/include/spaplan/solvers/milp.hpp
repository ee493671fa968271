// Mixed-integer linear programs: our own model type and the solver
// interface. Minimization only; the backend (COIN-OR Cbc) is hidden.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "spaplan/solvers/common.hpp"

namespace spaplan::solvers {

struct Variable {
  double lower = 0;
  double upper = kInf;
  bool integer = false;
  double cost = 0;  // objective coefficient
  std::string name;
};

struct Term {
  int var = -1;
  double coef = 0;
};

// lower <= sum coef * x[var] <= upper (either side may be infinite).
struct Row {
  std::vector<Term> terms;
  double lower = -kInf;
  double upper = kInf;
  std::string name;
};

class MilpModel {
 public:
  int add_variable(Variable v);
  int add_continuous(double lower, double upper, double cost = 0, std::string name = {});
  int add_binary(double cost = 0, std::string name = {});
  // Terms on the same variable are summed; zero coefficients dropped.
  int add_row(std::vector<Term> terms, double lower, double upper, std::string name = {});
  void set_objective_offset(double c) { offset_ = c; }
  // A complete starting solution (one value per variable), handed to the
  // solver as its first incumbent. It is checked; an infeasible start is
  // ignored with a log line.
  void set_initial_solution(std::vector<double> x) { initial_ = std::move(x); }

  int variable_count() const { return static_cast<int>(vars_.size()); }
  int row_count() const { return static_cast<int>(rows_.size()); }
  const std::vector<Variable>& variables() const { return vars_; }
  const std::vector<Row>& rows() const { return rows_; }
  Variable& variable(int j) { return vars_[j]; }
  double objective_offset() const { return offset_; }
  const std::optional<std::vector<double>>& initial_solution() const { return initial_; }

  double objective_value(std::span<const double> x) const;
  // The largest violation of a bound, a row or integrality by x, each
  // relative to max(1, |bound|) (0 when x is feasible).
  double max_violation(std::span<const double> x) const;
  // Names the worst violated bound or row (empty when none exceeds tol).
  std::string describe_violation(std::span<const double> x, double tol) const;

 private:
  std::vector<Variable> vars_;
  std::vector<Row> rows_;
  double offset_ = 0;
  std::optional<std::vector<double>> initial_;
};

struct MilpOptions {
  std::optional<double> time_limit;     // wall-clock seconds
  std::optional<long long> node_limit;  // branch-and-bound nodes
  // Stop when (objective - bound) <= max(absolute_gap, relative_gap * |objective|).
  double relative_gap = 1e-9;
  double absolute_gap = 1e-7;
  LogSink log;               // null: quiet
  StopRequest stop_requested;  // e.g. SIGINT
  // Cbc only. With a time limit or a stop request, Cbc runs in a child
  // process that is ended when it outlives either (Cbc polls only between
  // nodes and cut passes). true: in this process, where the request is
  // polled only at Cbc's events and Clp's iterations, and is called in
  // this process (a request that counts its calls, say, counts them all).
  // Either way a SIGINT that arrives during a solve in this process is held
  // back until it returns (Clp would otherwise take it), and ends it.
  bool in_process = false;
};

struct MilpResult {
  bool ok = false;      // the solver ran; false: `message` says what failed
  std::string message;
  SolveStatus status = SolveStatus::Error;
  double objective = kInf;  // of `solution`, offset included
  double bound = -kInf;     // proven lower bound, offset included
  std::vector<double> solution;  // empty: none found
  // The initial solution (docs/algorithms.md, "The Cbc driver"):
  //   start_valid     it satisfies the model (our own check, within 1e-6);
  //   start_accepted  Cbc holds it as its incumbent: its best objective after
  //                   the hand-over, read back from Cbc, is the start's;
  //   start_improved  the solution returned is strictly better than the start
  //                   (false: the start itself came back, or an equal one).
  bool start_valid = false;
  bool start_accepted = false;
  bool start_improved = false;
  double cbc_start_objective = kInf;  // Cbc's incumbent objective after the hand-over (offset included)
  // LP solvers (Clp) only, at an optimum: each row's dual price, the rate of
  // change of the optimum with the row's active bound.
  std::vector<double> row_duals;
  long long nodes = 0;
  double seconds = 0;
};

using MilpSolver = Solver<MilpModel, MilpOptions, MilpResult>;

// COIN-OR Cbc: branch and cut with probing, Gomory, knapsack, clique, MIR,
// flow-cover and two-step MIR cuts, rounding and diving heuristics; a valid
// start becomes Cbc's incumbent (and so its cutoff). The time limit and the
// stop request are polled between Cbc's nodes and cut passes and between
// Clp's simplex iterations. Single-threaded, hence deterministic for a given
// model when no time limit fires.
std::unique_ptr<MilpSolver> make_cbc_solver();

// COIN-OR Clp, for linear programs (no integer variables: refused with a
// message): the dual simplex alone. Deterministic.
std::unique_ptr<MilpSolver> make_clp_solver();

}  // namespace spaplan::solvers
