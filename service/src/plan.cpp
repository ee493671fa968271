// Planning in the service: a pending request planned, verified and sent
// (plan_request), and the plan repaired when vehicles are lost
// (replan_lost).
#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "impl.hpp"
#include "responses.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/pipeline/pipeline.hpp"
#include "spaplan/pipeline/scenario.hpp"
#include "spaplan/replan/replan.hpp"
#include "spaplan/schedule/verify.hpp"

namespace spaplan::service {

namespace fs = std::filesystem;

using state::Current;
using state::Pending;
using detail::frame_response;
using detail::future_of;
using detail::response_word;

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
  const std::string name = fmt::format("request {}: vehicles {} lost at {:.1f} s", c.request, detail::join(hit), rq.at);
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

}  // namespace spaplan::service
