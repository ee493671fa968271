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

#include "spaplan/replan/replan.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/spec/parser.hpp"
#include "spaplan/spec/semantics.hpp"

namespace spaplan::replan {

namespace {

using mission::InputError;
using mission::Point;
using schedule::ScheduledObjective;
using spec::Op;
using spec::Term;
using spec::Window;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) { return fmt::format("{:.6g}", v); }

double tol(double t) { return 1e-6 * std::max(1.0, std::abs(t)); }

std::string list_ids(const std::vector<std::string>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size() && i < 12; ++i) out += (i ? ", " : "") + ids[i];
  if (ids.size() > 12) out += fmt::format(", ... ({} in all)", ids.size());
  return out;
}

// The old plan, by original atom.
struct Past {
  std::vector<const ScheduledObjective*> rec;
  std::vector<int> vehicle;  // -1: not flown in the old plan
  std::vector<bool> started, finished;
  bool is_under_way(int a) const { return started[a] && !finished[a]; }
};

Past read_past(const schedule::Problem& p, const schedule::Plan& plan, double at) {
  const auto& m = p.m();
  const int A = p.atom_count();
  Past past;
  past.rec.assign(A, nullptr);
  past.vehicle.assign(A, -1);
  past.started.assign(A, false);
  past.finished.assign(A, false);
  for (const auto& vp : plan.vehicles) {
    const int v = m.vehicle_index(vp.id);
    for (const auto& so : vp.schedule) {
      int a = so.atom;
      if (a < 0) {  // the verifier accepted the plan, so the match is unique
        const int task = m.task_index(so.task);
        for (int k = 0; k < A; ++k)
          if (p.atoms[k].task == task && std::binary_search(p.atoms[k].vehicles.begin(), p.atoms[k].vehicles.end(), v))
            a = k;
      }
      if (a < 0 || a >= A) continue;
      past.rec[a] = &so;
      past.vehicle[a] = v;
      past.started[a] = so.start < at;
      past.finished[a] = so.start < at && so.end <= at;
    }
  }
  return past;
}

bool any_started(const Term& t, const Past& past) {
  if (t.is_atom()) return past.started[t.atom];
  return std::any_of(t.kids.begin(), t.kids.end(), [&](const Term& k) { return any_started(k, past); });
}

bool any_unfinished_selected(const Term& t, const Past& past) {
  if (t.is_atom()) return past.rec[t.atom] != nullptr && !past.finished[t.atom];
  return std::any_of(t.kids.begin(), t.kids.end(), [&](const Term& k) { return any_unfinished_selected(k, past); });
}

void collect_atoms(const Term& t, std::vector<int>& out) {
  if (t.is_atom()) {
    out.push_back(t.atom);
    return;
  }
  for (const Term& k : t.kids) collect_atoms(k, out);
}

// Atoms that can no longer run: in a `+` branch other than the one whose
// objective has started.
void mark_dead(const Term& t, const Past& past, bool dead, std::vector<bool>& out) {
  if (t.is_atom()) {
    out[t.atom] = dead;
    return;
  }
  int chosen = -1;
  if (t.op == Op::Alt) {
    for (std::size_t i = 0; i < t.kids.size(); ++i)
      if (any_started(t.kids[i], past)) chosen = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < t.kids.size(); ++i)
    mark_dead(t.kids[i], past, dead || (chosen >= 0 && chosen != static_cast<int>(i)), out);
}

// A stand-in: an objective under way, or the finished left side of a
// pending synchronized start.
struct StandIn {
  int under_way = -1;  // original atom, or -1 for a pending `S`
  int vehicle = -1;    // an anchor: flown by this (real) vehicle
  int shares = -1;     // flies the task of this stand-in (an anchor's alternative)
  Point point;         // where its vehicle waits and its task is
  double start = 0;
  double duration = 0;
  spec::SourceLoc loc;
  std::string what;  // for the notes
};

struct Builder {
  const schedule::Problem& p;
  const Past& past;
  std::vector<bool> dead;
  // Windows precomputed on the original term.
  std::vector<double> lo, hi;   // by original atom: absolute window (intersection)
  std::set<const Term*> carry;  // nodes whose relative window stays on the residual subterm
  std::vector<StandIn> standins;

  Builder(const schedule::Problem& problem, const Past& pa) : p(problem), past(pa) {
    const int A = p.atom_count();
    dead.assign(A, false);
    mark_dead(p.term, past, false, dead);
    lo.assign(A, -kInf);
    hi.assign(A, kInf);
    std::vector<std::pair<const Term*, int>> path;
    windows(p.term, path);
  }

  const mission::TaskOption& option_of(int a) const {
    const auto* so = past.rec[a];
    return p.m().options(p.atoms[a].task, past.vehicle[a])[so->option];
  }

  // ---------------------------------------------------------------- windows

  void windows(const Term& t, std::vector<std::pair<const Term*, int>>& path) {
    if (t.window) {
      const Window& w = *t.window;
      std::vector<int> atoms;
      collect_atoms(t, atoms);
      std::optional<double> ref = 0.0;
      if (w.relative) {
        for (auto it = path.rbegin(); it != path.rend(); ++it) {
          const Term& parent = *it->first;
          const int i = it->second;
          if (i == 0 || (parent.op != Op::Seq && parent.op != Op::Sync && parent.op != Op::StartAfter)) continue;
          std::vector<int> refs;
          for (int j = 0; j < i; ++j) collect_atoms(parent.kids[j], refs);
          ref = reference(refs, parent.op == Op::StartAfter);
          break;
        }
      }
      if (ref) {
        for (int a : atoms) {
          lo[a] = std::max(lo[a], *ref + w.lo);
          hi[a] = std::min(hi[a], *ref + w.hi);
        }
      } else {
        carry.insert(&t);
      }
    }
    for (std::size_t i = 0; i < t.kids.size(); ++i) {
      path.emplace_back(&t, static_cast<int>(i));
      windows(t.kids[i], path);
      path.pop_back();
    }
  }

  // The reference time of a relative window when the past fixes it: the
  // latest end of the preceding objectives once none of them is still to
  // run, or (for `~`) the earliest start once one of them has started.
  std::optional<double> reference(const std::vector<int>& refs, bool start_of) const {
    if (start_of) {
      std::optional<double> first;
      for (int a : refs)
        if (past.started[a]) first = std::min(first.value_or(kInf), past.rec[a]->start);
      return first;
    }
    double last = -kInf;
    for (int a : refs) {
      if (!past.started[a] && !dead[a]) return std::nullopt;
      if (past.started[a]) last = std::max(last, past.rec[a]->end);
    }
    return last == -kInf ? 0.0 : last;
  }

  // ---------------------------------------------------------------- restrict

  Term standin_atom(StandIn s) {
    Term a;
    a.op = Op::Atom;
    a.loc = s.loc;
    a.atom = -1 - static_cast<int>(standins.size());
    standins.push_back(std::move(s));
    return a;
  }

  static std::optional<Term> collapse(Term node) {
    if (node.kids.empty()) return std::nullopt;
    if (node.kids.size() == 1) {
      Term only = std::move(node.kids[0]);
      return only;
    }
    return node;
  }

  // A node like t without kids (operator, location; no window).
  static Term shell(const Term& t, Op op) {
    Term r;
    r.op = op;
    r.loc = t.loc;
    return r;
  }

  void carry_window(const Term& from, std::optional<Term>& into) const {
    if (!into || !carry.count(&from)) return;
    if (into->window && !(*into->window == *from.window)) {
      throw InputError("spec", fmt::format("{}:{}: replanning keeps the relative window on this term, whose reference "
                                           "is still to come, but what is left of the term has a window of its own "
                                           "(not supported yet)",
                                           from.loc.line, from.loc.column));
    }
    into->window = from.window;
  }

  std::optional<Term> restrict(const Term& t) {
    std::optional<Term> r = restrict_node(t);
    carry_window(t, r);
    return r;
  }

  std::optional<Term> restrict_node(const Term& t) {
    switch (t.op) {
      case Op::Atom: {
        const int a = t.atom;
        if (past.finished[a]) return std::nullopt;
        if (past.started[a]) {
          StandIn s;
          s.under_way = a;
          s.point = option_of(a).entry;
          s.start = past.rec[a]->start;
          s.duration = past.rec[a]->end - past.rec[a]->start;
          s.loc = t.loc;
          s.what = fmt::format("{} (atom {}, under way until {})", p.atoms[a].text, a, num(past.rec[a]->end));
          return standin_atom(std::move(s));
        }
        Term copy = t;
        copy.window.reset();
        copy.pending_sync = false;
        return copy;
      }
      case Op::Alt: {
        for (const Term& k : t.kids)
          if (any_started(k, past)) return restrict(k);  // the choice is made
        Term node = shell(t, Op::Alt);
        node.op_locs = t.op_locs;
        for (const Term& k : t.kids)
          if (auto r = restrict(k)) node.kids.push_back(std::move(*r));
        return collapse(std::move(node));
      }
      case Op::Par: {
        Term node = shell(t, Op::Par);
        node.op_locs = t.op_locs;
        for (const Term& k : t.kids)
          if (auto r = restrict(k)) node.kids.push_back(std::move(*r));
        return collapse(std::move(node));
      }
      case Op::Seq: {
        Term node = shell(t, Op::Seq);
        for (std::size_t i = 0; i < t.kids.size(); ++i) {
          if (auto r = restrict(t.kids[i])) {
            if (!node.kids.empty() && i - 1 < t.op_locs.size()) node.op_locs.push_back(t.op_locs[i - 1]);
            node.kids.push_back(std::move(*r));
          }
        }
        return collapse(std::move(node));
      }
      case Op::StartAfter: {
        if (!any_started(t.kids.front(), past)) {
          // Nothing of it has started (the later operands wait for the first).
          Term node = shell(t, Op::StartAfter);
          node.op_locs = t.op_locs;
          for (const Term& k : t.kids)
            if (auto r = restrict(k)) node.kids.push_back(std::move(*r));
          return collapse(std::move(node));
        }
        // The first operand has started: the others are free (as spec::step).
        Term node = shell(t, Op::Par);
        for (const Term& k : t.kids)
          if (auto r = restrict(k)) node.kids.push_back(std::move(*r));
        return collapse(std::move(node));
      }
      case Op::Sync:
        return restrict_sync(t);
    }
    return std::nullopt;
  }

  std::optional<Term> restrict_sync(const Term& t) {
    std::vector<std::optional<Term>> kids;
    for (const Term& k : t.kids) kids.push_back(restrict(k));
    // Finished operands come first (everything after an `S` waits for it).
    std::size_t lead = 0;
    while (lead < kids.size() && !kids[lead]) ++lead;
    Term node = shell(t, Op::Sync);
    auto delay = [&](std::size_t gap) { return gap < t.delays.size() ? t.delays[gap] : 0.0; };
    auto op_loc = [&](std::size_t gap) { return gap < t.op_locs.size() ? t.op_locs[gap] : t.loc; };
    std::size_t first = lead;
    if (lead > 0 && lead < kids.size() && !any_started(t.kids[lead], past)) {
      // A pending synchronized start: a stand-in for the finished left side.
      const std::size_t gap = lead - 1;
      int last = -1;
      std::vector<int> left;
      collect_atoms(t.kids[gap], left);
      for (int a : left)
        if (past.started[a] && (last < 0 || past.rec[a]->end > past.rec[last]->end)) last = a;
      if (last >= 0) {
        StandIn s;
        s.point = option_of(last).entry;
        s.start = past.rec[last]->end;
        s.duration = 0;
        s.loc = op_loc(gap);
        s.what = fmt::format("the synchronized start of `S` at {}:{} (its left side ended at {})", s.loc.line,
                             s.loc.column, num(s.start));
        node.kids.push_back(standin_atom(std::move(s)));
        node.delays.push_back(delay(gap));
        node.op_locs.push_back(op_loc(gap));
      }
    }
    for (std::size_t i = first; i < kids.size(); ++i) {
      if (!kids[i]) continue;  // (not after a valid past)
      if (!node.kids.empty()) {
        node.delays.push_back(delay(i - 1));
        node.op_locs.push_back(op_loc(i - 1));
      }
      node.kids.push_back(std::move(*kids[i]));
    }
    if (node.kids.size() == 1) node.delays.clear();
    return collapse(std::move(node));
  }
};

// ---------------------------------------------------------------- lost vehicles

struct Pruner {
  const schedule::Problem& p;
  const std::vector<bool>& lost;     // by vehicle
  std::vector<std::string> dropped;  // notes

  std::string why(const Term& a) const {
    const auto& info = p.atoms[a.atom];
    if (a.vehicle) return fmt::format("{} (atom {}) needs {}, which is lost", info.text, a.atom, *a.vehicle);
    std::vector<std::string> ids;
    for (int v : info.vehicles) ids.push_back(p.m().vehicle(v).id);
    return fmt::format("{} (atom {}) may be flown only by {}, all lost", info.text, a.atom, list_ids(ids));
  }

  // nullopt: impossible; `reasons` says why.
  std::optional<Term> prune(const Term& t, std::vector<std::string>& reasons) {
    if (t.is_atom()) {
      if (t.atom < 0) return t;  // a stand-in
      const auto& vs = p.atoms[t.atom].vehicles;
      if (std::all_of(vs.begin(), vs.end(), [&](int v) { return lost[v]; })) {
        reasons.push_back(why(t));
        return std::nullopt;
      }
      return t;
    }
    if (t.op == Op::Alt) {
      Term node = t;
      node.kids.clear();
      std::vector<std::string> mine;
      for (const Term& k : t.kids) {
        std::vector<std::string> r;
        if (auto x = prune(k, r)) {
          node.kids.push_back(std::move(*x));
        } else {
          mine.insert(mine.end(), r.begin(), r.end());
        }
      }
      if (node.kids.empty()) {
        reasons.insert(reasons.end(), mine.begin(), mine.end());
        return std::nullopt;
      }
      for (const std::string& r : mine)
        dropped.push_back(fmt::format("the `+` choice at {}:{}: a branch is dropped: {}", t.loc.line, t.loc.column, r));
      if (node.kids.size() == 1) {
        Term only = std::move(node.kids[0]);
        if (t.window) {
          if (only.window && !(*only.window == *t.window))
            throw InputError("spec", fmt::format("{}:{}: replanning cannot keep the window of this `+` on its only "
                                                 "remaining branch, which has a window of its own (not supported yet)",
                                                 t.loc.line, t.loc.column));
          only.window = t.window;
        }
        only.pending_sync = only.pending_sync || t.pending_sync;
        return only;
      }
      if (!mine.empty()) node.op_locs.clear();  // (the dropped branches' operators are gone)
      return node;
    }
    Term node = t;
    node.kids.clear();
    bool ok = true;
    for (const Term& k : t.kids) {
      if (auto x = prune(k, reasons)) {
        node.kids.push_back(std::move(*x));
      } else {
        ok = false;
      }
    }
    if (!ok) return std::nullopt;
    return node;
  }
};

// ---------------------------------------------------------------- vehicles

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

// Renumbers the atoms in written order; stand-ins get their ids.
void renumber(Term& t, const std::vector<std::string>& standin_task, const std::vector<std::string>& standin_vehicle,
              std::vector<int>& original, std::vector<int>& standin_of) {
  if (t.is_atom()) {
    if (t.atom < 0) {
      const int s = -1 - t.atom;
      t.task = standin_task[s];
      t.vehicle = standin_vehicle[s];
      original.push_back(-1);
      standin_of.push_back(s);
    } else {
      original.push_back(t.atom);
      standin_of.push_back(-1);
    }
    t.atom = static_cast<int>(original.size()) - 1;
    return;
  }
  for (Term& k : t.kids) renumber(k, standin_task, standin_vehicle, original, standin_of);
}

// Under assignment semantics: whether a started objective follows, in the
// term's order, an objective still to fly (the residual term no longer sees
// that the started one comes later in the global sequence).
bool started_after_open(const Term& t, const Past& past, const std::vector<bool>& dead) {
  if (t.is_atom()) return false;
  if (t.op == Op::Seq || t.op == Op::Sync) {
    bool open = false;
    for (const Term& k : t.kids) {
      std::vector<int> atoms;
      collect_atoms(k, atoms);
      if (open && std::any_of(atoms.begin(), atoms.end(), [&](int a) { return past.started[a]; })) return true;
      open = open || std::any_of(atoms.begin(), atoms.end(), [&](int a) { return !past.started[a] && !dead[a]; });
    }
  }
  return std::any_of(t.kids.begin(), t.kids.end(), [&](const Term& k) { return started_after_open(k, past, dead); });
}

// The executed trace through the operational semantics: the started
// objectives in start order, simultaneous ones as joint moves where the
// term offers them. Completion semantics only (under assignment semantics
// a plan's observations need not be traces: Remark 3.3 of the paper).
void check_trace(const schedule::Problem& p, const Past& past, const std::vector<int>& started,
                 const std::string& source) {
  spec::State s = p.term;
  std::size_t i = 0;
  while (i < started.size()) {
    const double t0 = past.rec[started[i]]->start;
    std::vector<int> group;
    while (i < started.size() && past.rec[started[i]]->start <= t0 + tol(t0)) group.push_back(started[i++]);
    while (!group.empty()) {
      bool moved = false;
      for (const spec::Move& mv : spec::moves(s)) {
        if (!std::all_of(mv.atoms.begin(), mv.atoms.end(),
                         [&](int a) { return std::find(group.begin(), group.end(), a) != group.end(); }))
          continue;
        auto next = spec::apply(s, mv);
        if (!next) continue;
        s = std::move(*next);
        for (int a : mv.atoms) group.erase(std::find(group.begin(), group.end(), a));
        moved = true;
        break;
      }
      if (!moved) {
        const int a = group.front();
        throw InputError(source, fmt::format("the executed part of the plan is not a trace of the spec: {} (atom {}) "
                                             "starts at {}, when the spec does not allow it",
                                             p.atoms[a].text, a, num(past.rec[a]->start)));
      }
    }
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
  std::vector<bool> lost(V, false);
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

  // Stand-in ids that clash with nothing in the scenario.
  std::set<std::string> used;
  for (const auto& v : m.scenario().vehicles) used.insert(v.id);
  for (const auto& t : m.scenario().tasks) used.insert(t.id);
  std::vector<std::string> s_task, s_vehicle;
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
  r.term = std::move(*kept);
  std::vector<int> standin_of;
  renumber(r.term, s_task, s_vehicle, r.original_atom, standin_of);
  for (std::size_t i = 0; i < r.original_atom.size(); ++i) {
    const int a = r.original_atom[i];
    r.label.push_back(a >= 0 ? fmt::format("{} (atom {})", original.atoms[a].text, a) : b.standins[standin_of[i]].what);
  }
  // Absolute windows, atom by atom.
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

  // The residual scenario.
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
  return r;
}

}  // namespace spaplan::replan
