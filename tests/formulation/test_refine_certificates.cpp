// The refinement's legs and certificates: the NLP measures every leg as the
// verifier does (Dubins included), its optimum is global for the assignment
// (pace variables make it convex), and after --refine the plan's cost,
// lower_bound, gap, optimal and status describe the refined plan only.
#include <catch2/catch.hpp>

#include <cmath>

#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"
#include "spaplan/testing/scenarios.hpp"
#include "spaplan/formulation/planners.hpp"
#include "spaplan/formulation/refine.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"
#include "formulation_util.hpp"

using namespace spaplan;
using formulation::RefineOptions;
using schedule::Status;

using spaplan::testing::with;
using spaplan::testing::optimal_assignment;
using spaplan::testing::rel;
using spaplan::testing::refine_options;

namespace {

// Two vehicles with headings and bank limits, line tasks (entries with a
// heading) and a sync: the Dubins legs are much longer than straight lines
// (turn radius about 70 m at 20 m/s, 30 degrees of bank).
const char* kDubins = R"js({"name": "dubins-refine", "travel": "dubins",
  "vehicles": [{"id": "v1", "position": [0, 0], "heading": 180, "speed": 20, "min_speed": 14, "max_speed": 30,
                "max_bank": 30},
               {"id": "v2", "position": [400, -100], "heading": 0, "speed": 18, "min_speed": 12, "max_speed": 26,
                "max_bank": 25}],
  "tasks": [{"id": "L1", "kind": "line", "path": [[150, 250], [150, 650]]},
            {"id": "L2", "kind": "line", "path": [[500, 100], [800, 100]]},
            {"id": "P", "position": [300, 300], "duration": 10},
            {"id": "Q", "position": [-200, 500], "duration": 5, "vehicles": ["v1"]}],
  "spec": "(L1 || L2) S (P || Q)", "objective": "cumulative"})js";

// Every leg of `plan` against the verifier's length (per-vehicle Dubins):
// arrive - ready is that length over the leg's reported speed. Returns the
// number of legs of positive length checked.
int check_legs(const schedule::Problem& p, const schedule::Plan& plan) {
  const auto& m = p.m();
  int legs = 0;
  for (const auto& vp : plan.vehicles) {
    const int v = m.vehicle_index(vp.id);
    const auto& speeds = plan.stats["leg_speeds"][vp.id];
    const auto& lengths = plan.stats["leg_lengths"][vp.id];
    REQUIRE(speeds.size() == vp.schedule.size());
    REQUIRE(lengths.size() == vp.schedule.size());
    mission::Point pos = m.vehicle(v).position;
    double ready = m.vehicle(v).start_time;
    for (std::size_t k = 0; k < vp.schedule.size(); ++k) {
      const auto& so = vp.schedule[k];
      const auto& opt = m.options(m.task_index(so.task), v)[so.option];
      const double d = m.travel_distance(v, pos, opt.entry);
      INFO(vp.id << " leg " << k << " to " << so.task << ": verifier length " << d);
      CHECK(lengths[k].get<double>() == d);
      if (d > 0) {
        REQUIRE(speeds[k].is_number());
        CHECK(so.arrive - ready == Approx(d / speeds[k].get<double>()).epsilon(1e-9));
        ++legs;
      }
      pos = opt.exit;
      ready = so.end;
    }
  }
  return legs;
}

// The problem with every vehicle at its maximum speed (the same legs and
// durations), solved by the oracle.
double max_speed_optimum(const testing::Instance& in) {
  const mission::Mission fast = in.mission->at_max_speed();
  schedule::Problem q = in.problem;
  q.mission = &fast;
  auto r = schedule::EnumeratePlanner().solve(q, {}, {});
  REQUIRE(r.status == Status::Optimal);
  return r.plan->cost;
}

}  // namespace

TEST_CASE("refine under Dubins travel uses the verifier's leg lengths") {
  auto in = testing::instance_from_json(kDubins, mission::CostKind::Cumulative);
  REQUIRE(in.mission->travel_model() == mission::TravelModel::Dubins);
  const auto a = optimal_assignment(in.problem);
  // The instance is one where Dubins and straight legs differ.
  bool longer = false;
  for (std::size_t v = 0; v < a.sequences.size(); ++v) {
    mission::Point pos = in.mission->vehicle(static_cast<int>(v)).position;
    for (const auto& s : a.sequences[v]) {
      const auto& opt = in.mission->options(in.problem.atoms[s.atom].task, static_cast<int>(v))[s.option];
      if (in.mission->travel_distance(static_cast<int>(v), pos, opt.entry) >
          in.mission->travel_distance(pos, opt.entry) + 50)
        longer = true;
      pos = opt.exit;
    }
  }
  REQUIRE(longer);
  for (const char* backend : {"ipopt", "nlopt"}) {
    for (std::optional<double> w : {std::optional<double>(), std::optional<double>(1e-6)}) {
      INFO(backend << " weight " << (w ? *w : -1));
      auto r = formulation::refine(in.problem, a, refine_options(backend, w));
      REQUIRE(r.ok);
      const auto errs = schedule::verify(in.problem, r.plan);
      for (const auto& e : errs) UNSCOPED_INFO(e);
      CHECK(errs.empty());
      CHECK(check_legs(in.problem, r.plan) > 0);
      CHECK(formulation::plan_energy(in.problem, r.plan) == Approx(r.energy).epsilon(1e-9));
    }
  }
  // Through the planners: exact and milp, refined by either backend; no
  // bound above the max-speed optimum (the same Dubins legs).
  const double fast = max_speed_optimum(in);
  for (const char* method : {"exact", "milp"}) {
    for (const char* backend : {"ipopt", "nlopt"}) {
      for (const char* weight : {"", "0.000001"}) {
        INFO(method << " " << backend << " weight " << weight);
        std::vector<std::pair<std::string, std::string>> extra = {{"refine", backend}};
        if (*weight) extra.emplace_back("energy_weight", weight);
        std::unique_ptr<schedule::Planner> planner;
        if (std::string(method) == "exact")
          planner = std::make_unique<formulation::ExactPlanner>();
        else
          planner = std::make_unique<formulation::MilpPlanner>();
        auto r = planner->solve(in.problem, with(extra), {});
        REQUIRE(r.plan);
        CHECK(r.plan->stats["refine_status"] != "not_applied");
        const auto errs = schedule::verify(in.problem, *r.plan);
        for (const auto& e : errs) UNSCOPED_INFO(e);
        CHECK(errs.empty());
        CHECK(check_legs(in.problem, *r.plan) > 0);
        CHECK(r.plan->lower_bound <= fast * (1 + 1e-9));
      }
    }
  }
}

namespace {

// What a refined plan's certificate must say, whatever the instance.
void check_certificate(const testing::Instance& in, const schedule::SolveResult& r, double fast_optimum) {
  REQUIRE(r.plan);
  const auto& plan = *r.plan;
  const double tol = 1e-9 * std::max(1.0, plan.cost);
  CHECK(plan.lower_bound <= plan.cost + tol);
  // No bound above the optimum of the relaxation every refined plan lives in.
  CHECK(plan.lower_bound <= fast_optimum * (1 + 1e-9));
  // optimal only when the bound meets the cost, and then the status says so.
  CHECK(plan.optimal() == (plan.status == Status::Optimal));
  if (plan.optimal()) CHECK(plan.lower_bound >= plan.cost - tol);
  if (plan.lower_bound < plan.cost - 1e-6 * plan.cost) CHECK_FALSE(plan.optimal());
  CHECK(r.lower_bound == plan.lower_bound);
  // The stages apart: the assignment's nominal certificate, the refinement's.
  const auto& st = plan.stats;
  REQUIRE(st.contains("assignment"));
  CHECK(st["assignment"].contains("status"));
  CHECK(st["assignment"].contains("lower_bound"));
  CHECK(st["assignment"].contains("proved_by"));
  REQUIRE(st["refine"].is_object());
  CHECK(st["refine"].contains("backend"));
  CHECK(st["refine"].contains("minimized"));
  CHECK(st["refine"].contains("global"));
  const std::string by = st["lower_bound_by"];
  if (by == "none") {
    CHECK_FALSE(std::isfinite(plan.lower_bound));
    CHECK_FALSE(st.contains("gap"));
  } else {
    CHECK(st["gap"].get<double>() == Approx((plan.cost - plan.lower_bound) / plan.cost).margin(1e-12));
  }
  CHECK(schedule::verify(in.problem, plan).empty());
}

}  // namespace

TEST_CASE("after --refine, forest fire's certificate is the max-speed bound, not a zero gap") {
  auto in = testing::instance_from_scenario(testing::load("scenarios/paper/forest-fire.json"),
                                            mission::CostKind::Cumulative);
  const double fast = max_speed_optimum(in);
  for (const char* backend : {"ipopt", "nlopt"}) {
    for (const char* weight : {"", "0.001"}) {
      INFO(backend << " weight " << weight);
      std::vector<std::pair<std::string, std::string>> extra = {{"refine", backend}};
      if (*weight) extra.emplace_back("energy_weight", weight);
      auto r = formulation::ExactPlanner().solve(in.problem, with(extra), {});
      check_certificate(in, r, fast);
      const auto& plan = *r.plan;
      // The nominal stage proved its optimum; that is not the refined plan's.
      CHECK(plan.stats["assignment"]["status"] == "optimal");
      CHECK(plan.stats["assignment"]["lower_bound"].get<double>() > plan.cost);
      // The tree search proves the max-speed optimum.
      CHECK(plan.stats["lower_bound_by"] == "max_speed_search");
      CHECK(plan.lower_bound == Approx(fast).epsilon(1e-9));
      if (!*weight) {
        // Minimizing energy flies slower than max speed: no proof.
        CHECK(plan.lower_bound < plan.cost * 0.99);
        CHECK_FALSE(plan.optimal());
        CHECK(plan.status == Status::Feasible);
        CHECK(plan.stats["proved_by"] == "none");
        CHECK(plan.stats["gap"].get<double>() > 0.01);
      } else {
        // A second is worth 1000 J: every leg at max speed, the same
        // assignment as the max-speed optimum, so the bound proves the plan.
        CHECK(plan.cost == Approx(fast).epsilon(1e-7));
        CHECK(plan.optimal());
        CHECK(plan.stats["proved_by"] == "max_speed_search");
      }
      // The refinement's own optimum is certified global for the assignment.
      const auto& ref = plan.stats["refine"];
      CHECK(ref["minimized"] == (*weight ? "time + energy_weight * energy" : "energy"));
      CHECK(ref["status"] == "optimal");
      CHECK(ref["global"] == true);
      CHECK(ref["dual_gap"].get<double>() <= 1e-6);
      CHECK(ref["dual_bound"].get<double>() <= ref["objective"].get<double>() * (1 + 1e-6));
      if (std::string(backend) == "ipopt") {
        REQUIRE(ref.contains("kkt"));
        CHECK(ref["kkt"]["overall_error"].get<double>() < 1e-6);
      }
    }
  }
}

TEST_CASE("after --refine, bounds and optimal are true on small instances (exact and milp)") {
  int proved = 0, open = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto s = mission::parse_scenario_json(testing::random_scenario_json(seed, 2 + seed % 2, 3 + seed % 2, cost));
      // Speed ranges on some vehicles only: a vehicle without one keeps its time.
      for (std::size_t v = 0; v < s.vehicles.size(); ++v)
        if ((seed + v) % 3 != 0) {
          s.vehicles[v].min_speed = s.vehicles[v].speed * 0.7;
          s.vehicles[v].max_speed = s.vehicles[v].speed * 1.4;
        }
      std::optional<testing::Instance> in;
      try {
        in = testing::instance_from_scenario(s, cost);
      } catch (const std::exception&) {
        continue;
      }
      if (!(schedule::enumerate_candidates(in->problem) <= 2e4)) continue;
      auto ref = schedule::EnumeratePlanner().solve(in->problem, {}, {});
      if (ref.status != Status::Optimal) continue;
      const double fast = max_speed_optimum(*in);
      for (const char* method : {"exact", "milp"}) {
        INFO("seed " << seed << " " << mission::to_string(cost) << " " << method);
        std::unique_ptr<schedule::Planner> planner;
        if (std::string(method) == "exact")
          planner = std::make_unique<formulation::ExactPlanner>();
        else
          planner = std::make_unique<formulation::MilpPlanner>();
        std::vector<std::pair<std::string, std::string>> extra = {{"refine", seed % 2 ? "nlopt" : "ipopt"}};
        if (seed % 3 == 0) extra.emplace_back("energy_weight", "0.0001");
        auto r = planner->solve(in->problem, with(extra), {});
        check_certificate(*in, r, fast);
        // The search proves the max-speed optimum on instances this small.
        CHECK(r.plan->lower_bound == Approx(fast).epsilon(1e-9));
        CHECK(r.plan->optimal() == (r.plan->cost <= fast * (1 + 1e-9)));
        (r.plan->optimal() ? proved : open) += 1;
      }
    }
  }
  CHECK(open > 0);
  CHECK(proved + open >= 20);
}

TEST_CASE("with no vehicle able to fly faster, the nominal proof still stands after --refine") {
  auto s = testing::load("scenarios/paper/forest-fire.json");
  for (auto& v : s.vehicles) v.max_speed = v.speed;  // slower allowed, never faster
  auto in = testing::instance_from_scenario(s, mission::CostKind::Cumulative);
  auto r = formulation::ExactPlanner().solve(in.problem, with({{"refine", "ipopt"}}), {});
  check_certificate(in, r, max_speed_optimum(in));
  CHECK(r.plan->stats["lower_bound_by"] == "nominal");
  CHECK(r.plan->optimal());
  CHECK(r.plan->stats["proved_by"] == "bnb");
}

TEST_CASE("the refinement is convex: every starting point gives the same optimum") {
  auto in = testing::instance_from_scenario(testing::load("scenarios/paper/forest-fire.json"),
                                            mission::CostKind::Cumulative);
  const auto a = optimal_assignment(in.problem);
  for (std::optional<double> w : {std::optional<double>(), std::optional<double>(0.002)}) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      in.problem.cost = cost;
      INFO(mission::to_string(cost) << " weight " << (w ? *w : -1));
      std::vector<double> found;
      for (const char* backend : {"ipopt", "nlopt"}) {
        for (std::optional<double> f : {std::optional<double>(), std::optional<double>(0.0), std::optional<double>(0.3),
                                        std::optional<double>(1.0)}) {
          INFO(backend << " start " << (f ? *f : -1));
          auto o = refine_options(backend, w);
          o.start_fraction = f;
          auto r = formulation::refine(in.problem, a, o);
          REQUIRE(r.ok);
          CHECK(r.converged);
          INFO(r.plan.stats["refine"].dump());
          CHECK(r.global);
          REQUIRE(r.dual_bound);
          CHECK(*r.dual_bound <= r.objective * (1 + 1e-6));
          CHECK(r.plan.stats["refine"]["global"] == true);
          CHECK(schedule::verify(in.problem, r.plan).empty());
          found.push_back(r.objective);
        }
      }
      for (double f : found) CHECK(rel(f, found.front()) < 1e-6);
    }
  }
}

TEST_CASE("a refinement cut short is not certified global") {
  auto in = testing::instance_from_scenario(testing::load("scenarios/paper/forest-fire.json"),
                                            mission::CostKind::Cumulative);
  const auto a = optimal_assignment(in.problem);
  for (const char* backend : {"ipopt", "nlopt"}) {
    INFO(backend);
    auto o = refine_options(backend);
    o.stop_requested = [] { return true; };
    auto r = formulation::refine(in.problem, a, o);
    CHECK_FALSE(r.global);
    CHECK(r.plan.stats["refine"]["global"] == false);
    CHECK(schedule::verify(in.problem, r.plan).empty());
  }
}
