// Lower bounds of a node: remaining work, MST, critical path, water levels
// and the flow cut (docs/algorithms.md, "Tree search (bnb)").
#include <fmt/format.h>

#include "engine.hpp"

namespace spaplan::bnb::detail {

// ---------------------------------------------------------------- bounds

double Engine::w_atom(int a) const {
  double best = kInf;
  for (int j : atom_objs_[a]) {
    const Obj& ob = objs_[j];
    const int v = ob.vehicle;
    double in = travel(v, vloc_[v], j);
    if (!static_in_.empty()) {
      in = std::min(in, static_in_[j]);
    } else if (!pred_off_.empty()) {
      for (std::size_t q = pred_off_[j]; q < pred_off_[j + 1]; ++q) {
        if (preds_[q].first >= in) break;
        if (!dead_[objs_[veh_objs_[v][preds_[q].second]].atom]) {
          in = preds_[q].first;
          break;
        }
      }
    } else {
      const auto& vo = veh_objs_[v];
      for (std::size_t q = 0; q < vo.size(); ++q) {
        const int b = objs_[vo[q]].atom;
        if (b != a && !dead_[b]) in = std::min(in, travel(v, static_cast<int>(q), j));
      }
    }
    best = std::min(best, ob.dur + in);
  }
  return best;
}

// Remaining work: each unplaced atom's cheapest duration plus its cheapest
// incoming travel; an undecided `+` takes its cheapest branch. Collects the
// MST units on the way.
double Engine::work(int n) {
  if (done_[n]) return 0.0;
  const Node& N = nodes_[n];
  switch (N.op) {
    case Op::Atom:
      if (placed_[N.atom]) return 0.0;
      units_.push_back(unit_of_atom_[N.atom]);
      live_mask_ |= vmask_[N.atom];
      units_w_.push_back(w_atom(N.atom));
      return units_w_.back();
    case Op::Alt: {
      if (chosen_[n] >= 0) return work(N.kids[chosen_[n]]);
      if (N.atom_alt) {
        double b = kInf;
        for (int k : N.kids) {
          b = std::min(b, w_atom(nodes_[k].atom));
          live_mask_ |= vmask_[nodes_[k].atom];
        }
        if (unit_of_node_[n] >= 0) {
          units_.push_back(unit_of_node_[n]);
          units_w_.push_back(b);
        }
        return b;
      }
      composite_alt_ = true;
      // Levels found inside a branch hold only if it is chosen: keep the
      // least over the branches of each branch's highest level. Its units
      // are optional: the MST and the flow cover the others only.
      double b = kInf, lowest = kInf;
      for (int k : N.kids) {
        const std::size_t parts = part_work_.size(), levels = part_level_.size(), mark = units_.size();
        b = std::min(b, work(k));
        opt_units_.insert(opt_units_.end(), units_.begin() + static_cast<std::ptrdiff_t>(mark), units_.end());
        opt_units_w_.insert(opt_units_w_.end(), units_w_.begin() + static_cast<std::ptrdiff_t>(mark), units_w_.end());
        units_.resize(mark);
        units_w_.resize(mark);
        double high = -kInf;
        for (std::size_t i = parts; i < part_work_.size(); ++i)
          high = std::max(high, water_level(part_work_[i].first, false, part_work_[i].second));
        for (std::size_t i = levels; i < part_level_.size(); ++i) high = std::max(high, part_level_[i]);
        part_work_.resize(parts);
        part_level_.resize(levels);
        lowest = std::min(lowest, high);
      }
      if (lowest > -kInf && lowest < kInf) part_level_.push_back(lowest);
      return b;
    }
    default: {
      // Minmax: the work of each prefix of a `.` or `S` can only go to the
      // vehicles allowed on that prefix (a water level per gap, bound()).
      const bool gaps = minmax_ && V_ <= 64 && (N.op == Op::Seq || N.op == Op::Sync);
      double s = 0;
      std::uint64_t m = 0;
      for (int k : N.kids) {
        const std::uint64_t outer = live_mask_;
        if (gaps) live_mask_ = 0;
        s += work(k);
        if (!gaps) continue;
        m |= live_mask_;
        live_mask_ |= outer;
        if (s > 0) part_work_.emplace_back(s, m);
      }
      return s;
    }
  }
}

// Durations plus a minimum spanning tree over the remaining units and a root
// joined to each unit by its cheapest first leg from a vehicle's current
// place: the vehicles' remaining paths form such a spanning tree.
double Engine::mst() {
  const std::size_t L = units_.size();
  const std::size_t U = unit_members_.size();
  double total = 0;
  for (std::size_t i = 0; i < L; ++i) {
    const int u = units_[i];
    total += unit_dur_[u];
    double r = kInf;
    for (int a : unit_members_[u])
      for (int j : atom_objs_[a]) r = std::min(r, travel(objs_[j].vehicle, vloc_[objs_[j].vehicle], j));
    mst_dist_[i] = r;
    mst_in_[i] = 0;
  }
  for (std::size_t step = 0; step < L; ++step) {
    std::size_t bi = L;
    double bd = kInf;
    for (std::size_t i = 0; i < L; ++i)
      if (!mst_in_[i] && (bi == L || mst_dist_[i] < bd)) {
        bd = mst_dist_[i];
        bi = i;
      }
    if (bi == L || !std::isfinite(bd)) return total + (bi == L ? 0.0 : 0.0);
    mst_in_[bi] = 1;
    total += bd;
    const std::size_t row = static_cast<std::size_t>(units_[bi]) * U;
    for (std::size_t i = 0; i < L; ++i)
      if (!mst_in_[i]) mst_dist_[i] = std::min(mst_dist_[i], unit_w_[row + units_[i]]);
  }
  return total;
}

// Earliest possible end of everything left under n, none of it starting
// before tin: the critical path through serial nodes, the vehicles' ready
// times and travel for single atoms.
double Engine::ef(int n, double tin) const {
  if (done_[n]) return -kInf;
  const Node& N = nodes_[n];
  switch (N.op) {
    case Op::Atom: {
      if (placed_[N.atom]) return -kInf;
      double best = kInf;
      for (int j : atom_objs_[N.atom]) {
        const Obj& ob = objs_[j];
        best = std::min(best, std::max(tin, vready_[ob.vehicle] + reach(ob.vehicle, vloc_[ob.vehicle], j)) + ob.dur);
      }
      return best;
    }
    case Op::Alt: {
      if (chosen_[n] >= 0) return ef(N.kids[chosen_[n]], tin);
      double b = kInf;
      for (int k : N.kids) b = std::min(b, ef(k, tin));
      return b;
    }
    default: {
      if (!N.waits) {
        double e = -kInf;
        for (int k : N.kids) e = std::max(e, ef(k, tin));
        return e;
      }
      const int k0 = active_[n];
      double t = tin;
      if (k0 >= 1) t = std::max(t, prev_end_[n] + (N.op == Op::Sync ? N.delays[k0 - 1] : 0.0));
      double e = std::max(ef(N.kids[k0], t), cur_end_[n]);
      for (std::size_t i = static_cast<std::size_t>(k0) + 1; i < N.kids.size(); ++i) {
        t = e + (N.op == Op::Sync ? N.delays[i - 1] : 0.0);
        e = ef(N.kids[i], t);
      }
      return e;
    }
  }
}

double Engine::bound() {
  // The chain bound first: past the incumbent nothing else is needed (and
  // nodes cut so are many once it is tight).
  const double chain = chain_bound();
  if (chain >= prune_ - tol(prune_)) {
    plain_lb_ = chain;
    return chain;
  }
  units_.clear();
  units_w_.clear();
  opt_units_.clear();
  opt_units_w_.clear();
  part_work_.clear();
  part_level_.clear();
  composite_alt_ = false;
  live_mask_ = 0;
  const double W_in = work(root_);
  double W = W_in;
  // Over the units that must be flown, the vehicles' paths cut short past
  // optional ones: no longer only where travel is metric.
  if (mst_ok_ && (metric_ || opt_units_.empty())) W = std::max(W, mst());
  double sumc = 0, maxc = 0;
  for (int v = 0; v < V_; ++v) {
    sumc += completion(v);
    maxc = std::max(maxc, completion(v));
  }
  // A vehicle that has flown nothing adds its start time to its completion
  // when it flies; that is at least 0 unless a start state has ready < 0.
  if (!minmax_) {
    plain_lb_ = sumc + W + neg_ready_;
    return std::max(plain_lb_, chain);
  }
  // Water level: the vehicles together must absorb W after their ready times.
  // Only the vehicles allowed on some remaining objective absorb work.
  first_legs();
  double level = water_level(W, false, live_mask_);
  // A prefix whose vehicles are all of them is covered by W.
  for (const auto& [w, mask] : part_work_)
    if (mask != live_mask_) level = std::max(level, water_level(w, false, mask));
  for (double l : part_level_) level = std::max(level, l);
  // A vehicle that flies anything more first flies from its place to it:
  // W_in counts that unit at its cheapest, so the vehicle loses the excess
  // of its cheapest first leg (delta_) on top of its share of W_in.
  level = std::max(level, water_level(W_in, true, live_mask_));
  plain_lb_ = std::max({maxc, level, ef(root_, release_)});
  const double lb = std::max(plain_lb_, chain);
  // Below the incumbent, ask whether the remaining work fits at all.
  const double T = prune_ - tol(prune_);
  if (std::isfinite(T) && lb < T && flow_cut(T)) {
    plain_lb_ = std::max(plain_lb_, T);
    return T;
  }
  return lb;
}

// delta_[v]: the least excess, over the remaining units v may fly, of
// flying the unit first (its duration plus v's direct leg from its place)
// over the unit's work in W_in; 0 when V > 64 or no unit is left.
void Engine::first_legs() {
  delta_.assign(V_, V_ > 64 ? 0.0 : kInf);
  if (V_ > 64) return;
  for (const auto* list : {&units_, &opt_units_}) {
    const auto& w = list == &units_ ? units_w_ : opt_units_w_;
    for (std::size_t u = 0; u < list->size(); ++u)
      for (int a : unit_members_[(*list)[u]]) {
        if (dead_[a]) continue;
        for (int j : atom_objs_[a]) {
          const Obj& ob = objs_[j];
          const int v = ob.vehicle;
          delta_[v] = std::min(delta_[v], std::max(0.0, ob.dur + travel(v, vloc_[v], j) - w[u]));
        }
      }
  }
  for (double& d : delta_)
    if (!std::isfinite(d)) d = 0.0;
}

// The least T with sum over the vehicles of `mask` (all when V > 64) of
// max(0, T - r_v (- delta_v)) >= W; -inf when W <= 0.
double Engine::water_level(double W, bool with_legs, std::uint64_t mask) {
  if (W <= 0) return -kInf;
  double r[64];
  std::vector<double> rv;
  double* rr = r;
  if (V_ > 64) {
    rv.resize(V_);
    rr = rv.data();
  }
  int n = 0;
  for (int v = 0; v < V_; ++v)
    if (V_ > 64 || ((mask >> v) & 1U)) rr[n++] = vready_[v] + (with_legs ? delta_[v] : 0.0);
  std::sort(rr, rr + n);
  double acc = 0;
  for (int i = 0; i < n; ++i) {
    acc += rr[i];
    const double T = (W + acc) / (i + 1);
    if (i + 1 == n || T <= rr[i + 1]) return T;
  }
  return -kInf;
}

// Minmax: can the remaining work be shared out so that every vehicle ends by
// T? Each remaining unit (an atom, or an undecided `+` of atoms) needs its
// work w (as in W_in) from one vehicle that could end it by T on its own
// (ready time, time to reach it, gap bounds); vehicle v has T - r_v to
// give, less the excess of its cheapest first leg among those units (see
// first_legs()). The fractional version is a flow from units to vehicles;
// when its maximum falls short of the total work, no completion ends by T
// (every real completion is an integral such flow). True = cut.
bool Engine::flow_cut(double T) {
  const std::size_t U = units_.size();
  if (U == 0 || U > 64 || V_ > 64) return false;
  const std::size_t NV = static_cast<std::size_t>(V_);
  flow_allowed_.assign(U * NV, 0);
  flow_.assign(U * NV, 0.0);
  // The first-leg excess over the units v could still end by T only.
  std::vector<double>& lose = flow_lose_;
  lose.assign(NV, kInf);
  double W = 0;
  for (std::size_t u = 0; u < U; ++u) {
    W += units_w_[u];
    bool any = false;
    for (int a : unit_members_[units_[u]]) {
      if (dead_[a]) continue;
      const double ab = atom_bound(a);
      for (int j : atom_objs_[a]) {
        const Obj& ob = objs_[j];
        const int v = ob.vehicle;
        const double e = std::max(vready_[v] + reach(v, vloc_[v], j), ab) + ob.dur;
        if (e <= T + tol(T)) {
          flow_allowed_[u * NV + static_cast<std::size_t>(v)] = 1;
          any = true;
          lose[static_cast<std::size_t>(v)] =
              std::min(lose[static_cast<std::size_t>(v)], std::max(0.0, ob.dur + travel(v, vloc_[v], j) - units_w_[u]));
        }
      }
    }
    if (!any) return true;
  }
  // A unit inside an undecided `+` need not be flown, but may come first.
  for (std::size_t u = 0; u < opt_units_.size(); ++u)
    for (int a : unit_members_[opt_units_[u]]) {
      if (dead_[a]) continue;
      const double ab = atom_bound(a);
      for (int j : atom_objs_[a]) {
        const Obj& ob = objs_[j];
        const std::size_t v = static_cast<std::size_t>(ob.vehicle);
        if (std::max(vready_[v] + reach(ob.vehicle, vloc_[v], j), ab) + ob.dur <= T + tol(T))
          lose[v] = std::min(lose[v], std::max(0.0, ob.dur + travel(ob.vehicle, vloc_[v], j) - opt_units_w_[u]));
      }
    }
  if (!(W > 0)) return false;
  const double eps = 1e-12 * std::max(1.0, W);
  std::vector<double>& in = flow_in_;    // by unit: work routed so far
  std::vector<double>& out = flow_out_;  // by vehicle: time used so far
  in.assign(U, 0.0);
  out.assign(NV, 0.0);
  // Augmenting paths (BFS): s -> unit -> vehicle (-> unit back along flow -> vehicle)* -> t.
  std::vector<int>& prev = flow_prev_;  // nodes: units 0..U-1, vehicles U..U+V-1
  std::vector<int> queue;
  double total = 0;
  for (int iter = 0; iter < 4 * static_cast<int>(U * NV) + 8; ++iter) {
    prev.assign(U + NV, -2);
    queue.clear();
    for (std::size_t u = 0; u < U; ++u)
      if (units_w_[u] - in[u] > eps) {
        prev[u] = -1;
        queue.push_back(static_cast<int>(u));
      }
    int sink_from = -1;
    for (std::size_t qi = 0; qi < queue.size() && sink_from < 0; ++qi) {
      const int x = queue[qi];
      if (x < static_cast<int>(U)) {
        for (std::size_t v = 0; v < NV; ++v) {
          const int y = static_cast<int>(U + v);
          if (!flow_allowed_[static_cast<std::size_t>(x) * NV + v] || prev[y] != -2) continue;
          prev[y] = x;
          if (T - vready_[v] - lose[v] - out[v] > eps) {
            sink_from = y;
            break;
          }
          queue.push_back(y);
        }
      } else {
        const std::size_t v = static_cast<std::size_t>(x) - U;
        for (std::size_t u = 0; u < U; ++u)
          if (prev[u] == -2 && flow_[u * NV + v] > eps) {
            prev[u] = x;
            queue.push_back(static_cast<int>(u));
          }
      }
    }
    if (sink_from < 0) break;
    // Bottleneck along the path.
    const std::size_t vt = static_cast<std::size_t>(sink_from) - U;
    double d = T - vready_[vt] - lose[vt] - out[vt];
    int y = sink_from;
    while (prev[y] != -1) {
      const int x = prev[y];
      if (x >= static_cast<int>(U))  // backward: vehicle x -> unit y undoes flow y -> x
        d = std::min(d, flow_[static_cast<std::size_t>(y) * NV + (static_cast<std::size_t>(x) - U)]);
      y = x;
    }
    d = std::min(d, units_w_[static_cast<std::size_t>(y)] - in[static_cast<std::size_t>(y)]);
    in[static_cast<std::size_t>(y)] += d;
    out[vt] += d;
    y = sink_from;
    while (prev[y] != -1) {
      const int x = prev[y];
      if (x < static_cast<int>(U))
        flow_[static_cast<std::size_t>(x) * NV + (static_cast<std::size_t>(y) - U)] += d;
      else
        flow_[static_cast<std::size_t>(y) * NV + (static_cast<std::size_t>(x) - U)] -= d;
      y = x;
    }
    total += d;
    if (total >= W - eps) return false;
  }
  return total < W - 1e-6 * std::max(1.0, W);
}

}  // namespace spaplan::bnb::detail
