// The planner's state on the bus: what it has heard, and the plan it sent.
#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include <unistd.h>

#include "spaplan/interop/geodesy.hpp"
#include "spaplan/interop/lmcp.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/replan/replan.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/pipeline/pipeline.hpp"
#include "spaplan/pipeline/scenario.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/service/service.hpp"
#include "responses.hpp"
#include "spaplan/spec/parser.hpp"

namespace spaplan::service {

namespace fs = std::filesystem;
namespace lmcp = interop::lmcp;

namespace {

const std::set<std::string> kRequestTypes = {"AutomationRequest", "TemporalAutomationRequest", "UniqueAutomationRequest",
                                             "ImpactAutomationRequest"};

std::optional<long long> integer_child(pugi::xml_node n, const char* name) {
  pugi::xml_node c;
  for (pugi::xml_node x : n.children(name)) c = x;  // the last one, as LMCP readers keep
  if (!c) return std::nullopt;
  const std::string t = c.text().get();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (t.empty() || *end || errno == ERANGE) return std::nullopt;
  return v;
}

std::vector<long long> id_list(pugi::xml_node n, const char* name) {
  std::vector<long long> out;
  for (pugi::xml_node list : n.children(name))
    for (pugi::xml_node c : list.children()) {
      if (c.type() != pugi::node_element) continue;
      char* end = nullptr;
      const long long v = std::strtoll(c.text().get(), &end, 10);
      if (end != c.text().get() && !*end && std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    }
  return out;
}

std::string join(const std::vector<long long>& ids) {
  std::string s;
  for (long long id : ids) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

}  // namespace

// Named, not anonymous: Service::Impl holds them (GCC's subobject-linkage
// rule, which a unity build applies to every file but the first).
namespace state {

struct Pending {
  int number = 0;
  std::string xml;
  std::string where;  // "stream byte N" or the file it was read from
  std::vector<long long> entities;
  std::vector<long long> tasks;
  long long region = 0;  // its OperatingRegion (0: none)
  std::optional<long long> unique_id;  // a UniqueAutomationRequest's RequestID
  bool waiting_logged = false;
};

// The plan last sent, with what it was planned on.
struct Current {
  int request = 0;
  std::unique_ptr<mission::Mission> mission;
  std::unique_ptr<schedule::Problem> problem;
  schedule::Plan plan;
  // Simulator time (ms) when it was sent: the latest state time heard on
  // the wire then, or, if none had come yet (planned from preloaded
  // messages), the time of the first one heard after.
  std::optional<long long> t0_ms;
  std::set<std::string> lost;
  std::optional<long long> cfg_nodes;  // the UxAS cfg's NumberNodesMaximum
  // A UniqueAutomationRequest's RequestID: answered with a
  // UniqueAutomationResponse, as UxAS's planners answer one.
  std::optional<long long> unique_id;
  // Releases still to send (release_holds), by time: plan time (s), the
  // vehicle, the framed MissionCommand.
  std::vector<detail::Release> releases;
  // The CommandIDs sent with the plan, and the simulator time (ms) of the
  // first state that reports flying one: the releases' time 0. Not the
  // time the plan was sent: states queued on the link while it was planned
  // come after it with older times (seen at 20 x real time under load: the
  // releases went out up to 20 s early).
  std::set<long long> commands;
  std::optional<long long> taken_ms;
};

}  // namespace state

using state::Current;
using state::Pending;
using detail::frame_response;
using detail::future_of;
using detail::response_word;

struct Service::Impl {
  Options o;
  lmcp::FrameReader reader;
  std::map<std::string, std::string> store;  // "AirVehicleState-400" -> LMCP XML
  std::map<long long, long long> state_time;  // vehicle -> its last state's Time (ms), from the wire
  std::optional<long long> live_time;         // the latest of those
  bool preloading = false;
  std::vector<Pending> pending;
  std::optional<Current> current;
  long long next_command = 1;
  int requests = 0;
  std::map<long long, long long> sent;  // CommandID -> vehicle, of every command sent
  std::set<long long> flying;           // commands a vehicle has reported flying
  bool online = false;  // requests are planned once connected (not while preloading)
  std::set<std::string> skip_logged;
};

Service::Service(Options o) : impl_(std::make_unique<Impl>()) {
  impl_->o = std::move(o);
  // One folder per process by default, so services side by side do not mix.
  if (impl_->o.work_dir.empty())
    impl_->o.work_dir = (fs::temp_directory_path() / fmt::format("spaplan-serve-{}", ::getpid())).string();
}

Service::~Service() = default;

void Service::log(const std::string& line) const {
  if (impl_->o.log) {
    impl_->o.log(line);
  } else {
    std::cerr << "serve: " << line << "\n";
  }
}

std::vector<std::string> Service::receive_bytes(std::string_view bytes) {
  std::vector<std::string> out;
  impl_->reader.feed(bytes);
  for (;;) {
    std::string err;
    std::optional<lmcp::Frame> f = impl_->reader.next(&err);
    if (f) {
      try {
        for (std::string& s : receive(*f)) out.push_back(std::move(s));
      } catch (const std::exception& e) {
        // Not expected (receive logs bad input itself); never fatal.
        ++counters_.bad_messages;
        log(fmt::format("connection {}, frame at stream byte {}: internal error: {}; skipped", counters_.connections,
                        f->offset, e.what()));
      }
    } else if (!err.empty()) {
      ++counters_.bad_frames;
      log(fmt::format("connection {}, {}", counters_.connections, err));
    } else {
      break;
    }
  }
  return out;
}

std::vector<std::string> Service::connected() {
  ++counters_.connections;
  impl_->online = true;
  impl_->reader.reset();
  std::vector<std::string> out;
  // Requests that arrived before (preloaded, or on an earlier connection).
  for (std::string& s : answer_pending()) out.push_back(std::move(s));
  return out;
}

std::vector<std::string> Service::receive(const lmcp::Frame& f) {
  ++counters_.frames;
  const std::string where = fmt::format("connection {}, frame at stream byte {}", counters_.connections, f.offset);
  if (f.content_type != "lmcp") {
    ++counters_.skipped;
    log(fmt::format("{}: content type \"{}\", expected \"lmcp\"; skipped", where, f.content_type));
    return {};
  }
  lmcp::Decoded d;
  try {
    d = lmcp::unpack(f.payload);
  } catch (const lmcp::WireError& e) {
    ++counters_.bad_messages;
    log(fmt::format("{} ({}): bad LMCP message: {}; skipped", where, f.descriptor, e.what()));
    return {};
  }
  if (d.type.empty()) {
    ++counters_.skipped;
    const std::string key = fmt::format("{} {}", d.series, d.type_id);
    if (impl_->skip_logged.insert(key).second) {
      log(fmt::format("{}: objects of series {} type {} ({}) are not known to this tool; skipping them", where,
                      d.series.empty() ? "?" : d.series, d.type_id, f.descriptor));
    }
    return {};
  }
  if (d.xml.empty()) return {};  // a null object
  return handle(d.type, d.xml, where);
}

std::vector<std::string> Service::handle(const std::string& type, const std::string& xml, const std::string& where) {
  Impl& m = *impl_;
  pugi::xml_document doc;
  if (!doc.load_string(xml.c_str())) {
    ++counters_.bad_messages;
    log(fmt::format("{}: {} does not parse as XML; skipped", where, type));
    return {};
  }
  const pugi::xml_node n = doc.document_element();
  std::vector<std::string> out;  // releases now due, then answers
  auto keep = [&](const std::string& kind, const char* id_field) {
    const auto id = integer_child(n, id_field);
    if (!id) {
      ++counters_.bad_messages;
      log(fmt::format("{}: {} without a valid {}; skipped", where, type, id_field));
      return std::optional<long long>();
    }
    m.store[fmt::format("{}-{}", kind, *id)] = xml;
    return id;
  };
  if (type == "AirVehicleConfiguration") {
    keep(type, "ID");
  } else if (type == "AirVehicleState") {
    if (auto id = keep(type, "ID")) {
      if (!m.preloading) {  // a file's Time is not the simulator's clock
        const long long t = integer_child(n, "Time").value_or(0);
        m.state_time[*id] = t;
        m.live_time = std::max(m.live_time.value_or(t), t);
        if (m.current && !m.current->t0_ms) m.current->t0_ms = t;
      }
      // The simulator's word that a command was taken up.
      const long long cmd = integer_child(n, "CurrentCommand").value_or(0);
      auto it = m.sent.find(cmd);
      if (it != m.sent.end() && it->second == *id && m.flying.insert(cmd).second) {
        log(fmt::format("vehicle {} flies command {} (waypoint {})", *id, cmd, integer_child(n, "CurrentWaypoint").value_or(0)));
      }
      if (!m.preloading) {
        if (m.current && !m.current->taken_ms && m.current->commands.count(cmd))
          m.current->taken_ms = integer_child(n, "Time").value_or(0);
        out = due_releases();
      }
    }
  } else if (type == "KeepOutZone" || type == "KeepInZone") {
    keep(type, "ZoneID");
  } else if (type == "OperatingRegion") {
    keep(type, "ID");
  } else if (type == "PointOfInterest" || type == "LineOfInterest" || type == "AreaOfInterest") {
    // Named by id by the IMPACT tasks.
    keep(type, type == "PointOfInterest" ? "PointID" : type == "LineOfInterest" ? "LineID" : "AreaID");
  } else if (n.child("TaskID")) {  // every task type carries its TaskID
    keep("Task", "TaskID");
  } else if (type == "RemoveTasks") {
    for (long long id : id_list(n, "TaskList")) m.store.erase(fmt::format("Task-{}", id));
  } else if (type == "RemoveZones") {
    for (long long id : id_list(n, "ZoneList")) {
      m.store.erase(fmt::format("KeepOutZone-{}", id));
      m.store.erase(fmt::format("KeepInZone-{}", id));
    }
  } else if (type == "RemoveEntities") {
    const std::vector<long long> ids = id_list(n, "EntityList");
    for (long long id : ids) {
      m.store.erase(fmt::format("AirVehicleConfiguration-{}", id));
      m.store.erase(fmt::format("AirVehicleState-{}", id));
      m.state_time.erase(id);
    }
    if (auto r = replan_lost(ids, where)) return {*r};
    return {};
  } else if (kRequestTypes.count(type)) {
    ++counters_.requests;
    Pending p;
    p.number = ++m.requests;
    p.xml = xml;
    p.where = where;
    if (type == "UniqueAutomationRequest") p.unique_id = integer_child(n, "RequestID").value_or(0);
    // The vehicles it needs (a wrapper's are in its OriginalRequest or TrialRequest).
    const pugi::xml_node list = n.find_node([](pugi::xml_node c) { return std::string(c.name()) == "EntityList"; });
    if (list) p.entities = id_list(list.parent(), "EntityList");
    const pugi::xml_node tasks = n.find_node([](pugi::xml_node c) { return std::string(c.name()) == "TaskList"; });
    if (tasks) {
      p.tasks = id_list(tasks.parent(), "TaskList");
      p.region = integer_child(tasks.parent(), "OperatingRegion").value_or(0);
    }
    log(fmt::format("{}: request {} ({}{})", where, p.number, type,
                    p.entities.empty() ? "" : ", vehicles " + join(p.entities)));
    // A newer request replaces one still waiting for its vehicles or tasks.
    for (const Pending& old : m.pending) {
      ++counters_.failures;
      log(fmt::format("request {} is replaced by request {} before it could be planned", old.number, p.number));
    }
    m.pending.clear();
    m.pending.push_back(std::move(p));
  } else {
    ++counters_.skipped;
    return {};
  }
  if (!m.pending.empty())
    for (std::string& a : answer_pending()) out.push_back(std::move(a));
  return out;
}

// The releases whose time the simulator's clock has reached (the latest
// AirVehicleState Time heard, from the first state that reports flying the
// plan, Current::taken_ms): each is
// sent on the first state at or after its time, so up to one state interval
// late (AMASE sends 2 states a second per vehicle), the same for releases
// due together.
std::vector<std::string> Service::due_releases() {
  Impl& m = *impl_;
  std::vector<std::string> out;
  if (!m.current || !m.current->taken_ms || !m.live_time || m.current->releases.empty()) return out;
  const double now = static_cast<double>(*m.live_time - *m.current->taken_ms) / 1000.0;
  std::vector<detail::Release>& rs = m.current->releases;
  std::size_t k = 0;
  for (; k < rs.size() && rs[k].at <= now + 1e-9; ++k) {
    out.push_back(std::move(rs[k].frame));
    ++counters_.releases;
    log(fmt::format("request {}: vehicle {} released at {:.1f} s (due {:.1f} s)", m.current->request, rs[k].vehicle, now,
                    rs[k].at));
  }
  rs.erase(rs.begin(), rs.begin() + static_cast<std::ptrdiff_t>(k));
  return out;
}

// Requests are answered in the order they came, each once every vehicle it
// names has a configuration and a state.
std::vector<std::string> Service::answer_pending() {
  Impl& m = *impl_;
  std::vector<std::string> out;
  while (m.online && !m.pending.empty()) {
    Pending& p = m.pending.front();
    std::vector<long long> missing;
    for (long long id : p.entities) {
      if (!m.store.count(fmt::format("AirVehicleConfiguration-{}", id)) || !m.store.count(fmt::format("AirVehicleState-{}", id)))
        missing.push_back(id);
    }
    if (p.entities.empty() && !std::any_of(m.store.begin(), m.store.end(), [](const auto& kv) { return kv.first.rfind("AirVehicleState-", 0) == 0; }))
      missing.push_back(0);
    std::vector<long long> missing_tasks;
    for (long long id : p.tasks)
      if (!m.store.count(fmt::format("Task-{}", id))) missing_tasks.push_back(id);
    // Its operating region and the zones that region lists.
    std::vector<std::string> missing_zones;
    if (p.region != 0) {
      auto r = m.store.find(fmt::format("OperatingRegion-{}", p.region));
      if (r == m.store.end()) {
        missing_zones.push_back(fmt::format("operating region {}", p.region));
      } else {
        pugi::xml_document d;
        d.load_string(r->second.c_str());
        for (const char* list : {"KeepInAreas", "KeepOutAreas"})
          for (long long z : id_list(d.document_element(), list))
            if (!m.store.count(fmt::format("{}-{}", list == std::string("KeepInAreas") ? "KeepInZone" : "KeepOutZone", z)))
              missing_zones.push_back(fmt::format("zone {}", z));
      }
    }
    if (!missing.empty() || !missing_tasks.empty() || !missing_zones.empty()) {
      if (!p.waiting_logged) {
        std::vector<std::string> what;
        if (!missing.empty())
          what.push_back(p.entities.empty() ? std::string("the configuration and state of a vehicle")
                                            : "the configuration and state of vehicles " + join(missing));
        if (!missing_tasks.empty()) what.push_back("tasks " + join(missing_tasks));
        for (const std::string& z : missing_zones) what.push_back(z);
        std::string list;
        for (std::size_t k = 0; k < what.size(); ++k) list += (k == 0 ? "" : k + 1 == what.size() ? " and " : ", ") + what[k];
        log(fmt::format("request {} waits for {}", p.number, list));
      }
      p.waiting_logged = true;
      break;
    }
    if (auto r = plan_request(0)) out.push_back(std::move(*r));
    m.pending.erase(m.pending.begin());
  }
  return out;
}

namespace {

// The planning budget; `cfg_nodes` is the UxAS cfg's NumberNodesMaximum,
// spaplan's node limit unless --node-limit overrides it (as in `solve`).
schedule::Termination budget(const Options& o, std::optional<long long> cfg_nodes) {
  pipeline::Limits l;
  l.time_limit = o.time_limit;
  l.node_limit = o.node_limit;
  l.cfg_nodes = cfg_nodes;
  return pipeline::termination(l, o.stop);
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw mission::InputError(p.string(), "cannot write");
}


}  // namespace

// Plans pending request `k`: its messages written to a folder, imported as
// `import-uxas` does, solved within the budget, verified, sent.
std::optional<std::string> Service::plan_request(std::size_t k) {
  Impl& m = *impl_;
  const Pending& p = m.pending.at(k);
  const std::string name = fmt::format("request {}", p.number);
  try {
    const fs::path dir = fs::path(m.o.work_dir) / fmt::format("request-{}", p.number);
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir);
    for (const auto& [key, xml] : m.store) write_text(dir / (key + ".xml"), xml);
    write_text(dir / "request.xml", p.xml);
    interop::ImportResult imp = interop::import_uxas(dir.string(), m.o.import);
    for (const std::string& w : imp.warnings) log(fmt::format("{}: warning: {}", name, w));
    mission::Scenario s = std::move(imp.scenario);
    pipeline::set_travel(s, m.o.travel);
    Current c;
    c.request = p.number;
    c.mission = std::make_unique<mission::Mission>(std::move(s));
    const mission::Scenario& sc = c.mission->scenario();
    c.problem = std::make_unique<schedule::Problem>(schedule::bind(*c.mission, m.o.objective.value_or(sc.objective), sc.dot));
    std::unique_ptr<schedule::Planner> planner = m.o.make_planner();
    c.cfg_nodes = imp.node_limit;
    if (!imp.cfg_file.empty()) {
      log(fmt::format("{}: UxAS cfg {}{}", name, imp.cfg_file,
                      imp.node_limit && *imp.node_limit >= 0 && m.o.node_limit < 0
                          ? fmt::format(": node limit {} from its NumberNodesMaximum", *imp.node_limit)
                          : std::string()));
    }
    pipeline::Verified v = pipeline::solve_verified(*planner, *c.problem, {}, budget(m.o, c.cfg_nodes));
    const schedule::SolveResult& r = v.result;
    if (!r.plan) {
      ++counters_.failures;
      log(fmt::format("{}: no plan ({}{}); no response sent", name, r.word(),
                      r.message.empty() ? "" : ": " + r.message));
      return std::nullopt;
    }
    const std::vector<std::string>& errs = v.violations;
    if (!errs.empty()) {
      ++counters_.failures;
      log(fmt::format("{}: internal error: the {} plan fails verification ({}); no response sent", name, r.plan->method,
                      errs.front()));
      return std::nullopt;
    }
    c.plan = *r.plan;
    if (m.o.sync_holds) {
      c.plan = detail::with_verified_sync_holds(*c.problem, c.plan, name, [this](const std::string& l) { log(l); });
    } else if (const std::size_t n = detail::sync_start_count(*c.problem, c.plan); n > 0) {
      log(fmt::format("{}: note: {} synchronized start(s) sent without AMASE's sync holds (--sync-holds)", name, n));
    }
    c.t0_ms = m.live_time;
    c.unique_id = p.unique_id;
    std::string xml = interop::write_automation_response(sc, c.plan, {m.next_command});
    if (m.o.release_holds) {
      detail::Released rel = detail::with_releases(xml, name);
      xml = std::move(rel.xml);
      c.releases = std::move(rel.releases);
    } else if (m.o.loiter_seconds) {
      xml = detail::durations_in_seconds(xml);
    }
    for (const schedule::VehiclePlan& vp : c.plan.vehicles) {
      c.commands.insert(m.next_command);
      m.sent[m.next_command++] = std::stoll(vp.id);
    }
    write_text(dir / "plan.json", schedule::write_plan_json(c.plan));
    write_text(dir / "response.xml", xml);
    std::string frame = frame_response(xml, c.unique_id);
    ++counters_.responses;
    log(fmt::format("{}: {} vehicles, {} tasks: {} plan, cost {:.1f}, verified; {} sent ({}/response.xml){}", name,
                    sc.vehicles.size(), sc.tasks.size(), schedule::to_string(c.plan.status), c.plan.cost,
                    response_word(c.unique_id), dir.string(),
                    c.releases.empty() ? "" : fmt::format("; {} release(s) to send", c.releases.size())));
    m.current = std::move(c);
    return frame;
  } catch (const std::exception& e) {
    // Bad messages (located by the import: file, line:column, element) or
    // a spec that does not bind: this request fails, the service goes on.
    ++counters_.failures;
    log(fmt::format("{} ({}): {}; no response sent", name, p.where, e.what()));
    return std::nullopt;
  }
}

// Vehicles removed from the team: the rest of the current plan replanned
// from where the plan has the others now (replan/), verified whole, and the
// part still to fly sent.
std::optional<std::string> Service::replan_lost(const std::vector<long long>& ids, const std::string& where) {
  Impl& m = *impl_;
  if (!m.current) return std::nullopt;
  Current& c = *m.current;
  std::vector<long long> hit;
  for (long long id : ids) {
    const std::string v = std::to_string(id);
    if (c.mission->vehicle_index(v) >= 0 && !c.lost.count(v)) hit.push_back(id);
  }
  if (hit.empty()) return std::nullopt;
  const long long t0 = c.t0_ms.value_or(0);
  long long now = t0;
  for (const auto& [id, t] : m.state_time)
    if (c.mission->vehicle_index(std::to_string(id)) >= 0) now = std::max(now, t);
  replan::Request rq;
  rq.at = static_cast<double>(std::max(0LL, now - t0)) / 1000.0;
  rq.plan_source = fmt::format("the plan of request {}", c.request);
  rq.states.source = where;
  std::set<std::string> lost = c.lost;
  for (long long id : hit) lost.insert(std::to_string(id));
  for (const std::string& v : lost) {
    replan::VehicleState st;
    st.id = v;
    st.lost = true;
    st.where = where;
    rq.states.vehicles.push_back(st);
  }
  const std::string name = fmt::format("request {}: vehicles {} lost at {:.1f} s", c.request, join(hit), rq.at);
  ++counters_.replans;
  try {
    std::unique_ptr<schedule::Planner> planner = m.o.make_planner();
    replan::Outcome r = replan::replan(*c.problem, c.plan, rq, *planner, {}, budget(m.o, c.cfg_nodes));
    for (const std::string& note : r.notes) log(fmt::format("{}: note: {}", name, note));
    if (!r.plan) {
      ++counters_.failures;
      log(fmt::format("{}: no new plan ({}{}); nothing sent", name, schedule::status_word(r.call, r.status),
                      r.message.empty() ? "" : ": " + r.message));
      return std::nullopt;
    }
    const std::vector<std::string> errs = schedule::verify(*c.problem, *r.plan);
    if (!errs.empty()) {
      ++counters_.failures;
      log(fmt::format("{}: internal error: the replanned plan fails verification ({}); nothing sent", name, errs.front()));
      return std::nullopt;
    }
    c.plan = *r.plan;
    c.lost = lost;
    const schedule::Plan future = future_of(c.plan, rq.at, c.lost);
    std::string xml = interop::write_automation_response(c.mission->scenario(), future, {m.next_command});
    // The old plan's releases no longer apply; the new holds are counted
    // by AMASE (their times are planned from where the plan has the
    // vehicles, not where they are).
    if (m.o.release_holds && !c.releases.empty())
      log(fmt::format("{}: note: {} release(s) of the old plan dropped; the new plan's holds end by AMASE's countdown",
                      name, c.releases.size()));
    c.releases.clear();
    if (m.o.loiter_seconds || m.o.release_holds) xml = detail::durations_in_seconds(xml);
    for (const schedule::VehiclePlan& vp : future.vehicles) m.sent[m.next_command++] = std::stoll(vp.id);
    ++counters_.responses;
    log(fmt::format("{}: replanned, {} plan, cost {:.1f}, verified; {} sent for {} vehicles", name,
                    schedule::to_string(c.plan.status), c.plan.cost, response_word(c.unique_id), future.vehicles.size()));
    return frame_response(xml, c.unique_id);
  } catch (const std::exception& e) {
    ++counters_.failures;
    log(fmt::format("{}: {}; nothing sent", name, e.what()));
    return std::nullopt;
  }
}

void Service::preload(const std::string& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw mission::InputError(dir, "not a folder (expected a folder of LMCP XML messages)");
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file(ec) && it->path().extension() == ".xml") files.push_back(it->path());
  std::sort(files.begin(), files.end());
  // The UxAS cfg that `import-uxas FOLDER` would use (in the folder, or
  // beside a MessagesToSend) applies to every request, unless given.
  if (impl_->o.import.uxas_cfg.empty()) {
    try {
      const interop::ImportResult r = interop::import_uxas(dir, impl_->o.import);
      if (!r.cfg_file.empty()) impl_->o.import.uxas_cfg = r.cfg_file;
    } catch (const mission::InputError& e) {
      log(fmt::format("{}: not importable as a whole ({}); requests use no UxAS cfg unless --uxas-cfg names one", dir,
                      e.what()));
    }
  }
  impl_->preloading = true;
  struct Done {
    bool& flag;
    ~Done() { flag = false; }
  } done{impl_->preloading};
  for (const fs::path& f : files) {
    pugi::xml_document doc;
    const pugi::xml_parse_result r = doc.load_file(f.c_str());
    if (!r) throw mission::InputError(f.string(), fmt::format("malformed XML at byte {}: {}", r.offset, r.description()));
    for (pugi::xml_node n : doc.children()) {
      if (n.type() != pugi::node_element) continue;
      std::ostringstream out;
      n.print(out, "  ");
      handle(n.name(), out.str(), f.string());
    }
  }
}

}  // namespace spaplan::service
