// Every claim checked against enumerate (issue 10): random small missions
// across every travel model (euclid; visibility with keep-out zones; dubins
// with headings and turn radii comparable to the distances), every task
// kind, both objectives, both meanings of `.`, windows and `~`, start times
// and eligibility; every registered method, with and without --refine.
// Every returned plan verifies; no cost is below the optimum; no lower bound
// above it; `optimal` only at the optimum; `infeasible` only when enumerate
// agrees. After a refinement the reference is the optimum with every vehicle
// at its maximum speed (the verifier accepts any speed up to it).
//
// SPAPLAN_CLAIMS_CASES=N runs N cases per travel model (the soak, ctest
// label `soak`: docs/reliability.md); the default suits the test suite.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <rapidcheck.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "spaplan/pipeline/registry.hpp"
#include "spaplan/pipeline/scenario.hpp"
#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {

using schedule::Status;

struct VehicleGen {
  int x, y, speed, heading, bank, start;
  double max_ratio, min_ratio;
};

struct Drawn {
  std::string travel;
  std::vector<VehicleGen> vehicles;
  std::string tasks, zones, spec, objective, dot;
};

// The scenario as JSON; with `at_max` every vehicle's nominal speed is its
// maximum, with the bank angle that keeps its turn radius (so Dubins legs
// keep their lengths).
std::string scenario_json(const Drawn& d, bool at_max) {
  std::string vs = "[";
  for (std::size_t i = 0; i < d.vehicles.size(); ++i) {
    const VehicleGen& v = d.vehicles[i];
    const double max_speed = v.speed * v.max_ratio;
    double speed = v.speed, bank = v.bank;
    if (at_max) {
      const double r = max_speed / v.speed;
      bank = std::atan(std::tan(v.bank * std::numbers::pi / 180) * r * r) * 180 / std::numbers::pi;
      speed = max_speed;
    }
    vs += fmt::format(
        R"({}{{"id": "v{}", "position": [{}, {}], "speed": {:.17g}, "max_speed": {:.17g}, "min_speed": {:.17g}, )"
        R"("max_bank": {:.17g}, "start_time": {}{}}})",
        i ? ", " : "", i + 1, v.x, v.y, speed, max_speed, std::min(speed, v.speed * v.min_ratio), bank, v.start,
        d.travel == "dubins" ? fmt::format(R"(, "heading": {})", v.heading) : "");
  }
  vs += "]";
  return fmt::format(R"({{"name": "claims", "travel": "{}", "vehicles": {}, "tasks": {}, "keep_out": {}, )"
                     R"("spec": "{}", "objective": "{}", "dot": "{}"}})",
                     d.travel, vs, d.tasks, d.zones, d.spec, d.objective, d.dot);
}

rc::Gen<Drawn> gen_drawn(const char* travel) {
  return rc::gen::exec([travel] {
    Drawn d;
    d.travel = travel;
    // Dubins: a small square, so turn radii (30-150 m) matter.
    const int side = std::string(travel) == "dubins" ? 500 : 1000;
    auto coord = [side] { return *rc::gen::inRange(0, side); };
    const int V = *rc::gen::inRange(2, 4);
    for (int v = 0; v < V; ++v) {
      VehicleGen g{coord(), coord(), *rc::gen::inRange(8, 30), *rc::gen::inRange(0, 360), *rc::gen::inRange(15, 46),
                   *rc::gen::inRange(0, 10) < 3 ? *rc::gen::inRange(0, 120) : 0,
                   *rc::gen::element(1.0, 1.0, 1.25, 1.5), *rc::gen::element(1.0, 0.8, 0.6)};
      d.vehicles.push_back(g);
    }
    const int T = *rc::gen::inRange(2, 5);
    std::vector<std::vector<int>> eligible(T);
    d.tasks = "[";
    for (int t = 0; t < T; ++t) {
      const std::string elig = spaplan::testing::gen_eligibility(V, eligible[t]);
      // Durations are explicit, so that they do not change with the speed
      // in the maximum-speed reference (a short one makes a shortcut).
      const int dur = *rc::gen::inRange(0, 8) == 0 ? 0 : *rc::gen::inRange(1, 90);
      const std::string sep = t ? ", " : "";
      const int x = coord(), y = coord();
      switch (*rc::gen::inRange(0, 10)) {
        case 0:
        case 1:
          d.tasks += fmt::format(R"({}{{"id": "T{}", "kind": "line", "path": [[{}, {}], [{}, {}]], "duration": {}{}}})",
                                 sep, t, x, y, coord(), coord(), std::max(dur, 1), elig);
          break;
        case 2:
          d.tasks += fmt::format(
              R"({}{{"id": "T{}", "kind": "area", "polygon": [[{}, {}], [{}, {}], [{}, {}], [{}, {}]], "swath": 40, )"
              R"("duration": {}{}}})",
              sep, t, x, y, x + 80, y, x + 80, y + 60, x, y + 60, std::max(dur, 1), elig);
          break;
        case 3:
          d.tasks += fmt::format(R"({}{{"id": "T{}", "kind": "loiter", "position": [{}, {}], "radius": {}, )"
                                 R"("duration": {}{}}})",
                                 sep, t, x, y, *rc::gen::inRange(20, 80), std::max(dur, 1), elig);
          break;
        default:
          d.tasks += fmt::format(R"({}{{"id": "T{}", "position": [{}, {}], "duration": {}{}}})", sep, t, x, y, dur, elig);
      }
    }
    d.tasks += "]";
    d.zones = "[";
    if (std::string(travel) == "visibility") {
      const int Z = *rc::gen::inRange(1, 3);
      for (int z = 0; z < Z; ++z) {
        const int x = coord(), y = coord(), w = *rc::gen::inRange(50, 300), h = *rc::gen::inRange(50, 300);
        d.zones += fmt::format(R"({}{{"id": "Z{}", "polygon": [[{}, {}], [{}, {}], [{}, {}], [{}, {}]]}})", z ? ", " : "",
                               z, x, y, x, y + h, x + w, y + h, x + w, y);
      }
    }
    d.zones += "]";
    const bool timed = *rc::gen::inRange(0, 3) == 0;
    const int N = *rc::gen::inRange(2, 6);
    d.spec = spaplan::testing::gen_term_text(spaplan::testing::gen_atoms(N, eligible), timed, 200, 40);
    d.objective = *rc::gen::element<std::string>("cumulative", "minmax");
    d.dot = *rc::gen::element<std::string>("completion", "completion", "assignment");
    return d;
  });
}


double tol(double x) { return 1e-6 * std::max(1.0, std::abs(x)); }

// The methods that must prove the optimum on these instances when run
// without limits, and say `infeasible` exactly when enumerate does (their
// declared specs).
bool exact_method(const std::string& m, mission::DotSemantics dot) { return pipeline::find_planner(m)->exact(dot); }
bool proves_infeasible(const std::string& m, mission::DotSemantics dot) {
  const schedule::PlannerSpecs* s = pipeline::find_planner(m);
  return s->proves_infeasible && (dot == mission::DotSemantics::Completion || s->dot_assignment);
}

void check_case(const char* travel) {
  const Drawn d = *gen_drawn(travel);
  const std::string text = scenario_json(d, false);
  auto nominal = testing::instance_as_written(text);
  RC_PRE(static_cast<bool>(nominal));  // (RapidCheck cannot print a nullptr)
  const auto& p = nominal->problem;
  RC_PRE(schedule::enumerate_candidates(p) <= 2000.0);
  RC_TAG(d.objective + "/" + d.dot + (p.timed ? "/timed" : ""));
  RC_LOG() << text << "\n";

  schedule::EnumeratePlanner en;
  schedule::SolveResult e;
  try {
    e = en.solve(p, {}, {});
  } catch (const std::exception& ex) {
    RC_FAIL(std::string("enumerate threw: ") + ex.what());
  }
  RC_ASSERT(e.status == Status::Optimal || e.status == Status::Infeasible);
  const bool feasible = e.status == Status::Optimal;
  const double opt = feasible ? e.plan->cost : 0;
  // The reference after a refinement: the optimum at maximum speeds.
  std::optional<double> opt_max;
  if (feasible) {
    auto fast = testing::instance_as_written(scenario_json(d, true));
    RC_ASSERT(static_cast<bool>(fast));
    const auto ef = en.solve(fast->problem, {}, {});
    RC_ASSERT(ef.status == Status::Optimal);
    opt_max = ef.plan->cost;
    RC_ASSERT(*opt_max <= opt + tol(opt));
  }

  struct Run {
    std::string method;
    std::vector<std::pair<std::string, std::string>> extra;
  };
  std::vector<Run> runs;
  for (const auto& m : pipeline::planner_names())
    if (m != "enumerate") runs.push_back({m, {}});
  // Every method that refines, once with each backend in turn (by its specs).
  int refiners = 0;
  for (const auto& s : pipeline::planner_specs())
    if (s.refines) runs.push_back({s.name, {{"refine", refiners++ % 2 ? "ipopt" : "nlopt"}}});
  for (const Run& run : runs) {
    schedule::SolveOptions so;
    for (const auto& [k, v] : run.extra)
      RC_ASSERT(schedule::set_from_text(so.values, pipeline::find_planner(run.method)->options, k, v).empty());
    const bool refining = !run.extra.empty();
    schedule::SolveResult r;
    try {
      r = pipeline::make_planner(run.method)->solve(p, so, {});
    } catch (const std::exception& ex) {
      RC_FAIL(fmt::format("{}{} threw: {}", run.method, refining ? "+refine" : "", ex.what()));
    }
    RC_LOG() << run.method << (refining ? "+refine" : "") << ": " << schedule::to_string(r.status) << " " << r.message
             << (r.plan ? fmt::format(" cost {} lb {}", r.plan->cost, r.plan->lower_bound) : "") << "\n";
    if (!feasible) {
      RC_ASSERT(!r.plan);
      if (proves_infeasible(run.method, p.dot)) RC_ASSERT(r.status == Status::Infeasible);
      continue;
    }
    RC_ASSERT(r.status != Status::Infeasible);
    if (!r.plan) {
      // Only heuristics may come back empty (alg1 is myopic, greedy's dive
      // may meet only infeasible timings), and never with a claim.
      RC_ASSERT(!exact_method(run.method, p.dot));
      RC_ASSERT(r.status != Status::Optimal);
      RC_ASSERT(r.status != Status::Feasible);
      continue;
    }
    const schedule::Plan& plan = *r.plan;
    RC_ASSERT(schedule::verify(p, plan).empty());
    RC_ASSERT(plan.status == r.status);
    RC_ASSERT(plan.optimal() == (plan.status == Status::Optimal));
    const double ref = refining ? *opt_max : opt;
    RC_ASSERT(plan.cost >= ref - tol(ref));
    if (std::isfinite(plan.lower_bound)) {
      RC_ASSERT(plan.lower_bound <= plan.cost + tol(plan.cost));
      RC_ASSERT(plan.lower_bound <= ref + tol(ref));
    }
    if (plan.optimal()) RC_ASSERT(std::abs(plan.cost - ref) <= tol(ref));
    if (exact_method(run.method, p.dot) && !refining) {
      RC_ASSERT(plan.status == Status::Optimal);
      RC_ASSERT(std::abs(plan.cost - opt) <= tol(opt));
    }
  }
}

rc::detail::TestParams params() {
  rc::detail::TestParams tp = rc::detail::configuration().testParams;
  tp.maxSuccess = 25;
  if (const char* n = std::getenv("SPAPLAN_CLAIMS_CASES")) tp.maxSuccess = std::max(1, std::atoi(n));
  tp.maxDiscardRatio = 20;
  return tp;
}

// (A string literal: RapidCheck moves the property around while shrinking,
// and a captured std::string would be read moved-from.)
void run_property(const char* travel) {
  rc::detail::TestMetadata md;
  md.id = md.description = std::string("claims under ") + travel;
  const auto result = rc::detail::checkTestable([travel] { check_case(travel); }, md, params());
  std::ostringstream ss;
  rc::detail::printResultMessage(result, ss);
  INFO(ss.str());
  CHECK(result.template is<rc::detail::SuccessResult>());
}

}  // namespace

TEST_CASE("every claim holds against enumerate: euclid travel") { run_property("euclid"); }
TEST_CASE("every claim holds against enumerate: visibility travel around keep-out zones") { run_property("visibility"); }
TEST_CASE("every claim holds against enumerate: dubins travel") { run_property("dubins"); }
