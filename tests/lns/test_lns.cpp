// The neighbourhood search (issue 14): never worse than the plan it starts
// from, always a plan the verifier accepts, the same plan for the same seed,
// and the enumerate optimum on most small instances within a small budget.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <string>

#include "spaplan/bench/generator.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/lns/lns.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/stats.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"

using namespace spaplan;
using schedule::Status;

namespace {

schedule::SolveResult run_lns(const schedule::Problem& p, long long iterations, long long seed = 1,
                              long long exact = -1, long long waits = -1) {
  schedule::SolveOptions o;
  o.values.set("lns_iterations", iterations);
  o.values.set("seed", seed);
  if (exact >= 0) o.values.set("lns_exact", exact);
  if (waits >= 0) o.values.set("lns_waits", waits);
  lns::LnsPlanner planner;
  return planner.solve(p, o, schedule::Termination());
}

schedule::SolveResult run_greedy(const schedule::Problem& p) {
  bnb::GreedyPlanner g;
  return g.solve(p, {}, schedule::Termination());
}

// A plan's JSON without its wall-clock stats (as --deterministic writes it).
nlohmann::json without_clock(const schedule::Plan& plan) {
  auto j = schedule::to_json(plan);
  schedule::drop_wall_clock(j["stats"], lns::LnsPlanner().specs().stats);
  return j;
}

testing::Instance generated(const std::string& family, int vehicles, int tasks, std::uint64_t seed,
                            mission::CostKind cost) {
  return testing::instance_from_scenario(bench::generate({family, vehicles, tasks, seed}), cost);
}

}  // namespace

TEST_CASE("lns: never worse than the greedy plan, always verified, optimal only at the bound") {
  int runs = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      for (auto dot : {mission::DotSemantics::Completion, mission::DotSemantics::Assignment}) {
        const bool timed = seed % 3 == 0;
        auto in = testing::instance_from_json(testing::random_scenario_json(seed, 2 + seed % 2, 5, cost, timed), cost, dot);
        INFO(fmt::format("seed {} cost {} dot {} timed {}", seed, mission::to_string(cost), mission::to_string(dot), timed));
        const auto g = run_greedy(in.problem);
        const auto r = run_lns(in.problem, 100);
        REQUIRE(r.ok());
        if (r.status == Status::Optimal) {
          REQUIRE(r.plan);
          CHECK(r.plan->lower_bound == Approx(r.plan->cost));
          CHECK(r.plan->stats["met_bound"].get<bool>());
        }
        if (!g.plan) {
          CHECK_FALSE(r.plan);
          CHECK(r.status == g.status);
          continue;
        }
        REQUIRE(r.plan);
        const auto errs = schedule::verify(in.problem, *r.plan);
        for (const auto& e : errs) UNSCOPED_INFO(e);
        CHECK(errs.empty());
        CHECK(r.plan->cost <= g.plan->cost + 1e-9);
        CHECK(r.plan->lower_bound <= r.plan->cost + 1e-9);
        CHECK(r.plan->stats["start_cost"].get<double>() == Approx(g.plan->cost));
        ++runs;
      }
    }
  }
  CHECK(runs >= 100);
}

TEST_CASE("lns: the same seed and budget give the same plan") {
  for (const char* family : {"parallel", "chain", "mixed", "sync"}) {
    auto in = generated(family, 4, 24, 3, mission::CostKind::Minmax);
    INFO(family);
    const auto a = run_lns(in.problem, 300, 7);
    const auto b = run_lns(in.problem, 300, 7);
    REQUIRE(a.plan);
    REQUIRE(b.plan);
    // Every wall-clock stat out, the rest equal.
    CHECK(without_clock(*a.plan) == without_clock(*b.plan));
    CHECK(schedule::verify(in.problem, *a.plan).empty());
  }
}

namespace {

// Several searches at once on p: under a node limit and a round budget the
// same plan on every run, never costlier than the first search alone (it is
// the one-thread run), the counts summed; under a time limit a verified plan.
void check_threads(const schedule::Problem& p) {
  lns::LnsPlanner planner;
  auto solve = [&](long long threads, const schedule::Termination& stop) {
    schedule::SolveOptions o;
    o.values.set("seed", 7);
    o.values.set("lns_threads", threads);
    return planner.solve(p, o, stop);
  };
  const auto one = solve(1, schedule::Termination::node_limit(3000));
  const auto a = solve(3, schedule::Termination::node_limit(3000));
  const auto b = solve(3, schedule::Termination::node_limit(3000));
  REQUIRE(one.plan);
  REQUIRE(a.plan);
  REQUIRE(b.plan);
  CHECK(without_clock(*a.plan) == without_clock(*b.plan));
  CHECK(a.plan->cost <= one.plan->cost + 1e-9);
  CHECK(a.plan->stats["threads"].get<long long>() == 3);
  CHECK(one.plan->stats["threads"].get<long long>() == 1);
  if (a.status != Status::Optimal) CHECK(a.plan->stats["iterations"].get<long long>() == 3 * 3000);
  CHECK(schedule::verify(p, *a.plan).empty());
  // The trajectory: from the greedy plan down to the plan returned.
  const auto& t = a.plan->stats["trajectory"];
  REQUIRE(t.size() >= 1);
  CHECK(t.front()[1].get<double>() == Approx(a.plan->stats["start_cost"].get<double>()));
  CHECK(t.back()[1].get<double>() == Approx(a.plan->cost));
  schedule::SolveOptions budget;
  budget.values.set("lns_iterations", 400);
  budget.values.set("lns_threads", 2);
  const auto c = planner.solve(p, budget, schedule::Termination());
  const auto d = planner.solve(p, budget, schedule::Termination());
  REQUIRE(c.plan);
  REQUIRE(d.plan);
  CHECK(without_clock(*c.plan) == without_clock(*d.plan));
  // Under a time limit (unset: the machine's cores): a verified plan.
  const auto timed = planner.solve(p, {}, schedule::Termination::time_limit(0.3));
  REQUIRE(timed.plan);
  CHECK(timed.plan->stats["threads"].get<long long>() >= 1);
  CHECK(timed.plan->cost <= timed.plan->stats["start_cost"].get<double>() + 1e-9);
  CHECK(schedule::verify(p, *timed.plan).empty());
}

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("lns: several searches at once give the same plan under a budget, never costlier than the first alone") {
  SECTION("the four families") {
    for (const char* family : {"parallel", "chain", "mixed", "sync"}) {
      INFO(family);
      check_threads(generated(family, 4, 24, 3, mission::CostKind::Minmax).problem);
    }
  }
  // The travel models whose legs each search computes and keeps in its own
  // memo: keep-out routing (the tutorial's zone) and Dubins paths.
  SECTION("keep-out zones") {
    const std::string text = read_file(std::string(SPAPLAN_SOURCE_DIR) + "/scenarios/tutorial/avalanche.json");
    check_threads(testing::instance_from_json(text, mission::CostKind::Minmax).problem);
  }
  SECTION("Dubins travel") {
    auto j = nlohmann::json::parse(testing::random_scenario_json(3, 3, 6, mission::CostKind::Minmax, true));
    j["travel"] = "dubins";
    check_threads(testing::instance_from_json(j.dump(), mission::CostKind::Minmax).problem);
  }
}

TEST_CASE("lns: improves on the greedy plan of larger instances") {
  // Not a fixed figure: only that it never loses and, summed over the
  // families, gains (the greedy dive is far from the optimum at this size).
  double greedy_total = 0, lns_total = 0;
  for (const char* family : {"parallel", "chain", "mixed", "sync"}) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto in = generated(family, 6, 40, 5, cost);
      INFO(family << " " << mission::to_string(cost));
      const auto g = run_greedy(in.problem);
      const auto r = run_lns(in.problem, 400);
      REQUIRE(g.plan);
      REQUIRE(r.plan);
      CHECK(schedule::verify(in.problem, *r.plan).empty());
      CHECK(r.plan->cost <= g.plan->cost + 1e-9);
      greedy_total += g.plan->cost;
      lns_total += r.plan->cost;
    }
  }
  CHECK(lns_total < greedy_total);
}

TEST_CASE("lns: finds the enumerate optimum on most small instances") {
  // A fixed set of 120 random missions (seeds 1-60, both objectives); the
  // rate asserted is below the one measured (docs/results.md), not luck on
  // one instance.
  int cases = 0, found = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto in = testing::instance_from_json(testing::random_scenario_json(seed, 2 + seed % 2, 5, cost), cost);
      schedule::EnumeratePlanner e;
      const auto ref = e.solve(in.problem, {}, {});
      if (ref.status != Status::Optimal) continue;
      const auto r = run_lns(in.problem, 300);
      REQUIRE(r.plan);
      CHECK(r.plan->cost >= ref.plan->cost - 1e-6);
      ++cases;
      if (r.plan->cost <= ref.plan->cost + 1e-6) ++found;
    }
  }
  WARN("lns found the optimum on " << found << " of " << cases << " instances");
  CHECK(cases >= 80);
  CHECK(found >= 0.9 * cases);
}

TEST_CASE("lns: the exact repair and the waits estimate are deterministic and never lose") {
  for (const char* family : {"parallel", "chain", "mixed", "sync"}) {
    for (long long waits : {0, 1}) {
      auto in = generated(family, 4, 24, 4, mission::CostKind::Minmax);
      INFO(family << " waits " << waits);
      const auto g = run_greedy(in.problem);
      const auto a = run_lns(in.problem, 300, 11, 4, waits);
      const auto b = run_lns(in.problem, 300, 11, 4, waits);
      REQUIRE(g.plan);
      REQUIRE(a.plan);
      REQUIRE(b.plan);
      const auto ja = without_clock(*a.plan);
      CHECK(ja == without_clock(*b.plan));
      CHECK(ja["stats"]["exact_repairs"].get<long long>() > 0);
      CHECK(ja["stats"]["exact_complete"].get<long long>() <= ja["stats"]["exact_repairs"].get<long long>());
      CHECK(schedule::verify(in.problem, *a.plan).empty());
      CHECK(a.plan->cost <= g.plan->cost + 1e-9);
    }
  }
}

TEST_CASE("lns: without the exact repair no round is repaired exactly") {
  auto in = generated("chain", 4, 24, 2, mission::CostKind::Cumulative);
  const auto r = run_lns(in.problem, 200, 3, 0);
  REQUIRE(r.plan);
  CHECK(r.plan->stats["exact_repairs"].get<long long>() == 0);
  CHECK(r.plan->stats["exact_timed"].get<long long>() == 0);
  CHECK(schedule::verify(in.problem, *r.plan).empty());
}

TEST_CASE("lns: the trajectory of new best plans") {
  for (const char* family : {"parallel", "mixed"}) {
    auto in = generated(family, 4, 40, 5, mission::CostKind::Minmax);
    INFO(family);
    const auto r = run_lns(in.problem, 400, 2);
    REQUIRE(r.plan);
    const auto& st = r.plan->stats;
    const auto& tr = st["trajectory"];
    const auto& when = st["trajectory_seconds"];
    REQUIRE(tr.is_array());
    REQUIRE(tr.size() >= 1);
    REQUIRE(when.size() == tr.size());
    // It starts with the starting plan, each entry better than the one
    // before, and ends with the plan returned.
    CHECK(tr[0][0].get<long long>() == 0);
    CHECK(tr[0][1].get<double>() == Approx(st["start_cost"].get<double>()));
    CHECK(static_cast<long long>(tr.size()) == st["improved"].get<long long>() + 1);
    for (std::size_t i = 1; i < tr.size(); ++i) {
      CHECK(tr[i][0].get<long long>() > tr[i - 1][0].get<long long>());
      CHECK(tr[i][1].get<double>() < tr[i - 1][1].get<double>());
      CHECK(when[i].get<double>() >= when[i - 1].get<double>());
    }
    CHECK(tr.back()[1].get<double>() == Approx(r.plan->cost));
    CHECK(st["seconds_to_1pct"].get<double>() <= st["seconds_to_best"].get<double>() + 1e-12);
    CHECK(st["seconds_to_1pct"].get<double>() >= when[0].get<double>());
    // --deterministic keeps the rounds and drops the times.
    auto js = st;
    lns::LnsPlanner planner;
    schedule::drop_wall_clock(js, planner.specs().stats);
    CHECK(js.contains("trajectory"));
    CHECK_FALSE(js.contains("trajectory_seconds"));
    CHECK_FALSE(js.contains("seconds_to_1pct"));
    CHECK_FALSE(js.contains("seconds_to_best"));
  }
}

TEST_CASE("lns: seconds_to_within") {
  std::vector<lns::TrajectoryPoint> t{{0.1, 0, 200}, {0.5, 10, 104}, {0.9, 30, 103.5}, {2.0, 90, 103}};
  CHECK(lns::seconds_to_within(t, 0.01) == 0.5);
  CHECK(lns::seconds_to_within(t, 0.001) == 2.0);
  CHECK(lns::seconds_to_within(t, 1.0) == 0.1);
  CHECK(lns::seconds_to_within({}, 0.01) == 0);
}

namespace {

// improve() from the greedy dive's plan, with the search's rounds and
// restart rule given; the plan checked as a planner would.
lns::LnsResult improved(const schedule::Problem& p, const lns::LnsOptions& o, const schedule::Termination& stop) {
  bnb::SearchOptions dive;
  dive.first_incumbent_only = true;
  const bnb::SearchResult g = bnb::tree_search(p, dive, schedule::Termination());
  REQUIRE(g.best);
  lns::LnsResult r = lns::improve(p, *g.best, o, stop);
  const schedule::Timing t = schedule::earliest_timing(p, r.best);
  REQUIRE(t.feasible);
  CHECK(t.cost == Approx(r.cost));
  CHECK(r.cost <= r.stats.start_cost + 1e-9);
  CHECK(schedule::verify(p, schedule::make_plan(p, r.best, t)).empty());
  return r;
}

}  // namespace

TEST_CASE("lns: a stagnation restarts from the best plan when asked, deterministically") {
  for (const char* family : {"parallel", "sync", "mixed"}) {
    auto in = generated(family, 4, 24, 5, mission::CostKind::Minmax);
    INFO(family);
    lns::LnsOptions o;
    o.seed = 3;
    o.iterations = 3000;
    o.stagnation = 200;
    // Without restarts the rounds end at the first stagnation.
    const lns::LnsResult stops = improved(in.problem, o, schedule::Termination());
    CHECK(stops.stats.restarts == 0);
    o.restart = true;
    // As many futile restarts as it takes: the rounds go on to the budget.
    o.max_futile_restarts = 1000;
    const lns::LnsResult a = improved(in.problem, o, schedule::Termination());
    const lns::LnsResult b = improved(in.problem, o, schedule::Termination());
    // Two restarts in a row without a new best end it: before the budget
    // unless every stagnation brought a new best.
    o.max_futile_restarts = 2;
    const lns::LnsResult settled = improved(in.problem, o, schedule::Termination());
    if (a.met_bound) continue;  // optimal: nothing left to restart for
    CHECK(settled.stats.iterations <= a.stats.iterations);
    if (settled.stats.iterations < 3000) CHECK(settled.stats.restarts >= 2);
    CHECK(settled.cost <= stops.cost + 1e-9);
    CHECK(settled.cost >= a.cost - 1e-9);  // the same rounds, up to its end
    CHECK(stops.stats.iterations < 3000);
    CHECK(a.stats.iterations == 3000);
    CHECK(a.stats.restarts >= 1);
    // Never worse than the run that stopped: the same rounds up to its end.
    CHECK(a.cost <= stops.cost + 1e-9);
    CHECK(a.cost == b.cost);
    CHECK(a.stats.restarts == b.stats.restarts);
    CHECK(a.stats.trajectory.size() == b.stats.trajectory.size());
  }
}

TEST_CASE("lns: the planner restarts under a time or node limit only") {
  auto in = generated("sync", 4, 24, 5, mission::CostKind::Minmax);
  lns::LnsPlanner planner;
  // No limit: the documented stagnation rule ends the run, no restart.
  const auto plain = planner.solve(in.problem, {}, schedule::Termination());
  REQUIRE(plain.plan);
  CHECK(plain.plan->stats["restarts"].get<long long>() == 0);
  const long long rounds = plain.plan->stats["iterations"].get<long long>();
  // A time limit that does not fire, and a node limit (rounds) well past
  // the stagnation: the rounds go on through restarts up to the node limit.
  // (Not bit-for-bit: under a time limit the acceptance margin also shrinks
  // with the time used.)
  const auto timed = planner.solve(
      in.problem, {}, schedule::Termination::time_limit(3600) | schedule::Termination::node_limit(3 * rounds + 10000));
  REQUIRE(timed.plan);
  if (timed.status != Status::Optimal) {
    // The node limit, or earlier the settle rule: after futile_restarts(p)
    // restarts in a row without a new best plan.
    CHECK((timed.status == Status::NodeLimit || timed.status == Status::Feasible));
    CHECK(timed.plan->stats["restarts"].get<long long>() >=
          (timed.status == Status::Feasible ? lns::futile_restarts(in.problem) : 1));
    CHECK(timed.plan->stats["iterations"].get<long long>() > rounds);
  }
  CHECK(timed.plan->cost <= timed.plan->stats["start_cost"].get<double>() + 1e-9);
  CHECK(schedule::verify(in.problem, *timed.plan).empty());
}

TEST_CASE("lns: a node limit restarts as a time limit does, deterministically") {
  auto in = generated("mixed", 4, 24, 5, mission::CostKind::Minmax);
  lns::LnsPlanner planner;
  const auto plain = planner.solve(in.problem, {}, schedule::Termination());
  REQUIRE(plain.plan);
  const long long rounds = plain.plan->stats["iterations"].get<long long>();
  const long long budget = 3 * rounds + 10000;
  const auto a = planner.solve(in.problem, {}, schedule::Termination::node_limit(budget));
  const auto b = planner.solve(in.problem, {}, schedule::Termination::node_limit(budget));
  REQUIRE(a.plan);
  REQUIRE(b.plan);
  CHECK(without_clock(*a.plan) == without_clock(*b.plan));  // bit for bit, settle rule included
  CHECK(a.plan->cost <= plain.plan->cost + 1e-9);
  CHECK(schedule::verify(in.problem, *a.plan).empty());
  if (a.status != Status::Optimal) {
    // 24 atoms: far more futile restarts allowed than this budget holds,
    // so the rounds run to the node limit, through restarts.
    CHECK(lns::futile_restarts(in.problem) * 5000LL > budget);
    CHECK(a.status == Status::NodeLimit);
    CHECK(a.plan->stats["restarts"].get<long long>() >= 1);
    CHECK(a.plan->stats["iterations"].get<long long>() == budget);
  }
}

TEST_CASE("lns: tiny instances settle long before a large limit; larger ones allow more futile restarts") {
  // The gap test's sizes (scenarios/generated: 2 and 3 vehicles, 4 and 5
  // tasks): settled within a few stagnation windows, not at the limit.
  for (const char* family : {"parallel", "chain", "sync", "mixed"}) {
    auto in = generated(family, 2, 4, 1, mission::CostKind::Minmax);
    INFO(family);
    CHECK(lns::futile_restarts(in.problem) == 2);
    lns::LnsPlanner planner;
    const auto r = planner.solve(in.problem, {}, schedule::Termination::node_limit(100000000));
    REQUIRE(r.plan);
    CHECK(r.status != Status::NodeLimit);
    CHECK(r.plan->stats["iterations"].get<long long>() < 100000);
    CHECK(schedule::verify(in.problem, *r.plan).empty());
  }
  const auto small = generated("mixed", 4, 24, 5, mission::CostKind::Minmax);
  const auto large = generated("mixed", 4, 60, 5, mission::CostKind::Minmax);
  CHECK(lns::futile_restarts(small.problem) >= 20);
  CHECK(lns::futile_restarts(large.problem) > lns::futile_restarts(small.problem));
}
