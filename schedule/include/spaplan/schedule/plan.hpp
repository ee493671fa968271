// Plans: what a solver returns, what `verify` reads, and their JSON form.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "spaplan/mission/scenario.hpp"

namespace spaplan::schedule {

struct ScheduledObjective {
  std::string task;
  std::string vehicle;
  int atom = -1;         // -1: not given (the reader then matches by task and vehicle)
  int option = 0;        // index into Mission::options(task, vehicle)
  double arrive = 0;
  double start = 0;
  double end = 0;
  double loiter = 0;     // start - arrive
};

struct Waypoint {
  double x = 0;
  double y = 0;
  double t = 0;
  std::string kind;  // "travel", "task", "loiter"
  std::string task;  // task id on "task" waypoints
};

struct VehiclePlan {
  std::string id;
  double completion = 0;
  std::vector<ScheduledObjective> schedule;  // in flight order
  std::vector<Waypoint> waypoints;
};

// Model status of a solve, kept apart from whether the call failed (HiGHS).
// Which statuses carry a plan and what each certifies: docs/formats.md,
// "Certificates". Unknown: no plan was found and none was proven impossible
// (a budget inside the method ran out). Error: the call itself failed.
enum class Status { Optimal, Feasible, Infeasible, TimeLimit, NodeLimit, Interrupted, MemoryLimit, Error, Unknown };
const char* to_string(Status);
std::optional<Status> status_from_string(const std::string&);

struct Plan {
  std::string scenario;
  std::string spec;
  mission::CostKind objective = mission::CostKind::Cumulative;
  mission::DotSemantics dot = mission::DotSemantics::Completion;
  std::string method;
  double cost = 0;
  double lower_bound = 0;  // -infinity: no bound proven (written as null)
  Status status = Status::Feasible;
  // The file's "optimal" field: the status says it (no second flag to keep in step).
  bool optimal() const { return status == Status::Optimal; }
  std::vector<VehiclePlan> vehicles;  // one per scenario vehicle, in scenario order
  nlohmann::json stats = nlohmann::json::object();
};

nlohmann::json to_json(const Plan& p);
// Throws mission::InputError naming the JSON path.
Plan plan_from_json(const nlohmann::json& j, const std::string& source = "plan");
Plan read_plan_file(const std::string& path);
std::string write_plan_json(const Plan& p);

}  // namespace spaplan::schedule
