// The search state (place, collect, initial sets) and the moves of a node:
// single and joint (after `S`) children.
#include <fmt/format.h>

#include "engine.hpp"
#include "spaplan/schedule/structure.hpp"

namespace spaplan::bnb::detail {

// ------------------------------------------------------------------ state

void Engine::place(int j, double t) {
  const Obj& ob = objs_[j];
  const int a = ob.atom, v = ob.vehicle;
  const double e = t + ob.dur;
  set_i(placed_[a], 1);
  set_i(dead_[a], 1);
  set_i(aobj_[a], j);
  set_d(astart_[a], t);
  seq_[v][seqlen_[v]] = j;
  set_i(seqlen_[v], seqlen_[v] + 1);
  set_i(vloc_[v], ob.local);
  set_d(vready_[v], e);
  set_i(vcount_[v], vcount_[v] + 1);
  set_d(prefix_sum_, prefix_sum_ + t);
  for (const auto& [n, k] : alt_anc_[a]) {
    if (chosen_[n] >= 0) continue;
    set_i(chosen_[n], k);
    // The other branches are out of the plan for good (on this path).
    for (std::size_t i = 0; i < nodes_[n].kids.size(); ++i) {
      if (static_cast<int>(i) == k) continue;
      const Node& K = nodes_[nodes_[n].kids[i]];
      for (int q = K.lo; q < K.hi; ++q) set_i(dead_[term_atoms_[q]], 1);
    }
  }
  for (int n : serial_anc_[a])
    if (e > cur_end_[n]) set_d(cur_end_[n], e);
  // Completion propagates up: a serial node moves to its next kid (whose
  // start waits for the end of this one when the node waits), others count
  // finished kids. A `.` under assignment semantics that moves on lifts the
  // canonical floor (docs/algorithms.md).
  int x = atom_node_[a];
  set_i(done_[x], 1);
  while (nodes_[x].parent >= 0) {
    const int pn = nodes_[x].parent;
    const Node& P = nodes_[pn];
    if (P.serial) {
      const int k = active_[pn] + 1;
      set_i(active_[pn], k);
      if (P.waits) {
        set_d(prev_end_[pn], cur_end_[pn]);
        set_d(cur_end_[pn], -kInf);
      } else {
        floor_reset_ = true;
      }
      if (P.op == Op::Sync) set_i(jdone_[pn], 0);
      if (k < static_cast<int>(P.kids.size())) break;
    } else if (P.op != Op::Alt) {
      const int c = donecnt_[pn] + 1;
      set_i(donecnt_[pn], c);
      if (c < static_cast<int>(P.kids.size())) break;
    }
    set_i(done_[pn], 1);
    x = pn;
  }
}

// Enabled atoms (those not held back for a joint start) and pending blocks.
void Engine::collect(int n) {
  if (done_[n]) return;
  const Node& N = nodes_[n];
  switch (N.op) {
    case Op::Atom:
      if (!placed_[N.atom] && !pending_init(N.atom)) enabled_.push_back(N.atom);
      return;
    case Op::Alt:
      if (chosen_[n] >= 0) {
        collect(N.kids[chosen_[n]]);
      } else {
        for (int k : N.kids) collect(k);
      }
      return;
    default:
      if (N.serial) {
        const int k = active_[n];
        if (N.op == Op::Sync && k >= 1 && !jdone_[n]) pending_.push_back(n);
        collect(N.kids[k]);
      } else {
        for (int k : N.kids) collect(k);
      }
      return;
  }
}

// init(): the possible sets of initial atoms of node n under the current
// choices (Alt branches already taken are respected), each sorted. Which
// operands make up init() is the term-structure module's rule
// (schedule::structure::init_from); here it runs over the compiled nodes,
// where a `~` is a Par marked start_after.
void Engine::init_sets(int n, std::vector<std::vector<int>>& out) const {
  using schedule::structure::InitFrom;
  const Node& N = nodes_[n];
  switch (N.init_from()) {
    case InitFrom::Self:
      out.push_back({N.atom});
      return;
    case InitFrom::Branch:
      if (chosen_[n] >= 0) {
        init_sets(N.kids[chosen_[n]], out);
      } else {
        for (int k : N.kids) init_sets(k, out);
      }
      return;
    case InitFrom::All: {
      std::vector<std::vector<int>> acc{{}};
      for (int k : N.kids) {
        std::vector<std::vector<int>> kid;
        init_sets(k, kid);
        std::vector<std::vector<int>> next;
        for (const auto& x : acc)
          for (const auto& y : kid) {
            if (next.size() > kMaxJointMoves) break;
            std::vector<int> u;
            std::merge(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(u));
            next.push_back(std::move(u));
          }
        acc = std::move(next);
      }
      for (auto& s : acc) out.push_back(std::move(s));
      return;
    }
    case InitFrom::First:
      init_sets(N.kids[0], out);
      return;
  }
}

// ----------------------------------------------------------------- search

bool Engine::generate(int depth, bool canonical) {
  auto& kids = buf_[depth];
  kids.clear();
  pool_[depth].clear();
  enabled_.clear();
  pending_.clear();
  collect(root_);
  double sumc = 0, maxc = 0;
  for (int v = 0; v < V_; ++v) {
    sumc += completion(v);
    maxc = std::max(maxc, completion(v));
  }
  const double floor = canonical ? last_start_ - tol(last_start_) : -kInf;
  int order = 0;
  for (int a : enabled_) {
    const double ab = atom_bound(a);
    for (int j : atom_objs_[a]) {
      const Obj& ob = objs_[j];
      const int v = ob.vehicle;
      const double t = std::max(vready_[v] + travel(v, vloc_[v], j), ab);
      if (t < floor) continue;
      const double e = t + ob.dur;
      Child c;
      c.obj = j;
      c.start = t;
      c.key1 = minmax_ ? std::max(maxc, e) : sumc - completion(v) + e;
      c.key2 = e;
      c.order = order++;
      kids.push_back(c);
    }
  }
  for (int s : pending_) {
    gen_joint(s, depth, canonical, sumc, maxc);
    if (!error_.empty()) return false;
  }
  return true;
}

// Joint moves for the pending block of Sync node s: every init set, every
// vehicle/option per atom, and (when one vehicle flies several atoms of the
// set, possible only with zero durations and zero travel between them)
// every order of those atoms; the common start is the latest of the
// individual earliest starts.
void Engine::gen_joint(int s, int depth, bool canonical, double sumc, double maxc) {
  auto& kids = buf_[depth];
  auto& pool = pool_[depth];
  std::vector<std::vector<int>> sets;
  init_sets(nodes_[s].kids[active_[s]], sets);
  const double floor = canonical ? last_start_ - tol(last_start_) : -kInf;
  std::size_t made = 0;
  std::vector<int> pick, combo, perm_vehicles;
  for (const auto& set : sets) {
    const std::size_t k = set.size();
    pick.assign(k, 0);
    for (;;) {
      combo.clear();
      for (std::size_t i = 0; i < k; ++i) combo.push_back(atom_objs_[set[i]][pick[i]]);
      // Group by vehicle (stable: by vehicle, then objective id).
      std::sort(combo.begin(), combo.end(), [&](int x, int y) {
        return objs_[x].vehicle != objs_[y].vehicle ? objs_[x].vehicle < objs_[y].vehicle : x < y;
      });
      // Enumerate the orders within each vehicle group (odometer of
      // permutations, usually all groups have one objective).
      std::vector<std::pair<std::size_t, std::size_t>> groups;
      for (std::size_t i = 0; i < combo.size();) {
        std::size_t e = i;
        while (e < combo.size() && objs_[combo[e]].vehicle == objs_[combo[i]].vehicle) ++e;
        groups.push_back({i, e});
        i = e;
      }
      for (;;) {
        // Evaluate this order (counted: most combinations of a large block
        // put two objectives on one vehicle and are never made).
        if (++made > kMaxJointMoves) {
          error_ = fmt::format("the synchronized start after `S` at {}:{} has more than {} joint choices",
                               nodes_[s].term ? nodes_[s].term->loc.line : 1,
                               nodes_[s].term ? nodes_[s].term->loc.column : 1, kMaxJointMoves);
          return;
        }
        double T = -kInf;
        bool ok = true;
        double maxend = -kInf, newsum = sumc, newmax = maxc;
        for (const auto& [gb, ge] : groups) {
          const int v = objs_[combo[gb]].vehicle;
          T = std::max(T, vready_[v] + travel(v, vloc_[v], combo[gb]));
          for (std::size_t i = gb; i + 1 < ge && ok; ++i) {
            // Same vehicle, same instant: only with no time in between.
            if (objs_[combo[i]].dur + travel(v, objs_[combo[i]].local, combo[i + 1]) > 0) ok = false;
          }
          if (!ok && dead_end_.empty()) {
            // Keep the conflicting partial plan: its timing explains why.
            dead_assign_.sequences.assign(V_, {});
            for (int u = 0; u < V_; ++u)
              for (int q = 0; q < seqlen_[u]; ++q)
                dead_assign_.sequences[u].push_back({objs_[seq_[u][q]].atom, objs_[seq_[u][q]].option});
            for (int j : combo) dead_assign_.sequences[objs_[j].vehicle].push_back({objs_[j].atom, objs_[j].option});
            dead_end_ = fmt::format(
                "no timing exists: {} (atom {}) and {} (atom {}) must start at the same instant (`S` at {}:{}) but "
                "are both flown by {}",
                p_.atoms[objs_[combo[gb]].atom].text, objs_[combo[gb]].atom, p_.atoms[objs_[combo[gb + 1]].atom].text,
                objs_[combo[gb + 1]].atom, nodes_[s].term ? nodes_[s].term->loc.line : 1,
                nodes_[s].term ? nodes_[s].term->loc.column : 1, m_.vehicle(v).id);
          }
          if (!ok) break;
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
      // Next combination of vehicle/option choices.
      std::size_t i = 0;
      for (; i < k; ++i) {
        if (++pick[i] < static_cast<int>(atom_objs_[set[i]].size())) break;
        pick[i] = 0;
      }
      if (i == k) break;
    }
  }
}

void Engine::apply(const Child& c, int depth) {
  apply_move(c, pool_[depth].data() + c.first);
  pending_lb_ = c.lb;
}

void Engine::apply_move(const Child& c, const int* joint) {
  floor_reset_ = false;
  if (c.obj >= 0) {
    place(c.obj, c.start);
  } else {
    set_i(jdone_[c.sync], 1);
    for (int i = 0; i < c.count; ++i) place(joint[i], c.start);
  }
  // After a move that completes a part of a `.` (assignment semantics) the
  // next move may start earlier (docs/algorithms.md, "Canonical traces").
  set_d(last_start_, floor_reset_ ? -kInf : c.start);
}

}  // namespace spaplan::bnb::detail
