// The residual problem of a replan (docs/semantics.md, "Replanning").
//
// 1. The old plan must verify; its objectives are split at T into finished
//    (end <= T), under way (start < T < end) and future (start >= T).
// 2. The residual term: the term restricted to what has not finished. A
//    `+` with a started objective is resolved to that branch; finished
//    objectives disappear, and nodes left with one operand collapse to it,
//    as in spec::step. Under completion semantics this is exactly the
//    state the operational semantics reaches after the executed trace (the
//    started objectives in start order, synchronized starts as joint moves,
//    checked with spec::moves/apply), except that objectives under way stay.
// 3. Stand-ins keep the constraints the past still imposes:
//    - an objective under way becomes a stand-in objective flown by a
//      stand-in vehicle that waits at its entry until its start: it starts
//      at its old start and lasts as long, so everything that must follow it
//      still does; its real vehicle is free only at its end, at its exit;
//    - an `S` whose left side has finished but whose right side has not
//      started (a *pending* synchronized start) gets a zero-length stand-in
//      left side at the left side's end, so the right side's initial
//      objectives still start together, and the delay still holds;
//    - (cumulative cost) anchors make the residual cost the whole plan's
//      plus constants (below, "Anchors").
// 4. Lost vehicles leave the team: their atoms become impossible, a `+`
//    branch with an impossible atom is dropped, and an impossible term
//    means the rest of the mission cannot be flown (Infeasible).
// 5. Windows: absolute ones (and relative ones whose reference lies in the
//    past) become absolute windows on each residual atom; a relative one
//    whose reference is still to come stays on its (residual) subterm.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "residual_term.hpp"
#include "spaplan/replan/replan.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/spec/parser.hpp"
#include "spaplan/spec/semantics.hpp"

namespace spaplan::replan {

using namespace detail;

namespace {

double heading_of(Point a, Point b) {
  double h = std::atan2(b.x - a.x, b.y - a.y) * 180.0 / std::numbers::pi;
  if (h < 0) h += 360.0;
  return h;
}

// Direction of motion along the waypoints at t (nullopt when holding still).
std::optional<double> heading_at(const schedule::VehiclePlan& vp, double t) {
  const auto& w = vp.waypoints;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    if (w[i].t <= t && t < w[i + 1].t) {
      Point a{w[i].x, w[i].y}, b{w[i + 1].x, w[i + 1].y};
      if (mission::distance(a, b) > 1e-9) return heading_of(a, b);
      return std::nullopt;
    }
  }
  return std::nullopt;
}

// Inside a ring (even-odd), or within 1e-6 m of its boundary.
bool in_or_on(const std::vector<Point>& ring, Point p) {
  bool in = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point a = ring[i], b = ring[j];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double f = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    if (mission::distance(p, Point{a.x + f * dx, a.y + f * dy}) < 1e-6) return true;
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * dx / dy) in = !in;
  }
  return in;
}

// Whether travel could start at p: not inside a keep-out zone grown by its
// padding, nor on its boundary (where rounding decides).
bool blocked(const std::vector<mission::PaddedZone>& zones, Point p) {
  for (const auto& z : zones) {
    if (!in_or_on(z.outer, p)) continue;
    bool in_hole = false;
    for (const auto& h : z.holes)
      in_hole = in_hole || (in_or_on(h, p) &&
                            !std::any_of(h.begin(), h.end(), [&](Point q) { return mission::distance(p, q) < 1e-6; }));
    if (!in_hole) return true;
  }
  return false;
}

std::string unique_id(const std::string& base, const std::set<std::string>& used) {
  std::string id = base;
  for (int k = 2; used.count(id); ++k) id = fmt::format("{}-{}", base, k);
  return id;
}

// Where each vehicle is when the rest starts, from the plan and the
// reported states; lost vehicles marked.
void place_vehicles(const schedule::Problem& original, const schedule::Plan& plan, const Request& rq, const Past& past,
                    Residual& r, std::vector<bool>& lost) {
  const auto& m = original.m();
  const double at = rq.at;
  // Vehicles: lost, under way, where they are.
  const int V = m.vehicle_count();
  std::vector<std::string> vehicle_ids;
  for (int v = 0; v < V; ++v) vehicle_ids.push_back(m.vehicle(v).id);
  std::vector<const VehicleState*> state(V, nullptr);
  for (const VehicleState& s : rq.states.vehicles) {
    const int v = m.vehicle_index(s.id);
    if (v < 0)
      throw InputError(rq.states.source + ": " + s.where + ".id",
                       fmt::format("unknown vehicle \"{}\" (expected one of: {})", s.id, list_ids(vehicle_ids)));
    state[v] = &s;
  }
  std::vector<const schedule::VehiclePlan*> vplan(V, nullptr);
  for (const auto& vp : plan.vehicles)
    if (int v = m.vehicle_index(vp.id); v >= 0) vplan[v] = &vp;
  r.vehicles.assign(V, {});
  lost.assign(V, false);
  const std::vector<mission::PaddedZone> zones =
      m.scenario().keep_out.empty() || m.travel_model() == mission::TravelModel::Euclid
          ? std::vector<mission::PaddedZone>{}
          : mission::padded_zones(m.scenario());
  for (int v = 0; v < V; ++v) {
    const auto& veh = m.vehicle(v);
    VehicleStart& vs = r.vehicles[v];
    vs.cut = at;
    // Where it last was for sure: its start, or the exit of its last started objective.
    Point known = veh.position;
    double known_t = veh.start_time;
    std::string known_what = "its start";
    for (int a : r.started) {
      if (past.vehicle[a] != v) continue;
      known = original.m().options(original.atoms[a].task, v)[past.rec[a]->option].exit;
      known_t = past.rec[a]->end;
      known_what = fmt::format("the end of {} (atom {})", original.atoms[a].text, a);
      if (!past.finished[a]) {
        vs.under_way = a;
        vs.cut = past.rec[a]->end;
      }
    }
    if (vs.under_way >= 0) {
      const auto& opt = original.m().options(original.atoms[vs.under_way].task, v)[past.rec[vs.under_way]->option];
      vs.position = opt.exit;
      vs.time = past.rec[vs.under_way]->end;
      if (opt.path.size() >= 2) vs.heading = heading_of(opt.path[opt.path.size() - 2], opt.path.back());
    } else if (at <= veh.start_time) {
      vs.position = veh.position;
      vs.time = veh.start_time;
      vs.heading = veh.heading;
    } else {
      const auto* vp = vplan[v];
      std::optional<Point> pos = vp ? position_at(*vp, at) : std::nullopt;
      vs.position = pos.value_or(veh.position);
      vs.time = at;
      vs.heading = vp ? heading_at(*vp, at) : std::nullopt;
      if (!vs.heading && vs.position == veh.position) vs.heading = veh.heading;
      // Travelling along a keep-out zone (routes follow the grown zones'
      // edges): where rounding may put the point inside, it is taken to be
      // at the next corner of its route, when it gets there.
      if (vp && !zones.empty() && blocked(zones, vs.position)) {
        for (const auto& w : vp->waypoints) {
          if (w.t <= at) continue;
          r.notes.push_back(
              fmt::format("{} is travelling along a keep-out zone at T = {}: it is taken to be at the "
                          "next corner of its route, ({}, {}) at {}",
                          veh.id, num(at), num(w.x), num(w.y), num(w.t)));
          vs.heading = std::nullopt;
          vs.position = Point{w.x, w.y};
          vs.time = w.t;
          break;
        }
      }
      // Loitering for an objective: taken to be at the point it loiters
      // for (the pattern starts and ends there), ready at T.
      if (vp) {
        for (const auto& so : vp->schedule) {
          if (so.arrive <= at && at < so.start) {
            const int task = m.task_index(so.task);
            vs.position = m.options(task, v)[so.option].entry;
            vs.heading = std::nullopt;
          }
        }
      }
    }
    // Its past, as the old plan has it.
    for (int a : r.started) {
      if (past.vehicle[a] != v) continue;
      vs.past.push_back(*past.rec[a]);
      vs.past.back().atom = a;
    }
    if (const auto* vp = vplan[v]) {
      for (const auto& w : vp->waypoints)
        if (w.t <= vs.cut) vs.past_waypoints.push_back(w);
      if (!vp->waypoints.empty() && vs.cut < vp->waypoints.back().t &&
          (vs.past_waypoints.empty() || vs.past_waypoints.back().t < vs.cut)) {
        const Point here = *position_at(*vp, vs.cut);
        vs.past_waypoints.push_back({here.x, here.y, vs.cut, "travel", ""});
      }
    }
    const VehicleState* s = state[v];
    if (!s) continue;
    const std::string where = rq.states.source + ": " + s->where;
    if (s->lost) {
      vs.lost = lost[v] = true;
      if (vs.under_way >= 0)
        r.notes.push_back(
            fmt::format("{} is lost during {} (atom {}, started at {}): the plan keeps it, since it "
                        "started before T",
                        veh.id, original.atoms[vs.under_way].text, vs.under_way, num(past.rec[vs.under_way]->start)));
      continue;
    }
    if (s->time) {
      if (*s->time < at - tol(at))
        throw InputError(
            where + ".time",
            fmt::format("expected a time at or after T = {} (the replanning time), got {}", num(at), num(*s->time)));
      if (vs.under_way >= 0 && *s->time < vs.time - tol(vs.time))
        throw InputError(where + ".time",
                         fmt::format("{} is flying {} (atom {}) until {}, so it cannot be ready at {}", veh.id,
                                     original.atoms[vs.under_way].text, vs.under_way, num(vs.time), num(*s->time)));
      vs.time = *s->time;
    }
    if (s->position) {
      vs.position = *s->position;
      vs.heading = std::nullopt;
      const double need = m.min_travel_time(v, known, vs.position);
      if (known_t + need > vs.time + tol(vs.time))
        throw InputError(where + ".position",
                         fmt::format("{} cannot be at ({}, {}) at {}: from {} at ({}, {}) at {} it needs {} s at its "
                                     "maximum speed {} m/s",
                                     veh.id, num(vs.position.x), num(vs.position.y), num(vs.time), known_what,
                                     num(known.x), num(known.y), num(known_t), num(need), num(veh.max_speed)));
    }
    if (s->heading) vs.heading = *s->heading;
  }
}

void add_anchors(const schedule::Problem& original, const Residual& r, const std::vector<bool>& lost, Builder& b,
                 std::optional<Term>& kept) {
  const auto& m = original.m();
  const int V = m.vehicle_count();
  // Anchors (cumulative cost). The whole plan counts a vehicle until the
  // end of its past even if it gets nothing more to do, while the residual
  // mission would count such a vehicle 0. So each vehicle with a past gets
  // a zero-length anchor at its ready point, flown either by itself (no
  // cost when it flies more anyway: it flies the anchor first) or by a
  // stand-in vehicle that is there at the end of its past (which then adds
  // just that end): the residual cost is the whole plan's cost plus
  // constants. A vehicle under way, ready at the end of its objective,
  // needs no alternative.
  if (original.cost == mission::CostKind::Cumulative) {
    std::vector<Term> anchors;
    for (int v = 0; v < V; ++v) {
      const VehicleStart& vs = r.vehicles[v];
      if (lost[v] || vs.past.empty()) continue;
      double past_end = 0;
      for (const auto& so : vs.past) past_end = std::max(past_end, so.end);
      StandIn s;
      s.vehicle = v;
      s.point = vs.position;
      s.start = vs.time;
      s.loc = original.term.loc;
      s.what = fmt::format("the completion of {} (at least {}, the end of its past)", m.vehicle(v).id, num(past_end));
      StandIn g = s;
      const int own = static_cast<int>(b.standins.size());
      Term mine = b.standin_atom(std::move(s));
      if (vs.time <= past_end) {
        anchors.push_back(std::move(mine));
        continue;
      }
      g.vehicle = -1;
      g.shares = own;
      g.start = past_end;
      Term alt;
      alt.op = Op::Alt;
      alt.loc = original.term.loc;
      alt.kids.push_back(std::move(mine));
      alt.kids.push_back(b.standin_atom(std::move(g)));
      anchors.push_back(std::move(alt));
    }
    if (!anchors.empty()) {
      if (kept->op != Op::Par || kept->window) {
        Term par;
        par.op = Op::Par;
        par.loc = kept->loc;
        par.kids.push_back(std::move(*kept));
        kept = std::move(par);
      }
      for (Term& a : anchors) kept->kids.push_back(std::move(a));
    }
  }
}

// Stand-in ids that clash with nothing in the scenario; the residual term
// renumbered, with its labels.
void name_standins(const schedule::Problem& original, const Builder& b, Term term, Residual& r,
                   std::vector<std::string>& s_task, std::vector<std::string>& s_vehicle) {
  const auto& m = original.m();
  std::set<std::string> used;
  for (const auto& v : m.scenario().vehicles) used.insert(v.id);
  for (const auto& t : m.scenario().tasks) used.insert(t.id);
  for (std::size_t k = 0; k < b.standins.size(); ++k) {
    if (b.standins[k].vehicle >= 0) {
      s_vehicle.push_back(m.vehicle(b.standins[k].vehicle).id);
    } else {
      s_vehicle.push_back(unique_id(fmt::format("replan-standin-{}", k + 1), used));
      used.insert(s_vehicle.back());
    }
    if (b.standins[k].shares >= 0) {
      s_task.push_back(s_task[b.standins[k].shares]);
    } else {
      s_task.push_back(unique_id(fmt::format("replan-standin-task-{}", k + 1), used));
      used.insert(s_task.back());
    }
  }
  r.term = std::move(term);
  std::vector<int> standin_of;
  renumber(r.term, s_task, s_vehicle, r.original_atom, standin_of);
  for (std::size_t i = 0; i < r.original_atom.size(); ++i) {
    const int a = r.original_atom[i];
    r.label.push_back(a >= 0 ? fmt::format("{} (atom {})", original.atoms[a].text, a) : b.standins[standin_of[i]].what);
  }
}

// Absolute windows, atom by atom.
void absolute_windows(const schedule::Problem& original, const Builder& b, Residual& r) {
  std::vector<Term*> residual_atoms;
  {
    std::vector<Term*> stack{&r.term};
    while (!stack.empty()) {
      Term* t = stack.back();
      stack.pop_back();
      if (t->is_atom()) {
        residual_atoms.push_back(t);
        continue;
      }
      for (auto it = t->kids.rbegin(); it != t->kids.rend(); ++it) stack.push_back(&*it);
    }
  }
  for (Term* t : residual_atoms) {
    const int a = r.original_atom[t->atom];
    if (a < 0 || (b.lo[a] == -kInf && b.hi[a] == kInf)) continue;
    if (t->window)
      throw InputError("spec", fmt::format("{}:{}: replanning needs both a relative and an absolute window on {} "
                                           "(not supported yet)",
                                           t->loc.line, t->loc.column, original.atoms[a].text));
    t->window = Window{false, std::max(0.0, b.lo[a]), b.hi[a]};
  }
}

// The residual scenario: the vehicles that are not lost, where they are;
// the tasks the residual term names; the stand-ins' vehicles and tasks.
void residual_scenario(const schedule::Problem& original, const Builder& b, const std::vector<bool>& lost,
                       const std::vector<std::string>& s_task, const std::vector<std::string>& s_vehicle,
                       Residual& r) {
  const auto& m = original.m();
  const int V = m.vehicle_count();
  const auto& sc = m.scenario();
  r.scenario.name = sc.name;
  r.scenario.objective = sc.objective;
  r.scenario.dot = sc.dot;
  r.scenario.keep_out = sc.keep_out;
  r.scenario.zone_padding = sc.zone_padding;
  r.scenario.travel = sc.travel;
  r.scenario.origin_lat = sc.origin_lat;
  r.scenario.origin_lon = sc.origin_lon;
  r.scenario.origin_alt = sc.origin_alt;
  r.scenario.spec = spec::print(r.term);
  std::vector<std::string> team;
  for (int v = 0; v < V; ++v) {
    if (lost[v]) continue;
    mission::Vehicle veh = m.vehicle(v);
    veh.position = r.vehicles[v].position;
    veh.start_time = r.vehicles[v].time;
    veh.heading = r.vehicles[v].heading;
    team.push_back(veh.id);
    r.scenario.vehicles.push_back(std::move(veh));
  }
  std::vector<bool> named(m.task_count(), false);
  for (int a : r.original_atom)
    if (a >= 0) named[original.atoms[a].task] = true;
  for (int t = 0; t < m.task_count(); ++t) {
    if (!named[t]) continue;
    mission::Task task = m.task(t);
    task.vehicles.clear();
    for (int v : m.eligible_vehicles(t))
      if (!lost[v]) task.vehicles.push_back(m.vehicle(v).id);
    r.scenario.tasks.push_back(std::move(task));
  }
  for (std::size_t k = 0; k < b.standins.size(); ++k) {
    const StandIn& s = b.standins[k];
    if (s.vehicle < 0) {
      mission::Vehicle veh;
      veh.id = s_vehicle[k];
      veh.position = s.point;
      veh.speed = veh.min_speed = veh.max_speed = 1;
      veh.start_time = s.start;
      r.scenario.vehicles.push_back(std::move(veh));
    }
    if (s.shares >= 0) continue;
    mission::Task task;
    task.id = s_task[k];
    task.kind = mission::TaskKind::Point;
    task.position = s.point;
    task.duration = s.duration;
    task.vehicles = {s_vehicle[k]};
    for (std::size_t j = k + 1; j < b.standins.size(); ++j)
      if (b.standins[j].shares == static_cast<int>(k)) task.vehicles.push_back(s_vehicle[j]);
    r.scenario.tasks.push_back(std::move(task));
  }
}

}  // namespace

std::optional<Point> position_at(const schedule::VehiclePlan& vp, double t) {
  const auto& w = vp.waypoints;
  if (w.empty()) return std::nullopt;
  if (t <= w.front().t) return Point{w.front().x, w.front().y};
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    if (w[i].t <= t && t < w[i + 1].t) {
      const double f = (t - w[i].t) / (w[i + 1].t - w[i].t);
      return Point{w[i].x + f * (w[i + 1].x - w[i].x), w[i].y + f * (w[i + 1].y - w[i].y)};
    }
  }
  return Point{w.back().x, w.back().y};
}

Residual make_residual(const schedule::Problem& original, const schedule::Plan& plan_in, const Request& rq) {
  const auto& m = original.m();
  const double at = rq.at;
  if (!std::isfinite(at) || at < 0)
    throw InputError("at", fmt::format("expected a non-negative finite time (seconds from mission start), got {}", at));

  // The plan must be a valid plan of this mission: its past is kept as is.
  if (auto errs = schedule::verify(original, plan_in); !errs.empty()) {
    throw InputError(rq.plan_source, fmt::format("the plan does not verify against the scenario ({} violation{}; "
                                                 "the first: {}); replanning keeps its past, so it must be valid",
                                                 errs.size(), errs.size() == 1 ? "" : "s", errs.front()));
  }
  schedule::Plan plan = plan_in;
  bool need_waypoints = false;
  for (const auto& vp : plan.vehicles)
    need_waypoints = need_waypoints || (!vp.schedule.empty() && vp.waypoints.empty());
  if (need_waypoints) schedule::add_waypoints(original, plan);

  Residual r;
  r.at = at;
  const Past past = read_past(original, plan, at);
  const int A = original.atom_count();
  for (int a = 0; a < A; ++a)
    if (past.started[a]) r.started.push_back(a);
  std::stable_sort(r.started.begin(), r.started.end(), [&](int x, int y) {
    return past.rec[x]->start < past.rec[y]->start || (past.rec[x]->start == past.rec[y]->start && x < y);
  });
  if (original.dot == mission::DotSemantics::Completion) check_trace(original, past, r.started, rq.plan_source);

  // Vehicles: lost, under way, where they are.
  std::vector<bool> lost;
  place_vehicles(original, plan, rq, past, r, lost);
  const int V = m.vehicle_count();

  // The residual term.
  Builder b(original, past);
  r.order_relaxed =
      original.dot == mission::DotSemantics::Assignment && started_after_open(original.term, past, b.dead);
  std::optional<Term> rest = b.restrict(original.term);
  bool real_left = false;
  if (rest) {
    std::vector<int> atoms;
    collect_atoms(*rest, atoms);
    real_left = std::any_of(atoms.begin(), atoms.end(), [](int a) { return a >= 0; });
  }
  if (!real_left) {
    r.nothing_left = true;
    return r;
  }
  Pruner pr{original, lost, {}};
  std::vector<std::string> reasons;
  std::optional<Term> kept = pr.prune(*rest, reasons);
  if (!kept) {
    std::vector<std::string> ids;
    for (int v = 0; v < V; ++v)
      if (lost[v]) ids.push_back(m.vehicle(v).id);
    std::sort(reasons.begin(), reasons.end());
    reasons.erase(std::unique(reasons.begin(), reasons.end()), reasons.end());
    std::string all;
    for (const std::string& x : reasons) all += (all.empty() ? "" : "; ") + x;
    throw Infeasible(fmt::format("the rest of the mission after T = {} cannot be flown without {}: {}", num(at),
                                 list_ids(ids), all));
  }
  for (std::string& d : pr.dropped) r.notes.push_back(std::move(d));

  // Anchors (cumulative cost): see add_anchors.
  add_anchors(original, r, lost, b, kept);

  std::vector<std::string> s_task, s_vehicle;
  name_standins(original, b, std::move(*kept), r, s_task, s_vehicle);
  absolute_windows(original, b, r);

  residual_scenario(original, b, lost, s_task, s_vehicle, r);
  return r;
}

}  // namespace spaplan::replan
