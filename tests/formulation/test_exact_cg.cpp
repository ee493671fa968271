// --method exact with its column-generation stage: what it claims is
// proven (the optimum of enumerate, or a bound below it), on the shipped
// scenarios, under both meanings of `.`, and when stopped early.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "formulation_util.hpp"
#include "spaplan/formulation/planners.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"
#include "spaplan/testing/scenarios.hpp"

using namespace spaplan;
using formulation::ExactPlanner;
using schedule::Status;
using spaplan::testing::with;

namespace {

// Whatever exact reports against the optimum: a plan at least as costly, a
// bound no higher, `optimal` only at the optimum, a cg proof only with a
// cg bound that meets the cost.
void check_claims(const schedule::Problem& p, const schedule::SolveResult& r, double opt) {
  REQUIRE(r.plan);
  CHECK(schedule::verify(p, *r.plan).empty());
  CHECK(r.plan->cost >= opt - 1e-6 * std::max(1.0, opt));
  CHECK(r.plan->lower_bound <= opt + 1e-6 * std::max(1.0, opt));
  if (r.plan->stats.contains("cg_bound") && !r.plan->stats["cg_bound"].is_null())
    CHECK(r.plan->stats["cg_bound"].get<double>() <= opt + 1e-6 * std::max(1.0, opt));
  if (r.status == Status::Optimal) CHECK(r.plan->cost == Approx(opt).epsilon(1e-6));
  if (r.plan->stats.value("proved_by", "") == "cg") {
    CHECK(r.status == Status::Optimal);
    CHECK(r.plan->stats["cg_bound"].get<double>() >= r.plan->cost * (1 - 1e-9) - 1e-9);
  }
}

}  // namespace

TEST_CASE("exact with the column-generation stage claims only proven things on the shipped scenarios") {
  int by_cg = 0;
  const int checked = testing::for_each_shipped_instance(
      {mission::DotSemantics::Completion, mission::DotSemantics::Assignment},
      [&by_cg](const std::string& label, const testing::Instance& in) {
        schedule::EnumeratePlanner e;
        auto ref = e.solve(in.problem, {}, {});
        if (ref.status != Status::Optimal) return false;
        INFO(label);
        ExactPlanner planner;
        // No stage-1 budget: the column-generation stage always runs.
        auto r = planner.solve(in.problem, with({{"node_budget", "0"}}), {});
        check_claims(in.problem, r, ref.plan->cost);
        if (in.problem.dot == mission::DotSemantics::Completion) CHECK(r.status == Status::Optimal);
        CHECK(r.plan->stats["stages"][1] == "cg");
        if (r.plan->stats.value("proved_by", "") == "cg") ++by_cg;
        return true;
      });
  CHECK(checked >= 8);
  // Where one vehicle per objective or one route per vehicle decides, the
  // bound is tight (forest-fire and waterway search, for one).
  CHECK(by_cg >= 1);
}

TEST_CASE("exact with the column-generation stage on random small instances, stopped or not") {
  rc::prop("claims", [] {
    const auto r = *spaplan::testing::gen_random_spec(6, *rc::gen::arbitrary<bool>());
    const auto cost = *rc::gen::element(mission::CostKind::Cumulative, mission::CostKind::Minmax);
    const auto dot = *rc::gen::element(mission::DotSemantics::Completion, mission::DotSemantics::Assignment);
    auto f = testing::make_instance(r.vehicles, r.tasks, r.spec, cost, dot);
    RC_PRE(schedule::enumerate_candidates(f.problem) <= 20000.0);
    schedule::EnumeratePlanner e;
    const auto ref = e.solve(f.problem, {}, {});
    RC_PRE(ref.status == Status::Optimal);
    ExactPlanner planner;
    const auto x = planner.solve(f.problem, with({{"node_budget", "0"}}), {});
    RC_ASSERT(x.plan.has_value());
    const double opt = ref.plan->cost, tol = 1e-6 * std::max(1.0, opt);
    RC_ASSERT(x.plan->lower_bound <= opt + tol);
    if (x.status == Status::Optimal) RC_ASSERT(std::abs(x.plan->cost - opt) <= tol);
    // A tiny time limit: a plan or none, and never a bound above the optimum.
    const auto y = planner.solve(f.problem, with({{"node_budget", "0"}}), schedule::Termination::time_limit(0.002));
    if (y.plan) {
      RC_ASSERT(y.plan->lower_bound <= opt + tol);
      if (y.status == Status::Optimal) RC_ASSERT(std::abs(y.plan->cost - opt) <= tol);
    } else {
      RC_ASSERT(y.lower_bound <= opt + tol);
    }
  });
}
