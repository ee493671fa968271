// Semantics tests: single steps, traces, joint (synchronized) moves, and an
// exhaustive comparison against an independent partial-order reference.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <vector>

#include "spaplan/testing/terms.hpp"
#include "spaplan/spec/parser.hpp"
#include "spaplan/spec/semantics.hpp"

using namespace spaplan::spec;
using spaplan::testing::shape;
// Note: call spaplan::spec::apply qualified; with a std::optional argument an
// unqualified apply(...) finds std::apply by ADL.

namespace {

using Trace = std::vector<int>;
using Traces = std::set<Trace>;

// All complete traces, by depth-first search over enabled()/step().
void explore(const State& s, Trace& prefix, Traces& out) {
  if (terminated(s)) {
    out.insert(prefix);
    return;
  }
  std::vector<int> en = enabled(s);
  if (en.empty()) throw std::logic_error("deadlock in a non-terminated state");
  for (int a : en) {
    std::optional<State> r = step(s, a);
    if (!r) throw std::logic_error("enabled atom cannot step");
    prefix.push_back(a);
    explore(*r, prefix, out);
    prefix.pop_back();
  }
}

Traces traces_of(const Term& t) {
  Traces out;
  Trace prefix;
  explore(State{t}, prefix, out);
  return out;
}

// ---------------------------------------------------------------------------
// Reference semantics, independent of the implementation: a complete trace is
// a linearization of the atoms chosen by one resolution of every `+`,
// respecting the precedence order of the term:
//   Seq / Sync (k1..kn): every chosen atom of ki precedes every chosen atom
//                        of k(i+1);
//   StartAfter (k1..kn): each chosen atom of kj (j >= 2) comes after the
//                        first chosen atom of k1;
//   Par: no constraint between kids; Alt: only the chosen branch counts.

std::vector<std::vector<int>> selections(const Term& t) {
  if (t.is_atom()) return {{t.atom}};
  std::vector<std::vector<int>> out;
  if (t.op == Op::Alt) {
    for (const Term& k : t.kids) {
      for (auto& s : selections(k)) out.push_back(s);
    }
    return out;
  }
  out = {{}};
  for (const Term& k : t.kids) {
    std::vector<std::vector<int>> next;
    for (const auto& a : out) {
      for (const auto& b : selections(k)) {
        std::vector<int> u = a;
        u.insert(u.end(), b.begin(), b.end());
        next.push_back(u);
      }
    }
    out = next;
  }
  return out;
}

// pos[a] = position of atom a in the trace, -1 when not chosen.
int min_pos(const Term& t, const std::vector<int>& pos) {
  if (t.is_atom()) return pos[t.atom];
  int m = -1;
  for (const Term& k : t.kids) {
    int p = min_pos(k, pos);
    if (p >= 0 && (m < 0 || p < m)) m = p;
  }
  return m;
}
int max_pos(const Term& t, const std::vector<int>& pos) {
  if (t.is_atom()) return pos[t.atom];
  int m = -1;
  for (const Term& k : t.kids) m = std::max(m, max_pos(k, pos));
  return m;
}

bool respects(const Term& t, const std::vector<int>& pos) {
  if (t.is_atom()) return true;
  for (const Term& k : t.kids) {
    if (min_pos(k, pos) >= 0 && !respects(k, pos)) return false;
  }
  switch (t.op) {
    case Op::Seq:
    case Op::Sync:
      for (std::size_t i = 0; i + 1 < t.kids.size(); ++i) {
        if (max_pos(t.kids[i], pos) > min_pos(t.kids[i + 1], pos)) return false;
      }
      return true;
    case Op::StartAfter:
      for (std::size_t j = 1; j < t.kids.size(); ++j) {
        if (min_pos(t.kids[j], pos) < min_pos(t.kids[0], pos)) return false;
      }
      return true;
    default:
      return true;
  }
}

Traces reference_traces(const Term& t) {
  Traces out;
  int n = atom_count(t);
  for (std::vector<int> sel : selections(t)) {
    std::sort(sel.begin(), sel.end());
    do {
      std::vector<int> pos(n, -1);
      for (std::size_t i = 0; i < sel.size(); ++i) pos[sel[i]] = static_cast<int>(i);
      if (respects(t, pos)) out.insert(sel);
    } while (std::next_permutation(sel.begin(), sel.end()));
  }
  return out;
}

// All complete runs of joint moves, each flattened into a trace (the atoms
// of a move in index order), plus checks on every state visited.
void explore_moves(const State& s, Trace& prefix, std::vector<Trace>& out) {
  if (terminated(s)) {
    out.push_back(prefix);
    return;
  }
  std::vector<Move> ms = moves(s);
  if (ms.empty()) throw std::logic_error("no moves in a non-terminated state");
  for (const Move& m : ms) {
    if (m.atoms.empty() || !std::is_sorted(m.atoms.begin(), m.atoms.end())) throw std::logic_error("bad move");
    if (!m.synchronized && m.atoms.size() != 1) throw std::logic_error("unsynchronized joint move");
    std::optional<State> r = spaplan::spec::apply(s, m);
    if (!r) throw std::logic_error("offered move cannot be applied");
    std::size_t n = prefix.size();
    prefix.insert(prefix.end(), m.atoms.begin(), m.atoms.end());
    explore_moves(*r, prefix, out);
    prefix.resize(n);
  }
}

Move mv(std::vector<int> atoms, bool sync) { return Move{std::move(atoms), sync}; }

bool same_moves(const std::vector<Move>& a, const std::vector<Move>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].atoms != b[i].atoms || a[i].synchronized != b[i].synchronized) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("single steps", "[semantics]") {
  Term t = parse("A . B");
  State s = t;
  CHECK(enabled(s) == std::vector<int>{0});
  CHECK(!step(s, 1));
  CHECK(!step(s, 7));
  std::optional<State> r = step(s, 0);
  REQUIRE(r);
  REQUIRE(r->has_value());
  CHECK(shape(**r) == "B#1");
  std::optional<State> r2 = step(*r, 1);
  REQUIRE(r2);
  CHECK(terminated(*r2));
  CHECK(enabled(*r2).empty());
  CHECK(!step(*r2, 1));
  CHECK(!terminated(s));
}

TEST_CASE("traces of (A@v1 + A@v2) || B@v3 . C@v1", "[semantics]") {
  Term t = parse("(A@v1 + A@v2) || B@v3 . C@v1");
  REQUIRE(shape(t) == "Par(Alt(A@v1#0,A@v2#1),Seq(B@v3#2,C@v1#3))");
  CHECK(enabled(State{t}) == std::vector<int>{0, 1, 2});
  Traces expected{{0, 2, 3}, {2, 0, 3}, {2, 3, 0}, {1, 2, 3}, {2, 1, 3}, {2, 3, 1}};
  CHECK(traces_of(t) == expected);
  CHECK(is_trace(t, {2, 1, 3}));
  CHECK(!is_trace(t, {2, 1}));
  CHECK(!is_trace(t, {0, 1, 2, 3}));  // both alternatives
  CHECK(!is_trace(t, {3, 2, 0}));
  CHECK(is_partial_trace(t, {2, 1}));
  CHECK(is_partial_trace(t, {}));
  CHECK(!is_partial_trace(t, {3}));
  CHECK(!is_partial_trace(t, {0, 1}));
  // After A@v1 the choice is resolved.
  std::optional<State> r = step(State{t}, 0);
  REQUIRE(r);
  CHECK(shape(**r) == "Seq(B@v3#2,C@v1#3)");
}

TEST_CASE("traces of the paper examples", "[semantics]") {
  Term t = parse("((A@v1 + A@v2) || B@v3) . (C@v1 + C@v2 + C@v3)");
  Traces tr = traces_of(t);
  CHECK(tr.size() == 2 * 2 * 3);
  CHECK(tr.count({0, 2, 4}));
  CHECK(tr.count({2, 1, 5}));
  CHECK(!tr.count({0, 4, 2}));
  Term u = parse("((A@v1 + A@v2) || B@v3) S (C@v1 || C@v2 || C@v3)");
  CHECK(traces_of(u).size() == 2 * 2 * 6);  // S orders like '.'
  CHECK(traces_of(u) == reference_traces(u));
}

TEST_CASE("StartAfter", "[semantics]") {
  Term t = parse("A ~ B");
  CHECK(enabled(State{t}) == std::vector<int>{0});
  CHECK(traces_of(t) == Traces{{0, 1}});
  Term u = parse("(A . B) ~ C");
  CHECK(traces_of(u) == Traces{{0, 1, 2}, {0, 2, 1}});
  std::optional<State> r = step(State{u}, 0);
  REQUIRE(r);
  CHECK(shape(**r) == "Par(B#1,C#2)");
  // n-ary: B and C each after A started.
  Term v = parse("(A . D) ~ B ~ C");
  CHECK(traces_of(v) == reference_traces(v));
  CHECK(traces_of(v).count({0, 3, 2, 1}));
  // nested: C after B started.
  Term w = parse("A ~ (B ~ C)");
  CHECK(traces_of(w) == Traces{{0, 1, 2}});
  Term x = parse("(A || D) ~ (B . E ~ C)");
  CHECK(traces_of(x) == reference_traces(x));
}

TEST_CASE("windows on residuals", "[semantics]") {
  Term t = parse("(A . B . C) _[0,10] || D");
  std::optional<State> r = step(State{t}, 0);
  REQUIRE(r);
  CHECK(shape(**r) == "Par(Seq(B#1,C#2){_0,10},D#3)");  // surviving node keeps it
  r = step(*r, 1);
  REQUIRE(r);
  CHECK(shape(**r) == "Par(C#2,D#3)");  // collapsed node drops it
  Term u = parse("(A _[1,2] + B) -[0,5] . C");
  r = step(State{u}, 0);
  REQUIRE(r);
  CHECK(shape(**r) == "C#2");
  r = step(State{parse("(A . B _[1,2]) . C")}, 0);
  REQUIRE(r);
  CHECK(shape(**r) == "Seq(B#1{_1,2},C#2)");  // kids keep their own
}

TEST_CASE("S marks the next block pending", "[semantics][sync]") {
  Term t = parse("A S[5] B . C S D");
  REQUIRE(shape(t) == "Sync[5,0](A#0,Seq(B#1,C#2),D#3)");
  std::optional<State> r = step(State{t}, 0);
  REQUIRE(r);
  CHECK(shape(**r) == "Sync[0](Seq(B#1,C#2)*,D#3)");
  CHECK(enabled(*r) == std::vector<int>{1});
  CHECK(same_moves(moves(*r), {mv({1}, true)}));
  std::optional<State> r2 = step(*r, 1);
  REQUIRE(r2);
  CHECK(shape(**r2) == "Sync[0](C#2,D#3)");  // a block that has started is not pending
  std::optional<State> r3 = step(*r2, 2);
  REQUIRE(r3);
  CHECK(shape(**r3) == "D#3*");
  CHECK(same_moves(moves(*r3), {mv({3}, true)}));
  std::optional<State> r4 = spaplan::spec::apply(*r3, mv({3}, true));
  REQUIRE(r4);
  CHECK(terminated(*r4));
}

TEST_CASE("joint moves of (a || b) S (c || (d . e))", "[semantics][sync]") {
  Term t = parse("(a || b) S (c || (d . e))");
  State s = t;
  CHECK(same_moves(moves(s), {mv({0}, false), mv({1}, false)}));
  CHECK(initial_sets(t.kids[1]) == std::vector<std::vector<int>>{{2, 3}});
  std::optional<State> r = spaplan::spec::apply(s, mv({0}, false));
  REQUIRE(r);
  CHECK(!spaplan::spec::apply(*r, mv({0}, false)));
  CHECK(!spaplan::spec::apply(*r, mv({2}, false)));
  r = spaplan::spec::apply(*r, mv({1}, false));
  REQUIRE(r);
  CHECK(shape(**r) == "Par(c#2,Seq(d#3,e#4))*");
  CHECK(same_moves(moves(*r), {mv({2, 3}, true)}));
  CHECK(enabled(*r) == std::vector<int>{2, 3});  // single steps ignore the flag
  CHECK(!spaplan::spec::apply(*r, mv({2}, false)));
  CHECK(!spaplan::spec::apply(*r, mv({3}, true)));
  r = spaplan::spec::apply(*r, mv({3, 2}, true));  // atom order in the request does not matter
  REQUIRE(r);
  CHECK(shape(**r) == "e#4");
  CHECK(same_moves(moves(*r), {mv({4}, false)}));
  r = spaplan::spec::apply(*r, mv({4}, false));
  REQUIRE(r);
  CHECK(terminated(*r));
  CHECK(moves(*r).empty());
  CHECK(!spaplan::spec::apply(*r, mv({4}, false)));
}

TEST_CASE("joint moves: choices, nesting in Par, windows", "[semantics][sync]") {
  Term t = parse("a S ((b + c) || d . e)");
  std::optional<State> r = spaplan::spec::apply(State{t}, mv({0}, false));
  REQUIRE(r);
  CHECK(same_moves(moves(*r), {mv({1, 3}, true), mv({2, 3}, true)}));
  std::optional<State> r2 = spaplan::spec::apply(*r, mv({2, 3}, true));
  REQUIRE(r2);
  CHECK(shape(**r2) == "e#4");

  // A pending block inside a Par offers only its joint moves; the other
  // branch offers its own.
  Term u = parse("(a S (b || c)) || d . f");
  r = spaplan::spec::apply(State{u}, mv({0}, false));
  REQUIRE(r);
  CHECK(shape(**r) == "Par(Par(b#1,c#2)*,Seq(d#3,f#4))");
  CHECK(same_moves(moves(*r), {mv({1, 2}, true), mv({3}, false)}));
  r = spaplan::spec::apply(*r, mv({3}, false));
  REQUIRE(r);
  CHECK(same_moves(moves(*r), {mv({1, 2}, true), mv({4}, false)}));

  // Chained S inside a windowed block.
  Term v = parse("a S (b S c) _[0,9]");
  r = spaplan::spec::apply(State{v}, mv({0}, false));
  REQUIRE(r);
  CHECK(shape(**r) == "Sync[0](b#1,c#2){_0,9}*");
  r = spaplan::spec::apply(*r, mv({1}, true));
  REQUIRE(r);
  CHECK(shape(**r) == "c#2*");

  CHECK(initial_sets(parse("(a + b . c) || (d ~ e) || f S g")) ==
        std::vector<std::vector<int>>{{0, 3, 5}, {1, 3, 5}});
  CHECK(initial_sets(parse("a")) == std::vector<std::vector<int>>{{0}});
}

TEST_CASE("atom indices are preserved for repeated labels", "[semantics]") {
  Term t = parse("A . A || A");
  CHECK(enabled(State{t}) == std::vector<int>{0, 2});
  CHECK(traces_of(t) == Traces{{0, 1, 2}, {0, 2, 1}, {2, 0, 1}});
}

TEST_CASE("1 MB sequence: one step", "[semantics][limits]") {
  std::string s;
  while (s.size() < (1u << 20)) s += "A . ";
  s += "A";
  Term t = parse(s);
  CHECK(enabled(State{t}) == std::vector<int>{0});
  std::optional<State> r = step(State{t}, 0);
  REQUIRE(r);
  CHECK((**r).kids.size() == t.kids.size() - 1);
}

TEST_CASE("traces equal linearizations of the precedence order", "[semantics][property]") {
  rc::prop("small random terms", [] {
    Term t = spaplan::testing::random_canonical(*rc::gen::inRange(1, 7));
    RC_PRE(atom_count(t) <= 7);
    RC_LOG() << print(t) << "\n";
    Traces got = traces_of(t);
    Traces want = reference_traces(t);
    RC_ASSERT(got == want);
    for (const Trace& tr : want) RC_ASSERT(is_trace(t, tr));
  });
  rc::prop("random sequences of atoms", [] {
    Term t = spaplan::testing::random_canonical(*rc::gen::inRange(1, 7));
    RC_PRE(atom_count(t) <= 7);
    Traces want = reference_traces(t);
    int n = atom_count(t);
    auto seq = *rc::gen::container<std::vector<int>>(rc::gen::inRange(0, n + 1));
    RC_ASSERT(is_trace(t, seq) == (want.count(seq) > 0));
    bool prefix = std::any_of(want.begin(), want.end(), [&](const Trace& w) {
      return w.size() >= seq.size() && std::equal(seq.begin(), seq.end(), w.begin());
    });
    RC_ASSERT(is_partial_trace(t, seq) == prefix);
  });
  rc::prop("joint-move runs are traces", [] {
    Term t = spaplan::testing::random_canonical(*rc::gen::inRange(1, 7));
    RC_PRE(atom_count(t) <= 7);
    std::vector<Trace> runs;
    Trace prefix;
    explore_moves(State{t}, prefix, runs);
    Traces all = traces_of(t);
    for (const Trace& r : runs) RC_ASSERT(all.count(r) > 0);
    // Without S, joint moves are exactly the single steps.
    bool has_sync = false;
    std::vector<const Term*> todo{&t};
    while (!todo.empty()) {
      const Term* x = todo.back();
      todo.pop_back();
      has_sync = has_sync || x->op == Op::Sync;
      for (const Term& k : x->kids) todo.push_back(&k);
    }
    if (!has_sync) RC_ASSERT(Traces(runs.begin(), runs.end()) == all);
  });
}
