#include "spaplan/flight/sync_holds.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "spaplan/mission/mission.hpp"
#include "spaplan/render/render.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::flight {

namespace {

constexpr double kEps = 1e-9;

struct Member {
  std::size_t vehicle = 0;   // index into plan.vehicles
  std::size_t objective = 0; // index into its schedule
};

// Holds vehicle plan `vp` at the entry of objective `k` for `delay` more
// seconds: the objective and everything after it start later by `delay`.
void delay_at(schedule::VehiclePlan& vp, std::size_t k, mission::Point entry, double delay) {
  const double at = vp.schedule[k].start;
  for (std::size_t j = k; j < vp.schedule.size(); ++j) {
    schedule::ScheduledObjective& so = vp.schedule[j];
    if (j > k) so.arrive += delay;
    so.start += delay;
    so.end += delay;
  }
  vp.schedule[k].loiter += delay;
  // The waypoints after the start move; a loiter waypoint at the entry at
  // the new start extends the hold (interop::stops_of folds it into the
  // stop before, the entry).
  std::size_t insert = 0;
  for (std::size_t w = 0; w < vp.waypoints.size(); ++w) {
    if (vp.waypoints[w].t <= at + kEps) {
      insert = w + 1;
    } else {
      vp.waypoints[w].t += delay;
    }
  }
  schedule::Waypoint hold{entry.x, entry.y, at + delay, "loiter", vp.schedule[k].task};
  vp.waypoints.insert(vp.waypoints.begin() + static_cast<std::ptrdiff_t>(insert), hold);
  vp.completion += delay;
}

}  // namespace

double sync_hold_needed(const mission::Vehicle& v) {
  return 4 * std::numbers::pi * mission::turn_radius(v.speed, v.max_bank) / v.speed;
}

SyncHoldResult with_sync_holds(const schedule::Problem& p, const schedule::Plan& plan) {
  const mission::Mission& m = *p.mission;
  SyncHoldResult r{plan, {}};
  schedule::Plan& out = r.plan;
  double done = -1e300;  // instants up to here are settled
  for (bool changed = true; changed;) {
    changed = false;
    for (const render::SyncInstant& si : render::sync_instants(p, out)) {
      if (si.time <= done + kEps) continue;
      std::vector<Member> members;
      for (int a : si.atoms)
        for (std::size_t v = 0; v < out.vehicles.size(); ++v)
          for (std::size_t k = 0; k < out.vehicles[v].schedule.size(); ++k)
            if (out.vehicles[v].schedule[k].atom == a) members.push_back({v, k});
      double delay = 0;
      std::string who;
      for (const Member& mb : members) {
        const schedule::VehiclePlan& vp = out.vehicles[mb.vehicle];
        const double need = sync_hold_needed(m.vehicle(m.vehicle_index(vp.id)));
        const double held = vp.schedule[mb.objective].loiter;
        if (need - held > delay + kEps) {
          delay = need - held;
          who = fmt::format("vehicle {} held {:.1f} s of {:.1f} s", vp.id, held, need);
        }
      }
      done = si.time + delay;
      if (delay <= kEps) continue;
      // Every objective from the instant on moves by the delay, on every
      // vehicle (held at the entry of its first one), so whatever the spec
      // relates among them (the start itself, later `S` and sequences)
      // keeps its timing.
      for (schedule::VehiclePlan& vp : out.vehicles) {
        const auto first = std::find_if(vp.schedule.begin(), vp.schedule.end(),
                                        [&](const schedule::ScheduledObjective& so) { return so.start >= si.time - kEps; });
        if (first == vp.schedule.end()) continue;
        const int v = m.vehicle_index(vp.id);
        const mission::Point entry = m.options(m.task_index(first->task), v)[first->option].entry;
        delay_at(vp, static_cast<std::size_t>(first - vp.schedule.begin()), entry, delay);
      }
      r.moved.push_back(fmt::format("{:.1f} s -> {:.1f} s (+{:.1f} s: {})", si.time, si.time + delay, delay, who));
      changed = true;
      break;  // the instants after it may have moved: find them again
    }
  }
  if (!r.moved.empty()) {
    std::vector<double> completion(m.scenario().vehicles.size(), 0.0);
    for (const schedule::VehiclePlan& vp : out.vehicles) {
      const int v = m.vehicle_index(vp.id);
      if (v >= 0) completion[static_cast<std::size_t>(v)] = vp.completion;
    }
    out.cost = schedule::cost_of(out.objective, completion);
    if (out.status == schedule::Status::Optimal) out.status = schedule::Status::Feasible;
    out.method += "+sync-holds";
  }
  return r;
}

}  // namespace spaplan::flight
