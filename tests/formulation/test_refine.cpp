// The loiter-and-speed NLP: fixed speeds reproduce earliest timing, Ipopt
// and NLopt agree, speed ranges save loiter and energy at no cost in time,
// and a near-zero energy weight buys the max-speed time objective.
#include <catch2/catch.hpp>

#include <cmath>

#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/scenarios.hpp"
#include "spaplan/formulation/refine.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"
#include "formulation_util.hpp"

using namespace spaplan;
using formulation::refine;
using formulation::RefineOptions;

using spaplan::testing::optimal_assignment;
using spaplan::testing::rel;
using spaplan::testing::refine_options;

namespace {

mission::Scenario with_speeds(mission::Scenario s, const char* how) {
  for (auto& v : s.vehicles) {
    const double lo = v.min_speed > 0 ? v.min_speed : v.speed;
    const double hi = v.max_speed > 0 ? v.max_speed : v.speed;
    if (std::string(how) == "fixed") {
      v.min_speed = v.max_speed = v.speed;
    } else if (std::string(how) == "max") {
      // Flying everything at max speed (what the weighted refinement may buy).
      v.speed = hi;
      v.min_speed = lo;
      v.max_speed = hi;
    }
  }
  return s;
}

const char* kScenarios[] = {"scenarios/paper/forest-fire.json", "scenarios/paper/example-3-2-sync.json",
                            "scenarios/paper/example-3-2.json"};

}  // namespace

TEST_CASE("refine: the power model and the loiter speed") {
  mission::Vehicle v;
  v.speed = 20;
  v.min_speed = 10;
  v.max_speed = 40;
  // Defaults a = 0.01, b = 4000: argmin P = (4000 / 0.03)^(1/4) = 19.11 m/s.
  const double vl = formulation::loiter_speed(v);
  CHECK(vl == Approx(std::pow(4000 / 0.03, 0.25)));
  CHECK(formulation::power(v, vl) < formulation::power(v, vl * 1.01));
  CHECK(formulation::power(v, vl) < formulation::power(v, vl * 0.99));
  CHECK(formulation::leg_energy(v, 1000, 20) == Approx(1000 * (0.01 * 400 + 4000.0 / 400)));
  v.min_speed = 25;
  CHECK(formulation::loiter_speed(v) == 25);  // clamped to the range
}

TEST_CASE("refine: the NLP's derivatives are exact") {
  for (const char* path : kScenarios) {
    auto in = testing::instance_from_scenario(testing::load(path), mission::CostKind::Cumulative);
    const auto a = optimal_assignment(in.problem);
    for (std::optional<double> w : {std::optional<double>(), std::optional<double>(0.01)}) {
      for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
        in.problem.cost = cost;
        INFO(path << " weight " << (w ? *w : -1) << " " << mission::to_string(cost));
        auto e = formulation::testing::refine_derivative_errors(in.problem, a, refine_options("ipopt", w));
        CHECK(e.speed_variables > 0);
        CHECK(e.gradient < 1e-6);
        CHECK(e.jacobian < 1e-6);
        CHECK(e.hessian < 1e-5);
      }
    }
  }
}

TEST_CASE("refine: with min_speed = max_speed = speed the cost is earliest timing's") {
  for (const char* path : kScenarios) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto in = testing::instance_from_scenario(with_speeds(testing::load(path), "fixed"), cost);
      const auto a = optimal_assignment(in.problem);
      const auto nominal = schedule::earliest_timing(in.problem, a);
      for (const char* backend : {"ipopt", "nlopt"}) {
        for (std::optional<double> w : {std::optional<double>(), std::optional<double>(0.001)}) {
          INFO(path << " " << mission::to_string(cost) << " " << backend << " weight " << (w ? *w : -1));
          auto r = refine(in.problem, a, refine_options(backend, w));
          CHECK(r.ok);
          CHECK(rel(r.cost, nominal.cost) < 1e-6);
          CHECK(r.loiter == Approx(r.loiter_nominal).epsilon(1e-6).margin(1e-6));
          CHECK(schedule::verify(in.problem, r.plan).empty());
        }
      }
    }
  }
}

TEST_CASE("refine: Ipopt and NLopt agree on the optimum") {
  for (const char* path : kScenarios) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto in = testing::instance_from_scenario(testing::load(path), cost);
      const auto a = optimal_assignment(in.problem);
      for (std::optional<double> w : {std::optional<double>(), std::optional<double>(0.002)}) {
        INFO(path << " " << mission::to_string(cost) << " weight " << (w ? *w : -1));
        auto ip = refine(in.problem, a, refine_options("ipopt", w));
        auto nl = refine(in.problem, a, refine_options("nlopt", w));
        REQUIRE(ip.ok);
        REQUIRE(nl.ok);
        if (!w) {
          CHECK(rel(nl.energy, ip.energy) < 1e-4);
        } else {
          CHECK(rel(nl.cost + *w * nl.energy, ip.cost + *w * ip.energy) < 1e-4);
        }
        CHECK(schedule::verify(in.problem, ip.plan).empty());
        CHECK(schedule::verify(in.problem, nl.plan).empty());
      }
    }
  }
}

TEST_CASE("refine: speed ranges cut loiter and energy without costing time (forest fire)") {
  auto in = testing::instance_from_scenario(testing::load("scenarios/paper/forest-fire.json"),
                                            mission::CostKind::Cumulative);
  const auto a = optimal_assignment(in.problem);
  const auto nominal = schedule::earliest_timing(in.problem, a);
  for (const char* backend : {"ipopt", "nlopt"}) {
    INFO(backend);
    auto r = refine(in.problem, a, refine_options(backend));
    REQUIRE(r.ok);
    CHECK(r.cost <= nominal.cost * (1 + 1e-7));
    CHECK(r.loiter < r.loiter_nominal - 1);
    CHECK(r.energy < r.energy_nominal * 0.99);
    CHECK(r.plan.stats["energy"].get<double>() == Approx(r.energy));
    CHECK(r.plan.stats["energy_nominal"].get<double>() == Approx(r.energy_nominal));
    CHECK(formulation::plan_energy(in.problem, r.plan) == Approx(r.energy).epsilon(1e-9));
    // Arrive times reflect the chosen speeds; every leg within the range.
    const auto& speeds = r.plan.stats["leg_speeds"];
    for (int v = 0; v < in.mission->vehicle_count(); ++v) {
      const auto& veh = in.mission->vehicle(v);
      const auto& list = speeds[veh.id];
      REQUIRE(list.size() == a.sequences[v].size());
      for (const auto& s : list) {
        if (s.is_null()) continue;
        CHECK(s.get<double>() >= veh.min_speed - 1e-9);
        CHECK(s.get<double>() <= veh.max_speed + 1e-9);
      }
    }
    // The default power model's best range speed, (b / a)^(1/4) = 25.1 m/s,
    // is above these nominal speeds: the refinement flies faster and waits
    // less (see the next test for a vehicle that slows down).
    bool changed = false;
    for (std::size_t v = 0; v < r.leg_speeds.size(); ++v)
      for (double s : r.leg_speeds[v])
        if (!std::isnan(s) && std::abs(s - in.mission->vehicle(static_cast<int>(v)).speed) > 0.1) changed = true;
    CHECK(changed);
    const auto errs = schedule::verify(in.problem, r.plan);
    for (const auto& e : errs) UNSCOPED_INFO(e);
    CHECK(errs.empty());
  }
}

TEST_CASE("refine: a vehicle slows down to its loiter speed instead of circling") {
  // v1 (nominal 30 m/s) reaches B in 20 s but must wait for v2's A, which
  // ends at 200 s. With free time on the leg the best speed is the one it
  // would loiter at, argmin P = 19.11 m/s: flying slower costs more per
  // metre, faster means circling at that same power.
  const char* json = R"({"name": "slow", "spec": "A@v2 S B@v1",
    "vehicles": [{"id": "v1", "position": [0, 0], "speed": 30, "min_speed": 12, "max_speed": 30},
                 {"id": "v2", "position": [5000, 0], "speed": 25, "min_speed": 25, "max_speed": 25}],
    "tasks": [{"id": "A", "position": [5000, 4000], "duration": 40},
              {"id": "B", "position": [600, 0], "duration": 10}]})";
  auto in = testing::instance_from_json(json, mission::CostKind::Cumulative);
  const auto a = optimal_assignment(in.problem);
  for (const char* backend : {"ipopt", "nlopt"}) {
    INFO(backend);
    auto r = refine(in.problem, a, refine_options(backend));
    REQUIRE(r.ok);
    const auto& v1 = in.mission->vehicle(0);
    REQUIRE(r.leg_speeds[0].size() == 1);
    CHECK(r.leg_speeds[0][0] == Approx(formulation::loiter_speed(v1)).epsilon(1e-4));
    CHECK(r.loiter < r.loiter_nominal - 5);
    CHECK(r.energy < r.energy_nominal);
    CHECK(rel(r.cost, r.cost_nominal) < 1e-7);
    CHECK(schedule::verify(in.problem, r.plan).empty());
  }
}

TEST_CASE("refine: windows and ~ hold in the refined plan") {
  // The UxAS examples with `~` and an absolute window, and a hand-made
  // mission whose window makes v1 wait: it slows down instead.
  const char* json = R"js({"name": "window", "spec": "A@v1 _[200,400] || (B@v2 ~ C@v2 -[0,500])",
    "vehicles": [{"id": "v1", "position": [0, 0], "speed": 25, "min_speed": 12, "max_speed": 30},
                 {"id": "v2", "position": [3000, 0], "speed": 20, "min_speed": 15, "max_speed": 30}],
    "tasks": [{"id": "A", "position": [1500, 0], "duration": 30},
              {"id": "B", "position": [3000, 1000], "duration": 20},
              {"id": "C", "position": [3000, 3000], "duration": 20}]})js";
  std::vector<testing::Instance> cases;
  for (const char* path : {"scenarios/uxas/temporal-test-3", "scenarios/uxas/temporal-test-4"})
    cases.push_back(testing::instance_from_scenario(testing::load(path), mission::CostKind::Cumulative));
  cases.push_back(testing::instance_from_json(json, mission::CostKind::Cumulative));
  for (auto& in : cases) {
    REQUIRE(in.problem.timed);
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      in.problem.cost = cost;
      const auto a = optimal_assignment(in.problem);
      const auto nominal = schedule::earliest_timing(in.problem, a);
      for (std::optional<double> w : {std::optional<double>(), std::optional<double>(0.002)}) {
        INFO(in.name << " " << mission::to_string(cost) << " weight " << (w ? *w : -1));
        auto ip = refine(in.problem, a, refine_options("ipopt", w));
        auto nl = refine(in.problem, a, refine_options("nlopt", w));
        REQUIRE(ip.ok);
        REQUIRE(nl.ok);
        for (auto* r : {&ip, &nl}) {
          // What each mode minimizes never gets worse than the nominal plan.
          if (!w) {
            CHECK(r->cost <= nominal.cost * (1 + 1e-7));
            CHECK(r->energy <= r->energy_nominal * (1 + 1e-7));
          } else {
            CHECK(r->cost + *w * r->energy <= (nominal.cost + *w * r->energy_nominal) * (1 + 1e-7));
          }
          const auto errs = schedule::verify(in.problem, r->plan);
          for (const auto& e : errs) UNSCOPED_INFO(e);
          CHECK(errs.empty());
        }
        if (!w)
          CHECK(rel(nl.energy, ip.energy) < 1e-4);
        else
          CHECK(rel(nl.cost + *w * nl.energy, ip.cost + *w * ip.energy) < 1e-4);
      }
    }
  }
  // The window holds v1 back: it flies slower and loiters less.
  auto& in = cases.back();
  in.problem.cost = mission::CostKind::Cumulative;
  const auto a = optimal_assignment(in.problem);
  auto r = refine(in.problem, a, refine_options("ipopt"));
  REQUIRE(r.ok);
  CHECK(r.loiter < r.loiter_nominal - 1);
  CHECK(r.energy < r.energy_nominal);
  REQUIRE(r.leg_speeds[0].size() == 1);
  CHECK(r.leg_speeds[0][0] < in.mission->vehicle(0).speed);
  CHECK(r.plan.vehicles[0].schedule[0].start >= 200 - 1e-9);
}

TEST_CASE("refine: with fixed speeds, windows and ~ keep earliest timing's cost") {
  for (const char* path : {"scenarios/uxas/temporal-test-3", "scenarios/uxas/temporal-test-4"}) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto in = testing::instance_from_scenario(with_speeds(testing::load(path), "fixed"), cost);
      const auto a = optimal_assignment(in.problem);
      const auto nominal = schedule::earliest_timing(in.problem, a);
      for (const char* backend : {"ipopt", "nlopt"}) {
        INFO(path << " " << mission::to_string(cost) << " " << backend);
        auto r = refine(in.problem, a, refine_options(backend));
        CHECK(r.ok);
        CHECK(rel(r.cost, nominal.cost) < 1e-6);
        CHECK(schedule::verify(in.problem, r.plan).empty());
      }
    }
  }
}

TEST_CASE("refine: a near-zero energy weight flies the critical legs at max speed") {
  for (const char* path : kScenarios) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      auto in = testing::instance_from_scenario(testing::load(path), cost);
      auto fast = testing::instance_from_scenario(with_speeds(testing::load(path), "max"), cost);
      const auto a = optimal_assignment(in.problem);
      const auto at_max = schedule::earliest_timing(fast.problem, a);
      const auto nominal = schedule::earliest_timing(in.problem, a);
      REQUIRE(at_max.feasible);
      for (const char* backend : {"ipopt", "nlopt"}) {
        INFO(path << " " << mission::to_string(cost) << " " << backend);
        auto r = refine(in.problem, a, refine_options(backend, 1e-6));
        REQUIRE(r.ok);
        CHECK(r.cost < nominal.cost);
        CHECK(rel(r.cost, at_max.cost) < 1e-6);
        CHECK(schedule::verify(in.problem, r.plan).empty());
      }
    }
  }
}

TEST_CASE("refine: the options from SolveOptions::values") {
  schedule::SolveOptions o;
  const auto specs = formulation::refine_option_specs();
  // The options as text, read by their declarations (as from a command line).
  auto set = [&](std::vector<std::pair<std::string, std::string>> kv) {
    o.values = {};
    std::string err;
    for (const auto& [k, v] : kv) err += schedule::set_from_text(o.values, specs, k, v);
    return err;
  };
  CHECK_FALSE(formulation::refine_request(o).options);
  set({{"refine", "nlopt"}});
  auto r = formulation::refine_request(o);
  REQUIRE(r.options);
  CHECK(r.options->backend == "nlopt");
  CHECK_FALSE(r.options->energy_weight);
  set({{"energy_weight", "0.5"}});
  r = formulation::refine_request(o);
  REQUIRE(r.options);
  CHECK(r.options->backend == "ipopt");
  CHECK(*r.options->energy_weight == 0.5);
  set({{"refine", "none"}});
  CHECK_FALSE(formulation::refine_request(o).options);
  CHECK(formulation::refine_request(o).error.empty());
  set({{"refine", "none"}, {"energy_weight", "1"}});
  CHECK_FALSE(formulation::refine_request(o).error.empty());
  // Words outside the declared ones are refused where they are read, and by
  // refine_request when set directly.
  CHECK_FALSE(set({{"refine", "snopt"}}).empty());
  o.values.set("refine", std::string("snopt"));
  CHECK_FALSE(formulation::refine_request(o).error.empty());
  CHECK_FALSE(set({{"energy_weight", "-1"}}).empty());
  o.values.set("energy_weight", -1.0);
  CHECK_FALSE(formulation::refine_request(o).error.empty());
  CHECK_FALSE(set({{"energy_weight", "lots"}}).empty());
  CHECK_FALSE(set({{"energy_weight", "nan"}}).empty());
}

TEST_CASE("refine: the same input gives the same plan, bit for bit") {
  auto in = testing::instance_from_scenario(testing::load("scenarios/paper/forest-fire.json"),
                                            mission::CostKind::Cumulative);
  const auto a = optimal_assignment(in.problem);
  for (const char* backend : {"ipopt", "nlopt"}) {
    for (std::optional<double> w : {std::optional<double>(), std::optional<double>(0.002)}) {
      INFO(backend << " weight " << (w ? *w : -1));
      auto r1 = refine(in.problem, a, refine_options(backend, w));
      auto r2 = refine(in.problem, a, refine_options(backend, w));
      REQUIRE(r1.ok);
      REQUIRE(r2.ok);
      for (auto* r : {&r1, &r2}) r->plan.stats.erase("refine_seconds");
      CHECK(schedule::write_plan_json(r1.plan) == schedule::write_plan_json(r2.plan));
      CHECK(r1.energy == r2.energy);
    }
  }
}
