// The planners: Remark 3.3 of the paper, Algorithm 1, the large greedy case.
#include <catch2/catch.hpp>

#include "spaplan/testing/instances.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {
std::unique_ptr<mission::Mission> load(const std::string& rel) {
  return std::make_unique<mission::Mission>(mission::read_scenario_file(std::string(SPAPLAN_SOURCE_DIR) + "/" + rel));
}
}  // namespace

TEST_CASE("Remark 3.3: an assignment-semantics optimum breaks completion order") {
  // The paper's example 3.2 (coordinates of scenarios/paper), minmax: under
  // assignment semantics C need not wait for A and B, and the optimum uses
  // that, so `verify` under completion semantics lists order violations.
  // (Cumulative happens to fly C after A and B anyway on these coordinates.)
  auto m = load("scenarios/paper/example-3-2.json");
  auto pa = schedule::bind(*m, mission::CostKind::Minmax, mission::DotSemantics::Assignment);
  auto pc = schedule::bind(*m, mission::CostKind::Minmax, mission::DotSemantics::Completion);
  bnb::BnbPlanner b;
  auto ra = b.solve(pa, {}, {});
  auto rc = b.solve(pc, {}, {});
  REQUIRE(ra.plan);
  REQUIRE(rc.plan);
  CHECK(ra.status == schedule::Status::Optimal);
  CHECK(schedule::verify(pa, *ra.plan).empty());
  CHECK(ra.plan->cost < rc.plan->cost - 1);
  schedule::Plan as_completion = *ra.plan;
  as_completion.dot = mission::DotSemantics::Completion;
  auto ex = schedule::verify(pc, as_completion);
  CHECK_FALSE(ex.empty());
  CHECK_FALSE(schedule::order_violations(pc, as_completion).empty());

  // A is far from everyone; C is close to v2, which does not fly A: under
  // assignment semantics v2 flies C at once, long before A ends.
  auto f = spaplan::testing::make_instance(R"([{"id": "v1", "position": [0, 0], "speed": 20}, {"id": "v2", "position": [1000, 0], "speed": 20}])",
                          R"([{"id": "A", "position": [6000, 0], "duration": 60}, {"id": "C", "position": [1100, 0], "duration": 60}])",
                          "A@v1 . (C@v1 + C@v2)", mission::CostKind::Cumulative, mission::DotSemantics::Assignment);
  auto fc = schedule::bind(*f.mission, mission::CostKind::Cumulative, mission::DotSemantics::Completion);
  auto r = b.solve(f.problem, {}, {});
  REQUIRE(r.plan);
  CHECK(schedule::verify(f.problem, *r.plan).empty());
  auto v = schedule::verify(fc, *r.plan);
  CHECK_FALSE(v.empty());
  bool order = false;
  for (const auto& s : v) order = order || s.find("before") != std::string::npos;
  CHECK(order);
}

TEST_CASE("Algorithm 1 on the paper's scenarios") {
  for (const char* file : {"scenarios/paper/forest-fire.json", "scenarios/paper/example-3-2-sync.json",
                           "scenarios/paper/example-3-2.json"}) {
    INFO(file);
    auto m = load(file);
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto p = schedule::bind(*m, cost, mission::DotSemantics::Completion);
      bnb::Alg1Planner a;
      bnb::BnbPlanner b;
      auto ra = a.solve(p, {}, {});
      auto rb = b.solve(p, {}, {});
      REQUIRE(ra.plan);
      REQUIRE(rb.plan);
      CHECK(ra.status == schedule::Status::Feasible);
      CHECK_FALSE(ra.plan->optimal());
      CHECK(schedule::verify(p, *ra.plan).empty());
      CHECK(ra.plan->cost >= rb.plan->cost - 1e-6);
      REQUIRE(ra.plan->stats.contains("psi"));
      const double psi = ra.plan->stats["psi"];
      // Psi telescopes to the end of the last segment in Algorithm 1's own
      // timing, which the final earliest timing can only improve.
      double makespan = 0;
      for (const auto& v : ra.plan->vehicles) makespan = std::max(makespan, v.completion);
      CHECK(psi >= makespan - 1e-6);
      CHECK(ra.plan->lower_bound <= rb.plan->cost + 1e-6);
    }
  }
}

TEST_CASE("greedy plans 8 vehicles x 200 parallel tasks") {
  auto f = spaplan::testing::parallel_points(8, 200, 1, mission::CostKind::Minmax);
  bnb::GreedyPlanner g;
  auto r = g.solve(f.problem, {}, {});
  REQUIRE(r.plan);
  CHECK(r.status == schedule::Status::Feasible);
  CHECK(schedule::verify(f.problem, *r.plan).empty());
  CHECK(r.plan->lower_bound > 0);
  CHECK(r.plan->lower_bound <= r.plan->cost);
}

TEST_CASE("alg1 measures a relative window after S from the end of the previous segment", "[alg1][timing]") {
  // v1 ends A at 15; B (v2, reachable at 10) must end within 20 s of it.
  const char* vehicles = R"([{"id": "v1", "position": [0, 0], "speed": 10},
                             {"id": "v2", "position": [0, 100], "speed": 10}])";
  const char* tasks = R"([{"id": "A", "position": [100, 0], "duration": 5},
                          {"id": "B", "position": [0, 200], "duration": 7}])";
  auto f = spaplan::testing::make_instance(vehicles, tasks, "A@v1 S[3] B@v2 -[0,20]");
  bnb::Alg1Planner a1;
  const auto r = a1.solve(f.problem, {}, {});
  REQUIRE(r.plan);
  CHECK(schedule::verify(f.problem, *r.plan).empty());
  CHECK(r.plan->vehicles[1].schedule[0].start == Approx(18.0));
  // Measured from the mission start it would have to end by 20: still
  // feasible here, so tighten it until only the right reading works.
  auto g = spaplan::testing::make_instance(vehicles, tasks, "A@v1 S[3] B@v2 -[0,10.5]");
  const auto s = a1.solve(g.problem, {}, {});
  REQUIRE(s.plan);  // B ends at 25 <= 15 + 10.5
  CHECK(schedule::verify(g.problem, *s.plan).empty());
}

TEST_CASE("after an S, only the first operand of `~` starts at the synchronized instant", "[bnb][timing]") {
  const char* vehicles = R"([{"id": "v0", "position": [400, 100], "speed": 20},
                             {"id": "v1", "position": [400, 800], "speed": 20}])";
  const char* tasks = R"([{"id": "T0", "position": [0, 600], "duration": 0},
                          {"id": "T1", "position": [100, 700], "duration": 60, "vehicles": ["v0"]},
                          {"id": "T2", "position": [400, 0], "duration": 60}])";
  auto f = spaplan::testing::make_instance(vehicles, tasks, "(T2 within(500) S (T0@v0 ~ T1) S (T1@v0 within(200) + T0@v1))");
  schedule::EnumeratePlanner en;
  bnb::BnbPlanner bb;
  const auto e = en.solve(f.problem, {}, {});
  const auto b = bb.solve(f.problem, {}, {});
  REQUIRE(e.plan);
  REQUIRE(b.plan);
  CHECK(b.plan->cost == Approx(e.plan->cost).epsilon(1e-9));
  CHECK(schedule::verify(f.problem, *b.plan).empty());
}

TEST_CASE("assignment order: t1 . t2 . t3 costs 30, not 20, for every planner (issue 15)", "[bnb][dot]") {
  // v1 is near t3 and t1; flying t3 first would give 20, but `.` orders the
  // assignments: t1 before t2 before t3, also on v1.
  auto f = spaplan::testing::make_instance(
      R"([{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [0, 1000], "speed": 10}])",
      R"([{"id": "t1", "position": [200, 0], "duration": 0}, {"id": "t2", "position": [0, 1100], "duration": 0},
          {"id": "t3", "position": [100, 0], "duration": 0}])",
      "t1 . t2 . t3", mission::CostKind::Minmax, mission::DotSemantics::Assignment);
  schedule::EnumeratePlanner en;
  bnb::BnbPlanner bb;
  bnb::GreedyPlanner gr;
  bnb::Alg1Planner a1;
  const auto e = en.solve(f.problem, {}, {});
  const auto b = bb.solve(f.problem, {}, {});
  REQUIRE(e.plan);
  REQUIRE(b.plan);
  CHECK(e.plan->cost == Approx(30.0));
  CHECK(b.status == schedule::Status::Optimal);
  CHECK(b.plan->cost == Approx(30.0));
  CHECK(schedule::verify(f.problem, *b.plan).empty());
  for (schedule::Planner* pl : std::initializer_list<schedule::Planner*>{&gr, &a1}) {
    const auto r = pl->solve(f.problem, {}, {});
    INFO(pl->name());
    REQUIRE(r.plan);
    CHECK(schedule::verify(f.problem, *r.plan).empty());
    CHECK(r.plan->cost >= 30.0 - 1e-9);
    CHECK(r.plan->lower_bound <= 30.0 + 1e-9);
  }
  // v1 flies t1 before t3.
  const auto& v1 = b.plan->vehicles[0].schedule;
  REQUIRE(v1.size() == 2);
  CHECK(v1[0].task == "t1");
  CHECK(v1[1].task == "t3");
}

TEST_CASE("assignment order: the planners never return the cycle of (a . b) || (c . d) (issue 15)", "[bnb][dot]") {
  // d and a are next to v1, b and c next to v2, and every other placement is
  // far: the per-vehicle reading's optimum v1: d, a and v2: b, c is a cycle.
  auto f = spaplan::testing::make_instance(
      R"([{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [5000, 0], "speed": 10}])",
      R"([{"id": "a", "position": [200, 0], "duration": 0}, {"id": "b", "position": [5000, 100], "duration": 0},
          {"id": "c", "position": [5000, 200], "duration": 0}, {"id": "d", "position": [100, 0], "duration": 0}])",
      "(a . b) || (c . d)", mission::CostKind::Minmax, mission::DotSemantics::Assignment);
  schedule::EnumeratePlanner en;
  bnb::BnbPlanner bb;
  bnb::GreedyPlanner gr;
  const auto e = en.solve(f.problem, {}, {});
  REQUIRE(e.plan);
  CHECK(schedule::verify(f.problem, *e.plan).empty());
  // The cycle would cost 20 (v1: d at 10, a at 20; v2: b at 10, c at 20).
  CHECK(e.plan->cost > 20.0 + 1);
  for (schedule::Planner* pl : std::initializer_list<schedule::Planner*>{&bb, &gr}) {
    const auto r = pl->solve(f.problem, {}, {});
    INFO(pl->name());
    REQUIRE(r.plan);
    CHECK(schedule::verify(f.problem, *r.plan).empty());
    CHECK(r.plan->cost >= e.plan->cost - 1e-6);
  }
  CHECK(bb.solve(f.problem, {}, {}).plan->cost == Approx(e.plan->cost));
}
