// Operational semantics of SPA (Section 2.2 of "Mission Planning for
// Multiple Vehicles with Temporal Specifications using UxAS"), n-ary form.
//
// Residuals are built from subterms of the original term, so atom indices
// are preserved and every atom occurs at most once in any state.
//
//   Atom a               a --a--> done
//   Alt(k1..kn)          ki --a--> k'  gives  Alt --a--> k'  (choice resolved)
//   Par(k1..kn)          ki --a--> k'  gives  Par(.., k', ..); a finished kid
//                        is removed, one kid left collapses to it, none to done
//   Seq(k1..kn)          k1 --a--> k'  gives  Seq(k', k2..kn), or Seq(k2..kn)
//                        when k' is done (collapsing as for Par)
//   Sync(k1..kn; d)      as Seq, but when k1 finishes the next block k2 is
//                        marked pending_sync: Sync(k2*, k3..; d[1..]) or k2*
//   StartAfter(k1..kn)   only k1 moves at first; after k1's first step the
//                        residual is Par(k1', k2, .., kn): k2..kn may each
//                        start once k1 has started (see parser.cpp for why
//                        the n-ary form means "after the first kid")
//
// Windows and residuals: windows do not affect the untimed semantics. A node
// that survives a step (Par/Seq/Sync with two or more kids left, and the Par
// residual of a StartAfter) keeps its window; a node that disappears (an Alt
// resolving its choice, a node collapsing to its single remaining kid) takes
// its window with it. Kids keep their own windows.
//
// pending_sync: step() and enabled() ignore the flag (S acts as '.'); the
// residual of a node that takes a step is never pending (it has started).
// moves() offers a pending block only as its joint moves, one per initial
// set; apply() fires the atoms of a move one by one with step().

#include "spaplan/spec/semantics.hpp"

#include <algorithm>
#include <iterator>
#include <utility>

namespace spaplan::spec {

namespace {

using Step = std::optional<State>;  // nullopt: not enabled

Step not_enabled() { return Step{}; }
Step done() {
  Step s;
  s.emplace();  // the terminated state
  return s;
}
Step to(Term t) {
  Step s;
  s.emplace(std::move(t));
  return s;
}

// A fresh node like t (operator, window, location) without kids. Never
// pending: a node that has taken a step has started.
Term shell(const Term& t, Op op) {
  Term r;
  r.op = op;
  r.window = t.window;
  r.loc = t.loc;
  return r;
}

// A residual node with its kids filled in: collapses when fewer than two kids.
Step collapse(Term node) {
  if (node.kids.empty()) return done();
  if (node.kids.size() == 1) return to(std::move(node.kids[0]));
  return to(std::move(node));
}

Step step_term(const Term& t, int a);

// Seq and Sync: the first kid steps.
Step step_sequential(const Term& t, int a) {
  if (t.kids.empty()) return not_enabled();
  Step r = step_term(t.kids[0], a);
  if (!r) return r;
  Term node = shell(t, t.op);
  if (r->has_value()) {
    node.kids.reserve(t.kids.size());
    node.kids.push_back(std::move(**r));
    node.kids.insert(node.kids.end(), t.kids.begin() + 1, t.kids.end());
    node.delays = t.delays;
    return collapse(std::move(node));
  }
  // The first kid has terminated.
  node.kids.assign(t.kids.begin() + 1, t.kids.end());
  if (t.op == Op::Sync) {
    if (!node.kids.empty()) node.kids[0].pending_sync = true;
    if (!t.delays.empty()) node.delays.assign(t.delays.begin() + 1, t.delays.end());
  }
  return collapse(std::move(node));
}

Step step_term(const Term& t, int a) {
  switch (t.op) {
    case Op::Atom:
      return t.atom == a ? done() : not_enabled();
    case Op::Alt:
      for (const Term& k : t.kids) {
        if (Step r = step_term(k, a)) return r;
      }
      return not_enabled();
    case Op::Par:
      for (std::size_t i = 0; i < t.kids.size(); ++i) {
        Step r = step_term(t.kids[i], a);
        if (!r) continue;
        Term node = shell(t, Op::Par);
        node.kids.reserve(t.kids.size());
        for (std::size_t j = 0; j < t.kids.size(); ++j) {
          if (j != i) {
            node.kids.push_back(t.kids[j]);
          } else if (r->has_value()) {
            node.kids.push_back(std::move(**r));
          }
        }
        return collapse(std::move(node));
      }
      return not_enabled();
    case Op::Seq:
    case Op::Sync:
      return step_sequential(t, a);
    case Op::StartAfter: {
      if (t.kids.empty()) return not_enabled();
      Step r = step_term(t.kids[0], a);
      if (!r) return r;
      Term node = shell(t, Op::Par);
      node.kids.reserve(t.kids.size());
      if (r->has_value()) node.kids.push_back(std::move(**r));
      node.kids.insert(node.kids.end(), t.kids.begin() + 1, t.kids.end());
      return collapse(std::move(node));
    }
  }
  return not_enabled();
}

// The parts of a term that can move first: every kid of `+` and `||`, the
// first kid of `.`, `S` and `~`. `take(u)` is offered each part, outermost
// first; where it returns true (it has taken u's moves) the walk does not
// go below u. Atoms are always taken.
template <class Take>
void walk_front(const Term& t, Take&& take) {
  if (take(t)) return;
  switch (t.op) {
    case Op::Atom:
      return;
    case Op::Alt:
    case Op::Par:
      for (const Term& k : t.kids) walk_front(k, take);
      return;
    case Op::Seq:
    case Op::Sync:
    case Op::StartAfter:
      if (!t.kids.empty()) walk_front(t.kids[0], take);
      return;
  }
}

void collect_enabled(const Term& t, std::vector<int>& out) {
  walk_front(t, [&](const Term& u) {
    if (u.op != Op::Atom) return false;
    out.push_back(u.atom);
    return true;
  });
}

void collect_moves(const Term& t, std::vector<Move>& out) {
  walk_front(t, [&](const Term& u) {
    if (u.pending_sync) {
      for (std::vector<int>& s : initial_sets(u)) out.push_back(Move{std::move(s), true});
      return true;
    }
    if (u.op != Op::Atom) return false;
    out.push_back(Move{{u.atom}, false});
    return true;
  });
}

}  // namespace

std::vector<int> enabled(const State& s) {
  std::vector<int> out;
  if (!s) return out;
  collect_enabled(*s, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::optional<State> step(const State& s, int atom) {
  if (!s) return not_enabled();
  return step_term(*s, atom);
}

bool terminated(const State& s) { return !s.has_value(); }

namespace {

// The state after `trace` from t; nullopt when a step is not enabled.
Step run(const Term& t, const std::vector<int>& trace) {
  State s = t;
  for (int a : trace) {
    Step r = step(s, a);
    if (!r) return not_enabled();
    s = std::move(*r);
  }
  return Step{std::in_place, std::move(s)};
}

}  // namespace

bool is_trace(const Term& t, const std::vector<int>& trace) {
  const Step r = run(t, trace);
  return r && terminated(*r);
}

bool is_partial_trace(const Term& t, const std::vector<int>& trace) {
  // Every residual can still terminate, so each enabled prefix extends.
  return run(t, trace).has_value();
}

std::vector<Move> moves(const State& s) {
  std::vector<Move> out;
  if (!s) return out;
  collect_moves(*s, out);
  std::sort(out.begin(), out.end(), [](const Move& x, const Move& y) { return x.atoms < y.atoms; });
  return out;
}

std::optional<State> apply(const State& s, const Move& m) {
  if (!s) return not_enabled();
  std::vector<int> want = m.atoms;
  std::sort(want.begin(), want.end());
  std::vector<Move> offered = moves(s);
  bool found = std::any_of(offered.begin(), offered.end(), [&](const Move& o) { return o.atoms == want; });
  if (!found || want.empty()) return not_enabled();
  // The atoms of a joint move are independent: fire them in index order.
  State cur = s;
  for (int a : want) {
    Step r = step(cur, a);
    if (!r) return not_enabled();
    cur = std::move(*r);
  }
  return cur;
}

std::vector<std::vector<int>> initial_sets(const Term& t) {
  switch (t.op) {
    case Op::Atom:
      return {{t.atom}};
    case Op::Alt: {
      std::vector<std::vector<int>> out;
      for (const Term& k : t.kids) {
        for (std::vector<int>& s : initial_sets(k)) out.push_back(std::move(s));
      }
      return out;
    }
    case Op::Par: {
      std::vector<std::vector<int>> out{{}};
      for (const Term& k : t.kids) {
        std::vector<std::vector<int>> kid = initial_sets(k);
        std::vector<std::vector<int>> next;
        next.reserve(out.size() * kid.size());
        for (const std::vector<int>& a : out) {
          for (const std::vector<int>& b : kid) {
            std::vector<int> u;
            u.reserve(a.size() + b.size());
            std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(u));
            next.push_back(std::move(u));
          }
        }
        out = std::move(next);
      }
      return out;
    }
    case Op::Seq:
    case Op::Sync:
    case Op::StartAfter:
      if (t.kids.empty()) return {{}};
      return initial_sets(t.kids[0]);
  }
  return {};
}

}  // namespace spaplan::spec
