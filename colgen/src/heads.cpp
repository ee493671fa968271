// Heads (release times) and tails of the atoms, from the term's order
// structure (schedule/structure.hpp's per-operator rules) and the vehicles'
// leg tables (docs/algorithms.md, "Column-generation bound", "Heads and
// tails"). Every value is a lower bound that holds in every feasible plan at
// nominal speed; where a case is not covered the value stays trivial.
#include <algorithm>

#include "colgen.hpp"
#include "spaplan/schedule/structure.hpp"

namespace spaplan::colgen::detail {

namespace {

namespace st = schedule::structure;
using spec::Op;
using spec::Term;

// One way to fly an atom: the earliest arrival at its entry over any route
// of the vehicle (shortest paths through the leg tables, ready included),
// and its duration.
struct Way {
  double arrive = kInf;
  double dur = 0;
};

struct Pass {
  bool completion = true;                 // `.` orders times (else assignment order: no timing)
  std::vector<std::vector<Way>> ways;     // by atom
  std::vector<double> head;               // by atom
  std::vector<double> tail;               // by atom

  double arrive(int a) const {
    double t = kInf;
    for (const Way& w : ways[a]) t = std::min(t, w.arrive);
    return t;
  }
  // A window's lower end: absolute from the mission start; relative from
  // `ref` (a lower bound on its reference instant, -inf when unknown: the
  // mission start of a segment's term may be another instant).
  static double windowed(const Term& t, double tin, double ref) {
    if (!t.window) return tin;
    if (!t.window->relative) return std::max(tin, t.window->lo);
    return ref > -kInf ? std::max(tin, ref + t.window->lo) : tin;
  }
  // Whether kid i's atoms wait for the ends of kids 0..i-1.
  bool orders(Op op) const { return op == Op::Sync || (op == Op::Seq && completion); }

  // A lower bound on the common start of init(t) (`S`'s joint step), every
  // atom of t starting at or after tin.
  double init_floor(const Term& t, double tin, double ref) const {
    tin = windowed(t, tin, ref);
    switch (st::init_from(t.op)) {
      case st::InitFrom::Self: return std::max(tin, arrive(t.atom));
      case st::InitFrom::Branch: {
        double z = kInf;
        for (const auto& k : t.kids) z = std::min(z, init_floor(k, tin, ref));
        return z;
      }
      case st::InitFrom::All: {
        double z = -kInf;
        for (const auto& k : t.kids) z = std::max(z, init_floor(k, tin, ref));
        return z;
      }
      case st::InitFrom::First: return init_floor(t.kids.front(), tin, ref);
    }
    return tin;
  }

  // Sets the heads under t and returns a lower bound on the latest end of
  // t's atoms (t runs): every atom of t starts at or after tin, those of
  // init(t) at or after z; ref bounds the reference of t's relative windows.
  double heads(const Term& t, double tin, double ref, double z) {
    tin = windowed(t, tin, ref);
    if (t.is_atom()) {
      const int a = t.atom;
      const double s = std::max(tin, z);
      head[a] = std::max(s, arrive(a));
      double e = kInf;
      for (const Way& w : ways[a]) e = std::min(e, std::max(s, w.arrive) + w.dur);
      return e;
    }
    if (t.op == Op::Alt) {
      double e = kInf;
      for (const auto& k : t.kids) e = std::min(e, heads(k, tin, ref, z));
      return e;
    }
    const st::WindowRef later = st::later_operand_ref(t.op);
    if (later == st::WindowRef::Origin) {  // `||`: every operand from tin
      double e = -kInf;
      for (const auto& k : t.kids) e = std::max(e, heads(k, tin, ref, z));
      return e;
    }
    // `.`, `S`, `~`: the first operand as the node; each later one after the
    // gap its operator puts there.
    double prefix = heads(t.kids.front(), tin, ref, z);
    double e = prefix;
    for (std::size_t i = 1; i < t.kids.size(); ++i) {
      const Term& k = t.kids[i];
      if (later == st::WindowRef::StartOf) {  // `~`: read as `||` (its reference starts at or after tin)
        e = std::max(e, heads(k, tin, tin, -kInf));
        continue;
      }
      double from = tin, zk = -kInf;
      if (orders(t.op)) from = std::max(from, prefix + (t.op == Op::Sync ? t.delays[i - 1] : 0.0));
      if (t.op == Op::Sync) {
        // The joint step: init(k) starts at one instant, no earlier than
        // any of its atoms can; with `.` ordering times every atom of k
        // starts at or after it.
        zk = init_floor(k, from, prefix);
        if (completion) from = std::max(from, zk);
      }
      const double ek = heads(k, from, prefix, zk);
      prefix = std::max(prefix, ek);
      e = prefix;
    }
    return e;
  }

  // A lower bound on max(latest end of t's atoms) - min(earliest start).
  double span(const Term& t) const {
    if (t.is_atom()) {
      double d = kInf;
      for (const Way& w : ways[t.atom]) d = std::min(d, w.dur);
      return std::isfinite(d) ? d : 0.0;
    }
    double s = t.op == Op::Alt ? kInf : 0.0;
    for (std::size_t i = 0; i < t.kids.size(); ++i) {
      const double k = span(t.kids[i]);
      if (t.op == Op::Alt)
        s = std::min(s, k);
      else if (orders(t.op))
        s += k + (t.op == Op::Sync && i > 0 ? t.delays[i - 1] : 0.0);
      else
        s = std::max(s, k);
    }
    return std::isfinite(s) ? s : 0.0;
  }

  // Tails: after any atom of t ends, at least `after` more passes before
  // the last objective of the mission ends.
  void tails(const Term& t, double after) {
    if (t.is_atom()) {
      tail[t.atom] = after;
      return;
    }
    if (!orders(t.op)) {
      for (const auto& k : t.kids) tails(k, after);
      return;
    }
    // Kid i: every later operand starts after it ends (plus the delay of
    // `S`) and lasts at least its span.
    std::vector<double> rest(t.kids.size(), after);
    for (std::size_t i = t.kids.size() - 1; i-- > 0;)
      rest[i] = rest[i + 1] + span(t.kids[i + 1]) + (t.op == Op::Sync ? t.delays[i] : 0.0);
    for (std::size_t i = 0; i < t.kids.size(); ++i) tails(t.kids[i], rest[i]);
  }
};

// Earliest arrival offsets at every node's entry from v's start, through
// any objectives on the way (Dijkstra on the dense leg table; legs and
// durations are non-negative).
std::vector<double> reach(const VehicleGraph& g) {
  const int n = g.n();
  std::vector<double> d(g.start_leg);
  std::vector<char> done(n, 0);
  for (int step = 0; step < n; ++step) {
    int u = -1;
    for (int j = 0; j < n; ++j)
      if (!done[j] && (u < 0 || d[j] < d[u])) u = j;
    if (u < 0 || !std::isfinite(d[u])) break;
    done[u] = 1;
    const double out = d[u] + g.nodes[u].dur;
    for (int j = 0; j < n; ++j)
      if (!done[j]) d[j] = std::min(d[j], out + g.arc(u, j));
  }
  return d;
}

}  // namespace

bool set_heads(const schedule::Problem& p, bool minmax_tails, std::vector<VehicleGraph>& g) {
  Pass P;
  P.completion = p.dot == mission::DotSemantics::Completion;
  const int A = p.atom_count();
  P.ways.assign(A, {});
  P.head.assign(A, -kInf);
  P.tail.assign(A, 0.0);
  std::vector<std::vector<double>> own(g.size());
  for (std::size_t v = 0; v < g.size(); ++v) {
    own[v] = reach(g[v]);
    for (int j = 0; j < g[v].n(); ++j) {
      own[v][j] += g[v].ready;
      P.ways[g[v].nodes[j].atom].push_back({own[v][j], g[v].nodes[j].dur});
    }
  }
  P.heads(p.term, -kInf, -kInf, -kInf);
  if (minmax_tails) P.tails(p.term, 0.0);
  bool any = false;
  for (std::size_t v = 0; v < g.size(); ++v) {
    VehicleGraph& vg = g[v];
    vg.waits = false;
    for (int j = 0; j < vg.n(); ++j) {
      Objective& ob = vg.nodes[j];
      const double h = P.head[ob.atom];
      // A head no later than v's own earliest arrival never makes v wait
      // (left out: the labels then keep the stronger dominance); one that
      // is not finite belongs to an atom no plan runs (left trivial).
      ob.head = std::isfinite(h) && h > own[v][j] ? h : -kInf;
      vg.waits = vg.waits || ob.head > -kInf;
      const double q = P.tail[ob.atom];
      ob.tail = std::isfinite(q) && q > 0 ? q : 0.0;
      any = any || ob.head > -kInf || ob.tail > 0;
    }
  }
  return any;
}

void clear_heads(std::vector<VehicleGraph>& g) {
  for (auto& vg : g) {
    vg.waits = false;
    for (auto& ob : vg.nodes) {
      ob.head = -kInf;
      ob.tail = 0;
    }
  }
}

}  // namespace spaplan::colgen::detail
