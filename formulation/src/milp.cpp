// The MILP of a planning problem (completion semantics). Why each family of
// constraints is there and why each big-M is valid: docs/algorithms.md,
// "Exact methods (MILP and NLP)".
#include "spaplan/formulation/milp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <map>
#include <tuple>

#include "spaplan/solvers/milp.hpp"
#include "milp_builder.hpp"

namespace spaplan::formulation {

namespace {

using schedule::Status;
using milp_detail::Builder;

Status status_of(solvers::SolveStatus s) {
  switch (s) {
    case solvers::SolveStatus::Optimal: return Status::Optimal;
    case solvers::SolveStatus::Feasible: return Status::Feasible;
    case solvers::SolveStatus::Infeasible: return Status::Infeasible;
    case solvers::SolveStatus::TimeLimit: return Status::TimeLimit;
    case solvers::SolveStatus::NodeLimit: return Status::NodeLimit;
    case solvers::SolveStatus::Interrupted: return Status::Interrupted;
    case solvers::SolveStatus::Error: return Status::Unknown;  // the call failed: solve_milp says so apart
  }
  return Status::Unknown;
}

}  // namespace

MilpOutcome solve_milp(const schedule::Problem& p, const MilpSettings& s) {
  MilpOutcome out;
  if (p.dot == mission::DotSemantics::Assignment) {
    out.call = schedule::CallStatus::Error;
    out.message =
        "milp: the MILP models completion semantics only; under `--dot assignment` use --method bnb or enumerate";
    return out;
  }
  std::optional<schedule::Timing> inc_timing;
  if (s.incumbent) {
    inc_timing = schedule::earliest_timing(p, *s.incumbent);
    if (!inc_timing->feasible) {
      if (s.log) s.log("milp: the incumbent has no timing and is ignored: " + inc_timing->reason);
      inc_timing.reset();
    }
  }
  // One deadline for building the model and for Cbc.
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(s.time_limit.value_or(0.0)));
  bool interrupted = false;
  auto reason = [&](Status st) { return st == Status::Interrupted && s.stop_reason ? s.stop_reason() : st; };
  auto should_stop = [&] {
    if (s.stop_requested && s.stop_requested()) interrupted = true;
    return interrupted || (s.time_limit && Clock::now() >= deadline);
  };
  Builder b(p);
  b.should_stop = should_stop;
  try {
    b.build(inc_timing ? std::optional<double>(inc_timing->cost) : std::nullopt);
  } catch (const Builder::Stopped&) {
    // Nothing is claimed from a model that was not finished.
    out.status = interrupted ? reason(Status::Interrupted) : Status::TimeLimit;
    out.message = fmt::format("milp: stopped ({}) while the model was built ({} variables, {} rows so far)",
                              schedule::to_string(out.status), b.model.variable_count(), b.model.row_count());
    out.stats["milp_status"] = "not_built";
    out.stats["build_seconds"] = std::chrono::duration<double>(Clock::now() - t0).count();
    return out;
  }
  out.stats["build_seconds"] = std::chrono::duration<double>(Clock::now() - t0).count();
  out.stats["variables"] = b.model.variable_count();
  out.stats["binaries"] = b.binaries();
  out.stats["rows"] = b.model.row_count();
  out.stats["arcs"] = b.arc_count();
  out.stats["horizon"] = b.horizon;
  if (inc_timing) {
    std::vector<double> x0 = b.start_vector(*s.incumbent, *inc_timing);
    out.stats["incumbent_cost"] = inc_timing->cost;
    const double viol = b.model.max_violation(x0);
    out.stats["start_violation"] = viol;
    // A start that violates the model is a bug in the model or the start.
    if (viol > 1e-6 && s.log) s.log("milp: the incumbent violates the model: " + b.model.describe_violation(x0, 1e-6));
    if (s.start_to_cbc) b.model.set_initial_solution(std::move(x0));
  }

  solvers::MilpOptions mo;
  if (s.time_limit) mo.time_limit = std::max(0.0, std::chrono::duration<double>(deadline - Clock::now()).count());
  mo.node_limit = s.node_limit;
  mo.log = s.log;
  mo.stop_requested = s.stop_requested;
  solvers::MilpResult r = solvers::make_cbc_solver()->solve(b.model, mo);
  // What became of the start, from Cbc's own state (docs/algorithms.md).
  out.stats["start_valid"] = r.start_valid;
  out.stats["start_accepted"] = r.start_accepted;
  if (r.start_accepted) out.stats["cbc_start_objective"] = r.cbc_start_objective;
  out.stats["start_outcome"] = !s.incumbent || !s.start_to_cbc ? "none"
                               : !r.start_valid    ? "invalid"
                               : !r.start_accepted ? (r.status == solvers::SolveStatus::TimeLimit ||
                                                              r.status == solvers::SolveStatus::Interrupted
                                                          ? "not_handed_over"
                                                          : "rejected_by_cbc")
                               : r.start_improved  ? "improved"
                                                   : "kept";
  out.stats["nodes"] = r.nodes;
  out.stats["milp_seconds"] = r.seconds;
  out.stats["milp_status"] = solvers::to_string(r.status);
  out.status = reason(status_of(r.status));
  if (!r.ok || r.status == solvers::SolveStatus::Error) {
    out.call = schedule::CallStatus::Error;
    out.status = Status::Unknown;
    out.message = "milp: " + r.message;
    if (r.solution.empty()) return out;
  }
  if (r.status == solvers::SolveStatus::Infeasible) {
    out.message = "milp: no selection, assignment and order admits a timing (the MILP is infeasible)";
    return out;
  }
  out.lower_bound = std::isfinite(r.bound) ? std::max(0.0, r.bound) : 0.0;
  out.stats["milp_objective"] = r.objective;
  out.stats["milp_bound"] = r.bound;
  if (r.solution.empty()) {
    out.message = fmt::format("milp: stopped ({}) before any solution was found", schedule::to_string(out.status));
    return out;
  }
  out.objective = r.objective;
  std::string why;
  std::optional<schedule::Assignment> a = b.extract(r.solution, why);
  if (!a) {
    out.call = schedule::CallStatus::Error;
    out.status = Status::Unknown;
    out.message = "milp: internal error: " + why;
    return out;
  }
  schedule::Timing tm = schedule::earliest_timing(p, *a);
  if (!tm.feasible) {
    out.call = schedule::CallStatus::Error;
    out.status = Status::Unknown;
    out.message = "milp: internal error: the MILP solution has no timing: " + tm.reason;
    return out;
  }
  // Earliest timing can only improve on the MILP's own times; a proven
  // optimum must be matched exactly (up to the solver's tolerances).
  const double tol = 1e-6 * std::max(1.0, std::abs(r.objective));
  out.stats["retimed_cost"] = tm.cost;
  if (tm.cost > r.objective + tol || (r.status == solvers::SolveStatus::Optimal && tm.cost < r.objective - tol)) {
    out.message = fmt::format("milp: internal error: the re-timed cost {:.9g} differs from the MILP objective {:.9g}",
                              tm.cost, r.objective);
    if (out.status == Status::Optimal) out.status = Status::Feasible;
  }
  out.lower_bound = std::min(out.lower_bound, tm.cost);
  out.assignment = std::move(a);
  out.timing = std::move(tm);
  return out;
}

}  // namespace spaplan::formulation
