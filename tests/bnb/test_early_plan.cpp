// The tree search's first plan comes before its costly set-up (issue 14): the
// greedy dive runs before the bound's tables (predecessor lists, MST
// weights) are built, so a stop that fires at any point after the dive still
// returns the dive's plan, verified, with a bound that some completed
// computation proved. The stop is a flag raised exactly when the dive ends
// (SearchOptions::after_dive): deterministic, no clock read.
#include <catch2/catch.hpp>

#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "spaplan/bench/generator.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;
using schedule::Status;

namespace {
// A plan's vehicle sequences as (atom, option) pairs, to compare plans.
std::vector<std::vector<std::pair<int, int>>> steps(const schedule::Assignment& a) {
  std::vector<std::vector<std::pair<int, int>>> out;
  for (const auto& q : a.sequences) {
    out.emplace_back();
    for (const auto& st : q) out.back().push_back({st.atom, st.option});
  }
  return out;
}
}  // namespace

TEST_CASE("a stop right after the greedy dive still returns its plan at 16 x 400", "[bnb][limits][size]") {
  for (const std::string family : {"parallel", "chain", "sync", "mixed"}) {
    mission::Mission m(bench::generate({family, 16, 400, 1}));
    const schedule::Problem p = schedule::bind(m, mission::CostKind::Minmax, mission::DotSemantics::Completion);
    INFO(family);
    // The greedy planner's dive: the plan and bound to compare with.
    bnb::SearchOptions greedy;
    greedy.first_incumbent_only = true;
    const bnb::SearchResult g = bnb::tree_search(p, greedy, schedule::Termination());
    REQUIRE(g.best);
    REQUIRE(g.timing);

    std::atomic<bool> flag{false};
    bnb::SearchOptions so;
    so.after_dive = [&flag] { flag = true; };
    const bnb::SearchResult r = bnb::tree_search(p, so, schedule::Termination::flag(&flag));
    CHECK(r.call == schedule::CallStatus::Ok);
    CHECK(r.status == Status::Interrupted);
    REQUIRE(r.best);
    // The full search's dive is the greedy planner's dive.
    CHECK(steps(*r.best) == steps(*g.best));
    const schedule::Timing t = schedule::earliest_timing(p, *r.best);
    REQUIRE(t.feasible);
    CHECK(t.cost == Approx(g.timing->cost));
    CHECK(schedule::verify(p, schedule::make_plan(p, *r.best, t)).empty());
    // A proven bound: at least the root bound without the tables (the
    // greedy planner's), at most the plan.
    CHECK(r.lower_bound >= g.lower_bound - 1e-9 * std::max(1.0, g.lower_bound));
    CHECK(r.lower_bound <= t.cost + 1e-6);
  }
}

TEST_CASE("the deferred bound tables change nothing when the search is not stopped", "[bnb][limits]") {
  // The same node budget with and without a hook that does nothing: the same
  // plan, status, bound and node count (the tables are built after the dive
  // either way; this pins that the hook itself is inert).
  for (const std::string family : {"parallel", "chain", "sync", "mixed"}) {
    mission::Mission m(bench::generate({family, 4, 24, 5}));
    const schedule::Problem p = schedule::bind(m, mission::CostKind::Minmax, mission::DotSemantics::Completion);
    INFO(family);
    bnb::SearchOptions plain, hooked;
    int calls = 0;
    hooked.after_dive = [&calls] { ++calls; };
    const auto a = bnb::tree_search(p, plain, schedule::Termination::node_limit(5000));
    const auto b = bnb::tree_search(p, hooked, schedule::Termination::node_limit(5000));
    CHECK(calls == 1);
    CHECK(a.status == b.status);
    REQUIRE(a.best);
    REQUIRE(b.best);
    CHECK(steps(*a.best) == steps(*b.best));
    CHECK(a.lower_bound == b.lower_bound);
    CHECK(a.stats.nodes == b.stats.nodes);
  }
}
