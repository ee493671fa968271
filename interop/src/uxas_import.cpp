// UxAS message folder -> Scenario. Two passes: read every message into
// geodetic records (the local frame needs all vehicle positions first), then
// select what the automation request asks for and convert it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/spec/parser.hpp"
#include "uxas_records.hpp"

namespace spaplan::interop {

namespace {

namespace fs = std::filesystem;
using mission::InputError;
using mission::Point;
using xml::File;
using namespace detail;

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) out += sep;
    out += s;
  }
  return out;
}

std::string join_ids(const std::vector<long long>& ids) {
  std::vector<std::string> s;
  for (long long id : ids) s.push_back(std::to_string(id));
  return join(s);
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

// ------------------------------------------------------------ records

struct VehicleConfig {
  std::string where;
  double speed = 0;
  std::optional<double> min, max, bank, altitude;
  bool vehicle = true;  // Air/Ground/SurfaceVehicleConfiguration (not a bare EntityConfiguration)
};

struct ZoneRec {
  std::string where;
  Shape boundary;
  double padding = 0;
  std::vector<long long> affected;
  double start = 0, end = 0;
};

struct RegionRec {
  std::string where;
  std::vector<long long> keep_in, keep_out;
};

struct RequestRec {
  std::string where;
  std::string file;
  std::vector<long long> entities, tasks;
  std::string relationships;
  std::string relationships_where;
  std::optional<long long> region;
};

// ------------------------------------------------------------ reading

class Reader {
 public:
  explicit Reader(const ImportOptions& o) : o_(o) {}
  void read(const File& f);
  ImportResult build(const std::string& dir, const std::string& name);
  void set_config(UxasConfig c) { cfg_ = std::move(c); }

 private:
  void warn(std::string w) { warnings_.push_back(std::move(w)); }
  template <class Map, class Rec>
  void store(Map& map, long long id, Rec rec, const char* what);

  void vehicle_config(const File& f, pugi::xml_node n);
  void vehicle_state(const File& f, pugi::xml_node n);
  void task(const File& f, pugi::xml_node n);
  void zone(const File& f, pugi::xml_node n, bool keep_out);
  void region(const File& f, pugi::xml_node n);
  void request(const File& f, pugi::xml_node n);
  const RequestRec* choose_request(const std::string& dir);
  std::vector<long long> select_tasks(const RequestRec* req);
  void check_relationships(const RequestRec& req, const std::vector<mission::Task>& tasks);

  ImportOptions o_;
  UxasConfig cfg_;
  Interests interests_;
  std::map<long long, EntityPos> towers_;  // RadioTowerConfiguration positions
  std::vector<std::string> warnings_;
  std::map<long long, VehicleConfig> configs_;
  std::map<long long, EntityPos> states_;  // every entity state: vehicles, targets, towers
  std::map<long long, TaskRec> tasks_;
  std::map<long long, ZoneRec> keep_out_, keep_in_;
  std::map<long long, RegionRec> regions_;
  std::vector<RequestRec> requests_;
  std::map<std::string, int> unknown_;
  std::map<long long, std::string> unsupported_tasks_;  // TaskID -> "Type at where"
};

// A later message with the same id replaces an earlier one (UxAS keeps the
// latest), with a warning since it is usually a copy-paste slip.
template <class Map, class Rec>
void Reader::store(Map& map, long long id, Rec rec, const char* what) {
  auto it = map.find(id);
  if (it != map.end()) {
    warn(fmt::format("{} {} is defined twice ({} and {}); using the later one", what, id, it->second.where, rec.where));
    it->second = std::move(rec);
  } else {
    map.emplace(id, std::move(rec));
  }
}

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

// ------------------------------------------------------------ building

std::string base_name(const std::string& file) { return fs::path(file).filename().string(); }

// The send time of a message file by its name in the cfg's
// SendMessagesService; copies renamed with a "NNN-" prefix match too.
std::optional<long long> send_time(const UxasConfig& cfg, const std::string& file) {
  const std::string name = base_name(file);
  if (auto it = cfg.send_times.find(name); it != cfg.send_times.end()) return it->second;
  if (auto dash = name.find('-'); dash != std::string::npos) {
    if (auto it = cfg.send_times.find(name.substr(dash + 1)); it != cfg.send_times.end()) return it->second;
  }
  return std::nullopt;
}

// One request: the only one; the one --request names; or, as UxAS plans
// each request in turn and the last one decides the plan flown, the one
// the cfg's SendMessagesService sends last.
const RequestRec* Reader::choose_request(const std::string& dir) {
  if (requests_.empty()) {
    if (!o_.request.empty()) throw InputError(dir, fmt::format("--request {}: the folder has no automation request", o_.request));
    warn("no AutomationRequest: planning every task with every vehicle, all in parallel");
    return nullptr;
  }
  std::vector<std::string> where;
  for (const auto& r : requests_) where.push_back(r.where);
  if (!o_.request.empty()) {
    const RequestRec* hit = nullptr;
    for (const auto& r : requests_) {
      if (base_name(r.file) != o_.request && r.file != o_.request) continue;
      if (hit) throw InputError(dir, fmt::format("--request {}: more than one file of that name ({})", o_.request, join(where)));
      hit = &r;
    }
    if (!hit) throw InputError(dir, fmt::format("--request {}: no automation request in a file of that name ({})", o_.request, join(where)));
    return hit;
  }
  if (requests_.size() == 1) return &requests_.front();
  const RequestRec* last = nullptr;
  long long last_t = 0;
  bool tie = false;
  for (const auto& r : requests_) {
    const auto t = send_time(cfg_, r.file);
    if (!t) {
      last = nullptr;
      break;
    }
    if (!last || *t > last_t) {
      last = &r;
      last_t = *t;
      tie = false;
    } else if (*t == last_t) {
      tie = true;
    }
  }
  if (!last || tie) {
    throw InputError(dir, fmt::format("found {} automation requests ({}) and {}; choose one with --request FILE",
                                      requests_.size(), join(where),
                                      tie ? "the UxAS cfg sends the last two at the same time"
                                          : "no UxAS cfg SendMessagesService that says when each is sent"));
  }
  warn(fmt::format("found {} automation requests; planning {}, the last one the UxAS cfg sends (SendTime_ms {}); choose "
                   "another with --request FILE",
                   requests_.size(), base_name(last->file), last_t));
  return last;
}

// Tasks: the TaskList, or every task.
std::vector<long long> Reader::select_tasks(const RequestRec* req) {
  std::vector<long long> task_ids = req ? req->tasks : std::vector<long long>{};
  if (task_ids.empty()) {
    for (const auto& [id, t] : tasks_) task_ids.push_back(id);
    if (req && !task_ids.empty()) warn(fmt::format("the request's TaskList is empty: planning all {}", plural(task_ids.size(), "task", "tasks")));
    return task_ids;
  }
  for (long long id : task_ids) {
    if (tasks_.count(id)) continue;
    auto u = unsupported_tasks_.find(id);
    if (u != unsupported_tasks_.end()) {
      throw InputError(req->where, fmt::format("TaskList names task {}, a {}, which is not a supported task type ({})", id,
                                               u->second, supported_task_types()));
    }
    throw InputError(req->where, fmt::format("TaskList names task {}, but no task message has TaskID {}", id, id));
  }
  return task_ids;
}

// TaskRelationships, parsed here so a malformed one fails the import at
// its place: the element, and the line:column inside its text.
void Reader::check_relationships(const RequestRec& req, const std::vector<mission::Task>& tasks) {
  const std::string& where = req.relationships_where.empty() ? req.where : req.relationships_where;
  spec::Term term;
  try {
    term = spec::parse_uxas(req.relationships);
  } catch (const spec::ParseError& e) {
    std::string msg = e.what();
    if (msg.rfind("spec:", 0) == 0) msg = msg.substr(5);
    throw InputError(where, "TaskRelationships:" + msg);
  }
  std::set<std::string> named;
  for (const spec::Term* a : spec::atoms(term)) {
    named.insert(a->task);
    if (std::none_of(tasks.begin(), tasks.end(), [&](const mission::Task& t) { return t.id == a->task; })) {
      throw InputError(req.where, fmt::format("TaskRelationships names p{}, which is not in the TaskList", a->task));
    }
  }
  std::vector<std::string> left;
  for (const auto& t : tasks)
    if (!named.count(t.id)) left.push_back(t.id);
  if (!left.empty()) {
    warn(fmt::format("tasks {} are in the TaskList but not in TaskRelationships: they are not planned", join(left)));
  }
}


ImportResult Reader::build(const std::string& dir, const std::string& name) {
  ImportResult res;
  if (!unknown_.empty()) {
    int total = 0;
    std::vector<std::string> names;
    for (const auto& [type, count] : unknown_) {
      total += count;
      names.push_back(type);
    }
    res.warnings.push_back(fmt::format("skipped {} of unknown types: {}",
                                       plural(static_cast<std::size_t>(total), "message", "messages"), join(names)));
  }

  const RequestRec* req = choose_request(dir);
  if (req) res.request_file = req->file;

  // Vehicles: the EntityList, or every vehicle with a configuration and a state.
  std::vector<long long> entity_ids = req ? req->entities : std::vector<long long>{};
  if (entity_ids.empty()) {
    for (const auto& [id, c] : configs_) {
      if (!c.vehicle) continue;  // a target or other entity, not a vehicle
      if (states_.count(id)) {
        entity_ids.push_back(id);
      } else {
        warn(fmt::format("vehicle {} has a configuration ({}) but no state: left out", id, c.where));
      }
    }
    for (const auto& [id, st] : states_) {
      if (!configs_.count(id) && st.where.find("AirVehicleState") == std::string::npos) continue;
      if (!configs_.count(id)) {
        warn(fmt::format("vehicle {} has an AirVehicleState ({}) but no AirVehicleConfiguration: left out", id, st.where));
      }
    }
    if (req && !entity_ids.empty()) warn(fmt::format("the request's EntityList is empty: planning for all {}", plural(entity_ids.size(), "vehicle", "vehicles")));
  } else {
    for (long long id : entity_ids) {
      if (!configs_.count(id)) {
        throw InputError(req->where, fmt::format("EntityList names vehicle {}, but no AirVehicleConfiguration (or "
                                                 "Ground/SurfaceVehicleConfiguration) has ID {}",
                                                 id, id));
      }
      if (!states_.count(id)) {
        throw InputError(req->where, fmt::format("EntityList names vehicle {}, but no AirVehicleState (or "
                                                 "Ground/SurfaceVehicleState) has ID {}",
                                                 id, id));
      }
    }
  }
  if (entity_ids.empty()) {
    throw InputError(dir, "no vehicle to plan for (expected AirVehicleConfiguration and AirVehicleState messages)");
  }
  const std::set<long long> entity_set(entity_ids.begin(), entity_ids.end());

  // The local frame: centred at the mean initial position of the vehicles.
  std::vector<LatLon> starts;
  double alt_sum = 0;
  int alt_count = 0;
  for (long long id : entity_ids) {
    const EntityPos& st = states_.at(id);
    starts.push_back(st.position.at);
    if (st.position.alt) {
      alt_sum += *st.position.alt;
      ++alt_count;
    }
  }
  const LatLon origin = mean_position(starts);
  const double origin_alt = alt_count > 0 ? alt_sum / alt_count : 0.0;
  const LocalFrame frame(origin.lat, origin.lon, origin_alt);

  mission::Scenario s;
  s.name = name;
  // The cfg's CostFunction; without one, the total (spaplan's default).
  s.objective = cfg_.objective.value_or(mission::CostKind::Cumulative);
  s.dot = mission::DotSemantics::Assignment;     // UxAS's `.` orders assignments only
  s.origin_lat = origin.lat;
  s.origin_lon = origin.lon;
  s.origin_alt = origin_alt;

  for (long long id : entity_ids) {
    const VehicleConfig& c = configs_.at(id);
    const EntityPos& st = states_.at(id);
    mission::Vehicle v;
    v.id = std::to_string(id);
    v.position = frame.to_local(st.position.at);
    v.speed = c.speed;
    v.min_speed = c.min.value_or(0);
    v.max_speed = c.max.value_or(0);
    v.heading = st.heading;
    if (c.bank) v.max_bank = *c.bank;
    v.altitude = c.altitude ? *c.altitude : st.position.alt.value_or(0);
    s.vehicles.push_back(std::move(v));
  }

  std::vector<long long> task_ids = select_tasks(req);
  if (task_ids.empty()) throw InputError(dir, "no task to plan (expected task messages such as PointSearchTask)");
  std::map<long long, EntityPos> entities = towers_;
  for (const auto& [id, e] : states_) entities[id] = e;
  for (long long id : task_ids) resolve_task(id, tasks_.at(id), interests_, entities, o_.area_swath, warnings_);

  std::vector<long long> unmodelled;
  for (long long id : task_ids) {
    const TaskRec& r = tasks_.at(id);
    mission::Task t;
    t.id = std::to_string(id);
    t.kind = r.kind;
    t.duration = r.duration;
    switch (r.kind) {
      case mission::TaskKind::Point:
      case mission::TaskKind::Loiter:
        t.position = frame.to_local(r.points.front());
        t.radius = r.radius;
        break;
      case mission::TaskKind::Line:
        for (const LatLon& g : r.points) t.path.push_back(frame.to_local(g));
        break;
      case mission::TaskKind::Area:
        t.polygon = to_ring(r.area, frame, o_.circle_sides, false);
        t.swath = o_.area_swath;
        if (t.polygon.size() < 3 || std::abs(planar::signed_area(t.polygon)) < 1e-6) {
          throw InputError(r.where, fmt::format("{}: the SearchArea has no area", r.type));
        }
        if (auto c = planar::first_crossing(t.polygon)) {
          const LatLon g = frame.to_geodetic(c->at);
          throw InputError(r.where, fmt::format("{}: the SearchArea boundary crosses itself near {:.6f}, {:.6f}", r.type,
                                                g.lat, g.lon));
        }
        break;
    }
    // Eligibility: the task's EligibleEntities among the requested vehicles.
    if (!r.eligible.empty()) {
      for (long long e : r.eligible)
        if (entity_set.count(e)) t.vehicles.push_back(std::to_string(e));
      if (t.vehicles.empty()) {
        throw InputError(r.where, fmt::format("{} {}: none of its EligibleEntities ({}) is among the vehicles planned for ({})",
                                              r.type, id, join_ids(r.eligible), join_ids(entity_ids)));
      }
    }
    if (r.view_constraints) unmodelled.push_back(id);
    s.tasks.push_back(std::move(t));
  }
  if (!unmodelled.empty()) {
    warn(fmt::format("view angles and standoff distances of tasks {} are ignored (sensor footprints are not modelled)",
                     join_ids(unmodelled)));
  }

  // Zones: those of the request's operating region, or all of them.
  std::vector<long long> out_ids, in_ids;
  if (req && req->region) {
    auto it = regions_.find(*req->region);
    if (it == regions_.end()) {
      throw InputError(req->where, fmt::format("OperatingRegion {} is not defined by any OperatingRegion message", *req->region));
    }
    const RegionRec& reg = it->second;
    for (long long id : reg.keep_out) {
      if (!keep_out_.count(id)) {
        throw InputError(reg.where, fmt::format("OperatingRegion {}: KeepOutAreas lists zone {}, but no KeepOutZone has ZoneID {}",
                                                *req->region, id, id));
      }
      out_ids.push_back(id);
    }
    for (long long id : reg.keep_in) {
      if (!keep_in_.count(id)) {
        throw InputError(reg.where, fmt::format("OperatingRegion {}: KeepInAreas lists zone {}, but no KeepInZone has ZoneID {}",
                                                *req->region, id, id));
      }
      in_ids.push_back(id);
    }
    std::vector<long long> unused;
    for (const auto& [id, z] : keep_out_)
      if (std::find(out_ids.begin(), out_ids.end(), id) == out_ids.end()) unused.push_back(id);
    if (!unused.empty()) {
      warn(fmt::format("keep-out {} {} {} not in operating region {}: ignored", unused.size() == 1 ? "zone" : "zones",
                       join_ids(unused), unused.size() == 1 ? "is" : "are", *req->region));
    }
  } else {
    for (const auto& [id, z] : keep_out_) out_ids.push_back(id);
    for (const auto& [id, z] : keep_in_) in_ids.push_back(id);
    if (!regions_.empty() && (!out_ids.empty() || !in_ids.empty())) {
      warn(fmt::format("the request names no OperatingRegion: using every zone ({} keep-out, {} keep-in)", out_ids.size(),
                       in_ids.size()));
    }
  }

  double padding = 0;
  std::set<double> paddings;
  for (long long id : out_ids) {
    const ZoneRec& z = keep_out_.at(id);
    paddings.insert(z.padding);
    padding = std::max(padding, z.padding);
    if (!z.affected.empty()) {
      bool all = true;
      for (long long v : entity_ids) all = all && std::find(z.affected.begin(), z.affected.end(), v) != z.affected.end();
      if (!all) warn(fmt::format("keep-out zone {} lists AffectedAircraft {}; it is applied to every vehicle", id, join_ids(z.affected)));
    }
    if (z.start != 0 || z.end != 0) warn(fmt::format("keep-out zone {} has StartTime/EndTime; it is treated as always active", id));
    const planar::Ring ring = to_ring(z.boundary, frame, o_.circle_sides, true);
    if (ring.size() < 3 || std::abs(planar::signed_area(ring)) < 1e-6) {
      throw InputError(z.where, fmt::format("keep-out zone {}: the Boundary has no area", id));
    }
    if (auto c = planar::first_crossing(ring)) {
      // Split a self-crossing boundary into its loops: the area it encloses
      // stays keep-out, and each loop is a simple polygon.
      const std::vector<planar::Ring> loops = planar::split_simple(ring);
      std::vector<std::string> names;
      for (std::size_t k = 0; k < loops.size(); ++k) {
        names.push_back(fmt::format("{}{}", id, static_cast<char>('a' + std::min<std::size_t>(k, 25))));
        s.keep_out.push_back({names.back(), loops[k]});
      }
      const LatLon g = frame.to_geodetic(c->at);
      warn(fmt::format("keep-out zone {} ({}): its boundary crosses itself near {:.6f}, {:.6f}; its {} loops are used as zones {}",
                       id, z.where, g.lat, g.lon, loops.size(), join(names)));
    } else {
      s.keep_out.push_back({std::to_string(id), ring});
    }
  }
  if (paddings.size() > 1) {
    warn(fmt::format("keep-out zones have different Padding; the largest, {} m, is used for all", padding));
  }
  s.zone_padding = padding;

  // Points no travel can reach: inside a zone grown by its padding, exactly
  // as the router sees it (mission::padded_zones).
  const std::vector<mission::PaddedZone> padded = mission::padded_zones(s);
  auto inside = [&](Point p) -> const mission::PaddedZone* {
    for (const mission::PaddedZone& z : padded) {
      if (!planar::contains(z.outer, p)) continue;
      if (std::none_of(z.holes.begin(), z.holes.end(), [&](const planar::Ring& h) { return planar::contains(h, p); })) {
        return &z;
      }
    }
    return nullptr;
  };
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    if (const mission::PaddedZone* z = inside(s.vehicles[i].position)) {
      throw InputError(states_.at(entity_ids[i]).where,
                       fmt::format("vehicle {} starts inside keep-out zone {}{}", s.vehicles[i].id, z->id,
                                   padding > 0 ? fmt::format(" (or within its {} m padding)", padding) : ""));
    }
  }
  // Moves p out of every zone: to the nearest point of the padded boundary
  // (outer ring or hole) and a metre beyond it; repeated, as that may enter
  // another zone.
  auto move_out = [&](Point p) -> std::optional<Point> {
    for (int step = 0; step < 16; ++step) {
      const mission::PaddedZone* z = inside(p);
      if (!z) return p;
      Point q;
      double best = planar::boundary_distance(z->outer, p, &q);
      for (const planar::Ring& h : z->holes) {
        Point qh;
        if (const double d = planar::boundary_distance(h, p, &qh); d < best) {
          best = d;
          q = qh;
        }
      }
      const double len = std::hypot(q.x - p.x, q.y - p.y);
      if (len < 1e-9) return std::nullopt;  // inside means strictly inside, so this cannot happen
      p = {q.x + (q.x - p.x) / len, q.y + (q.y - p.y) / len};
    }
    return std::nullopt;
  };
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    mission::Task& t = s.tasks[i];
    const TaskRec& r = tasks_.at(task_ids[i]);
    std::vector<std::pair<Point*, const char*>> ends;
    if (t.kind == mission::TaskKind::Point || t.kind == mission::TaskKind::Loiter) {
      ends.push_back({&t.position, t.kind == mission::TaskKind::Point ? "point" : "loiter centre"});
    } else if (t.kind == mission::TaskKind::Line) {
      ends.push_back({&t.path.front(), "first point"});
      ends.push_back({&t.path.back(), "last point"});
    }
    for (auto [p, what] : ends) {
      const mission::PaddedZone* z = inside(*p);
      if (!z) continue;
      const std::string zone_id = z->id;
      std::optional<Point> moved = o_.inside_zone == InsideZone::Move ? move_out(*p) : std::nullopt;
      if (!moved) {
        throw InputError(r.where, fmt::format("{} {}: its {} lies inside keep-out zone {}, where no travel can reach it",
                                              r.type, t.id, what, zone_id));
      }
      warn(fmt::format("{} {} ({}): its {} lies inside keep-out zone {}, where no travel can reach it; moved {:.0f} m "
                       "to just outside",
                       r.type, t.id, r.where, what, zone_id, mission::distance(*p, *moved)));
      *p = *moved;
    }
  }

  // Keep-in zones are checked, not enforced on travel.
  if (!in_ids.empty()) {
    std::vector<planar::Ring> rings;
    for (long long id : in_ids) rings.push_back(to_ring(keep_in_.at(id).boundary, frame, o_.circle_sides, false));
    auto in_some = [&](Point p) {
      return std::any_of(rings.begin(), rings.end(), [&](const planar::Ring& r) {
        return planar::contains(r, p) || planar::boundary_distance(r, p) < 1e-6;
      });
    };
    std::vector<std::string> outside;
    for (const auto& v : s.vehicles)
      if (!in_some(v.position)) outside.push_back("vehicle " + v.id);
    for (const auto& t : s.tasks) {
      std::vector<Point> pts = t.kind == mission::TaskKind::Line   ? t.path
                               : t.kind == mission::TaskKind::Area ? t.polygon
                                                                   : std::vector<Point>{t.position};
      if (!std::all_of(pts.begin(), pts.end(), in_some)) outside.push_back("task " + t.id);
    }
    warn(fmt::format("keep-in {} {} {} checked for start and task points but not enforced on travel{}",
                     in_ids.size() == 1 ? "zone" : "zones", join_ids(in_ids), in_ids.size() == 1 ? "is" : "are",
                     outside.empty() ? std::string() : "; outside: " + join(outside)));
  }

  // The spec: the request's TaskRelationships, else all tasks in parallel.
  std::vector<std::string> atoms;
  for (const auto& t : s.tasks) atoms.push_back("p" + t.id);
  s.spec = req ? req->relationships : std::string();
  if (s.spec.empty()) {
    s.spec = atoms.size() == 1 ? atoms.front() : "|(" + join(atoms, " ") + ")";
  } else {
    check_relationships(*req, s.tasks);
  }

  try {
    mission::validate(s);
  } catch (const InputError& e) {
    throw InputError(dir, fmt::format("the imported scenario is not valid: {}", e.what()));
  }
  res.scenario = std::move(s);
  for (auto& w : warnings_) res.warnings.push_back(std::move(w));
  return res;
}

}  // namespace

ImportResult import_uxas(const std::string& dir, const ImportOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "not a folder (expected a folder of UxAS *.xml messages)");
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".xml") files.push_back(it->path().lexically_relative(dir));
  }
  if (ec) throw InputError(dir, fmt::format("cannot list the folder: {}", ec.message()));
  // Sorted, so the result never depends on the file system's order.
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.generic_string() < b.generic_string(); });
  if (files.empty()) throw InputError(dir, "no *.xml files (expected UxAS LMCP messages)");

  Reader reader(options);
  std::vector<std::string> cfg_warnings;
  UxasConfig cfg = load_uxas_config(dir, options.uxas_cfg, cfg_warnings);
  for (const fs::path& rel : files) {
    const fs::path full = fs::path(dir) / rel;
    const File f = File::load(full.string(), full.generic_string());
    if (is_uxas_cfg(f)) continue;  // a UxAS configuration, read above when it is the one used
    reader.read(f);
  }
  fs::path canon = fs::weakly_canonical(fs::path(dir), ec);
  const fs::path path = ec ? fs::path(dir) : canon;
  std::string name = path.filename().string();
  std::string lowered = name;
  std::transform(lowered.begin(), lowered.end(), lowered.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lowered == "messagestosend" && !path.parent_path().filename().empty()) name = path.parent_path().filename().string();
  if (name.empty()) name = "uxas";
  const std::string cfg_file = cfg.file;
  const std::optional<long long> nodes = cfg.number_nodes_maximum;
  reader.set_config(std::move(cfg));
  ImportResult r = reader.build(dir, name);
  r.warnings.insert(r.warnings.begin(), cfg_warnings.begin(), cfg_warnings.end());
  r.cfg_file = cfg_file;
  r.node_limit = nodes;
  return r;
}

}  // namespace spaplan::interop
