// The timing's constraint graph (timing_graph.hpp).
#include "timing_graph.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "assignment_order.hpp"

namespace spaplan::schedule::detail {

using structure::describe;
using structure::Gap;
using structure::StartAfterGap;
using structure::WindowRef;
using structure::WindowUse;

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

std::string where(const Gap& g) {
  return fmt::format("`{}` at {}:{}", g.sync ? "S" : ".", g.loc.line, g.loc.column);
}

// Whether a candidate value raises a node: by more than the rounding of the
// sums (values only rise, so this also ends the passes).
bool raises(double cand, double cur) { return cand > cur + 1e-9 * std::max(1.0, std::abs(cand)); }

// What edge e offers its head: its tail's value plus its weight (the start
// is 0; an unreached tail offers nothing).
double offered(const Fixpoint& f, const Edge& e) {
  if (e.from == 0) return e.w;
  return f.dist[e.from] == kNegInf ? kNegInf : f.dist[e.from] + e.w;
}

// A head start for fixpoint() on a graph without min nodes: the edges
// relaxed component by component of the graph's strongly connected
// components, in topological order, each until it settles (Tarjan,
// iterative: a recursion could be as deep as the plan is long). Edges
// into the mission start are left to the passes. The passes alone needed
// about one per synchronized start in a row (the legs come before the gaps
// in the edge list): 44 per timing on `sync` 16 x 400, half of an lns run.
// Every value set here is the length of a walk from the start, so the
// passes that follow, which prove what they prove from any such values,
// then usually find nothing left to raise. A component that has not
// settled after as many rounds as it has nodes holds a positive cycle:
// the head start stops there and the passes find it.
void head_start(int nodes, const std::vector<Edge>& edges, Fixpoint& f) {
  const int m = static_cast<int>(edges.size());
  std::vector<int> out_head(static_cast<std::size_t>(nodes) + 1, 0), in_head(out_head);
  for (const Edge& e : edges) {
    if (e.to == 0) continue;
    ++out_head[static_cast<std::size_t>(e.from) + 1];
    ++in_head[static_cast<std::size_t>(e.to) + 1];
  }
  for (int n = 0; n < nodes; ++n) {
    out_head[n + 1] += out_head[n];
    in_head[n + 1] += in_head[n];
  }
  std::vector<int> out(static_cast<std::size_t>(out_head[nodes])), in(static_cast<std::size_t>(in_head[nodes]));
  {
    std::vector<int> of(out_head.begin(), out_head.end() - 1), inf(in_head.begin(), in_head.end() - 1);
    for (int e = 0; e < m; ++e) {
      if (edges[e].to == 0) continue;
      out[static_cast<std::size_t>(of[edges[e].from]++)] = edges[e].to;
      in[static_cast<std::size_t>(inf[edges[e].to]++)] = e;
    }
  }
  // Tarjan: components come out sinks first; `comps` holds their nodes in
  // that order, `ends` where each ends.
  std::vector<int> index(static_cast<std::size_t>(nodes), -1), low(index), next(out_head.begin(), out_head.end() - 1);
  std::vector<char> on(static_cast<std::size_t>(nodes), 0);
  std::vector<int> calls, stack, comps, ends;
  comps.reserve(static_cast<std::size_t>(nodes));
  int counter = 0;
  for (int root = 0; root < nodes; ++root) {
    if (index[root] != -1) continue;
    auto enter = [&](int v) {
      index[v] = low[v] = counter++;
      stack.push_back(v);
      on[v] = 1;
      calls.push_back(v);
    };
    enter(root);
    while (!calls.empty()) {
      const int v = calls.back();
      if (next[v] < out_head[v + 1]) {
        const int w = out[static_cast<std::size_t>(next[v]++)];
        if (index[w] == -1)
          enter(w);
        else if (on[w])
          low[v] = std::min(low[v], index[w]);
        continue;
      }
      calls.pop_back();
      if (!calls.empty()) low[calls.back()] = std::min(low[calls.back()], low[v]);
      if (low[v] != index[v]) continue;
      int w = -1;
      do {
        w = stack.back();
        stack.pop_back();
        on[w] = 0;
        comps.push_back(w);
      } while (w != v);
      ends.push_back(static_cast<int>(comps.size()));
    }
  }
  for (int c = static_cast<int>(ends.size()) - 1; c >= 0; --c) {
    const int lo = c == 0 ? 0 : ends[c - 1], hi = ends[c];
    const int rounds = hi - lo == 1 ? 1 : hi - lo + 1;
    bool changed = true;
    for (int r = 0; r < rounds && changed; ++r) {
      changed = false;
      for (int i = lo; i < hi; ++i) {
        const int v = comps[static_cast<std::size_t>(i)];
        if (v == 0) continue;
        for (int k = in_head[v]; k < in_head[v + 1]; ++k) {
          const int e = in[static_cast<std::size_t>(k)];
          const Edge& ed = edges[e];
          const double cand = offered(f, ed);
          if (cand != kNegInf && raises(cand, f.dist[v])) {
            f.dist[v] = cand;
            f.pred[v] = e;
            changed = true;
          }
        }
      }
    }
    if (changed && hi - lo > 1) return;  // a positive cycle: the passes find it
  }
}

}  // namespace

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
  if (!any_min) head_start(g.nodes, edges, f);
  int changed = -1;
  for (long long pass = 0; pass < max_passes; ++pass) {
    changed = -1;
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
      const Edge& ed = edges[e];
      if (g.is_min[ed.to] || f.dist[ed.from] == kNegInf) continue;
      const double cand = offered(f, ed);
      if (ed.to == 0) {
        // A deadline: the mission start is fixed, so this is a conflict.
        if (raises(cand, 0.0)) {
          f.pred[0] = e;
          f.trigger = 0;
          return f;
        }
        continue;
      }
      if (raises(cand, f.dist[ed.to])) {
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
        const double c = offered(f, ed);
        if (c < best) {
          best = c;
          arg = e;
        }
      }
      if (best != kNegInf && raises(best, f.dist[n])) {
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

TimingGraph::TimingGraph(const Problem& problem, const Assignment& assignment, const TimingStart* start,
                         const LegTimes* legs)
    : p(problem), a(assignment), from(start), leg_time(legs), m(problem.m()), A(problem.atom_count()) {
  selected.assign(A, false);
  vehicle_of.assign(A, -1);
  dur.assign(A, 0.0);
  for (int v = 0; v < static_cast<int>(a.sequences.size()); ++v) {
    for (const Step& s : a.sequences[v]) {
      selected[s.atom] = true;
      vehicle_of[s.atom] = v;
      dur[s.atom] = m.options(p.atoms[s.atom].task, v)[s.option].duration;
    }
  }
  g.nodes = A + 1;
}

mission::Point TimingGraph::start_pos(int v) const {
  return from && v < static_cast<int>(from->position.size()) ? from->position[v] : m.vehicle(v).position;
}

double TimingGraph::start_ready(int v) const {
  return from && v < static_cast<int>(from->ready.size()) ? from->ready[v] : m.vehicle(v).start_time;
}

double TimingGraph::leg(int v, std::size_t i, const mission::Point& pos, const mission::Point& entry) const {
  return leg_time ? (*leg_time)[v][i] : m.travel_time(v, pos, entry);
}

bool TimingGraph::flown(int v) const {
  return from && v < static_cast<int>(from->has_flown.size()) && from->has_flown[v];
}

std::string TimingGraph::name_of(int atom) const { return fmt::format("{} (atom {})", p.atoms[atom].text, atom); }

int TimingGraph::add_aux(std::string name) {
  g.aux_name.push_back(std::move(name));
  return g.nodes++;
}

std::string TimingGraph::build() {
  origin_edges();
  travel_edges();
  if (p.dot == mission::DotSemantics::Assignment) {
    // UxAS's `.` orders assignments, not times: the flight orders must fit
    // one global sequence of assignments (docs/semantics.md); then `.` adds
    // no timing constraint (each vehicle's own order is its travel edges).
    std::vector<std::vector<int>> by_vehicle(a.sequences.size());
    for (std::size_t v = 0; v < a.sequences.size(); ++v)
      for (const Step& s : a.sequences[v]) by_vehicle[v].push_back(s.atom);
    if (std::string conflict = assignment_order_conflict(p, by_vehicle); !conflict.empty()) return conflict;
  }
  gap_edges();
  window_edges();
  return {};
}

void TimingGraph::origin_edges() {
  for (int i = 0; i < A; ++i)
    if (selected[i]) g.edges.push_back({0, atom_node(i), 0.0, EdgeKind::Origin});

  if (from && from->release) {
    for (int i = 0; i < A; ++i)
      if (selected[i]) g.edges.push_back({0, atom_node(i), *from->release, EdgeKind::Origin});
  }
  if (from && from->synchronized_start) {
    std::vector<int> init;
    structure::init_selected(p.term, selected, init);
    if (init.size() > 1) {
      int sync_node = add_aux("the common start of the segment");
      g.edges.push_back({0, sync_node, from->release.value_or(0.0), EdgeKind::Origin});
      for (int c : init) {
        g.edges.push_back({sync_node, atom_node(c), 0.0, EdgeKind::SyncStart});
        g.edges.push_back({atom_node(c), sync_node, 0.0, EdgeKind::SyncEqual});
      }
    }
  }
}

void TimingGraph::travel_edges() {
  // Vehicles fly their objectives one after another at nominal speed.
  for (int v = 0; v < static_cast<int>(a.sequences.size()); ++v) {
    const auto& seq = a.sequences[v];
    mission::Point pos = start_pos(v);
    double ready = start_ready(v);
    int prev = -1;
    for (std::size_t i = 0; i < seq.size(); ++i) {
      const Step& s = seq[i];
      const auto& opt = m.options(p.atoms[s.atom].task, v)[s.option];
      double travel = leg(v, i, pos, opt.entry);
      if (prev < 0) {
        g.edges.push_back({0, atom_node(s.atom), ready + travel, EdgeKind::Travel, v});
      } else {
        g.edges.push_back({atom_node(prev), atom_node(s.atom), dur[prev] + travel, EdgeKind::Travel, v});
      }
      pos = opt.exit;
      prev = s.atom;
    }
  }
}

void TimingGraph::gap_edges() {
  all_gaps_ = structure::gaps(p.term, selected);
  for (const auto& gap : all_gaps_) {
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
}

void TimingGraph::window_edges() {
  // Windows and `~` (docs/semantics.md, "Timing constraints").
  if (p.timed) {
    after_gaps_ = structure::start_after_gaps(p.term, selected);
    wins_ = structure::windows(p.term, selected);
  }
  g.is_min.assign(g.nodes, 0);
  auto add_min_node = [&](std::string name, const std::vector<int>& sources, EdgeKind kind,
                          const WindowUse* w, const StartAfterGap* sa) {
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
  for (const auto& sa : after_gaps_) {
    if (sa.before.empty() || sa.after.empty()) continue;
    int mnode = add_min_node(fmt::format("the first start before `~` at {}:{}", sa.loc.line, sa.loc.column),
                             sa.before, EdgeKind::RefFirst, nullptr, &sa);
    for (int k : sa.after) {
      Edge e{mnode, atom_node(k), 0.0, EdgeKind::StartAfter};
      e.after = &sa;
      g.edges.push_back(e);
    }
  }
  for (const auto& w : wins_) {
    if (w.atoms.empty()) continue;
    const double lo = w.window.lo, hi = w.window.hi;
    auto push = [&](int tail, int head, double wt, EdgeKind kind) {
      Edge e{tail, head, wt, kind};
      e.window = &w;
      g.edges.push_back(e);
    };
    switch (w.ref) {
      case WindowRef::Origin: {
        const double shift = w.window.relative && from && from->window_origin ? *from->window_origin : 0.0;
        for (int k : w.atoms) {
          push(0, atom_node(k), lo + shift, EdgeKind::WindowLo);
          push(atom_node(k), 0, dur[k] - hi - shift, EdgeKind::WindowHi);
        }
        break;
      }
      case WindowRef::StartOf: {
        if (w.ref_atoms.empty()) break;
        int mnode = add_min_node(fmt::format("the start of the term before the {}", describe(w)),
                                 w.ref_atoms, EdgeKind::RefFirst, &w, nullptr);
        for (int k : w.atoms) {
          push(mnode, atom_node(k), lo, EdgeKind::RefLo);
          for (int j : w.ref_atoms) push(atom_node(k), atom_node(j), dur[k] - hi, EdgeKind::RefHiStart);
        }
        break;
      }
      case WindowRef::EndOf: {
        if (w.ref_atoms.empty()) break;
        int r = add_aux(fmt::format("the end of the term before the {}", describe(w)));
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
}

std::string TimingGraph::explain(const std::vector<Edge>& edges, const Fixpoint& f) const {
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
  // From its first-built constraint, so that the words do not depend on
  // where the passes happened to enter the cycle.
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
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
                                    describe(*ed.window)));
        break;
      case EdgeKind::WindowHi:
        timed_part = true;
        parts.push_back(fmt::format("{} must end by {:.6g} s ({})", node_name(ed.from), dur[ed.from - 1] - ed.w,
                                    describe(*ed.window)));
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
                                    ed.window->window.hi, node_name(ed.to), describe(*ed.window)));
        break;
      case EdgeKind::Witness:
        parts.push_back(fmt::format("{} is the last to end before the {}", node_name(ed.to),
                                    describe(*ed.window)));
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
}

}  // namespace spaplan::schedule::detail
