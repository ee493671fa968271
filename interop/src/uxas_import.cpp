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
#include "uxas_reader.hpp"

namespace spaplan::interop {

namespace fs = std::filesystem;

namespace detail {

using mission::InputError;
using mission::Point;
using xml::File;

// ------------------------------------------------------------ building

static std::string base_name(const std::string& file) { return fs::path(file).filename().string(); }

// The send time of a message file by its name in the cfg's
// SendMessagesService; copies renamed with a "NNN-" prefix match too.
static std::optional<long long> send_time(const UxasConfig& cfg, const std::string& file) {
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


// Vehicles: the EntityList, or every vehicle with a configuration and a state.
std::vector<long long> Reader::select_vehicles(const RequestRec* req, const std::string& dir) {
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
      if (!configs_.count(id) && st.vehicle) {
        warn(fmt::format("vehicle {} has an AirVehicleState ({}) but no AirVehicleConfiguration: left out", id, st.where));
      }
    }
    if (req && !entity_ids.empty()) warn(fmt::format("the request's EntityList is empty: planning for all {}", plural(entity_ids.size(), "vehicle", "vehicles")));
  } else {
    for (long long id : entity_ids) {
      if (!configs_.count(id)) {
        throw InputError(req->where, fmt::format("EntityList names vehicle {}, but no AirVehicleConfiguration has ID {}", id, id));
      }
      if (!states_.count(id)) {
        throw InputError(req->where, fmt::format("EntityList names vehicle {}, but no AirVehicleState has ID {}", id, id));
      }
    }
  }
  if (entity_ids.empty()) {
    throw InputError(dir, "no vehicle to plan for (expected AirVehicleConfiguration and AirVehicleState messages)");
  }
  return entity_ids;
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
  const std::vector<long long> entity_ids = select_vehicles(req, dir);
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
  const std::vector<long long> in_ids = add_zones(s, req, frame, entity_ids);
  place_tasks(s, frame, entity_ids, task_ids, in_ids);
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

}  // namespace detail

ImportResult import_uxas(const std::string& dir, const ImportOptions& options) {
  using mission::InputError;
  using xml::File;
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

  using namespace detail;
  Reader reader(options);
  std::vector<std::string> cfg_warnings;
  UxasConfig cfg = load_uxas_config(dir, options.uxas_cfg, cfg_warnings);
  for (const fs::path& rel : files) {
    const fs::path full = fs::path(dir) / rel;
    File f = File::load(full.string(), full.generic_string());
    // Real32 fields as floats, as they arrive on the wire (serve).
    f.set_real32_as_float(true);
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
