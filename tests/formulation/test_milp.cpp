// The MILP against the exhaustive oracle: on every shipped scenario where
// enumerate runs, and on random small instances (rapidcheck).
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"
#include "spaplan/testing/scenarios.hpp"
#include "spaplan/bench/generator.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/formulation/milp.hpp"
#include "spaplan/formulation/planners.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"
#include "formulation_util.hpp"

using namespace spaplan;
using formulation::MilpPlanner;
using formulation::solve_milp;
using schedule::Status;

namespace {

// The MILP's plan for p (with and without the tree search's incumbent)
// must match enumerate's optimum and verify.
void check_against_enumerate(const schedule::Problem& p, const std::string& what) {
  INFO(what);
  schedule::EnumeratePlanner e;
  auto ref = e.solve(p, {}, {});
  REQUIRE((ref.status == Status::Optimal || ref.status == Status::Infeasible));

  auto bare = solve_milp(p, {});
  MilpPlanner planner;
  auto full = planner.solve(p, {}, {});
  if (ref.status == Status::Infeasible) {
    CHECK(bare.status == Status::Infeasible);
    CHECK(full.status == Status::Infeasible);
    CHECK_FALSE(full.plan);
    return;
  }
  REQUIRE(ref.plan);
  const double opt = ref.plan->cost;
  REQUIRE(bare.status == Status::Optimal);
  REQUIRE(bare.timing);
  CHECK(bare.timing->cost == Approx(opt).epsilon(1e-6));
  CHECK(bare.objective == Approx(opt).epsilon(1e-6).margin(1e-6));
  CHECK(bare.lower_bound <= bare.timing->cost + 1e-9);
  CHECK(bare.lower_bound == Approx(opt).epsilon(1e-6));

  REQUIRE(full.status == Status::Optimal);
  REQUIRE(full.plan);
  CHECK(full.plan->cost == Approx(opt).epsilon(1e-6));
  CHECK(full.plan->lower_bound == Approx(opt).epsilon(1e-6));
  CHECK(full.plan->optimal());
  CHECK(full.plan->method == "milp");
  CHECK(full.plan->stats.value("proved_by", "") == "milp");
  const auto errs = schedule::verify(p, *full.plan);
  for (const auto& err : errs) UNSCOPED_INFO(err);
  CHECK(errs.empty());
  // The tree search's incumbent, when there is one, is a valid start.
  if (full.plan->stats.contains("incumbent_cost")) {
    CHECK(full.plan->stats["start_violation"].get<double>() < 1e-6);
    CHECK(full.plan->stats["start_accepted"].get<bool>());
  }
}

const char* kVehicles = R"([{"id": "v1", "position": [0, 0], "speed": 10},
                            {"id": "v2", "position": [1000, 0], "speed": 10}])";
const char* kTasks = R"([{"id": "A", "position": [100, 0], "duration": 5},
                         {"id": "B", "position": [900, 0], "duration": 5},
                         {"id": "C", "position": [500, 0], "duration": 5}])";

std::string mission_json(const std::string& spec, const char* vehicles = kVehicles, const char* tasks = kTasks) {
  return fmt::format(R"({{"name": "t", "vehicles": {}, "tasks": {}, "spec": "{}"}})", vehicles, tasks, spec);
}

}  // namespace

TEST_CASE("milp matches enumerate on every shipped scenario it can run on") {
  const int checked = testing::for_each_shipped_instance({mission::DotSemantics::Completion},
                                                         [](const std::string& label, const testing::Instance& in) {
                                                           check_against_enumerate(in.problem, label);
                                                           return true;
                                                         });
  CHECK(checked >= 4);
}

TEST_CASE("milp matches enumerate on hand-made cases") {
  for (const char* spec : {"A || B || C", "A . B . C", "(A + C) || B", "A S (B || C)", "(A || B) S[30] C",
                           "A@v1 . (B + C@v2)", "(A || B) . (C@v1 || C@v2)", "A S (B@v2 || C@v1) S[10] A@v1"}) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto in = testing::instance_from_json(mission_json(spec), cost);
      check_against_enumerate(in.problem, fmt::format("{} ({})", spec, mission::to_string(cost)));
    }
  }
}

TEST_CASE("milp matches enumerate with windows and ~") {
  // Each case exercises one constraint family of docs/semantics.md, "Timing
  // constraints"; the last ones are infeasible, or need the term before a
  // relative window delayed (its end is the reference).
  for (const char* spec :
       {"A ~ B ~ C", "A ~ (B ~ C)", "(A || B) ~ C", "(B + C) ~ A", "A _[100,200] || B", "A within(30) || B || C",
        "(A || B) within(200) . C", "B . A -[0,200]", "A ~ B -[20,100]", "A ~ (B || C) -[0,120]",
        "C . (A -[0,60] || B)", "(A . B) -[10,1000]", "(A _[500,600] + B) || C", "A _[0,100] _[50,90] || B",
        "A@v1 . C@v2 -[0,10]", "(A@v1 || B@v2) . C@v2 -[0,10]", "A@v1 S C@v2 -[5,20]", "A@v1 . B@v1 -[0,30]",
        "A@v1 _[0,12] || B"}) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto in = testing::instance_from_json(mission_json(spec), cost);
      REQUIRE(in.problem.timed);
      check_against_enumerate(in.problem, fmt::format("{} ({})", spec, mission::to_string(cost)));
    }
  }
}

TEST_CASE("milp: objectives of length zero cannot form a subtour") {
  // Zero durations at one spot: arcs of length 0 between them, which only
  // the MTZ ranks keep from closing a cycle apart from the start.
  const char* tasks = R"([{"id": "A", "position": [500, 500], "duration": 0},
                          {"id": "B", "position": [500, 500], "duration": 0},
                          {"id": "C", "position": [900, 0], "duration": 5}])";
  for (const char* spec : {"A || B || C", "(A || B) . C", "A || A || B", "(A@v1 || B@v1) S C@v2"}) {
    auto in = testing::instance_from_json(mission_json(spec, kVehicles, tasks), mission::CostKind::Cumulative);
    check_against_enumerate(in.problem, spec);
  }
}

TEST_CASE("milp reports infeasible specs") {
  auto in = testing::instance_from_json(mission_json("A@v2 S (B@v1 || C@v1)"), mission::CostKind::Cumulative);
  auto r = solve_milp(in.problem, {});
  CHECK(r.status == Status::Infeasible);
  CHECK_FALSE(r.assignment);
  MilpPlanner planner;
  auto s = planner.solve(in.problem, {}, {});
  CHECK(s.status == Status::Infeasible);
  CHECK_FALSE(s.plan);
}

TEST_CASE("milp refuses assignment semantics") {
  auto in = testing::instance_from_json(mission_json("A . B"), mission::CostKind::Cumulative,
                                        mission::DotSemantics::Assignment);
  MilpPlanner planner;
  auto r = planner.solve(in.problem, {}, {});
  CHECK_FALSE(r.ok());
  CHECK_FALSE(r.plan);
  CHECK_THAT(r.message, Catch::Contains("completion semantics"));
  CHECK(solve_milp(in.problem, {}).failed());
}

TEST_CASE("milp takes an incumbent as its start and bounds the horizon with it") {
  auto in = testing::instance_from_json(mission_json("(A + C) || B || (C . A)"), mission::CostKind::Minmax);
  schedule::EnumeratePlanner e;
  auto ref = e.solve(in.problem, {}, {});
  REQUIRE(ref.plan);
  formulation::MilpSettings s;
  // The optimum itself as the start: the horizon is then as tight as it gets.
  schedule::Assignment a;
  a.sequences.resize(2);
  for (std::size_t v = 0; v < 2; ++v)
    for (const auto& so : ref.plan->vehicles[v].schedule) a.sequences[v].push_back({so.atom, so.option});
  s.incumbent = a;
  auto r = solve_milp(in.problem, s);
  REQUIRE(r.status == Status::Optimal);
  CHECK(r.timing->cost == Approx(ref.plan->cost).epsilon(1e-9));
  CHECK(r.stats["start_violation"].get<double>() < 1e-9);
  CHECK(r.stats["start_accepted"].get<bool>());
  CHECK(r.stats["horizon"].get<double>() < solve_milp(in.problem, {}).stats["horizon"].get<double>());
}

TEST_CASE("milp stops at the time limit with the incumbent and a proven bound") {
  // Eight bare tasks for three vehicles: far beyond what Cbc proves in no time.
  std::string tasks = "[", spec;
  for (int i = 0; i < 9; ++i) {
    tasks += fmt::format(R"({}{{"id": "T{}", "position": [{}, {}], "duration": 10}})", i ? "," : "", i,
                         (i * 379) % 1000, (i * 613) % 1000);
    spec += fmt::format("{}T{}", i ? " || " : "", i);
  }
  tasks += "]";
  const char* vehicles = R"([{"id": "v1", "position": [0, 0], "speed": 10},
                             {"id": "v2", "position": [1000, 0], "speed": 10},
                             {"id": "v3", "position": [500, 1000], "speed": 10}])";
  auto in = testing::instance_from_json(mission_json(spec, vehicles, tasks.c_str()), mission::CostKind::Cumulative);
  MilpPlanner planner;
  auto r = planner.solve(in.problem, {}, schedule::Termination::time_limit(0.3));
  REQUIRE(r.plan);
  CHECK((r.status == Status::TimeLimit || r.status == Status::Optimal));
  CHECK(r.plan->lower_bound <= r.plan->cost + 1e-9);
  CHECK(r.plan->stats["gap"].get<double>() >= 0);
  CHECK(schedule::verify(in.problem, *r.plan).empty());
  if (r.status == Status::TimeLimit) {
    CHECK_FALSE(r.plan->optimal());
    CHECK(r.plan->stats.value("proved_by", "") == "none");
  }
}

TEST_CASE("milp logs to the sink only when asked") {
  auto in = testing::instance_from_json(mission_json("A || B || C"), mission::CostKind::Cumulative);
  std::vector<std::string> lines;
  schedule::SolveOptions o;
  o.log = [&](const std::string& l) { lines.push_back(l); };
  MilpPlanner planner;
  auto r = planner.solve(in.problem, o, {});
  CHECK(r.status == Status::Optimal);
  CHECK_FALSE(lines.empty());
}

TEST_CASE("milp matches enumerate on random small instances") {
  rc::prop("MILP optimum == enumerate optimum", [] {
    const int vehicles = *rc::gen::inRange(2, 4);
    const int atoms = *rc::gen::inRange(3, 7);
    const auto seed = *rc::gen::arbitrary<unsigned>();
    const bool minmax = *rc::gen::arbitrary<bool>();
    const auto cost = minmax ? mission::CostKind::Minmax : mission::CostKind::Cumulative;
    const std::string json = testing::random_scenario_json(seed, vehicles, atoms, cost);
    RC_LOG() << json << "\n";
    auto in = testing::instance_from_json(json, cost);
    schedule::EnumeratePlanner e;
    auto ref = e.solve(in.problem, {}, {});
    RC_PRE(ref.status == Status::Optimal || ref.status == Status::Infeasible);
    MilpPlanner planner;
    auto r = planner.solve(in.problem, {}, {});
    if (ref.status == Status::Infeasible) {
      RC_ASSERT(r.status == Status::Infeasible);
      return;
    }
    RC_ASSERT(r.status == Status::Optimal);
    RC_ASSERT(r.plan.has_value());
    RC_ASSERT(std::abs(r.plan->cost - ref.plan->cost) <= 1e-6 * std::max(1.0, ref.plan->cost));
    RC_ASSERT(schedule::verify(in.problem, *r.plan).empty());
    // Without the incumbent (the instance's own horizon) too.
    auto bare = solve_milp(in.problem, {});
    RC_ASSERT(bare.status == Status::Optimal);
    RC_ASSERT(std::abs(bare.timing->cost - ref.plan->cost) <= 1e-6 * std::max(1.0, ref.plan->cost));
  });
}

TEST_CASE("milp matches enumerate on random small instances with windows and ~") {
  rc::prop("MILP optimum == enumerate optimum (timed)", [] {
    const int vehicles = *rc::gen::inRange(2, 4);
    const int atoms = *rc::gen::inRange(3, 7);
    const auto seed = *rc::gen::arbitrary<unsigned>();
    const bool minmax = *rc::gen::arbitrary<bool>();
    const auto cost = minmax ? mission::CostKind::Minmax : mission::CostKind::Cumulative;
    const std::string json = testing::random_scenario_json(seed, vehicles, atoms, cost, true);
    RC_LOG() << json << "\n";
    auto in = testing::instance_from_json(json, cost);
    schedule::EnumeratePlanner e;
    auto ref = e.solve(in.problem, {}, {});
    RC_PRE(ref.status == Status::Optimal || ref.status == Status::Infeasible);
    MilpPlanner planner;
    auto r = planner.solve(in.problem, {}, {});
    if (ref.status == Status::Infeasible) {
      RC_ASSERT(r.status == Status::Infeasible);
      return;
    }
    RC_ASSERT(r.status == Status::Optimal);
    RC_ASSERT(r.plan.has_value());
    RC_ASSERT(std::abs(r.plan->cost - ref.plan->cost) <= 1e-6 * std::max(1.0, ref.plan->cost));
    RC_ASSERT(schedule::verify(in.problem, *r.plan).empty());
    auto bare = solve_milp(in.problem, {});
    RC_ASSERT(bare.status == Status::Optimal);
    RC_ASSERT(std::abs(bare.timing->cost - ref.plan->cost) <= 1e-6 * std::max(1.0, ref.plan->cost));
  });
}

TEST_CASE("milp at size: the deadline stops the model building and Cbc's root LP, and nothing is claimed") {
  // Regression (issue 10, item 6): on 3 vehicles x 100 parallel tasks (30 000
  // rows) `--time-limit 0.5` returned after 17 s: the model was built, loaded
  // and its root LP solved before any clock was read.
  auto in = testing::instance_from_scenario(bench::generate({"parallel", 3, 100, 1}), mission::CostKind::Cumulative);
  bnb::SearchOptions so;
  so.first_incumbent_only = true;
  auto sr = bnb::tree_search(in.problem, so, {});
  REQUIRE(sr.best);
  const double incumbent = schedule::earliest_timing(in.problem, *sr.best).cost;
  formulation::MilpSettings s;
  s.incumbent = sr.best;
  SECTION("a deadline already passed: the model is not built") {
    s.time_limit = 0.0;
    auto r = solve_milp(in.problem, s);
    CHECK(r.status == Status::TimeLimit);
    CHECK(r.stats.value("milp_status", "") == "not_built");
    CHECK_FALSE(r.assignment);
    CHECK(r.lower_bound == 0);
  }
  SECTION("an interrupt already raised: the model is not built") {
    s.stop_requested = [] { return true; };
    auto r = solve_milp(in.problem, s);
    CHECK(r.status == Status::Interrupted);
    CHECK(r.stats.value("milp_status", "") == "not_built");
  }
  SECTION("a short limit: stopped, with the start and a bound below it") {
    s.time_limit = 0.3;  // the root LP alone takes about 20 s
    auto r = solve_milp(in.problem, s);
    CHECK(r.status == Status::TimeLimit);
    CHECK(r.lower_bound <= incumbent + 1e-6);
    if (r.assignment) {
      CHECK(r.timing->cost <= incumbent + 1e-6);
      CHECK(r.lower_bound <= r.timing->cost + 1e-6);
    }
    if (r.stats.value("milp_status", "") != "not_built") {
      // Stopped in the root LP (solved before the hand-over), or later with
      // the start as Cbc's incumbent.
      CHECK(r.stats["start_valid"].get<bool>());
      const std::string outcome = r.stats["start_outcome"].get<std::string>();
      CHECK((outcome == "not_handed_over" || outcome == "kept" || outcome == "improved"));
      if (r.stats["start_accepted"].get<bool>())
        CHECK(r.stats["cbc_start_objective"].get<double>() == Approx(incumbent));
    }
  }
}

TEST_CASE("milp hands the tree search's plan to Cbc as its incumbent") {
  // Regression (issue 10, item 5): start_accepted meant only that our own
  // check passed; now it is Cbc's incumbent objective read back from Cbc.
  auto in = testing::instance_from_json(mission_json("(A + C) || B || (C . A)"), mission::CostKind::Cumulative);
  bnb::SearchOptions so;
  so.first_incumbent_only = true;
  auto sr = bnb::tree_search(in.problem, so, {});
  REQUIRE(sr.best);
  const double incumbent = schedule::earliest_timing(in.problem, *sr.best).cost;
  formulation::MilpSettings s;
  s.incumbent = sr.best;
  auto r = solve_milp(in.problem, s);
  REQUIRE(r.status == Status::Optimal);
  CHECK(r.stats["start_valid"].get<bool>());
  CHECK(r.stats["start_accepted"].get<bool>());
  CHECK(r.stats["cbc_start_objective"].get<double>() == Approx(incumbent));
  const std::string outcome = r.stats["start_outcome"].get<std::string>();
  CHECK(outcome == (r.timing->cost < incumbent - 1e-6 ? "improved" : "kept"));
  CHECK(solve_milp(in.problem, {}).stats["start_outcome"].get<std::string>() == "none");
}
