// The synchronized-chain bound (docs/algorithms.md, "Synchronized chains")
// on random missions whose term is an `S` chain: the root bound never
// exceeds enumerate's optimum and the search still proves that optimum,
// for every travel model, task kind, objective, meaning of `.`, windows
// and `~`; and on the generated `sync` layers, where it is what the other
// bounds miss.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "spaplan/bench/generator.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"

using namespace spaplan;

namespace {

bool below(double bound, double opt) { return bound <= opt + 1e-6 * std::max(1.0, std::abs(opt)); }

// A random mission whose term is two to four blocks joined by `S` or
// `S[d]`, each a random subterm; null when the draw is no valid scenario.
std::unique_ptr<testing::Instance> draw_chain(const std::string& travel) {
  // Every duration positive: the bound's condition.
  const testing::RandomWorld w = testing::gen_world(travel, 4, 5, true);
  const auto& eligible = w.eligible;
  const bool timed = *rc::gen::inRange(0, 4) == 0;
  const int blocks = *rc::gen::inRange(2, 5);
  int left = *rc::gen::inRange(blocks, 8);
  std::string spec;
  for (int b = 0; b < blocks; ++b) {
    const int n = b + 1 == blocks ? left : *rc::gen::inRange(1, left - (blocks - b - 1) + 1);
    left -= n;
    if (b > 0) spec += *rc::gen::element<std::string>(" S ", " S ", " S[25] ");
    spec += "(" + testing::gen_term_text(testing::gen_atoms(n, eligible), timed, 200, 40) + ")";
  }
  const std::string objective = *rc::gen::element<std::string>("cumulative", "minmax");
  const std::string dot = *rc::gen::element<std::string>("completion", "assignment");
  const std::string text = testing::world_scenario("chain", travel, w, spec, objective, dot);
  RC_LOG() << text << "\n";
  return testing::instance_as_written(text);
}

void check_chain(const char* travel) {
  const auto in = draw_chain(travel);
  RC_PRE(static_cast<bool>(in));
  const auto& p = in->problem;
  RC_PRE(schedule::enumerate_candidates(p) <= 20000.0);
  schedule::EnumeratePlanner en;
  const auto e = en.solve(p, {}, {});
  bnb::BnbPlanner bb;
  const auto b = bb.solve(p, {}, {});
  RC_TAG(e.status == schedule::Status::Optimal ? "feasible" : "infeasible");
  if (e.status != schedule::Status::Optimal) {
    RC_ASSERT(e.status == schedule::Status::Infeasible);
    RC_ASSERT(b.status == schedule::Status::Infeasible);
    return;
  }
  const double opt = e.plan->cost;
  const double with = bnb::root_lower_bound(p);
  bnb::SearchOptions off;
  off.chain_bound = false;
  const double without = bnb::root_lower_bound(p, off);
  RC_LOG() << "optimum " << opt << " root bound " << with << " without the chain " << without << "\n";
  RC_ASSERT(below(with, opt));
  RC_ASSERT(with >= without - 1e-9 * std::max(1.0, std::abs(without)));
  if (with > without + 1e-6 * std::max(1.0, std::abs(without))) RC_TAG("the chain raised the root bound");
  // The cheaper step at a node (each vehicle's least step through the
  // running block, from its ready time): also below the optimum, and the
  // search with it still proves the optimum.
  bnb::SearchOptions cheap;
  cheap.chain_node_work = 0;
  RC_ASSERT(below(bnb::root_lower_bound(p, cheap), opt));
  const auto c = bnb::tree_search(p, cheap, {});
  RC_ASSERT(c.status == schedule::Status::Optimal);
  RC_ASSERT(c.timing.has_value());
  RC_ASSERT(testing::same_cost(c.timing->cost, opt));
  if (below(opt, with)) RC_TAG("the root bound is the optimum");
  // The search with the bound at every node still proves the optimum.
  RC_ASSERT(b.status == schedule::Status::Optimal);
  RC_ASSERT(b.plan.has_value());
  RC_ASSERT(testing::same_cost(b.plan->cost, opt));
  RC_ASSERT(schedule::verify(p, *b.plan).empty());
  bnb::GreedyPlanner gr;
  const auto g = gr.solve(p, {}, {});
  if (g.plan) RC_ASSERT(below(g.plan->lower_bound, opt));
  // Algorithm 1 searches each block with a synchronized start (a virtual
  // chain of two): its plans still cost no less than the optimum.
  bnb::Alg1Planner a1;
  const auto h = a1.solve(p, {}, {});
  if (h.plan) {
    RC_ASSERT(schedule::verify(p, *h.plan).empty());
    RC_ASSERT(h.plan->cost >= opt - 1e-6 * std::max(1.0, opt));
  }
}

}  // namespace

TEST_CASE("the synchronized-chain bound stays below enumerate's optimum on random S chains") {
  rc::prop("euclid", [] { check_chain("euclid"); });
  rc::prop("visibility", [] { check_chain("visibility"); });
  rc::prop("dubins", [] { check_chain("dubins"); });
}

TEST_CASE("the synchronized-chain bound on generated sync layers: below the optimum, above the other bounds") {
  // Small enough for the tree search to prove the optimum.
  int raised = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    for (auto cost : {mission::CostKind::Minmax, mission::CostKind::Cumulative})
      for (auto dot : {mission::DotSemantics::Completion, mission::DotSemantics::Assignment}) {
        mission::Mission m(bench::generate({"sync", 3, 7, seed}));
        const schedule::Problem p = schedule::bind(m, cost, dot);
        const auto r = bnb::tree_search(p, {}, schedule::Termination::node_limit(2'000'000));
        REQUIRE(r.status == schedule::Status::Optimal);
        const double with = bnb::root_lower_bound(p);
        bnb::SearchOptions off;
        off.chain_bound = false;
        const double without = bnb::root_lower_bound(p, off);
        INFO("seed " << seed << " " << mission::to_string(cost) << " " << mission::to_string(dot) << ": optimum "
                     << r.timing->cost << ", root bound " << with << ", without the chain " << without);
        CHECK(below(with, r.timing->cost));
        CHECK(with >= without);
        raised += with > without + 1e-6 * std::max(1.0, without);
        // And without it, the same optimum.
        const auto q = bnb::tree_search(p, off, schedule::Termination::node_limit(2'000'000));
        REQUIRE(q.status == schedule::Status::Optimal);
        CHECK(testing::same_cost(q.timing->cost, r.timing->cost));
      }
  // The layers' waits are what it sees: it raises the root bound on most.
  CHECK(raised >= 12);
}
