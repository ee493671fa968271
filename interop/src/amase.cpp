#include "spaplan/interop/amase.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "spaplan/interop/lmcp.hpp"
#include "xml_util.hpp"

namespace spaplan::interop {

namespace {

using mission::InputError;

pugi::xml_node event_list(const xml::File& f) {
  const std::vector<pugi::xml_node> top = f.messages();
  if (top.size() != 1 || std::string(top[0].name()) != "AMASE") {
    throw InputError(f.display(), "expected one <AMASE> element (an AMASE scenario or record)");
  }
  return f.require(top[0], "ScenarioEventList");
}

// An event's Time attribute (s; AMASE reads a missing one as 0).
double event_time(const xml::File& f, pugi::xml_node ev) {
  const pugi::xml_attribute a = ev.attribute("Time");
  if (!a) return 0;
  char* end = nullptr;
  const double t = std::strtod(a.value(), &end);
  if (end == a.value() || *end != '\0' || !std::isfinite(t)) {
    f.fail(ev, fmt::format("Time=\"{}\" is not a finite number", a.value()));
  }
  return t;
}

std::string fixed(double v) { return fmt::format("{:.6f}", v); }

// Every LoiterAction/Duration under `copy` (a copy of `original`, read for
// located errors) from milliseconds to whole seconds; -1 (indefinite) and 0
// stay, and a hold that rounds to 0 s is dropped. Returns how many were
// rewritten or dropped.
int loiter_durations_in_seconds(const xml::File& f, pugi::xml_node original, pugi::xml_node copy) {
  int n = 0;
  std::vector<pugi::xml_node> from, to;
  for (pugi::xpath_node x : original.select_nodes(".//LoiterAction")) from.push_back(x.node());
  for (pugi::xpath_node x : copy.select_nodes(".//LoiterAction")) to.push_back(x.node());
  for (std::size_t i = 0; i < from.size() && i < to.size(); ++i) {
    const long long ms = f.integer(from[i], "Duration");
    if (ms <= 0) continue;
    const long long s = std::llround(static_cast<double>(ms) / 1000);
    // AMASE never ends a loiter of Duration 0: a hold under half a second
    // is dropped instead.
    if (s == 0)
      to[i].parent().remove_child(to[i]);
    else
      xml::File::find(to[i], "Duration").text().set(std::to_string(s).c_str());
    ++n;
  }
  return n;
}

// Holds shorter than this are left out (AMASE never ends a loiter of 0 s).
constexpr double kMinAmaseHold = 0.5;  // s

void set_duration(pugi::xml_node loiter, long long value) {
  xml::File::find(loiter, "Duration").text().set(std::to_string(value).c_str());
}

// The waypoint elements of a MissionCommand copy, by Number.
pugi::xml_node waypoint_node(pugi::xml_node mc, long long number) {
  for (pugi::xml_node wp : mc.child("WaypointList").children("Waypoint"))
    if (wp.child("Number").text().as_llong() == number) return wp;
  return {};
}

struct Event {
  double time = 0;
  pugi::xml_node node;  // in a scratch document
};

// Holds::Release: the copy's holds become indefinite loiters, and for each
// hold a copy of the command that starts at its waypoint, at the planned
// departure, without the loiters up to it.
void add_releases(const std::string& name, pugi::xml_node mc, double at, pugi::xml_document& scratch,
                  std::vector<Event>& events) {
  std::ostringstream text;
  mc.print(text);
  const std::vector<LmcpMissionCommand> parsed = parse_automation_response(text.str(), name);
  const std::vector<LmcpWaypoint> route = route_of(parsed.front());
  if (route.empty()) return;
  // Distances only: any tangent plane near the route will do.
  const LocalFrame frame(route.front().position.lat, route.front().position.lon);
  const std::vector<Stop> times = timeline(route, frame, at);
  std::vector<std::size_t> holds;
  for (std::size_t i = 0; i < route.size(); ++i) {
    pugi::xml_node wp = waypoint_node(mc, route[i].number);
    pugi::xml_node loiter = wp.child("VehicleActionList").child("LoiterAction");
    if (!loiter) continue;
    if (times[i].depart - times[i].arrive < kMinAmaseHold) {
      wp.child("VehicleActionList").remove_child(loiter);
    } else {
      set_duration(loiter, -1);
      holds.push_back(i);
    }
  }
  for (std::size_t h : holds) {
    pugi::xml_node copy = scratch.append_copy(mc);
    copy.child("FirstWaypoint").text().set(std::to_string(route[h].number).c_str());
    for (std::size_t j = 0; j <= h; ++j) {
      pugi::xml_node actions = waypoint_node(copy, route[j].number).child("VehicleActionList");
      while (pugi::xml_node l = actions.child("LoiterAction")) actions.remove_child(l);
    }
    // Back over the point by fly-over capture (within a turn radius, the
    // point behind): for a vehicle circling the point that depends on
    // nothing but the circle, so it takes the same time wherever on the
    // circle the release finds it, half a circle (measured, docs/uxas.md).
    // TurnShort's capture would depend on the bearing to the next
    // waypoint, and so on where the vehicle is. Released that much early.
    pugi::xml_node first = waypoint_node(copy, route[h].number);
    if (pugi::xml_node turn = first.child("TurnType")) {
      turn.text().set("FlyOver");
    } else {
      first.append_child("TurnType").text().set("FlyOver");
    }
    const LmcpLoiter& l = *route[h].loiter;
    const double back = l.airspeed > 0 && l.radius > 0 ? std::numbers::pi * l.radius / l.airspeed : 0;
    events.push_back({std::max(times[h].arrive, times[h].depart - back), copy});
  }
}

// The MissionCommands of a response (an AutomationResponse or bare
// MissionCommands) among `top`, its top-level elements (of f's document or
// of a copy of it).
std::vector<pugi::xml_node> mission_commands(const xml::File& f, const std::vector<pugi::xml_node>& top) {
  std::vector<pugi::xml_node> commands;
  for (pugi::xml_node n : top) {
    const std::string type = n.name();
    if (type == "MissionCommand") {
      commands.push_back(n);
    } else if (type == "AutomationResponse") {
      if (pugi::xml_node list = xml::File::find(n, "MissionCommandList"))
        for (pugi::xml_node mc : list.children("MissionCommand")) commands.push_back(mc);
    } else {
      f.fail(n, "expected an AutomationResponse or a MissionCommand");
    }
  }
  if (commands.empty()) throw InputError(f.display(), "no MissionCommand to fly");
  return commands;
}

}  // namespace

AmaseScenario amase_scenario_with_commands(const std::string& scenario_xml, const std::string& scenario_name,
                                           const std::string& response_xml, const std::string& response_name,
                                           const AmaseScenarioOptions& options) {
  if (!(options.duration >= 0) || !std::isfinite(options.duration)) {
    throw InputError("--duration", "expected a non-negative finite number of seconds");
  }
  const xml::File scenario = xml::File::parse(scenario_xml, scenario_name);
  const pugi::xml_node events = event_list(scenario);
  // AMASE dispatches events in file order, each no earlier than the one
  // before it: the effective time of the last event is the running maximum.
  double last = 0;
  std::set<long long> configured;
  for (pugi::xml_node ev : events.children()) {
    if (ev.type() != pugi::node_element) continue;
    last = std::max(last, event_time(scenario, ev));
    if (std::string(ev.name()) == "AirVehicleConfiguration") configured.insert(scenario.id(ev, "ID"));
  }
  const double at = options.command_time < 0 ? last : options.command_time;
  if (!std::isfinite(at)) throw InputError("--command-time", "expected a finite number of seconds");

  const xml::File response = xml::File::parse(response_xml, response_name);
  const std::vector<pugi::xml_node> commands = mission_commands(response, response.messages());

  pugi::xml_document out;
  out.reset(scenario.doc());
  pugi::xml_node amase = out.child("AMASE");
  pugi::xml_node data = amase.child("ScenarioData");
  if (!data) data = amase.prepend_child("ScenarioData");
  if (options.duration > 0) {
    pugi::xml_node d = data.child("ScenarioDuration");
    if (!d) d = data.append_child("ScenarioDuration");
    d.text().set(fixed(options.duration).c_str());
  }
  pugi::xml_node out_events = amase.child("ScenarioEventList");
  AmaseScenario result;
  result.command_time = at;
  pugi::xml_document scratch;
  std::vector<Event> added;
  for (pugi::xml_node mc : commands) {
    const long long vehicle = response.id(mc, "VehicleID");
    if (!configured.contains(vehicle)) {
      response.fail(mc, fmt::format("vehicle {} has no AirVehicleConfiguration in {}", vehicle, scenario_name));
    }
    pugi::xml_node copy = scratch.append_copy(mc);
    added.push_back({at, copy});
    if (options.holds == AmaseScenarioOptions::Holds::Release) {
      add_releases(response_name, copy, at, scratch, added);
    } else if (options.loiter_seconds) {
      result.loiters_rewritten += loiter_durations_in_seconds(response, mc, copy);
    }
    result.vehicles.push_back(vehicle);
  }
  result.releases = static_cast<int>(added.size() - result.vehicles.size());
  // AMASE delivers events in file order, none before the one above it.
  std::stable_sort(added.begin(), added.end(), [](const Event& a, const Event& b) { return a.time < b.time; });
  for (const Event& ev : added) {
    pugi::xml_node copy = out_events.append_copy(ev.node);
    copy.remove_attribute("Time");
    copy.append_attribute("Time").set_value(fixed(ev.time).c_str());
  }
  std::ostringstream text;
  out.save(text, "  ", pugi::format_indent, pugi::encoding_utf8);
  result.xml = text.str();
  return result;
}

AmaseReleasedResponse amase_release_commands(const std::string& response_xml, const std::string& response_name) {
  const xml::File response = xml::File::parse(response_xml, response_name);
  pugi::xml_document out;
  out.reset(response.doc());
  std::vector<pugi::xml_node> top;
  for (pugi::xml_node n : out.children())
    if (n.type() == pugi::node_element) top.push_back(n);
  pugi::xml_document scratch;
  std::vector<Event> events;
  // The copy has the original's structure: its errors are reported against
  // the original (a bad element fails before anything is rewritten).
  mission_commands(response, response.messages());
  for (pugi::xml_node mc : mission_commands(response, top)) add_releases(response_name, mc, 0, scratch, events);
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.time < b.time; });
  AmaseReleasedResponse r;
  std::ostringstream text;
  out.save(text, "  ", pugi::format_indent | pugi::format_no_declaration, pugi::encoding_utf8);
  r.response = text.str();
  for (const Event& ev : events) {
    std::ostringstream mc;
    ev.node.print(mc, "  ", pugi::format_indent, pugi::encoding_utf8);
    r.releases.push_back({ev.time, ev.node.child("VehicleID").text().as_llong(), mc.str()});
  }
  return r;
}

namespace {

AmaseRecord read_record(const xml::File& f) {
  AmaseRecord r;
  for (pugi::xml_node ev : event_list(f).children()) {
    if (ev.type() != pugi::node_element) continue;
    const std::string type = ev.name();
    if (type == "AirVehicleState") {
      AmaseState s;
      s.vehicle = f.id(ev, "ID");
      s.time = event_time(f, ev);
      const pugi::xml_node loc = f.object(f.require(ev, "Location"));
      s.position = {f.number(loc, "Latitude"), f.number(loc, "Longitude")};
      s.altitude = f.optional_number(loc, "Altitude").value_or(0);
      s.heading = f.optional_number(ev, "Heading").value_or(0);
      s.airspeed = f.optional_number(ev, "Airspeed").value_or(0);
      s.waypoint = f.optional_integer(ev, "CurrentWaypoint").value_or(0);
      s.mode = f.text(ev, "Mode");
      r.states.push_back(std::move(s));
    } else if (type == "MissionCommand") {
      r.commands.push_back({f.id(ev, "VehicleID"), f.optional_integer(ev, "CommandID").value_or(0), event_time(f, ev)});
    }
  }
  std::stable_sort(r.states.begin(), r.states.end(), [](const AmaseState& a, const AmaseState& b) {
    return a.vehicle != b.vehicle ? a.vehicle < b.vehicle : a.time < b.time;
  });
  std::stable_sort(r.commands.begin(), r.commands.end(),
                   [](const AmaseCommand& a, const AmaseCommand& b) { return a.time < b.time; });
  return r;
}

}  // namespace

AmaseRecord parse_amase_record(const std::string& text, const std::string& source) {
  return read_record(xml::File::parse(text, source));
}

AmaseRecord read_amase_record(const std::string& path) { return read_record(xml::File::load(path, path)); }

}  // namespace spaplan::interop
