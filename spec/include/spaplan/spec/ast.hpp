// The abstract syntax of Synchronized Process Algebra (SPA) mission terms.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace spaplan::spec {

// 1-based line and column of a character in the source text.
struct SourceLoc {
  int line = 1;
  int column = 1;
  std::size_t offset = 0;
  friend bool operator==(const SourceLoc&, const SourceLoc&) = default;
};

enum class Op {
  Atom,        // TASK or TASK@VEHICLE
  Alt,         // p + q
  Par,         // p || q
  Seq,         // p . q
  Sync,        // p S[d] q
  StartAfter,  // p ~ q   (q may start once p has started; issue 6)
};

// A time window on a subterm (issue 6): `_[a,b]` absolute, `-[a,b]` relative.
struct Window {
  bool relative = false;
  double lo = 0;
  double hi = 0;
  friend bool operator==(const Window&, const Window&) = default;
};

// A term. Associative operators are n-ary: the parser flattens `a . b . c`
// and `a . (b . c)` into one Seq node with three kids, so the canonical form
// has no redundant parentheses and parse(print(t)) == t holds structurally.
// Sync keeps one delay per gap: delays[i] sits between kids[i] and kids[i+1].
struct Term {
  Op op = Op::Atom;
  // Atom only.
  std::string task;
  std::optional<std::string> vehicle;  // nullopt: bare TASK, any eligible vehicle
  int atom = -1;                       // index of the atom in written order, from 0
  // Operators only.
  std::vector<Term> kids;
  std::vector<double> delays;  // Sync only, kids.size() - 1 entries
  std::optional<Window> window;
  // Residual states only (never set by the parser): this term is the block
  // after an `S` whose left side has terminated, so its initial atoms must
  // start as one joint move. The single-step semantics ignores the flag.
  bool pending_sync = false;
  SourceLoc loc;  // where the term starts in the source (not compared)
  // Operators only: where the operator between kids[i] and kids[i+1] is
  // written (for messages that name one gap; not compared; may be empty
  // for terms built in code).
  std::vector<SourceLoc> op_locs;

  bool is_atom() const { return op == Op::Atom; }
  // Structural equality; ignores source locations.
  friend bool operator==(const Term& a, const Term& b);
};

// The operator's name as print_tree writes it ("Atom", "Alt", ..., "StartAfter").
const char* op_name(Op op);

// Objective label "TASK@VEHICLE" or "TASK".
std::string label(const Term& atom);

// The atoms of a term in written order (pointers into the term).
std::vector<const Term*> atoms(const Term& t);

// Number of atoms; atoms are numbered 0..count-1.
int atom_count(const Term& t);

}  // namespace spaplan::spec
