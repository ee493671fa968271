// spaplan's public API (docs/api.md): load and validate a scenario, solve it
// with a named method and typed options, verify a plan, time a plan made
// elsewhere, score a plan against a bound, and add your own planner. The
// one header a program that links spaplan::spaplan needs; the types it
// names are those of the libraries below (schedule::Plan, mission::Scenario).
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "spaplan/mission/scenario.hpp"
#include "spaplan/pipeline/registry.hpp"
#include "spaplan/schedule/planner.hpp"

namespace spaplan {

using mission::CostKind;
using mission::DotSemantics;
using mission::InputError;
using mission::Scenario;
using schedule::CallStatus;
using schedule::Plan;
using schedule::Planner;
using schedule::PlannerSpecs;
using schedule::Status;

// The library's version, as `spaplan --version` prints it.
const char* version();

// --- Scenarios ---------------------------------------------------------------
// A scenario file (JSON, docs/formats.md) or a folder of UxAS messages
// (imported with the cfg found beside it; import warnings are appended to
// *warnings when given). Validated; throws InputError naming the place.
Scenario load_scenario(const std::string& path, std::vector<std::string>* warnings = nullptr);
// The same from JSON already in memory (`source` names it in errors).
Scenario scenario_from_json(const nlohmann::json& j, const std::string& source = "scenario");
nlohmann::json to_json(const Scenario& s);

// One objective of a vehicle's order: a task, the option (index into the
// task's options for that vehicle: direction, corner) and, when the spec
// names the same task for the vehicle more than once, the atom.
struct Visit {
  std::string task;
  int option = 0;
  int atom = -1;
};
// Orders by vehicle id, in flight order; vehicles not named fly nothing.
using Orders = std::map<std::string, std::vector<Visit>>;

// The spec's atomic objectives in written order (index: Visit::atom), each
// with the vehicles that may fly it, for a heuristic to assign. first_choice
// marks one valid selection: every `+` takes its first alternative (a
// heuristic that does not choose can fly exactly those). Throws InputError
// (or the spec's ParseError / BindError) when the spec does not bind.
struct Objective {
  int atom = -1;
  std::string task;
  std::string text;                   // as written: "A@v1" or "A"
  std::vector<std::string> vehicles;  // the vehicles that may fly it, in scenario order
  bool first_choice = true;
};
std::vector<Objective> objectives(const Scenario& s);

// --- Solving -----------------------------------------------------------------
struct SolveSettings {
  std::string method = "exact";  // a name of methods()
  // Unset: the scenario's objective and meaning of `.`.
  std::optional<CostKind> objective;
  std::optional<DotSemantics> dot;
  // Negative: no limit. The time limit holds in every stage of the method.
  double time_limit = -1;
  long long node_limit = -1;
  double memory_limit_mb = -1;
  // The methods' typed options by name (spaplan options lists them), as
  // text read by their declared type and range: {"seed", "7"}.
  std::map<std::string, std::string> options;
  bool circle_loiters = false;               // waypoints: circles instead of hexagons
  // Leave the wall-clock figures out of the plan's stats, as `solve
  // --deterministic` does: the same input then gives the same plan_json.
  bool deterministic = false;
  const std::atomic<bool>* stop = nullptr;   // raised: the solve stops, keeping its best plan
};

struct Solution {
  // Whether the call worked (call), and what it established (status, plan,
  // lower_bound, message): docs/formats.md, "Certificates".
  schedule::SolveResult result;
  // What the verifier found wrong with the plan; a plan that is not
  // verified is never returned (result.plan is then empty and result.call
  // an error naming the violations).
  double seconds = 0;
  bool ok() const { return result.ok(); }
  const Plan* plan() const { return result.plan ? &*result.plan : nullptr; }
};

// Solves and verifies. Throws InputError for bad input (an unknown method
// or option, an invalid scenario), and spec::ParseError or
// schedule::BindError (std::runtime_error, with the spec's line and
// column) for a spec that does not parse or bind, as verify and
// plan_from_orders do; a method that fails returns result.call == Error
// with the reason.
Solution solve(const Scenario& s, const SolveSettings& settings = {});

// The registered methods (built-in first, then register_planner's).
std::vector<std::string> methods();
const PlannerSpecs* method_specs(const std::string& method);
// Adds a planner through the contract every built-in keeps
// (schedule::Planner; docs/architecture.md, "Adding a planner").
using pipeline::register_planner;

// A planner that only assigns and orders (a heuristic written elsewhere,
// in C++ or Python): spaplan times what it returns (plan_from_orders),
// verifies and scores it. `stop` says when to return (poll should_stop()).
// It may throw InputError to say it found nothing (the solve's call then
// fails with that message). Registered like any planner: a --method name,
// bench runs it; status feasible (time_limit or interrupted when `stop`
// fired), no bound.
struct HeuristicContext {
  const Scenario& scenario;
  CostKind objective;
  DotSemantics dot;
  const schedule::Termination& stop;
};
using Heuristic = std::function<Orders(const HeuristicContext&)>;
void register_heuristic(const std::string& name, const std::string& summary, Heuristic heuristic);

// --- Plans ---------------------------------------------------------------------
// What is wrong with `plan` for `s` under the SPA semantics (empty: it is
// valid), the plan's own objective, and `.` as `dot` (unset: the scenario's).
std::vector<std::string> verify(const Scenario& s, const Plan& plan, std::optional<DotSemantics> dot = std::nullopt);

// A plan from orders made elsewhere: timed by the same earliest timing
// every method uses (loiters, synchronized starts), costed, with waypoints,
// status feasible, no bound, method `method`. Throws InputError when the
// orders name an unknown vehicle or task, do not select the spec's atoms
// (a `+` half-taken, an objective missing or twice), or admit no timing
// (the message says why).
Plan plan_from_orders(const Scenario& s, const Orders& orders, const std::string& method = "external",
                      std::optional<CostKind> objective = std::nullopt, std::optional<DotSemantics> dot = std::nullopt);
// The same inside a planner's solve: timed on the problem it was given
// (whose term may be a replan's residual, not the scenario's spec), its
// waypoints drawn with `loiter`. A Planner subclass returns
// schedule::result_of(plan) (it is feasible, with no bound).
Plan plan_from_orders(const schedule::Problem& p, const Orders& orders, const std::string& method,
                      schedule::LoiterPattern loiter = schedule::LoiterPattern::Hexagon);

// The cost of per-vehicle completions, and the relative gap of a cost to a
// proven lower bound: (cost - bound) / cost, 0 for a zero cost.
double cost_of(CostKind k, const std::vector<double>& completion);
double gap(double cost, double lower_bound);

// A plan as the CLI writes it (docs/formats.md), and back (throws InputError).
std::string plan_json(const Plan& p);
Plan plan_from_json(const std::string& text, const std::string& source = "plan");

}  // namespace spaplan
