// Plan files: writing (fixed key order, exact numbers), strict reading with
// JSON-path errors, defaults, files and status names.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "spaplan/schedule/plan.hpp"

using namespace spaplan::schedule;
using spaplan::mission::CostKind;
using spaplan::mission::DotSemantics;
using spaplan::mission::InputError;
using nlohmann::json;

namespace {

const char* const kExample = R"({"scenario": "avalanche-sync", "spec": "A@v1 . B", "objective": "cumulative", "dot": "completion",
 "method": "enumerate", "cost": 1537.1, "lower_bound": 1537.1,
 "optimal": true, "status": "optimal",
 "vehicles": [{"id": "v1", "completion": 512.3,
   "schedule": [{"task": "A", "atom": 0, "option": 0, "arrive": 100.0, "start": 120.0, "end": 180.0, "loiter": 20.0},
                {"task": "B", "start": 200, "end": 260.5}],
   "waypoints": [{"x": 0, "y": 0, "t": 0, "kind": "travel"}, {"x": 10, "y": 5, "t": 100, "kind": "task", "task": "A"}]},
   {"id": "v2", "completion": 0, "schedule": []}],
 "stats": {"seconds": 0.01, "nodes": 12}})";

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return first_line(e.what());
  }
  return "(no error)";
}

std::string read_error(const json& j) {
  return error_of([&] { plan_from_json(j); });
}

Plan sample() {
  Plan p;
  p.scenario = "s";
  p.spec = "A . B";
  p.objective = CostKind::Minmax;
  p.dot = DotSemantics::Assignment;
  p.method = "milp";
  p.cost = 0.1 + 0.2;
  p.lower_bound = 1.0 / 3.0;
  p.status = Status::TimeLimit;
  VehiclePlan v;
  v.id = "v1";
  v.completion = 1e-300;
  ScheduledObjective a;
  a.task = "A";
  a.vehicle = "v1";
  a.atom = 3;
  a.option = 2;
  a.arrive = 12.000000000000002;
  a.start = 15.5;
  a.end = 123456789.123456789;
  a.loiter = a.start - a.arrive;
  v.schedule.push_back(a);
  ScheduledObjective b = a;
  b.task = "B";
  b.atom = -1;
  v.schedule.push_back(b);
  v.waypoints.push_back({0, 0, 0, "travel", ""});
  v.waypoints.push_back({1.25, -2.5, 12.000000000000002, "loiter", "A"});
  v.waypoints.push_back({1.25, -2.5, 15.5, "task", "A"});
  p.vehicles.push_back(v);
  VehiclePlan w;
  w.id = "v2";
  p.vehicles.push_back(w);
  p.stats = {{"seconds", 0.5}, {"nodes", 7}, {"nested", {{"z", 1}, {"a", {1, 2}}}}};
  return p;
}

void check_equal(const Plan& a, const Plan& b) {
  CHECK(a.scenario == b.scenario);
  CHECK(a.spec == b.spec);
  CHECK(a.objective == b.objective);
  CHECK(a.dot == b.dot);
  CHECK(a.method == b.method);
  CHECK(a.cost == b.cost);
  CHECK(a.lower_bound == b.lower_bound);
  CHECK(a.optimal() == b.optimal());
  CHECK(a.status == b.status);
  CHECK(a.stats == b.stats);
  REQUIRE(a.vehicles.size() == b.vehicles.size());
  for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
    const VehiclePlan& x = a.vehicles[i];
    const VehiclePlan& y = b.vehicles[i];
    CHECK(x.id == y.id);
    CHECK(x.completion == y.completion);
    REQUIRE(x.schedule.size() == y.schedule.size());
    for (std::size_t k = 0; k < x.schedule.size(); ++k) {
      CHECK(x.schedule[k].task == y.schedule[k].task);
      CHECK(x.schedule[k].vehicle == y.schedule[k].vehicle);
      CHECK(x.schedule[k].atom == y.schedule[k].atom);
      CHECK(x.schedule[k].option == y.schedule[k].option);
      CHECK(x.schedule[k].arrive == y.schedule[k].arrive);
      CHECK(x.schedule[k].start == y.schedule[k].start);
      CHECK(x.schedule[k].end == y.schedule[k].end);
      CHECK(x.schedule[k].loiter == y.schedule[k].loiter);
    }
    REQUIRE(x.waypoints.size() == y.waypoints.size());
    for (std::size_t k = 0; k < x.waypoints.size(); ++k) {
      CHECK(x.waypoints[k].x == y.waypoints[k].x);
      CHECK(x.waypoints[k].y == y.waypoints[k].y);
      CHECK(x.waypoints[k].t == y.waypoints[k].t);
      CHECK(x.waypoints[k].kind == y.waypoints[k].kind);
      CHECK(x.waypoints[k].task == y.waypoints[k].task);
    }
  }
}

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "spaplan-plan-XXXXXX").string();
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
};

}  // namespace

TEST_CASE("plan: reading the documented example", "[plan]") {
  const Plan p = plan_from_json(json::parse(kExample));
  CHECK(p.scenario == "avalanche-sync");
  CHECK(p.spec == "A@v1 . B");
  CHECK(p.objective == CostKind::Cumulative);
  CHECK(p.dot == DotSemantics::Completion);
  CHECK(p.method == "enumerate");
  CHECK(p.cost == 1537.1);
  CHECK(p.lower_bound == 1537.1);
  CHECK(p.optimal());
  CHECK(p.status == Status::Optimal);
  REQUIRE(p.vehicles.size() == 2);
  const VehiclePlan& v = p.vehicles[0];
  CHECK(v.id == "v1");
  CHECK(v.completion == 512.3);
  REQUIRE(v.schedule.size() == 2);
  CHECK(v.schedule[0].task == "A");
  CHECK(v.schedule[0].vehicle == "v1");  // from the enclosing vehicle
  CHECK(v.schedule[0].atom == 0);
  CHECK(v.schedule[0].option == 0);
  CHECK(v.schedule[0].arrive == 100);
  CHECK(v.schedule[0].start == 120);
  CHECK(v.schedule[0].end == 180);
  CHECK(v.schedule[0].loiter == 20);
  // Defaults: atom -1, option 0, arrive = start, loiter = start - arrive.
  CHECK(v.schedule[1].vehicle == "v1");
  CHECK(v.schedule[1].atom == -1);
  CHECK(v.schedule[1].option == 0);
  CHECK(v.schedule[1].arrive == 200);
  CHECK(v.schedule[1].loiter == 0);
  CHECK(v.schedule[1].end == 260.5);
  REQUIRE(v.waypoints.size() == 2);
  CHECK(v.waypoints[1].kind == "task");
  CHECK(v.waypoints[1].task == "A");
  CHECK(v.waypoints[1].t == 100);
  CHECK(p.vehicles[1].schedule.empty());
  CHECK(p.vehicles[1].waypoints.empty());
  CHECK(p.stats["nodes"] == 12);
}

TEST_CASE("plan: defaults of the optional members", "[plan]") {
  json j = {{"scenario", "s"}, {"spec", "A"}, {"objective", "minmax"}, {"cost", 3}, {"vehicles", json::array()}};
  Plan p = plan_from_json(j);
  CHECK(p.dot == DotSemantics::Completion);
  CHECK(p.method.empty());
  CHECK(p.lower_bound == 0);
  CHECK_FALSE(p.optimal());
  CHECK(p.status == Status::Feasible);
  CHECK(p.stats == json::object());
  j["optimal"] = true;
  CHECK(plan_from_json(j).status == Status::Optimal);
  j.erase("optimal");
  j["status"] = "optimal";
  CHECK(plan_from_json(j).optimal());
  j["status"] = "infeasible";
  CHECK_FALSE(plan_from_json(j).optimal());
  j["cost"] = nullptr;  // no solution
  CHECK(plan_from_json(j).cost == std::numeric_limits<double>::infinity());
  j["vehicles"] = {{{"id", "v1"}, {"completion", 0}, {"schedule", {{{"task", "A"}, {"vehicle", "v1"}, {"start", 1}, {"end", 2}, {"arrive", 0.5}}}}}};
  p = plan_from_json(j);
  CHECK(p.vehicles[0].schedule[0].loiter == 0.5);
  CHECK(p.vehicles[0].schedule[0].vehicle == "v1");
}

TEST_CASE("plan: errors name the JSON path", "[plan][errors]") {
  const json base = json::parse(kExample);
  json j = base;
  j["vehicles"][0]["schedule"][1]["start"] = "x";
  CHECK(read_error(j) == "vehicles[0].schedule[1].start: expected a finite number, got \"x\"");
  j = base;
  j["vehicles"][0]["schedule"][1]["start"] = std::numeric_limits<double>::infinity();
  CHECK(read_error(j) == "vehicles[0].schedule[1].start: expected a finite number, got inf");
  j = base;
  j["vehicles"][0]["schedule"][0].erase("task");
  CHECK(read_error(j) == "vehicles[0].schedule[0].task: missing required field");
  j = base;
  j["vehicles"][0]["schedule"][0].erase("end");
  CHECK(read_error(j) == "vehicles[0].schedule[0].end: missing required field");
  j = base;
  j["vehicles"][0]["schedule"][0].erase("start");
  CHECK(read_error(j) == "vehicles[0].schedule[0].start: missing required field");
  j = base;
  j["vehicles"][0]["schedule"][0]["strat"] = 1;
  CHECK(read_error(j) ==
        "vehicles[0].schedule[0].strat: unknown key (did you mean \"start\"?); allowed keys: task, vehicle, atom, option, arrive, start, end, loiter");
  j = base;
  j["vehicles"][0]["schedule"][0]["atom"] = -2;
  CHECK(read_error(j) == "vehicles[0].schedule[0].atom: expected a non-negative integer, got -2");
  j["vehicles"][0]["schedule"][0]["atom"] = 1.5;
  CHECK(read_error(j) == "vehicles[0].schedule[0].atom: expected a non-negative integer, got 1.5");
  j["vehicles"][0]["schedule"][0]["atom"] = 1e10;
  CHECK(read_error(j) == "vehicles[0].schedule[0].atom: expected a non-negative integer, got 10000000000");
  j = base;
  j["vehicles"][0]["schedule"][0]["option"] = "0";
  CHECK(read_error(j) == "vehicles[0].schedule[0].option: expected a non-negative integer, got \"0\"");
  j = base;
  j["vehicles"][0]["schedule"][0]["vehicle"] = "v2";
  CHECK(read_error(j) == "vehicles[0].schedule[0].vehicle: expected \"v1\" (the enclosing vehicle), got \"v2\"");
  j = base;
  j["vehicles"][0]["schedule"][0] = 3;
  CHECK(read_error(j) == "vehicles[0].schedule[0]: expected an object, got 3");
  j = base;
  j["vehicles"][0]["schedule"] = json::object();
  CHECK(read_error(j) == "vehicles[0].schedule: expected an array, got an object");
  j = base;
  j["vehicles"][0].erase("completion");
  CHECK(read_error(j) == "vehicles[0].completion: missing required field");
  j = base;
  j["vehicles"][1]["id"] = "v1";
  CHECK(read_error(j) == "vehicles[1].id: duplicate id \"v1\" (also vehicles[0].id)");
  j = base;
  j["vehicles"][0]["waypoints"][1]["kind"] = "hover";
  CHECK(read_error(j) == "vehicles[0].waypoints[1].kind: expected one of \"travel\", \"task\", \"loiter\", got \"hover\"");
  j = base;
  j["vehicles"][0]["waypoints"][1].erase("task");
  CHECK(read_error(j) == "vehicles[0].waypoints[1].task: expected the task id of a \"task\" waypoint");
  j = base;
  j["vehicles"][0]["waypoints"][0].erase("t");
  CHECK(read_error(j) == "vehicles[0].waypoints[0].t: missing required field");
  j = base;
  j["status"] = "done";
  CHECK(read_error(j) ==
        "status: expected one of \"optimal\", \"feasible\", \"infeasible\", \"time_limit\", \"node_limit\", "
        "\"interrupted\", \"memory_limit\", \"unknown\", got \"done\"");
  j = base;
  j["optimal"] = "yes";
  CHECK(read_error(j) == "optimal: expected true or false, got \"yes\"");
  j = base;
  j["cost"] = "1";
  CHECK(read_error(j) == "cost: expected a finite number or null (none), got \"1\"");
  j = base;
  j.erase("cost");
  CHECK(read_error(j) == "cost: missing required field");
  j = base;
  j.erase("objective");
  CHECK(read_error(j) == "objective: missing required field");
  j = base;
  j["stats"] = json::array();
  CHECK(read_error(j) == "stats: expected an object, got an array");
  j = base;
  j["scenario"] = 1;
  CHECK(read_error(j) == "scenario: expected a string");
  j = base;
  j["solver"] = 1;
  CHECK(first_line(read_error(j)).rfind("solver: unknown key; allowed keys: scenario, spec, objective, dot, method, cost, lower_bound,", 0) == 0);
  CHECK(read_error(json::array()) == "plan: expected a JSON object (the plan), got an array");
  j = base;
  j["vehicles"][0]["schedule"][0]["task"] = "";
  CHECK(read_error(j) == "vehicles[0].schedule[0].task: expected a task id, got \"\"");
  j = base;
  j["vehicles"][0]["id"] = 7;
  CHECK(read_error(j) == "vehicles[0].id: expected a vehicle id, got 7");
  j = base;
  j["solver"] = 1;
  CHECK(error_of([&] { plan_from_json(j, "solver output"); }).rfind("solver output: solver: unknown key", 0) == 0);
}

TEST_CASE("plan: write and read back", "[plan][roundtrip]") {
  const Plan p = sample();
  const std::string text = write_plan_json(p);
  const Plan back = plan_from_json(json::parse(text));
  check_equal(p, back);
  CHECK(write_plan_json(back) == text);  // bit-for-bit stable
  check_equal(p, plan_from_json(to_json(p)));
  // Fixed key order, 2-space indent.
  CHECK(text.rfind("{\n  \"scenario\": \"s\",\n  \"spec\": \"A . B\",\n  \"objective\": \"minmax\",\n  \"dot\": \"assignment\",\n"
                   "  \"method\": \"milp\",\n  \"cost\": 0.30000000000000004,\n  \"lower_bound\": 0.3333333333333333,\n"
                   "  \"optimal\": false,\n  \"status\": \"time_limit\",\n  \"vehicles\": [\n    {\n      \"id\": \"v1\",\n"
                   "      \"completion\": 1e-300,\n      \"schedule\": [\n        {\n          \"task\": \"A\",\n"
                   "          \"atom\": 3,\n          \"option\": 2,\n",
                   0) == 0);
  CHECK(text.find("\"vehicle\"") == std::string::npos);
  CHECK(text.back() == '\n');
  // atom -1 is left out; the reader gives -1 back.
  const json j = json::parse(text);
  CHECK(j["vehicles"][0]["schedule"][0].contains("atom"));
  CHECK_FALSE(j["vehicles"][0]["schedule"][1].contains("atom"));
  CHECK_FALSE(j["vehicles"][0]["waypoints"][0].contains("task"));
  CHECK(j["stats"]["nested"]["a"] == json({1, 2}));

  Plan none = sample();
  none.cost = std::numeric_limits<double>::infinity();
  none.lower_bound = -std::numeric_limits<double>::infinity();  // none proven: null, read back as -inf
  none.status = Status::Infeasible;
  none.vehicles.clear();
  const std::string t2 = write_plan_json(none);
  CHECK(t2.find("\"cost\": null") != std::string::npos);
  check_equal(none, plan_from_json(json::parse(t2)));
}

TEST_CASE("plan: files", "[plan][files]") {
  TempDir dir;
  const std::string missing = (dir.path / "nope.json").string();
  CHECK(error_of([&] { read_plan_file(missing); }) == missing + ": cannot open file: No such file or directory");
  CHECK(error_of([&] { read_plan_file(dir.path.string()); }) == dir.path.string() + ": is a directory, expected a plan file");
  const std::string broken = dir.write("broken.json", "{\"scenario\": \"s\",\n\"cost\": }");
  CHECK(error_of([&] { read_plan_file(broken); }) ==
        broken + ":2:9: invalid JSON: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal");
  json j = json::parse(kExample);
  j["vehicles"][0]["schedule"][1]["start"] = "x";
  const std::string bad = dir.write("bad.json", j.dump(2));
  try {
    read_plan_file(bad);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == bad + ": vehicles[0].schedule[1].start: expected a finite number, got \"x\"");
    CHECK(e.where() == bad + ": vehicles[0].schedule[1].start");
  }
  const std::string dup = dir.write("dup.json", R"({"scenario": "s", "cost": 1, "cost": 2})");
  CHECK(error_of([&] { read_plan_file(dup); }) == dup + ": cost: duplicate key");
  const Plan p = sample();
  const std::string good = dir.write("good.json", write_plan_json(p));
  check_equal(p, read_plan_file(good));
}

TEST_CASE("plan: status names", "[plan]") {
  const std::pair<Status, const char*> names[] = {
      {Status::Optimal, "optimal"},         {Status::Feasible, "feasible"},       {Status::Infeasible, "infeasible"},
      {Status::TimeLimit, "time_limit"},    {Status::NodeLimit, "node_limit"},    {Status::Interrupted, "interrupted"},
      {Status::MemoryLimit, "memory_limit"}, {Status::Unknown, "unknown"},
  };
  for (const auto& [status, name] : names) {
    CHECK(std::string(to_string(status)) == name);
    CHECK(status_from_string(name) == status);
  }
  CHECK_FALSE(status_from_string("Optimal").has_value());
  // A failed call is a CallStatus, not a model status: no plan has it.
  CHECK_FALSE(status_from_string("error").has_value());
  CHECK(std::string(status_word(CallStatus::Error, Status::Optimal)) == "error");
  CHECK(std::string(status_word(CallStatus::Ok, Status::NodeLimit)) == "node_limit");
  CHECK_FALSE(status_from_string("").has_value());
}

TEST_CASE("plan: optimal and status say one thing", "[plan]") {
  json j = {{"scenario", "s"},   {"spec", "A"},          {"objective", "minmax"},
            {"cost", 3},         {"optimal", true},      {"status", "optimal"},
            {"vehicles", json::array()}};
  CHECK(plan_from_json(j).optimal());
  j["status"] = "feasible";
  CHECK(read_error(j) ==
        "optimal: true disagrees with status \"feasible\" (optimal is true exactly when the status is \"optimal\")");
  j["optimal"] = false;
  CHECK_FALSE(plan_from_json(j).optimal());
  j["status"] = "optimal";
  CHECK(read_error(j).rfind("optimal: false disagrees with status \"optimal\"", 0) == 0);
}
