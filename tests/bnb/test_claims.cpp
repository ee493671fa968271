// Regression tests for certificates the tree search used to print without a
// proof (issue 10): a bound that assumed the triangle inequality under
// Dubins travel, lower bounds after a stop, truncated timings, and alg1's
// "infeasible" after a myopic segment.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <memory>

#include "spaplan/testing/instances.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {

struct Owned {
  std::unique_ptr<mission::Mission> mission;
  schedule::Problem problem;
};

Owned from_json(const std::string& text) {
  Owned o;
  o.mission = std::make_unique<mission::Mission>(mission::parse_scenario_json(text));
  o.problem = schedule::bind(*o.mission, o.mission->scenario().objective, o.mission->scenario().dot);
  return o;
}

// The issue's scenario: v1 faces north and must fly the line L southwards;
// the headingless point P on the way lets it turn for free, so the direct
// Dubins leg to L is longer than the path through P.
const char* kDubins = R"({"name": "ef-dubins", "travel": "dubins",
  "vehicles": [{"id": "v1", "position": [0, 0], "heading": 0, "speed": 20, "max_bank": 30},
               {"id": "v2", "position": [5, -90], "speed": 20}],
  "tasks": [{"id": "L", "kind": "line", "path": [[0, -100], [0, -300]], "duration": 100, "vehicles": ["v1"]},
            {"id": "P", "position": [5, -100], "vehicles": ["v1", "v2"]}],
  "spec": "L@v1 || P", "objective": "minmax"})";

}  // namespace

TEST_CASE("Dubins travel: every bound stays below the optimum when the triangle inequality fails") {
  const Owned o = from_json(kDubins);
  const auto& p = o.problem;
  schedule::EnumeratePlanner en;
  const auto e = en.solve(p, {}, {});
  REQUIRE(e.status == schedule::Status::Optimal);
  const double opt = e.plan->cost;
  // Through P: the issue measured 105.3 when legs to a point flew straight;
  // since the turn from v1's heading to P counts, 120.5. Direct to L: 124.0.
  CHECK(opt == Approx(120.5).margin(0.1));

  bnb::BnbPlanner bb;
  const auto b = bb.solve(p, {}, {});
  REQUIRE(b.plan);
  CHECK(b.status == schedule::Status::Optimal);
  CHECK(b.plan->cost == Approx(opt).epsilon(1e-9));
  CHECK(schedule::verify(p, *b.plan).empty());

  CHECK(bnb::root_lower_bound(p) <= opt + 1e-9);
  bnb::GreedyPlanner gr;
  const auto g = gr.solve(p, {}, {});
  REQUIRE(g.plan);
  CHECK(g.plan->lower_bound <= opt + 1e-9);
  bnb::Alg1Planner a1;
  const auto h = a1.solve(p, {}, {});
  REQUIRE(h.plan);
  CHECK(h.plan->lower_bound <= opt + 1e-9);
}

TEST_CASE("a dive stopped by an interrupt proves only the root bound, even with an upper bound given") {
  // Long enough that the dive polls the termination before it ends.
  spaplan::testing::Instance f = spaplan::testing::parallel_points(3, 300, 7, mission::CostKind::Cumulative);
  std::atomic<bool> flag{true};
  bnb::SearchOptions so;
  so.upper_bound = 1e12;  // far above any plan: nothing is proven by it
  const auto r = bnb::tree_search(f.problem, so, schedule::Termination::flag(&flag));
  CHECK(r.status == schedule::Status::Interrupted);
  CHECK_FALSE(r.best);
  CHECK(r.lower_bound <= r.stats.root_bound + 1e-9 * std::max(1.0, r.stats.root_bound));
  CHECK(r.lower_bound < 1e12);
}

TEST_CASE("greedy mode stopped after a dead-end dive reports the root bound, not the deepest node's") {
  // Many parallel points and one far task X with a deadline the dive (which
  // leaves expensive moves for last) cannot meet: its leaf is infeasible and
  // the search that follows is stopped at the first poll.
  std::string vs = R"([{"id": "v1", "position": [0, 0], "speed": 20}, {"id": "v2", "position": [50, 0], "speed": 20}])";
  std::string ts = R"([{"id": "X", "position": [3000, 0], "duration": 1})";
  std::string spec = "X _[0,152]";  // met only when v2 flies X first
  // (Few enough that the dive ends before the search's first poll.)
  for (int i = 0; i < 100; ++i) {
    ts += fmt::format(R"(, {{"id": "T{}", "position": [{}, {}], "duration": 1}})", i, 10 * (i % 10), 10 * (i / 10));
    spec += fmt::format(" || T{}", i);
  }
  ts += "]";
  spaplan::testing::Instance f = spaplan::testing::make_instance(vs, ts, spec, mission::CostKind::Cumulative);
  std::atomic<bool> flag{true};
  bnb::SearchOptions so;
  so.first_incumbent_only = true;
  const auto r = bnb::tree_search(f.problem, so, schedule::Termination::flag(&flag));
  CHECK(r.status == schedule::Status::Interrupted);
  CHECK(r.stats.infeasible_leaves >= 1);  // the dive did reach its leaf
  CHECK(r.lower_bound <= r.stats.root_bound + 1e-9 * std::max(1.0, r.stats.root_bound));
}

TEST_CASE("a timing cut short by its branch budget proves neither optimality nor infeasibility") {
  // A relative deadline after `.`: the timing branches over which objective
  // of the left side ends last. A budget of one branch cannot finish.
  const char* text = R"j({"name": "budget",
    "vehicles": [{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [0, 500], "speed": 10}],
    "tasks": [{"id": "A", "position": [100, 0], "duration": 5}, {"id": "B", "position": [0, 400], "duration": 5},
              {"id": "C", "position": [400, 0], "duration": 5}],
    "spec": "(A@v1 || B@v2) . (C -[0,30])"})j";
  Owned o = from_json(text);
  schedule::EnumeratePlanner en;
  bnb::BnbPlanner bb;
  const auto full = en.solve(o.problem, {}, {});
  REQUIRE(full.status == schedule::Status::Optimal);

  o.problem.timing_branch_budget = 1;
  schedule::Assignment a;
  a.sequences.resize(2);
  a.sequences[0] = {{0, 0}, {2, 0}};
  a.sequences[1] = {{1, 0}};
  const schedule::Timing t = schedule::earliest_timing(o.problem, a);
  REQUIRE(t.truncated);

  for (const schedule::SolveResult& r : {en.solve(o.problem, {}, {}), bb.solve(o.problem, {}, {})}) {
    INFO(schedule::to_string(r.status) << ": " << r.message);
    CHECK(r.status != schedule::Status::Optimal);
    CHECK(r.status != schedule::Status::Infeasible);
    if (r.plan) {
      CHECK_FALSE(r.plan->optimal());
      CHECK(schedule::verify(o.problem, *r.plan).empty());
      if (std::isfinite(r.plan->lower_bound)) CHECK(r.plan->lower_bound <= full.plan->cost + 1e-9);
    }
  }
}

TEST_CASE("alg1 does not call a mission infeasible when only a later segment failed after myopic choices") {
  // Segment 1 alone prefers A@v1; then v1 cannot reach B within 15 s of the
  // segment's end. With A@v2 (slower) the mission is feasible.
  const char* text = R"j({"name": "myopic",
    "vehicles": [{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [0, 1000], "speed": 10}],
    "tasks": [{"id": "A", "position": [100, 0]}, {"id": "B", "position": [-100, 0], "vehicles": ["v1"]}],
    "spec": "A S (B -[0,15])", "objective": "minmax"})j";
  const Owned o = from_json(text);
  schedule::EnumeratePlanner en;
  const auto e = en.solve(o.problem, {}, {});
  REQUIRE(e.status == schedule::Status::Optimal);
  bnb::Alg1Planner a1;
  const auto h = a1.solve(o.problem, {}, {});
  INFO(h.message);
  CHECK_FALSE(h.plan);
  CHECK(h.status != schedule::Status::Infeasible);
  CHECK(h.status == schedule::Status::Unknown);
}
