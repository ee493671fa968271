// The residual term's free functions (residual_term.hpp).
#include "residual_term.hpp"

#include <fmt/format.h>

#include "spaplan/spec/semantics.hpp"

namespace spaplan::replan::detail {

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

void collect_atoms(const Term& t, std::vector<int>& out) { schedule::structure::atoms_under(t, out); }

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
  if (schedule::structure::has_gaps(t.op)) {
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

}  // namespace spaplan::replan::detail
