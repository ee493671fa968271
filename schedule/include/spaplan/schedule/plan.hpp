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

// Model status of a solve: what it established about the problem. Whether
// the call itself worked is a CallStatus, apart from it (HiGHS's
// HighsStatus vs HighsModelStatus). Which statuses carry a plan and what
// each certifies: docs/formats.md, "Certificates". Unknown: no plan was
// found and none was proven impossible (a budget inside the method ran out).
enum class Status { Optimal, Feasible, Infeasible, TimeLimit, NodeLimit, Interrupted, MemoryLimit, Unknown };
const char* to_string(Status);
std::optional<Status> status_from_string(const std::string&);

// Whether a call worked. Error: it failed (bad input for the method, a
// solver failure); then there is no plan, no claim, and no model status.
enum class CallStatus { Ok, Error };
// The word written for an outcome: "error" for a failed call, else the
// model status's word.
const char* status_word(CallStatus call, Status status);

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
