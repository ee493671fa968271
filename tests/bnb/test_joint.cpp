// Joint starts after `S`: a block with few joint choices is offered as whole
// moves, a wider one is branched one pick per level (SearchOptions::
// joint_eager). Both must prove enumerate's optimum and infeasibility on
// small wide blocks (`+`, `.` and `S` inside, shared vehicles, zero
// durations); blocks far too wide to list their joint choices (issue 14)
// still get a verified plan within a short limit.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "spaplan/bench/generator.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"

using namespace spaplan;

namespace {

using testing::same_cost;

// The search's plan timed and checked as a planner's would be.
schedule::Plan checked_plan(const schedule::Problem& p, const bnb::SearchResult& r) {
  RC_ASSERT(r.best.has_value());
  const schedule::Timing t = schedule::earliest_timing(p, *r.best);
  RC_ASSERT(t.feasible);
  schedule::Plan plan = schedule::make_plan(p, *r.best, t);
  const auto errors = schedule::verify(p, plan);
  RC_ASSERT(errors.empty());
  return plan;
}

// One operand of the wide block: an atom, a `+` of two, a `.` of two, a
// `+` of an atom and a `||`, or an `S` of two.
std::string block_operand(std::vector<std::string>& atoms) {
  auto next = [&] {
    std::string a = atoms.back();
    atoms.pop_back();
    return a;
  };
  if (atoms.size() < 3) return next();
  switch (*rc::gen::inRange(0, 6)) {
    case 0:
    case 1: return next();
    case 2: return "(" + next() + " + " + next() + ")";
    case 3: return "(" + next() + " . " + next() + ")";
    case 4: {
      const std::string a = next(), b = next();
      return "(" + a + " + (" + b + " || " + next() + "))";
    }
    default: return "(" + next() + " S " + next() + ")";
  }
}

// `X S (K1 || K2 || ...)` (sometimes `(X || Y) S ...`, sometimes a second
// block after another `S`) on 2-4 vehicles;
// tasks on a coarse grid (shared places: zero travel) with a zero
// duration one time in five.
spaplan::testing::RandomSpec gen_wide_block() {
  const int V = *rc::gen::inRange(2, 5);
  const int T = *rc::gen::inRange(3, 7);
  const int N = *rc::gen::inRange(4, 9);
  spaplan::testing::RandomSpec r;
  r.vehicles = spaplan::testing::gen_vehicles(V, [] { return *rc::gen::inRange(0, 4) * 300; });
  std::vector<std::vector<int>> eligible(T);
  r.tasks = "[";
  for (int t = 0; t < T; ++t) {
    const std::string elig = spaplan::testing::gen_eligibility(V, eligible[t]);
    const int dur = *rc::gen::inRange(0, 5) == 0 ? 0 : *rc::gen::inRange(1, 100);
    r.tasks += fmt::format("{}{{\"id\": \"T{}\", \"position\": [{}, {}], \"duration\": {}{}}}", t ? "," : "", t,
                           *rc::gen::inRange(0, 4) * 300, *rc::gen::inRange(0, 4) * 300, dur, elig);
  }
  r.tasks += "]";
  std::vector<std::string> atoms = spaplan::testing::gen_atoms(N, eligible);
  std::string head = atoms.back();
  atoms.pop_back();
  if (*rc::gen::inRange(0, 4) == 0 && atoms.size() > 3) {
    head = "(" + head + " || " + atoms.back() + ")";
    atoms.pop_back();
  }
  // Half of the time two blocks, `X S (...) S (...)`: joint starts one
  // after the other on one path (the second must not disturb the first's
  // picks when the search backs up).
  std::vector<std::string> second;
  if (atoms.size() >= 4 && *rc::gen::arbitrary<bool>())
    for (std::size_t k = atoms.size() / 2; k > 0; --k) {
      second.push_back(atoms.back());
      atoms.pop_back();
    }
  r.spec = head;
  for (auto* part : {&atoms, &second}) {
    std::string block;
    while (!part->empty()) block += (block.empty() ? "" : " || ") + block_operand(*part);
    if (!block.empty()) r.spec += " S (" + block + ")";
  }
  return r;
}

void check_wide_block(mission::CostKind cost, mission::DotSemantics dot) {
  const auto r = gen_wide_block();
  spaplan::testing::Instance f = spaplan::testing::make_instance(r.vehicles, r.tasks, r.spec, cost, dot);
  const auto& p = f.problem;
  RC_PRE(schedule::enumerate_candidates(p) <= 20000.0);
  RC_LOG() << r.spec << "\n" << r.vehicles << "\n" << r.tasks << "\n";
  schedule::EnumeratePlanner en;
  const auto e = en.solve(p, {}, {});
  RC_ASSERT(e.ok());
  RC_TAG(e.status == schedule::Status::Infeasible ? "infeasible" : "feasible");
  // Every block branched lazily (0), the default, and lazily without the
  // dominance table.
  for (int variant = 0; variant < 3; ++variant) {
    bnb::SearchOptions o;
    o.joint_eager = variant == 1 ? bnb::SearchOptions{}.joint_eager : 0;
    o.joint_eager_dive = variant == 1 ? bnb::SearchOptions{}.joint_eager_dive : 0;
    o.dominance = variant != 2;
    const auto b = bnb::tree_search(p, o, {});
    RC_LOG() << "variant " << variant << ": " << schedule::to_string(b.status) << " " << b.message << "\n";
    RC_ASSERT(b.call == schedule::CallStatus::Ok);
    if (e.status == schedule::Status::Infeasible) {
      RC_ASSERT(b.status == schedule::Status::Infeasible);
      RC_ASSERT(!b.message.empty());
      continue;
    }
    RC_ASSERT(e.status == schedule::Status::Optimal);
    const double opt = e.plan->cost;
    RC_ASSERT(b.status == schedule::Status::Optimal);
    const schedule::Plan plan = checked_plan(p, b);
    RC_ASSERT(same_cost(plan.cost, opt));
    RC_ASSERT(same_cost(b.lower_bound, opt));
  }
  // The greedy dive branched lazily: a verified plan no better than the
  // optimum whenever one exists.
  bnb::SearchOptions g;
  g.joint_eager = g.joint_eager_dive = 0;
  g.first_incumbent_only = true;
  const auto gr = bnb::tree_search(p, g, {});
  if (e.status == schedule::Status::Infeasible) {
    RC_ASSERT(gr.status == schedule::Status::Infeasible);
    return;
  }
  RC_ASSERT(gr.status == schedule::Status::Feasible);
  const schedule::Plan plan = checked_plan(p, gr);
  RC_ASSERT(plan.cost >= e.plan->cost - 1e-6 * std::max(1.0, e.plan->cost));
  RC_ASSERT(gr.lower_bound <= e.plan->cost + 1e-6 * std::max(1.0, e.plan->cost));
}

}  // namespace

TEST_CASE("wide S blocks: the lazy joint branching proves enumerate's optimum and infeasibility", "[bnb][joint]") {
  rc::prop("cumulative, completion",
           [] { check_wide_block(mission::CostKind::Cumulative, mission::DotSemantics::Completion); });
  rc::prop("minmax, completion", [] { check_wide_block(mission::CostKind::Minmax, mission::DotSemantics::Completion); });
  rc::prop("cumulative, assignment",
           [] { check_wide_block(mission::CostKind::Cumulative, mission::DotSemantics::Assignment); });
  rc::prop("minmax, assignment", [] { check_wide_block(mission::CostKind::Minmax, mission::DotSemantics::Assignment); });
}

namespace {

// 8 vehicles on a line, 40 point tasks open to all of them.
std::string eight_vehicles() {
  std::string s = "[";
  for (int v = 0; v < 8; ++v)
    s += fmt::format("{}{{\"id\": \"v{}\", \"position\": [{}, 0], \"speed\": 20}}", v ? "," : "", v + 1, 400 * v);
  return s + "]";
}

std::string forty_tasks() {
  std::string s = "[{\"id\": \"X\", \"position\": [1500, 1500], \"duration\": 30}";
  for (int t = 1; t <= 40; ++t)
    s += fmt::format(", {{\"id\": \"A{}\", \"position\": [{}, {}], \"duration\": {}}}", t, (t * 733) % 3000,
                     (t * 419) % 3000, 10 + (t * 7) % 50);
  return s + "]";
}

}  // namespace

TEST_CASE("a block with about 10^13 joint choices gets verified plans from greedy and bnb", "[bnb][joint]") {
  // X S (8 operands, each a `+` of 5 tasks): 5^8 initial sets times 8
  // vehicles per objective. Listing them was refused (issue 14).
  std::string block;
  for (int g = 0; g < 8; ++g) {
    std::string alt;
    for (int k = 1; k <= 5; ++k) alt += fmt::format("{}A{}", k > 1 ? " + " : "", 5 * g + k);
    block += (g ? " || (" : "(") + alt + ")";
  }
  for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
    auto f = spaplan::testing::make_instance(eight_vehicles(), forty_tasks(), "X S (" + block + ")", cost);
    bnb::GreedyPlanner g;
    bnb::BnbPlanner b;
    for (schedule::Planner* planner : {static_cast<schedule::Planner*>(&g), static_cast<schedule::Planner*>(&b)}) {
      const auto r = planner->solve(f.problem, {}, schedule::Termination::time_limit(2.0));
      INFO(planner->specs().name << " " << mission::to_string(cost) << ": " << r.word() << ", " << r.message);
      REQUIRE(r.ok());
      REQUIRE(r.plan);
      CHECK(schedule::verify(f.problem, *r.plan).empty());
      CHECK(r.plan->lower_bound <= r.plan->cost + 1e-6);
      CHECK(r.status != schedule::Status::Infeasible);
    }
  }
}

TEST_CASE("a block of 40 objectives at one instant on 8 vehicles is proven infeasible", "[bnb][joint]") {
  std::string block;
  for (int t = 1; t <= 40; ++t) block += fmt::format("{}A{}", t > 1 ? " || " : "", t);
  auto f = spaplan::testing::make_instance(eight_vehicles(), forty_tasks(), "X S (" + block + ")");
  bnb::BnbPlanner b;
  bnb::GreedyPlanner g;
  for (schedule::Planner* planner : {static_cast<schedule::Planner*>(&g), static_cast<schedule::Planner*>(&b)}) {
    const auto r = planner->solve(f.problem, {}, {});
    INFO(planner->specs().name << ": " << r.word() << ", " << r.message);
    CHECK(r.status == schedule::Status::Infeasible);
    CHECK_FALSE(r.plan);
    CHECK_THAT(r.message, Catch::Contains("needs 40 objectives of positive duration at one instant"));
  }
  // Eight of them fit, one per vehicle: 8^8 joint choices.
  std::string eight;
  for (int t = 1; t <= 8; ++t) eight += fmt::format("{}A{}", t > 1 ? " || " : "", t);
  auto h = spaplan::testing::make_instance(eight_vehicles(), forty_tasks(), "X S (" + eight + ")");
  for (schedule::Planner* planner : {static_cast<schedule::Planner*>(&g), static_cast<schedule::Planner*>(&b)}) {
    const auto r = planner->solve(h.problem, {}, schedule::Termination::time_limit(2.0));
    INFO(planner->specs().name << ": " << r.word() << ", " << r.message);
    REQUIRE(r.plan);
    CHECK(schedule::verify(h.problem, *r.plan).empty());
  }
}

TEST_CASE("generated sync and mixed missions: the same optimum with every block branched lazily and listed whole",
          "[bnb][joint]") {
  // Larger than enumerate can check, with several joint starts on one path
  // (`sync`: layers of up to V objectives, each synchronized): the lazy
  // branching (joint_eager 0) against the whole-move listing (no limit),
  // two separate code paths. Node-limited; where both finish they agree,
  // and each one's bound stays below the other's plan.
  int both = 0;
  for (const std::string family : {"sync", "mixed"})
    for (int V : {4, 5, 6})
      for (std::uint64_t seed : {1, 2, 3})
        for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
          auto f = spaplan::testing::instance_from_scenario(bench::generate({family, V, 10, seed}), cost);
          bnb::SearchOptions lazy, whole;
          lazy.joint_eager = lazy.joint_eager_dive = 0;
          whole.joint_eager = whole.joint_eager_dive = std::size_t{1} << 40;
          const auto a = bnb::tree_search(f.problem, lazy, schedule::Termination::node_limit(400000));
          const auto b = bnb::tree_search(f.problem, whole, schedule::Termination::node_limit(400000));
          INFO(family << " " << V << " x 10 seed " << seed << " " << mission::to_string(cost) << ": "
                      << schedule::to_string(a.status) << " / " << schedule::to_string(b.status));
          REQUIRE(a.call == schedule::CallStatus::Ok);
          REQUIRE(b.call == schedule::CallStatus::Ok);
          REQUIRE(a.best);
          REQUIRE(b.best);
          for (const auto* r : {&a, &b}) {
            const schedule::Timing t = schedule::earliest_timing(f.problem, *r->best);
            REQUIRE(t.feasible);
            CHECK(schedule::verify(f.problem, schedule::make_plan(f.problem, *r->best, t)).empty());
            CHECK(t.cost == Approx(r->timing->cost));
          }
          CHECK(a.lower_bound <= b.timing->cost + 1e-6 * std::max(1.0, b.timing->cost));
          CHECK(b.lower_bound <= a.timing->cost + 1e-6 * std::max(1.0, a.timing->cost));
          if (a.status == schedule::Status::Optimal && b.status == schedule::Status::Optimal) {
            CHECK(a.timing->cost == Approx(b.timing->cost).epsilon(1e-9));
            ++both;
          }
        }
  CHECK(both >= 24);  // most of the 36 finish both ways
}
