// The SPA abstract syntax: equality, labels and atom enumeration.
//
// Everything here walks terms with an explicit stack, so even hand-built terms
// nested far deeper than the parser allows (kMaxNesting) are safe to compare.

#include "spaplan/spec/ast.hpp"

#include <utility>

namespace spaplan::spec {

bool operator==(const Term& a, const Term& b) {
  std::vector<std::pair<const Term*, const Term*>> todo{{&a, &b}};
  while (!todo.empty()) {
    auto [x, y] = todo.back();
    todo.pop_back();
    if (x->op != y->op || x->atom != y->atom || x->pending_sync != y->pending_sync ||
        x->kids.size() != y->kids.size() || x->task != y->task || x->vehicle != y->vehicle ||
        x->delays != y->delays || x->window != y->window) {
      return false;
    }
    for (std::size_t i = x->kids.size(); i-- > 0;) todo.emplace_back(&x->kids[i], &y->kids[i]);
  }
  return true;
}

const char* op_name(Op op) {
  switch (op) {
    case Op::Atom:
      return "Atom";
    case Op::Alt:
      return "Alt";
    case Op::Par:
      return "Par";
    case Op::Seq:
      return "Seq";
    case Op::Sync:
      return "Sync";
    case Op::StartAfter:
      return "StartAfter";
  }
  return "?";
}

std::string label(const Term& atom) {
  if (atom.vehicle) return atom.task + "@" + *atom.vehicle;
  return atom.task;
}

std::vector<const Term*> atoms(const Term& t) {
  std::vector<const Term*> out;
  std::vector<const Term*> todo{&t};
  while (!todo.empty()) {
    const Term* x = todo.back();
    todo.pop_back();
    if (x->is_atom()) {
      out.push_back(x);
      continue;
    }
    // Push in reverse so the leftmost kid is visited first (written order).
    for (std::size_t i = x->kids.size(); i-- > 0;) todo.push_back(&x->kids[i]);
  }
  return out;
}

int atom_count(const Term& t) {
  int n = 0;
  std::vector<const Term*> todo{&t};
  while (!todo.empty()) {
    const Term* x = todo.back();
    todo.pop_back();
    if (x->is_atom()) {
      ++n;
      continue;
    }
    for (const Term& k : x->kids) todo.push_back(&k);
  }
  return n;
}

}  // namespace spaplan::spec
