// Task messages -> TaskRec, and the geometry IMPACT tasks name by id.
// Each type follows what its OpenUxAS task service (src/cpp/Tasks/
// *TaskService.cpp) hands the assignment: the option's start and end
// location and its cost. docs/formats.md, "Task types", lists every type,
// the UxAS behaviour followed and each simplification.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "uxas_records.hpp"

namespace spaplan::interop::detail {

namespace {

using mission::InputError;
using mission::TaskKind;
using xml::File;

// An optional number where an empty element (<StandoffDistance/>, as in the
// UxAS examples) means "not given".
std::optional<double> optional_value(const File& f, pugi::xml_node n, const char* name) {
  const pugi::xml_node c = File::find(n, name);
  if (!c || std::string(c.child_value()).find_first_not_of(" \t\r\n") == std::string::npos) return std::nullopt;
  return f.parse_number(c);
}

// An id field where 0 (or an empty element) means "none".
std::optional<long long> optional_ref(const File& f, pugi::xml_node n, const char* name) {
  const pugi::xml_node c = File::find(n, name);
  if (!c || std::string(c.child_value()).find_first_not_of(" \t\r\n") == std::string::npos) return std::nullopt;
  const long long v = f.parse_integer(c);
  if (v < 0) f.fail(c, fmt::format("expected an id of at least 0, got {}", v));
  if (v == 0) return std::nullopt;
  return v;
}

long long required_ref(const File& f, pugi::xml_node n, const char* name) { return f.id(n, name); }

void view_angles(const File&, pugi::xml_node n, TaskRec& t) {
  for (pugi::xml_node list : n.children("ViewAngleList"))
    for (pugi::xml_node w : list.children())
      if (w.type() == pugi::node_element) t.view_constraints = true;
}

// DwellTime is int64 milliseconds (CMASI 3); empty means 0.
std::optional<double> dwell_seconds(const File& f, pugi::xml_node n) {
  auto ms = optional_value(f, n, "DwellTime");
  if (ms && *ms < 0) f.fail(f.require(n, "DwellTime"), fmt::format("expected a value of at least 0, got {}", *ms));
  if (ms) return *ms / 1000;
  return std::nullopt;
}

void point_search(const File& f, pugi::xml_node n, TaskRec& t) {
  t.kind = TaskKind::Point;
  t.points.push_back(location_field(f, n, "SearchLocation").at);
  t.duration = dwell_seconds(f, n);
  if (optional_value(f, n, "StandoffDistance").value_or(0) != 0) t.view_constraints = true;
}

void loiter_task(const File& f, pugi::xml_node n, TaskRec& t) {
  t.kind = TaskKind::Loiter;
  const pugi::xml_node action = f.object(f.require(n, "DesiredAction"));
  if (std::string(action.name()) != "LoiterAction") f.fail(action, "expected a <LoiterAction>");
  t.points.push_back(location_field(f, action, "Location").at);
  t.radius = non_negative(f, action, "Radius").value_or(0);
  if (auto ms = f.optional_number(action, "Duration")) {
    if (*ms < 0)
      f.fail(f.require(action, "Duration"), "a negative Duration means loitering forever, so the task would never end");
    if (*ms > 0) t.duration = *ms / 1000;  // 0: one orbit (the scenario default)
  }
}

// The point searched: SearchLocationID (above 0) names a point of
// interest, else (UxAS: 0) the SearchLocation field.
void search_location(const File& f, pugi::xml_node n, TaskRec& t) {
  t.point_ref = optional_ref(f, n, "SearchLocationID");
  if (!t.point_ref) {
    if (!has_object(n, "SearchLocation"))
      f.fail(n, "expected a SearchLocationID above 0 or a <SearchLocation><Location3D>");
    t.points.push_back(location_field(f, n, "SearchLocation").at);
  }
}

// ImpactPointSearchTaskService: the point of interest when SearchLocationID
// is set, else SearchLocation; with a DesiredAction the vehicle flies its
// LoiterAction there (its location, radius and duration).
void impact_point_search(const File& f, pugi::xml_node n, TaskRec& t, std::vector<std::string>& warnings) {
  t.kind = TaskKind::Point;
  search_location(f, n, t);
  t.duration = dwell_seconds(f, n);
  if (optional_value(f, n, "StandoffDistance").value_or(0) != 0) t.view_constraints = true;
  if (!has_object(n, "DesiredAction")) return;
  const pugi::xml_node action = f.object(f.require(n, "DesiredAction"));
  if (std::string(action.name()) != "LoiterAction") f.fail(action, "expected a <LoiterAction>");
  if (has_object(action, "Location")) {
    t.points.assign(1, location_field(f, action, "Location").at);
    t.point_ref.reset();  // the action's location is where the vehicle flies
  } else {
    warnings.push_back(fmt::format(
        "ImpactPointSearchTask at {}: its LoiterAction has no <Location>; the search location is used", t.where));
  }
  const double radius = optional_value(f, action, "Radius").value_or(0);
  const double ms = optional_value(f, action, "Duration").value_or(0);
  if (radius < 0) f.fail(f.require(action, "Radius"), fmt::format("expected a value of at least 0, got {}", radius));
  if (ms > 0) {
    t.kind = TaskKind::Loiter;
    t.radius = radius;
    t.duration = ms / 1000;
  } else if (ms < 0) {
    warnings.push_back(
        fmt::format("ImpactPointSearchTask at {}: its LoiterAction loiters forever (Duration {}); only the "
                    "arrival is planned",
                    t.where, ms));
  }
}

void line_search(const File& f, pugi::xml_node n, TaskRec& t) {
  t.kind = TaskKind::Line;
  const pugi::xml_node list = f.require(n, "PointList");
  t.points = location_list(f, list);
  if (t.points.size() < 2) f.fail(list, fmt::format("expected at least 2 points, got {}", t.points.size()));
}

// A task whose position is another entity's (a target, a supported
// vehicle): UxAS's DynamicTaskServiceBase makes an option that starts and
// ends at the entity's latest position, with cost 0, then follows it until
// the next request. spaplan plans the arrival at its position at import.
void entity_task(const File& f, pugi::xml_node n, TaskRec& t, const char* field, const char* model) {
  t.kind = TaskKind::Point;
  t.entity_ref = required_ref(f, n, field);
  t.duration = 0;
  t.simplification = model;
}

}  // namespace

bool is_task_type(const std::string& type) {
  static const char* const kTypes[] = {"PointSearchTask",       "LineSearchTask",
                                       "AreaSearchTask",        "LoiterTask",
                                       "MustFlyTask",           "AngledAreaSearchTask",
                                       "ImpactPointSearchTask", "ImpactLineSearchTask",
                                       "PatternSearchTask",     "WatchTask",
                                       "MultiVehicleWatchTask", "EscortTask",
                                       "BlockadeTask",          "CordonTask",
                                       "CommRelayTask",         "RendezvousTask"};
  for (const char* t : kTypes)
    if (type == t) return true;
  return false;
}

const char* supported_task_types() {
  return "PointSearchTask, LineSearchTask, AreaSearchTask, LoiterTask, MustFlyTask, AngledAreaSearchTask, "
         "ImpactPointSearchTask, ImpactLineSearchTask, PatternSearchTask, WatchTask, MultiVehicleWatchTask, "
         "EscortTask, "
         "BlockadeTask, CordonTask, CommRelayTask, RendezvousTask";
}

TaskRec read_task(const File& f, pugi::xml_node n, std::vector<std::string>& warnings) {
  TaskRec t;
  t.where = f.where(n);
  t.type = n.name();
  t.eligible = f.id_list(n, "EligibleEntities");
  const std::string& ty = t.type;
  if (ty == "PointSearchTask") {
    point_search(f, n, t);
  } else if (ty == "LineSearchTask") {
    line_search(f, n, t);
  } else if (ty == "AreaSearchTask") {
    t.kind = TaskKind::Area;
    t.area = read_shape(f, n, "SearchArea");
  } else if (ty == "LoiterTask") {
    loiter_task(f, n, t);
  } else if (ty == "MustFlyTask") {
    t.kind = TaskKind::Point;
    t.points.push_back(location_field(f, n, "Position").at);
    t.duration = 0;
  } else if (ty == "ImpactPointSearchTask") {
    impact_point_search(f, n, t, warnings);
  } else if (ty == "ImpactLineSearchTask") {
    t.kind = TaskKind::Line;
    t.line_ref = required_ref(f, n, "LineID");
  } else if (ty == "AngledAreaSearchTask") {
    t.kind = TaskKind::Area;
    t.area_ref = required_ref(f, n, "SearchAreaID");
    const double angle = optional_value(f, n, "SweepAngle").value_or(0);
    if (angle != 0 || has_object(n, "StartPoint")) {
      t.simplification = fmt::format(
          "its SweepAngle ({} degrees) and StartPoint are not followed: the area is swept "
          "like an AreaSearchTask",
          angle);
    }
  } else if (ty == "PatternSearchTask") {
    // UxAS: SearchLocationID 0 means the SearchLocation field.
    t.kind = TaskKind::Area;
    search_location(f, n, t);
    t.pattern = f.text(n, "Pattern");
    if (t.pattern.empty()) t.pattern = "Spiral";
    if (t.pattern != "Spiral" && t.pattern != "Sector" && t.pattern != "Sweep") {
      f.fail(f.require(n, "Pattern"), fmt::format("expected Spiral, Sector or Sweep, got \"{}\"", t.pattern));
    }
    t.pattern_extent = optional_value(f, n, "Extent").value_or(0);
    if (*t.pattern_extent < 0)
      f.fail(f.require(n, "Extent"), fmt::format("expected a value of at least 0, got {}", *t.pattern_extent));
  } else if (ty == "WatchTask" || ty == "MultiVehicleWatchTask") {
    entity_task(f, n, t, "WatchedEntityID",
                "the watched entity may move; UxAS then circles over it until the next request");
    t.number_vehicles = f.optional_integer(n, "NumberVehicles").value_or(1);
  } else if (ty == "EscortTask") {
    entity_task(
        f, n, t, "SupportedEntityID",
        "the escorted entity moves; UxAS then keeps StandoffDistance ahead of it (behind if negative) along its route");
    t.standoff = optional_value(f, n, "StandoffDistance").value_or(0);
  } else if (ty == "BlockadeTask") {
    entity_task(f, n, t, "BlockedEntityID",
                "the blocked entity may move; UxAS then places the blockers StandoffDistance in front of it, towards "
                "the ProtectedLocation");
    t.number_vehicles = f.optional_integer(n, "NumberVehicles").value_or(1);
  } else if (ty == "CordonTask") {
    t.kind = TaskKind::Point;
    t.points.push_back(location_field(f, n, "CordonLocation").at);
    t.duration = 0;
    t.simplification =
        "UxAS sends vehicles to the road exits StandoffDistance around the CordonLocation, found on its "
        "road map; spaplan plans one visit to the CordonLocation";
  } else if (ty == "CommRelayTask") {
    entity_task(f, n, t, "SupportedEntityID",
                "the supported entity may move; UxAS then keeps the relay half way between it and the tower");
    t.tower_ref = required_ref(f, n, "TowerID");
  } else {  // RendezvousTask
    t.kind = TaskKind::Point;
    t.duration = 0;
    pugi::xml_node state;
    for (pugi::xml_node list : n.children("RendezvousStates"))
      for (pugi::xml_node c : list.children())
        if (c.type() == pugi::node_element && !state) state = c;
    if (state) {
      t.points.push_back(location_field(f, state, "PlanningPosition").at);
    } else {
      t.points.push_back(location_field(f, n, "Location").at);
    }
    t.simplification = fmt::format(
        "UxAS makes its {} participants arrive together, each at its own PlanningPosition; "
        "spaplan plans one visit to the first position",
        f.optional_integer(n, "NumberOfParticipants").value_or(0));
  }
  if (f.text(n, "Required") == "false") {
    warnings.push_back(fmt::format("task {} ({}) has Required false; it is planned like every other task",
                                   f.text(n, "TaskID"), t.where));
  }
  view_angles(f, n, t);
  return t;
}

bool read_interest(const File& f, pugi::xml_node n, Interests& into, std::vector<std::string>& warnings) {
  const std::string type = n.name();
  auto dup = [&](const char* what, long long id, const std::string& before) {
    warnings.push_back(
        fmt::format("{} {} is defined twice ({} and {}); using the later one", what, id, before, f.where(n)));
  };
  if (type == "PointOfInterest") {
    const long long id = f.id(n, "PointID");
    if (auto it = into.points.find(id); it != into.points.end()) dup("PointOfInterest", id, it->second.first);
    into.points[id] = {f.where(n), location_field(f, n, "Location")};
  } else if (type == "LineOfInterest") {
    const long long id = f.id(n, "LineID");
    const pugi::xml_node list = f.require(n, "Line");
    std::vector<LatLon> line = location_list(f, list);
    if (line.size() < 2) f.fail(list, fmt::format("expected at least 2 points, got {}", line.size()));
    if (auto it = into.lines.find(id); it != into.lines.end()) dup("LineOfInterest", id, it->second.first);
    into.lines[id] = {f.where(n), std::move(line)};
  } else if (type == "AreaOfInterest") {
    const long long id = f.id(n, "AreaID");
    if (auto it = into.areas.find(id); it != into.areas.end()) dup("AreaOfInterest", id, it->second.first);
    into.areas[id] = {f.where(n), read_shape(f, n, "Area")};
  } else {
    return false;
  }
  return true;
}

namespace {

// `p` moved `d` metres along `heading` (degrees clockwise from north).
LatLon moved(LatLon p, double heading, double d) {
  const LocalFrame frame(p.lat, p.lon, 0);
  const double th = heading * std::numbers::pi / 180;
  return frame.to_geodetic({d * std::sin(th), d * std::cos(th)});
}

const EntityPos& entity(long long task, const TaskRec& t, long long id, const std::map<long long, EntityPos>& entities,
                        const char* field) {
  auto it = entities.find(id);
  if (it == entities.end()) {
    throw InputError(t.where,
                     fmt::format("{} {}: its {} is {}, but no entity state (AirVehicleState, EntityState, ...) has "
                                 "ID {}",
                                 t.type, task, field, id, id));
  }
  return it->second;
}

}  // namespace

void resolve_task(long long id, TaskRec& t, const Interests& in, const std::map<long long, EntityPos>& entities,
                  double swath, std::vector<std::string>& warnings) {
  if (t.point_ref) {
    auto it = in.points.find(*t.point_ref);
    if (it == in.points.end()) {
      throw InputError(t.where,
                       fmt::format("{} {}: SearchLocationID {} names no PointOfInterest (no PointOfInterest has "
                                   "PointID {})",
                                   t.type, id, *t.point_ref, *t.point_ref));
    }
    t.points.assign(1, it->second.second.at);
  }
  if (t.line_ref) {
    auto it = in.lines.find(*t.line_ref);
    if (it == in.lines.end()) {
      throw InputError(
          t.where, fmt::format("{} {}: LineID {} names no LineOfInterest (no LineOfInterest has LineID {})", t.type, id,
                               *t.line_ref, *t.line_ref));
    }
    t.points = it->second.second;
  }
  if (t.area_ref) {
    auto it = in.areas.find(*t.area_ref);
    if (it == in.areas.end()) {
      throw InputError(t.where,
                       fmt::format("{} {}: SearchAreaID {} names no AreaOfInterest (no AreaOfInterest has AreaID {})",
                                   t.type, id, *t.area_ref, *t.area_ref));
    }
    t.area = it->second.second;
  }
  if (t.pattern_extent) {
    // PatternSearchTaskService sweeps out to Extent + 0.55 lane spacing
    // around the point; spaplan sweeps that disc with its swath.
    t.area = Shape{};
    t.area.kind = Shape::Circle;
    t.area.centre = t.points.front();
    t.area.radius = *t.pattern_extent + 0.55 * swath;
    t.points.clear();
    warnings.push_back(
        fmt::format("PatternSearchTask {} ({}): its {} pattern is planned as a sweep of the disc of radius "
                    "{:.0f} m (Extent {} m + 0.55 swath) around its point",
                    id, t.where, t.pattern, t.area.radius, *t.pattern_extent));
  }
  if (t.entity_ref) {
    const char* field = t.type == "EscortTask" || t.type == "CommRelayTask" ? "SupportedEntityID"
                        : t.type == "BlockadeTask"                          ? "BlockedEntityID"
                                                                            : "WatchedEntityID";
    const EntityPos& e = entity(id, t, *t.entity_ref, entities, field);
    LatLon at = e.position.at;
    if (t.type == "EscortTask" && t.standoff != 0) at = moved(at, e.heading.value_or(0), t.standoff);
    if (t.tower_ref) {
      const EntityPos& tower = entity(id, t, *t.tower_ref, entities, "TowerID");
      at = {(at.lat + tower.position.at.lat) / 2, (at.lon + tower.position.at.lon) / 2};
    }
    t.points.assign(1, at);
    warnings.push_back(
        fmt::format("{} {} ({}): planned as a visit to entity {}'s position at import ({:.6f}, {:.6f}{}) "
                    "with no duration: {}",
                    t.type, id, t.where, *t.entity_ref, at.lat, at.lon,
                    t.type == "EscortTask" && t.standoff != 0 ? fmt::format(", {} m along its heading", t.standoff)
                    : t.tower_ref                             ? fmt::format(", half way to tower {}", *t.tower_ref)
                                                              : std::string(),
                    t.simplification));
    if (t.number_vehicles > 1) {
      warnings.push_back(fmt::format("{} {}: UxAS plans {} vehicles for it (NumberVehicles); spaplan plans one", t.type,
                                     id, t.number_vehicles));
    }
  } else if (!t.simplification.empty()) {
    warnings.push_back(fmt::format("{} {} ({}): {}", t.type, id, t.where, t.simplification));
  }
}

}  // namespace spaplan::interop::detail
