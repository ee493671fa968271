// Printing terms: the canonical infix form and an indented tree.
//
// Canonical form:
//  * binary operators with one space on each side: `a + b`, `a || b`,
//    `a . b`, `a ~ b`, `a S b`, `a S[5] b` (plain `S` for delay 0);
//  * a window follows its term after one space: `A@v1 _[0,300]`,
//    `(a . b) -[5,10]`; numbers use the shortest round-trip form ("{}");
//  * a kid is parenthesised iff its operator binds at most as tightly as its
//    parent's (looser, or the same precedence level: `.` inside `~` and vice
//    versa, or a same-operator kid the parser would not have flattened);
//    windowed kids and atoms never need parentheses.
//  * one exception for readability: the compound operands of `S` are always
//    parenthesised, `((A@v1 + A@v2) || B@v3) S (C@v1 || C@v2)`, since `S`
//    separates whole blocks (the paper writes it that way).
//  * Should the result look like UxAS syntax to Syntax::Auto (only
//    p<digits> objectives, `S` and windows), the whole term is wrapped in one
//    pair of parentheses so that parse(print(t)) reads it as infix again.

#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "internal.hpp"
#include "spaplan/spec/parser.hpp"

namespace spaplan::spec {

namespace {

int precedence(Op op) {
  switch (op) {
    case Op::Sync:
      return 0;
    case Op::Alt:
      return 1;
    case Op::Par:
      return 2;
    case Op::Seq:
    case Op::StartAfter:
      return 3;
    case Op::Atom:
      break;
  }
  return 4;
}

std::string window_text(const Window& w) {
  return fmt::format("{}[{},{}]", w.relative ? '-' : '_', w.lo, w.hi);
}

class Printer {
 public:
  std::string out;

  // t as a complete term.
  void term(const Term& t) {
    if (t.window) {
      postfix(t);
    } else {
      body(t);
    }
  }

 private:
  // t ignoring its window.
  void body(const Term& t) {
    if (t.is_atom()) {
      out += label(t);
      return;
    }
    if (t.kids.empty()) {
      out += "()";  // not producible by the parser
      return;
    }
    if (t.kids.size() == 1) {
      term(t.kids[0]);  // not producible without a window
      return;
    }
    for (std::size_t i = 0; i < t.kids.size(); ++i) {
      if (i > 0) separator(t, i - 1);
      kid(t.kids[i], t.op);
    }
  }

  void separator(const Term& t, std::size_t gap) {
    switch (t.op) {
      case Op::Alt:
        out += " + ";
        break;
      case Op::Par:
        out += " || ";
        break;
      case Op::Seq:
        out += " . ";
        break;
      case Op::StartAfter:
        out += " ~ ";
        break;
      case Op::Sync: {
        double d = gap < t.delays.size() ? t.delays[gap] : 0.0;
        if (d == 0) {
          out += " S ";
        } else {
          out += fmt::format(" S[{}] ", d);
        }
        break;
      }
      case Op::Atom:
        break;
    }
  }

  void kid(const Term& k, Op parent) {
    bool plain = k.window || k.is_atom() || k.kids.size() < 2;
    if (plain || (parent != Op::Sync && precedence(k.op) > precedence(parent))) {
      term(k);
      return;
    }
    out += '(';
    body(k);
    out += ')';
  }

  // A term with a postfix window (or, without one, a parenthesised term).
  void postfix(const Term& t) {
    if (t.is_atom()) {
      out += label(t);
    } else if (t.kids.size() == 1 && t.window) {
      // A wrapper carrying a second window: its kid prints at postfix level.
      postfix(t.kids[0]);
    } else {
      out += '(';
      body(t);
      out += ')';
    }
    if (t.window) {
      out += ' ';
      out += window_text(*t.window);
    }
  }
};

void tree(const Term& t, std::size_t indent, std::string& out) {
  out.append(2 * indent, ' ');
  out += op_name(t.op);
  if (t.is_atom()) out += fmt::format(" {} #{}", label(t), t.atom);
  if (t.op == Op::Sync) out += fmt::format(" delays [{}]", fmt::join(t.delays, ", "));
  if (t.window) out += " " + window_text(*t.window);
  if (t.pending_sync) out += " pending";
  out += '\n';
  for (const Term& k : t.kids) tree(k, indent + 1, out);
}

}  // namespace

std::string print(const Term& t) {
  Printer p;
  p.term(t);
  if (detail::detect_syntax(p.out) == Syntax::Uxas) return "(" + p.out + ")";
  return std::move(p.out);
}

std::string print_tree(const Term& t) {
  std::string out;
  tree(t, 0, out);
  return out;
}

std::string describe_window(const Term& node, const Window& w, WindowFrom from, SourceLoc at) {
  Term bare = node;
  bare.window.reset();
  std::string text = print(bare);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  std::string measured;
  switch (from) {
    case WindowFrom::MissionStart:
      if (w.relative) measured = " (nothing precedes it: measured from the mission start)";
      break;
    case WindowFrom::EndOf:
      measured = fmt::format(" (measured from the end of what precedes the operator at {}:{})", at.line, at.column);
      break;
    case WindowFrom::StartOf:
      measured = fmt::format(" (measured from the start of what precedes `~` at {}:{})", at.line, at.column);
      break;
  }
  return fmt::format("window {}[{},{}] on `{}` at {}:{}{}", w.relative ? '-' : '_', w.lo, w.hi, text, node.loc.line,
                     node.loc.column, measured);
}

}  // namespace spaplan::spec
