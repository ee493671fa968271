// Solving the UxAS examples and writing the plans as AutomationResponses:
// every plan verifies, and the written file reads back to the same route,
// positions and times.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "spaplan/testing/uxas.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/interop/lmcp.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;
using spaplan::testing::TempDir;
using spaplan::testing::uxas_dir;

namespace {

struct Solved {
  mission::Scenario scenario;
  std::unique_ptr<mission::Mission> mission;
  std::unique_ptr<schedule::Problem> problem;
  schedule::Plan plan;
};

Solved solve(const std::string& name) {
  Solved s;
  s.scenario = interop::import_uxas(uxas_dir(name)).scenario;
  s.mission = std::make_unique<mission::Mission>(s.scenario);
  s.problem = std::make_unique<schedule::Problem>(schedule::bind(*s.mission, s.scenario.objective, s.scenario.dot));
  bnb::BnbPlanner planner;
  const schedule::SolveResult r = planner.solve(*s.problem, {}, schedule::Termination::time_limit(60));
  REQUIRE(r.plan.has_value());
  s.plan = *r.plan;
  return s;
}

// Degrees per metre, to state position tolerances in degrees.
constexpr double kDeg = 1e-6;

// Checks a written response against the plan it came from.
void check_round_trip(const Solved& s, const std::string& xml) {
  const interop::LocalFrame frame = interop::LocalFrame::of(s.mission->scenario());
  const std::vector<interop::LmcpMissionCommand> commands = interop::parse_automation_response(xml, "response.xml");
  REQUIRE(commands.size() == s.plan.vehicles.size());
  for (std::size_t v = 0; v < commands.size(); ++v) {
    const schedule::VehiclePlan& vp = s.plan.vehicles[v];
    const interop::LmcpMissionCommand& mc = commands[v];
    INFO("vehicle " << vp.id);
    CHECK(std::to_string(mc.vehicle_id) == vp.id);
    CHECK(mc.command_id == static_cast<long long>(v) + 1);
    CHECK(mc.first_waypoint == 1);
    const std::vector<interop::LmcpWaypoint> route = interop::route_of(mc);
    CHECK(route.size() == mc.waypoints.size());  // every waypoint is on the route
    CHECK(route.back().next == route.back().number);

    const mission::Vehicle& veh = s.mission->vehicle(s.mission->vehicle_index(vp.id));
    const std::vector<interop::Stop> flown = interop::timeline(route, frame, veh.start_time);
    const std::vector<interop::Stop> planned = interop::stops_of(vp);
    REQUIRE(flown.size() == planned.size());
    int holds = 0;
    for (std::size_t k = 0; k < flown.size(); ++k) {
      INFO("waypoint " << k + 1);
      const interop::LatLon want = frame.to_geodetic(planned[k].position);
      CHECK(route[k].position.lat == Approx(want.lat).margin(kDeg));
      CHECK(route[k].position.lon == Approx(want.lon).margin(kDeg));
      CHECK(route[k].altitude == veh.altitude);
      // Hold durations are whole milliseconds: half a millisecond per hold.
      const double tol = 5e-4 * (holds + 1) + 1e-9 * std::abs(planned[k].arrive);
      CHECK(flown[k].arrive == Approx(planned[k].arrive).margin(tol));
      if (route[k].loiter) ++holds;
      CHECK(flown[k].depart == Approx(planned[k].depart).margin(5e-4 * (holds + 1) + 1e-9 * std::abs(planned[k].depart)));
      CHECK(flown[k].tasks == planned[k].tasks);
      if (k > 0) {
        CHECK(route[k].speed <= veh.max_speed * (1 + 1e-9));
        CHECK(route[k].speed >= veh.min_speed * (1 - 1e-9));
      }
    }

    // Independently of stops_of: every waypoint of the plan is on the
    // route, in order, at a time its stop covers; loiter waypoints fall in
    // the hold of the stop before them.
    std::size_t at = 0;
    for (const schedule::Waypoint& w : vp.waypoints) {
      if (w.kind == "loiter") {
        REQUIRE(at < flown.size());
        CHECK(w.t >= flown[at].arrive - 1e-3);
        CHECK(w.t <= flown[at].depart + 1e-3);
        continue;
      }
      const interop::LatLon g = frame.to_geodetic({w.x, w.y});
      auto same = [&](std::size_t k) {
        return std::abs(route[k].position.lat - g.lat) < kDeg && std::abs(route[k].position.lon - g.lon) < kDeg;
      };
      while (at < route.size() && !same(at)) ++at;
      REQUIRE(at < route.size());
      CHECK(w.t >= flown[at].arrive - 1e-3 * (holds + 1));
      CHECK(w.t <= flown[at].depart + 1e-3 * (holds + 1));
    }

    // Every scheduled task is associated with a waypoint, and a wait for a
    // synchronized start is a LoiterAction at the task's entry.
    for (const schedule::ScheduledObjective& so : vp.schedule) {
      INFO("task " << so.task);
      const long long tid = std::stoll(so.task);
      CHECK(std::any_of(route.begin(), route.end(), [&](const auto& w) {
        return std::find(w.tasks.begin(), w.tasks.end(), tid) != w.tasks.end();
      }));
      if (so.loiter > 1e-3) {
        const int t = s.mission->task_index(so.task);
        const mission::Point entry = s.mission->options(t, s.mission->vehicle_index(vp.id))[so.option].entry;
        const interop::LatLon g = frame.to_geodetic(entry);
        const auto w = std::find_if(route.begin(), route.end(), [&](const auto& x) {
          return std::abs(x.position.lat - g.lat) < kDeg && std::abs(x.position.lon - g.lon) < kDeg;
        });
        REQUIRE(w != route.end());
        REQUIRE(w->loiter.has_value());
        CHECK(w->loiter->duration_ms >= std::llround(so.loiter * 1000) - 1);
        CHECK(w->loiter->type == "Circular");
        CHECK(w->loiter->radius > 0);
        CHECK(w->loiter->location.lat == Approx(g.lat).margin(kDeg));
        CHECK(w->loiter->location.lon == Approx(g.lon).margin(kDeg));
      }
    }
  }
}

}  // namespace

TEST_CASE("every UxAS example without timing operators solves, verifies and round-trips as LMCP", "[interop][lmcp]") {
  for (const std::string& name : spaplan::testing::solvable_uxas_folders()) {
    INFO(name);
    const Solved s = solve(name);
    CHECK(schedule::verify(*s.problem, s.plan).empty());
    const std::string xml = interop::write_automation_response(s.mission->scenario(), s.plan);
    check_round_trip(s, xml);
  }
}

TEST_CASE("firefight's synchronized line searches wait with loiters", "[interop][lmcp]") {
  const Solved s = solve("firefight");
  REQUIRE(schedule::verify(*s.problem, s.plan).empty());
  // The line searches (after the `S`) start once the point searches are
  // done; vehicles that arrive early loiter.
  double points_end = 0, lines_start = 1e300;
  int waits = 0;
  for (const auto& vp : s.plan.vehicles)
    for (const auto& so : vp.schedule) {
      const bool line = so.task == "1005" || so.task == "1006" || so.task == "1007" || so.task == "1008";
      if (line) lines_start = std::min(lines_start, so.start);
      if (!line) points_end = std::max(points_end, so.end);
      if (so.loiter > 1e-3) ++waits;
    }
  CHECK(lines_start >= points_end - 1e-6);
  CHECK(waits > 0);
  const std::string xml = interop::write_automation_response(s.mission->scenario(), s.plan);
  CHECK(xml.find("<LoiterAction Series=\"CMASI\">") != std::string::npos);
  CHECK(xml.rfind("<AutomationResponse Series=\"CMASI\">", 0) == 0);

  // A response dropped into the folder is skipped by the importer, not fatal.
  TempDir d;
  d.copy_from("firefight");
  d.write("Response.xml", xml);
  const interop::ImportResult r = interop::import_uxas(d.str());
  REQUIRE(!r.warnings.empty());
  CHECK(r.warnings.front() == "skipped 1 message of unknown types: AutomationResponse");
  CHECK(r.scenario.tasks.size() == 12);

  // And it reads back from a file.
  const std::string path = d.file("Response.xml");
  CHECK(interop::read_automation_response(path).size() == 4);
}

TEST_CASE("no LoiterAction of a zero duration is written", "[interop][lmcp]") {
  const Solved s = solve("temporal-test-1");
  // Every Duration written for the examples is at least 1 ms.
  for (const std::string& name : spaplan::testing::solvable_uxas_folders()) {
    INFO(name);
    const Solved e = solve(name);
    for (const auto& mc : interop::parse_automation_response(interop::write_automation_response(e.mission->scenario(), e.plan)))
      for (const auto& w : mc.waypoints)
        if (w.loiter) CHECK(w.loiter->duration_ms >= 1);
  }
  // A hold of 0.3 ms (a waypoint repeated 0.3 ms later) rounds to 0 ms and
  // is left out; one of 0.6 ms is written as 1 ms.
  auto with_hold = [&](double hold) {
    schedule::Plan plan = s.plan;
    schedule::VehiclePlan& vp = plan.vehicles.front();
    REQUIRE(vp.waypoints.size() >= 2);
    schedule::Waypoint again = vp.waypoints[1];
    again.t += hold;
    for (std::size_t k = 2; k < vp.waypoints.size(); ++k) vp.waypoints[k].t += hold;
    vp.waypoints.insert(vp.waypoints.begin() + 2, again);
    const auto commands = interop::parse_automation_response(interop::write_automation_response(s.mission->scenario(), plan));
    return interop::route_of(commands.front());
  };
  const auto none = [](const std::vector<interop::LmcpWaypoint>& r) {
    return std::none_of(r.begin(), r.end(), [](const auto& w) { return w.loiter.has_value(); });
  };
  REQUIRE(none(with_hold(0)));
  CHECK(none(with_hold(3e-4)));
  const std::vector<interop::LmcpWaypoint> one = with_hold(6e-4);
  REQUIRE(one.size() >= 2);
  REQUIRE(one[1].loiter.has_value());
  CHECK(one[1].loiter->duration_ms == 1);
}

TEST_CASE("LMCP output needs a geographic origin and integer ids", "[interop][lmcp]") {
  Solved s = solve("temporal-test-1");
  mission::Scenario no_origin = s.mission->scenario();
  no_origin.origin_lat.reset();
  no_origin.origin_lon.reset();
  CHECK_THROWS_WITH(interop::write_automation_response(no_origin, s.plan), Catch::Contains("no geographic origin"));

  mission::Scenario named = s.mission->scenario();
  schedule::Plan plan = s.plan;
  named.vehicles[0].id = "alpha";
  plan.vehicles[0].id = "alpha";
  CHECK_THROWS_WITH(interop::write_automation_response(named, plan), Catch::Contains("LMCP ids are positive integers"));
}

TEST_CASE("malformed responses are errors with a place", "[interop][lmcp]") {
  CHECK_THROWS_WITH(interop::parse_automation_response("<AutomationResponse>\n  <MissionCommandList>\n", "r.xml"),
                    Catch::StartsWith("r.xml:2:23: malformed XML: "));
  const std::string broken_link = R"(<MissionCommand Series="CMASI">
  <CommandID>1</CommandID><VehicleID>4</VehicleID><FirstWaypoint>1</FirstWaypoint>
  <WaypointList>
    <Waypoint Series="CMASI"><Latitude>1</Latitude><Longitude>2</Longitude><Number>1</Number><NextWaypoint>5</NextWaypoint></Waypoint>
  </WaypointList>
</MissionCommand>)";
  const auto commands = interop::parse_automation_response(broken_link, "r.xml");
  REQUIRE(commands.size() == 1);
  CHECK_THROWS_WITH(interop::route_of(commands[0]), "MissionCommand 1 (vehicle 4): no waypoint number 5");
}
