#include <catch2/catch.hpp>

#include "spaplan/testing/instances.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {
const char* kEnumVehicles =
    R"([{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [1000, 0], "speed": 10}])";
const char* kEnumTasks = R"([{"id": "A", "position": [100, 0], "duration": 5},
                         {"id": "B", "position": [900, 0], "duration": 5},
                         {"id": "C", "position": [500, 0], "duration": 5}])";
}  // namespace

TEST_CASE("enumerate picks the nearer vehicle for each bare task") {
  auto f = testing::make_instance(kEnumVehicles, kEnumTasks, "A || B");
  schedule::EnumeratePlanner e;
  auto r = e.solve(f.problem, {}, {});
  REQUIRE(r.status == schedule::Status::Optimal);
  REQUIRE(r.plan);
  CHECK(r.plan->cost == Approx(30.0));  // each flies 100 m (10 s) + 5 s
  CHECK(r.plan->vehicles[0].schedule[0].task == "A");
  CHECK(r.plan->vehicles[1].schedule[0].task == "B");
  CHECK(schedule::verify(f.problem, *r.plan).empty());
}

TEST_CASE("enumerate minmax balances, cumulative concentrates") {
  // C is in the middle; a single vehicle doing all three on the way is
  // cheap cumulatively, but minmax prefers splitting.
  auto cum = testing::make_instance(kEnumVehicles, kEnumTasks, "A || B || C", mission::CostKind::Cumulative);
  auto mm = testing::make_instance(kEnumVehicles, kEnumTasks, "A || B || C", mission::CostKind::Minmax);
  schedule::EnumeratePlanner e;
  auto rc = e.solve(cum.problem, {}, {});
  auto rm = e.solve(mm.problem, {}, {});
  REQUIRE(rc.plan);
  REQUIRE(rm.plan);
  // Minmax: v1 does A then C (10 + 5 + 40 + 5 = 60), v2 does B (15): 60.
  CHECK(rm.plan->cost == Approx(60.0));
  // Cumulative: v1 A (15), v2 B then C (15 + 40 + 5 = 60) or symmetric: 75.
  CHECK(rc.plan->cost == Approx(75.0));
}

TEST_CASE("enumerate reports infeasible specs with the reason") {
  auto f = testing::make_instance(kEnumVehicles, kEnumTasks, "A@v2 S (B@v1 || C@v1)");
  schedule::EnumeratePlanner e;
  auto r = e.solve(f.problem, {}, {});
  CHECK(r.status == schedule::Status::Infeasible);
  CHECK_FALSE(r.plan);
  CHECK_THAT(r.message, Catch::Contains("both flown by v1"));
}

TEST_CASE("enumerate refuses instances too large for it") {
  std::string tasks = "[", spec;
  for (int i = 0; i < 14; ++i) {
    tasks += (i ? "," : "") + std::string(R"({"id": "T)") + std::to_string(i) + R"(", "position": [1, 2]})";
    spec += (i ? " || T" : "T") + std::to_string(i);
  }
  tasks += "]";
  auto f = testing::make_instance(kEnumVehicles, tasks, spec);
  schedule::EnumeratePlanner e;
  auto r = e.solve(f.problem, {}, {});
  CHECK_FALSE(r.ok());
  CHECK_THAT(r.message, Catch::StartsWith("enumerate: instance too large"));
}

TEST_CASE("enumerate is deterministic") {
  auto f = testing::make_instance(kEnumVehicles, kEnumTasks, "(A + C) || B");
  schedule::EnumeratePlanner e;
  auto a = e.solve(f.problem, {}, {});
  auto b = e.solve(f.problem, {}, {});
  REQUIRE(a.plan);
  REQUIRE(b.plan);
  a.plan->stats.erase("seconds");
  b.plan->stats.erase("seconds");
  CHECK(schedule::write_plan_json(*a.plan) == schedule::write_plan_json(*b.plan));
}
