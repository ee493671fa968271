#include "spaplan/schedule/timing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "spaplan/spec/ast.hpp"
#include "structure.hpp"

namespace spaplan::schedule {

using spec::Op;
using spec::Term;

double cost_of(mission::CostKind k, const std::vector<double>& completion) {
  if (k == mission::CostKind::Cumulative) return std::accumulate(completion.begin(), completion.end(), 0.0);
  double m = 0;
  for (double c : completion) m = std::max(m, c);
  return m;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

std::string where(const detail::Gap& g) {
  return fmt::format("`{}` at {}:{}", g.sync ? "S" : ".", g.loc.line, g.loc.column);
}

enum class EdgeKind {
  Origin,
  Travel,
  BeforeEnd,
  AfterStart,
  Delay,
  SyncStart,
  SyncEqual,
  WindowLo,     // 0 -> k: k starts at or after the window's opening
  WindowHi,     // k -> 0: k ends by the window's closing
  RefEnd,       // j -> R: the reference point is the latest end of the preceding term
  RefFirst,     // j -> M (a min node): the reference point is its earliest start
  RefLo,        // R|M -> k: k starts at or after the reference + lo
  RefHiEnd,     // k -> R: the reference must be late enough for k's end
  RefHiStart,   // k -> j: k ends within hi of the start of j
  Witness,      // R -> j: j is the latest-ending objective before the window
  StartAfter,   // M -> k: k starts once the operands before it have started
};

struct Edge {
  int from = 0;
  int to = 0;
  double w = 0;
  EdgeKind kind = EdgeKind::Origin;
  int vehicle = -1;
  const detail::Gap* gap = nullptr;
  const detail::WindowUse* window = nullptr;
  const detail::StartAfterGap* after = nullptr;
};

// A relative window measured from the end of a preceding term: its reference
// node R must not exceed the latest end of `ref_atoms` (a disjunction, hence
// the branching in solve_graph).
struct MaxCheck {
  int node = -1;
  const detail::WindowUse* window = nullptr;
};

struct Graph {
  // Node 0 is the mission start; nodes 1..A are atoms; then auxiliary nodes.
  int nodes = 1;
  std::vector<Edge> edges;
  std::vector<std::string> aux_name;  // by node - (A + 1)
  std::vector<char> is_min;           // by node: value = min over its in-edges (else max)
  std::vector<MaxCheck> checks;
};

struct Fixpoint {
  bool feasible = false;
  std::vector<double> dist;
  std::vector<int> pred;  // edge index
  int trigger = -1;       // infeasible: a node on the offending cycle
  bool exhausted = false;  // the pass budget ran out: nothing was proven
};

// Least solution of x_to >= x_from + w (max nodes) and x_to >= min over
// in-edges (min nodes), x_0 = 0. Values only rise, so iterating to a fixpoint
// gives the least solution. Every constraint set here is closed under
// componentwise minimum, so the least solution is the earliest schedule.
// When no min node exists this is Bellman-Ford (a change in the n-th pass
// proves a positive cycle); otherwise a solution exists iff no value exceeds
// the sum of the positive weights (the least solution is then a longest path
// of a graph without positive cycles, choosing one in-edge per min node).
Fixpoint fixpoint(const Graph& g, const std::vector<Edge>& edges, const std::vector<std::vector<int>>& min_in) {
  Fixpoint f;
  f.dist.assign(g.nodes, kNegInf);
  f.pred.assign(g.nodes, -1);
  f.dist[0] = 0;
  bool any_min = false;
  for (int n = 0; n < g.nodes; ++n) any_min = any_min || g.is_min[n];
  double horizon = 1;
  for (const Edge& e : edges) horizon += std::max(0.0, e.w);
  horizon *= 1 + 1e-9;
  const long long max_passes = any_min ? std::max<long long>(20LL * g.nodes, 200000) : g.nodes;
  auto raise = [](double cand, double cur) { return cand > cur + 1e-9 * std::max(1.0, std::abs(cand)); };
  int changed = -1;
  for (long long pass = 0; pass < max_passes; ++pass) {
    changed = -1;
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
      const Edge& ed = edges[e];
      if (g.is_min[ed.to] || f.dist[ed.from] == kNegInf) continue;
      const double cand = ed.from == 0 ? ed.w : f.dist[ed.from] + ed.w;
      if (ed.to == 0) {
        // A deadline: the mission start is fixed, so this is a conflict.
        if (raise(cand, 0.0)) {
          f.pred[0] = e;
          f.trigger = 0;
          return f;
        }
        continue;
      }
      if (raise(cand, f.dist[ed.to])) {
        f.dist[ed.to] = cand;
        f.pred[ed.to] = e;
        changed = ed.to;
      }
    }
    for (int n = 0; n < g.nodes && any_min; ++n) {
      if (!g.is_min[n] || min_in[n].empty()) continue;
      double best = std::numeric_limits<double>::infinity();
      int arg = -1;
      for (int e : min_in[n]) {
        const Edge& ed = edges[e];
        const double c = f.dist[ed.from] == kNegInf ? kNegInf : (ed.from == 0 ? ed.w : f.dist[ed.from] + ed.w);
        if (c < best) {
          best = c;
          arg = e;
        }
      }
      if (best != kNegInf && raise(best, f.dist[n])) {
        f.dist[n] = best;
        f.pred[n] = arg;
        changed = n;
      }
    }
    if (changed < 0) {
      f.feasible = true;
      return f;
    }
    if (any_min && f.dist[changed] > horizon) {
      f.trigger = changed;
      return f;
    }
  }
  f.trigger = changed;
  f.exhausted = any_min;
  return f;
}

}  // namespace

Timing earliest_timing(const Problem& p, const Assignment& a, const TimingStart* from) {
  const auto& m = p.m();
  const int A = p.atom_count();
  Timing out;
  out.start.assign(A, kNaN);
  out.arrive.assign(A, kNaN);
  out.completion.assign(m.vehicle_count(), 0.0);

  std::vector<bool> selected(A, false);
  std::vector<int> vehicle_of(A, -1);
  std::vector<double> dur(A, 0.0);
  for (int v = 0; v < static_cast<int>(a.sequences.size()); ++v) {
    for (const Step& s : a.sequences[v]) {
      selected[s.atom] = true;
      vehicle_of[s.atom] = v;
      dur[s.atom] = m.options(p.atoms[s.atom].task, v)[s.option].duration;
    }
  }
  auto atom_node = [](int atom) { return atom + 1; };
  auto name_of = [&](int atom) { return fmt::format("{} (atom {})", p.atoms[atom].text, atom); };

  Graph g;
  g.nodes = A + 1;
  auto add_aux = [&](std::string name) {
    g.aux_name.push_back(std::move(name));
    return g.nodes++;
  };
  for (int i = 0; i < A; ++i)
    if (selected[i]) g.edges.push_back({0, atom_node(i), 0.0, EdgeKind::Origin});

  auto start_pos = [&](int v) {
    return from && v < static_cast<int>(from->position.size()) ? from->position[v] : m.vehicle(v).position;
  };
  auto start_ready = [&](int v) {
    return from && v < static_cast<int>(from->ready.size()) ? from->ready[v] : m.vehicle(v).start_time;
  };
  if (from && from->release) {
    for (int i = 0; i < A; ++i)
      if (selected[i]) g.edges.push_back({0, atom_node(i), *from->release, EdgeKind::Origin});
  }
  if (from && from->synchronized_start) {
    std::vector<int> init;
    detail::init_selected(p.term, selected, init);
    if (init.size() > 1) {
      int sync_node = add_aux("the common start of the segment");
      g.edges.push_back({0, sync_node, from->release.value_or(0.0), EdgeKind::Origin});
      for (int c : init) {
        g.edges.push_back({sync_node, atom_node(c), 0.0, EdgeKind::SyncStart});
        g.edges.push_back({atom_node(c), sync_node, 0.0, EdgeKind::SyncEqual});
      }
    }
  }

  // Vehicles fly their objectives one after another at nominal speed.
  for (int v = 0; v < static_cast<int>(a.sequences.size()); ++v) {
    const auto& seq = a.sequences[v];
    mission::Point pos = start_pos(v);
    double ready = start_ready(v);
    int prev = -1;
    for (const Step& s : seq) {
      const auto& opt = m.options(p.atoms[s.atom].task, v)[s.option];
      double travel = m.travel_time(v, pos, opt.entry);
      if (prev < 0) {
        g.edges.push_back({0, atom_node(s.atom), ready + travel, EdgeKind::Travel, v});
      } else {
        g.edges.push_back({atom_node(prev), atom_node(s.atom), dur[prev] + travel, EdgeKind::Travel, v});
      }
      pos = opt.exit;
      prev = s.atom;
    }
  }

  if (p.dot == mission::DotSemantics::Assignment) {
    // UxAS's `.` orders assignments, not times: the flight orders must fit
    // one global sequence of assignments (docs/semantics.md); then `.` adds
    // no timing constraint (each vehicle's own order is its travel edges).
    std::vector<std::vector<int>> by_vehicle(a.sequences.size());
    for (std::size_t v = 0; v < a.sequences.size(); ++v)
      for (const Step& s : a.sequences[v]) by_vehicle[v].push_back(s.atom);
    out.reason = detail::assignment_order_conflict(p, by_vehicle);
    if (!out.reason.empty()) return out;
  }
  const std::vector<detail::Gap> all_gaps = detail::gaps(p.term, selected);
  for (const auto& gap : all_gaps) {
    if (!gap.sync && p.dot == mission::DotSemantics::Assignment) continue;
    int end_node = add_aux(fmt::format("the end of the block before {}", where(gap)));
    for (int b : gap.before) g.edges.push_back({atom_node(b), end_node, dur[b], EdgeKind::BeforeEnd, -1, &gap});
    if (!gap.sync) {
      for (int c : gap.after) g.edges.push_back({end_node, atom_node(c), 0.0, EdgeKind::AfterStart, -1, &gap});
      continue;
    }
    int sync_node = add_aux(fmt::format("the common start after {}", where(gap)));
    g.edges.push_back({end_node, sync_node, gap.delay, EdgeKind::Delay, -1, &gap});
    for (int c : gap.after) g.edges.push_back({end_node, atom_node(c), gap.delay, EdgeKind::AfterStart, -1, &gap});
    for (int c : gap.after_init) {
      g.edges.push_back({sync_node, atom_node(c), 0.0, EdgeKind::SyncStart, -1, &gap});
      g.edges.push_back({atom_node(c), sync_node, 0.0, EdgeKind::SyncEqual, -1, &gap});
    }
  }

  // Windows and `~` (docs/semantics.md, "Timing constraints").
  std::vector<detail::StartAfterGap> after_gaps;
  std::vector<detail::WindowUse> wins;
  if (p.timed) {
    after_gaps = detail::start_after_gaps(p.term, selected);
    wins = detail::windows(p.term, selected);
  }
  g.is_min.assign(g.nodes, 0);
  auto add_min_node = [&](std::string name, const std::vector<int>& sources, EdgeKind kind,
                          const detail::WindowUse* w, const detail::StartAfterGap* sa) {
    int n = add_aux(std::move(name));
    g.is_min.push_back(1);
    for (int j : sources) {
      Edge e{atom_node(j), n, 0.0, kind};
      e.window = w;
      e.after = sa;
      g.edges.push_back(e);
    }
    return n;
  };
  for (const auto& sa : after_gaps) {
    if (sa.before.empty() || sa.after.empty()) continue;
    int mnode = add_min_node(fmt::format("the first start before `~` at {}:{}", sa.loc.line, sa.loc.column),
                             sa.before, EdgeKind::RefFirst, nullptr, &sa);
    for (int k : sa.after) {
      Edge e{mnode, atom_node(k), 0.0, EdgeKind::StartAfter};
      e.after = &sa;
      g.edges.push_back(e);
    }
  }
  for (const auto& w : wins) {
    if (w.atoms.empty()) continue;
    const double lo = w.window.lo, hi = w.window.hi;
    auto push = [&](int tail, int head, double wt, EdgeKind kind) {
      Edge e{tail, head, wt, kind};
      e.window = &w;
      g.edges.push_back(e);
    };
    switch (w.ref) {
      case detail::WindowRef::Origin: {
        const double shift = w.window.relative && from && from->window_origin ? *from->window_origin : 0.0;
        for (int k : w.atoms) {
          push(0, atom_node(k), lo + shift, EdgeKind::WindowLo);
          push(atom_node(k), 0, dur[k] - hi - shift, EdgeKind::WindowHi);
        }
        break;
      }
      case detail::WindowRef::StartOf: {
        if (w.ref_atoms.empty()) break;
        int mnode = add_min_node(fmt::format("the start of the term before the {}", detail::describe(w)),
                                 w.ref_atoms, EdgeKind::RefFirst, &w, nullptr);
        for (int k : w.atoms) {
          push(mnode, atom_node(k), lo, EdgeKind::RefLo);
          for (int j : w.ref_atoms) push(atom_node(k), atom_node(j), dur[k] - hi, EdgeKind::RefHiStart);
        }
        break;
      }
      case detail::WindowRef::EndOf: {
        if (w.ref_atoms.empty()) break;
        int r = add_aux(fmt::format("the end of the term before the {}", detail::describe(w)));
        g.is_min.push_back(0);
        for (int j : w.ref_atoms) push(atom_node(j), r, dur[j], EdgeKind::RefEnd);
        for (int k : w.atoms) {
          push(r, atom_node(k), lo, EdgeKind::RefLo);
          push(atom_node(k), r, dur[k] - hi, EdgeKind::RefHiEnd);
        }
        g.checks.push_back({r, &w});
        break;
      }
    }
  }
  g.is_min.resize(g.nodes, 0);

  auto explain = [&](const std::vector<Edge>& edges, const Fixpoint& f) {
    // Walk back into the cycle, then collect it.
    int x = f.trigger;
    for (int i = 0; i < g.nodes && f.pred[x] >= 0; ++i) x = edges[f.pred[x]].from;
    std::vector<int> cycle;
    int y = x;
    while (f.pred[y] >= 0) {
      cycle.push_back(f.pred[y]);
      y = edges[f.pred[y]].from;
      if (y == x || cycle.size() > static_cast<std::size_t>(g.nodes)) break;
    }
    std::reverse(cycle.begin(), cycle.end());
    auto node_name = [&](int n) {
      return n == 0 ? std::string("the mission start") : n <= A ? name_of(n - 1) : g.aux_name[n - A - 1];
    };
    std::vector<std::string> parts;
    std::vector<int> sync_atoms;
    std::vector<int> travel_vehicles;
    bool timed_part = false;
    for (int e : cycle) {
      const Edge& ed = edges[e];
      switch (ed.kind) {
        case EdgeKind::Travel:
          if (ed.from == 0)
            parts.push_back(fmt::format("{} reaches {} at {:.6g} s at the earliest", m.vehicle(ed.vehicle).id,
                                        node_name(ed.to), ed.w));
          else
            parts.push_back(fmt::format("{} flies {} before {}", m.vehicle(ed.vehicle).id, node_name(ed.from),
                                        node_name(ed.to)));
          travel_vehicles.push_back(ed.vehicle);
          break;
        case EdgeKind::BeforeEnd:
          parts.push_back(fmt::format("{} must end before {} is reached", node_name(ed.from), node_name(ed.to)));
          break;
        case EdgeKind::AfterStart:
          parts.push_back(fmt::format("{} may start only after {}", node_name(ed.to), node_name(ed.from)));
          break;
        case EdgeKind::Delay:
          parts.push_back(fmt::format("{} comes {:.6g} s after {}", node_name(ed.to), ed.w, node_name(ed.from)));
          break;
        case EdgeKind::SyncStart:
          parts.push_back(fmt::format("{} starts at {}", node_name(ed.to), node_name(ed.from)));
          sync_atoms.push_back(ed.to - 1);
          break;
        case EdgeKind::SyncEqual:
          parts.push_back(fmt::format("{} starts at {}", node_name(ed.from), node_name(ed.to)));
          sync_atoms.push_back(ed.from - 1);
          break;
        case EdgeKind::WindowLo:
          timed_part = true;
          parts.push_back(fmt::format("{} starts at or after {:.6g} s ({})", node_name(ed.to), ed.w,
                                      detail::describe(*ed.window)));
          break;
        case EdgeKind::WindowHi:
          timed_part = true;
          parts.push_back(fmt::format("{} must end by {:.6g} s ({})", node_name(ed.from), dur[ed.from - 1] - ed.w,
                                      detail::describe(*ed.window)));
          break;
        case EdgeKind::RefEnd:
          parts.push_back(fmt::format("{} ends no later than {}", node_name(ed.from), node_name(ed.to)));
          break;
        case EdgeKind::RefFirst:
          parts.push_back(fmt::format("{} is the start of {}", node_name(ed.to), node_name(ed.from)));
          break;
        case EdgeKind::RefLo:
          timed_part = true;
          parts.push_back(fmt::format("{} starts at least {:.6g} s after {}", node_name(ed.to), ed.window->window.lo,
                                      node_name(ed.from)));
          break;
        case EdgeKind::RefHiEnd:
          timed_part = true;
          parts.push_back(fmt::format("{} must end within {:.6g} s of {}", node_name(ed.from), ed.window->window.hi,
                                      node_name(ed.to)));
          break;
        case EdgeKind::RefHiStart:
          timed_part = true;
          parts.push_back(fmt::format("{} must end within {:.6g} s of the start of {} ({})", node_name(ed.from),
                                      ed.window->window.hi, node_name(ed.to), detail::describe(*ed.window)));
          break;
        case EdgeKind::Witness:
          parts.push_back(fmt::format("{} is the last to end before the {}", node_name(ed.to),
                                      detail::describe(*ed.window)));
          break;
        case EdgeKind::StartAfter:
          parts.push_back(fmt::format("{} may start only once {} has", node_name(ed.to), node_name(ed.from)));
          break;
        case EdgeKind::Origin:
          break;
      }
    }
    std::string summary;
    std::sort(sync_atoms.begin(), sync_atoms.end());
    sync_atoms.erase(std::unique(sync_atoms.begin(), sync_atoms.end()), sync_atoms.end());
    if (sync_atoms.size() >= 2 && !travel_vehicles.empty()) {
      for (std::size_t i = 0; i < sync_atoms.size() && summary.empty(); ++i)
        for (std::size_t j = i + 1; j < sync_atoms.size() && summary.empty(); ++j)
          if (vehicle_of[sync_atoms[i]] == vehicle_of[sync_atoms[j]])
            summary = fmt::format("{} and {} must start at the same instant but are both flown by {}; ",
                                  name_of(sync_atoms[i]), name_of(sync_atoms[j]),
                                  m.vehicle(vehicle_of[sync_atoms[i]]).id);
    }
    if (summary.empty() && timed_part) summary = "a time window cannot be met; ";
    std::string chain;
    for (std::size_t i = 0; i < parts.size(); ++i) chain += (i ? "; " : "") + parts[i];
    return fmt::format("no timing exists: {}{}: {}", summary, f.trigger == 0 ? "conflicting constraints" : "cyclic constraints",
                       chain);
  };

  std::vector<std::vector<int>> min_in(g.nodes);
  auto rebuild_min_in = [&](const std::vector<Edge>& edges) {
    for (auto& l : min_in) l.clear();
    for (int e = 0; e < static_cast<int>(edges.size()); ++e)
      if (g.is_min[edges[e].to]) min_in[edges[e].to].push_back(e);
  };
  auto flown = [&](int v) {
    return from && v < static_cast<int>(from->has_flown.size()) && from->has_flown[v];
  };
  auto cost_from = [&](const std::vector<double>& dist) {
    std::vector<double> completion(m.vehicle_count(), 0.0);
    for (int v = 0; v < static_cast<int>(a.sequences.size()); ++v) {
      if (!a.sequences[v].empty())
        completion[v] = dist[atom_node(a.sequences[v].back().atom)] + dur[a.sequences[v].back().atom];
      else if (flown(v))
        completion[v] = start_ready(v);
    }
    return cost_of(p.cost, completion);
  };

  // A relative window measured from the end of a preceding term asks that
  // some objective before it end late enough: branch over which one (the
  // witness), bounding by the cost of the relaxation (adding constraints
  // only raises the least solution, and the cost is monotone in the times).
  std::vector<double> best_dist;
  double best_cost = std::numeric_limits<double>::infinity();
  std::string first_reason;
  std::vector<Edge> edges = g.edges;
  rebuild_min_in(edges);
  // A budget against hostile specs (many relative deadlines, each with many
  // candidates): past it the best timing found so far stands.
  const long long kMaxBranches = std::max<long long>(1, p.timing_branch_budget);
  long long branches = 0;
  std::function<void()> branch = [&]() {
    if (++branches > kMaxBranches) return;
    Fixpoint f = fixpoint(g, edges, min_in);
    if (f.exhausted) out.truncated = true;
    if (!f.feasible) {
      if (first_reason.empty()) first_reason = explain(edges, f);
      return;
    }
    const double c = cost_from(f.dist);
    if (!(c < best_cost)) return;
    for (const MaxCheck& ck : g.checks) {
      double latest = kNegInf;
      for (int j : ck.window->ref_atoms) latest = std::max(latest, f.dist[atom_node(j)] + dur[j]);
      if (f.dist[ck.node] <= latest + 1e-9 * std::max(1.0, std::abs(latest))) continue;
      // The objectives that already end latest first: the cheapest to delay.
      std::vector<int> order = ck.window->ref_atoms;
      std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        return f.dist[atom_node(x)] + dur[x] > f.dist[atom_node(y)] + dur[y];
      });
      for (int j : order) {
        Edge e{ck.node, atom_node(j), -dur[j], EdgeKind::Witness};
        e.window = ck.window;
        edges.push_back(e);
        branch();
        edges.pop_back();
      }
      return;
    }
    best_cost = c;
    best_dist = std::move(f.dist);
  };
  branch();
  // Past the budget a timing may exist (or be earlier): nothing is proven.
  if (branches > kMaxBranches) out.truncated = true;

  if (best_dist.empty()) {
    out.feasible = false;
    out.reason = branches > kMaxBranches
                     ? fmt::format("no timing found in {} branches over which objective a relative deadline is "
                                   "measured from (too many relative windows after `.`)",
                                   kMaxBranches)
                 : first_reason.empty() ? "no timing exists"
                                        : first_reason;
    return out;
  }

  for (int v = 0; v < static_cast<int>(a.sequences.size()); ++v) {
    mission::Point pos = start_pos(v);
    double ready = start_ready(v);
    for (const Step& s : a.sequences[v]) {
      const auto& opt = m.options(p.atoms[s.atom].task, v)[s.option];
      out.arrive[s.atom] = ready + m.travel_time(v, pos, opt.entry);
      // The travel edge makes start >= arrive up to rounding (the two are
      // summed in different orders); never report a negative loiter.
      out.start[s.atom] = std::max(best_dist[atom_node(s.atom)], out.arrive[s.atom]);
      ready = out.start[s.atom] + opt.duration;
      pos = opt.exit;
    }
    if (!a.sequences[v].empty() || flown(v)) out.completion[v] = ready;
  }
  out.feasible = true;
  out.cost = cost_of(p.cost, out.completion);
  return out;
}

namespace {

// Returns whether any atom of t is selected; appends errors when the
// selection under t is not exactly one resolution of its choices.
bool check_selection(const Problem& p, const Term& t, const std::vector<bool>& sel, std::vector<std::string>& errs,
                     bool required) {
  switch (t.op) {
    case Op::Atom:
      if (!sel[t.atom] && required)
        errs.push_back(fmt::format("objective {} (atom {}, at {}:{}) is required but was not executed",
                                   p.atoms[t.atom].text, t.atom, t.loc.line, t.loc.column));
      return sel[t.atom];
    case Op::Alt: {
      std::vector<std::size_t> taken;
      for (std::size_t i = 0; i < t.kids.size(); ++i) {
        std::vector<int> atoms;
        detail::collect_selected(t.kids[i], sel, atoms);
        if (!atoms.empty()) taken.push_back(i);
      }
      if (taken.size() > 1) {
        std::string which;
        for (auto i : taken) {
          std::vector<int> atoms;
          detail::collect_selected(t.kids[i], sel, atoms);
          which += fmt::format("{}branch {} ({}{})", which.empty() ? "" : " and ", i + 1, p.atoms[atoms[0]].text,
                               atoms.size() > 1 ? ", ..." : "");
        }
        errs.push_back(fmt::format("alternative `+` at {}:{}: more than one branch was executed: {}", t.loc.line,
                                   t.loc.column, which));
        return true;
      }
      if (taken.empty()) {
        if (required)
          errs.push_back(fmt::format("alternative `+` at {}:{}: no branch was executed", t.loc.line, t.loc.column));
        return false;
      }
      check_selection(p, t.kids[taken[0]], sel, errs, true);
      return true;
    }
    default: {
      std::vector<int> atoms;
      detail::collect_selected(t, sel, atoms);
      bool any = !atoms.empty();
      // A composite is either wholly absent (inside an untaken branch) or
      // complete.
      if (!any && !required) return false;
      for (const auto& k : t.kids) check_selection(p, k, sel, errs, true);
      return any;
    }
  }
}

}  // namespace

std::vector<std::string> selection_errors(const Problem& p, const std::vector<bool>& selected) {
  std::vector<std::string> errs;
  check_selection(p, p.term, selected, errs, true);
  return errs;
}

Plan make_plan(const Problem& p, const Assignment& a, const Timing& t) {
  const auto& m = p.m();
  Plan plan;
  plan.scenario = m.scenario().name;
  plan.spec = m.scenario().spec;
  plan.objective = p.cost;
  plan.dot = p.dot;
  for (int v = 0; v < m.vehicle_count(); ++v) {
    VehiclePlan vp;
    vp.id = m.vehicle(v).id;
    if (v < static_cast<int>(a.sequences.size())) {
      for (const Step& s : a.sequences[v]) {
        ScheduledObjective so;
        so.task = m.task(p.atoms[s.atom].task).id;
        so.vehicle = vp.id;
        so.atom = s.atom;
        so.option = s.option;
        so.arrive = t.arrive[s.atom];
        so.start = t.start[s.atom];
        so.end = so.start + m.options(p.atoms[s.atom].task, v)[s.option].duration;
        so.loiter = so.start - so.arrive;
        vp.schedule.push_back(so);
      }
      vp.completion = t.completion[v];
    }
    plan.vehicles.push_back(std::move(vp));
  }
  plan.cost = t.cost;
  return plan;
}

}  // namespace spaplan::schedule
