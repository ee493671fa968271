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
#include "impl.hpp"
#include "responses.hpp"
#include "spaplan/spec/parser.hpp"

namespace spaplan::service {

namespace fs = std::filesystem;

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


}  // namespace

using state::Current;
using state::Pending;
using detail::frame_response;
using detail::future_of;
using detail::response_word;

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
                    p.entities.empty() ? "" : ", vehicles " + detail::join(p.entities)));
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
                                            : "the configuration and state of vehicles " + detail::join(missing));
        if (!missing_tasks.empty()) what.push_back("tasks " + detail::join(missing_tasks));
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
