#include "responses.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "spaplan/flight/sync_holds.hpp"
#include "spaplan/interop/amase.hpp"
#include "spaplan/interop/lmcp.hpp"
#include "spaplan/interop/lmcp_wire.hpp"
#include "spaplan/render/render.hpp"
#include "spaplan/schedule/verify.hpp"

namespace spaplan::service::detail {

namespace lmcp = interop::lmcp;

schedule::Plan with_verified_sync_holds(const schedule::Problem& p, const schedule::Plan& plan, const std::string& name,
                                        const std::function<void(const std::string&)>& log) {
  const flight::SyncHoldResult r = flight::with_sync_holds(p, plan);
  if (r.moved.empty()) {
    log(fmt::format("{}: sync holds: every synchronized start already holds long enough", name));
    return plan;
  }
  // Every plan sent is verified: a delay that breaks the spec (a window,
  // a bounded `~`) is refused, and the plan goes without the holds.
  const std::vector<std::string> errs = schedule::verify(p, r.plan);
  if (!errs.empty()) {
    log(fmt::format("{}: error: the plan with sync holds fails verification ({}{}); sending the verified plan "
                    "without them",
                    name, errs.front(), errs.size() > 1 ? fmt::format(", and {} more", errs.size() - 1) : ""));
    return plan;
  }
  for (const std::string& line : r.moved) log(fmt::format("{}: sync start moved: {}", name, line));
  return r.plan;
}

std::size_t sync_start_count(const schedule::Problem& p, const schedule::Plan& plan) {
  return render::sync_instants(p, plan).size();
}

// A negative Duration (loiter until told) stays. AMASE ends a loiter only
// when its Duration is above 0, so a hold that rounds to 0 s would never
// end: it is dropped (off by under half a second, AMASE's resolution).
std::string durations_in_seconds(const std::string& xml) {
  pugi::xml_document doc;
  if (!doc.load_string(xml.c_str())) throw std::logic_error("the AutomationResponse XML does not parse");
  std::vector<pugi::xml_node> drop;
  for (pugi::xpath_node x : doc.select_nodes("//LoiterAction/Duration")) {
    pugi::xml_text t = x.node().text();
    const long long ms = t.as_llong();
    if (ms < 0) continue;
    const long long sec = std::llround(static_cast<double>(ms) / 1000.0);
    if (sec == 0) {
      drop.push_back(x.node().parent());
    } else {
      t.set(sec);
    }
  }
  for (pugi::xml_node loiter : drop) loiter.parent().remove_child(loiter);
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_indent | pugi::format_no_declaration, pugi::encoding_utf8);
  return out.str();
}

schedule::Plan future_of(const schedule::Plan& p, double at, const std::set<std::string>& lost) {
  schedule::Plan f = p;
  f.vehicles.clear();
  for (const schedule::VehiclePlan& vp : p.vehicles) {
    if (lost.count(vp.id) || vp.waypoints.empty()) continue;
    schedule::VehiclePlan v = vp;
    v.waypoints.clear();
    for (const schedule::Waypoint& w : vp.waypoints)
      if (w.t >= at - 1e-9) v.waypoints.push_back(w);
    if (v.waypoints.empty()) v.waypoints.push_back(vp.waypoints.back());
    f.vehicles.push_back(std::move(v));
  }
  return f;
}

std::string frame_response(const std::string& xml, const std::optional<long long>& unique_id) {
  if (unique_id) {
    return lmcp::sentinel(lmcp::lmcp_frame(lmcp::pack(interop::wrap_unique_response(xml, *unique_id), "UniqueAutomationResponse"),
                                           "uxas.messages.task.UniqueAutomationResponse"));
  }
  return lmcp::sentinel(lmcp::lmcp_frame(lmcp::pack(xml, "AutomationResponse"), "afrl.cmasi.AutomationResponse"));
}
const char* response_word(const std::optional<long long>& unique_id) {
  return unique_id ? "UniqueAutomationResponse" : "AutomationResponse";
}

Released with_releases(const std::string& xml, const std::string& name) {
  interop::AmaseReleasedResponse r = interop::amase_release_commands(xml, name);
  Released out{std::move(r.response), {}};
  for (const interop::AmaseRelease& rel : r.releases)
    out.releases.push_back(
        {rel.time, rel.vehicle, lmcp::sentinel(lmcp::lmcp_frame(lmcp::pack(rel.xml, "MissionCommand"), "afrl.cmasi.MissionCommand"))});
  return out;
}

}  // namespace spaplan::service::detail
