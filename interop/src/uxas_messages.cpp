// Reading UxAS messages into the Reader's records: vehicles and entity
// states, tasks (uxas_tasks.cpp), zones, operating regions and requests.
#include <fmt/format.h>

#include "uxas_reader.hpp"

namespace spaplan::interop::detail {

using mission::InputError;
using xml::File;

void Reader::read(const File& f) {
  for (pugi::xml_node n : f.messages()) {
    const std::string type = n.name();
    if (type == "AirVehicleConfiguration" || type == "GroundVehicleConfiguration" ||
        type == "SurfaceVehicleConfiguration" || type == "EntityConfiguration") {
      vehicle_config(f, n);
    } else if (type == "AirVehicleState" || type == "GroundVehicleState" || type == "SurfaceVehicleState" ||
               type == "EntityState" || type == "RadioTowerState") {
      vehicle_state(f, n);
    } else if (type == "RadioTowerConfiguration") {
      towers_[f.id(n, "ID")] = {f.where(n), location_field(f, n, "Position"), std::nullopt};
    } else if (is_task_type(type)) {
      task(f, n);
    } else if (read_interest(f, n, interests_, warnings_)) {
      // PointOfInterest, LineOfInterest, AreaOfInterest: named by tasks.
    } else if (type == "KeepOutZone" || type == "KeepInZone") {
      zone(f, n, type == "KeepOutZone");
    } else if (type == "OperatingRegion") {
      region(f, n);
    } else if (type == "AutomationRequest" || type == "TemporalAutomationRequest" ||
               type == "UniqueAutomationRequest" || type == "ImpactAutomationRequest" ||
               type == "CoordinatedAutomationRequest") {
      request(f, n);
    } else {
      ++unknown_[type];
      // Remember task ids of unsupported task types, for a precise error
      // if the request asks for one.
      if (pugi::xml_node id = File::find(n, "TaskID")) {
        try {
          unsupported_tasks_[f.parse_integer(id)] = fmt::format("{} at {}", type, f.where(n));
        } catch (const InputError&) {
        }
      }
    }
  }
}

void Reader::vehicle_config(const File& f, pugi::xml_node n) {
  VehicleConfig c;
  c.where = f.where(n);
  c.vehicle = std::string(n.name()) != "EntityConfiguration";
  const long long id = f.id(n, "ID");
  pugi::xml_node profile;
  if (pugi::xml_node p = File::find(n, "NominalFlightProfile")) profile = f.object(p);
  if (File::find(n, "NominalSpeed")) {
    c.speed = positive(f, n, "NominalSpeed", "a speed in m/s");
  } else if (profile && File::find(profile, "Airspeed")) {
    c.speed = positive(f, profile, "Airspeed", "a speed in m/s");
  } else {
    f.fail(n, "missing <NominalSpeed> (and no NominalFlightProfile/FlightProfile/Airspeed to use instead)");
  }
  // 0 means "not given" (the nominal speed), as in the scenario format.
  c.min = non_negative(f, n, "MinimumSpeed");
  c.max = non_negative(f, n, "MaximumSpeed");
  if (c.min && *c.min > c.speed) {
    f.fail(f.require(n, "MinimumSpeed"), fmt::format("MinimumSpeed {} is above the nominal speed {}", *c.min, c.speed));
  }
  if (c.max && *c.max != 0 && *c.max < c.speed) {
    f.fail(f.require(n, "MaximumSpeed"), fmt::format("MaximumSpeed {} is below the nominal speed {}", *c.max, c.speed));
  }
  if (profile) {
    c.bank = f.optional_number(profile, "MaxBankAngle");
    if (c.bank && !(*c.bank > 0 && *c.bank < 90)) {
      f.fail(f.require(profile, "MaxBankAngle"),
             fmt::format("expected a bank angle above 0 and below 90 degrees, got {}", *c.bank));
    }
  }
  c.altitude = f.optional_number(n, "NominalAltitude");
  store(configs_, id, std::move(c), fmt::format("{} of vehicle", n.name()).c_str());
}

void Reader::vehicle_state(const File& f, pugi::xml_node n) {
  EntityPos s;
  s.where = f.where(n);
  const long long id = f.id(n, "ID");
  s.position = location_field(f, n, "Location");
  s.heading = f.optional_number(n, "Heading");
  const std::string type = n.name();
  s.vehicle = type != "EntityState" && type != "RadioTowerState";
  store(states_, id, std::move(s), fmt::format("{} of entity", n.name()).c_str());
}

void Reader::task(const File& f, pugi::xml_node n) {
  const long long id = f.id(n, "TaskID");
  store(tasks_, id, read_task(f, n, warnings_), "task");
}

void Reader::zone(const File& f, pugi::xml_node n, bool keep_out) {
  ZoneRec z;
  z.where = f.where(n);
  const long long id = f.id(n, "ZoneID");
  z.padding = non_negative(f, n, "Padding").value_or(0);
  z.affected = f.id_list(n, "AffectedAircraft");
  z.start = f.optional_number(n, "StartTime").value_or(0);
  z.end = f.optional_number(n, "EndTime").value_or(0);
  z.boundary = read_shape(f, n, "Boundary");
  store(keep_out ? keep_out_ : keep_in_, id, std::move(z), keep_out ? "keep-out zone" : "keep-in zone");
}

void Reader::region(const File& f, pugi::xml_node n) {
  RegionRec r;
  r.where = f.where(n);
  const long long id = f.id(n, "ID");
  r.keep_in = f.id_list(n, "KeepInAreas");
  r.keep_out = f.id_list(n, "KeepOutAreas");
  store(regions_, id, std::move(r), "operating region");
}

void Reader::request(const File& f, pugi::xml_node n) {
  // Wrappers carry the user's request in a field.
  const std::string type = n.name();
  if (type == "UniqueAutomationRequest" || type == "ImpactAutomationRequest" || type == "CoordinatedAutomationRequest") {
    n = f.object(f.require(n, type == "ImpactAutomationRequest" ? "TrialRequest" : "OriginalRequest"));
    const std::string inner = n.name();
    if (inner != "AutomationRequest" && inner != "TemporalAutomationRequest") {
      f.fail(n, "expected an <AutomationRequest> or <TemporalAutomationRequest>");
    }
  }
  RequestRec r;
  r.where = f.where(n);
  r.file = f.display();
  r.entities = f.id_list(n, "EntityList");
  r.tasks = f.id_list(n, "TaskList");
  r.relationships = f.text(n, "TaskRelationships");
  if (pugi::xml_node rel = File::find(n, "TaskRelationships")) r.relationships_where = f.where(rel);
  // Empty (<OperatingRegion/>, as in OpenUxAS 00_Template) or 0: none.
  if (!f.text(n, "OperatingRegion").empty()) {
    if (auto region = f.optional_integer(n, "OperatingRegion"); region && *region != 0) r.region = *region;
  }
  requests_.push_back(std::move(r));
}


}  // namespace spaplan::interop::detail
