// AMASE files (interop/amase.hpp): a plan's commands put into a scenario,
// and records read back.
#include <catch2/catch.hpp>
#include <numbers>
#include <pugixml.hpp>
#include <sstream>
#include <string>

#include "spaplan/interop/amase.hpp"
#include "spaplan/interop/lmcp.hpp"

using namespace spaplan;

namespace {

const std::string kScenario = R"(<?xml version="1.0"?>
<AMASE>
  <ScenarioData><ScenarioDuration>7200</ScenarioDuration></ScenarioData>
  <ScenarioEventList>
    <AirVehicleConfiguration Series="CMASI" Time="1.0"><ID>7</ID></AirVehicleConfiguration>
    <AirVehicleState Series="CMASI" Time="1.5"><ID>7</ID></AirVehicleState>
    <MissionCommand Series="CMASI" Time="1.25"><VehicleID>7</VehicleID></MissionCommand>
  </ScenarioEventList>
</AMASE>
)";

// Two waypoints 0.01 degree (1112 m) apart flown at 20 m/s, then a hold of
// 10 s at the second (a LoiterAction of 10000 ms), then a third waypoint.
std::string response(long long vehicle, long long hold_ms) {
  auto wp = [](int n, int next, double lat, const std::string& actions) {
    return "<Waypoint Series=\"CMASI\"><Latitude>" + std::to_string(lat) +
           "</Latitude><Longitude>-121</Longitude><Altitude>500</Altitude><Number>" + std::to_string(n) +
           "</Number><NextWaypoint>" + std::to_string(next) + "</NextWaypoint><Speed>20</Speed><VehicleActionList>" +
           actions + "</VehicleActionList><AssociatedTasks/></Waypoint>";
  };
  const std::string loiter =
      "<LoiterAction Series=\"CMASI\"><LoiterType>Circular</LoiterType><Radius>100</Radius><Duration>" +
      std::to_string(hold_ms) +
      "</Duration><Airspeed>20</Airspeed><Location><Location3D Series=\"CMASI\"><Latitude>45.01</Latitude>"
      "<Longitude>-121</Longitude></Location3D></Location><AssociatedTaskList/></LoiterAction>";
  return "<AutomationResponse Series=\"CMASI\"><MissionCommandList><MissionCommand Series=\"CMASI\"><CommandID>3"
         "</CommandID><VehicleID>" +
         std::to_string(vehicle) + "</VehicleID><WaypointList>" + wp(1, 2, 45.0, "") + wp(2, 3, 45.01, loiter) +
         wp(3, 3, 45.02, "") + "</WaypointList><FirstWaypoint>1</FirstWaypoint></MissionCommand></MissionCommandList>"
         "</AutomationResponse>";
}

// The MissionCommands of a scenario text, with their Time attributes.
std::vector<std::pair<double, interop::LmcpMissionCommand>> commands_in(const std::string& xml) {
  pugi::xml_document doc;
  REQUIRE(doc.load_string(xml.c_str()));
  std::vector<std::pair<double, interop::LmcpMissionCommand>> out;
  for (pugi::xml_node mc : doc.child("AMASE").child("ScenarioEventList").children("MissionCommand")) {
    if (!mc.child("WaypointList")) continue;  // the scenario's own
    std::ostringstream text;
    mc.print(text);
    out.emplace_back(mc.attribute("Time").as_double(), interop::parse_automation_response(text.str()).front());
  }
  return out;
}

}  // namespace

TEST_CASE("a plan's commands follow the scenario's events; holds end at their planned time", "[amase]") {
  interop::AmaseScenarioOptions o;
  o.duration = 300;
  const interop::AmaseScenario s = interop::amase_scenario_with_commands(kScenario, "s.xml", response(7, 10000), "r.xml", o);
  // After the last event in AMASE's order (1.5 s: the running maximum).
  CHECK(s.command_time == 1.5);
  CHECK(s.vehicles == std::vector<long long>{7});
  CHECK(s.releases == 1);
  CHECK(s.xml.find("<ScenarioDuration>300.000000</ScenarioDuration>") != std::string::npos);
  const auto cmds = commands_in(s.xml);
  REQUIRE(cmds.size() == 2);
  // The command itself: the hold is an indefinite loiter.
  CHECK(cmds[0].first == 1.5);
  REQUIRE(cmds[0].second.waypoints[1].loiter.has_value());
  CHECK(cmds[0].second.waypoints[1].loiter->duration_ms == -1);
  // Its release half a loiter circle (pi 100 m / 20 m/s = 15.7 s) before
  // the planned departure, but not before the planned arrival (1112 m at
  // 20 m/s): a hold of 10 s is released on arrival. From the hold's
  // waypoint, without the loiter, captured by flying over it.
  const interop::LocalFrame frame(45, -121);
  const double leg = mission::distance(frame.to_local({45.0, -121}), frame.to_local({45.01, -121}));
  CHECK(cmds[1].first == Approx(1.5 + leg / 20).margin(1e-5));
  CHECK(cmds[1].second.first_waypoint == 2);
  CHECK_FALSE(cmds[1].second.waypoints[1].loiter.has_value());
  // A hold of 60 s: released 15.7 s before its end.
  const auto long_hold = commands_in(interop::amase_scenario_with_commands(kScenario, "s.xml", response(7, 60000), "r.xml", o).xml);
  REQUIRE(long_hold.size() == 2);
  CHECK(long_hold[1].first == Approx(1.5 + leg / 20 + 60 - std::numbers::pi * 100 / 20).margin(1e-5));
  pugi::xml_document doc;
  REQUIRE(doc.load_string(s.xml.c_str()));
  std::vector<std::string> turns;
  for (pugi::xml_node mc : doc.child("AMASE").child("ScenarioEventList").children("MissionCommand"))
    for (pugi::xml_node wp : mc.child("WaypointList").children("Waypoint"))
      if (wp.child("Number").text().as_int() == 2) turns.push_back(wp.child("TurnType").text().get());
  // The command as written (no TurnType: AMASE's default TurnShort), the release FlyOver.
  CHECK(turns == std::vector<std::string>{"", "FlyOver"});
}

TEST_CASE("holds left to AMASE's countdown are given in its unit, seconds", "[amase]") {
  interop::AmaseScenarioOptions o;
  o.holds = interop::AmaseScenarioOptions::Holds::Duration;
  o.command_time = 4;
  const auto s = interop::amase_scenario_with_commands(kScenario, "s.xml", response(7, 173200), "r.xml", o);
  CHECK(s.releases == 0);
  CHECK(s.loiters_rewritten == 1);
  const auto cmds = commands_in(s.xml);
  REQUIRE(cmds.size() == 1);
  CHECK(cmds[0].first == 4);
  CHECK(cmds[0].second.waypoints[1].loiter->duration_ms == 173);
  // Under half a second rounds to 0, which AMASE would hold forever: dropped.
  const auto t = interop::amase_scenario_with_commands(kScenario, "s.xml", response(7, 400), "r.xml", o);
  CHECK_FALSE(commands_in(t.xml)[0].second.waypoints[1].loiter.has_value());
}

TEST_CASE("commands for unknown vehicles and malformed files are located errors", "[amase]") {
  CHECK_THROWS_WITH(interop::amase_scenario_with_commands(kScenario, "s.xml", response(8, 0), "r.xml"),
                    Catch::Contains("r.xml:1:") && Catch::Contains("vehicle 8 has no AirVehicleConfiguration in s.xml"));
  CHECK_THROWS_WITH(interop::amase_scenario_with_commands("<AMASE><ScenarioData/></AMASE>", "s.xml", response(7, 0), "r.xml"),
                    Catch::Contains("ScenarioEventList"));
  CHECK_THROWS_WITH(interop::amase_scenario_with_commands(kScenario, "s.xml", "<AMASE", "r.xml"),
                    Catch::Contains("r.xml:1:") && Catch::Contains("malformed XML"));
  CHECK_THROWS_WITH(interop::parse_amase_record("<AMASE><ScenarioEventList>\n<AirVehicleState Time=\"x\"><ID>1</ID>"
                                                "</AirVehicleState></ScenarioEventList></AMASE>",
                                                "rec.xml"),
                    Catch::Contains("rec.xml:2:") && Catch::Contains("Time=\"x\""));
}

TEST_CASE("a record's states are read by vehicle and time", "[amase]") {
  const auto rec = interop::parse_amase_record(R"(<AMASE><ScenarioEventList>
    <AirVehicleState Series="CMASI" Time="2.0"><ID>5</ID><Heading>90</Heading><Location><Location3D Series="CMASI">
      <Latitude>45.1</Latitude><Longitude>-121.2</Longitude><Altitude>700</Altitude></Location3D></Location>
      <CurrentWaypoint>3</CurrentWaypoint><Mode>Loiter</Mode></AirVehicleState>
    <MissionCommand Series="CMASI" Time="1.7"><CommandID>9</CommandID><VehicleID>5</VehicleID></MissionCommand>
    <AirVehicleState Series="CMASI" Time="1.0"><ID>5</ID><Location><Location3D Series="CMASI">
      <Latitude>45.0</Latitude><Longitude>-121.0</Longitude></Location3D></Location></AirVehicleState>
    <SessionStatus Series="CMASI" Time="1.0"/>
  </ScenarioEventList></AMASE>)");
  REQUIRE(rec.states.size() == 2);
  CHECK(rec.states[0].time == 1.0);
  CHECK(rec.states[1].time == 2.0);
  CHECK(rec.states[1].position.lat == 45.1);
  CHECK(rec.states[1].altitude == 700);
  CHECK(rec.states[1].heading == 90);
  CHECK(rec.states[1].waypoint == 3);
  CHECK(rec.states[1].mode == "Loiter");
  REQUIRE(rec.commands.size() == 1);
  CHECK(rec.commands[0].vehicle == 5);
  CHECK(rec.commands[0].command_id == 9);
  CHECK(rec.commands[0].time == 1.7);
}
