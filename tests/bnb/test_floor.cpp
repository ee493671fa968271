// SearchOptions::floor: a proven bound from elsewhere stops the search once
// a plan meets it, and bounds a stopped search.
#include <catch2/catch.hpp>

#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/testing/instances.hpp"

using namespace spaplan;
using schedule::Status;

TEST_CASE("tree search: a floor at the optimum stops the search early with optimal") {
  for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
    auto f = testing::parallel_points(3, 9, 3, cost);
    const auto full = bnb::tree_search(f.problem, {}, {});
    REQUIRE(full.status == Status::Optimal);
    const double opt = full.timing->cost;
    bnb::SearchOptions so;
    so.floor = opt;
    const auto r = bnb::tree_search(f.problem, so, {});
    CHECK(r.status == Status::Optimal);
    CHECK(r.timing->cost == Approx(opt).epsilon(1e-9));
    CHECK(r.lower_bound == Approx(opt).epsilon(1e-9));
    CHECK(r.stats.nodes <= full.stats.nodes);
    // A floor below the optimum changes nothing but the bound of a stopped search.
    so.floor = 0.9 * opt;
    const auto stopped = bnb::tree_search(f.problem, so, schedule::Termination::node_limit(1));
    REQUIRE(stopped.best);
    if (stopped.status != Status::Optimal) {
      CHECK(stopped.lower_bound >= 0.9 * opt - 1e-9);
      CHECK(stopped.lower_bound <= opt + 1e-9);
    }
    const auto done = bnb::tree_search(f.problem, so, {});
    CHECK(done.status == Status::Optimal);
    CHECK(done.timing->cost == Approx(opt).epsilon(1e-9));
  }
}
