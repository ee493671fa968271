// Plan files: JSON in a fixed key order (write_plan_json output is stable
// byte for byte; numbers are printed so they read back exactly), and a
// strict reader whose errors name the JSON path:
//   vehicles[0].schedule[1].start: expected a finite number, got "x"
// plan_from_json(j) reports bare paths; with a source other than the default
// "plan", and always in read_plan_file, messages are prefixed with it
// (`plans/p.json: vehicles[0]...`, `plans/p.json:3:7: invalid JSON: ...`).
//
// Optional members and their defaults: dot ("completion"), method (""),
// lower_bound (0; null: none proven, read as -infinity), optimal (status == "optimal"; refused when it disagrees with a given status), status ("optimal" when
// optimal is true, else "feasible"), stats ({}), and per schedule item atom
// (-1, not given; omitted on output when -1), option (0), arrive (start),
// loiter (start - arrive); waypoints ([]). A schedule item may repeat its
// vehicle's id as "vehicle"; ScheduledObjective::vehicle always comes from
// the enclosing vehicle. cost and lower_bound are written as null when not
// finite; a null cost reads back as +infinity (no solution).
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <utility>

#include "spaplan/mission/json_input.hpp"
#include "spaplan/schedule/plan.hpp"

namespace spaplan::schedule {

namespace ji = mission::json_input;
using mission::InputError;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

using ji::element;
using ji::fail;
using ji::member;

const ji::Keys kStatusNames = {"optimal",     "feasible",     "infeasible", "time_limit", "node_limit",
                               "interrupted", "memory_limit", "unknown"};
const ji::Keys kPlanKeys = {"scenario", "spec",    "objective", "dot",      "method", "cost",
                            "lower_bound", "optimal", "status",    "vehicles", "stats"};
const ji::Keys kVehicleKeys = {"id", "completion", "schedule", "waypoints"};
const ji::Keys kItemKeys = {"task", "vehicle", "atom", "option", "arrive", "start", "end", "loiter"};
const ji::Keys kWaypointKeys = {"x", "y", "t", "kind", "task"};
const ji::Keys kWaypointKinds = {"travel", "task", "loiter"};

using ji::if_present;

// A non-empty string.
std::string id(const json& j, const std::string& path, const char* what) {
  if (!j.is_string() || j.get_ref<const std::string&>().empty()) fail(path, fmt::format("expected {}, got {}", what, ji::describe(j)));
  return j.get<std::string>();
}

// A cost or bound: a finite number, or null for +infinity.
double bound(const json& j, const std::string& path) {
  if (j.is_null()) return std::numeric_limits<double>::infinity();
  if (!j.is_number() || !std::isfinite(j.get<double>())) {
    fail(path, fmt::format("expected a finite number or null (none), got {}", ji::describe(j)));
  }
  return j.get<double>();
}

template <class J>
J bound_json(double v) {
  return std::isfinite(v) ? J(v) : J(nullptr);
}

ScheduledObjective read_item(const json& j, const std::string& path, const std::string& vehicle) {
  ji::as_object(j, path, kItemKeys);
  ScheduledObjective o;
  o.vehicle = vehicle;
  o.task = id(ji::require(j, path, "task"), member(path, "task"), "a task id");
  if_present(j, path, "vehicle", [&](const json& x, const std::string& p) {
    if (ji::get_string(x, p) != vehicle) {
      fail(p, fmt::format("expected {} (the enclosing vehicle), got {}", ji::quote(vehicle), ji::describe(x)));
    }
  });
  if_present(j, path, "atom", [&](const json& x, const std::string& p) { o.atom = ji::get_int(x, p, 0); });
  if_present(j, path, "option", [&](const json& x, const std::string& p) { o.option = ji::get_int(x, p, 0); });
  o.start = ji::require_number(j, path, "start");
  o.end = ji::require_number(j, path, "end");
  o.arrive = o.start;
  ji::read_number(j, path, "arrive", ji::kFinite, o.arrive);
  o.loiter = o.start - o.arrive;
  ji::read_number(j, path, "loiter", ji::kFinite, o.loiter);
  return o;
}

Waypoint read_waypoint(const json& j, const std::string& path) {
  ji::as_object(j, path, kWaypointKeys);
  Waypoint w;
  w.x = ji::require_number(j, path, "x");
  w.y = ji::require_number(j, path, "y");
  w.t = ji::require_number(j, path, "t");
  const std::string kind_path = member(path, "kind");
  w.kind = std::string(*(kWaypointKinds.begin() + ji::get_choice(ji::require(j, path, "kind"), kind_path, kWaypointKinds)));
  if_present(j, path, "task", [&](const json& x, const std::string& p) { w.task = ji::get_string(x, p); });
  if (w.kind == "task" && w.task.empty()) fail(member(path, "task"), "expected the task id of a \"task\" waypoint");
  return w;
}

VehiclePlan read_vehicle(const json& j, const std::string& path) {
  ji::as_object(j, path, kVehicleKeys);
  VehiclePlan v;
  v.id = id(ji::require(j, path, "id"), member(path, "id"), "a vehicle id");
  v.completion = ji::require_number(j, path, "completion");
  v.schedule = ji::read_list(ji::require(j, path, "schedule"), member(path, "schedule"),
                             [&](const json& x, const std::string& p) { return read_item(x, p, v.id); });
  if_present(j, path, "waypoints",
             [&](const json& x, const std::string& p) { v.waypoints = ji::read_list(x, p, read_waypoint); });
  return v;
}

Plan from_json(const json& j) {
  ji::as_document(j, "the plan", kPlanKeys);
  Plan p;
  p.scenario = ji::require_string(j, "", "scenario");
  p.spec = ji::require_string(j, "", "spec");
  p.objective = static_cast<mission::CostKind>(ji::get_choice(ji::require(j, "", "objective"), "objective", {"cumulative", "minmax"}));
  if_present(j, "", "dot", [&](const json& x, const std::string& q) {
    p.dot = static_cast<mission::DotSemantics>(ji::get_choice(x, q, {"completion", "assignment"}));
  });
  if_present(j, "", "method", [&](const json& x, const std::string& q) { p.method = ji::get_string(x, q); });
  p.cost = bound(ji::require(j, "", "cost"), "cost");
  // A null lower bound is "none proven".
  if_present(j, "", "lower_bound", [&](const json& x, const std::string& q) {
    p.lower_bound = x.is_null() ? -std::numeric_limits<double>::infinity() : bound(x, q);
  });
  const json* optimal = ji::find(j, "optimal");
  const json* status = ji::find(j, "status");
  const bool says_optimal = optimal != nullptr && ji::get_bool(*optimal, "optimal");
  if (status != nullptr) {
    p.status = static_cast<Status>(ji::get_choice(*status, "status", kStatusNames));
    // The two fields say one thing; a file where they disagree is not ours.
    if (optimal != nullptr && says_optimal != p.optimal())
      fail("optimal", fmt::format("{} disagrees with status \"{}\" (optimal is true exactly when the status is "
                                  "\"optimal\")",
                                  says_optimal ? "true" : "false", to_string(p.status)));
  } else {
    p.status = says_optimal ? Status::Optimal : Status::Feasible;
  }
  const json& vehicles = ji::as_array(ji::require(j, "", "vehicles"), "vehicles");
  std::unordered_map<std::string, std::string> seen;
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const std::string path = element("vehicles", i);
    p.vehicles.push_back(read_vehicle(vehicles[i], path));
    auto [it, fresh] = seen.emplace(p.vehicles.back().id, member(path, "id"));
    if (!fresh) fail(member(path, "id"), fmt::format("duplicate id {} (also {})", ji::quote(it->first), it->second));
  }
  if_present(j, "", "stats", [&](const json& x, const std::string& q) { p.stats = ji::as_object(x, q); });
  return p;
}

Plan read(const json& j, const std::string& source, bool prefix_paths) {
  try {
    return from_json(j);
  } catch (const InputError& e) {
    // Errors about the whole document (empty path) are located by the source.
    if (prefix_paths || e.where().empty()) throw ji::in_source(e, source);
    throw;
  }
}

// The plan in the documented key order (J = json sorts keys, ordered_json
// keeps this order).
template <class J>
J build(const Plan& p) {
  J j = J::object();
  j["scenario"] = p.scenario;
  j["spec"] = p.spec;
  j["objective"] = mission::to_string(p.objective);
  j["dot"] = mission::to_string(p.dot);
  j["method"] = p.method;
  j["cost"] = bound_json<J>(p.cost);
  j["lower_bound"] = bound_json<J>(p.lower_bound);
  j["optimal"] = p.optimal();
  j["status"] = to_string(p.status);
  J vehicles = J::array();
  for (const VehiclePlan& v : p.vehicles) {
    J o = J::object();
    o["id"] = v.id;
    o["completion"] = v.completion;
    J schedule = J::array();
    for (const ScheduledObjective& s : v.schedule) {
      J item = J::object();
      item["task"] = s.task;
      if (s.atom >= 0) item["atom"] = s.atom;
      item["option"] = s.option;
      item["arrive"] = s.arrive;
      item["start"] = s.start;
      item["end"] = s.end;
      item["loiter"] = s.loiter;
      schedule.push_back(std::move(item));
    }
    o["schedule"] = std::move(schedule);
    J waypoints = J::array();
    for (const Waypoint& w : v.waypoints) {
      J item = J::object();
      item["x"] = w.x;
      item["y"] = w.y;
      item["t"] = w.t;
      item["kind"] = w.kind;
      if (!w.task.empty()) item["task"] = w.task;
      waypoints.push_back(std::move(item));
    }
    o["waypoints"] = std::move(waypoints);
    vehicles.push_back(std::move(o));
  }
  j["vehicles"] = std::move(vehicles);
  j["stats"] = J(p.stats);
  return j;
}

}  // namespace

const char* to_string(Status s) {
  const auto i = static_cast<std::size_t>(s);
  return i < kStatusNames.size() ? kStatusNames.begin()[i].data() : "unknown";
}

const char* status_word(CallStatus call, Status status) { return call == CallStatus::Error ? "error" : to_string(status); }

std::optional<Status> status_from_string(const std::string& s) {
  for (std::size_t i = 0; i < kStatusNames.size(); ++i) {
    if (kStatusNames.begin()[i] == s) return static_cast<Status>(i);
  }
  return std::nullopt;
}

json to_json(const Plan& p) { return build<json>(p); }

Plan plan_from_json(const json& j, const std::string& source) { return read(j, source, source != "plan"); }

Plan read_plan_file(const std::string& path) {
  const std::string text = ji::read_file(path, "plan");
  return read(ji::parse_text(text, path, true), path, true);
}

std::string write_plan_json(const Plan& p) {
  return build<ordered_json>(p).dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace spaplan::schedule
