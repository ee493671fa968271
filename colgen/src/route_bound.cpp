// The column-generation loop: master LP, pricing per vehicle, the
// Lagrangian bound of every completed round (docs/algorithms.md,
// "Column-generation bound").
#include <algorithm>
#include <cmath>

#include "colgen.hpp"

namespace spaplan::colgen {

using namespace detail;

namespace {

// Routes of a given assignment, as columns (steps the graphs do not hold
// are skipped: the column is then just another route).
void initial_columns(const schedule::Assignment& a, const std::vector<VehicleGraph>& g, MasterLp& lp) {
  for (std::size_t v = 0; v < a.sequences.size() && v < g.size(); ++v) {
    Column c;
    c.vehicle = static_cast<int>(v);
    for (const auto& s : a.sequences[v])
      for (int j = 0; j < g[v].n(); ++j)
        if (g[v].nodes[j].atom == s.atom && g[v].nodes[j].option == s.option) {
          c.nodes.push_back(j);
          break;
        }
    c.cost = route_cost(g[v], c.nodes);
    lp.add(std::move(c));
  }
}

}  // namespace

RouteBoundResult route_bound(const schedule::Problem& p, const RouteBoundOptions& o,
                             const schedule::Termination& stop) {
  RouteBoundResult r;
  r.status = "not_run";
  if (p.mission == nullptr) {
    r.message = "the problem has no mission";
    return r;
  }
  if (!o.starts.empty() && static_cast<int>(o.starts.size()) != p.m().vehicle_count()) {
    r.status = "error";
    r.message = "one start state per vehicle is needed";
    return r;
  }
  std::vector<VehicleGraph> g;
  if (!build_graphs(p, o, stop, g)) {
    r.status = schedule::to_string(stop.reason());
    r.message = "stopped while the leg tables were built";
    return r;
  }
  const NgSets ng = ng_sets(p, g, o.ng_size);
  MasterLp lp(p, g, o.upper_bound);
  const int V = static_cast<int>(g.size());
  for (int v = 0; v < V; ++v) {
    lp.add({v, {}, g[v].empty_cost});
    for (int j = 0; j < g[v].n(); ++j) lp.add({v, {j}, route_cost(g[v], {j})});
  }
  if (o.initial) initial_columns(*o.initial, g, lp);

  double best = -kInf;
  r.status = "iteration_limit";
  for (int it = 0; it < o.max_iterations; ++it) {
    if (stop.should_stop(-1)) {
      r.status = schedule::to_string(stop.reason());
      break;
    }
    if (r.labels >= o.max_total_labels) {
      r.status = "label_budget";
      r.message = "the pricing used its label budget";
      break;
    }
    const MasterSolve ms = lp.solve(stop);
    if (!ms.ok) {
      const bool stopped = stop.should_stop(-1);
      r.status = stopped ? schedule::to_string(stop.reason()) : "lp_failed";
      r.message = ms.message;
      break;
    }
    r.lp_value = ms.objective;
    double L = ms.fixed_part, mag = ms.magnitude;
    bool exact = true, stopped = false;
    std::vector<Column> fresh;
    for (int v = 0; v < V && !stopped; ++v) {
      PricingOutcome po = price(g[v], v, ng, ms.duals, o, stop);
      r.labels += po.labels;
      if (po.stopped) {
        stopped = true;
        break;
      }
      exact = exact && po.exact;
      L += po.min_reduced;
      mag += std::abs(po.min_reduced);
      for (auto& c : po.columns) fresh.push_back(std::move(c));
    }
    if (stopped) {
      // A round cut short proves nothing.
      r.status = schedule::to_string(stop.reason());
      break;
    }
    ++r.iterations;
    // Floating point: the terms were summed in doubles.
    if (std::isfinite(L)) {
      L -= 1e-10 * std::max(1.0, std::abs(L)) + 1e-12 * mag;
      r.iteration_bounds.push_back(L);
      best = std::max(best, L);
    } else {
      r.iteration_bounds.push_back(L);
    }
    if (fresh.empty()) {
      if (exact) {
        r.converged = true;
        r.status = "converged";
      } else {
        r.status = "pricing_truncated";
        r.message = "pricing passed its label budget and found no column; the bound is a walk relaxation's";
      }
      break;
    }
    const long long before = lp.columns();
    for (auto& c : fresh) lp.add(std::move(c));
    if (lp.columns() == before) {
      r.status = "stalled";
      r.message = "pricing returned only columns already in the master";
      break;
    }
  }
  r.columns = lp.columns();
  if (std::isfinite(best)) {
    r.valid = true;
    r.bound = best;
  }
  return r;
}

}  // namespace spaplan::colgen
