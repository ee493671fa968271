// The scenario file format: a strict reader (unknown keys, wrong types and
// out-of-range numbers are errors naming their JSON path), the semantic
// checks shared with scenarios built in code, and the writer.
//
// Error locations: parse_scenario_json(text) reports bare JSON paths
// (`tasks[2].position: expected [x, y]`) and syntax errors as
// `scenario:LINE:COL: invalid JSON: ...`. With a source other than the
// default "scenario", and always in read_scenario_file, every message is
// prefixed with the source: `scenarios/x.json: tasks[2].position: ...`,
// `scenarios/x.json:3:7: invalid JSON: ...`.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <utility>

#include "geometry.hpp"
#include "spaplan/mission/json_input.hpp"
#include "spaplan/mission/scenario.hpp"

namespace spaplan::mission {

namespace ji = json_input;
using nlohmann::json;
using nlohmann::ordered_json;

InputError::InputError(std::string where, const std::string& what)
    : std::runtime_error(where.empty() ? what : where + ": " + what), where_(std::move(where)) {}

const char* to_string(CostKind k) {
  switch (k) {
    case CostKind::Cumulative: return "cumulative";
    case CostKind::Minmax: return "minmax";
  }
  return "unknown";
}

const char* to_string(DotSemantics d) {
  switch (d) {
    case DotSemantics::Completion: return "completion";
    case DotSemantics::Assignment: return "assignment";
  }
  return "unknown";
}

const char* to_string(TravelModel t) {
  switch (t) {
    case TravelModel::Auto: return "auto";
    case TravelModel::Euclid: return "euclid";
    case TravelModel::Visibility: return "visibility";
    case TravelModel::Dubins: return "dubins";
  }
  return "unknown";
}

namespace {
template <class E>
std::optional<E> from_word(const std::string& w, std::initializer_list<E> all) {
  for (E e : all)
    if (w == to_string(e)) return e;
  return std::nullopt;
}
}  // namespace

std::optional<CostKind> cost_kind_from_string(const std::string& w) {
  return from_word(w, {CostKind::Cumulative, CostKind::Minmax});
}
std::optional<DotSemantics> dot_from_string(const std::string& w) {
  return from_word(w, {DotSemantics::Completion, DotSemantics::Assignment});
}
std::optional<TravelModel> travel_from_string(const std::string& w) {
  return from_word(w, {TravelModel::Auto, TravelModel::Euclid, TravelModel::Visibility, TravelModel::Dubins});
}

const char* to_string(TaskKind k) {
  switch (k) {
    case TaskKind::Point: return "point";
    case TaskKind::Line: return "line";
    case TaskKind::Area: return "area";
    case TaskKind::Loiter: return "loiter";
  }
  return "unknown";
}

namespace {

using ji::element;
using ji::fail;
using ji::member;

constexpr ji::NumberRule kBank{"a bank angle in degrees, more than 0 and less than 90",
                               [](double v) { return std::isfinite(v) && v > 0 && v < 90; }};
constexpr ji::NumberRule kLatitude{"a latitude in degrees from -90 to 90",
                                   [](double v) { return std::isfinite(v) && v >= -90 && v <= 90; }};
constexpr ji::NumberRule kLongitude{"a longitude in degrees from -180 to 180",
                                    [](double v) { return std::isfinite(v) && v >= -180 && v <= 180; }};

// Sanity limits, far beyond any real mission (and almost always a unit
// mistake when hit). They keep every derived length, time and energy finite:
// no travel time, schedule sum or power term can overflow to infinity.
constexpr double kMaxCoordinate = 1e9;  // m from the local origin
constexpr double kMinSpeed = 1e-3;      // m/s
constexpr double kMaxSpeed = 1e5;       // m/s
constexpr double kMaxTime = 1e9;        // s: durations, start times
constexpr double kMaxLength = 1e9;      // m: swath, radius, padding
constexpr double kMaxPower = 1e9;       // power model coefficients
// More lanes than this for one area would make every option path huge.
constexpr std::size_t kMaxLanes = 1000;

// ------------------------------------------------------------ validation

void check_id(const std::string& id, const std::string& path) {
  if (id.empty()) fail(path, "expected a non-empty id");
  if (!ji::is_plain_key(id)) {
    fail(path, fmt::format("expected an id made of letters, digits, '_' and '-', got {}", ji::quote(id)));
  }
  if (id == "S") fail(path, "\"S\" cannot be an id (it is the synchronization operator of the spec language)");
}

// Remembers the first path of each id; the second occurrence is an error.
class UniqueIds {
 public:
  void add(const std::string& id, const std::string& path, const char* what = "id") {
    auto [it, fresh] = first_.emplace(id, path);
    if (!fresh) fail(path, fmt::format("duplicate {} {} (also {})", what, ji::quote(id), it->second));
  }
  // An element's own id: well formed (check_id) and not seen before.
  void add_element_id(const std::string& id, const std::string& path) {
    check_id(id, path);
    add(id, path);
  }

 private:
  std::unordered_map<std::string, std::string> first_;
};

void check_point(Point p, const std::string& path) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    fail(path, fmt::format("expected finite coordinates, got [{}, {}]", ji::number_text(p.x), ji::number_text(p.y)));
  }
  if (std::abs(p.x) > kMaxCoordinate || std::abs(p.y) > kMaxCoordinate) {
    fail(path, fmt::format("expected coordinates within 1e9 m of the origin, got [{}, {}]", ji::number_text(p.x),
                           ji::number_text(p.y)));
  }
}

// `v` (already checked by a NumberRule) within the sanity limits; `unit`
// follows the limit in the message.
void check_at_most(double v, const std::string& path, double hi, const char* unit) {
  if (v > hi) fail(path, fmt::format("expected at most {} {}, got {}", ji::number_text(hi), unit, ji::number_text(v)));
}

void check_at_least(double v, const std::string& path, double lo, const char* unit) {
  if (v < lo) fail(path, fmt::format("expected at least {} {}, got {}", ji::number_text(lo), unit, ji::number_text(v)));
}

void check_points(const std::vector<Point>& points, const std::string& path, std::size_t min) {
  if (points.size() < min) fail(path, fmt::format("expected at least {} points, got {}", min, points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) check_point(points[i], element(path, i));
}

void check_polygon(const std::vector<Point>& polygon, const std::string& path) {
  check_points(polygon, path, 3);
  const geometry::Ring ring = geometry::clean_ring(polygon);
  double extent = 0;
  for (Point p : ring.points) extent = std::max(extent, distance(ring.points[0], p));
  if (ring.points.size() < 3 || std::abs(geometry::signed_area(ring.points)) <= 1e-12 * extent * extent) {
    fail(path, "the polygon has zero area");
  }
  if (auto c = geometry::first_crossing(ring)) {
    const std::size_t n = ring.points.size();
    fail(path, fmt::format("not a simple polygon: edge {}-{} meets edge {}-{}", ring.index[c->first],
                           ring.index[(c->first + 1) % n], ring.index[c->second], ring.index[(c->second + 1) % n]));
  }
}

}  // namespace

void validate(const Scenario& s) {
  if (s.vehicles.empty()) fail("vehicles", "expected at least one vehicle");
  UniqueIds vehicle_ids;
  std::unordered_map<std::string, std::size_t> vehicle_index;
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    const Vehicle& v = s.vehicles[i];
    const std::string path = element("vehicles", i);
    vehicle_ids.add_element_id(v.id, member(path, "id"));
    vehicle_index.emplace(v.id, i);
    check_point(v.position, member(path, "position"));
    ji::check_number(v.speed, member(path, "speed"), ji::kPositive);
    check_at_least(v.speed, member(path, "speed"), kMinSpeed, "m/s");
    check_at_most(v.speed, member(path, "speed"), kMaxSpeed, "m/s");
    // 0 means "not set": the nominal speed (Mission fills it in).
    if (v.min_speed != 0) {
      ji::check_number(v.min_speed, member(path, "min_speed"), ji::kPositive);
      check_at_least(v.min_speed, member(path, "min_speed"), kMinSpeed, "m/s");
      if (v.min_speed > v.speed) {
        fail(member(path, "min_speed"), fmt::format("expected at most speed ({}), got {}", ji::number_text(v.speed),
                                                    ji::number_text(v.min_speed)));
      }
    }
    if (v.max_speed != 0) {
      ji::check_number(v.max_speed, member(path, "max_speed"), ji::kPositive);
      check_at_most(v.max_speed, member(path, "max_speed"), kMaxSpeed, "m/s");
      if (v.max_speed < v.speed) {
        fail(member(path, "max_speed"), fmt::format("expected at least speed ({}), got {}", ji::number_text(v.speed),
                                                    ji::number_text(v.max_speed)));
      }
    }
    ji::check_number(v.start_time, member(path, "start_time"), ji::kNonNegative);
    check_at_most(v.start_time, member(path, "start_time"), kMaxTime, "s");
    if (v.heading) ji::check_number(*v.heading, member(path, "heading"), ji::kFinite);
    ji::check_number(v.max_bank, member(path, "max_bank"), kBank);
    ji::check_number(v.altitude, member(path, "altitude"), ji::kFinite);
    ji::check_number(v.power.a, member(member(path, "power"), "a"), ji::kNonNegative);
    check_at_most(v.power.a, member(member(path, "power"), "a"), kMaxPower, "W s^3/m^3");
    ji::check_number(v.power.b, member(member(path, "power"), "b"), ji::kNonNegative);
    check_at_most(v.power.b, member(member(path, "power"), "b"), kMaxPower, "W m/s");
  }

  UniqueIds task_ids;
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    const Task& t = s.tasks[i];
    const std::string path = element("tasks", i);
    task_ids.add_element_id(t.id, member(path, "id"));
    switch (t.kind) {
      case TaskKind::Point: check_point(t.position, member(path, "position")); break;
      case TaskKind::Line: check_points(t.path, member(path, "path"), 2); break;
      case TaskKind::Area: {
        check_polygon(t.polygon, member(path, "polygon"));
        ji::check_number(t.swath, member(path, "swath"), ji::kPositive);
        check_at_most(t.swath, member(path, "swath"), kMaxLength, "m");
        const std::size_t lanes = geometry::lane_count(geometry::clean_ring(t.polygon).points, t.swath);
        if (lanes > kMaxLanes) {
          const std::string count = lanes > 1'000'000'000'000'000ULL ? "more than 10^15" : std::to_string(lanes);
          fail(member(path, "swath"), fmt::format("too narrow: {} lanes would be needed to sweep the polygon (at most {})",
                                                  count, kMaxLanes));
        }
        break;
      }
      case TaskKind::Loiter:
        check_point(t.position, member(path, "position"));
        ji::check_number(t.radius, member(path, "radius"), ji::kNonNegative);
        check_at_most(t.radius, member(path, "radius"), kMaxLength, "m");
        break;
    }
    if (t.duration) {
      ji::check_number(*t.duration, member(path, "duration"), ji::kNonNegative);
      check_at_most(*t.duration, member(path, "duration"), kMaxTime, "s");
    }
    UniqueIds eligible;
    for (std::size_t k = 0; k < t.vehicles.size(); ++k) {
      const std::string vpath = element(member(path, "vehicles"), k);
      if (vehicle_index.count(t.vehicles[k]) == 0) fail(vpath, fmt::format("unknown vehicle {}", ji::quote(t.vehicles[k])));
      eligible.add(t.vehicles[k], vpath, "vehicle");
    }
  }

  UniqueIds zone_ids;
  for (std::size_t i = 0; i < s.keep_out.size(); ++i) {
    const Zone& z = s.keep_out[i];
    const std::string path = element("keep_out", i);
    zone_ids.add_element_id(z.id, member(path, "id"));
    check_polygon(z.polygon, member(path, "polygon"));
  }
  ji::check_number(s.zone_padding, "zone_padding", ji::kNonNegative);
  check_at_most(s.zone_padding, "zone_padding", kMaxLength, "m");

  if (s.origin_lat.has_value() != s.origin_lon.has_value()) fail("origin", "expected both lat and lon");
  if (s.origin_lat) ji::check_number(*s.origin_lat, "origin.lat", kLatitude);
  if (s.origin_lon) ji::check_number(*s.origin_lon, "origin.lon", kLongitude);
  ji::check_number(s.origin_alt, "origin.alt", ji::kFinite);
}

// ------------------------------------------------------------ reading

namespace {

const ji::Keys kTopKeys = {"name",         "description", "vehicles",  "tasks", "keep_out",
                           "zone_padding", "spec",        "objective", "dot",   "origin", "travel"};
const ji::Keys kVehicleKeys = {"id",         "description", "position", "speed",    "min_speed", "max_speed",
                               "start_time", "heading",     "max_bank", "altitude", "power"};
const ji::Keys kTaskKeys = {"id",    "description", "kind",     "position", "path",    "polygon",
                            "swath", "radius",      "duration", "vehicles"};
const ji::Keys kPointKeys = {"id", "description", "kind", "position", "duration", "vehicles"};
const ji::Keys kLineKeys = {"id", "description", "kind", "path", "duration", "vehicles"};
const ji::Keys kAreaKeys = {"id", "description", "kind", "polygon", "swath", "duration", "vehicles"};
const ji::Keys kLoiterKeys = {"id", "description", "kind", "position", "radius", "duration", "vehicles"};
const ji::Keys kZoneKeys = {"id", "description", "polygon"};
const ji::Keys kPowerKeys = {"a", "b"};
const ji::Keys kOriginKeys = {"lat", "lon", "alt"};

using ji::if_present;

// The members every element has: its id, returned, and an optional
// `description`, free text for people (checked to be a string, not kept).
std::string read_id_and_description(const json& obj, const std::string& path) {
  std::string id = ji::require_string(obj, path, "id");
  if_present(obj, path, "description", [](const json& x, const std::string& p) { ji::get_string(x, p); });
  return id;
}

Vehicle read_vehicle(const json& j, const std::string& path) {
  ji::as_object(j, path, kVehicleKeys);
  Vehicle v;
  v.id = read_id_and_description(j, path);
  v.position = ji::require_point(j, path, "position");
  v.speed = ji::require_number(j, path, "speed", ji::kPositive);
  v.min_speed = v.speed;
  v.max_speed = v.speed;
  ji::read_number(j, path, "min_speed", ji::kPositive, v.min_speed);
  ji::read_number(j, path, "max_speed", ji::kPositive, v.max_speed);
  ji::read_number(j, path, "start_time", ji::kNonNegative, v.start_time);
  ji::read_number(j, path, "heading", ji::kFinite, v.heading);
  ji::read_number(j, path, "max_bank", kBank, v.max_bank);
  ji::read_number(j, path, "altitude", ji::kFinite, v.altitude);
  if_present(j, path, "power", [&](const json& x, const std::string& p) {
    ji::as_object(x, p, kPowerKeys);
    ji::read_number(x, p, "a", ji::kNonNegative, v.power.a);
    ji::read_number(x, p, "b", ji::kNonNegative, v.power.b);
  });
  return v;
}

Task read_task(const json& j, const std::string& path) {
  ji::as_object(j, path, kTaskKeys);  // typos first, whatever the kind
  Task t;
  if_present(j, path, "kind", [&](const json& x, const std::string& p) {
    t.kind = static_cast<TaskKind>(ji::get_choice(x, p, {"point", "line", "area", "loiter"}));
  });
  switch (t.kind) {
    case TaskKind::Point: ji::check_keys(j, path, kPointKeys, " for a point task"); break;
    case TaskKind::Line: ji::check_keys(j, path, kLineKeys, " for a line task"); break;
    case TaskKind::Area: ji::check_keys(j, path, kAreaKeys, " for an area task"); break;
    case TaskKind::Loiter: ji::check_keys(j, path, kLoiterKeys, " for a loiter task"); break;
  }
  t.id = read_id_and_description(j, path);
  switch (t.kind) {
    case TaskKind::Point: t.position = ji::require_point(j, path, "position"); break;
    case TaskKind::Line: t.path = ji::require_points(j, path, "path"); break;
    case TaskKind::Area:
      t.polygon = ji::require_points(j, path, "polygon");
      t.swath = ji::require_number(j, path, "swath", ji::kPositive);
      break;
    case TaskKind::Loiter:
      t.position = ji::require_point(j, path, "position");
      t.radius = ji::require_number(j, path, "radius", ji::kNonNegative);
      break;
  }
  ji::read_number(j, path, "duration", ji::kNonNegative, t.duration);
  if_present(j, path, "vehicles", [&](const json& x, const std::string& p) {
    ji::as_array(x, p);
    // In the Task struct an empty list means "all"; in the file that is
    // said by leaving the key out, so an explicit [] is a mistake.
    if (x.empty()) fail(p, "no vehicle may fly this task");
    t.vehicles = ji::read_list(x, p, ji::get_string);
  });
  return t;
}

Zone read_zone(const json& j, const std::string& path) {
  ji::as_object(j, path, kZoneKeys);
  // Braced initialization reads the members in this order.
  return Zone{.id = read_id_and_description(j, path), .polygon = ji::require_points(j, path, "polygon")};
}

Scenario from_json(const json& j) {
  ji::as_document(j, "the scenario", kTopKeys);
  Scenario s;
  s.name = ji::require_string(j, "", "name");
  if_present(j, "", "description", [](const json& x, const std::string& p) { ji::get_string(x, p); });
  s.vehicles = ji::read_list(ji::require(j, "", "vehicles"), "vehicles", read_vehicle);
  s.tasks = ji::read_list(ji::require(j, "", "tasks"), "tasks", read_task);
  if_present(j, "", "keep_out", [&](const json& x, const std::string& p) { s.keep_out = ji::read_list(x, p, read_zone); });
  ji::read_number(j, "", "zone_padding", ji::kNonNegative, s.zone_padding);
  s.spec = ji::require_string(j, "", "spec");
  if_present(j, "", "objective", [&](const json& x, const std::string& p) {
    s.objective = static_cast<CostKind>(ji::get_choice(x, p, {"cumulative", "minmax"}));
  });
  if_present(j, "", "dot", [&](const json& x, const std::string& p) {
    s.dot = static_cast<DotSemantics>(ji::get_choice(x, p, {"completion", "assignment"}));
  });
  if_present(j, "", "travel", [&](const json& x, const std::string& p) {
    s.travel = static_cast<TravelModel>(ji::get_choice(x, p, {"auto", "euclid", "visibility", "dubins"}));
  });
  if_present(j, "", "origin", [&](const json& x, const std::string& p) {
    ji::as_object(x, p, kOriginKeys);
    s.origin_lat = ji::require_number(x, p, "lat", kLatitude);
    s.origin_lon = ji::require_number(x, p, "lon", kLongitude);
    ji::read_number(x, p, "alt", ji::kFinite, s.origin_alt);
  });
  return s;
}

Scenario parse(const std::string& text, const std::string& source, bool prefix_paths) {
  const json j = ji::parse_text(text, source, prefix_paths);
  try {
    Scenario s = from_json(j);
    validate(s);
    return s;
  } catch (const InputError& e) {
    // Errors about the whole document (empty path) are located by the source.
    if (prefix_paths || e.where().empty()) throw ji::in_source(e, source);
    throw;
  }
}

// ------------------------------------------------------------ writing

ordered_json point_json(Point p) { return ordered_json::array({p.x, p.y}); }

// The elements of `list` as a JSON array, each written by `write`.
template <class T, class F>
ordered_json array_of(const std::vector<T>& list, F&& write) {
  ordered_json a = ordered_json::array();
  for (const T& x : list) a.push_back(write(x));
  return a;
}

ordered_json points_json(const std::vector<Point>& points) { return array_of(points, point_json); }

ordered_json vehicle_json(const Vehicle& v) {
  ordered_json o = ordered_json::object();
  o["id"] = v.id;
  o["position"] = point_json(v.position);
  o["speed"] = v.speed;
  o["min_speed"] = v.min_speed != 0 ? v.min_speed : v.speed;
  o["max_speed"] = v.max_speed != 0 ? v.max_speed : v.speed;
  o["start_time"] = v.start_time;
  if (v.heading) o["heading"] = *v.heading;
  o["max_bank"] = v.max_bank;
  o["altitude"] = v.altitude;
  o["power"] = ordered_json{{"a", v.power.a}, {"b", v.power.b}};
  return o;
}

ordered_json task_json(const Task& t) {
  ordered_json o = ordered_json::object();
  o["id"] = t.id;
  o["kind"] = to_string(t.kind);
  switch (t.kind) {
    case TaskKind::Point: o["position"] = point_json(t.position); break;
    case TaskKind::Line: o["path"] = points_json(t.path); break;
    case TaskKind::Area:
      o["polygon"] = points_json(t.polygon);
      o["swath"] = t.swath;
      break;
    case TaskKind::Loiter:
      o["position"] = point_json(t.position);
      o["radius"] = t.radius;
      break;
  }
  if (t.duration) o["duration"] = *t.duration;
  if (!t.vehicles.empty()) o["vehicles"] = t.vehicles;
  return o;
}

ordered_json zone_json(const Zone& z) { return ordered_json{{"id", z.id}, {"polygon", points_json(z.polygon)}}; }

}  // namespace

Scenario parse_scenario_json(const std::string& text, const std::string& source) {
  return parse(text, source, source != "scenario");
}

Scenario read_scenario_file(const std::string& path) { return parse(ji::read_file(path, "scenario"), path, true); }

std::string write_scenario_json(const Scenario& s) {
  ordered_json j = ordered_json::object();
  j["name"] = s.name;
  j["vehicles"] = array_of(s.vehicles, vehicle_json);
  j["tasks"] = array_of(s.tasks, task_json);
  j["keep_out"] = array_of(s.keep_out, zone_json);
  j["zone_padding"] = s.zone_padding;
  j["spec"] = s.spec;
  j["objective"] = to_string(s.objective);
  j["dot"] = to_string(s.dot);
  if (s.travel != TravelModel::Auto) j["travel"] = to_string(s.travel);
  if (s.origin_lat || s.origin_lon) {
    ordered_json o = ordered_json::object();
    if (s.origin_lat) o["lat"] = *s.origin_lat;
    if (s.origin_lon) o["lon"] = *s.origin_lon;
    o["alt"] = s.origin_alt;
    j["origin"] = std::move(o);
  }
  return j.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace spaplan::mission
