#include <catch2/catch.hpp>

#include "spaplan/testing/instances.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;
using schedule::Assignment;
using schedule::earliest_timing;

namespace {
const char* kTwoVehicles =
    R"([{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [0, 100], "speed": 10}])";
const char* kTasks = R"([{"id": "A", "position": [100, 0], "duration": 5},
                         {"id": "B", "position": [0, 200], "duration": 7},
                         {"id": "C", "position": [300, 0], "duration": 3}])";
}  // namespace

TEST_CASE("earliest timing of a completion sequence waits for the other vehicle") {
  auto f = testing::make_instance(kTwoVehicles, kTasks, "A@v1 . B@v2");
  Assignment a{{{{0, 0}}, {{1, 0}}}};
  auto t = earliest_timing(f.problem, a);
  REQUIRE(t.feasible);
  CHECK(t.start[0] == Approx(10.0));   // 100 m at 10 m/s
  CHECK(t.arrive[1] == Approx(10.0));  // v2 flies 100 m
  CHECK(t.start[1] == Approx(15.0));   // waits for A to end at 15
  CHECK(t.completion[0] == Approx(15.0));
  CHECK(t.completion[1] == Approx(22.0));
  CHECK(t.cost == Approx(37.0));
}

TEST_CASE("assignment semantics of `.` does not tie different vehicles") {
  auto f = testing::make_instance(kTwoVehicles, kTasks, "A@v1 . B@v2", mission::CostKind::Cumulative,
                                 mission::DotSemantics::Assignment);
  auto t = earliest_timing(f.problem, Assignment{{{{0, 0}}, {{1, 0}}}});
  REQUIRE(t.feasible);
  CHECK(t.start[1] == Approx(10.0));
}

TEST_CASE("S synchronizes the first objectives after it and applies its delay") {
  auto f = testing::make_instance(kTwoVehicles, kTasks, "A@v1 S[4] (C@v1 || B@v2)");
  // Atoms: A@v1 = 0, C@v1 = 1, B@v2 = 2.
  auto t = earliest_timing(f.problem, Assignment{{{{0, 0}, {1, 0}}, {{2, 0}}}});
  REQUIRE(t.feasible);
  // A ends at 15; C: v1 arrives 15 + 20 = 35; B: v2 arrives 10; the delay
  // needs >= 19; common instant = 35.
  CHECK(t.start[1] == Approx(35.0));
  CHECK(t.start[2] == Approx(35.0));
  CHECK(t.arrive[2] == Approx(10.0));
  CHECK(t.cost == Approx(38.0 + 42.0));
}

TEST_CASE("two synchronized objectives of one vehicle are infeasible and explained") {
  auto f = testing::make_instance(kTwoVehicles, kTasks, "A@v2 S (B@v1 || C@v1)");
  auto t = earliest_timing(f.problem, Assignment{{{{1, 0}, {2, 0}}, {{0, 0}}}});
  REQUIRE_FALSE(t.feasible);
  CHECK_THAT(t.reason, Catch::Contains("must start at the same instant but are both flown by v1"));
}

TEST_CASE("cost functions") {
  CHECK(schedule::cost_of(mission::CostKind::Cumulative, {1, 2, 3}) == 6);
  CHECK(schedule::cost_of(mission::CostKind::Minmax, {1, 5, 3}) == 5);
  CHECK(schedule::cost_of(mission::CostKind::Minmax, {}) == 0);
}

TEST_CASE("selection errors name the alternative") {
  auto f = testing::make_instance(kTwoVehicles, kTasks, "(A@v1 + C@v1) || B@v2");
  CHECK(schedule::selection_errors(f.problem, {true, false, true}).empty());
  CHECK(schedule::selection_errors(f.problem, {false, true, true}).empty());
  auto both = schedule::selection_errors(f.problem, {true, true, true});
  REQUIRE(both.size() == 1);
  CHECK_THAT(both[0], Catch::Contains("more than one branch"));
  auto none = schedule::selection_errors(f.problem, {false, false, true});
  REQUIRE(none.size() == 1);
  CHECK_THAT(none[0], Catch::Contains("no branch"));
  auto missing = schedule::selection_errors(f.problem, {true, false, false});
  REQUIRE(missing.size() == 1);
  CHECK_THAT(missing[0], Catch::Contains("B@v2"));
}
