// The MILP's model builder (milp.cpp): the variables and constraint
// families of docs/algorithms.md, "Exact methods (MILP and NLP)". Private to
// formulation/; one class, included by milp.cpp only.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "spaplan/formulation/milp.hpp"
#include "spaplan/solvers/milp.hpp"
#include "spaplan/schedule/structure.hpp"

namespace spaplan::formulation::milp_detail {

using schedule::Status;
using solvers::kInf;
using Lin = solvers::Term;
using spec::Op;

// One way an atom can be flown: by a vehicle with a task option.
struct Choice {
  int atom = -1;
  int vehicle = -1;
  int option = 0;
  int x = -1;  // binary: this choice is taken
  double duration = 0;
  mission::Point entry, exit;
};

// A sequencing arc of one vehicle: from its start (-1) or a choice to a
// choice or its end (-2).
struct Arc {
  int vehicle = -1;
  int from = -1;
  int to = -2;
  int w = -1;          // binary: the vehicle flies `from` then `to`
  double travel = 0;   // travel time of the leg (0 into the end)
};

constexpr int kStart = -1;
// The executed "variable" of the root: the constant 1.
constexpr int kAlways = -3;
constexpr int kEnd = -2;

class Builder {
 public:
  explicit Builder(const schedule::Problem& p) : p_(p), m_(p.m()) {}

  solvers::MilpModel model;
  double horizon = 0;
  double horizon_instance = 0;
  // Polled while the model grows (16 vehicles and 400 tasks make 2.5
  // million arcs): true abandons the build by throwing Stopped.
  std::function<bool()> should_stop;
  struct Stopped {};

  void build(std::optional<double> incumbent_cost) {
    make_choices();
    horizon_instance = instance_horizon();
    horizon = horizon_instance;
    // Every objective of a plan no worse than the incumbent ends by the
    // incumbent's cost (each vehicle completion is <= the cost under both
    // objectives); the slack absorbs rounding in that cost.
    if (incumbent_cost) horizon = std::min(horizon, *incumbent_cost + 1e-6 * std::max(1.0, *incumbent_cost));
    make_times();
    exec_of_atom_.assign(p_.atom_count(), -1);
    make_execution(p_.term, kAlways);
    make_sequencing();
    make_completions();
    make_gaps();
    if (p_.timed) make_timing_constraints();
  }

  // The MILP vector of an assignment timed by earliest_timing.
  std::vector<double> start_vector(const schedule::Assignment& a, const schedule::Timing& tm) const {
    const int A = p_.atom_count();
    std::vector<double> x(static_cast<std::size_t>(model.variable_count()), 0.0);
    std::vector<bool> selected(A, false);
    std::vector<int> choice_of(A, -1);
    for (std::size_t v = 0; v < a.sequences.size(); ++v)
      for (const auto& s : a.sequences[v]) {
        selected[s.atom] = true;
        for (int c : choices_of_atom_[s.atom])
          if (choices_[c].vehicle == static_cast<int>(v) && choices_[c].option == s.option) choice_of[s.atom] = c;
      }
    for (const auto& [node, var] : exec_)
      if (var != kAlways) x[var] = any_selected(*node, selected) ? 1 : 0;
    for (int c = 0; c < static_cast<int>(choices_.size()); ++c) x[choices_[c].x] = choice_of[choices_[c].atom] == c;
    for (int i = 0; i < A; ++i) x[t_[i]] = selected[i] ? tm.start[i] : t_lo_[i];
    // Arcs along each route (found among the arcs leaving `from`: a map of
    // every arc would cost seconds on millions of them).
    auto set_arc = [&](int v, int from, int to) {
      for (int k : out_arcs_[v][from == kStart ? 0 : from + 1])
        if (arcs_[k].to == to) x[arcs_[k].w] = 1;
    };
    for (int v = 0; v < m_.vehicle_count(); ++v) {
      int prev = kStart;
      if (v < static_cast<int>(a.sequences.size()))
        for (const auto& s : a.sequences[v]) {
          set_arc(v, prev, choice_of[s.atom]);
          prev = choice_of[s.atom];
        }
      set_arc(v, prev, kEnd);
      x[completion_[v]] = tm.completion[v];
    }
    if (makespan_ >= 0) x[makespan_] = tm.cost;
    for (std::size_t g = 0; g < gaps_.size(); ++g) {
      double end = 0;
      bool executed = false;
      for (int b : gaps_[g].before)
        if (selected[b]) {
          executed = true;
          end = std::max(end, tm.start[b] + choices_[choice_of[b]].duration);
        }
      x[gap_end_[g]] = executed ? end : 0.0;
      if (gap_sync_[g] >= 0) {
        double at = 0;
        for (int c : gaps_[g].after_init)
          if (selected[c]) at = tm.start[c];
        x[gap_sync_[g]] = at;
      }
    }
    // Windows and `~`: the reference instants and the atoms attaining them.
    std::vector<double> dur_of(A, 0.0);
    for (int i = 0; i < A; ++i)
      if (selected[i]) dur_of[i] = choices_[choice_of[i]].duration;
    for (const TimedRef& r : timed_) {
      int arg = -1;
      for (std::size_t k = 0; k < r.atoms.size(); ++k) {
        const int j = r.atoms[k];
        if (!selected[j]) continue;
        if (arg < 0) {
          arg = static_cast<int>(k);
          continue;
        }
        const int b = r.atoms[arg];
        if (r.latest_end ? tm.start[j] + dur_of[j] > tm.start[b] + dur_of[b] : tm.start[j] < tm.start[b])
          arg = static_cast<int>(k);
      }
      if (arg < 0) continue;  // nothing selected: 0 satisfies every row
      const int b = r.atoms[arg];
      x[r.var] = r.latest_end ? tm.start[b] + dur_of[b] : tm.start[b];
      if (r.active == kAlways || x[r.active] > 0.5) x[r.witness[arg]] = 1;
    }
    // MTZ ranks: by start time, then by position on the vehicle, which
    // increases along every arc used.
    std::vector<std::tuple<double, int, int, int>> order;  // start, vehicle, position, atom
    for (std::size_t v = 0; v < a.sequences.size(); ++v)
      for (std::size_t k = 0; k < a.sequences[v].size(); ++k) {
        const int atom = a.sequences[v][k].atom;
        if (rank_[atom] >= 0) order.emplace_back(tm.start[atom], static_cast<int>(v), static_cast<int>(k), atom);
      }
    std::sort(order.begin(), order.end());
    for (int i = 0; i < A; ++i)
      if (rank_[i] >= 0) x[rank_[i]] = 1;
    for (std::size_t k = 0; k < order.size(); ++k) x[rank_[std::get<3>(order[k])]] = static_cast<double>(k + 1);
    return x;
  }

  // The assignment of a MILP solution: each vehicle's route from its arcs.
  std::optional<schedule::Assignment> extract(const std::vector<double>& x, std::string& why) const {
    schedule::Assignment a;
    a.sequences.resize(m_.vehicle_count());
    std::vector<bool> on_route(choices_.size(), false);
    for (int v = 0; v < m_.vehicle_count(); ++v) {
      int at = kStart;
      for (std::size_t steps = 0;; ++steps) {
        int next = kEnd - 1;
        for (int k : out_arcs_[v][at == kStart ? 0 : at + 1])
          if (x[arcs_[k].w] > 0.5) next = arcs_[k].to;
        if (next == kEnd) break;
        if (next < 0 || on_route[next] || steps > choices_.size()) {
          why = fmt::format("the route of {} in the MILP solution is broken", m_.vehicle(v).id);
          return std::nullopt;
        }
        on_route[next] = true;
        a.sequences[v].push_back({choices_[next].atom, choices_[next].option});
        at = next;
      }
    }
    for (std::size_t c = 0; c < choices_.size(); ++c)
      if (x[choices_[c].x] > 0.5 && !on_route[c]) {
        why = fmt::format("objective {} is selected in the MILP solution but on no route",
                          p_.atoms[choices_[c].atom].text);
        return std::nullopt;
      }
    return a;
  }

  int binaries() const {
    int n = 0;
    for (const auto& v : model.variables()) n += v.integer;
    return n;
  }
  std::size_t arc_count() const { return arcs_.size(); }

 private:
  const schedule::Problem& p_;
  const mission::Mission& m_;
  std::vector<Choice> choices_;
  std::vector<std::vector<int>> choices_of_atom_, choices_of_vehicle_;
  std::vector<int> t_;
  std::vector<double> t_lo_, t_hi_;
  std::vector<Arc> arcs_;
  // out_arcs_[v][0]: arcs leaving v's start; [c + 1]: leaving choice c.
  std::vector<std::vector<std::vector<int>>> out_arcs_;
  std::vector<int> completion_;
  int makespan_ = -1;
  std::map<const spec::Term*, int> exec_;
  std::vector<int> exec_of_atom_;
  std::vector<schedule::structure::Gap> gaps_;
  std::vector<int> gap_end_, gap_sync_;
  std::vector<int> rank_;  // MTZ rank variable per atom, -1 when not needed
  // A reference instant of a window or `~`: `var` is the first start
  // (latest_end false) or the latest end of the selected `atoms`, pinned by
  // the binary `witness[k]` of the atom attaining it (one of them is 1 when
  // `active`, the executed variable of the constrained term, is).
  struct TimedRef {
    int var = -1;
    bool latest_end = false;
    std::vector<int> atoms;
    std::vector<int> witness;
    int active = kAlways;
  };
  std::vector<TimedRef> timed_;

  mutable long long polls_ = 0;
  void poll() const {
    if (should_stop && (++polls_ & 4095) == 0 && should_stop()) throw Stopped{};
  }

  static bool any_selected(const spec::Term& t, const std::vector<bool>& sel) {
    if (t.op == Op::Atom) return sel[t.atom];
    return std::any_of(t.kids.begin(), t.kids.end(), [&](const spec::Term& k) { return any_selected(k, sel); });
  }

  double travel(int v, mission::Point a, mission::Point b) const { return m_.travel_time(v, a, b); }

  void make_choices() {
    const int A = p_.atom_count();
    choices_of_atom_.assign(A, {});
    choices_of_vehicle_.assign(m_.vehicle_count(), {});
    for (int a = 0; a < A; ++a)
      for (int v : p_.atoms[a].vehicles) {
        const auto& opts = m_.options(p_.atoms[a].task, v);
        for (int o = 0; o < static_cast<int>(opts.size()); ++o) {
          Choice c;
          c.atom = a;
          c.vehicle = v;
          c.option = o;
          c.duration = opts[o].duration;
          c.entry = opts[o].entry;
          c.exit = opts[o].exit;
          choices_of_atom_[a].push_back(static_cast<int>(choices_.size()));
          choices_of_vehicle_[v].push_back(static_cast<int>(choices_.size()));
          choices_.push_back(c);
        }
      }
  }

  // A horizon from the instance alone: earliest timing sets every start to
  // the weight of a simple path from the mission start in its constraint
  // graph, and such a path takes each atom (its duration and the leg into
  // it), each S delay and one start time at most once.
  double instance_horizon() const {
    double h = 0;
    for (int v = 0; v < m_.vehicle_count(); ++v) h = std::max(h, m_.vehicle(v).start_time);
    for (int a = 0; a < p_.atom_count(); ++a) {
      double worst = 0;
      for (int c : choices_of_atom_[a]) {
        const Choice& ch = choices_[c];
        double in = travel(ch.vehicle, m_.vehicle(ch.vehicle).position, ch.entry);
        for (int d : choices_of_vehicle_[ch.vehicle]) {
          poll();
          if (choices_[d].atom != a) in = std::max(in, travel(ch.vehicle, choices_[d].exit, ch.entry));
        }
        worst = std::max(worst, ch.duration + in);
      }
      h += worst;
    }
    for (const auto& g : schedule::structure::gaps(p_.term)) h += g.delay;
    // Windows add edges of weight lo (from the mission start or from their
    // reference instant, once each on a path) and dur - hi (from a windowed
    // atom: above its duration only when hi < 0).
    if (p_.timed)
      for (const auto& w : schedule::structure::windows(p_.term))
        h += std::max(0.0, w.window.lo) + std::max(0.0, -w.window.hi);
    return h;
  }

  // Rows go through here: a term on kAlways (the executed variable of the
  // root and of everything executed with it) is the constant 1, folded
  // into the bounds. Besides keeping the model small, this avoids a crash
  // in Clp 1.17's presolve on fixed columns inside such rows.
  void constrain(std::vector<Lin> terms, double lo, double hi, std::string name = {}) {
    poll();
    std::vector<Lin> kept;
    for (const Lin& t : terms) {
      if (t.var == kAlways) {
        lo -= t.coef;
        hi -= t.coef;
      } else {
        kept.push_back(t);
      }
    }
    model.add_row(std::move(kept), lo, hi, std::move(name));
  }

  void make_times() {
    const int A = p_.atom_count();
    t_.assign(A, -1);
    t_lo_.assign(A, 0);
    t_hi_.assign(A, 0);
    for (int a = 0; a < A; ++a) {
      // Any vehicle that may fly the atom starts no earlier than its start time.
      double lo = kInf, min_dur = kInf;
      for (int c : choices_of_atom_[a]) {
        lo = std::min(lo, m_.vehicle(choices_[c].vehicle).start_time);
        min_dur = std::min(min_dur, choices_[c].duration);
      }
      t_lo_[a] = lo;
      t_hi_[a] = std::max(lo, horizon - min_dur);
      t_[a] = model.add_continuous(t_lo_[a], t_hi_[a], 0, fmt::format("t[{}]", p_.atoms[a].text));
    }
  }

  // Executed variables: the root is 1; a `+` executes exactly one kid when
  // executed (sum of kids = node); every other operator executes all its
  // kids with itself (they share the node's variable); an atom executes
  // through exactly one of its (vehicle, option) choices.
  void make_execution(const spec::Term& t, int y) {
    exec_[&t] = y;
    if (t.op == Op::Atom) {
      exec_of_atom_[t.atom] = y;
      std::vector<Lin> row{{y, -1}};
      for (int c : choices_of_atom_[t.atom]) {
        const Choice& ch = choices_[c];
        choices_[c].x = model.add_binary(0, fmt::format("x[{}@{}#{}]", p_.atoms[t.atom].text,
                                                        m_.vehicle(ch.vehicle).id, ch.option));
        row.push_back({choices_[c].x, 1});
      }
      constrain(row, 0, 0, fmt::format("choose[{}]", p_.atoms[t.atom].text));
      return;
    }
    if (t.op == Op::Alt) {
      std::vector<Lin> row{{y, -1}};
      for (const auto& k : t.kids) {
        const int yk = model.add_binary(0, fmt::format("alt@{}:{}", k.loc.line, k.loc.column));
        row.push_back({yk, 1});
        make_execution(k, yk);
      }
      constrain(row, 0, 0, fmt::format("alt[{}:{}]", t.loc.line, t.loc.column));
      return;
    }
    for (const auto& k : t.kids) make_execution(k, y);
  }

  // Per-vehicle routes: one unit of flow from the start to the end through
  // the chosen objectives; each arc times its head after its tail.
  void make_sequencing();

  // C_v >= the end of every objective v flies, and >= its route's length.
  void make_completions();

  // D_j = sum_o dur_o x_o (the duration of atom j, 0 when it is not flown),
  // as terms with `scale` added to every coefficient (the big-M of y_j =
  // sum_o x_o folded in).
  std::vector<Lin> duration_terms(int atom, double dur_coef, double m_coef) const {
    std::vector<Lin> out;
    for (int c : choices_of_atom_[atom]) out.push_back({choices_[c].x, dur_coef * choices_[c].duration + m_coef});
    return out;
  }
  double max_duration(int atom) const {
    double d = 0;
    for (int c : choices_of_atom_[atom]) d = std::max(d, choices_[c].duration);
    return d;
  }
  std::vector<Lin> with(std::vector<Lin> a, const std::vector<Lin>& b) const {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }

  // A reference instant over `atoms` (docs/semantics.md, "Timing
  // constraints"): the first start (exact = both sides when `exact`, else
  // only R >= the first start, all a `~` needs) or the latest end.
  int make_reference(const std::vector<int>& atoms, bool latest_end, bool exact, int active, const std::string& name) {
    TimedRef r;
    r.var = model.add_continuous(0, horizon, 0, name);
    r.latest_end = latest_end;
    r.atoms = atoms;
    r.active = active;
    std::vector<Lin> pick{{active, -1}};
    for (int j : atoms) {
      const int z = model.add_binary(0, fmt::format("{}:{}", name, p_.atoms[j].text));
      r.witness.push_back(z);
      pick.push_back({z, 1});
      // z_j <= y_j: only a flown atom attains the reference.
      constrain(with({{z, 1}}, duration_terms(j, 0, -1)), -kInf, 0);
      if (latest_end) {
        // R >= t_j + D_j - ub(t_j) (1 - y_j): at y_j = 0 the right side is <= 0.
        const double M = t_hi_[j];
        constrain(with({{r.var, 1}, {t_[j], -1}}, duration_terms(j, -1, -M)), -M, kInf);
        // R <= t_j + D_j + M (1 - z_j), M = ub(R) - lb(t_j).
        const double M2 = horizon - t_lo_[j];
        constrain(with({{r.var, 1}, {t_[j], -1}, {z, M2}}, duration_terms(j, -1, 0)), -kInf, M2);
      } else {
        // R >= t_j - ub(t_j) (1 - z_j).
        const double M = t_hi_[j];
        constrain({{r.var, 1}, {t_[j], -1}, {z, -M}}, -M, kInf);
        if (exact) {
          // R <= t_j + M (1 - y_j), M = ub(R) - lb(t_j).
          const double M2 = horizon - t_lo_[j];
          constrain(with({{r.var, 1}, {t_[j], -1}}, duration_terms(j, 0, M2)), -kInf, M2);
        }
      }
    }
    constrain(pick, 0, 0, "pick:" + name);
    timed_.push_back(r);
    return r.var;
  }

  // A flown atom k starts at or after R + lo: t_k >= R + lo - M (1 - y_k),
  // M = ub(R) + lo - lb(t_k). R < 0: the mission start (R = 0).
  void start_after(int k, int R, double lo) {
    const double ubR = R < 0 ? 0.0 : horizon;
    const double M = std::max(0.0, ubR + lo - t_lo_[k]);
    std::vector<Lin> row{{t_[k], 1}};
    if (R >= 0) row.push_back({R, -1});
    if (M <= 0) {
      constrain(row, lo, kInf);
      return;
    }
    constrain(with(row, duration_terms(k, 0, -M)), lo - M, kInf);
  }
  // A flown atom k ends by R + hi: t_k + D_k <= R + hi + M (1 - y_k),
  // M = ub(t_k) - lb(R) - hi.
  void end_by(int k, int R, double hi) {
    const double M = std::max(0.0, t_hi_[k] - hi);
    std::vector<Lin> row{{t_[k], 1}};
    if (R >= 0) row.push_back({R, -1});
    constrain(with(row, duration_terms(k, 1, M)), -kInf, hi + M);
  }

  void make_timing_constraints();

  // `.` and `S`: a block-end variable E per gap carries the last end of the
  // block before it (O(n) rows per gap instead of O(n^2) pairs); for `S`, a
  // sync variable is the common start of the block's initial atoms.
  void make_gaps();
};

}  // namespace spaplan::formulation::milp_detail
