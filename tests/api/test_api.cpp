// The public API (spaplan/spaplan.hpp) as a program that links
// spaplan::spaplan uses it: load, solve, verify, time orders made
// elsewhere, score them, and register a heuristic.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/spaplan.hpp"
#include "spaplan/spec/parser.hpp"
#include "spaplan/testing/scenarios.hpp"

using namespace spaplan;

namespace {

Scenario two_by_two() {
  return scenario_from_json(nlohmann::json::parse(R"({
    "name": "api-2x2",
    "vehicles": [{"id": "v1", "position": [0, 0], "speed": 10},
                 {"id": "v2", "position": [100, 0], "speed": 10}],
    "tasks": [{"id": "A", "position": [0, 50]}, {"id": "B", "position": [100, 50]},
              {"id": "C", "position": [50, 100]}],
    "spec": "(A || B) S C",
    "objective": "minmax"
  })"));
}

// Each task to the nearest vehicle, in the order the spec lists them.
Orders nearest(const Scenario& s) {
  Orders o;
  for (const auto& t : s.tasks) {
    const mission::Vehicle* best = nullptr;
    for (const auto& v : s.vehicles)
      if (!best || mission::distance(v.position, t.position) < mission::distance(best->position, t.position)) best = &v;
    o[best->id].push_back({t.id});
  }
  return o;
}

}  // namespace

TEST_CASE("api: solve with exact, verify, and a gap of zero") {
  const Scenario s = two_by_two();
  SolveSettings st;
  st.method = "exact";
  const Solution sol = solve(s, st);
  REQUIRE(sol.ok());
  REQUIRE(sol.plan());
  CHECK(sol.result.status == Status::Optimal);
  CHECK(verify(s, *sol.plan()).empty());
  CHECK(gap(sol.plan()->cost, sol.result.lower_bound) == Approx(0).margin(1e-9));
  // The same JSON as the CLI, and back.
  const Plan back = plan_from_json(plan_json(*sol.plan()));
  CHECK(verify(s, back).empty());
  CHECK(back.cost == sol.plan()->cost);
}

TEST_CASE("api: orders made elsewhere are timed, verified and scored") {
  const Scenario s = two_by_two();
  const Plan p = plan_from_orders(s, nearest(s), "nearest");
  CHECK(verify(s, p).empty());
  CHECK(p.method == "nearest");
  CHECK(p.status == Status::Feasible);
  CHECK(std::isinf(p.lower_bound));
  const Solution opt = solve(s, {});
  REQUIRE(opt.plan());
  CHECK(p.cost >= opt.plan()->cost - 1e-9);
  CHECK(gap(p.cost, opt.result.lower_bound) >= -1e-12);
  // The sync: C starts after both A and B are done.
  double ab_end = 0, c_start = 0;
  for (const auto& v : p.vehicles)
    for (const auto& o : v.schedule) (o.task == "C" ? c_start : ab_end) = o.task == "C" ? o.start : std::max(ab_end, o.end);
  CHECK(c_start >= ab_end - 1e-9);
}

TEST_CASE("api: orders timed on a planner's own problem (a residual term, not the scenario's spec)") {
  const Scenario s = two_by_two();
  mission::Mission m(s);
  // The problem a replan might hand a planner: only C is left.
  const schedule::Problem rest = schedule::bind(m, spec::parse("C"), CostKind::Minmax, DotSemantics::Completion);
  const Orders orders = {{"v2", {{"C"}}}};
  const Plan p = plan_from_orders(rest, orders, "mine");
  CHECK(schedule::verify(rest, p).empty());
  CHECK(p.status == Status::Feasible);
  // On the scenario's own spec the same orders miss A and B.
  CHECK_THROWS_AS(plan_from_orders(s, orders), InputError);
}

TEST_CASE("api: orders that are no plan are refused with a located message") {
  const Scenario s = two_by_two();
  Orders missing = {{"v1", {{"A"}}}, {"v2", {{"B"}}}};
  CHECK_THROWS_AS(plan_from_orders(s, missing), InputError);
  Orders twice = {{"v1", {{"A"}, {"A"}}}, {"v2", {{"B"}, {"C"}}}};
  CHECK_THROWS_WITH(plan_from_orders(s, twice), Catch::Contains("orders.v1[1]") && Catch::Contains("twice"));
  Orders unknown = {{"v9", {{"A"}}}};
  CHECK_THROWS_WITH(plan_from_orders(s, unknown), Catch::Contains("unknown vehicle"));
  Orders badtask = {{"v1", {{"Z"}}}};
  CHECK_THROWS_WITH(plan_from_orders(s, badtask), Catch::Contains("unknown task"));
}

TEST_CASE("api: a registered heuristic is a method like the built-in ones") {
  register_heuristic("api-nearest", "each task to the nearest vehicle",
                     [](const HeuristicContext& c) { return nearest(c.scenario); });
  const auto ms = methods();
  CHECK(std::find(ms.begin(), ms.end(), "api-nearest") != ms.end());
  REQUIRE(method_specs("api-nearest"));
  CHECK_THROWS_AS(register_heuristic("api-nearest", "again", [](const HeuristicContext&) { return Orders{}; }),
                  std::invalid_argument);
  CHECK_THROWS_AS(register_heuristic("Bad Name", "x", [](const HeuristicContext&) { return Orders{}; }),
                  std::invalid_argument);
  const Scenario s = two_by_two();
  SolveSettings st;
  st.method = "api-nearest";
  const Solution sol = solve(s, st);
  REQUIRE(sol.ok());
  REQUIRE(sol.plan());
  CHECK(sol.result.status == Status::Feasible);
  CHECK(verify(s, *sol.plan()).empty());
  // A heuristic whose orders are no plan: the call fails, saying why.
  register_heuristic("api-empty", "returns nothing", [](const HeuristicContext&) { return Orders{}; });
  st.method = "api-empty";
  const Solution bad = solve(s, st);
  CHECK_FALSE(bad.ok());
  CHECK_FALSE(bad.plan());
  CHECK_THAT(bad.result.message, Catch::Contains("no plan"));
}

TEST_CASE("api: bad input is an InputError naming the place") {
  const Scenario s = two_by_two();
  SolveSettings st;
  st.method = "nope";
  CHECK_THROWS_WITH(solve(s, st), Catch::Contains("unknown method"));
  st.method = "lns";
  st.options = {{"seed", "-3"}};
  CHECK_THROWS_AS(solve(s, st), InputError);
  st.options = {{"no_such_option", "1"}};
  CHECK_THROWS_WITH(solve(s, st), Catch::Contains("options.no_such_option"));
  CHECK_THROWS_AS(scenario_from_json(nlohmann::json::parse(R"({"name": "x"})")), InputError);
  CHECK_THROWS_AS(load_scenario(testing::source_dir() + "/scenarios/no-such-file.json"), InputError);
}

TEST_CASE("api: the shipped scenarios load and solve with greedy into verified plans") {
  int solved = 0;
  for (const auto& path : testing::scenario_paths()) {
    INFO(path);
    Scenario s;
    try {
      s = load_scenario(path);
    } catch (const InputError&) {
      // Some folders with XML are parts of an example (its tasks/ subfolder,
      // its cfg and AMASE files), not a set of messages to plan; every JSON
      // scenario and every MessagesToSend folder must load.
      const std::filesystem::path fp(path);
      CHECK(std::filesystem::is_directory(fp));
      CHECK(fp.filename() != "MessagesToSend");
      continue;
    }
    SolveSettings st;
    st.method = "greedy";
    st.time_limit = 10;
    const Solution sol = solve(s, st);
    CHECK(sol.ok());
    if (!sol.plan()) continue;  // an infeasible scenario (the shipped set has some on purpose)
    CHECK(verify(s, *sol.plan()).empty());
    ++solved;
  }
  CHECK(solved >= 10);
}

TEST_CASE("api: deterministic solves give the same plan JSON, without wall-clock stats") {
  const Scenario s = two_by_two();
  SolveSettings st;
  st.deterministic = true;
  const Solution a = solve(s, st), b = solve(s, st);
  REQUIRE(a.plan());
  REQUIRE(b.plan());
  CHECK(plan_json(*a.plan()) == plan_json(*b.plan()));
  CHECK_FALSE(a.plan()->stats.contains("seconds"));
  st.deterministic = false;
  const Solution c = solve(s, st);
  REQUIRE(c.plan());
  CHECK(c.plan()->stats.contains("seconds"));
}

TEST_CASE("api: the spec's objectives, and the first-choice selection as orders") {
  Scenario s = two_by_two();
  s.spec = "(A@v1 + A@v2) || (B + C)";
  const auto obj = objectives(s);
  REQUIRE(obj.size() == 4);
  CHECK(obj[0].atom == 0);
  CHECK(obj[0].text == "A@v1");
  CHECK(obj[0].vehicles == std::vector<std::string>{"v1"});
  CHECK(obj[0].first_choice);
  CHECK(obj[1].text == "A@v2");
  CHECK_FALSE(obj[1].first_choice);
  CHECK(obj[2].task == "B");
  CHECK(obj[2].vehicles == std::vector<std::string>{"v1", "v2"});
  CHECK(obj[2].first_choice);
  CHECK_FALSE(obj[3].first_choice);
  // Flying exactly the first choices is a plan.
  Orders o;
  for (const auto& x : obj)
    if (x.first_choice) o[x.vehicles.back()].push_back({x.task, 0, x.atom});
  const Plan p = plan_from_orders(s, o);
  CHECK(verify(s, p).empty());
}
