// The flight check (flight/check.hpp) on flights made up from the plan
// itself (flown exactly, late, cut short) and on a record AMASE made.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "spaplan/bnb/planners.hpp"
#include "spaplan/flight/check.hpp"
#include "spaplan/flight/sync_holds.hpp"
#include "spaplan/interop/lmcp.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {

std::string source(const std::string& rel) { return std::string(SPAPLAN_SOURCE_DIR) + "/" + rel; }

struct Case {
  mission::Scenario scenario;
  std::unique_ptr<mission::Mission> mission;
  std::unique_ptr<schedule::Problem> problem;
  schedule::Plan plan;
};

void bind(Case& c) {
  c.mission = std::make_unique<mission::Mission>(c.scenario);
  c.problem = std::make_unique<schedule::Problem>(schedule::bind(*c.mission, c.scenario.objective, c.scenario.dot));
}

void solve(Case& c) {
  bind(c);
  bnb::BnbPlanner planner;
  const schedule::SolveResult r = planner.solve(*c.problem, {}, schedule::Termination::time_limit(60));
  REQUIRE(r.plan.has_value());
  REQUIRE(schedule::verify(*c.problem, *r.plan).empty());
  c.plan = *r.plan;
}

// Two vehicles fly one point each, then both start a second point at one
// instant (`S`); vehicle 2 has farther to go first, so vehicle 1 holds.
Case synchronized() {
  Case c;
  c.scenario = mission::parse_scenario_json(R"json({
    "name": "sync", "spec": "(A@1 || B@2) S (C@1 || D@2)",
    "vehicles": [{"id": "1", "position": [0, 0], "speed": 20}, {"id": "2", "position": [0, -3000], "speed": 20}],
    "tasks": [{"id": "A", "kind": "point", "position": [2000, 0]}, {"id": "B", "kind": "point", "position": [2000, -1000]},
              {"id": "C", "kind": "point", "position": [4000, 0]}, {"id": "D", "kind": "point", "position": [4000, -1000]}]
  })json");
  solve(c);
  return c;
}

const interop::LocalFrame kFrame(45.3, -121.0);

// An AMASE-like record of the plan flown exactly: positions along the
// waypoints every `step` s, Mode Loiter while the plan holds at a stop; the
// MissionCommands at time `offset`. `delay(vehicle, t)` adds lateness.
template <class Delay>
interop::AmaseRecord perfect_record(const schedule::Plan& plan, double offset, double step, Delay delay) {
  interop::AmaseRecord rec;
  for (const schedule::VehiclePlan& vp : plan.vehicles) {
    const long long id = std::stoll(vp.id);
    rec.commands.push_back({id, id, offset});
    const std::vector<interop::Stop> stops = interop::stops_of(vp);
    for (double t = 0; !stops.empty() && t <= vp.completion + 30; t += step) {
      mission::Point at = stops.back().position;
      bool loiter = false;
      for (std::size_t k = 0; k < stops.size(); ++k) {
        if (t < stops[k].arrive) {
          const interop::Stop& a = stops[k - 1];
          const double u = (t - a.depart) / (stops[k].arrive - a.depart);
          at = {a.position.x + u * (stops[k].position.x - a.position.x),
                a.position.y + u * (stops[k].position.y - a.position.y)};
          break;
        }
        if (t <= stops[k].depart) {
          at = stops[k].position;
          loiter = stops[k].depart - stops[k].arrive > 1 && t < stops[k].depart;
          break;
        }
      }
      interop::AmaseState s;
      s.vehicle = id;
      s.time = offset + t + delay(vp.id, t);
      s.position = kFrame.to_geodetic(at);
      s.mode = loiter ? "Loiter" : "Waypoint";
      rec.states.push_back(s);
    }
  }
  return rec;
}

const flight::ObjectiveFlight& objective(const flight::FlightReport& r, const std::string& task) {
  for (const auto& of : r.objectives)
    if (of.task == task) return of;
  FAIL("no objective " << task);
  return r.objectives.front();
}

}  // namespace

TEST_CASE("a plan flown exactly keeps its order, times and synchronized start", "[flight]") {
  Case c = synchronized();
  const auto rec = perfect_record(c.plan, 12.5, 0.5, [](const std::string&, double) { return 0.0; });
  const flight::FlightReport r = flight::check_flight(*c.problem, c.plan, kFrame, rec);
  INFO(flight::format_report(r, {}));
  CHECK(r.ok());
  CHECK(r.time_offset == 12.5);
  REQUIRE(r.objectives.size() == 4);
  for (const auto& of : r.objectives) {
    CHECK(of.reached);
    CHECK(std::abs(of.difference()) < 0.5);
  }
  // Vehicle 1 waits at C for vehicle 2: the hold is seen as a loiter.
  CHECK(objective(r, "C").planned_start == Approx(objective(r, "D").planned_start));
  CHECK(objective(r, "C").held);
  REQUIRE(r.syncs.size() == 1);
  CHECK(r.syncs[0].complete);
  CHECK(r.syncs[0].atoms.size() == 2);
  CHECK(r.syncs[0].spread() < 0.5);
}

TEST_CASE("a late vehicle breaks the synchronized start beyond the tolerance", "[flight]") {
  Case c = synchronized();
  const double planned = objective(flight::check_flight(*c.problem, c.plan, kFrame,
                                                        perfect_record(c.plan, 0, 0.5, [](auto&, double) { return 0.0; })),
                                   "D")
                             .planned_start;
  // Vehicle 2 is 12 s late from half-way to D on.
  const auto rec = perfect_record(c.plan, 0, 0.5, [&](const std::string& v, double t) {
    return v == "2" && t > planned - 50 ? 12.0 : 0.0;
  });
  flight::CheckOptions o;
  o.sync_tolerance = 5;
  const flight::FlightReport r = flight::check_flight(*c.problem, c.plan, kFrame, rec, o);
  INFO(flight::format_report(r, o));
  CHECK_FALSE(r.ok());
  REQUIRE(r.syncs.size() == 1);
  CHECK(r.syncs[0].spread() == Approx(12).margin(0.6));
  CHECK(objective(r, "D").difference() == Approx(12).margin(0.6));
  o.sync_tolerance = 15;
  CHECK(flight::check_flight(*c.problem, c.plan, kFrame, rec, o).ok());
}

TEST_CASE("a missed objective, and every one after it, is reported", "[flight]") {
  Case c = synchronized();
  auto rec = perfect_record(c.plan, 0, 0.5, [](auto&, double) { return 0.0; });
  // Vehicle 1's states end before it reaches A.
  const double a_start = c.plan.vehicles[0].schedule.front().start;
  std::erase_if(rec.states, [&](const interop::AmaseState& s) { return s.vehicle == 1 && s.time > a_start - 30; });
  const flight::FlightReport r = flight::check_flight(*c.problem, c.plan, kFrame, rec);
  CHECK_FALSE(r.ok());
  CHECK_FALSE(objective(r, "A").reached);
  CHECK_FALSE(objective(r, "C").reached);
  CHECK(objective(r, "B").reached);
  REQUIRE(r.syncs.size() == 1);
  CHECK_FALSE(r.syncs[0].complete);
}

TEST_CASE("a hold AMASE never ends is a problem", "[flight]") {
  Case c = synchronized();
  auto rec = perfect_record(c.plan, 0, 0.5, [](auto&, double) { return 0.0; });
  // Vehicle 1 loiters at C to the end of the record (AMASE's reading of a
  // Duration in milliseconds as seconds).
  bool seen = false;
  for (auto& s : rec.states) {
    if (s.vehicle != 1) continue;
    seen = seen || s.mode == "Loiter";
    if (seen) s.mode = "Loiter";
  }
  REQUIRE(seen);
  const flight::FlightReport r = flight::check_flight(*c.problem, c.plan, kFrame, rec);
  CHECK_FALSE(r.ok());
  bool said = false;
  for (const auto& p : r.problems) said = said || p.find("still loitering") != std::string::npos;
  CHECK(said);
}

TEST_CASE("no command in the record and no offset given: nothing is claimed", "[flight]") {
  Case c = synchronized();
  auto rec = perfect_record(c.plan, 0, 0.5, [](auto&, double) { return 0.0; });
  rec.commands.clear();
  CHECK_FALSE(flight::check_flight(*c.problem, c.plan, kFrame, rec).ok());
  flight::CheckOptions o;
  o.time_offset = 0;
  CHECK(flight::check_flight(*c.problem, c.plan, kFrame, rec, o).ok());
}

TEST_CASE("an AMASE record of temporal-test-3 matches its plan", "[flight][amase]") {
  // tests/flight/data: the plan `spaplan solve scenarios/uxas/temporal-test-3`
  // wrote and a thinned record of its flight in AMASE (tests/amase/fly.sh).
  Case c;
  c.scenario = interop::import_uxas(source("scenarios/uxas/temporal-test-3")).scenario;
  bind(c);
  c.plan = schedule::read_plan_file(source("tests/flight/data/temporal-test-3-plan.json"));
  REQUIRE(schedule::verify(*c.problem, c.plan).empty());
  const auto rec = interop::read_amase_record(source("tests/flight/data/temporal-test-3-record.xml"));
  const interop::LocalFrame frame = interop::LocalFrame::of(c.mission->scenario());
  const flight::FlightReport r = flight::check_flight(*c.problem, c.plan, frame, rec);
  INFO(flight::format_report(r, {}));
  CHECK(r.ok());
  CHECK(r.time_offset == 0);
  REQUIRE(r.objectives.size() == 3);
  for (const auto& of : r.objectives) {
    CHECK(of.reached);
    // Within a minute of the plan: turns and waypoint capture, not a lost leg.
    CHECK(std::abs(of.difference()) < 60);
  }
  // Vehicle 2 holds at task 2 (for `~`): AMASE loitered there.
  CHECK(objective(r, "2").held);
  CHECK_FALSE(objective(r, "3").held);
  const auto tracks = flight::flown_tracks(c.plan, frame, rec, r.time_offset);
  REQUIRE(tracks.size() == 2);
  CHECK(tracks[0].points.size() > 10);
}

TEST_CASE("amase-plan holds every vehicle of a synchronized start, the critical one included", "[flight]") {
  const Case c = synchronized();
  const schedule::Problem& p = *c.problem;
  auto start_of = [](const schedule::Plan& plan, const std::string& task) {
    for (const auto& vp : plan.vehicles)
      for (const auto& so : vp.schedule)
        if (so.task == task) return so;
    FAIL("no task " << task);
    return schedule::ScheduledObjective{};
  };
  const double need = flight::sync_hold_needed(c.mission->vehicle(0));
  // 4 pi R / v: R = 20^2 / (9.80665 tan 30 deg) = 70.6 m at 20 m/s.
  CHECK(need == Approx(4 * std::acos(-1.0) * 400 / (9.80665 * std::tan(std::acos(-1.0) / 6)) / 20));
  const double held = std::min(start_of(c.plan, "C").loiter, start_of(c.plan, "D").loiter);
  REQUIRE(held < need);
  const flight::SyncHoldResult r = flight::with_sync_holds(p, c.plan);
  CHECK(schedule::verify(p, r.plan).empty());
  REQUIRE(r.moved.size() == 1);
  const double delay = need - held;
  CHECK(start_of(r.plan, "C").start == Approx(start_of(c.plan, "C").start + delay));
  CHECK(start_of(r.plan, "D").start == Approx(start_of(c.plan, "D").start + delay));
  CHECK(start_of(r.plan, "C").loiter >= need - 1e-9);
  CHECK(start_of(r.plan, "D").loiter >= need - 1e-9);
  // What comes before is unchanged.
  CHECK(start_of(r.plan, "A").start == start_of(c.plan, "A").start);
  CHECK(start_of(r.plan, "B").start == start_of(c.plan, "B").start);
  CHECK(r.plan.cost > c.plan.cost);
  CHECK(r.plan.status != schedule::Status::Optimal);
  CHECK(r.plan.method == c.plan.method + "+sync-holds");
  // Both vehicles hold at a stop for the whole of it (what the
  // AutomationResponse writes as a LoiterAction).
  for (const auto& vp : r.plan.vehicles) {
    double longest = 0;
    for (const interop::Stop& st : interop::stops_of(vp)) longest = std::max(longest, st.depart - st.arrive);
    CHECK(longest >= need - 1e-6);
  }
  // Held long enough already: nothing moves.
  const flight::SyncHoldResult again = flight::with_sync_holds(p, r.plan);
  CHECK(again.moved.empty());
  CHECK(again.plan.cost == r.plan.cost);
}

TEST_CASE("amase-plan settles synchronized starts in time order and keeps the later ones together", "[flight]") {
  Case c;
  c.scenario = mission::parse_scenario_json(R"json({
    "name": "sync2", "spec": "(A@1 || B@2) S (C@1 || D@2) S (E@1 || F@2)",
    "vehicles": [{"id": "1", "position": [0, 0], "speed": 20}, {"id": "2", "position": [0, -3000], "speed": 20}],
    "tasks": [{"id": "A", "kind": "point", "position": [2000, 0]}, {"id": "B", "kind": "point", "position": [2000, -1000]},
              {"id": "C", "kind": "point", "position": [4000, 0]}, {"id": "D", "kind": "point", "position": [4000, -3000]},
              {"id": "E", "kind": "point", "position": [6000, 0]}, {"id": "F", "kind": "point", "position": [6000, -1000]}]
  })json");
  solve(c);
  const flight::SyncHoldResult r = flight::with_sync_holds(*c.problem, c.plan);
  CHECK(schedule::verify(*c.problem, r.plan).empty());
  const double need = flight::sync_hold_needed(c.mission->vehicle(0));
  const std::vector<render::SyncInstant> instants = render::sync_instants(*c.problem, r.plan);
  REQUIRE(instants.size() == 2);
  CHECK(!r.moved.empty());
  // Every vehicle holds at least `need` before each synchronized start.
  for (const auto& vp : r.plan.vehicles)
    for (const auto& so : vp.schedule)
      if (so.task != "A" && so.task != "B") CHECK(so.loiter >= need - 1e-6);
  CHECK(flight::with_sync_holds(*c.problem, r.plan).moved.empty());
}
