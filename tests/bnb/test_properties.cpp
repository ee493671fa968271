// Property tests over random small instances: the branch and bound proves
// exactly enumerate's optimum; every planner's plan verifies; node limit 0
// is the greedy plan; the search is deterministic.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {

using testing::same_cost;

std::string schedule_text(const schedule::Plan& p) {
  std::string s;
  for (const auto& v : p.vehicles) {
    s += v.id + ":";
    for (const auto& o : v.schedule) s += fmt::format(" {}/{}@{:.9g}", o.atom, o.option, o.start);
    s += "\n";
  }
  return s;
}

void check_instance(mission::CostKind cost, mission::DotSemantics dot) {
  const auto r = *spaplan::testing::gen_random_spec();
  spaplan::testing::Instance f = spaplan::testing::make_instance(r.vehicles, r.tasks, r.spec, cost, dot);
  const auto& p = f.problem;
  RC_PRE(schedule::enumerate_candidates(p) <= 20000.0);
  RC_TAG(std::string(mission::to_string(cost)) + "/" + mission::to_string(dot));
  RC_LOG() << r.spec << "\n" << r.vehicles << "\n" << r.tasks << "\n";

  schedule::EnumeratePlanner en;
  bnb::BnbPlanner bb;
  bnb::GreedyPlanner gr;
  bnb::Alg1Planner a1;
  const auto e = en.solve(p, {}, {});
  const auto b = bb.solve(p, {}, {});
  const auto g = gr.solve(p, {}, {});
  const auto h = a1.solve(p, {}, {});
  if (e.status == schedule::Status::Infeasible) {
    RC_ASSERT(b.status == schedule::Status::Infeasible);
    RC_ASSERT(g.status == schedule::Status::Infeasible);
    RC_ASSERT(!h.plan);
    return;
  }
  RC_ASSERT(e.status == schedule::Status::Optimal);
  const double opt = e.plan->cost;
  RC_LOG() << "enumerate " << opt << "\n" << schedule_text(*e.plan);
  RC_ASSERT(b.status == schedule::Status::Optimal);
  RC_ASSERT(b.plan.has_value());
  RC_LOG() << "bnb " << b.plan->cost << "\n" << schedule_text(*b.plan);
  RC_ASSERT(same_cost(b.plan->cost, opt));
  RC_ASSERT(b.plan->optimal());
  RC_ASSERT(same_cost(b.plan->lower_bound, b.plan->cost));
  RC_ASSERT(schedule::verify(p, *b.plan).empty());

  RC_ASSERT(g.plan.has_value());
  RC_ASSERT(g.status == schedule::Status::Feasible);
  RC_ASSERT(schedule::verify(p, *g.plan).empty());
  RC_ASSERT(g.plan->cost >= opt - 1e-6 * std::max(1.0, opt));
  RC_ASSERT(g.plan->lower_bound <= opt + 1e-6 * std::max(1.0, opt));

  RC_ASSERT(h.plan.has_value());
  RC_ASSERT(schedule::verify(p, *h.plan).empty());
  RC_ASSERT(h.plan->cost >= opt - 1e-6 * std::max(1.0, opt));
  RC_ASSERT(h.plan->stats.contains("psi"));

  // Node limit 0: exactly the greedy plan.
  const auto z = bb.solve(p, {}, schedule::Termination::node_limit(0));
  RC_ASSERT(z.plan.has_value());
  RC_ASSERT(schedule_text(*z.plan) == schedule_text(*g.plan));
  RC_ASSERT(z.status == schedule::Status::NodeLimit || z.status == schedule::Status::Optimal);
  RC_ASSERT(z.plan->lower_bound <= opt + 1e-6 * std::max(1.0, opt));

  // Without the dominance table: the same optimum.
  schedule::SolveOptions off;
  off.values.set("dominance", false);
  const auto d = bb.solve(p, off, {});
  RC_ASSERT(d.plan.has_value());
  RC_ASSERT(same_cost(d.plan->cost, opt));

  // Deterministic: same plan, same node count.
  const auto b2 = bb.solve(p, {}, {});
  RC_ASSERT(b2.plan->stats["nodes"] == b.plan->stats["nodes"]);
  RC_ASSERT(schedule_text(*b2.plan) == schedule_text(*b.plan));
}

}  // namespace

// Windows and `~`: the search relaxes them and times its leaves exactly;
// it must still prove enumerate's optimum, and report infeasible exactly
// when enumerate does.
void check_timed_instance(mission::CostKind cost, mission::DotSemantics dot) {
  const auto r = *spaplan::testing::gen_random_spec(5, true);
  spaplan::testing::Instance f = spaplan::testing::make_instance(r.vehicles, r.tasks, r.spec, cost, dot);
  const auto& p = f.problem;
  RC_PRE(schedule::enumerate_candidates(p) <= 5000.0);
  RC_LOG() << r.spec << "\n" << r.vehicles << "\n" << r.tasks << "\n";
  schedule::EnumeratePlanner en;
  bnb::BnbPlanner bb;
  bnb::GreedyPlanner gr;
  bnb::Alg1Planner a1;
  const auto e = en.solve(p, {}, {});
  const auto b = bb.solve(p, {}, {});
  RC_TAG(e.status == schedule::Status::Infeasible ? "infeasible" : "feasible");
  if (e.status == schedule::Status::Infeasible) {
    RC_ASSERT(b.status == schedule::Status::Infeasible);
    RC_ASSERT(!b.message.empty());
    return;
  }
  RC_ASSERT(e.status == schedule::Status::Optimal);
  RC_ASSERT(schedule::verify(p, *e.plan).empty());
  const double opt = e.plan->cost;
  RC_ASSERT(b.status == schedule::Status::Optimal);
  RC_ASSERT(b.plan.has_value());
  RC_LOG() << "enumerate " << opt << "\n" << schedule_text(*e.plan) << "bnb " << b.plan->cost << "\n"
           << schedule_text(*b.plan);
  RC_ASSERT(same_cost(b.plan->cost, opt));
  RC_ASSERT(schedule::verify(p, *b.plan).empty());
  // Heuristics may fail on a feasible timed instance, never return a bad plan.
  const auto g = gr.solve(p, {}, {});
  if (g.plan) {
    RC_ASSERT(schedule::verify(p, *g.plan).empty());
    RC_ASSERT(g.plan->cost >= opt - 1e-6 * std::max(1.0, opt));
  }
  const auto h = a1.solve(p, {}, {});
  if (h.plan) {
    RC_ASSERT(schedule::verify(p, *h.plan).empty());
    RC_ASSERT(h.plan->cost >= opt - 1e-6 * std::max(1.0, opt));
  }
}

TEST_CASE("bnb equals enumerate on random instances with windows and ~") {
  rc::prop("cumulative, completion", [] { check_timed_instance(mission::CostKind::Cumulative, mission::DotSemantics::Completion); });
  rc::prop("minmax, completion", [] { check_timed_instance(mission::CostKind::Minmax, mission::DotSemantics::Completion); });
  rc::prop("cumulative, assignment", [] { check_timed_instance(mission::CostKind::Cumulative, mission::DotSemantics::Assignment); });
}

TEST_CASE("bnb equals enumerate on random instances") {
  rc::prop("cumulative, completion", [] { check_instance(mission::CostKind::Cumulative, mission::DotSemantics::Completion); });
  rc::prop("minmax, completion", [] { check_instance(mission::CostKind::Minmax, mission::DotSemantics::Completion); });
  rc::prop("cumulative, assignment", [] { check_instance(mission::CostKind::Cumulative, mission::DotSemantics::Assignment); });
  rc::prop("minmax, assignment", [] { check_instance(mission::CostKind::Minmax, mission::DotSemantics::Assignment); });
}

// Layered UxAS-style missions (issue 15): `(t1 || t2 ...) . (... ) . ...`
// under `.` as assignment order, where the search opens one layer at a time,
// lifts its canonical floor between layers and cuts by the flow bound.
TEST_CASE("bnb equals enumerate on random layered missions under assignment order", "[dot]") {
  rc::prop("layers", [] {
    const int V = *rc::gen::inRange(2, 4);
    const int T = *rc::gen::inRange(3, 7);
    std::string vs = "[", ts = "[", spec = "(";
    for (int v = 0; v < V; ++v)
      vs += fmt::format("{}{{\"id\": \"v{}\", \"position\": [{}, {}], \"speed\": {}}}", v ? "," : "", v + 1,
                        *rc::gen::inRange(0, 1000), *rc::gen::inRange(0, 1000), *rc::gen::inRange(5, 30));
    for (int t = 0; t < T; ++t) {
      ts += fmt::format("{}{{\"id\": \"t{}\", \"position\": [{}, {}], \"duration\": {}}}", t ? "," : "", t,
                        *rc::gen::inRange(0, 1000), *rc::gen::inRange(0, 1000),
                        *rc::gen::inRange(0, 4) == 0 ? 0 : *rc::gen::inRange(1, 100));
      if (t > 0) spec += *rc::gen::inRange(0, 5) < 2 ? ") . (" : " || ";
      spec += fmt::format("t{}", t);
    }
    spec += ")";
    const auto cost = *rc::gen::element(mission::CostKind::Minmax, mission::CostKind::Cumulative);
    auto f = spaplan::testing::make_instance(vs + "]", ts + "]", spec, cost, mission::DotSemantics::Assignment);
    RC_PRE(schedule::enumerate_candidates(f.problem) <= 30000.0);
    RC_LOG() << spec << "\n" << vs << "]\n" << ts << "]\n";
    schedule::EnumeratePlanner en;
    bnb::BnbPlanner bb;
    const auto e = en.solve(f.problem, {}, {});
    const auto b = bb.solve(f.problem, {}, {});
    RC_ASSERT(e.plan.has_value());
    RC_ASSERT(b.plan.has_value());
    RC_LOG() << "enumerate " << e.plan->cost << "\n" << schedule_text(*e.plan) << "bnb " << b.plan->cost << "\n"
             << schedule_text(*b.plan);
    RC_ASSERT(b.status == schedule::Status::Optimal);
    RC_ASSERT(same_cost(b.plan->cost, e.plan->cost));
    RC_ASSERT(schedule::verify(f.problem, *b.plan).empty());
    schedule::SolveOptions off;
    off.values.set("dominance", false);
    RC_ASSERT(same_cost(bb.solve(f.problem, off, {}).plan->cost, e.plan->cost));
  });
}
