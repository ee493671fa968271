// Windows, `~` and relative windows (issue 6): the earliest schedule, its
// infeasibility explanations, the verifier's checks and enumerate.
#include <catch2/catch.hpp>

#include "spaplan/testing/instances.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;
using Catch::Matchers::Contains;
using schedule::Assignment;
using schedule::earliest_timing;

namespace {
// v1 reaches A at 10 s, v2 reaches B at 10 s, v3 reaches C at 1 s.
const char* kWindowsVehicles = R"([{"id": "v1", "position": [0, 0], "speed": 10},
                            {"id": "v2", "position": [0, 100], "speed": 10},
                            {"id": "v3", "position": [300, 10], "speed": 10}])";
const char* kWindowsTasks = R"([{"id": "A", "position": [100, 0], "duration": 5},
                         {"id": "B", "position": [0, 200], "duration": 7},
                         {"id": "C", "position": [300, 0], "duration": 3},
                         {"id": "F", "position": [0, 1100], "duration": 7}])";

testing::Instance fx(const std::string& spec, mission::CostKind cost = mission::CostKind::Cumulative) {
  return testing::make_instance(kWindowsVehicles, kWindowsTasks, spec, cost);
}
}  // namespace

TEST_CASE("an absolute window delays the start and its end is a deadline") {
  auto f = fx("A@v1 _[30,100]");
  REQUIRE(f.problem.timed);
  auto t = earliest_timing(f.problem, Assignment{{{{0, 0}}, {}, {}}});
  REQUIRE(t.feasible);
  CHECK(t.start[0] == Approx(30.0));
  CHECK(t.arrive[0] == Approx(10.0));

  auto g = fx("A@v1 _[0,12]");
  auto u = earliest_timing(g.problem, Assignment{{{{0, 0}}, {}, {}}});
  REQUIRE_FALSE(u.feasible);
  CHECK_THAT(u.reason, Contains("window _[0,12]") && Contains("A@v1 (atom 0)") && Contains("must end by 12"));
}

TEST_CASE("within(T) is a deadline from the mission start") {
  auto f = fx("A@v1 within(15)");
  CHECK(earliest_timing(f.problem, Assignment{{{{0, 0}}, {}, {}}}).feasible);
  auto g = fx("A@v1 within(14.5)");
  CHECK_FALSE(earliest_timing(g.problem, Assignment{{{{0, 0}}, {}, {}}}).feasible);
}

TEST_CASE("a window on a composite term applies to each of its objectives") {
  auto f = fx("(A@v1 || B@v2) _[20,27]");
  auto t = earliest_timing(f.problem, Assignment{{{{0, 0}}, {{1, 0}}, {}}});
  REQUIRE(t.feasible);
  CHECK(t.start[0] == Approx(20.0));
  CHECK(t.start[1] == Approx(20.0));
  auto g = fx("(A@v1 || B@v2) _[20,26]");  // B would end at 27
  auto u = earliest_timing(g.problem, Assignment{{{{0, 0}}, {{1, 0}}, {}}});
  REQUIRE_FALSE(u.feasible);
  CHECK_THAT(u.reason, Contains("B@v2 (atom 1)"));
}

TEST_CASE("start-after-start waits for the earliest start of what precedes it, not for its end") {
  auto f = fx("A@v1 _[50,100] ~ B@v2");
  auto t = earliest_timing(f.problem, Assignment{{{{0, 0}}, {{1, 0}}, {}}});
  REQUIRE(t.feasible);
  CHECK(t.start[1] == Approx(50.0));  // A starts at 50; B may start then, not at A's end (55)

  // The first start of the left operand: A at 20, not B at 40.
  auto g = fx("(A@v1 _[20,100] || B@v2 _[40,100]) ~ C@v3");
  auto u = earliest_timing(g.problem, Assignment{{{{0, 0}}, {{1, 0}}, {{2, 0}}}});
  REQUIRE(u.feasible);
  CHECK(u.start[2] == Approx(20.0));

  // UxAS's right-nested form: C may start once B has, B once A has.
  auto h = fx("A@v1 _[30,100] ~ (B@v2 ~ C@v3)");
  auto w = earliest_timing(h.problem, Assignment{{{{0, 0}}, {{1, 0}}, {{2, 0}}}});
  REQUIRE(w.feasible);
  CHECK(w.start[1] == Approx(30.0));
  CHECK(w.start[2] == Approx(30.0));
}

TEST_CASE("a relative window after `.` is measured from the end of the term before it") {
  auto f = fx("A@v1 . B@v2 -[10,100]");
  auto t = earliest_timing(f.problem, Assignment{{{{0, 0}}, {{1, 0}}, {}}});
  REQUIRE(t.feasible);
  CHECK(t.start[1] == Approx(25.0));  // A ends at 15

  auto g = fx("A@v1 . B@v2 -[0,6]");  // B lasts 7 s
  CHECK_FALSE(earliest_timing(g.problem, Assignment{{{{0, 0}}, {{1, 0}}, {}}}).feasible);
}

TEST_CASE("a relative deadline can be met by delaying the term before it, the cheaper way") {
  // F (v2) cannot start before 100 and ends at 107; it must end within 8 s
  // of the end of (A || C), so A or C must end at 99 or later. Delaying A
  // costs 84 s of completion, delaying C 95 s: A is delayed.
  auto f = fx("(A@v1 || C@v3) . F@v2 -[0,8]");
  auto t = earliest_timing(f.problem, Assignment{{{{0, 0}}, {{2, 0}}, {{1, 0}}}});
  REQUIRE(t.feasible);
  CHECK(t.start[0] == Approx(94.0));
  CHECK(t.start[1] == Approx(1.0));
  CHECK(t.start[2] == Approx(100.0));
  CHECK(t.cost == Approx(99.0 + 4.0 + 107.0));

  // The same as a plan: it verifies, and the earliest schedule does not.
  auto plan = schedule::make_plan(f.problem, Assignment{{{{0, 0}}, {{2, 0}}, {{1, 0}}}}, t);
  CHECK(schedule::verify(f.problem, plan).empty());
  auto nominal = fx("(A@v1 || C@v3) . F@v2");
  auto early = earliest_timing(nominal.problem, Assignment{{{{0, 0}}, {{2, 0}}, {{1, 0}}}});
  auto bad = schedule::make_plan(f.problem, Assignment{{{{0, 0}}, {{2, 0}}, {{1, 0}}}}, early);
  auto errs = schedule::verify(f.problem, bad);
  REQUIRE(errs.size() == 1);
  CHECK_THAT(errs[0], Contains("window -[0,8]") && Contains("F@v2 (atom 2) ends at 107, after 23"));

  // enumerate finds the same optimum.
  schedule::EnumeratePlanner en;
  auto r = en.solve(f.problem, {}, {});
  REQUIRE(r.plan);
  CHECK(r.plan->cost == Approx(210.0));
}

TEST_CASE("a relative window after `~` is measured from the start of the term before it") {
  auto f = fx("A@v1 ~ C@v3 -[5,50]");
  auto t = earliest_timing(f.problem, Assignment{{{{0, 0}}, {}, {{1, 0}}}});
  REQUIRE(t.feasible);
  CHECK(t.start[1] == Approx(15.0));  // A starts at 10
  auto g = fx("A@v1 _[40,100] ~ C@v3 -[0,2]");  // C lasts 3 s
  CHECK_FALSE(earliest_timing(g.problem, Assignment{{{{0, 0}}, {}, {{1, 0}}}}).feasible);
}

TEST_CASE("a relative window with nothing before it is measured from the mission start") {
  auto f = fx("A@v1 -[30,100] || B@v2");
  auto t = earliest_timing(f.problem, Assignment{{{{0, 0}}, {{1, 0}}, {}}});
  REQUIRE(t.feasible);
  CHECK(t.start[0] == Approx(30.0));
}

TEST_CASE("the verifier checks windows and ~ and names them") {
  auto nominal = fx("A@v1 || B@v2");
  Assignment a{{{{0, 0}}, {{1, 0}}, {}}};
  auto plan = schedule::make_plan(nominal.problem, a, earliest_timing(nominal.problem, a));  // both start at 10
  auto f = fx("A@v1 _[30,100] || B@v2");
  auto errs = schedule::verify(f.problem, plan);
  REQUIRE(errs.size() == 1);
  CHECK_THAT(errs[0], Contains("window _[30,100] on `A@v1` at 1:1") && Contains("starts at 10, before 30"));

  auto g = fx("A@v1 _[0,100] ~ B@v2");
  CHECK(schedule::verify(g.problem, plan).empty());  // B starts with A: allowed
  auto late = fx("B@v2 _[0,100] ~ A@v1");
  auto plan2 = plan;
  for (auto& v : plan2.vehicles)
    for (auto& o : v.schedule) o.atom = -1;  // the atoms of `late` are numbered differently
  plan2.vehicles[1].schedule[0].start = 12;
  plan2.vehicles[1].schedule[0].end = 19;
  plan2.vehicles[1].schedule[0].loiter = 2;
  plan2.vehicles[1].completion = 19;
  plan2.cost = 15 + 19;
  auto e2 = schedule::verify(late.problem, plan2);
  REQUIRE(e2.size() == 1);
  CHECK_THAT(e2[0], Contains("`~` at 1:15") && Contains("A@v1 (atom 1) starts at 10 before"));
}

TEST_CASE("enumerate reports an unsatisfiable window as infeasible, naming it") {
  auto f = fx("(A + B) _[0,3]");
  schedule::EnumeratePlanner en;
  auto r = en.solve(f.problem, {}, {});
  CHECK(r.status == schedule::Status::Infeasible);
  CHECK_THAT(r.message, Contains("window _[0,3]"));
}
