// SPA terms for the tests: building terms by hand, a compact shape string,
// and random term generators for rapidcheck properties.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "spaplan/spec/ast.hpp"
#include "spaplan/spec/parser.hpp"

namespace spaplan::spec {
// Lets Catch and rapidcheck show terms in failure messages.
inline std::ostream& operator<<(std::ostream& os, const Term& t) { return os << print_tree(t); }
}  // namespace spaplan::spec

namespace spaplan::testing {

using spec::Op;
using spec::Term;
using spec::Window;

inline Term atom(std::string task, std::optional<std::string> vehicle = std::nullopt) {
  Term t;
  t.op = Op::Atom;
  t.task = std::move(task);
  t.vehicle = std::move(vehicle);
  return t;
}

inline Term node(Op op, std::vector<Term> kids, std::vector<double> delays = {}) {
  Term t;
  t.op = op;
  t.kids = std::move(kids);
  if (op == Op::Sync && delays.empty()) delays.assign(t.kids.size() - 1, 0.0);
  t.delays = std::move(delays);
  return t;
}

inline Term windowed(Term t, bool relative, double lo, double hi) {
  t.window = Window{relative, lo, hi};
  return t;
}

// Numbers the atoms 0, 1, ... in written order.
inline void renumber(Term& t, int& next) {
  if (t.is_atom()) {
    t.atom = next++;
    return;
  }
  for (Term& k : t.kids) renumber(k, next);
}
inline Term numbered(Term t) {
  int next = 0;
  renumber(t, next);
  return t;
}

// Compact structure: Seq(Par(Alt(A@v1#0,A@v2#1),B@v3#2),...); windows as
// `{_0,300}`, Sync delays as `Sync[0,5](...)`, pending blocks marked `*`.
inline std::string shape(const Term& t) {
  std::string s;
  if (t.is_atom()) {
    s = fmt::format("{}#{}", spec::label(t), t.atom);
  } else {
    s = spec::op_name(t.op);
    if (t.op == Op::Sync) {
      s += "[";
      for (std::size_t i = 0; i < t.delays.size(); ++i) s += (i ? "," : "") + fmt::format("{}", t.delays[i]);
      s += "]";
    }
    s += "(";
    for (std::size_t i = 0; i < t.kids.size(); ++i) s += (i ? "," : "") + shape(t.kids[i]);
    s += ")";
  }
  if (t.window) s += fmt::format("{{{}{},{}}}", t.window->relative ? '-' : '_', t.window->lo, t.window->hi);
  if (t.pending_sync) s += "*";
  return s;
}

// Applies the parser's flattening rule bottom-up: a kid with the same
// operator and no window is spliced into its parent (for StartAfter only the
// first kid), Sync delays concatenated in order.
inline Term normalized(const Term& t) {
  if (t.is_atom()) return t;
  Term r = t;
  r.kids.clear();
  r.delays.clear();
  for (std::size_t i = 0; i < t.kids.size(); ++i) {
    Term k = normalized(t.kids[i]);
    if (i > 0 && t.op == Op::Sync) r.delays.push_back(t.delays[i - 1]);
    bool splice = k.op == t.op && !k.window && k.kids.size() >= 2 && (t.op != Op::StartAfter || i == 0);
    if (splice) {
      for (Term& kk : k.kids) r.kids.push_back(std::move(kk));
      r.delays.insert(r.delays.end(), k.delays.begin(), k.delays.end());
    } else {
      r.kids.push_back(std::move(k));
    }
  }
  return r;
}

// ---------------------------------------------------------------------------
// Random terms (call inside a rapidcheck property).

inline double random_number() {
  switch (*rc::gen::inRange(0, 6)) {
    case 0:
      return 0;
    case 1:
      return *rc::gen::inRange(0, 1000);
    case 2:
      return *rc::gen::inRange(0, 1000000) / 1000.0;
    case 3:
      return *rc::gen::element(0.1, 1.0 / 3.0, 1e-7, 1e20, 123456.789, 2.5e-300, 1.7976931348623157e308);
    default:
      return *rc::gen::inRange(0, 100) / 7.0;
  }
}

inline Window random_window() {
  double a = random_number();
  double b = random_number();
  return Window{*rc::gen::arbitrary<bool>(), std::min(a, b), std::max(a, b)};
}

inline Term random_atom(bool uxas_names = false) {
  if (uxas_names) return atom(*rc::gen::element<std::string>("1", "2", "1009", "42"));
  std::string task = *rc::gen::element<std::string>("A", "B", "C", "1009", "p-1", "S1", "Sx", "within", "_t",
                                                    "a-", "x_y", "p1", "p22", "T0");
  std::optional<std::string> vehicle;
  if (*rc::gen::inRange(0, 3) == 0) vehicle = *rc::gen::element<std::string>("v1", "v2", "S2", "uav-3", "within");
  return atom(std::move(task), std::move(vehicle));
}

struct GenOptions {
  bool windows = true;
  bool uxas_names = false;  // tasks that are all digits, no vehicles
  std::vector<Op> ops{Op::Alt, Op::Par, Op::Seq, Op::Sync, Op::StartAfter};
};

// A random term with at most `budget` atoms (not normalised, not numbered).
inline Term random_term(int budget, const GenOptions& o = {}) {
  Term t;
  if (budget <= 1 || *rc::gen::inRange(0, 4) == 0) {
    t = random_atom(o.uxas_names);
  } else {
    Op op = *rc::gen::elementOf(o.ops);
    int n = *rc::gen::inRange(2, std::min(budget, 4) + 1);
    t.op = op;
    for (int i = 0; i < n; ++i) t.kids.push_back(random_term(std::max(1, budget / n), o));
    if (op == Op::Sync) {
      for (int i = 0; i + 1 < n; ++i) t.delays.push_back(*rc::gen::inRange(0, 3) == 0 ? random_number() : 0.0);
    }
  }
  if (o.windows && *rc::gen::inRange(0, 5) == 0) {
    t.window = random_window();
    if (*rc::gen::inRange(0, 4) == 0) {  // a second window: the parser's one-kid wrapper
      Term wrap;
      wrap.op = Op::Seq;
      wrap.kids.push_back(std::move(t));
      wrap.window = random_window();
      t = std::move(wrap);
    }
  }
  return t;
}

// A random term in the parser's canonical shape (flattened, numbered).
inline Term random_canonical(int budget, const GenOptions& o = {}) { return numbered(normalized(random_term(budget, o))); }

}  // namespace spaplan::testing
