// Setup: the term compiled into flat nodes, the objectives, travel and reach
// tables, predecessor lists and MST units.
#include <fmt/format.h>

#include "engine.hpp"

namespace spaplan::bnb::detail {

// ------------------------------------------------------------------ setup

int Engine::build(const Term& t, int parent, int index, std::string& err) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  // `~` and windows are timing constraints checked exactly at the leaves
  // (see leaf()); for the search itself `~` relaxes to `||`, which admits
  // every trace of `~` and more, so the bounds stay lower bounds.
  nodes_[id].op = t.op == Op::StartAfter ? Op::Par : t.op;
  nodes_[id].start_after = t.op == Op::StartAfter;
  nodes_[id].parent = parent;
  nodes_[id].index = index;
  nodes_[id].term = &t;
  nodes_[id].lo = static_cast<int>(term_atoms_.size());
  if (t.op == Op::Atom) {
    if (t.atom < 0 || t.atom >= A_ || atom_node_[t.atom] >= 0) {
      err = fmt::format("spec:{}:{}: atom index {} is out of range or repeated", t.loc.line, t.loc.column, t.atom);
      return id;
    }
    nodes_[id].atom = t.atom;
    atom_node_[t.atom] = id;
    term_atoms_.push_back(t.atom);
  } else {
    if (t.kids.empty()) {
      err = fmt::format("spec:{}:{}: an operator without operands", t.loc.line, t.loc.column);
      return id;
    }
    for (std::size_t i = 0; i < t.kids.size() && err.empty(); ++i) {
      int k = build(t.kids[i], id, static_cast<int>(i), err);
      nodes_[id].kids.push_back(k);
    }
    if (t.op == Op::Sync) {
      nodes_[id].delays = t.delays;
      nodes_[id].delays.resize(t.kids.size() > 0 ? t.kids.size() - 1 : 0, 0.0);
      for (double d : nodes_[id].delays)
        if (!std::isfinite(d) || d < 0) err = fmt::format("spec:{}:{}: bad S delay", t.loc.line, t.loc.column);
    }
    bool all_atoms = t.op == Op::Alt;
    for (const Term& k : t.kids) all_atoms = all_atoms && k.op == Op::Atom;
    nodes_[id].atom_alt = all_atoms;
  }
  nodes_[id].serial = schedule::structure::has_gaps(t.op);
  nodes_[id].waits = nodes_[id].serial && !(t.op == Op::Seq && assignment_);
  nodes_[id].hi = static_cast<int>(term_atoms_.size());
  return id;
}

bool Engine::compile(std::string& err) {
  A_ = p_.atom_count();
  V_ = p_.m().vehicle_count();
  assignment_ = p_.dot == mission::DotSemantics::Assignment;
  minmax_ = p_.cost == mission::CostKind::Minmax;
  atom_node_.assign(A_, -1);
  if (V_ <= 0) {
    err = "the scenario has no vehicles";
    return false;
  }
  if (o_.synchronized_start) {
    // A virtual `S` whose left side has finished: kid 0 is an empty, done
    // placeholder and the term is the pending block kid 1.
    nodes_.emplace_back();
    nodes_[0].op = Op::Sync;
    nodes_[0].serial = true;
    nodes_[0].waits = true;
    nodes_[0].delays = {0.0};
    nodes_.emplace_back();
    nodes_[1].op = Op::Par;
    nodes_[1].parent = 0;
    int r = build(p_.term, 0, 1, err);
    nodes_[0].kids = {1, r};
    nodes_[0].hi = static_cast<int>(term_atoms_.size());
    root_ = 0;
  } else {
    root_ = build(p_.term, -1, 0, err);
  }
  if (!err.empty()) return false;
  if (term_atoms_.empty()) {
    err = "the spec has no objectives";
    return false;
  }
  if (o_.release) {
    if (!std::isfinite(*o_.release)) {
      err = "the release time must be finite";
      return false;
    }
    release_ = *o_.release;
  }
  atom_tables();
  if (!objectives(err)) return false;
  std::size_t pairs = 0;
  for (const auto& vo : veh_objs_) pairs += vo.size() * vo.size();
  setup_polls_ = pairs > (std::size_t{1} << 20);
  if (setup_halted()) return false;
  travel_tables();
  if (setup_halted()) return false;
  reach_tables();
  if (setup_halted()) return false;
  chain_tables();
  if (setup_halted()) return false;
  mst_units();
  return !setup_halted();
}

bool Engine::bound_tables() {
  if (o_.first_incumbent_only) return true;
  predecessor_lists();
  if (setup_halted()) return false;
  mst_weights();
  if (setup_halted()) return false;
  set_poll_interval();
  return true;
}

void Engine::atom_tables() {
  bound_anc_.assign(A_, {});
  serial_anc_.assign(A_, {});
  alt_anc_.assign(A_, {});
  path_.assign(A_, {});
  init_sync_.assign(A_, -1);
  init_kid_.assign(A_, -1);
  atom_pos_.assign(A_, -1);
  for (std::size_t i = 0; i < term_atoms_.size(); ++i) atom_pos_[term_atoms_[i]] = static_cast<int>(i);
  for (int a : term_atoms_) {
    bool init_open = true;  // still on an init path (only kid 0 of Seq/Sync so far)
    for (int x = atom_node_[a]; nodes_[x].parent >= 0; x = nodes_[x].parent) {
      const int pn = nodes_[x].parent;
      const Node& P = nodes_[pn];
      const int k = nodes_[x].index;
      path_[a].push_back({pn, k});
      if (P.waits) {
        serial_anc_[a].push_back(pn);
        if (k >= 1) bound_anc_[a].push_back({pn, P.op == Op::Sync ? P.delays[k - 1] : 0.0});
      }
      if (P.op == Op::Alt) alt_anc_[a].push_back({pn, k});
      if (init_open && P.init_from() == schedule::structure::InitFrom::First && k >= 1) {
        if (P.op == Op::Sync) {
          init_sync_[a] = pn;
          init_kid_[a] = k;
        }
        init_open = false;
      }
    }
    std::reverse(path_[a].begin(), path_[a].end());
  }
  for (int n = 0; n < static_cast<int>(nodes_.size()); ++n)
    if (nodes_[n].waits) serial_nodes_.push_back(n);
}

bool Engine::objectives(std::string& err) {
  atom_objs_.assign(A_, {});
  veh_objs_.assign(V_, {});
  start_pos_.resize(V_);
  start_ready_.resize(V_);
  has_flown_.assign(V_, 0);
  if (!o_.starts.empty() && static_cast<int>(o_.starts.size()) != V_) {
    err = fmt::format("{} vehicle start states given for {} vehicles", o_.starts.size(), V_);
    return false;
  }
  for (int v = 0; v < V_; ++v) {
    if (o_.starts.empty()) {
      start_pos_[v] = m_.vehicle(v).position;
      start_ready_[v] = m_.vehicle(v).start_time;
    } else {
      start_pos_[v] = o_.starts[v].position;
      start_ready_[v] = o_.starts[v].ready;
      has_flown_[v] = o_.starts[v].has_flown ? 1 : 0;
      if (!std::isfinite(start_ready_[v]) || !std::isfinite(start_pos_[v].x) || !std::isfinite(start_pos_[v].y)) {
        err = "vehicle start states must be finite";
        return false;
      }
    }
  }
  for (int v = 0; v < V_; ++v)
    if (!has_flown_[v]) neg_ready_ += std::min(0.0, start_ready_[v]);
  min_dur_.assign(A_, kInf);
  vmask_.assign(A_, 0);
  for (int a : term_atoms_) {
    const auto& info = p_.atoms[a];
    if (info.task < 0 || info.task >= m_.task_count()) {
      err = fmt::format("atom {} has no task", a);
      return false;
    }
    for (int v : info.vehicles) {
      if (v < 0 || v >= V_) continue;
      const auto& opts = m_.options(info.task, v);
      for (std::size_t o = 0; o < opts.size(); ++o) {
        Obj ob;
        ob.atom = a;
        ob.vehicle = v;
        ob.option = static_cast<int>(o);
        ob.local = static_cast<int>(veh_objs_[v].size());
        ob.dur = opts[o].duration;
        ob.entry = opts[o].entry;
        ob.exit = opts[o].exit;
        if (!std::isfinite(ob.dur) || ob.dur < 0) {
          err = fmt::format("objective {} has a bad duration", info.text);
          return false;
        }
        int id = static_cast<int>(objs_.size());
        objs_.push_back(ob);
        atom_objs_[a].push_back(id);
        veh_objs_[v].push_back(id);
        min_dur_[a] = std::min(min_dur_[a], ob.dur);
      }
    }
    if (atom_objs_[a].empty()) {
      err = fmt::format("no vehicle can fly objective {} (atom {})", info.text, a);
      return false;
    }
    for (int j : atom_objs_[a])
      if (V_ <= 64) vmask_[a] |= std::uint64_t{1} << objs_[j].vehicle;
  }
  for (int v = 0; v < V_; ++v)
    if (veh_objs_[v].size() >= 65535) err = "too many objectives for one vehicle";
  if (err.empty()) fixed_arc_table();
  return err.empty();
}

void Engine::fixed_arc_table() {
  arc_fixed_.assign(V_, {});
  if (!o_.fixed_arc) return;
  for (int v = 0; v < V_; ++v) {
    const std::size_t n = veh_objs_[v].size();
    std::vector<char> f((n + 1) * n, 0);
    bool any = false;
    for (std::size_t i = 0; i <= n; ++i) {
      const Obj* from = i == 0 ? nullptr : &objs_[veh_objs_[v][i - 1]];
      for (std::size_t t = 0; t < n; ++t) {
        const Obj& to = objs_[veh_objs_[v][t]];
        if (o_.fixed_arc(v, from ? from->atom : -1, from ? from->option : 0, to.atom, to.option)) {
          f[i * n + t] = 1;
          any = true;
        }
      }
    }
    if (any) arc_fixed_[v] = std::move(f);
  }
}

void Engine::travel_tables() {
  table_.assign(V_, {});
  std::size_t total = 0;
  for (int v = 0; v < V_; ++v) total += (veh_objs_[v].size() + 1) * veh_objs_[v].size();
  if (total > kMaxTable) return;  // computed on the fly instead
  for (int v = 0; v < V_; ++v) {
    if (setup_halted()) return;
    const std::size_t n = veh_objs_[v].size();
    table_[v].resize((n + 1) * n);
    for (std::size_t f = 0; f <= n; ++f) {
      mission::Point from = f == 0 ? start_pos_[v] : objs_[veh_objs_[v][f - 1]].exit;
      for (std::size_t t = 0; t < n; ++t) table_[v][f * n + t] = m_.travel_time(v, from, objs_[veh_objs_[v][t]].entry);
    }
  }
}

void Engine::reach_tables() {
  // Entries are never departure points, so this is the metric travel even
  // under the dubins model.
  for (const Obj& ob : objs_)
    if (ob.dur < m_.travel_time(ob.vehicle, ob.entry, ob.exit) * (1 - 1e-12)) shortcut_ = true;
  // A Dubins leg from a heading to a heading can be longer than flying
  // through a headingless point on the way (issue 10).
  metric_ = m_.travel_model() != mission::TravelModel::Dubins;
  reach_.assign(V_, {});
  if (!shortcut_ && metric_) return;
  for (int v = 0; v < V_; ++v) {
    const std::size_t n = veh_objs_[v].size();
    if (n > 60) continue;  // reach() falls back to the metric travel, or 0
    // Points: 0 the start, 1..n exits, n+1..2n entries; Floyd-Warshall.
    const std::size_t P = 2 * n + 1;
    auto pt = [&](std::size_t i) {
      return i == 0 ? start_pos_[v] : i <= n ? objs_[veh_objs_[v][i - 1]].exit : objs_[veh_objs_[v][i - n - 1]].entry;
    };
    std::vector<double> d(P * P);
    for (std::size_t i = 0; i < P; ++i)
      for (std::size_t j = 0; j < P; ++j) d[i * P + j] = m_.travel_time(v, pt(i), pt(j));
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t en = n + 1 + j, ex = 1 + j;
      d[en * P + ex] = std::min(d[en * P + ex], objs_[veh_objs_[v][j]].dur);
    }
    for (std::size_t k = 0; k < P; ++k)
      for (std::size_t i = 0; i < P; ++i)
        for (std::size_t j = 0; j < P; ++j) d[i * P + j] = std::min(d[i * P + j], d[i * P + k] + d[k * P + j]);
    reach_[v].resize((n + 1) * n);
    for (std::size_t f = 0; f <= n; ++f)
      for (std::size_t t = 0; t < n; ++t) reach_[v][f * n + t] = d[f * P + (n + 1 + t)];
  }
}

// Whether b may be flown right before a by one vehicle in some plan: not when
// they sit in different branches of one `+`, nor when b comes after a in the
// term's order (a later kid of a `.` or `S`: under either meaning of `.` a
// vehicle flies them in that order).
bool Engine::can_precede(int b, int a) const {
  if (a == b) return false;
  const auto& pa = path_[a];
  const auto& pb = path_[b];
  std::size_t i = 0;
  while (i < pa.size() && i < pb.size() && pa[i] == pb[i]) ++i;
  // pa[i], pb[i] share the node and differ in the kid index.
  if (i >= pa.size() || i >= pb.size()) return true;
  const Node& c = nodes_[pa[i].first];
  const int ka = pa[i].second, kb = pb[i].second;
  if (c.op == Op::Alt) return false;
  if (c.serial && kb > ka) return false;
  return true;
}

void Engine::predecessor_lists() {
  std::size_t total = 0;
  for (int v = 0; v < V_; ++v) total += veh_objs_[v].size() * veh_objs_[v].size();
  if (total > kMaxPredTable) {
    // Too large for sorted lists: a static cheapest incoming leg (from any
    // other objective of the vehicle, whether still possible or not) keeps
    // the bound linear in the number of objectives.
    static_in_.assign(objs_.size(), kInf);
    for (int v = 0; v < V_; ++v) {
      const auto& vo = veh_objs_[v];
      for (std::size_t q = 0; q < vo.size(); ++q)
        for (int j : vo)
          if (objs_[vo[q]].atom != objs_[j].atom) static_in_[j] = std::min(static_in_[j], travel(v, static_cast<int>(q), j));
    }
    return;
  }
  // Straight into preds_, objective by objective (each list sorted in
  // place): no list per objective to allocate and copy.
  pred_off_.assign(objs_.size() + 1, 0);
  preds_.clear();
  preds_.reserve(total);
  for (std::size_t j = 0; j < objs_.size(); ++j) {
    if ((j & 63) == 0 && setup_halted()) {
      pred_off_.clear();  // the bound goes on without them
      preds_.clear();
      return;
    }
    const int v = objs_[j].vehicle;
    const auto& vo = veh_objs_[v];
    const std::size_t begin = preds_.size();
    for (std::size_t q = 0; q < vo.size(); ++q)
      if (can_precede(objs_[vo[q]].atom, objs_[j].atom))
        preds_.push_back({travel(v, static_cast<int>(q), static_cast<int>(j)), static_cast<int>(q)});
    std::sort(preds_.begin() + static_cast<std::ptrdiff_t>(begin), preds_.end());
    pred_off_[j + 1] = preds_.size();
  }
}

void Engine::mst_units() {
  unit_of_atom_.assign(A_, -1);
  unit_of_node_.assign(nodes_.size(), -1);
  for (int a : term_atoms_) {
    int n = atom_node_[a];
    int pn = nodes_[n].parent;
    if (pn >= 0 && nodes_[pn].atom_alt) {
      if (unit_of_node_[pn] < 0) {
        unit_of_node_[pn] = static_cast<int>(unit_members_.size());
        unit_members_.push_back({});
      }
      unit_members_[unit_of_node_[pn]].push_back(a);
      unit_of_atom_[a] = unit_of_node_[pn];
    } else {
      unit_of_atom_[a] = static_cast<int>(unit_members_.size());
      unit_members_.push_back({a});
    }
  }
}

void Engine::mst_weights() {
  const std::size_t U = unit_members_.size();
  if (U > kMaxUnits || o_.first_incumbent_only) return;
  unit_dur_.assign(U, kInf);
  for (std::size_t u = 0; u < U; ++u)
    for (int a : unit_members_[u]) unit_dur_[u] = std::min(unit_dur_[u], min_dur_[a]);
  // Symmetric weights: a path edge between two units, either direction, on
  // any vehicle that may fly both, costs at least this.
  unit_w_.assign(U * U, kInf);
  for (std::size_t u = 0; u < U; ++u) {
    if (setup_halted()) return;
    for (std::size_t w = u + 1; w < U; ++w) {
      double best = kInf;
      for (int a : unit_members_[u])
        for (int b : unit_members_[w])
          for (int ja : atom_objs_[a])
            for (int jb : atom_objs_[b]) {
              if (objs_[ja].vehicle != objs_[jb].vehicle) continue;
              int v = objs_[ja].vehicle;
              best = std::min(best, travel(v, objs_[ja].local, jb));
              best = std::min(best, travel(v, objs_[jb].local, ja));
            }
      unit_w_[u * U + w] = unit_w_[w * U + u] = best;
    }
  }
  mst_dist_.resize(U);
  mst_in_.resize(U);
  mst_ok_ = true;
}

}  // namespace spaplan::bnb::detail
