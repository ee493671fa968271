#include "spaplan/flight/check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "spaplan/interop/lmcp.hpp"
#include "spaplan/render/render.hpp"

namespace spaplan::flight {

namespace {

using mission::Point;

constexpr double kGravity = 9.80665;  // m/s^2
// Holds shorter than this are not expected to show as a loiter.
constexpr double kMinHold = 0.5;  // s

struct Sample {
  Point at;
  double t = 0;  // plan time
  bool loiter = false;
};

long long vehicle_number(const std::string& id) {
  char* end = nullptr;
  const long long v = std::strtoll(id.c_str(), &end, 10);
  if (id.empty() || *end != '\0' || v <= 0) {
    throw mission::InputError(fmt::format("vehicle \"{}\"", id), "AMASE vehicle ids are positive integers");
  }
  return v;
}

std::vector<Sample> samples_of(long long vehicle, const interop::LocalFrame& frame, const interop::AmaseRecord& rec,
                               double offset) {
  std::vector<Sample> out;
  for (const interop::AmaseState& s : rec.states) {
    if (s.vehicle != vehicle || s.time < offset) continue;
    out.push_back({frame.to_local(s.position), s.time - offset, s.mode == "Loiter"});
  }
  return out;
}

// Closest approach to q on the polyline of samples from index `from`: the
// first local minimum of the distance that lies within `radius`, refined
// on the segment between samples. Returns the sample index after it.
struct Approach {
  double t = 0;
  double distance = 0;
  std::size_t next = 0;
};
std::optional<Approach> approach(const std::vector<Sample>& s, std::size_t from, Point q, double radius) {
  for (std::size_t i = from; i < s.size(); ++i) {
    if (mission::distance(s[i].at, q) > radius) continue;
    // Walk down to the bottom of this pass.
    std::size_t k = i;
    while (k + 1 < s.size() && mission::distance(s[k + 1].at, q) < mission::distance(s[k].at, q)) ++k;
    Approach best{s[k].t, mission::distance(s[k].at, q), k + 1};
    for (std::size_t j : {k > 0 ? k - 1 : k, k}) {
      if (j + 1 >= s.size()) continue;
      const Point a = s[j].at, b = s[j + 1].at;
      const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
      if (len2 <= 0) continue;
      const double u = std::clamp(((q.x - a.x) * dx + (q.y - a.y) * dy) / len2, 0.0, 1.0);
      const Point c{a.x + u * dx, a.y + u * dy};
      const double d = mission::distance(c, q);
      if (d < best.distance) best = {s[j].t + u * (s[j + 1].t - s[j].t), d, k + 1};
    }
    return best;
  }
  return std::nullopt;
}

// The plan's stop where objective `so` starts: the entry point of the task
// option flown, and how long the vehicle stays there (loiter and dwell).
struct PlannedStart {
  Point entry;
  double hold = 0;         // depart - arrive at the stop
  double after_start = 0;  // depart - start
};
std::optional<PlannedStart> planned_start(const mission::Mission& m, const schedule::VehiclePlan& vp,
                                          const schedule::ScheduledObjective& so) {
  const int t = m.task_index(so.task), v = m.vehicle_index(vp.id);
  if (t < 0 || v < 0) return std::nullopt;
  const auto& opts = m.options(t, v);
  if (so.option < 0 || so.option >= static_cast<int>(opts.size())) return std::nullopt;
  const Point q = opts[so.option].entry;
  for (const interop::Stop& st : interop::stops_of(vp)) {
    if (mission::distance(st.position, q) < 1e-6 && st.arrive <= so.start + 1e-6 && so.start <= st.depart + 1e-6) {
      return PlannedStart{q, st.depart - st.arrive, st.depart - so.start};
    }
  }
  return PlannedStart{q, 0, 0};
}

double capture_radius(const mission::Vehicle& v, const CheckOptions& o) {
  if (o.capture_radius >= 0) return o.capture_radius;
  const double r = v.speed * v.speed / (kGravity * std::tan(v.max_bank * std::numbers::pi / 180));
  return 2 * r + 25;
}

void fly_vehicle(const schedule::Problem& p, const schedule::VehiclePlan& vp, const std::vector<Sample>& s,
                 const CheckOptions& o, FlightReport& r) {
  const mission::Vehicle& veh = p.m().vehicle(p.m().vehicle_index(vp.id));
  const double radius = capture_radius(veh, o);
  std::size_t cursor = 0;
  bool lost = false;
  for (const schedule::ScheduledObjective& so : vp.schedule) {
    ObjectiveFlight of{vp.id, so.task, so.atom, so.start};
    const auto ps = planned_start(p.m(), vp, so);
    if (!ps) {
      r.problems.push_back(fmt::format("vehicle {}: objective {} has no task option in the scenario", vp.id, so.task));
      r.objectives.push_back(of);
      lost = true;
      continue;
    }
    const auto a = lost ? std::nullopt : approach(s, cursor, ps->entry, radius);
    if (!a) {
      r.problems.push_back(fmt::format("vehicle {}: did not reach {} (within {:.0f} m of its entry point){}", vp.id,
                                       so.task, radius, lost ? " after an objective it missed" : " in the record"));
      r.objectives.push_back(of);
      lost = true;
      continue;
    }
    of.reached = true;
    of.flown_arrive = a->t;
    of.miss = a->distance;
    of.flown_start = a->t;
    cursor = a->next;
    if (ps->hold >= kMinHold) {
      // AMASE fires the stop's LoiterAction when it captures the waypoint
      // (up to 2 turn radii early), loiters, then flies on: the start is
      // the end of that loiter less the part of the hold after the start.
      std::size_t i = cursor > 0 ? cursor - 1 : 0;
      while (i > 0 && s[i - 1].loiter) --i;  // the loiter may begin before the approach
      std::size_t k = i;
      while (k < s.size() && !s[k].loiter && s[k].t <= a->t + ps->hold + 60) ++k;
      std::size_t e = k;
      while (e < s.size() && s[e].loiter) ++e;
      if (k < s.size() && s[k].loiter && e < s.size()) {
        // Back over the point after the loiter (it circles at a turn radius):
        // that pass is the departure; the loiter's end when there is none.
        of.held = true;
        double depart = s[e].t;
        const auto back = approach(s, e, ps->entry, radius);
        if (back && back->t <= s[e].t + 2 * radius / std::max(veh.speed, 1.0) + 30) {
          depart = back->t;
          cursor = back->next;
        } else {
          cursor = e;
        }
        of.flown_start = depart - ps->after_start;
      } else {
        r.problems.push_back(fmt::format("vehicle {}: at {} the plan holds {:.1f} s but AMASE {}", vp.id, so.task,
                                         ps->hold,
                                         k < s.size() && s[k].loiter ? "was still loitering when the record ends"
                                                                     : "did not loiter"));
        cursor = e;
      }
    }
    r.objectives.push_back(of);
  }
}

}  // namespace

std::vector<render::Track> flown_tracks(const schedule::Plan& plan, const interop::LocalFrame& frame,
                                        const interop::AmaseRecord& record, double time_offset) {
  std::vector<render::Track> out;
  for (const schedule::VehiclePlan& vp : plan.vehicles) {
    render::Track t{vp.id, {}};
    for (const Sample& s : samples_of(vehicle_number(vp.id), frame, record, time_offset)) t.points.push_back(s.at);
    out.push_back(std::move(t));
  }
  return out;
}

FlightReport check_flight(const schedule::Problem& p, const schedule::Plan& plan, const interop::LocalFrame& frame,
                          const interop::AmaseRecord& record, const CheckOptions& o) {
  FlightReport r;
  std::vector<long long> ids;
  for (const schedule::VehiclePlan& vp : plan.vehicles) {
    if (p.m().vehicle_index(vp.id) < 0) throw mission::InputError("plan", fmt::format("no vehicle \"{}\"", vp.id));
    ids.push_back(vehicle_number(vp.id));
  }
  if (o.time_offset) {
    r.time_offset = *o.time_offset;
  } else {
    const auto c = std::find_if(record.commands.begin(), record.commands.end(), [&](const interop::AmaseCommand& mc) {
      return std::find(ids.begin(), ids.end(), mc.vehicle) != ids.end();
    });
    if (c == record.commands.end()) {
      r.problems.push_back("the record holds no MissionCommand for a vehicle of the plan (give the time offset)");
      return r;
    }
    r.time_offset = c->time;
  }
  for (std::size_t v = 0; v < plan.vehicles.size(); ++v) {
    const auto s = samples_of(ids[v], frame, record, r.time_offset);
    if (!plan.vehicles[v].schedule.empty() && s.empty()) {
      r.problems.push_back(fmt::format("vehicle {}: no AirVehicleState in the record", plan.vehicles[v].id));
      continue;
    }
    if (!s.empty()) {
      const auto& veh = p.m().vehicle(p.m().vehicle_index(plan.vehicles[v].id));
      r.notes.push_back(fmt::format("vehicle {}: first recorded {:.1f} m from its planned start", veh.id,
                                    mission::distance(s.front().at, veh.position)));
    }
    fly_vehicle(p, plan.vehicles[v], s, o, r);
  }
  // Objectives the plan starts at one instant must start together.
  for (const render::SyncInstant& si : render::sync_instants(p, plan)) {
    SyncFlight sf{si.time, si.atoms, 0, 0, true};
    bool first = true;
    for (int atom : si.atoms) {
      const auto of = std::find_if(r.objectives.begin(), r.objectives.end(), [&](const ObjectiveFlight& x) {
        return x.atom == atom;
      });
      if (of == r.objectives.end() || !of->reached) {
        sf.complete = false;
        continue;
      }
      sf.earliest = first ? of->flown_start : std::min(sf.earliest, of->flown_start);
      sf.latest = first ? of->flown_start : std::max(sf.latest, of->flown_start);
      first = false;
    }
    if (!sf.complete) {
      r.problems.push_back(fmt::format("the objectives planned to start together at {:.1f} s were not all flown",
                                       si.time));
    } else if (sf.spread() > o.sync_tolerance) {
      r.problems.push_back(fmt::format("the objectives planned to start together at {:.1f} s started {:.1f} s apart "
                                       "(tolerance {:.1f} s)",
                                       si.time, sf.spread(), o.sync_tolerance));
    }
    r.syncs.push_back(std::move(sf));
  }
  return r;
}

std::string format_report(const FlightReport& r, const CheckOptions& o) {
  std::string out = fmt::format("plan time 0 = simulation time {:.2f} s\n", r.time_offset);
  out += fmt::format("{:<8} {:<10} {:>6} {:>10} {:>10} {:>8} {:>7}  {}\n", "vehicle", "task", "atom", "planned",
                     "flown", "diff", "miss_m", "how");
  double worst = 0;
  for (const ObjectiveFlight& of : r.objectives) {
    if (!of.reached) {
      out += fmt::format("{:<8} {:<10} {:>6} {:>10.1f} {:>10} {:>8} {:>7}  not reached\n", of.vehicle, of.task,
                         of.atom, of.planned_start, "-", "-", "-");
      continue;
    }
    worst = std::max(worst, std::abs(of.difference()));
    out += fmt::format("{:<8} {:<10} {:>6} {:>10.1f} {:>10.1f} {:>+8.1f} {:>7.0f}  {}\n", of.vehicle, of.task, of.atom,
                       of.planned_start, of.flown_start, of.difference(), of.miss,
                       of.held ? "end of loiter" : "closest approach");
  }
  out += fmt::format("largest |flown - planned| start: {:.1f} s\n", worst);
  for (const SyncFlight& sf : r.syncs) {
    out += fmt::format("sync at {:.1f} s ({} objectives): ", sf.planned, sf.atoms.size());
    out += sf.complete ? fmt::format("flown {:.1f} .. {:.1f} s, spread {:.1f} s (tolerance {:.1f} s)\n", sf.earliest,
                                     sf.latest, sf.spread(), o.sync_tolerance)
                       : std::string("not all flown\n");
  }
  for (const std::string& n : r.notes) out += "note: " + n + "\n";
  for (const std::string& pr : r.problems) out += "problem: " + pr + "\n";
  // Only what was checked: order, holds ended, synchronized starts; the
  // start differences above are measured, not judged.
  out += r.ok() ? fmt::format("check passed: every objective reached in the planned order, every hold ended, "
                              "synchronized starts within {:.1f} s\n",
                              o.sync_tolerance)
                : fmt::format("check failed: {} problem{}\n", r.problems.size(), r.problems.size() == 1 ? "" : "s");
  return out;
}

}  // namespace spaplan::flight
