// The per-vehicle graphs: the objectives a vehicle may fly and the leg
// times between them, from Mission::travel_time (what earliest_timing and
// the tree search use), and the ng-neighbourhoods.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "colgen.hpp"

namespace spaplan::colgen::detail {

namespace {

void term_atoms(const spec::Term& t, std::vector<int>& out) {
  if (t.is_atom()) {
    out.push_back(t.atom);
    return;
  }
  for (const auto& k : t.kids) term_atoms(k, out);
}

}  // namespace

bool build_graphs(const schedule::Problem& p, const RouteBoundOptions& o, const schedule::Termination& stop,
                  std::vector<VehicleGraph>& out) {
  const mission::Mission& m = p.m();
  const int V = m.vehicle_count();
  out.assign(V, {});
  std::vector<int> atoms;
  term_atoms(p.term, atoms);
  std::sort(atoms.begin(), atoms.end());
  // The leg tables hold n^2 entries per vehicle: past kMaxLegs in all the
  // bound is not attempted (memory, and hours of pricing).
  std::size_t total = 0;
  for (int v = 0; v < V; ++v) {
    std::size_t n = 0;
    for (int a : atoms)
      if (std::binary_search(p.atoms[a].vehicles.begin(), p.atoms[a].vehicles.end(), v))
        n += m.options(p.atoms[a].task, v).size();
    total += n * n;
  }
  if (total > kMaxLegs) return false;
  for (int v = 0; v < V; ++v) {
    VehicleGraph& g = out[v];
    const bool given = static_cast<int>(o.starts.size()) == V;
    const mission::Point start = given ? o.starts[v].position : m.vehicle(v).position;
    g.ready = given ? o.starts[v].ready : m.vehicle(v).start_time;
    g.empty_cost = given && o.starts[v].has_flown ? g.ready : 0.0;
    for (int a : atoms) {
      const auto& info = p.atoms[a];
      if (!std::binary_search(info.vehicles.begin(), info.vehicles.end(), v)) continue;
      const auto& opts = m.options(info.task, v);
      if (!opts.empty()) ++g.max_visits;
      for (std::size_t k = 0; k < opts.size(); ++k)
        g.nodes.push_back({a, static_cast<int>(k), opts[k].duration, opts[k].entry, opts[k].exit});
    }
    const std::size_t n = g.nodes.size();
    g.start_leg.resize(n);
    g.leg.assign(n * n, 0.0);
    for (std::size_t j = 0; j < n; ++j) g.start_leg[j] = m.travel_time(v, start, g.nodes[j].entry);
    for (std::size_t i = 0; i < n; ++i) {
      if (stop.should_stop(-1)) return false;
      for (std::size_t j = 0; j < n; ++j) g.leg[i * n + j] = m.travel_time(v, g.nodes[i].exit, g.nodes[j].entry);
    }
  }
  return true;
}

NgSets ng_sets(const schedule::Problem& p, const std::vector<VehicleGraph>& g, int size) {
  const int A = p.atom_count();
  // A place for each atom: the entry of its first objective on any vehicle.
  std::vector<mission::Point> where(A);
  std::vector<char> has(A, 0);
  for (const auto& vg : g)
    for (const auto& ob : vg.nodes)
      if (!has[ob.atom]) {
        has[ob.atom] = 1;
        where[ob.atom] = ob.entry;
      }
  NgSets ng(A);
  std::vector<int> order;
  for (int a = 0; a < A; ++a) {
    if (!has[a]) continue;
    order.clear();
    for (int b = 0; b < A; ++b)
      if (b != a && has[b]) order.push_back(b);
    auto d = [&](int b) { return std::hypot(where[b].x - where[a].x, where[b].y - where[a].y); };
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return d(x) < d(y); });
    ng[a].push_back(a);
    for (int b : order) {
      if (static_cast<int>(ng[a].size()) >= std::max(1, std::min(size, 31))) break;
      ng[a].push_back(b);
    }
  }
  return ng;
}

double route_cost(const VehicleGraph& g, const std::vector<int>& nodes) {
  if (nodes.empty()) return g.empty_cost;
  // Stepped as the labelling steps (a cap compares the same doubles).
  Clock c = first_step(g, nodes[0]);
  for (std::size_t i = 1; i < nodes.size(); ++i) c = next_step(g, c, nodes[i - 1], nodes[i]);
  return c.cost;
}

}  // namespace spaplan::colgen::detail
