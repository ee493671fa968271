// Solving the residual problem and merging its plan with the past.
#include "spaplan/replan/replan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"

namespace spaplan::replan {

namespace {

using schedule::Plan;
using schedule::ScheduledObjective;
using schedule::VehiclePlan;
using schedule::Waypoint;

bool same_place(const Waypoint& a, const Waypoint& b) {
  return std::abs(a.x - b.x) <= 1e-9 && std::abs(a.y - b.y) <= 1e-9 && std::abs(a.t - b.t) <= 1e-9;
}

}  // namespace

std::string explain(const Residual& r, const schedule::Problem& residual, const std::string& message) {
  std::string out;
  std::size_t i = 0;
  while (i < message.size()) {
    // Find the next "TEXT (atom N)" of a residual atom.
    std::size_t best = std::string::npos, best_len = 0;
    int best_atom = -1;
    for (int a = 0; a < residual.atom_count() && a < static_cast<int>(r.label.size()); ++a) {
      const std::string pat = fmt::format("{} (atom {})", residual.atoms[a].text, a);
      const std::size_t at = message.find(pat, i);
      if (at != std::string::npos && (at < best || (at == best && pat.size() > best_len))) {
        best = at;
        best_len = pat.size();
        best_atom = a;
      }
    }
    if (best == std::string::npos) {
      out.append(message, i, std::string::npos);
      break;
    }
    out.append(message, i, best - i);
    out += r.label[best_atom];
    i = best + best_len;
  }
  return out;
}

Plan merge(const schedule::Problem& original, const Plan& old, const Residual& r, const Plan& residual_plan) {
  const auto& m = original.m();
  std::map<std::string, const VehiclePlan*> res_by_id;
  for (const auto& vp : residual_plan.vehicles) res_by_id[vp.id] = &vp;

  // The residual's objective, `.`, method, status and stats; the whole
  // mission's name and spec; vehicles, cost and bound made below.
  Plan out = residual_plan;
  out.scenario = old.scenario;
  out.spec = old.spec;
  out.vehicles.clear();
  std::vector<double> completion;
  for (int v = 0; v < m.vehicle_count(); ++v) {
    const std::string& id = m.vehicle(v).id;
    const VehicleStart& vs = r.vehicles[v];
    VehiclePlan vp;
    vp.id = id;
    // The past: the old plan's objectives that started before T.
    vp.schedule = vs.past;
    vp.waypoints = vs.past_waypoints;
    // The future: the residual plan, on the original atoms.
    const VehiclePlan* rv = !vs.lost && res_by_id.count(id) ? res_by_id[id] : nullptr;
    if (rv) {
      for (const auto& so : rv->schedule) {
        if (so.atom < 0 || so.atom >= static_cast<int>(r.original_atom.size())) continue;
        const int a = r.original_atom[so.atom];
        if (a < 0) continue;
        ScheduledObjective copy = so;
        copy.atom = a;
        copy.vehicle = id;
        vp.schedule.push_back(copy);
      }
      for (Waypoint w : rv->waypoints) {
        // A stand-in's task (an anchor at the vehicle's ready point) is not
        // the original mission's: its points are plain waypoints.
        if (!w.task.empty() && m.task_index(w.task) < 0) {
          if (w.kind == "task") w.kind = "travel";
          w.task.clear();
        }
        if (vp.waypoints.empty() || !same_place(vp.waypoints.back(), w)) vp.waypoints.push_back(w);
      }
    }
    vp.completion = vp.schedule.empty() ? 0.0 : vp.schedule.back().end;
    completion.push_back(vp.completion);
    out.vehicles.push_back(std::move(vp));
  }
  out.cost = schedule::cost_of(out.objective, completion);
  const double gap = residual_plan.cost - residual_plan.lower_bound;
  // The residual's proven gap carries over (the past is fixed); no bound
  // on the residual, none on the whole.
  out.lower_bound = std::isfinite(gap) ? std::clamp(out.cost - std::max(0.0, gap), 0.0, out.cost)
                                       : -std::numeric_limits<double>::infinity();

  nlohmann::json info = nlohmann::json::object();
  info["at"] = r.at;
  info["previous_method"] = old.method;
  info["kept"] = r.started.size();
  info["replanned"] = std::count_if(r.original_atom.begin(), r.original_atom.end(), [](int a) { return a >= 0; });
  nlohmann::json lost = nlohmann::json::array();
  for (int v = 0; v < m.vehicle_count(); ++v)
    if (r.vehicles[v].lost) lost.push_back(m.vehicle(v).id);
  info["lost"] = lost;
  info["residual_cost"] = residual_plan.cost;
  out.stats["replan"] = info;
  return out;
}

Outcome replan(const schedule::Problem& original, const Plan& old, const Request& rq, schedule::Planner& planner,
               const schedule::SolveOptions& options, const schedule::Termination& stop) {
  Outcome out;
  Residual r;
  try {
    r = make_residual(original, old, rq);
  } catch (const Infeasible& e) {
    out.status = schedule::Status::Infeasible;
    out.message = e.what();
    return out;
  }
  out.notes = r.notes;
  if (r.nothing_left) {
    out.status = old.status;
    out.plan = old;
    out.unchanged = true;
    out.notes.push_back(fmt::format("every objective of the plan started before T = {}: the plan is unchanged", rq.at));
    return out;
  }
  std::optional<mission::Mission> rm;
  try {
    rm.emplace(r.scenario);
  } catch (const mission::InputError& e) {
    throw mission::InputError("replan",
                              fmt::format("the mission as it stands at T = {} is not valid: {}", rq.at, e.what()));
  }
  schedule::Problem rp = schedule::bind(*rm, r.term, original.cost, original.dot);
  schedule::SolveResult sr = planner.solve(rp, options, stop);
  if (!sr.plan) {
    out.call = sr.call;
    out.status = sr.status;
    out.message =
        fmt::format("after T = {}: {}", rq.at, sr.message.empty() ? "no plan found" : explain(r, rp, sr.message));
    return out;
  }
  if (auto errs = schedule::verify(rp, *sr.plan); !errs.empty()) {
    out.call = schedule::CallStatus::Error;
    out.internal = true;
    out.message = fmt::format("the {} plan of the residual mission fails verification ({} violations; the first: {})",
                              sr.plan->method, errs.size(), explain(r, rp, errs.front()));
    return out;
  }
  out.plan = merge(original, old, r, *sr.plan);
  if (r.order_relaxed) {
    // The rest was planned without the order that its finished objectives
    // keep (Residual::order_relaxed): give up rather than write a plan that
    // no global sequence of assignments allows.
    if (auto errs = schedule::verify(original, *out.plan); !errs.empty()) {
      out.plan.reset();
      out.status = schedule::Status::Unknown;
      out.message = fmt::format(
          "after T = {}: the best rest plan found breaks the assignment order of objectives already flown ({}); "
          "replanning under `--dot assignment` when a finished objective follows, in the spec's order, one "
          "still to fly does not search for another rest plan yet (docs/semantics.md, \"Replanning\")",
          rq.at, errs.front());
      return out;
    }
  }
  out.status = out.plan->status;
  out.message = explain(r, rp, sr.message);
  return out;
}

}  // namespace spaplan::replan
