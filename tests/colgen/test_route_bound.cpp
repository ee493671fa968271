// The column-generation bound on hand-made missions: equal to the optimum
// where the relaxation is exact, below it elsewhere, valid or absent when
// stopped.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>

#include "spaplan/bench/generator.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/colgen/route_bound.hpp"
#include "spaplan/pipeline/registry.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/testing/instances.hpp"

using namespace spaplan;

namespace {

double optimum(const schedule::Problem& p) {
  schedule::EnumeratePlanner en;
  const auto e = en.solve(p, {}, {});
  REQUIRE(e.status == schedule::Status::Optimal);
  return e.plan->cost;
}

const char* kVehicles = R"([{"id": "v1", "position": [0, 0], "speed": 10},
  {"id": "v2", "position": [1000, 0], "speed": 20}, {"id": "v3", "position": [0, 800], "speed": 15, "start_time": 12}])";
const char* kTasks = R"([{"id": "A", "position": [300, 400], "duration": 30},
  {"id": "B", "position": [900, 300], "duration": 10}, {"id": "C", "position": [100, 700], "duration": 0},
  {"id": "D", "position": [500, 500], "duration": 45},
  {"id": "L", "kind": "line", "path": [[200, 100], [600, 100]], "duration": 40}])";

}  // namespace

TEST_CASE("colgen: the bound equals the optimum where every vehicle has one route") {
  for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
    // One atom per vehicle, in parallel: the LP is integral.
    auto f = testing::make_instance(kVehicles, kTasks, "A@v1 || B@v2 || C@v3", cost);
    const auto r = colgen::route_bound(f.problem);
    REQUIRE(r.valid);
    CHECK(r.converged);
    CHECK(testing::same_cost(r.bound, optimum(f.problem)));
    // One vehicle, a line task with two options: the cheaper direction.
    auto g = testing::make_instance(kVehicles, kTasks, "L@v1", cost);
    const auto s = colgen::route_bound(g.problem);
    REQUIRE(s.valid);
    CHECK(testing::same_cost(s.bound, optimum(g.problem)));
    // Cumulative, a `+` between atoms of two vehicles: the cheaper branch
    // (the cost is linear in the branch weights). Not so on one vehicle, where
    // a route through both branches at half weight can be cheaper, nor for
    // minmax, where half of each route can be below either one.
    auto h = testing::make_instance(kVehicles, kTasks, "(A@v1 + D@v3) || B@v2", cost);
    const auto t = colgen::route_bound(h.problem);
    REQUIRE(t.valid);
    CHECK(t.bound <= optimum(h.problem) * (1 + 1e-9));
    if (cost == mission::CostKind::Cumulative) CHECK(testing::same_cost(t.bound, optimum(h.problem)));
    // One vehicle flies everything in parallel: the best order (the
    // ng-sets cover all atoms, so routes are elementary).
    auto k = testing::make_instance(kVehicles, kTasks, "A@v1 || B@v1 || C@v1 || D@v1", cost);
    const auto u = colgen::route_bound(k.problem);
    REQUIRE(u.valid);
    CHECK(u.converged);
    CHECK(testing::same_cost(u.bound, optimum(k.problem)));
  }
}

TEST_CASE("colgen: the bound and every iteration's bound stay below the optimum") {
  for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
    auto f = testing::make_instance(kVehicles, kTasks, "(A || B) . (C + D) S L", cost);
    const double opt = optimum(f.problem);
    const auto r = colgen::route_bound(f.problem);
    REQUIRE(r.valid);
    CHECK(r.bound <= opt + 1e-6 * opt);
    for (double b : r.iteration_bounds) CHECK(b <= opt + 1e-6 * opt);
    // At least as strong as nothing, and deterministic.
    CHECK(r.bound > 0);
    const auto again = colgen::route_bound(f.problem);
    CHECK(again.bound == r.bound);
    CHECK(again.iterations == r.iterations);
  }
}

TEST_CASE("colgen: stopped runs report a valid bound or none") {
  auto f = testing::parallel_points(3, 14, 7, mission::CostKind::Minmax);
  const double root = bnb::root_lower_bound(f.problem);
  // No time at all: no completed round, nothing claimed.
  const auto none = colgen::route_bound(f.problem, {}, schedule::Termination::time_limit(0));
  CHECK_FALSE(none.valid);
  CHECK(none.bound == 0);
  // One round: the Lagrangian bound of the first duals.
  colgen::RouteBoundOptions one;
  one.max_iterations = 1;
  const auto r1 = colgen::route_bound(f.problem, one);
  CHECK(r1.iterations <= 1);
  // The full run: no lower than any round, and far above the root bound's
  // water level on this family.
  const auto full = colgen::route_bound(f.problem);
  REQUIRE(full.valid);
  if (r1.valid) CHECK(r1.bound <= full.bound + 1e-9 * full.bound);
  INFO("root " << root << " cg " << full.bound << " iterations " << full.iterations << " " << full.status);
  CHECK(full.bound >= root - 1e-6 * root);
}

// The soft deadline (exact's CG stage): once it has fired, a run without a
// bound within soft_gap of the known cost starts no round; one that never
// fires changes nothing.
TEST_CASE("colgen: past the soft deadline only a bound near the known cost goes on") {
  auto f = testing::parallel_points(3, 9, 7, mission::CostKind::Minmax);
  const auto plain = colgen::route_bound(f.problem);
  REQUIRE(plain.valid);
  std::atomic<bool> fired{true}, quiet{false};
  colgen::RouteBoundOptions o;
  o.upper_bound = 1.2 * plain.bound;
  o.soft_gap = 0.05;
  o.soft = schedule::Termination::flag(&fired);
  const auto stopped = colgen::route_bound(f.problem, o);
  CHECK_FALSE(stopped.valid);
  CHECK(stopped.iterations == 0);
  CHECK(stopped.status == "time_limit");
  o.soft = schedule::Termination::flag(&quiet);
  colgen::RouteBoundOptions same;
  same.upper_bound = o.upper_bound;
  const auto a = colgen::route_bound(f.problem, o), b = colgen::route_bound(f.problem, same);
  REQUIRE(a.valid);
  CHECK(a.bound == b.bound);
  CHECK(a.iterations == b.iterations);
  CHECK(a.cap_rounds == b.cap_rounds);
}

TEST_CASE("colgen: start states count as the tree search's do") {
  auto f = testing::make_instance(kVehicles, kTasks, "A || B || C", mission::CostKind::Cumulative);
  colgen::RouteBoundOptions o;
  o.starts = {{{0, 0}, 100, true}, {{1000, 0}, 5, false}, {{0, 800}, 0, true}};
  const auto r = colgen::route_bound(f.problem, o);
  REQUIRE(r.valid);
  bnb::SearchOptions so;
  for (const auto& s : o.starts) so.starts.push_back({s.position, s.ready, s.has_flown});
  const auto sr = bnb::tree_search(f.problem, so, {});
  REQUIRE(sr.status == schedule::Status::Optimal);
  CHECK(r.bound <= sr.timing->cost + 1e-6 * sr.timing->cost);
  // v1 and v3 count from their ready times even when idle.
  CHECK(r.bound >= 100);
}


TEST_CASE("colgen: pricing past its label budgets still bounds (the walk relaxation)") {
  for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
    auto f = testing::make_instance(kVehicles, kTasks, "A || B || C || D || L", cost);
    const double opt = optimum(f.problem);
    colgen::RouteBoundOptions o;
    o.max_labels = 3;  // every vehicle's labelling is cut short
    const auto r = colgen::route_bound(f.problem, o);
    REQUIRE(r.valid);
    CHECK_FALSE(r.converged);
    CHECK(r.bound <= opt * (1 + 1e-9));
    for (double b : r.iteration_bounds) CHECK(b <= opt * (1 + 1e-9));
    colgen::RouteBoundOptions t;
    t.max_total_labels = 1;  // one round, then the budget is spent
    t.upper_bound = opt;
    const auto s = colgen::route_bound(f.problem, t);
    CHECK(s.iterations == 1);
    CHECK(s.status == "label_budget");
    CHECK(s.bound <= opt * (1 + 1e-9));
  }
}

TEST_CASE("colgen: heads and tails make one-atom-per-vehicle chains exact") {
  for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax})
    for (const char* spec : {"A@v1 . B@v2 . C@v3", "A@v1 S (B@v2 || C@v3)", "A@v1 S[40] B@v2 . C@v3"}) {
      INFO(spec << (cost == mission::CostKind::Minmax ? " minmax" : " cumulative"));
      auto f = testing::make_instance(kVehicles, kTasks, spec, cost);
      const double opt = optimum(f.problem);
      // Each vehicle's one route waits exactly as the plan does: the LP is
      // integral and every wait is a head.
      const auto r = colgen::route_bound(f.problem);
      REQUIRE(r.valid);
      CHECK(r.converged);
      CHECK(testing::same_cost(r.bound, opt));
      // Without heads the order is relaxed away, and the bound is lower.
      colgen::RouteBoundOptions plain;
      plain.heads = false;
      const auto q = colgen::route_bound(f.problem, plain);
      REQUIRE(q.valid);
      CHECK(q.bound < opt - 1);
      // Under `.` as assignment order the `.` ties no times: still below.
      auto g = testing::make_instance(kVehicles, kTasks, spec, cost, mission::DotSemantics::Assignment);
      const auto s = colgen::route_bound(g.problem);
      REQUIRE(s.valid);
      CHECK(s.bound <= optimum(g.problem) * (1 + 1e-9));
    }
}

TEST_CASE("colgen: heads and tails: work after an atom on another vehicle counts") {
  // v1 flies A, then B (on v2) and D (on v3) must follow it: the mission
  // ends no earlier than A's end plus the longer of the two durations.
  auto f = testing::make_instance(kVehicles, kTasks, "A@v1 . (B@v2 || D@v3)", mission::CostKind::Minmax);
  const double opt = optimum(f.problem);
  const auto r = colgen::route_bound(f.problem);
  REQUIRE(r.valid);
  CHECK(r.bound <= opt * (1 + 1e-9));
  // v1 reaches A (500 m at 10 m/s) and flies it for 30 s; D lasts 45 s.
  CHECK(r.bound >= 50 + 30 + 45 - 1e-6);
}

// Generated `||` missions, minmax: the subset-row cuts and the cap just
// under the known cost keep the bound below the optimum and never lower it;
// where that cap is proven, the integral cover read off the bisection is a
// plan at the optimum.
TEST_CASE("colgen: cuts and the cap under the known cost on generated parallel missions") {
  int proven = 0;
  for (const auto& [V, n] : {std::pair{2, 8}, std::pair{3, 9}, std::pair{4, 10}})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      mission::Mission m(bench::generate({"parallel", V, n, seed}));
      const schedule::Problem p = schedule::bind(m, mission::CostKind::Minmax, mission::DotSemantics::Completion);
      const auto sr = bnb::tree_search(p, {}, {});
      REQUIRE(sr.status == schedule::Status::Optimal);
      const double opt = sr.timing->cost;
      colgen::RouteBoundOptions with, without;
      with.upper_bound = without.upper_bound = 1.2 * opt;
      without.max_cuts = 0;
      const auto r = colgen::route_bound(p, with);
      const auto q = colgen::route_bound(p, without);
      INFO(V << " x " << n << " seed " << seed << ": optimum " << opt << ", bound " << r.bound << " (" << r.cuts
             << " cuts, final " << r.cap_final << "), without cuts " << q.bound);
      REQUIRE(r.valid);
      REQUIRE(q.valid);
      CHECK(r.bound <= opt + 1e-6 * opt);
      CHECK(r.bound >= q.bound);
      if (r.cap_final == "proven" && r.plan) {
        const schedule::Timing t = schedule::earliest_timing(p, *r.plan);
        REQUIRE(t.feasible);
        CHECK(testing::same_cost(t.cost, opt));
        CHECK(r.bound >= t.cost - 1e-9 * t.cost);
        ++proven;
      }
    }
  // The LP at the cap under the optimum is integral-free on most of these:
  // the cap is proven on some.
  CHECK(proven > 0);
}

// Past the first tree search's budget, `exact` on a generated `||` mission
// (minmax, no time limit: deterministic) proves its plan by the cap under
// its cost, and the plan it returns is one the bisection read off an
// integral cover, or the incumbent, never cheaper than that proof allows.
TEST_CASE("colgen: exact proves a parallel minmax mission by the cap under the known cost") {
  mission::Mission m(bench::generate({"parallel", 4, 18, 1}));
  const schedule::Problem p = schedule::bind(m, mission::CostKind::Minmax, mission::DotSemantics::Completion);
  auto exact = pipeline::make_planner("exact");
  REQUIRE(exact);
  const schedule::SolveResult r = exact->solve(p, {}, {});
  REQUIRE(r.plan);
  INFO(r.plan->stats.dump());
  CHECK(r.status == schedule::Status::Optimal);
  CHECK(r.plan->stats.value("proved_by", "") == "cg");
  CHECK(r.plan->stats.value("cg_cap_final", "") == "proven");
  CHECK(r.lower_bound >= r.plan->cost - 1e-9 * r.plan->cost);
  // The bound is a cap proven without a cover: strictly below the cost.
  CHECK(r.plan->stats.value("cg_bound", 0.0) < r.plan->cost);
  // Cross-check: the greedy plan costs no less.
  auto greedy = pipeline::make_planner("greedy");
  const schedule::SolveResult g = greedy->solve(p, {}, {});
  REQUIRE(g.plan);
  CHECK(g.plan->cost >= r.plan->cost);
}
