#include "structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spaplan::formulation::detail {

using spec::Op;
using spec::Term;

void atoms_under(const Term& t, std::vector<int>& out) {
  if (t.op == Op::Atom) {
    out.push_back(t.atom);
    return;
  }
  for (const Term& k : t.kids) atoms_under(k, out);
}

void structural_init(const Term& t, std::vector<int>& out) {
  switch (t.op) {
    case Op::Atom: out.push_back(t.atom); return;
    case Op::Alt:
    case Op::Par:
      for (const Term& k : t.kids) structural_init(k, out);
      return;
    case Op::Seq:
    case Op::Sync:
    case Op::StartAfter:
      if (!t.kids.empty()) structural_init(t.kids.front(), out);
      return;
  }
}

namespace {

void walk(const Term& t, std::vector<Gap>& out) {
  if (t.op == Op::Atom) return;
  if (t.op == Op::Seq || t.op == Op::Sync) {
    for (std::size_t i = 0; i + 1 < t.kids.size(); ++i) {
      Gap g;
      g.node = &t;
      g.index = static_cast<int>(i);
      g.sync = t.op == Op::Sync;
      g.delay = g.sync && i < t.delays.size() ? t.delays[i] : 0.0;
      atoms_under(t.kids[i], g.before);
      atoms_under(t.kids[i + 1], g.after);
      if (g.sync) structural_init(t.kids[i + 1], g.after_init);
      out.push_back(std::move(g));
    }
  }
  for (const Term& k : t.kids) walk(k, out);
}

void keep_selected(std::vector<int>& v, const std::vector<bool>& selected) {
  v.erase(std::remove_if(v.begin(), v.end(), [&](int a) { return !selected[a]; }), v.end());
}


void walk_start_after(const Term& t, std::vector<StartAfterGap>& out) {
  if (t.op == Op::Atom) return;
  if (t.op == Op::StartAfter) {
    std::vector<int> before;
    for (std::size_t i = 0; i + 1 < t.kids.size(); ++i) {
      atoms_under(t.kids[i], before);
      StartAfterGap g;
      g.node = &t;
      g.index = static_cast<int>(i);
      g.before = before;
      atoms_under(t.kids[i + 1], g.after);
      out.push_back(std::move(g));
    }
  }
  for (const Term& k : t.kids) walk_start_after(k, out);
}

// `path`: (node, kid index) from the root down to t's parent.
void walk_windows(const Term& t, std::vector<std::pair<const Term*, int>>& path, std::vector<WindowUse>& out) {
  if (t.window) {
    WindowUse w;
    w.node = &t;
    w.window = *t.window;
    atoms_under(t, w.atoms);
    if (w.window.relative) {
      // The innermost ancestor position (t itself first) that is a later
      // operand of a `.`, `S` or `~` (docs/semantics.md).
      for (auto it = path.rbegin(); it != path.rend(); ++it) {
        const Term& parent = *it->first;
        const int i = it->second;
        if (i == 0 || (parent.op != Op::Seq && parent.op != Op::Sync && parent.op != Op::StartAfter)) continue;
        w.ref = parent.op == Op::StartAfter ? WindowRef::StartOf : WindowRef::EndOf;
        for (int j = 0; j < i; ++j) atoms_under(parent.kids[j], w.ref_atoms);
        break;
      }
    }
    out.push_back(std::move(w));
  }
  for (std::size_t i = 0; i < t.kids.size(); ++i) {
    path.emplace_back(&t, static_cast<int>(i));
    walk_windows(t.kids[i], path, out);
    path.pop_back();
  }
}

}  // namespace

std::vector<StartAfterGap> structural_start_after(const Term& root) {
  std::vector<StartAfterGap> out;
  walk_start_after(root, out);
  return out;
}

std::vector<WindowUse> structural_windows(const Term& root) {
  std::vector<WindowUse> out;
  std::vector<std::pair<const Term*, int>> path;
  walk_windows(root, path, out);
  return out;
}

std::vector<Difference> timing_differences(const schedule::Problem& p, const schedule::Assignment& a,
                                           const std::vector<double>& start) {
  std::vector<Difference> out;
  if (!p.timed) return out;
  const auto& m = p.m();
  const int A = p.atom_count();
  std::vector<bool> selected(A, false);
  std::vector<double> dur(A, 0.0);
  for (std::size_t v = 0; v < a.sequences.size(); ++v)
    for (const schedule::Step& s : a.sequences[v]) {
      selected[s.atom] = true;
      dur[s.atom] = m.options(p.atoms[s.atom].task, static_cast<int>(v))[s.option].duration;
    }
  // The selected atom of `list` with the least start or the latest end
  // (ties: the first listed), -1 when none is selected.
  auto first_start = [&](const std::vector<int>& list) {
    int best = -1;
    for (int j : list)
      if (selected[j] && (best < 0 || start[j] < start[best])) best = j;
    return best;
  };
  auto last_end = [&](const std::vector<int>& list) {
    int best = -1;
    for (int j : list)
      if (selected[j] && (best < 0 || start[j] + dur[j] > start[best] + dur[best])) best = j;
    return best;
  };
  for (const StartAfterGap& g : structural_start_after(p.term)) {
    const int j = first_start(g.before);
    if (j < 0) continue;
    for (int k : g.after)
      if (selected[k]) out.push_back({j, k, 0.0});
  }
  for (const WindowUse& w : structural_windows(p.term)) {
    const double lo = w.window.lo, hi = w.window.hi;
    for (int k : w.atoms) {
      if (!selected[k]) continue;
      switch (w.ref) {
        case WindowRef::Origin:
          out.push_back({-1, k, lo});
          out.push_back({k, -1, dur[k] - hi});
          break;
        case WindowRef::StartOf: {
          const int j = first_start(w.ref_atoms);
          if (j < 0) break;
          out.push_back({j, k, lo});
          // t_k + dur_k <= min_j t_j + hi: against every j.
          for (int i : w.ref_atoms)
            if (selected[i]) out.push_back({k, i, dur[k] - hi});
          break;
        }
        case WindowRef::EndOf: {
          const int j = last_end(w.ref_atoms);
          if (j < 0) break;
          // t_k >= max_i (t_i + dur_i) + lo: against every i.
          for (int i : w.ref_atoms)
            if (selected[i]) out.push_back({i, k, dur[i] + lo});
          out.push_back({k, j, dur[k] - hi - dur[j]});
          break;
        }
      }
    }
  }
  return out;
}

std::vector<Gap> structural_gaps(const Term& root) {
  std::vector<Gap> out;
  walk(root, out);
  return out;
}

std::vector<Gap> selected_gaps(const Term& root, const std::vector<bool>& selected) {
  std::vector<Gap> out;
  for (Gap g : structural_gaps(root)) {
    keep_selected(g.before, selected);
    keep_selected(g.after, selected);
    keep_selected(g.after_init, selected);
    // An executed node executes all its kids, so both sides are non-empty;
    // an unexecuted one has neither.
    if (g.before.empty() || g.after.empty()) continue;
    out.push_back(std::move(g));
  }
  return out;
}

std::vector<std::vector<double>> leg_distances(const schedule::Problem& p, const schedule::Assignment& a) {
  const auto& m = p.m();
  std::vector<std::vector<double>> out(a.sequences.size());
  for (std::size_t v = 0; v < a.sequences.size(); ++v) {
    mission::Point pos = m.vehicle(static_cast<int>(v)).position;
    for (const schedule::Step& s : a.sequences[v]) {
      const auto& opt = m.options(p.atoms[s.atom].task, static_cast<int>(v))[s.option];
      out[v].push_back(m.travel_distance(static_cast<int>(v), pos, opt.entry));
      pos = opt.exit;
    }
  }
  return out;
}

schedule::Timing timing_with_legs(const schedule::Problem& p, const schedule::Assignment& a,
                                  const std::vector<std::vector<double>>& leg_time,
                                  const std::vector<Difference>& extra) {
  const auto& m = p.m();
  const int A = p.atom_count();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  schedule::Timing out;
  out.start.assign(A, nan);
  out.arrive.assign(A, nan);
  out.completion.assign(m.vehicle_count(), 0.0);

  std::vector<bool> selected(A, false);
  std::vector<int> vehicle_of(A, -1);
  std::vector<double> dur(A, 0.0);
  for (std::size_t v = 0; v < a.sequences.size(); ++v)
    for (const schedule::Step& s : a.sequences[v]) {
      selected[s.atom] = true;
      vehicle_of[s.atom] = static_cast<int>(v);
      dur[s.atom] = m.options(p.atoms[s.atom].task, static_cast<int>(v))[s.option].duration;
    }

  // Node 0: the mission start; 1..A: atoms; then block ends and sync instants.
  struct Edge {
    int from, to;
    double w;
  };
  std::vector<Edge> edges;
  int nodes = A + 1;
  auto node = [](int atom) { return atom + 1; };
  for (int i = 0; i < A; ++i)
    if (selected[i]) edges.push_back({0, node(i), 0.0});
  for (std::size_t v = 0; v < a.sequences.size(); ++v) {
    const auto& seq = a.sequences[v];
    for (std::size_t i = 0; i < seq.size(); ++i) {
      if (i == 0)
        edges.push_back({0, node(seq[i].atom), m.vehicle(static_cast<int>(v)).start_time + leg_time[v][i]});
      else
        edges.push_back({node(seq[i - 1].atom), node(seq[i].atom), dur[seq[i - 1].atom] + leg_time[v][i]});
    }
  }
  for (const Gap& g : selected_gaps(p.term, selected)) {
    if (!g.sync && p.dot == mission::DotSemantics::Assignment) {
      for (int b : g.before)
        for (int c : g.after)
          if (vehicle_of[b] == vehicle_of[c]) edges.push_back({node(b), node(c), dur[b]});
      continue;
    }
    const int end = nodes++;
    for (int b : g.before) edges.push_back({node(b), end, dur[b]});
    for (int c : g.after) edges.push_back({end, node(c), g.delay});
    if (g.sync) {
      const int sync = nodes++;
      edges.push_back({end, sync, g.delay});
      for (int c : g.after_init) {
        edges.push_back({sync, node(c), 0.0});
        edges.push_back({node(c), sync, 0.0});
      }
    }
  }

  // Windows and `~`; a row into the mission start is a deadline, checked
  // after the longest paths.
  std::vector<Edge> deadlines;
  for (const Difference& d : extra) {
    if (d.to < 0)
      deadlines.push_back({node(d.from), 0, d.w});
    else
      edges.push_back({d.from < 0 ? 0 : node(d.from), node(d.to), d.w});
  }

  // Longest paths (Bellman-Ford); a relaxation in the last pass is a
  // positive cycle. Same tolerance as schedule::earliest_timing.
  const double ninf = -std::numeric_limits<double>::infinity();
  std::vector<double> dist(nodes, ninf);
  dist[0] = 0;
  bool changed = true;
  for (int pass = 0; pass < nodes && changed; ++pass) {
    changed = false;
    for (const Edge& e : edges) {
      if (dist[e.from] == ninf) continue;
      const double cand = e.from == 0 ? e.w : dist[e.from] + e.w;
      if (cand > dist[e.to] + 1e-9 * std::max(1.0, std::abs(cand))) {
        dist[e.to] = cand;
        changed = true;
      }
    }
  }
  if (changed) {
    out.feasible = false;
    out.reason = "no timing exists with these leg times (a positive cycle of constraints)";
    return out;
  }
  for (const Edge& e : deadlines) {
    if (dist[e.from] == ninf) continue;
    if (dist[e.from] + e.w > 1e-9 * std::max(1.0, std::abs(dist[e.from]))) {
      out.feasible = false;
      out.reason = "no timing exists with these leg times (a time window cannot be met)";
      return out;
    }
  }
  for (std::size_t v = 0; v < a.sequences.size(); ++v) {
    double ready = m.vehicle(static_cast<int>(v)).start_time;
    for (std::size_t i = 0; i < a.sequences[v].size(); ++i) {
      const int atom = a.sequences[v][i].atom;
      out.arrive[atom] = ready + leg_time[v][i];
      out.start[atom] = dist[node(atom)];
      ready = out.start[atom] + dur[atom];
    }
    if (!a.sequences[v].empty()) out.completion[v] = ready;
  }
  out.feasible = true;
  out.cost = schedule::cost_of(p.cost, out.completion);
  return out;
}

}  // namespace spaplan::formulation::detail
