// Unit tests of the tree search: its enabling and joint-move logic against
// spec::moves(), statuses, limits, determinism, start states.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <atomic>

#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/spec/semantics.hpp"

using namespace spaplan;

namespace {

const char* kVehicles =
    R"([{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [1000, 0], "speed": 10}])";
const char* kTasks = R"([{"id": "A", "position": [100, 0], "duration": 5},
                         {"id": "B", "position": [900, 0], "duration": 5},
                         {"id": "C", "position": [500, 0], "duration": 5}])";

std::string six_vehicles() {
  std::string s = "[";
  for (int v = 0; v < 6; ++v) s += fmt::format("{}{{\"id\": \"v{}\", \"position\": [{}, 0], \"speed\": 20}}", v ? "," : "", v + 1, 100 * v);
  return s + "]";
}

}  // namespace

namespace {
void check_offered_moves(mission::DotSemantics dot, const bnb::SearchOptions& o = {}) {
  {
    const auto r = *spaplan::testing::gen_random_spec(6);
    std::string spec = r.spec;
    // Bare atoms only: explicit vehicles could make joint moves infeasible.
    for (std::size_t at; (at = spec.find('@')) != std::string::npos;) spec.erase(at, 3);
    std::string tasks = r.tasks;
    for (std::size_t at; (at = tasks.find(", \"vehicles\"")) != std::string::npos;) {
      std::size_t end = tasks.find(']', at);
      tasks.erase(at, end - at + 1);
    }
    auto f = spaplan::testing::make_instance(six_vehicles(), tasks, spec, mission::CostKind::Cumulative, dot);
    RC_LOG() << spec << "\n";
    spec::State s = f.problem.term;
    std::vector<std::vector<int>> prefix;
    while (!spec::terminated(s)) {
      std::vector<std::vector<int>> want;
      for (const auto& mv : spec::moves(s)) want.push_back(mv.atoms);
      std::sort(want.begin(), want.end());
      auto got = bnb::testing::offered_moves(f.problem, prefix, o);
      RC_ASSERT(got.has_value());
      RC_ASSERT(*got == want);
      const auto& pick = want[*rc::gen::inRange<std::size_t>(0, want.size())];
      auto next = spec::apply(s, spec::Move{pick, pick.size() > 1});
      RC_ASSERT(next.has_value());
      s = std::move(*next);
      prefix.push_back(pick);
    }
    auto end = bnb::testing::offered_moves(f.problem, prefix, o);
    RC_ASSERT(end.has_value());
    RC_ASSERT(end->empty());
  }
}
}  // namespace

TEST_CASE("the compiled enabling and joint moves equal spec::moves() along random traces") {
  // Six vehicles open to every task, so every initial set has a joint move
  // with distinct vehicles (the search drops only infeasible ones).
  rc::prop("offered moves == spec::moves", [] { check_offered_moves(mission::DotSemantics::Completion); });
  // Under assignment semantics the search plays the global sequence of
  // assignments, a trace of the same term (issue 15): the same moves.
  rc::prop("offered moves == spec::moves, `.` as assignment order",
           [] { check_offered_moves(mission::DotSemantics::Assignment); });
  // Every joint start branched one pick per level: the picks complete to
  // exactly the same joint moves.
  bnb::SearchOptions lazy;
  lazy.joint_eager = lazy.joint_eager_dive = 0;
  rc::prop("offered moves == spec::moves, joint starts branched lazily",
           [lazy] { check_offered_moves(mission::DotSemantics::Completion, lazy); });
}

TEST_CASE("tree search proves small optima") {
  auto cum = spaplan::testing::make_instance(kVehicles, kTasks, "A || B || C", mission::CostKind::Cumulative);
  auto mm = spaplan::testing::make_instance(kVehicles, kTasks, "A || B || C", mission::CostKind::Minmax);
  auto rc = bnb::tree_search(cum.problem, {}, {});
  auto rm = bnb::tree_search(mm.problem, {}, {});
  REQUIRE(rc.status == schedule::Status::Optimal);
  REQUIRE(rm.status == schedule::Status::Optimal);
  CHECK(rc.timing->cost == Approx(75.0));
  CHECK(rm.timing->cost == Approx(60.0));
  CHECK(rc.lower_bound == Approx(75.0));
  CHECK(rc.stats.nodes > 0);
  CHECK(rc.stats.incumbents >= 1);
  CHECK(rc.stats.seconds >= rc.stats.seconds_to_best);
  CHECK(rc.stats.seconds_to_best >= rc.stats.seconds_to_first);
}

TEST_CASE("tree search reports infeasible synchronizations with the reason") {
  auto f = spaplan::testing::make_instance(kVehicles, kTasks, "A@v2 S (B@v1 || C@v1)");
  auto r = bnb::tree_search(f.problem, {}, {});
  CHECK(r.status == schedule::Status::Infeasible);
  CHECK_FALSE(r.best);
  CHECK_THAT(r.message, Catch::Contains("both flown by v1"));
  bnb::BnbPlanner b;
  auto s = b.solve(f.problem, {}, {});
  CHECK(s.status == schedule::Status::Infeasible);
  CHECK_FALSE(s.plan);
  bnb::GreedyPlanner g;
  CHECK(g.solve(f.problem, {}, {}).status == schedule::Status::Infeasible);
}

TEST_CASE("synchronized starts with zero durations on one vehicle") {
  // Two zero-duration objectives at one place may start together on one
  // vehicle; enumerate agrees.
  auto f = spaplan::testing::make_instance(kVehicles, R"([{"id": "A", "position": [100, 0], "duration": 5},
                                         {"id": "Z", "position": [300, 0], "duration": 0}])",
                          "A@v2 S (Z@v1 || Z@v1)", mission::CostKind::Cumulative);
  bnb::BnbPlanner b;
  schedule::EnumeratePlanner e;
  auto rb = b.solve(f.problem, {}, {});
  auto re = e.solve(f.problem, {}, {});
  REQUIRE(re.plan);
  REQUIRE(rb.plan);
  CHECK(rb.plan->cost == Approx(re.plan->cost));
  CHECK(schedule::verify(f.problem, *rb.plan).empty());
}

TEST_CASE("node limit 0 returns the greedy plan; the limits give their statuses") {
  auto f = spaplan::testing::parallel_points(2, 10, 7, mission::CostKind::Minmax);
  bnb::BnbPlanner b;
  bnb::GreedyPlanner g;
  auto rg = g.solve(f.problem, {}, {});
  auto r0 = b.solve(f.problem, {}, schedule::Termination::node_limit(0));
  REQUIRE(rg.plan);
  REQUIRE(r0.plan);
  CHECK(r0.status == schedule::Status::NodeLimit);
  CHECK(r0.plan->cost == rg.plan->cost);
  CHECK(r0.plan->lower_bound <= r0.plan->cost);
  CHECK(rg.status == schedule::Status::Feasible);
  CHECK_FALSE(rg.plan->optimal());
  CHECK(rg.plan->lower_bound <= rg.plan->cost);
  CHECK(rg.plan->stats["nodes"] == 11);  // the dive: root and one node per task

  auto r5 = b.solve(f.problem, {}, schedule::Termination::node_limit(5000));
  REQUIRE(r5.plan);
  CHECK((r5.status == schedule::Status::NodeLimit || r5.status == schedule::Status::Optimal));
  CHECK(r5.plan->cost <= rg.plan->cost);
  CHECK(r5.plan->lower_bound <= r5.plan->cost);
  CHECK(schedule::verify(f.problem, *r5.plan).empty());

  auto big = spaplan::testing::parallel_points(3, 40, 3, mission::CostKind::Minmax);
  auto rt = b.solve(big.problem, {}, schedule::Termination::time_limit(0.2));
  REQUIRE(rt.plan);
  CHECK(rt.status == schedule::Status::TimeLimit);
  CHECK(rt.plan->lower_bound <= rt.plan->cost);
  CHECK(rt.plan->lower_bound > 0);

  std::atomic<bool> flag{true};
  auto ri = b.solve(big.problem, {}, schedule::Termination::flag(&flag));
  CHECK(ri.status == schedule::Status::Interrupted);
  REQUIRE(ri.plan);  // the dive's plan
  CHECK(schedule::verify(big.problem, *ri.plan).empty());
}

TEST_CASE("tree search is deterministic") {
  auto f = spaplan::testing::parallel_points(3, 9, 11, mission::CostKind::Cumulative);
  auto a = bnb::tree_search(f.problem, {}, {});
  auto b = bnb::tree_search(f.problem, {}, {});
  REQUIRE(a.best);
  CHECK(a.stats.nodes == b.stats.nodes);
  CHECK(a.stats.pruned == b.stats.pruned);
  CHECK(a.best->sequences.size() == b.best->sequences.size());
  for (std::size_t v = 0; v < a.best->sequences.size(); ++v) {
    REQUIRE(a.best->sequences[v].size() == b.best->sequences[v].size());
    for (std::size_t i = 0; i < a.best->sequences[v].size(); ++i)
      CHECK(a.best->sequences[v][i].atom == b.best->sequences[v][i].atom);
  }
}

TEST_CASE("start states, release and synchronized start") {
  auto f = spaplan::testing::make_instance(kVehicles, kTasks, "A || B", mission::CostKind::Minmax);
  bnb::SearchOptions o;
  o.starts = {{{500, 0}, 100, true}, {{500, 0}, 50, false}};
  o.release = 200;
  o.synchronized_start = true;
  auto r = bnb::tree_search(f.problem, o, {});
  REQUIRE(r.status == schedule::Status::Optimal);
  REQUIRE(r.timing);
  // A and B start together, at or after the release, on different vehicles.
  CHECK(r.timing->start[0] == Approx(r.timing->start[1]));
  CHECK(r.timing->start[0] >= 200);
  CHECK(r.best->sequences[0].size() == 1);
  CHECK(r.best->sequences[1].size() == 1);

  bnb::SearchOptions bad;
  bad.starts = {{{0, 0}, 0, false}};
  CHECK(bnb::tree_search(f.problem, bad, {}).call == schedule::CallStatus::Error);
}

TEST_CASE("an upper bound prunes from the start") {
  auto f = spaplan::testing::parallel_points(2, 8, 5, mission::CostKind::Cumulative);
  auto full = bnb::tree_search(f.problem, {}, {});
  REQUIRE(full.status == schedule::Status::Optimal);
  bnb::SearchOptions o;
  o.upper_bound = full.timing->cost + 1;
  auto r = bnb::tree_search(f.problem, o, {});
  CHECK(r.status == schedule::Status::Optimal);
  CHECK(r.timing->cost == Approx(full.timing->cost));
  CHECK(r.stats.nodes <= full.stats.nodes);
  o.upper_bound = full.timing->cost * 0.5;  // too optimistic: nothing below it exists
  auto q = bnb::tree_search(f.problem, o, {});
  CHECK(q.status == schedule::Status::Feasible);
  CHECK(q.lower_bound == Approx(full.timing->cost * 0.5));
}
