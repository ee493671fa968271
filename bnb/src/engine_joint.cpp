// Joint starts after `S`: the objectives that start a synchronized block,
// all at one common instant. A block with few joint choices is offered as
// whole moves (gen_joint() in engine_moves.cpp); a wider one is branched
// lazily, one objective per level (gen_slot()), so that no block is too wide
// to search. docs/algorithms.md ("Joint starts after S") has the argument
// why both are exact.
#include <fmt/format.h>

#include "engine.hpp"

namespace spaplan::bnb::detail {

using schedule::structure::InitFrom;

// The number of joint choices of node n's init (init sets times a
// vehicle/option per atom; an atom nobody can fly counts 1 so that the
// count also bounds the number of init sets).
double Engine::joint_count(int n) const {
  const Node& N = nodes_[n];
  switch (N.init_from()) {
    case InitFrom::Self: return std::max<double>(1.0, static_cast<double>(atom_objs_[N.atom].size()));
    case InitFrom::Branch: {
      if (chosen_[n] >= 0) return joint_count(N.kids[chosen_[n]]);
      double c = 0;
      for (int k : N.kids) c += joint_count(k);
      return c;
    }
    case InitFrom::All: {
      double c = 1;
      for (int k : N.kids) c = std::min(1e300, c * joint_count(k));
      return c;
    }
    case InitFrom::First: return joint_count(N.kids[0]);
  }
  return 1.0;
}

// The canonical order of the picks: init() walked depth first (the order
// init_sets() builds its sets in), each atom one slot, an undecided `+`
// one slot whose pick is an atom of one of its branches. Returns the next
// slot under n (an atom node or an undecided Alt), or -1 when every atom of
// the init is held; `extra` (an atom, or -1) counts as held with its
// branches taken.
int Engine::next_slot(int n, int extra) const {
  const Node& N = nodes_[n];
  switch (N.init_from()) {
    case InitFrom::Self: return held_[N.atom] || N.atom == extra ? -1 : n;
    case InitFrom::Branch:
      if (chosen_[n] >= 0) return next_slot(N.kids[chosen_[n]], extra);
      if (extra >= 0)
        for (const auto& [an, k] : alt_anc_[extra])
          if (an == n) return next_slot(N.kids[k], extra);
      return n;
    case InitFrom::All:
      for (int k : N.kids)
        if (const int r = next_slot(k, extra); r >= 0) return r;
      return -1;
    case InitFrom::First: return next_slot(N.kids[0], extra);
  }
  return -1;
}

// The atoms that may fill slot n: the first atom of the walk in each
// branch (nothing under an undecided `+` is held or chosen yet).
void Engine::slot_atoms(int n, std::vector<int>& out) const {
  const Node& N = nodes_[n];
  switch (N.init_from()) {
    case InitFrom::Self: out.push_back(N.atom); return;
    case InitFrom::Branch:
      if (chosen_[n] >= 0) {
        slot_atoms(N.kids[chosen_[n]], out);
      } else {
        for (int k : N.kids) slot_atoms(k, out);
      }
      return;
    case InitFrom::All:
    case InitFrom::First: slot_atoms(N.kids[0], out); return;
  }
}

// The least number of atoms still to pick under n (as next_slot() counts
// `extra`) that have positive duration on every vehicle: each needs a
// vehicle of its own, which holds no other such pick (two objectives of one
// vehicle start at one instant only with no time between them).
int Engine::joint_need(int n, int extra) const {
  const Node& N = nodes_[n];
  switch (N.init_from()) {
    case InitFrom::Self: return held_[N.atom] || N.atom == extra ? 0 : (min_dur_[N.atom] > 0 ? 1 : 0);
    case InitFrom::Branch: {
      if (chosen_[n] >= 0) return joint_need(N.kids[chosen_[n]], extra);
      if (extra >= 0)
        for (const auto& [an, k] : alt_anc_[extra])
          if (an == n) return joint_need(N.kids[k], extra);
      int b = std::numeric_limits<int>::max();
      for (int k : N.kids) b = std::min(b, joint_need(k, extra));
      return b;
    }
    case InitFrom::All: {
      int c = 0;
      for (int k : N.kids) c += joint_need(k, extra);
      return c;
    }
    case InitFrom::First: return joint_need(N.kids[0], extra);
  }
  return 0;
}

// The latest start any atom still to pick under n could force: over its
// objectives, the later of its arrival and its atom bound (-inf if none).
// The common start is at most this or the held picks' (jtmax_).
double Engine::joint_reach(int n) const {
  const Node& N = nodes_[n];
  switch (N.init_from()) {
    case InitFrom::Self: {
      if (held_[N.atom]) return -kInf;
      double r = -kInf;
      const double ab = atom_bound(N.atom);
      for (int j : atom_objs_[N.atom]) r = std::max(r, std::max(arrival(j), ab));
      return r;
    }
    case InitFrom::Branch: {
      if (chosen_[n] >= 0) return joint_reach(N.kids[chosen_[n]]);
      double r = -kInf;
      for (int k : N.kids) r = std::max(r, joint_reach(k));
      return r;
    }
    case InitFrom::All: {
      double r = -kInf;
      for (int k : N.kids) r = std::max(r, joint_reach(k));
      return r;
    }
    case InitFrom::First: return joint_reach(N.kids[0]);
  }
  return -kInf;
}

// A lower bound on the common start of the joint in progress: each vehicle
// starts its first pick after its arrival there (with several picks on one
// vehicle, the least of their arrivals), every pick after its atom bound.
double Engine::joint_start() const {
  double t = jta_;
  for (int v = 0; v < V_; ++v)
    if (jvn_[v] > 0) t = std::max(t, jvt_[v]);
  return t;
}

// The children of a node whose next step is a pick of the joint start of
// Sync node s (the first pick, when no joint is in progress): each
// objective of each atom that may fill the next slot. A pick that fills
// the last slot completes the joint (add_joint()); the others hold their
// objective, keyed by the cost that they imply at the least common start.
// Cut only when no completion exists: a second objective of positive
// duration on one vehicle; more such atoms left than vehicles free for
// them; a common start that cannot reach the canonical floor.
void Engine::gen_slot(int s, int depth, double floor, double sumc, double maxc) {
  auto& kids = buf_[depth];
  const int root = nodes_[s].kids[active_[s]];
  const int slot = next_slot(root, -1);
  if (slot < 0) return;
  slot_cands_.clear();
  slot_atoms(slot, slot_cands_);
  int nfree = 0;
  for (int v = 0; v < V_; ++v) nfree += jvpos_[v] == 0 ? 1 : 0;
  if (const int need = joint_need(root, -1); need > nfree) {
    note_width(s, need, nfree);
    return;
  }
  const double reach = floor > -kInf ? std::max(jtmax_, joint_reach(root)) : kInf;
  if (reach < floor) return;
  const double T0 = joint_start();
  for (std::size_t ci = 0; ci < slot_cands_.size(); ++ci) {
    const int a = slot_cands_[ci];
    const double ab = atom_bound(a);
    const bool last = next_slot(root, a) < 0;
    const int need = last ? 0 : joint_need(root, a);
    for (int j : atom_objs_[a]) {
      const Obj& ob = objs_[j];
      const int v = ob.vehicle;
      const bool pos = ob.dur > 0;
      if (pos && jvpos_[v] > 0) {
        int x = -1;
        for (int i = jbase_; i < jcount_ && x < 0; ++i)
          if (objs_[jpick_[i]].vehicle == v && objs_[jpick_[i]].dur > 0) x = jpick_[i];
        combo_.assign(jpick_.begin() + jbase_, jpick_.begin() + jcount_);
        combo_.push_back(j);
        note_conflict(s, combo_, x, j);
        continue;
      }
      if (last) {
        combo_.assign(jpick_.begin() + jbase_, jpick_.begin() + jcount_);
        combo_.push_back(j);
        add_joint(s, combo_, depth, floor, sumc, maxc);
        continue;
      }
      if (need > nfree - (pos ? 1 : 0)) continue;
      const double arr = arrival(j);
      double T = std::max({T0, ab, arr});
      if (jvn_[v] > 0 && arr < jvt_[v]) {
        // v's least arrival drops: recompute without the old one.
        T = std::max({jta_, ab, arr});
        for (int u = 0; u < V_; ++u)
          if (u != v && jvn_[u] > 0) T = std::max(T, jvt_[u]);
      }
      const bool fresh = jvn_[v] == 0;
      const double nveh = jveh_ + (fresh ? 1 : 0);
      const double maxdur = std::max(jmaxdur_, (fresh ? 0.0 : jvdur_[v]) + ob.dur);
      const double sumcomp = jsumcomp_ + (fresh ? completion(v) : 0.0);
      Child c;
      c.obj = j;
      c.sync = s;
      c.start = T;
      c.key1 = minmax_ ? std::max(maxc, T + maxdur) : sumc + nveh * T + jsumdur_ + ob.dur - sumcomp;
      c.key2 = T + maxdur;
      c.order = static_cast<int>(kids.size());
      kids.push_back(c);
    }
  }
}

// One choice of objectives for a joint start (combo, sorted here): every
// order of the objectives that share a vehicle (possible only with zero
// durations and zero travel between them), each with its common start,
// the latest of the individual earliest starts.
void Engine::add_joint(int s, std::vector<int>& combo, int depth, double floor, double sumc, double maxc) {
  auto& kids = buf_[depth];
  auto& pool = pool_[depth];
  // Group by vehicle (stable: by vehicle, then objective id).
  std::sort(combo.begin(), combo.end(), [&](int x, int y) {
    return objs_[x].vehicle != objs_[y].vehicle ? objs_[x].vehicle < objs_[y].vehicle : x < y;
  });
  std::vector<std::pair<std::size_t, std::size_t>> groups;
  for (std::size_t i = 0; i < combo.size();) {
    std::size_t e = i;
    while (e < combo.size() && objs_[combo[e]].vehicle == objs_[combo[i]].vehicle) ++e;
    groups.push_back({i, e});
    i = e;
  }
  // Enumerate the orders within each vehicle group (odometer of
  // permutations, usually all groups have one objective).
  std::size_t tried = 0;
  for (;;) {
    if (++tried > kMaxOrders) {
      // Cut the other orders: the node's bound covers them, and the result
      // claims no optimum or infeasibility below it (run()).
      ++cut_orders_;
      trunc_lb_ = std::min(trunc_lb_, node_bound());
      return;
    }
    double T = -kInf;
    bool ok = true;
    double maxend = -kInf, newsum = sumc, newmax = maxc;
    for (const auto& [gb, ge] : groups) {
      const int v = objs_[combo[gb]].vehicle;
      T = std::max(T, arrival(combo[gb]));
      for (std::size_t i = gb; i + 1 < ge && ok; ++i) {
        // Same vehicle, same instant: only with no time in between.
        if (objs_[combo[i]].dur + travel(v, objs_[combo[i]].local, combo[i + 1]) > 0) ok = false;
      }
      if (!ok) {
        note_conflict(s, combo, combo[gb], combo[gb + 1]);
        break;
      }
    }
    if (ok) {
      for (int j : combo) T = std::max(T, atom_bound(objs_[j].atom));
      for (const auto& [gb, ge] : groups) {
        const int v = objs_[combo[gb]].vehicle;
        double e = T;
        for (std::size_t i = gb; i < ge; ++i) e += objs_[combo[i]].dur;
        maxend = std::max(maxend, e);
        newsum += e - completion(v);
        newmax = std::max(newmax, e);
      }
      if (T >= floor) {
        Child c;
        c.sync = s;
        c.first = static_cast<int>(pool.size());
        c.count = static_cast<int>(combo.size());
        pool.insert(pool.end(), combo.begin(), combo.end());
        c.start = T;
        c.key1 = minmax_ ? newmax : newsum;
        c.key2 = maxend;
        c.order = static_cast<int>(kids.size());
        kids.push_back(c);
      }
    }
    // Next order: advance the first group that has one.
    bool more = false;
    for (const auto& [gb, ge] : groups) {
      if (ge - gb < 2) continue;
      auto b = combo.begin() + static_cast<std::ptrdiff_t>(gb), e = combo.begin() + static_cast<std::ptrdiff_t>(ge);
      if (std::next_permutation(b, e)) {
        more = true;
        break;
      }
    }
    if (!more) break;
  }
}

// The first conflicting partial plan (x and y, both in combo, on one
// vehicle at one instant) is kept: its timing explains a dead end.
void Engine::note_conflict(int s, const std::vector<int>& combo, int x, int y) {
  if (!dead_end_.empty()) return;
  dead_assign_.sequences.assign(V_, {});
  for (int u = 0; u < V_; ++u)
    for (int q = 0; q < seqlen_[u]; ++q)
      dead_assign_.sequences[u].push_back({objs_[seq_[u][q]].atom, objs_[seq_[u][q]].option});
  for (int j : combo) dead_assign_.sequences[objs_[j].vehicle].push_back({objs_[j].atom, objs_[j].option});
  dead_end_ = fmt::format(
      "no timing exists: {} (atom {}) and {} (atom {}) must start at the same instant (`S` at {}:{}) but "
      "are both flown by {}",
      p_.atoms[objs_[x].atom].text, objs_[x].atom, p_.atoms[objs_[y].atom].text, objs_[y].atom,
      nodes_[s].term ? nodes_[s].term->loc.line : 1, nodes_[s].term ? nodes_[s].term->loc.column : 1,
      m_.vehicle(objs_[x].vehicle).id);
}

void Engine::note_width(int s, int need, int nfree) {
  if (!dead_end_.empty()) return;
  dead_assign_.sequences.assign(V_, {});
  for (int u = 0; u < V_; ++u)
    for (int q = 0; q < seqlen_[u]; ++q)
      dead_assign_.sequences[u].push_back({objs_[seq_[u][q]].atom, objs_[seq_[u][q]].option});
  dead_end_ = fmt::format(
      "no timing exists: the synchronized start after `S` at {}:{} needs {} objectives of positive duration "
      "at one instant, but only {} vehicles are free for them",
      nodes_[s].term ? nodes_[s].term->loc.line : 1, nodes_[s].term ? nodes_[s].term->loc.column : 1, need, nfree);
}

// Holds objective j for the joint start of Sync node s: its atom and the
// branches above it are decided, nothing is placed (the start is not known
// until the last pick).
void Engine::hold(int s, int j) {
  const Obj& ob = objs_[j];
  const int a = ob.atom, v = ob.vehicle;
  if (jsync_ < 0) set_i(jsync_, s);
  jpick_[jcount_] = j;
  set_i(jcount_, jcount_ + 1);
  set_i(held_[a], 1);
  choose_alts(a);
  const double arr = arrival(j), ab = atom_bound(a);
  if (jvn_[v] == 0) {
    set_i(jveh_, jveh_ + 1);
    set_d(jsumcomp_, jsumcomp_ + completion(v));
    set_d(jvt_[v], arr);
    set_d(jvdur_[v], ob.dur);
  } else {
    set_d(jvt_[v], std::min(jvt_[v], arr));
    set_d(jvdur_[v], jvdur_[v] + ob.dur);
  }
  set_i(jvn_[v], jvn_[v] + 1);
  if (ob.dur > 0) set_i(jvpos_[v], jvpos_[v] + 1);
  set_d(jsumdur_, jsumdur_ + ob.dur);
  set_d(jmaxdur_, std::max(jmaxdur_, jvdur_[v]));
  set_d(jta_, std::max(jta_, ab));
  set_d(jtmax_, std::max(jtmax_, std::max(arr, ab)));
}

// The joint is complete (its objectives are placed next): back to no joint
// in progress. held_ stays set on the atoms, which are placed; the next
// joint's picks go after this one's in jpick_ (entries are written without
// the trail, so none that a state above still reads is overwritten).
void Engine::end_joint() {
  for (int i = jbase_; i < jcount_; ++i) {
    const int v = objs_[jpick_[i]].vehicle;
    if (jvn_[v] == 0) continue;
    set_i(jvn_[v], 0);
    set_i(jvpos_[v], 0);
    set_d(jvdur_[v], 0.0);
  }
  // jpick_ below jcount_ stays as it is: the states above still hold it.
  set_i(jbase_, jcount_);
  set_i(jsync_, -1);
  set_i(jveh_, 0);
  set_d(jsumdur_, 0.0);
  set_d(jsumcomp_, 0.0);
  set_d(jmaxdur_, 0.0);
  set_d(jta_, -kInf);
  set_d(jtmax_, -kInf);
}

// The bound of the current node. In the middle of a joint start, every
// completion places the held picks at a common start T >= joint_start():
// placing them at joint_start() instead is a relaxation (the same later
// schedule fits, with nothing later), so its bound holds; not where one
// vehicle holds several picks (their order, so its place, is open), where
// the state without the picks is bounded. Minmax: a vehicle ends no
// earlier than T plus its picks.
double Engine::node_bound() {
  if (done_[root_]) return plain_lb_ = leaf_cost();
  if (jsync_ < 0) return bound();
  const double T = joint_start();
  bool single = true;
  for (int v = 0; v < V_ && single; ++v) single = jvn_[v] <= 1;
  double lb;
  if (single) {
    const Mark mk = mark();
    const bool reset = floor_reset_;
    for (int i = jbase_; i < jcount_; ++i) place(jpick_[i], T);
    lb = bound();
    undo(mk);
    floor_reset_ = reset;
  } else {
    lb = bound();
  }
  if (minmax_) {
    lb = std::max(lb, T + jmaxdur_);
    plain_lb_ = std::max(plain_lb_, T + jmaxdur_);
  }
  return lb;
}

}  // namespace spaplan::bnb::detail
