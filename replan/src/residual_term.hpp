// The residual term of a replan (residual.cpp, docs/semantics.md
// "Replanning"): the old plan's past by atom, the term restricted to what
// has not finished (Builder), with stand-ins, and lost vehicles' atoms
// pruned (Pruner). Private to replan/.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/structure.hpp"
#include "spaplan/spec/ast.hpp"

namespace spaplan::replan::detail {

using mission::InputError;
using mission::Point;
using schedule::ScheduledObjective;
using spec::Op;
using spec::Term;
using spec::Window;

constexpr double kInf = std::numeric_limits<double>::infinity();

inline std::string num(double v) { return fmt::format("{:.6g}", v); }

inline double tol(double t) { return 1e-6 * std::max(1.0, std::abs(t)); }

inline std::string list_ids(const std::vector<std::string>& ids) {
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

Past read_past(const schedule::Problem& p, const schedule::Plan& plan, double at);
bool any_started(const Term& t, const Past& past);
bool any_unfinished_selected(const Term& t, const Past& past);
void collect_atoms(const Term& t, std::vector<int>& out);
// Atoms that can no longer run: in a `+` branch other than the one whose
// objective has started.
void mark_dead(const Term& t, const Past& past, bool dead, std::vector<bool>& out);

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
    windows(p.term);
  }

  const mission::TaskOption& option_of(int a) const {
    const auto* so = past.rec[a];
    return p.m().options(p.atoms[a].task, past.vehicle[a])[so->option];
  }

  // ---------------------------------------------------------------- windows

  // Every window of the term with its reference instant when that is in
  // the past (the term-structure module's reference rule); the others carry.
  void windows(const Term& root) {
    using schedule::structure::WindowRef;
    for (const auto& w : schedule::structure::windows(root)) {
      std::optional<double> ref = 0.0;
      if (w.ref != WindowRef::Origin) ref = reference(w.ref_atoms, w.ref == WindowRef::StartOf);
      if (ref) {
        for (int a : w.atoms) {
          lo[a] = std::max(lo[a], *ref + w.window.lo);
          hi[a] = std::min(hi[a], *ref + w.window.hi);
        }
      } else {
        carry.insert(w.node);
      }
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
        return restrict_kids(t, Op::Alt, true);
      }
      case Op::Par:
        return restrict_kids(t, Op::Par, true);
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
        // Nothing of it has started: the later operands wait for the first.
        if (!any_started(t.kids.front(), past)) return restrict_kids(t, Op::StartAfter, true);
        // The first operand has started: the others are free (as spec::step).
        return restrict_kids(t, Op::Par, false);
      }
      case Op::Sync:
        return restrict_sync(t);
    }
    return std::nullopt;
  }

  // A node of `op` over t's kids restricted (a kid with nothing left is
  // dropped), collapsed; with `keep_locs` it keeps t's operator locations.
  std::optional<Term> restrict_kids(const Term& t, Op op, bool keep_locs) {
    Term node = shell(t, op);
    if (keep_locs) node.op_locs = t.op_locs;
    for (const Term& k : t.kids)
      if (auto r = restrict(k)) node.kids.push_back(std::move(*r));
    return collapse(std::move(node));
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

// Renumbers the atoms in written order; stand-ins get their ids.
void renumber(Term& t, const std::vector<std::string>& standin_task, const std::vector<std::string>& standin_vehicle,
              std::vector<int>& original, std::vector<int>& standin_of);
// Under assignment semantics: whether a started objective follows, in the
// term's order, an objective still to fly.
bool started_after_open(const Term& t, const Past& past, const std::vector<bool>& dead);
// Completion semantics: the started objectives in start order must be a
// trace of the term; throws InputError naming the first that is not.
void check_trace(const schedule::Problem& p, const Past& past, const std::vector<int>& started,
                 const std::string& source);

}  // namespace spaplan::replan::detail
