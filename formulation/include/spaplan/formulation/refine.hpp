// The loiter-and-speed NLP: for a fixed selection and per-vehicle order,
// choose every start time, loiter and travel-leg speed (within [min_speed,
// max_speed]) to save energy. See docs/algorithms.md, "Exact methods".
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::formulation {

// Fixed-wing power P(v) = a v^3 + b / v (W). Flying a leg of length d at v
// takes d / v seconds and d (a v^2 + b / v^2) joules.
double power(const mission::Vehicle& v, double speed);
double leg_energy(const mission::Vehicle& v, double distance, double speed);
// The speed a vehicle loiters at: the max-endurance speed argmin P(v) =
// (b / (3 a))^(1/4), clamped to [min_speed, max_speed].
double loiter_speed(const mission::Vehicle& v);

struct RefineOptions {
  std::string backend = "ipopt";  // "ipopt" or "nlopt"
  // nullopt: minimize energy with the plan's time objective as a hard cap.
  // w: minimize time objective + w * energy (J), no cap.
  std::optional<double> energy_weight;
  std::optional<double> time_limit;  // seconds
  std::function<bool()> stop_requested;
  std::function<void(const std::string&)> log;
  // For tests: start every variable pace at lo + f (hi - lo) of its range
  // instead of the nominal speed (times start at the nominal timing).
  std::optional<double> start_fraction;
};

struct RefineResult {
  bool ok = false;  // false: `message` says why; `plan` is then the nominal plan
  std::string message;
  schedule::Plan plan;  // timed with the chosen speeds; stats as below
  double cost = 0, cost_nominal = 0;
  double energy = 0, energy_nominal = 0;  // travel + loiter, J
  double loiter = 0, loiter_nominal = 0;  // total loiter, s
  // By vehicle, one per objective in flight order: the speed of the leg to
  // it (m/s); NaN for a leg of length 0.
  std::vector<std::vector<double>> leg_speeds;
  // The same legs' lengths (m), as the verifier measures them.
  std::vector<std::vector<double>> leg_lengths;
  // What was minimized (energy, or time objective + w * energy) at the
  // returned plan and at the nominal one.
  double objective = 0, objective_nominal = 0;
  bool converged = false;  // the NLP solver reported success
  // A lower bound on the NLP's optimum (the LP of its linearization at the
  // solver's point), and whether it certifies `objective` as the global
  // optimum for the assignment (converged, gap within 1e-6 relative).
  std::optional<double> dual_bound;
  bool global = false;
};

// Refines an assignment. The plan carries in stats: "refine" (an object:
// backend, minimized, time_cap or energy_weight, status, termination,
// iterations, max_violation, kkt (Ipopt), objective, objective_nominal,
// dual_bound, dual_gap, global and global_for or not_certified; see
// docs/formats.md), "refine_status", "energy", "energy_nominal", "loiter",
// "loiter_nominal", "cost_nominal", "leg_speeds" ({vehicle id: [speed or
// null, ...]}), "leg_lengths" ({vehicle id: [m, ...]}) and, with a weight,
// "energy_weight". Method, status and bounds are left to the caller;
// waypoints are added with `pattern`.
RefineResult refine(const schedule::Problem& p, const schedule::Assignment& a, const RefineOptions& o,
                    schedule::LoiterPattern pattern = schedule::LoiterPattern::Hexagon);

// Travel and loiter energy of a plan, the speed of each leg read from its
// arrive times (a leg flown in no time counts as flown at max_speed).
double plan_energy(const schedule::Problem& p, const schedule::Plan& plan);

// The assignment a plan flies (each vehicle's objectives in listed order).
// Objectives without an atom index are matched as the verifier does.
schedule::Assignment assignment_of(const schedule::Problem& p, const schedule::Plan& plan);

// Reads the options "refine" (ipopt | nlopt | none) and "energy_weight"
// (declared by refine_option_specs). Returns an error message for bad values.
struct RefineRequest {
  std::optional<RefineOptions> options;  // nullopt: no refinement
  std::string error;
};
RefineRequest refine_request(const schedule::SolveOptions& o);

// The declarations of those options and of the stats a refinement writes
// (for the specs of the planners that refine).
std::vector<schedule::OptionSpec> refine_option_specs();
std::vector<schedule::StatSpec> refine_stat_specs();

// Refines `plan` in place when the options ask for it. Its cost, status,
// optimal and lower_bound then describe the refined plan under variable
// speeds: lower_bound is a bound on the time objective with every vehicle at
// its maximum speed (max_speed_bound; -infinity when none), status is
// `optimal` only when that bound meets the cost, and the assignment stage's
// figures move to stats "assignment" ("lower_bound_nominal" repeats its
// bound). Returns a note for the caller when the refinement could not be
// applied (the plan is then the nominal one, with the same certificate).
std::string refine_plan(const schedule::Problem& p, schedule::Plan& plan, const schedule::SolveOptions& o,
                        const schedule::Termination& stop);

// A lower bound on the time objective of every plan of the problem under
// variable speeds (what the verifier accepts: travel at up to max_speed):
// the tree search on the same problem with every vehicle at its maximum
// speed (Mission::at_max_speed: the same legs and durations), within `stop`
// and a node budget.
struct SpeedBound {
  double value = -std::numeric_limits<double>::infinity();  // -infinity: none
  std::string by = "none";  // "nominal" (no vehicle can fly faster), "max_speed_search" or "none"
  // The search's figures: status, nodes, seconds, lower_bound (the plan
  // carries them as stats "max_speed_status", ...).
  nlohmann::json stats = nlohmann::json::object();
};
// `nominal_bound`: the assignment stage's proven bound, which is one when no
// vehicle's max_speed exceeds its speed.
SpeedBound max_speed_bound(const schedule::Problem& p, double nominal_bound, const schedule::Termination& stop,
                           long long node_budget = 50000);

}  // namespace spaplan::formulation

namespace spaplan::formulation::testing {
// Finite differences against the refinement NLP's exact derivatives, at a
// point moved off the nominal one (speeds inside their ranges) with
// arbitrary multipliers: the largest relative errors.
struct DerivativeErrors {
  double gradient = 0, jacobian = 0, hessian = 0;
  int speed_variables = 0;
};
DerivativeErrors refine_derivative_errors(const schedule::Problem& p, const schedule::Assignment& a,
                                          const RefineOptions& o);
}  // namespace spaplan::formulation::testing
