// Plans as UxAS commands: an AutomationResponse with one MissionCommand per
// vehicle, and a reader for such responses (for checks and round trips).
//
// Layout (CMASI 3, as UxAS writes it): AutomationResponse/MissionCommandList/
// MissionCommand with CommandID, VehicleID, VehicleActionList, Status,
// WaypointList/Waypoint and FirstWaypoint. Waypoints are numbered 1..n per
// vehicle and linked by NextWaypoint; the last links to itself (the CMASI
// end-of-route convention). A waypoint's Speed is the speed of the leg that
// ends there. Where the plan holds a vehicle in place (waiting for a
// synchronized start, or the dwell of a point task) the waypoint carries a
// LoiterAction whose Duration (ms) is the hold, never under 1 ms (a hold
// that rounds to 0 ms is left out: AMASE never ends a loiter of Duration
// 0). docs/formats.md, "UxAS
// messages", has the details.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "spaplan/interop/geodesy.hpp"
#include "spaplan/mission/scenario.hpp"
#include "spaplan/schedule/plan.hpp"

namespace spaplan::interop {

// A place where a vehicle's plan stops or turns: reached at `arrive`, left
// at `depart` (later when it holds there), with the tasks flown there.
struct Stop {
  mission::Point position;
  double arrive = 0;
  double depart = 0;
  std::vector<std::string> tasks;
};

// The stops of a vehicle plan's waypoints: consecutive waypoints at one
// place merge, and a loiter pattern becomes a hold at the waypoint before it.
std::vector<Stop> stops_of(const schedule::VehiclePlan& vp);

struct LmcpOptions {
  long long first_command_id = 1;  // CommandID of the first vehicle's command
};

// Throws mission::InputError when the scenario has no geographic origin, or
// a vehicle or task id is not an integer (LMCP ids are int64).
std::string write_automation_response(const mission::Scenario& s, const schedule::Plan& plan,
                                      const LmcpOptions& options = {});

// A UniqueAutomationResponse (UXTASK) around an AutomationResponse's XML,
// the answer UxAS's planners give a UniqueAutomationRequest: ResponseID is
// the request's RequestID, OriginalResponse the response, no FinalStates.
std::string wrap_unique_response(const std::string& automation_response_xml, long long response_id);

struct LmcpLoiter {
  std::string type;
  double radius = 0;
  double airspeed = 0;
  long long duration_ms = 0;
  LatLon location;
  std::vector<long long> tasks;  // AssociatedTaskList
};

struct LmcpWaypoint {
  long long number = 0;
  long long next = 0;
  LatLon position;
  double altitude = 0;
  double speed = 0;
  std::vector<long long> tasks;  // AssociatedTasks
  std::optional<LmcpLoiter> loiter;
};

struct LmcpMissionCommand {
  long long command_id = 0;
  long long vehicle_id = 0;
  long long first_waypoint = 0;
  std::vector<LmcpWaypoint> waypoints;  // as listed
};

// Reads the MissionCommands of an AutomationResponse (also a bare
// MissionCommand, or a UniqueAutomationResponse's OriginalResponse). Throws
// mission::InputError naming the file, line:column and element.
std::vector<LmcpMissionCommand> parse_automation_response(const std::string& xml, const std::string& source = "response");
std::vector<LmcpMissionCommand> read_automation_response(const std::string& path);

// The route from FirstWaypoint along NextWaypoint to the waypoint that links
// to itself. Throws InputError on a missing waypoint or a loop.
std::vector<LmcpWaypoint> route_of(const LmcpMissionCommand& mc);

// The stops of a route flown from `start_time` at the waypoint speeds
// (straight legs in the local frame) with the loiter durations as holds.
std::vector<Stop> timeline(const std::vector<LmcpWaypoint>& route, const LocalFrame& frame, double start_time);

}  // namespace spaplan::interop
