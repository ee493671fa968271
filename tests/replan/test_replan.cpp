// Replanning mid-mission (replan/): the residual problem, stand-ins, lost
// and late vehicles, and the merged plan (past equal, whole plan valid).
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "spaplan/bnb/planners.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/replan/replan.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/spec/parser.hpp"
#include "spaplan/spec/semantics.hpp"

using namespace spaplan;

namespace {

std::string path_of(const std::string& rel) { return std::string(SPAPLAN_SOURCE_DIR) + "/" + rel; }

struct Loaded {
  std::unique_ptr<mission::Mission> m;
  schedule::Problem p;
  schedule::Plan plan;  // a fresh optimal plan (bnb)
};

Loaded load_scenario(mission::Scenario s, std::optional<mission::DotSemantics> dot = std::nullopt) {
  Loaded l;
  l.m = std::make_unique<mission::Mission>(std::move(s));
  l.p = schedule::bind(*l.m, l.m->scenario().objective, dot.value_or(l.m->scenario().dot));
  bnb::BnbPlanner bnb;
  auto r = bnb.solve(l.p, {}, {});
  REQUIRE(r.plan);
  l.plan = *r.plan;
  return l;
}

Loaded load(const std::string& rel, std::optional<mission::DotSemantics> dot = std::nullopt) {
  return load_scenario(mission::read_scenario_file(path_of(rel)), dot);
}

// A paper scenario with another spec.
Loaded load_spec(const std::string& rel, const std::string& spec) {
  mission::Scenario s = mission::read_scenario_file(path_of(rel));
  s.spec = spec;
  return load_scenario(std::move(s));
}

replan::Outcome run(const Loaded& l, double at, const std::string& states_json = "") {
  replan::Request rq;
  rq.at = at;
  if (!states_json.empty()) rq.states = replan::parse_states_json(states_json, "states.json");
  bnb::BnbPlanner bnb;
  return replan::replan(l.p, l.plan, rq, bnb, {}, {});
}

// Every objective that started before T is in the new plan, on the same
// vehicle, with the same record; nothing else in the new plan starts
// before T.
void require_same_past(const schedule::Plan& old, const schedule::Plan& now, double at) {
  REQUIRE(old.vehicles.size() == now.vehicles.size());
  for (std::size_t v = 0; v < old.vehicles.size(); ++v) {
    const auto& a = old.vehicles[v];
    const auto& b = now.vehicles[v];
    REQUIRE(a.id == b.id);
    std::size_t k = 0;
    for (const auto& so : a.schedule) {
      if (!(so.start < at)) continue;
      INFO(a.id << " " << so.task << " atom " << so.atom);
      REQUIRE(k < b.schedule.size());
      CHECK(b.schedule[k].atom == so.atom);
      CHECK(b.schedule[k].task == so.task);
      CHECK(b.schedule[k].option == so.option);
      CHECK(b.schedule[k].arrive == so.arrive);
      CHECK(b.schedule[k].start == so.start);
      CHECK(b.schedule[k].end == so.end);
      CHECK(b.schedule[k].loiter == so.loiter);
      ++k;
    }
    for (; k < b.schedule.size(); ++k) CHECK(b.schedule[k].start >= at);
    // No stand-in shows.
    for (const auto& w : b.waypoints) CHECK((w.task.empty() || w.task.rfind("replan-standin", 0) != 0));
    // The waypoints up to T too.
    for (const auto& w : a.waypoints) {
      if (w.t > at) break;
      bool found = false;
      for (const auto& x : b.waypoints) found = found || (x.x == w.x && x.y == w.y && x.t == w.t && x.kind == w.kind);
      CHECK(found);
    }
  }
}

const schedule::ScheduledObjective* find_atom(const schedule::Plan& plan, int atom, std::string* vehicle = nullptr) {
  for (const auto& vp : plan.vehicles)
    for (const auto& so : vp.schedule)
      if (so.atom == atom) {
        if (vehicle) *vehicle = vp.id;
        return &so;
      }
  return nullptr;
}

}  // namespace

TEST_CASE("states files: format and located errors", "[replan][states]") {
  auto s = replan::parse_states_json(
      R"({"vehicles": [{"id": "v1", "position": [10, 20], "time": 30, "heading": 90}, {"id": "v2", "lost": true}]})",
      "s.json");
  REQUIRE(s.vehicles.size() == 2);
  CHECK(s.vehicles[0].position == mission::Point{10, 20});
  CHECK(*s.vehicles[0].time == 30);
  CHECK(*s.vehicles[0].heading == 90);
  CHECK(s.vehicles[1].lost);
  auto message = [](const std::string& text) {
    try {
      replan::parse_states_json(text, "s.json");
    } catch (const mission::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(message("{\"vehicles\": [").rfind("s.json:1:15: invalid JSON", 0) == 0);
  CHECK(message("[]") == "s.json: expected a JSON object (vehicle states), got an array");
  CHECK(message(R"({"vehicles": [{"id": "v1", "postion": [1, 2]}]})")
            .rfind("s.json: vehicles[0].postion: unknown key (did you mean \"position\"?)", 0) == 0);
  CHECK(message(R"({"vehicles": [{"id": "v1", "lost": 1}]})") ==
        "s.json: vehicles[0].lost: expected true or false, got 1");
  CHECK(message(R"({"vehicles": [{"id": "v1", "time": -1}]})") ==
        "s.json: vehicles[0].time: expected a non-negative finite number, got -1");
  CHECK(message(R"({"vehicles": [{"id": "v1", "lost": true}, {"id": "v1", "time": 3}]})") ==
        "s.json: vehicles[1].id: duplicate id \"v1\" (also vehicles[0].id)");
  CHECK(message(R"({"vehicles": [{"id": "v1"}]})").rfind("s.json: vehicles[0]: expected \"position\"", 0) == 0);
  CHECK(message(R"({"vehicles": [{"position": [1, 2]}]})") == "s.json: vehicles[0].id: missing required field");
}

TEST_CASE("a vehicle lost mid-mission: its objectives go to the others", "[replan][lost]") {
  Loaded l = load("tests/replan/data/forest-fire-reserve.json");
  // v1 has not started its water run at T = 120 (it would at 130.2); the
  // others are fetching water.
  const double at = 120;
  auto out = run(l, at, R"({"vehicles": [{"id": "v1", "lost": true}]})");
  REQUIRE(out.plan);
  const schedule::Plan& plan = *out.plan;
  CHECK(schedule::verify(l.p, plan).empty());
  require_same_past(l.plan, plan, at);
  // v1 flies nothing; the reserve v5 drops on v1's part of the front.
  CHECK(plan.vehicles[0].schedule.empty());
  std::string who;
  REQUIRE(find_atom(plan, 8, &who));  // D1
  CHECK(who == "v5");
  // Four water runs, then the four drops at one instant.
  int runs = 0;
  for (int a = 0; a < 8; ++a) runs += find_atom(plan, a) != nullptr;
  CHECK(runs == 4);
  const double sync = find_atom(plan, 8)->start;
  for (int a = 9; a < 12; ++a) CHECK(find_atom(plan, a)->start == Approx(sync));
  CHECK(plan.stats["replan"]["lost"] == nlohmann::json::array({"v1"}));
}

TEST_CASE("a lost vehicle that the spec names: infeasible, naming the objectives", "[replan][lost]") {
  Loaded l = load("scenarios/paper/forest-fire.json");
  auto out = run(l, 150, R"({"vehicles": [{"id": "v1", "lost": true}]})");
  CHECK_FALSE(out.plan);
  CHECK(out.status == schedule::Status::Infeasible);
  CHECK(out.message ==
        "the rest of the mission after T = 150 cannot be flown without v1: D1@v1 (atom 8) needs v1, which is lost");
  // Once the drops have started there is nothing left for it to do.
  auto late = run(l, 360, R"({"vehicles": [{"id": "v1", "lost": true}]})");
  REQUIRE(late.plan);
  CHECK(late.unchanged);
  CHECK(schedule::write_plan_json(*late.plan) == schedule::write_plan_json(l.plan));
}

TEST_CASE("a late vehicle moves the synchronized start", "[replan][late]") {
  Loaded l = load("scenarios/paper/example-3-2-sync.json");
  const double old_sync = find_atom(l.plan, 3)->start;  // C@v1
  for (double at : {100.0, 160.0}) {                    // A under way / A and B done (a pending synchronized start)
    INFO("T = " << at);
    auto out = run(l, at, R"({"vehicles": [{"id": "v3", "time": 400}]})");
    REQUIRE(out.plan);
    const schedule::Plan& plan = *out.plan;
    CHECK(schedule::verify(l.p, plan).empty());
    require_same_past(l.plan, plan, at);
    const double sync = find_atom(plan, 3)->start;
    CHECK(sync > old_sync + 100);
    CHECK(sync >= 400);
    CHECK(find_atom(plan, 4)->start == Approx(sync));
    CHECK(find_atom(plan, 5)->start == Approx(sync));
    CHECK(plan.cost > l.plan.cost);
  }
}

TEST_CASE("a vehicle reported elsewhere flies from there", "[replan][state]") {
  Loaded l = load("scenarios/paper/example-3-2-sync.json");
  // v1 (idle until C) is reported back at its start at T = 100.
  auto out = run(l, 100, R"({"vehicles": [{"id": "v1", "position": [0, 0]}]})");
  REQUIRE(out.plan);
  CHECK(schedule::verify(l.p, *out.plan).empty());
  const auto& w = out.plan->vehicles[0].waypoints;
  bool there = false;
  for (const auto& x : w) there = there || (x.x == 0 && x.y == 0 && x.t == 100);
  CHECK(there);
}

TEST_CASE("replanning at T = 0 is a fresh solve; after the end it changes nothing", "[replan]") {
  for (const char* rel : {"scenarios/paper/forest-fire.json", "scenarios/paper/example-3-2-sync.json",
                          "scenarios/paper/example-3-2.json", "tests/replan/data/forest-fire-reserve.json"}) {
    INFO(rel);
    Loaded l = load(rel);
    auto zero = run(l, 0);
    REQUIRE(zero.plan);
    schedule::Plan a = *zero.plan, b = l.plan;
    a.stats = b.stats = nlohmann::json::object();
    CHECK(schedule::write_plan_json(a) == schedule::write_plan_json(b));
    auto end = run(l, 1e6);
    REQUIRE(end.plan);
    CHECK(end.unchanged);
    CHECK(schedule::write_plan_json(*end.plan) == schedule::write_plan_json(l.plan));
  }
}

TEST_CASE("every replan time of a plan gives a valid plan with the same past", "[replan]") {
  for (const char* rel : {"scenarios/paper/forest-fire.json", "scenarios/paper/example-3-2-sync.json",
                          "scenarios/paper/example-3-2.json", "scenarios/generated/mixed-v3-t4-s1.json",
                          "scenarios/generated/sync-v3-t4-s1.json", "scenarios/generated/chain-v3-t5-s1.json"}) {
    Loaded l = load(rel);
    // Every start and end, and just before and after.
    std::vector<double> times;
    for (const auto& vp : l.plan.vehicles)
      for (const auto& so : vp.schedule)
        for (double t : {so.start, so.end}) {
          times.push_back(t);
          times.push_back(t - 0.5);
          times.push_back(t + 0.5);
        }
    for (double at : times) {
      if (at < 0) continue;
      INFO(rel << " T = " << at);
      auto out = run(l, at);
      REQUIRE(out.plan);
      const auto errs = schedule::verify(l.p, *out.plan);
      CHECK(errs.empty());
      for (const auto& e : errs) UNSCOPED_INFO(e);
      require_same_past(l.plan, *out.plan, at);
      // Nothing has changed, so the rest of the old (optimal) plan is still
      // optimal: the replan costs the same (the anchors of residual.cpp
      // make the residual cost the whole plan's, plus constants).
      CHECK(out.plan->cost == Approx(l.plan.cost).epsilon(1e-9));
    }
  }
}

TEST_CASE("assignment semantics: the past need not be a trace", "[replan][dot]") {
  for (const char* rel : {"scenarios/paper/example-3-2.json", "scenarios/generated/chain-v3-t5-s1.json",
                          "scenarios/generated/mixed-v3-t5-s1.json"}) {
    Loaded l = load(rel, mission::DotSemantics::Assignment);
    for (const auto& vp : l.plan.vehicles)
      for (const auto& so : vp.schedule)
        for (double at : {so.start + 0.5, so.end}) {
          INFO(rel << " T = " << at);
          auto out = run(l, at);
          REQUIRE(out.plan);
          CHECK(out.plan->dot == mission::DotSemantics::Assignment);
          CHECK(schedule::verify(l.p, *out.plan).empty());
          require_same_past(l.plan, *out.plan, at);
        }
  }
}

TEST_CASE("replan: assignment order kept by the past", "[replan][dot]") {
  // (a || b) . c: v1 flies c first (done at 1 s) while v2 flies a and b,
  // which the global sequence puts before c. At T = 2 the rest, a || b,
  // would best give a to v1 (10 m away), after its c: no global sequence
  // allows that, so replan must not write it.
  mission::Scenario s = mission::parse_scenario_json(R"({"name": "dot-past",
    "vehicles": [{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [0, 1000], "speed": 10}],
    "tasks": [{"id": "a", "position": [20, 0]}, {"id": "b", "position": [0, 1100]}, {"id": "c", "position": [10, 0]}],
    "spec": "(a || b) . c", "objective": "minmax", "dot": "assignment"})");
  Loaded l;
  l.m = std::make_unique<mission::Mission>(std::move(s));
  l.p = schedule::bind(*l.m, mission::CostKind::Minmax, mission::DotSemantics::Assignment);
  const schedule::Assignment asg{{{{2, 0}}, {{0, 0}, {1, 0}}}};
  const auto t = schedule::earliest_timing(l.p, asg);
  REQUIRE(t.feasible);
  l.plan = schedule::make_plan(l.p, asg, t);
  REQUIRE(schedule::verify(l.p, l.plan).empty());
  auto out = run(l, 2.0);
  CHECK_FALSE(out.plan);
  CHECK(out.status == schedule::Status::Unknown);
  CHECK_FALSE(out.internal);
  CHECK_THAT(out.message, Catch::Contains("assignment order"));
  // Where the rest keeps the order anyway, the plan stands: at T = 0.5
  // nothing has finished yet.
  auto early = run(l, 0.5);
  REQUIRE(early.plan);
  CHECK(schedule::verify(l.p, *early.plan).empty());
}

TEST_CASE("windows hold after a replan; a late vehicle can break them", "[replan][windows]") {
  // B must end within 300 s of A's end; C (after B) ends by 700 s.
  Loaded l = load_spec("scenarios/paper/example-3-2-sync.json",
                       "(A@v1 + A@v2) . B@v3 -[0,300] . (C@v1 + C@v2 + C@v3) _[0,700]");
  for (double at : {50.0, 100.0, 160.0, 200.0}) {
    INFO("T = " << at);
    auto out = run(l, at);
    REQUIRE(out.plan);
    CHECK(schedule::verify(l.p, *out.plan).empty());
    require_same_past(l.plan, *out.plan, at);
  }
  // A ends at 150.1: B must end by 450.1, but v3 is ready only at 800.
  auto late = run(l, 100, R"({"vehicles": [{"id": "v3", "time": 800}]})");
  CHECK_FALSE(late.plan);
  CHECK(late.status == schedule::Status::Infeasible);
  CHECK_THAT(late.message, Catch::StartsWith("after T = 100: ") && Catch::Contains("a time window cannot be met") &&
                               Catch::Contains("B@v3 (atom 2) must end by 450.1"));
}

TEST_CASE("a vehicle lost during an objective keeps it; the others carry on", "[replan][lost]") {
  Loaded l = load("tests/replan/data/forest-fire-reserve.json");
  // At 150 v1 is fetching water (130.2 to 175.2).
  auto out = run(l, 150, R"({"vehicles": [{"id": "v1", "lost": true}]})");
  REQUIRE(out.plan);
  CHECK(schedule::verify(l.p, *out.plan).empty());
  require_same_past(l.plan, *out.plan, 150);
  REQUIRE(out.plan->vehicles[0].schedule.size() == 1);
  std::string who;
  REQUIRE(find_atom(*out.plan, 8, &who));
  CHECK(who == "v5");
  REQUIRE(out.notes.size() == 1);
  CHECK(out.notes[0] ==
        "v1 is lost during W1 (atom 6, started at 130.162): the plan keeps it, since it started before T");
}

TEST_CASE("a lost vehicle's `+` branches are dropped", "[replan][lost]") {
  Loaded l = load("scenarios/paper/example-3-2.json");  // ((A@v1 + A@v2) || B@v3) . (C@v1 + C@v2 + C@v3)
  auto out = run(l, 0, R"({"vehicles": [{"id": "v2", "lost": true}]})");
  REQUIRE(out.plan);
  CHECK(schedule::verify(l.p, *out.plan).empty());
  CHECK(out.plan->vehicles[1].schedule.empty());
  std::string who;
  REQUIRE(find_atom(*out.plan, 0, &who));  // A@v1
  CHECK(who == "v1");
  REQUIRE(out.notes.size() == 2);
  CHECK(out.notes[0] == "the `+` choice at 1:3: a branch is dropped: A@v2 (atom 1) needs v2, which is lost");
  CHECK(out.notes[1] == "the `+` choice at 1:28: a branch is dropped: C@v2 (atom 4) needs v2, which is lost");
}

TEST_CASE("an early vehicle starts from where it is", "[replan][state]") {
  Loaded l = load("scenarios/paper/example-3-2-sync.json");
  // v3 ends B at 95.4 and is planned to reach C at 195.4; it reports being
  // there already at 170 (it flew faster than its nominal speed).
  auto out = run(l, 170, R"({"vehicles": [{"id": "v3", "position": [2500, 2500]}]})");
  REQUIRE(out.plan);
  CHECK(schedule::verify(l.p, *out.plan).empty());
  require_same_past(l.plan, *out.plan, 170);
  const auto* c = find_atom(*out.plan, 5);  // C@v3
  REQUIRE(c);
  CHECK(c->arrive == 170);
  CHECK(c->start == find_atom(*out.plan, 4)->start);
}

TEST_CASE("the residual term is the operational semantics' residual", "[replan][semantics]") {
  // At instants where nothing is under way and no synchronized start is
  // pending, the residual term (atoms mapped back) is the state reached by
  // the executed trace. (Under the minmax cost: no anchors.)
  int compared = 0;
  for (const char* rel : {"scenarios/paper/example-3-2.json", "scenarios/generated/chain-v3-t5-s1.json",
                          "scenarios/generated/mixed-v3-t5-s1.json", "scenarios/generated/sync-v3-t5-s1.json",
                          "scenarios/generated/parallel-v3-t4-s2.json", "scenarios/generated/chain-v2-t4-s1.json",
                          "scenarios/generated/mixed-v2-t5-s1.json", "scenarios/generated/mixed-v3-t4-s1.json"}) {
    mission::Scenario sc = mission::read_scenario_file(path_of(rel));
    sc.objective = mission::CostKind::Minmax;
    Loaded l = load_scenario(std::move(sc));
    for (const auto& vp : l.plan.vehicles) {
      for (const auto& so : vp.schedule) {
        const double at = so.end;
        replan::Request rq;
        rq.at = at;
        replan::Residual r = replan::make_residual(l.p, l.plan, rq);
        if (r.nothing_left) continue;
        bool standins = false;
        for (int a : r.original_atom) standins = standins || a < 0;
        if (standins) continue;
        spec::State s = l.p.term;
        for (int a : r.started) s = *spec::step(s, a);
        REQUIRE(s);
        spec::Term mapped = r.term;
        std::vector<spec::Term*> stack{&mapped};
        while (!stack.empty()) {
          spec::Term* t = stack.back();
          stack.pop_back();
          if (t->is_atom()) t->atom = r.original_atom[t->atom];
          for (auto& k : t->kids) stack.push_back(&k);
        }
        spec::Term expect = *s;
        std::vector<spec::Term*> st2{&expect};
        while (!st2.empty()) {
          spec::Term* t = st2.back();
          st2.pop_back();
          t->pending_sync = false;
          for (auto& k : t->kids) st2.push_back(&k);
        }
        INFO(rel << " T = " << at << ": " << spec::print(mapped) << " vs " << spec::print(expect));
        CHECK(mapped == expect);
        ++compared;
      }
    }
  }
  CHECK(compared >= 5);
}

TEST_CASE("bad replanning input is located", "[replan][errors]") {
  Loaded l = load("scenarios/paper/forest-fire.json");
  auto message = [&](double at, const std::string& states) {
    try {
      run(l, at, states);
    } catch (const mission::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(message(std::nan(""), "").rfind("at: expected a non-negative finite time", 0) == 0);
  CHECK(message(-1, "").rfind("at: expected a non-negative finite time", 0) == 0);
  CHECK(message(100, R"({"vehicles": [{"id": "v9", "lost": true}]})") ==
        "states.json: vehicles[0].id: unknown vehicle \"v9\" (expected one of: v1, v2, v3, v4)");
  CHECK(message(100, R"({"vehicles": [{"id": "v1", "time": 50}]})") ==
        "states.json: vehicles[0].time: expected a time at or after T = 100 (the replanning time), got 50");
  // v3 flies W1 from 104 to 149.
  CHECK(message(120, R"({"vehicles": [{"id": "v3", "time": 130}]})") ==
        "states.json: vehicles[0].time: v3 is flying W1@v3 (atom 4) until 149.043, so it cannot be ready at 130");
  CHECK(message(100, R"({"vehicles": [{"id": "v1", "position": [90000, 0]}]})")
            .rfind("states.json: vehicles[0].position: v1 cannot be at (90000, 0) at 100: from its start at (0, 0) "
                   "at 0 it needs",
                   0) == 0);
  // A plan that is not valid for the scenario.
  schedule::Plan bad = l.plan;
  bad.vehicles[0].schedule[0].start += 1;
  replan::Request rq;
  rq.at = 100;
  rq.plan_source = "p.json";
  bnb::BnbPlanner bnb;
  CHECK_THROWS_WITH(replan::replan(l.p, bad, rq, bnb, {}, {}),
                    Catch::StartsWith("p.json: the plan does not verify against the scenario"));
}
