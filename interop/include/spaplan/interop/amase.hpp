// AMASE files: a scenario that flies a plan (its MissionCommands placed as
// scenario events, which AMASE's ScenarioManager delivers at their Time as if
// they came over the network), and the record AMASE saves at the end of a run
// (ScenarioOutput: every message of the run, each with the simulation time it
// was seen at, among them every AirVehicleState). docs/uxas.md has the
// commands; docs/formats.md, "AMASE files", the fields read.
#pragma once

#include <string>
#include <vector>

#include "spaplan/interop/geodesy.hpp"

namespace spaplan::interop {

struct AmaseScenarioOptions {
  // Simulation time (s) of the MissionCommand events. Negative: the time of
  // the scenario's last event (AMASE dispatches events in file order, so the
  // commands then follow the vehicles' configurations and states).
  double command_time = -1;
  // ScenarioData/ScenarioDuration (s); 0 keeps the scenario's.
  double duration = 0;
  // CMASI gives LoiterAction.Duration in milliseconds (UxAS and spaplan's
  // AutomationResponse use that), but AMASE's LoiterControl compares it with
  // its elapsed time in seconds, so it would hold 1000 times too long. True:
  // rewrite each positive Duration to whole seconds (rounded; AMASE's
  // resolution) for AMASE.
  bool loiter_seconds = true;
  // How a hold (a LoiterAction on a waypoint) ends. Duration: after its
  // Duration, counted by AMASE from the moment it captures the waypoint
  // (up to 2 turn radii early, and early or late by whatever the legs before
  // gained or lost). Release: at its planned time: the loiter is made
  // indefinite (Duration -1) and the command is sent again, from that
  // waypoint on (TurnType FlyOver there), without the loiters up to it,
  // half a loiter circle (pi Radius / Airspeed) before the planned
  // departure (not before the planned arrival): the time AMASE takes to
  // bring a circling vehicle back over the point (docs/uxas.md).
  enum class Holds { Duration, Release };
  Holds holds = Holds::Release;
};

struct AmaseScenario {
  std::string xml;
  double command_time = 0;
  std::vector<long long> vehicles;  // the vehicles commanded, in response order
  int loiters_rewritten = 0;         // LoiterAction Durations put in seconds
  int releases = 0;                  // commands added to end holds (Holds::Release)
};

// The scenario text with every MissionCommand of the response appended to its
// ScenarioEventList at options.command_time. Throws mission::InputError
// (file:line:column, element path) on malformed files, a scenario without a
// ScenarioEventList, or a command for a vehicle the scenario does not
// configure (AirVehicleConfiguration ID). XML comments are not kept.
AmaseScenario amase_scenario_with_commands(const std::string& scenario_xml, const std::string& scenario_name,
                                           const std::string& response_xml, const std::string& response_name,
                                           const AmaseScenarioOptions& options = {});

// Holds::Release for a response sent over the network instead of placed
// in a scenario (`spaplan serve --holds release`): the same rewrite that
// amase_scenario_with_commands makes, with the releases returned to be
// sent at their times by the caller.
struct AmaseRelease {
  double time = 0;  // s after the response's own command time (plan time 0)
  long long vehicle = 0;
  std::string xml;  // the MissionCommand to send then (LMCP XML, Series CMASI)
};
struct AmaseReleasedResponse {
  std::string response;                // the AutomationResponse, its holds indefinite loiters
  std::vector<AmaseRelease> releases;  // by time, then response order
};
// Throws mission::InputError (file:line:column) on a malformed response.
AmaseReleasedResponse amase_release_commands(const std::string& response_xml, const std::string& response_name);

// One AirVehicleState of a record.
struct AmaseState {
  long long vehicle = 0;
  double time = 0;  // s, simulation time the message was recorded at
  LatLon position;
  double altitude = 0;  // m
  double heading = 0;   // degrees
  double airspeed = 0;  // m/s
  long long waypoint = 0;  // CurrentWaypoint: the waypoint flown towards
  std::string mode;        // Mode: Waypoint, Loiter, FlightDirector, ...
};

// A MissionCommand seen in the run (a scenario event or one from the network).
struct AmaseCommand {
  long long vehicle = 0;
  long long command_id = 0;
  double time = 0;  // s
};

struct AmaseRecord {
  std::vector<AmaseState> states;      // by vehicle, then time
  std::vector<AmaseCommand> commands;  // by time, then file order
};

// Reads AMASE's saved record (<AMASE><ScenarioData/><ScenarioEventList>
// messages with a Time attribute). Throws mission::InputError with the
// location of a malformed message.
AmaseRecord parse_amase_record(const std::string& xml, const std::string& source = "record");
AmaseRecord read_amase_record(const std::string& path);

}  // namespace spaplan::interop
