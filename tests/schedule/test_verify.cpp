#include <catch2/catch.hpp>

#include "spaplan/testing/instances.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {
const char* kVerifyVehicles =
    R"([{"id": "v1", "position": [0, 0], "speed": 10, "max_speed": 20}, {"id": "v2", "position": [0, 100], "speed": 10}])";
const char* kVerifyTasks = R"([{"id": "A", "position": [100, 0], "duration": 5},
                         {"id": "B", "position": [0, 200], "duration": 7},
                         {"id": "C", "position": [300, 0], "duration": 3}])";

schedule::Plan solved(const testing::Instance& f) {
  schedule::EnumeratePlanner e;
  auto r = e.solve(f.problem, {}, {});
  REQUIRE(r.plan);
  return *r.plan;
}

bool any_contains(const std::vector<std::string>& errs, const std::string& what) {
  for (const auto& e : errs)
    if (e.find(what) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST_CASE("verify accepts the enumerated plan and rejects tampering") {
  auto f = testing::make_instance(kVerifyVehicles, kVerifyTasks, "A@v1 S (C@v1 || B@v2)");
  auto plan = solved(f);
  REQUIRE(schedule::verify(f.problem, plan).empty());

  SECTION("a synchronized start moved") {
    auto& b = plan.vehicles[1].schedule[0];
    b.start += 1;
    b.end += 1;
    b.loiter += 1;
    plan.vehicles[1].completion += 1;
    plan.cost += 1;
    auto errs = schedule::verify(f.problem, plan);
    CHECK(any_contains(errs, "one common instant"));
  }
  SECTION("a wrong duration and a wrong cost") {
    plan.vehicles[0].schedule[0].end += 2;
    plan.cost += 5;
    auto errs = schedule::verify(f.problem, plan);
    CHECK(any_contains(errs, "its duration is 5 s"));
    CHECK(any_contains(errs, "cost: reported"));
  }
  SECTION("faster than max speed") {
    auto& a = plan.vehicles[0].schedule[0];
    a.start = a.arrive = 4;  // 100 m needs 5 s at 20 m/s
    a.end = 9;
    a.loiter = 0;
    auto errs = schedule::verify(f.problem, plan);
    CHECK(any_contains(errs, "cannot be there before 5"));
  }
  SECTION("an objective missing") {
    plan.vehicles[1].schedule.clear();
    auto errs = schedule::verify(f.problem, plan);
    CHECK(any_contains(errs, "B@v2 (atom 2"));
  }
  SECTION("an objective twice") {
    plan.vehicles[1].schedule.push_back(plan.vehicles[1].schedule[0]);
    auto errs = schedule::verify(f.problem, plan);
    CHECK(any_contains(errs, "executed twice"));
  }
}

TEST_CASE("verify checks completion order of `.` and explains the violation") {
  auto f = testing::make_instance(kVerifyVehicles, kVerifyTasks, "A@v1 . B@v2");
  auto plan = solved(f);
  REQUIRE(schedule::verify(f.problem, plan).empty());
  auto& b = plan.vehicles[1].schedule[0];
  double shift = b.start - b.arrive;  // B waited for A; make it not wait
  b.start -= shift;
  b.end -= shift;
  b.loiter = 0;
  plan.vehicles[1].completion -= shift;
  plan.cost -= shift;
  plan.lower_bound = plan.cost;
  auto errs = schedule::verify(f.problem, plan);
  CAPTURE(errs);
  REQUIRE(errs.size() == 1);
  CHECK_THAT(errs[0], Catch::StartsWith("`.` at 1:6: B@v2 (atom 1) starts at 10 before A@v1 (atom 0) ends at 15"));
}

TEST_CASE("verify matches entries without atom by task and vehicle") {
  auto f = testing::make_instance(kVerifyVehicles, kVerifyTasks, "A@v1 . B@v2");
  auto plan = solved(f);
  for (auto& v : plan.vehicles)
    for (auto& s : v.schedule) s.atom = -1;
  CHECK(schedule::verify(f.problem, plan).empty());

  auto g = testing::make_instance(kVerifyVehicles, kVerifyTasks, "A@v1 . A@v1");
  auto plan2 = solved(g);
  for (auto& v : plan2.vehicles)
    for (auto& s : v.schedule) s.atom = -1;
  CHECK(any_contains(schedule::verify(g.problem, plan2), "ambiguous"));
}
