#include "spaplan/schedule/verify.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "spaplan/schedule/timing.hpp"
#include "spaplan/spec/semantics.hpp"
#include "verify_term.hpp"

namespace spaplan::schedule {

namespace {

using spec::Op;

struct Placed {
  int vehicle = -1;
  int task = -1;
  int option = 0;
  const ScheduledObjective* so = nullptr;
};

// Maps every schedule entry to its atom. Entries that cannot be mapped are
// reported and left out.
struct Mapping {
  std::vector<Placed> by_atom;            // by atom index; vehicle < 0: not executed
  std::vector<std::vector<int>> by_vehicle;  // atoms in listed order
  std::vector<std::string> errors;
};

std::string fmt_t(double t) { return fmt::format("{:.6g}", t); }

Mapping map_plan(const Problem& p, const Plan& plan) {
  const auto& m = p.m();
  const int A = p.atom_count();
  Mapping mp;
  mp.by_atom.assign(A, {});
  mp.by_vehicle.assign(m.vehicle_count(), {});
  std::vector<int> vehicle_entry(m.vehicle_count(), -1);
  for (std::size_t vi = 0; vi < plan.vehicles.size(); ++vi) {
    const auto& vp = plan.vehicles[vi];
    int v = m.vehicle_index(vp.id);
    if (v < 0) {
      mp.errors.push_back(fmt::format("vehicles[{}]: unknown vehicle \"{}\"", vi, vp.id));
      continue;
    }
    if (vehicle_entry[v] >= 0) {
      mp.errors.push_back(fmt::format("vehicles[{}]: vehicle \"{}\" listed twice (also vehicles[{}])", vi, vp.id,
                                      vehicle_entry[v]));
      continue;
    }
    vehicle_entry[v] = static_cast<int>(vi);
    for (std::size_t si = 0; si < vp.schedule.size(); ++si) {
      const auto& so = vp.schedule[si];
      std::string at = fmt::format("vehicles[{}].schedule[{}] ({}@{})", vi, si, so.task, vp.id);
      int task = m.task_index(so.task);
      if (task < 0) {
        mp.errors.push_back(fmt::format("{}: unknown task \"{}\"", at, so.task));
        continue;
      }
      if (!std::isfinite(so.start) || !std::isfinite(so.end) || !std::isfinite(so.arrive) ||
          !std::isfinite(so.loiter)) {
        mp.errors.push_back(fmt::format("{}: times must be finite", at));
        continue;
      }
      int atom = so.atom;
      if (atom >= 0) {
        if (atom >= A) {
          mp.errors.push_back(fmt::format("{}: atom {} does not exist (the spec has {} atoms)", at, atom, A));
          continue;
        }
        if (p.atoms[atom].task != task) {
          mp.errors.push_back(fmt::format("{}: atom {} is {}, not task {}", at, atom, p.atoms[atom].text, so.task));
          continue;
        }
        const auto& allowed = p.atoms[atom].vehicles;
        if (!std::binary_search(allowed.begin(), allowed.end(), v)) {
          mp.errors.push_back(fmt::format("{}: atom {} ({}) may not be flown by {}", at, atom, p.atoms[atom].text,
                                          vp.id));
          continue;
        }
      } else {
        std::vector<int> cands;
        for (int a = 0; a < A; ++a)
          if (p.atoms[a].task == task && std::binary_search(p.atoms[a].vehicles.begin(), p.atoms[a].vehicles.end(), v))
            cands.push_back(a);
        if (cands.empty()) {
          mp.errors.push_back(fmt::format("{}: the spec has no objective {}@{}", at, so.task, vp.id));
          continue;
        }
        if (cands.size() > 1) {
          mp.errors.push_back(fmt::format("{}: {}@{} is ambiguous (atoms {}); give \"atom\"", at, so.task, vp.id,
                                          fmt::join(cands, ", ")));
          continue;
        }
        atom = cands[0];
      }
      if (mp.by_atom[atom].vehicle >= 0) {
        mp.errors.push_back(fmt::format("{}: objective {} (atom {}) is executed twice", at, p.atoms[atom].text, atom));
        continue;
      }
      if (so.option < 0 || so.option >= static_cast<int>(m.options(task, v).size())) {
        mp.errors.push_back(fmt::format("{}: option {} does not exist ({} has {} options)", at, so.option, so.task,
                                        m.options(task, v).size()));
        continue;
      }
      mp.by_atom[atom] = {v, task, so.option, &so};
      mp.by_vehicle[v].push_back(atom);
    }
  }
  return mp;
}

std::string obj_name(const Problem& p, int atom) { return fmt::format("{} (atom {})", p.atoms[atom].text, atom); }

std::string op_where(const verifier::Order& g) {
  return fmt::format("`{}` at {}:{}", g.sync ? "S" : ".", g.loc.line, g.loc.column);
}

// `.` as assignment order, read directly off its definition
// (docs/semantics.md): the precedence graph of the term's order (every
// objective of an earlier operand of a `.` or `S` before every one of a later
// operand; one node per gap keeps it linear), each vehicle's flight order,
// and each `S`'s joint step as one node, has no cycle.
void check_assignment_order(const Problem& p, const Mapping& mp, const std::vector<verifier::Order>& all_gaps,
                            std::vector<std::string>& errs) {
  const int A = p.atom_count();
  // Union-find over atoms: the initial objectives after an `S` are one step.
  std::vector<int> parent(A);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<const verifier::Order*> joint_of(A, nullptr);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& g : all_gaps)
    if (g.sync)
      for (int c : g.after_init) {
        joint_of[c] = &g;
        parent[find(c)] = find(g.after_init.front());
      }
  enum class Why { Gap, Vehicle };
  struct Arc {
    int from, to;  // graph nodes: atoms 0..A-1 (their representative), gaps A..
    int atom_from, atom_to;  // the atoms it joins (-1 at a gap node)
    Why why;
    int who;  // the gap index or the vehicle
  };
  const int N = A + static_cast<int>(all_gaps.size());
  std::vector<Arc> arcs;
  for (std::size_t i = 0; i < all_gaps.size(); ++i) {
    const int gn = A + static_cast<int>(i);
    for (int b : all_gaps[i].before) arcs.push_back({find(b), gn, b, -1, Why::Gap, static_cast<int>(i)});
    for (int c : all_gaps[i].after) arcs.push_back({gn, find(c), -1, c, Why::Gap, static_cast<int>(i)});
  }
  for (int v = 0; v < static_cast<int>(mp.by_vehicle.size()); ++v) {
    auto atoms = mp.by_vehicle[v];
    std::stable_sort(atoms.begin(), atoms.end(),
                     [&](int x, int y) { return mp.by_atom[x].so->start < mp.by_atom[y].so->start; });
    for (std::size_t i = 0; i + 1 < atoms.size(); ++i)
      if (find(atoms[i]) != find(atoms[i + 1]))
        arcs.push_back({find(atoms[i]), find(atoms[i + 1]), atoms[i], atoms[i + 1], Why::Vehicle, v});
  }
  // Kahn: whatever is left afterwards lies on or behind a cycle.
  std::vector<std::vector<int>> out(N), in(N);
  std::vector<int> indeg(N, 0);
  for (int e = 0; e < static_cast<int>(arcs.size()); ++e) {
    out[arcs[e].from].push_back(e);
    in[arcs[e].to].push_back(e);
    ++indeg[arcs[e].to];
  }
  std::vector<int> queue;
  for (int n = 0; n < N; ++n)
    if (indeg[n] == 0) queue.push_back(n);
  std::vector<char> gone(N, 0);
  while (!queue.empty()) {
    const int n = queue.back();
    queue.pop_back();
    gone[n] = 1;
    for (int e : out[n])
      if (--indeg[arcs[e].to] == 0) queue.push_back(arcs[e].to);
  }
  int x = -1;
  for (int n = 0; n < N && x < 0; ++n)
    if (!gone[n]) x = n;
  if (x < 0) return;
  // Every node left has an arc from another node left: walk them backwards.
  std::vector<int> seen_at(N, -1), path;
  while (seen_at[x] < 0) {
    seen_at[x] = static_cast<int>(path.size());
    int e = -1;
    for (int c : in[x])
      if (!gone[arcs[c].from]) {
        e = c;
        break;
      }
    path.push_back(e);
    x = arcs[e].from;
  }
  std::vector<int> cycle(path.begin() + seen_at[x], path.end());
  std::reverse(cycle.begin(), cycle.end());  // now in precedence order
  // Start at an objective (a gap node sits between two of them).
  while (arcs[cycle.front()].from >= A) std::rotate(cycle.begin(), cycle.begin() + 1, cycle.end());
  std::vector<std::string> parts;
  int arrived = -1;  // the atom the previous arc ended at
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const Arc& a = arcs[cycle[i]];
    if (a.atom_from >= 0 && arrived >= 0 && a.atom_from != arrived) {
      const auto& g = *joint_of[a.atom_from];
      parts.push_back(fmt::format("{} and {} are one joint step ({})", obj_name(p, arrived), obj_name(p, a.atom_from),
                                  op_where(g)));
    }
    if (a.why == Why::Vehicle) {
      parts.push_back(fmt::format("{} flies {} before {}", p.m().vehicle(a.who).id, obj_name(p, a.atom_from),
                                  obj_name(p, a.atom_to)));
      arrived = a.atom_to;
    } else if (a.atom_to < 0) {
      // Into a gap node: the next arc leaves it.
      const Arc& b = arcs[cycle[i + 1]];
      parts.push_back(fmt::format("{} comes before {} ({})", obj_name(p, a.atom_from), obj_name(p, b.atom_to),
                                  op_where(all_gaps[a.who])));
      arrived = b.atom_to;
      ++i;
    }
  }
  if (arcs[cycle.front()].atom_from != arrived) {
    const auto& g = *joint_of[arrived];
    parts.push_back(fmt::format("{} and {} are one joint step ({})", obj_name(p, arrived),
                                obj_name(p, arcs[cycle.front()].atom_from), op_where(g)));
  }
  std::string chain;
  for (const auto& s : parts) chain += (chain.empty() ? "" : "; ") + s;
  errs.push_back("`.` as assignment order: no global sequence of assignments exists (the spec's order and the "
                 "flight orders form a cycle): " +
                 chain);
}

void check_orders(const Problem& p, const Mapping& mp, const VerifyOptions& o, std::vector<std::string>& errs,
                  bool sync_instants, bool windows) {
  const int A = p.atom_count();
  std::vector<bool> selected(A, false);
  for (int a = 0; a < A; ++a) selected[a] = mp.by_atom[a].vehicle >= 0;
  for (auto& e : selection_errors(p, selected)) errs.push_back("selection: " + e);
  auto start = [&](int a) { return mp.by_atom[a].so->start; };
  auto end = [&](int a) { return mp.by_atom[a].so->end; };
  auto tol = [&](double t) { return o.tolerance * std::max(1.0, std::abs(t)); };
  const verifier::Reading term = verifier::read_term(p.term, selected);
  if (p.dot == mission::DotSemantics::Assignment) check_assignment_order(p, mp, term.orders, errs);
  for (const auto& gap : term.orders) {
    if (gap.before.empty() || gap.after.empty()) continue;
    // Under assignment semantics `.` is an order of assignment only (above).
    if (!gap.sync && p.dot == mission::DotSemantics::Assignment) continue;
    int last = *std::max_element(gap.before.begin(), gap.before.end(),
                                 [&](int x, int y) { return end(x) < end(y); });
    int first = *std::min_element(gap.after.begin(), gap.after.end(),
                                  [&](int x, int y) { return start(x) < start(y); });
    double need = end(last) + gap.delay;
    if (start(first) < need - tol(need)) {
      if (gap.delay > 0)
        errs.push_back(fmt::format("{}: {} starts at {}, less than {} s after {} ends at {}", op_where(gap),
                                   obj_name(p, first), fmt_t(start(first)), fmt_t(gap.delay), obj_name(p, last),
                                   fmt_t(end(last))));
      else
        errs.push_back(fmt::format("{}: {} starts at {} before {} ends at {}", op_where(gap),
                                   obj_name(p, first), fmt_t(start(first)), obj_name(p, last), fmt_t(end(last))));
    }
    if (sync_instants && gap.sync && gap.after_init.size() > 1) {
      auto [lo, hi] = std::minmax_element(gap.after_init.begin(), gap.after_init.end(),
                                          [&](int x, int y) { return start(x) < start(y); });
      if (start(*hi) - start(*lo) > tol(start(*hi))) {
        std::string list;
        for (int a : gap.after_init) list += fmt::format("{}{} at {}", list.empty() ? "" : ", ", obj_name(p, a),
                                                         fmt_t(start(a)));
        errs.push_back(fmt::format("{}: the synchronized objectives must start at one common instant: {}",
                                   op_where(gap), list));
      }
    }
  }

  // `~`: every objective after it starts once the operands before it have.
  for (const auto& sa : term.start_afters) {
    if (sa.before.empty() || sa.after.empty()) continue;
    int first = *std::min_element(sa.before.begin(), sa.before.end(), [&](int x, int y) { return start(x) < start(y); });
    for (int k : sa.after)
      if (start(k) < start(first) - tol(start(first)))
        errs.push_back(fmt::format("`~` at {}:{}: {} starts at {} before anything before `~` has started ({} is the "
                                   "first, at {})",
                                   sa.loc.line, sa.loc.column, obj_name(p, k), fmt_t(start(k)), obj_name(p, first),
                                   fmt_t(start(first))));
  }
  if (!windows) return;
  for (const auto& w : term.windows) {
    if (w.atoms.empty()) continue;
    double ref = 0;
    std::string ref_text = "the mission start";
    if (w.from != verifier::Window::From::MissionStart && !w.preceding.empty()) {
      const bool end_of = w.from == verifier::Window::From::EndOf;
      int r = w.preceding[0];
      for (int j : w.preceding) {
        if (end_of ? end(j) > end(r) : start(j) < start(r)) r = j;
      }
      ref = end_of ? end(r) : start(r);
      ref_text = fmt::format("{} of {} at {}", end_of ? "the end" : "the start", obj_name(p, r), fmt_t(ref));
    }
    const double lo = ref + w.window.lo, hi = ref + w.window.hi;
    for (int k : w.atoms) {
      if (start(k) < lo - tol(lo))
        errs.push_back(fmt::format("{}: {} starts at {}, before {} ({} s after {})", verifier::describe(w),
                                   obj_name(p, k), fmt_t(start(k)), fmt_t(lo), fmt_t(w.window.lo), ref_text));
      if (end(k) > hi + tol(hi))
        errs.push_back(fmt::format("{}: {} ends at {}, after {} ({} s after {})", verifier::describe(w), obj_name(p, k),
                                   fmt_t(end(k)), fmt_t(hi), fmt_t(w.window.hi), ref_text));
    }
  }
}

}  // namespace

std::vector<std::string> order_violations(const Problem& p, const Plan& plan, const VerifyOptions& o) {
  Mapping mp = map_plan(p, plan);
  std::vector<std::string> errs = mp.errors;
  check_orders(p, mp, o, errs, false, false);
  return errs;
}

std::vector<std::string> verify(const Problem& p, const Plan& plan, const VerifyOptions& o) {
  const auto& m = p.m();
  Mapping mp = map_plan(p, plan);
  std::vector<std::string> errs = mp.errors;
  auto tol = [&](double t) { return o.tolerance * std::max(1.0, std::abs(t)); };

  // Each objective on its own, then each vehicle's flight.
  std::vector<double> completion(m.vehicle_count(), 0.0);
  for (int v = 0; v < m.vehicle_count(); ++v) {
    const auto& veh = m.vehicle(v);
    auto atoms = mp.by_vehicle[v];
    for (std::size_t i = 0; i + 1 < atoms.size(); ++i) {
      if (mp.by_atom[atoms[i + 1]].so->start < mp.by_atom[atoms[i]].so->start) {
        errs.push_back(fmt::format("{}: schedule is not in flight order ({} is listed after {} but starts earlier)",
                                   veh.id, obj_name(p, atoms[i + 1]), obj_name(p, atoms[i])));
        break;
      }
    }
    std::stable_sort(atoms.begin(), atoms.end(),
                     [&](int x, int y) { return mp.by_atom[x].so->start < mp.by_atom[y].so->start; });
    mission::Point pos = veh.position;
    double ready = veh.start_time;
    for (int a : atoms) {
      const auto& pl = mp.by_atom[a];
      const auto& so = *pl.so;
      const auto& opt = m.options(pl.task, v)[pl.option];
      std::string who = fmt::format("{}@{} (atom {})", so.task, veh.id, a);
      if (std::abs(so.end - so.start - opt.duration) > tol(so.end))
        errs.push_back(fmt::format("{}: lasts {} s (start {}, end {}) but its duration is {} s", who,
                                   fmt_t(so.end - so.start), fmt_t(so.start), fmt_t(so.end), fmt_t(opt.duration)));
      if (std::abs(so.loiter - (so.start - so.arrive)) > tol(so.start))
        errs.push_back(fmt::format("{}: loiter {} s is not start - arrive = {} s", who, fmt_t(so.loiter),
                                   fmt_t(so.start - so.arrive)));
      if (so.arrive > so.start + tol(so.start))
        errs.push_back(fmt::format("{}: arrives at {} after its start {}", who, fmt_t(so.arrive), fmt_t(so.start)));
      double earliest = ready + m.min_travel_time(v, pos, opt.entry);
      if (so.start < earliest - tol(earliest))
        errs.push_back(fmt::format("{}: starts at {} but {} cannot be there before {} (travel at max speed {} m/s "
                                   "from where it was at {})",
                                   who, fmt_t(so.start), veh.id, fmt_t(earliest), fmt_t(veh.max_speed), fmt_t(ready)));
      else if (so.arrive < earliest - tol(earliest))
        errs.push_back(fmt::format("{}: reported arrival {} is earlier than possible ({})", who, fmt_t(so.arrive),
                                   fmt_t(earliest)));
      ready = so.end;
      pos = opt.exit;
    }
    if (!atoms.empty()) completion[v] = ready;
  }
  check_orders(p, mp, o, errs, true, true);

  for (const auto& vp : plan.vehicles) {
    int v = m.vehicle_index(vp.id);
    if (v < 0) continue;
    if (std::abs(vp.completion - completion[v]) > tol(completion[v]))
      errs.push_back(fmt::format("{}: reported completion {} but its last objective ends at {}", vp.id,
                                 fmt_t(vp.completion), fmt_t(completion[v])));
  }
  double cost = cost_of(plan.objective, completion);
  if (std::abs(plan.cost - cost) > tol(cost))
    errs.push_back(fmt::format("cost: reported {} but the {} cost of the schedule is {}", fmt_t(plan.cost),
                               mission::to_string(plan.objective), fmt_t(cost)));
  if (plan.lower_bound > plan.cost + tol(plan.cost))
    errs.push_back(fmt::format("lower_bound: {} exceeds the cost {}", fmt_t(plan.lower_bound), fmt_t(plan.cost)));
  return errs;
}

namespace {

bool extend(const spec::State& s, std::vector<int>& rest, const std::vector<double>& start,
            const std::vector<double>& end) {
  if (rest.empty()) return spec::terminated(s);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    int x = rest[i];
    // x may come next unless some other remaining objective wholly precedes it.
    bool blocked = false;
    for (int y : rest)
      if (y != x && end[y] <= start[x] && !(end[x] <= start[y])) blocked = true;
    if (blocked) continue;
    auto next = spec::step(s, x);
    if (!next) return false;
    std::vector<int> others = rest;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(i));
    if (!extend(*next, others, start, end)) return false;
  }
  return true;
}

}  // namespace

bool every_observation_is_trace(const Problem& p, const Plan& plan) {
  Mapping mp = map_plan(p, plan);
  if (!mp.errors.empty()) return false;
  std::vector<int> rest;
  std::vector<double> start(p.atom_count(), 0), end(p.atom_count(), 0);
  for (int a = 0; a < p.atom_count(); ++a) {
    if (mp.by_atom[a].vehicle < 0) continue;
    rest.push_back(a);
    start[a] = mp.by_atom[a].so->start;
    end[a] = mp.by_atom[a].so->end;
  }
  return extend(spec::State{p.term}, rest, start, end);
}

}  // namespace spaplan::schedule
