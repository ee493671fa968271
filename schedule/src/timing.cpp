#include "spaplan/schedule/timing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "spaplan/spec/ast.hpp"
#include "timing_graph.hpp"

namespace spaplan::schedule {

double cost_of(mission::CostKind k, const std::vector<double>& completion) {
  if (k == mission::CostKind::Cumulative) return std::accumulate(completion.begin(), completion.end(), 0.0);
  double m = 0;
  for (double c : completion) m = std::max(m, c);
  return m;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

}  // namespace

// The least solution of the assignment's constraint graph
// (timing_graph.cpp), with a branching over the witnesses of relative
// deadlines measured from the end of a preceding term.
Timing earliest_timing(const Problem& p, const Assignment& a, const TimingStart* from, const LegTimes* leg_time) {
  using detail::Edge;
  using detail::EdgeKind;
  using detail::Fixpoint;
  using detail::MaxCheck;
  const auto& m = p.m();
  const int A = p.atom_count();
  Timing out;
  out.start.assign(A, kNaN);
  out.arrive.assign(A, kNaN);
  out.completion.assign(m.vehicle_count(), 0.0);

  detail::TimingGraph tg(p, a, from, leg_time);
  out.reason = tg.build();
  if (!out.reason.empty()) return out;
  const detail::Graph& g = tg.g;
  const std::vector<double>& dur = tg.dur;
  auto atom_node = [](int atom) { return detail::TimingGraph::atom_node(atom); };
  auto start_pos = [&](int v) { return tg.start_pos(v); };
  auto start_ready = [&](int v) { return tg.start_ready(v); };
  auto explain = [&](const std::vector<Edge>& edges, const Fixpoint& f) { return tg.explain(edges, f); };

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
    Fixpoint f = detail::fixpoint(g, edges, min_in);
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
    for (std::size_t i = 0; i < a.sequences[v].size(); ++i) {
      const Step& s = a.sequences[v][i];
      const auto& opt = m.options(p.atoms[s.atom].task, v)[s.option];
      out.arrive[s.atom] = ready + tg.leg(v, i, pos, opt.entry);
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
