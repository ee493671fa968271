#include "spaplan/interop/lmcp.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "xml_util.hpp"

namespace spaplan::interop {

namespace {

using mission::InputError;
using mission::Point;

constexpr double kGravity = 9.80665;  // m/s^2
// A LoiterAction's Duration is whole milliseconds, and one of 0 never ends
// in AMASE (LoiterControl ends a loiter only when its Duration is above 0):
// a hold that rounds to under 1 ms is not written (the vehicle leaves at
// most half a millisecond early).
constexpr long long kMinLoiterMs = 1;

long long integer_id(const std::string& id, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(id.c_str(), &end, 10);
  if (id.empty() || end != id.c_str() + id.size() || errno == ERANGE || v <= 0) {
    throw InputError(what, fmt::format("LMCP ids are positive integers, got \"{}\"", id));
  }
  return v;
}

// Turn radius of a coordinated turn at speed v and bank angle b.
double turn_radius(double speed, double bank_deg) {
  return speed * speed / (kGravity * std::tan(bank_deg * std::numbers::pi / 180));
}

void text_child(pugi::xml_node parent, const char* name, const std::string& value) {
  parent.append_child(name).text().set(value.c_str());
}
// Ten significant digits: far below LMCP's real32 fields, and speeds that
// reproduce the plan's times to ~1e-9 relative.
void number_child(pugi::xml_node parent, const char* name, double v) {
  text_child(parent, name, fmt::format("{:.10g}", v));
}
// 1e-10 degree (about 10 micrometres) resolution.
void degrees_child(pugi::xml_node parent, const char* name, double v) {
  text_child(parent, name, fmt::format("{:.10f}", v));
}
void integer_child(pugi::xml_node parent, const char* name, long long v) { text_child(parent, name, std::to_string(v)); }

pugi::xml_node object(pugi::xml_node parent, const char* type) {
  pugi::xml_node n = parent.append_child(type);
  n.append_attribute("Series").set_value("CMASI");
  return n;
}

void id_list(pugi::xml_node parent, const char* name, const std::vector<long long>& ids) {
  pugi::xml_node list = parent.append_child(name);
  for (long long id : ids) integer_child(list, "int64", id);
}

void location3d(pugi::xml_node field, LatLon g, double altitude) {
  pugi::xml_node loc = object(field, "Location3D");
  degrees_child(loc, "Latitude", g.lat);
  degrees_child(loc, "Longitude", g.lon);
  number_child(loc, "Altitude", altitude);
  text_child(loc, "AltitudeType", "MSL");
}

}  // namespace

std::vector<Stop> stops_of(const schedule::VehiclePlan& vp) {
  std::vector<Stop> out;
  for (const schedule::Waypoint& w : vp.waypoints) {
    if (w.kind == "loiter") {
      // A pattern flown while waiting: the vehicle holds at the stop before.
      if (!out.empty()) out.back().depart = std::max(out.back().depart, w.t);
      continue;
    }
    const Point p{w.x, w.y};
    if (!out.empty() && mission::distance(out.back().position, p) < 1e-6) {
      out.back().depart = std::max(out.back().depart, w.t);
    } else {
      out.push_back({p, w.t, w.t, {}});
    }
    if (w.kind == "task" && !w.task.empty()) {
      auto& tasks = out.back().tasks;
      if (std::find(tasks.begin(), tasks.end(), w.task) == tasks.end()) tasks.push_back(w.task);
    }
  }
  return out;
}

std::string write_automation_response(const mission::Scenario& s, const schedule::Plan& plan, const LmcpOptions& options) {
  const LocalFrame frame = LocalFrame::of(s);
  pugi::xml_document doc;
  pugi::xml_node response = object(doc, "AutomationResponse");
  pugi::xml_node commands = response.append_child("MissionCommandList");
  long long command_id = options.first_command_id;
  for (const schedule::VehiclePlan& vp : plan.vehicles) {
    const auto veh = std::find_if(s.vehicles.begin(), s.vehicles.end(), [&](const auto& v) { return v.id == vp.id; });
    if (veh == s.vehicles.end()) throw InputError("plan", fmt::format("vehicle \"{}\" is not in the scenario", vp.id));
    const long long vehicle_id = integer_id(vp.id, fmt::format("vehicle \"{}\"", vp.id));
    std::vector<Stop> stops = stops_of(vp);
    if (stops.empty()) stops.push_back({veh->position, veh->start_time, veh->start_time, {}});

    pugi::xml_node mc = object(commands, "MissionCommand");
    integer_child(mc, "CommandID", command_id++);
    integer_child(mc, "VehicleID", vehicle_id);
    mc.append_child("VehicleActionList");
    text_child(mc, "Status", "Pending");
    pugi::xml_node list = mc.append_child("WaypointList");
    for (std::size_t k = 0; k < stops.size(); ++k) {
      const Stop& st = stops[k];
      const long long number = static_cast<long long>(k) + 1;
      double speed = veh->speed;
      if (k > 0) {
        const double leg = mission::distance(stops[k - 1].position, st.position);
        const double dt = st.arrive - stops[k - 1].depart;
        if (leg > 0 && dt > 0) speed = leg / dt;
      }
      std::vector<long long> tasks;
      for (const std::string& t : st.tasks) tasks.push_back(integer_id(t, fmt::format("task \"{}\"", t)));

      pugi::xml_node wp = object(list, "Waypoint");
      const LatLon g = frame.to_geodetic(st.position);
      degrees_child(wp, "Latitude", g.lat);
      degrees_child(wp, "Longitude", g.lon);
      number_child(wp, "Altitude", veh->altitude);
      text_child(wp, "AltitudeType", "MSL");
      integer_child(wp, "Number", number);
      integer_child(wp, "NextWaypoint", k + 1 < stops.size() ? number + 1 : number);
      number_child(wp, "Speed", speed);
      text_child(wp, "SpeedType", "Airspeed");
      number_child(wp, "ClimbRate", 0);
      text_child(wp, "TurnType", "TurnShort");
      pugi::xml_node actions = wp.append_child("VehicleActionList");
      const long long hold_ms = std::llround((st.depart - st.arrive) * 1000);
      if (hold_ms >= kMinLoiterMs) {
        pugi::xml_node loiter = object(actions, "LoiterAction");
        id_list(loiter, "AssociatedTaskList", tasks);
        text_child(loiter, "LoiterType", "Circular");
        number_child(loiter, "Radius", turn_radius(veh->speed, veh->max_bank));
        number_child(loiter, "Axis", 0);
        number_child(loiter, "Length", 0);
        text_child(loiter, "Direction", "VehicleDefault");
        integer_child(loiter, "Duration", hold_ms);
        number_child(loiter, "Airspeed", veh->speed);
        location3d(loiter.append_child("Location"), g, veh->altitude);
      }
      integer_child(wp, "ContingencyWaypointA", 0);
      integer_child(wp, "ContingencyWaypointB", 0);
      id_list(wp, "AssociatedTasks", tasks);
    }
    integer_child(mc, "FirstWaypoint", 1);
  }
  response.append_child("VehicleCommandList");
  pugi::xml_node info = response.append_child("Info");
  auto pair = [&](const char* key, const std::string& value) {
    pugi::xml_node kv = object(info, "KeyValuePair");
    text_child(kv, "Key", key);
    text_child(kv, "Value", value);
  };
  pair("Planner", "spaplan");
  pair("Scenario", plan.scenario);
  pair("Method", plan.method);
  pair("Objective", mission::to_string(plan.objective));
  pair("Cost", fmt::format("{}", plan.cost));
  pair("Status", schedule::to_string(plan.status));

  std::ostringstream out;
  doc.save(out, "  ", pugi::format_indent | pugi::format_no_declaration, pugi::encoding_utf8);
  return out.str();
}

std::string wrap_unique_response(const std::string& automation_response_xml, long long response_id) {
  pugi::xml_document inner;
  if (!inner.load_string(automation_response_xml.c_str()) ||
      std::string(inner.document_element().name()) != "AutomationResponse") {
    throw InputError("AutomationResponse", "expected the XML of one AutomationResponse");
  }
  pugi::xml_document doc;
  pugi::xml_node unique = doc.append_child("UniqueAutomationResponse");
  unique.append_attribute("Series").set_value("UXTASK");
  integer_child(unique, "ResponseID", response_id);
  unique.append_child("OriginalResponse").append_copy(inner.document_element());
  unique.append_child("FinalStates");
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_indent | pugi::format_no_declaration, pugi::encoding_utf8);
  return out.str();
}

namespace {

LmcpMissionCommand read_command(const xml::File& f, pugi::xml_node mc) {
  LmcpMissionCommand c;
  c.command_id = f.optional_integer(mc, "CommandID").value_or(0);
  c.vehicle_id = f.id(mc, "VehicleID");
  c.first_waypoint = f.integer(mc, "FirstWaypoint");
  std::set<long long> used;
  for (pugi::xml_node wp : f.require(mc, "WaypointList").children()) {
    if (wp.type() != pugi::node_element) continue;
    if (std::string(wp.name()) != "Waypoint") f.fail(wp, "expected a <Waypoint>");
    LmcpWaypoint w;
    w.number = f.integer(wp, "Number");
    if (!used.insert(w.number).second) f.fail(wp, fmt::format("waypoint number {} is used twice", w.number));
    w.next = f.integer(wp, "NextWaypoint");
    w.position = {f.number(wp, "Latitude"), f.number(wp, "Longitude")};
    w.altitude = f.optional_number(wp, "Altitude").value_or(0);
    w.speed = f.optional_number(wp, "Speed").value_or(0);
    w.tasks = f.id_list(wp, "AssociatedTasks");
    if (pugi::xml_node actions = xml::File::find(wp, "VehicleActionList")) {
      for (pugi::xml_node a : actions.children("LoiterAction")) {
        LmcpLoiter l;
        l.type = f.text(a, "LoiterType");
        l.radius = f.optional_number(a, "Radius").value_or(0);
        l.airspeed = f.optional_number(a, "Airspeed").value_or(0);
        l.duration_ms = std::llround(f.number(a, "Duration"));
        const pugi::xml_node loc = f.object(f.require(a, "Location"));
        l.location = {f.number(loc, "Latitude"), f.number(loc, "Longitude")};
        l.tasks = f.id_list(a, "AssociatedTaskList");
        w.loiter = l;
      }
    }
    c.waypoints.push_back(std::move(w));
  }
  return c;
}

void read_response(const xml::File& f, pugi::xml_node n, std::vector<LmcpMissionCommand>& out) {
  const std::string type = n.name();
  if (type == "MissionCommand") {
    out.push_back(read_command(f, n));
  } else if (type == "AutomationResponse") {
    if (pugi::xml_node list = xml::File::find(n, "MissionCommandList")) {
      for (pugi::xml_node mc : list.children())
        if (mc.type() == pugi::node_element) read_response(f, mc, out);
    }
  } else if (type == "UniqueAutomationResponse" || type == "TemporalUniqueAutomationResponse") {
    read_response(f, f.object(f.require(n, "OriginalResponse")), out);
  } else {
    f.fail(n, "expected an AutomationResponse or a MissionCommand");
  }
}

}  // namespace

std::vector<LmcpMissionCommand> parse_automation_response(const std::string& text, const std::string& source) {
  const xml::File f = xml::File::parse(text, source);
  std::vector<LmcpMissionCommand> out;
  for (pugi::xml_node n : f.messages()) read_response(f, n, out);
  return out;
}

std::vector<LmcpMissionCommand> read_automation_response(const std::string& path) {
  const xml::File f = xml::File::load(path, path);
  std::vector<LmcpMissionCommand> out;
  for (pugi::xml_node n : f.messages()) read_response(f, n, out);
  return out;
}

std::vector<LmcpWaypoint> route_of(const LmcpMissionCommand& mc) {
  const std::string where = fmt::format("MissionCommand {} (vehicle {})", mc.command_id, mc.vehicle_id);
  std::map<long long, const LmcpWaypoint*> by_number;
  for (const auto& w : mc.waypoints) by_number[w.number] = &w;
  std::vector<LmcpWaypoint> out;
  std::set<long long> seen;
  long long at = mc.first_waypoint;
  while (true) {
    auto it = by_number.find(at);
    if (it == by_number.end()) throw InputError(where, fmt::format("no waypoint number {}", at));
    if (!seen.insert(at).second) throw InputError(where, fmt::format("the route loops back to waypoint {}", at));
    out.push_back(*it->second);
    if (it->second->next == at) break;
    at = it->second->next;
  }
  return out;
}

std::vector<Stop> timeline(const std::vector<LmcpWaypoint>& route, const LocalFrame& frame, double start_time) {
  std::vector<Stop> out;
  for (const LmcpWaypoint& w : route) {
    Stop st;
    st.position = frame.to_local(w.position);
    st.arrive = start_time;
    if (!out.empty()) {
      const double leg = mission::distance(out.back().position, st.position);
      if (leg > 0 && !(w.speed > 0)) {
        throw InputError(fmt::format("waypoint {}", w.number), "a leg of positive length needs a Speed above 0");
      }
      st.arrive = out.back().depart + (leg > 0 ? leg / w.speed : 0);
    }
    st.depart = st.arrive + (w.loiter ? static_cast<double>(w.loiter->duration_ms) / 1000 : 0);
    for (long long t : w.tasks) st.tasks.push_back(std::to_string(t));
    out.push_back(std::move(st));
  }
  return out;
}

}  // namespace spaplan::interop
