// The MILP's ordering and timing constraint families (milp_builder.hpp):
// sequencing of each vehicle, completions, windows and `~`, and the gaps of
// `.` and `S`.
#include "milp_builder.hpp"

namespace spaplan::formulation::milp_detail {

void Builder::make_sequencing() {
  const int V = m_.vehicle_count();
  out_arcs_.assign(V, std::vector<std::vector<int>>(choices_.size() + 1));
  std::vector<std::vector<Lin>> in_rows(choices_.size()), out_rows(choices_.size());
  const double slack = 1e-9 * std::max(1.0, horizon);
  auto add_arc = [&](int v, int from, int to, double tr) {
    poll();
    Arc arc;
    arc.vehicle = v;
    arc.from = from;
    arc.to = to;
    arc.travel = tr;
    const std::string fname = from == kStart ? m_.vehicle(v).id : p_.atoms[choices_[from].atom].text;
    const std::string tname = to == kEnd ? "end" : p_.atoms[choices_[to].atom].text;
    arc.w = model.add_binary(0, fmt::format("w[{}:{}->{}]", m_.vehicle(v).id, fname, tname));
    out_arcs_[v][from == kStart ? 0 : from + 1].push_back(static_cast<int>(arcs_.size()));
    if (from >= 0) out_rows[from].push_back({arc.w, 1});
    if (to >= 0) in_rows[to].push_back({arc.w, 1});
    arcs_.push_back(arc);
    return arc.w;
  };
  rank_.assign(p_.atom_count(), -1);
  std::map<std::pair<int, int>, std::vector<Lin>> zero_arcs;  // atom pair -> its zero-length arcs
  for (int v = 0; v < V; ++v) {
    const auto& veh = m_.vehicle(v);
    std::vector<Lin> start_row;
    for (int l : choices_of_vehicle_[v]) {
      const Choice& to = choices_[l];
      const int b = to.atom;
      const double c = veh.start_time + travel(v, veh.position, to.entry);
      if (c > t_hi_[b] + slack) continue;  // cannot be reached within the horizon
      const int w = add_arc(v, kStart, l, c - veh.start_time);
      start_row.push_back({w, 1});
      // t_b >= (start time + travel) w: exact at w = 1, implied by t_b >= 0 at w = 0.
      constrain({{t_[b], 1}, {w, -c}}, 0, kInf);
    }
    for (int k : choices_of_vehicle_[v]) {
      const Choice& from = choices_[k];
      const int a = from.atom;
      for (int l : choices_of_vehicle_[v]) {
        const Choice& to = choices_[l];
        const int b = to.atom;
        if (b == a) continue;
        const double tr = travel(v, from.exit, to.entry);
        const double c = from.duration + tr;
        if (t_lo_[a] + c > t_hi_[b] + slack) continue;
        const int w = add_arc(v, k, l, tr);
        // t_b >= t_a + c - M (1 - w), M = c + ub(t_a) - lb(t_b): at w = 0
        // the row reads t_b - t_a >= lb(t_b) - ub(t_a), true for any times.
        const double M = c + t_hi_[a] - t_lo_[b];
        constrain({{t_[b], 1}, {t_[a], -1}, {w, -M}}, c - M, kInf);
        if (c <= 1e-3) zero_arcs[{a, b}].push_back({w, 1});
      }
      add_arc(v, k, kEnd, 0);
    }
    const int unused = add_arc(v, kStart, kEnd, 0);
    start_row.push_back({unused, 1});
    constrain(start_row, 1, 1, fmt::format("leave[{}]", veh.id));
  }
  for (std::size_t c = 0; c < choices_.size(); ++c) {
    in_rows[c].push_back({choices_[c].x, -1});
    out_rows[c].push_back({choices_[c].x, -1});
    constrain(in_rows[c], 0, 0);
    constrain(out_rows[c], 0, 0);
  }
  // Arcs of (near) zero length do not advance time, so a cycle of them
  // would satisfy the timing rows apart from the start: MTZ ranks forbid
  // it. Longer arcs need none, since around a cycle their rows add up to
  // 0 >= its positive length.
  if (!zero_arcs.empty()) {
    int n = 0;
    for (const auto& [ab, ws] : zero_arcs)
      for (int atom : {ab.first, ab.second})
        if (rank_[atom] < 0) {
          rank_[atom] = -2;
          ++n;
        }
    for (int a = 0; a < p_.atom_count(); ++a)
      if (rank_[a] == -2) rank_[a] = model.add_continuous(1, n, 0, fmt::format("rank[{}]", p_.atoms[a].text));
    for (const auto& [ab, ws] : zero_arcs) {
      // u_b >= u_a + 1 - n (1 - sum w): at sum w = 0, u_b - u_a >= 1 - n holds on [1, n].
      std::vector<Lin> row{{rank_[ab.second], 1}, {rank_[ab.first], -1}};
      for (const Lin& w : ws) row.push_back({w.var, -static_cast<double>(n)});
      constrain(row, 1 - n, kInf);
    }
  }
}

void Builder::make_completions() {
  const int V = m_.vehicle_count();
  completion_.assign(V, -1);
  for (int v = 0; v < V; ++v)
    completion_[v] = model.add_continuous(0, horizon, p_.cost == mission::CostKind::Cumulative ? 1.0 : 0.0,
                                          fmt::format("C[{}]", m_.vehicle(v).id));
  for (int v = 0; v < V; ++v) {
    // Per atom: C_v >= t_a + sum_o dur x - ub(t_a) (1 - sum_o x); when v
    // does not fly a, the right side is t_a - ub(t_a) <= 0 <= C_v.
    std::map<int, std::vector<int>> by_atom;
    for (int c : choices_of_vehicle_[v]) by_atom[choices_[c].atom].push_back(c);
    for (const auto& [a, cs] : by_atom) {
      std::vector<Lin> row{{completion_[v], 1}, {t_[a], -1}};
      for (int c : cs) row.push_back({choices_[c].x, -(choices_[c].duration + t_hi_[a])});
      constrain(row, -t_hi_[a], kInf);
    }
    // The completion is the start time plus every leg, duration and
    // loiter of the route, so at least the legs and durations (a valid
    // inequality that makes the LP bound see travel).
    std::vector<Lin> row{{completion_[v], 1}};
    for (const Arc& arc : arcs_) {
      if (arc.vehicle != v || arc.to == kEnd) continue;
      row.push_back({arc.w, -(arc.travel + (arc.from == kStart ? m_.vehicle(v).start_time : 0.0))});
    }
    for (int c : choices_of_vehicle_[v]) row.push_back({choices_[c].x, -choices_[c].duration});
    constrain(row, 0, kInf, fmt::format("route[{}]", m_.vehicle(v).id));
  }
  if (p_.cost == mission::CostKind::Minmax) {
    makespan_ = model.add_continuous(0, horizon, 1.0, "makespan");
    for (int v = 0; v < V; ++v) constrain({{makespan_, 1}, {completion_[v], -1}}, 0, kInf);
  }
}

void Builder::make_timing_constraints() {
  int n = 0;
  for (const auto& g : schedule::structure::start_after_gaps(p_.term)) {
    const int active = exec_.at(g.node);
    const int R = make_reference(g.before, false, false, active, fmt::format("first~{}:{}#{}", g.node->loc.line,
                                                                              g.node->loc.column, g.index));
    for (int k : g.after) start_after(k, R, 0.0);
  }
  for (const auto& w : schedule::structure::windows(p_.term)) {
    const std::string where = fmt::format("win{}@{}:{}", n++, w.node->loc.line, w.node->loc.column);
    int R = -1;
    if (w.ref == schedule::structure::WindowRef::EndOf)
      R = make_reference(w.ref_atoms, true, true, exec_.at(w.node), "ref" + where);
    else if (w.ref == schedule::structure::WindowRef::StartOf)
      R = make_reference(w.ref_atoms, false, true, exec_.at(w.node), "ref" + where);
    for (int k : w.atoms) {
      start_after(k, R, w.window.lo);
      end_by(k, R, w.window.hi);
    }
  }
}

void Builder::make_gaps() {
  gaps_ = schedule::structure::gaps(p_.term);
  gap_end_.assign(gaps_.size(), -1);
  gap_sync_.assign(gaps_.size(), -1);
  for (std::size_t g = 0; g < gaps_.size(); ++g) {
    const auto& gap = gaps_[g];
    const std::string where = fmt::format("{}@{}:{}#{}", gap.sync ? "S" : ".", gap.node->loc.line,
                                          gap.node->loc.column, gap.index);
    const int E = model.add_continuous(0, horizon, 0, "end" + where);
    gap_end_[g] = E;
    for (int b : gap.before) {
      // E >= t_b + dur_b - ub(t_b) (1 - y_b), with y_b = sum_o x and the
      // duration as sum_o dur x: at y_b = 0 the right side is <= 0.
      std::vector<Lin> row{{E, 1}, {t_[b], -1}};
      for (int c : choices_of_atom_[b]) row.push_back({choices_[c].x, -(choices_[c].duration + t_hi_[b])});
      constrain(row, -t_hi_[b], kInf);
    }
    for (int c : gap.after) {
      // t_c >= E + delay - M (1 - y_c), M = ub(E) + delay - lb(t_c).
      const double M = horizon + gap.delay - t_lo_[c];
      constrain({{t_[c], 1}, {E, -1}, {exec_of_atom_[c], -M}}, gap.delay - M, kInf);
    }
    if (!gap.sync) continue;
    const int S = model.add_continuous(0, horizon, 0, "sync" + where);
    gap_sync_[g] = S;
    for (int c : gap.after_init) {
      // |t_c - S| <= M (1 - y_c) with M = ub - lb of the difference.
      const double M1 = horizon - t_lo_[c];  // S - t_c <= ub(S) - lb(t_c)
      const double M2 = t_hi_[c];            // t_c - S <= ub(t_c) - lb(S)
      constrain({{S, 1}, {t_[c], -1}, {exec_of_atom_[c], M1}}, -kInf, M1);
      constrain({{t_[c], 1}, {S, -1}, {exec_of_atom_[c], M2}}, -kInf, M2);
    }
  }
}

}  // namespace spaplan::formulation::milp_detail
