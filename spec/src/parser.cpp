// Parsers for SPA terms: our infix syntax and the prefix syntax of UxAS files.
//
// Infix grammar (loosest first, all binary operators left-associative):
//
//   term      := alt ( ('S' | 'S[' number ']') alt )*
//   alt       := par ( '+' par )*
//   par       := seq ( '||' seq )*
//   seq       := postfix ( ('.' | '~') postfix )*
//   postfix   := atom ( window | 'within' '(' number ')' )*
//   window    := '_[' number ',' number ']'      absolute window, seconds
//              | '-[' number ',' number ']'      relative window, seconds
//   atom      := objective | '(' term ')'
//   objective := ID | ID '@' ID
//
// `within(T)` is shorthand for `_[0,T]`. It is recognised only in postfix
// position, i.e. right after an objective, a parenthesised term or another
// window, where an identifier could never legally appear; elsewhere `within`
// is an ordinary identifier (a task or vehicle may be called `within`).
//
// Lexical rules:
//  * Whitespace (space, tab, CR, LF, FF, VT) separates tokens and is
//    otherwise insignificant.
//  * An ID is a maximal run of ASCII letters, digits, '_' and '-' that does
//    not start with '-', and never swallows a '_' or '-' that is immediately
//    followed by '['. So `_[` and `-[` always start a window, wherever they
//    appear (`A-[0,5]` is A with a relative window, `p-1` is an id, `a-` is
//    an id), and a '-' that does not continue an id and is not followed by
//    '[' is an invalid character. Windows can only follow a complete term, so
//    the rule is unambiguous.
//  * The lone word `S` is the synchronisation operator, never an id (`S1`,
//    `Sx` are ids). `S` may be followed by `[d]` (whitespace allowed), the
//    delay d in seconds; plain `S` means delay 0.
//  * Numbers (delays, window bounds, within) are scanned as a run of
//    letters, digits, '.', '+' and '-' and must be a non-negative finite
//    decimal such as `5`, `0.25`, `1e+20` (what the printer writes).
//
// UxAS prefix syntax:
//
//   uterm   := uprefix ( ('S' | 'S[' number ']') uprefix )*
//   uprefix := ( 'p'DIGITS | PREFIX uterm+ ')' ) uwindow*
//   PREFIX  := '.(' | '|(' | '+(' | '~('          (no space before '(')
//   uwindow := '_[' number ',' number ']' | '-[' number ',' number ']'
//
// `pDIGITS` names task DIGITS (no vehicle). Windows are in milliseconds in
// UxAS files and are converted to seconds. A prefix operator applies its
// operator as a left fold over its operands; with one operand it is just
// that operand.
//
// AST shape (both syntaxes):
//  * n-ary flattening: an operand is spliced into the node being built iff it
//    has the same operator and no window. For Sync the delays are spliced in
//    order. StartAfter is not associative, so only its *left* operand is
//    spliced: `a ~ b ~ c` = `(a ~ b) ~ c` = StartAfter(a, b, c), read as
//    "b and c may each start once a has started", while `a ~ (b ~ c)` stays
//    nested.
//  * A term that already has a window and gets another one (`A _[0,9]
//    _[1,5]`, `(A _[0,9]) _[1,5]`) is wrapped in a one-kid Seq node that
//    carries the second window. This is the only way the parser produces a
//    node with fewer than two kids.
//  * Atoms are numbered 0, 1, ... in written order.
//  * loc is the term's first character, not counting enclosing parentheses
//    (`(a . b)` starts at `a`); a UxAS prefix term starts at its operator.
//  * Parenthesis / prefix-operator nesting and the height of the resulting
//    tree are both limited to kMaxNesting, so neither the parser nor anything
//    that walks the tree recursively can overflow the stack.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "internal.hpp"
#include "lexer.hpp"
#include "spaplan/spec/parser.hpp"

namespace spaplan::spec {

namespace {

// ---------------------------------------------------------------------------
// Error formatting

constexpr std::size_t kMaxShownLine = 100;  // longer source lines are elided

std::string format_error(const SourceLoc& loc, const std::string& message, const std::string& line) {
  // Show the line (or a slice of it around the column) and a caret.
  std::size_t col0 = loc.column > 0 ? static_cast<std::size_t>(loc.column - 1) : 0;
  col0 = std::min(col0, line.size());
  std::string shown;
  std::size_t caret = col0;
  if (line.size() <= kMaxShownLine) {
    shown = line;
  } else {
    std::size_t start = col0 > kMaxShownLine / 2 ? col0 - kMaxShownLine / 2 : 0;
    std::size_t end = std::min(line.size(), start + kMaxShownLine);
    if (start > 0) shown = "...";
    caret = col0 - start + shown.size();
    shown += line.substr(start, end - start);
    if (end < line.size()) shown += "...";
  }
  std::string marker;
  for (std::size_t i = 0; i < caret; ++i) marker += (i < shown.size() && shown[i] == '\t') ? '\t' : ' ';
  marker += '^';
  return fmt::format("spec:{}:{}: error: {}\n  {}\n  {}", loc.line, loc.column, message, shown, marker);
}

}  // namespace

ParseError::ParseError(SourceLoc loc, std::string message, std::string expected, std::string source_line)
    : std::runtime_error(format_error(loc, message, source_line)),
      loc_(loc),
      message_(std::move(message)),
      expected_(std::move(expected)) {}

using namespace lexer_detail;

namespace {

// ---------------------------------------------------------------------------
// Shared parser machinery

// A parsed term and the height of its tree (0 for an atom).
struct Parsed {
  Term t;
  int h = 0;
};

const std::string kNesting = fmt::format("nesting deeper than {} levels", kMaxNesting);

class ParserBase {
 protected:
  ParserBase(std::string_view text, bool uxas) : lex_(text, uxas) {}

  [[noreturn]] void fail(SourceLoc loc, std::string message, std::string expected) const {
    lex_.fail(loc, std::move(message), std::move(expected));
  }
  [[noreturn]] void fail_expected(const Token& found, const std::string& expected) const {
    fail(found.loc, fmt::format("expected {} but found {}", expected, describe(found, lex_.uxas())), expected);
  }
  [[noreturn]] void fail_nesting(SourceLoc loc) const {
    fail(loc, kNesting, fmt::format("at most {} levels of nesting", kMaxNesting));
  }

  Token expect(Tok kind, const std::string& expected) {
    if (lex_.peek().kind != kind) fail_expected(lex_.peek(), expected);
    return lex_.next();
  }

  // A non-negative finite number; `what` names it in errors.
  double number(const char* what) {
    Token t = lex_.raw_number();
    std::string expected = fmt::format("a non-negative finite {}", what);
    if (t.text.empty()) fail_expected(lex_.peek(), expected);
    double v = 0;
    auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc{} || ptr != t.text.data() + t.text.size() || !std::isfinite(v) || v < 0) {
      fail(t.loc, fmt::format("expected {} but found {}", expected, quoted(t.text)), expected);
    }
    return v + 0.0;  // normalises -0 to 0
  }

  // After a '_[' or '-[' token: "lo , hi ]". `scale` converts to seconds.
  Window window(const Token& open, double scale) {
    Window w;
    w.relative = open.kind == Tok::WinRel;
    w.lo = number("window bound");
    expect(Tok::Comma, "','");
    w.hi = number("window bound");
    expect(Tok::RBracket, "']'");
    if (w.lo > w.hi) {
      fail(open.loc, fmt::format("window lower bound {} is greater than upper bound {}", w.lo, w.hi),
           "a window [lo,hi] with lo <= hi");
    }
    w.lo /= scale;
    w.hi /= scale;
    return w;
  }

  // After 'S': an optional "[ d ]".
  double sync_delay() {
    if (lex_.peek().kind != Tok::LBracket) return 0;
    lex_.next();
    double d = number("delay");
    expect(Tok::RBracket, "']'");
    return d;
  }

  void check_height(int h, SourceLoc loc) const {
    if (h > kMaxNesting) fail_nesting(loc);
  }

  // Puts window w on p; a term that already has one is wrapped (see top).
  void add_window(Parsed& p, const Window& w, SourceLoc loc) const {
    if (!p.t.window) {
      p.t.window = w;
      return;
    }
    Parsed wrap;
    wrap.t.op = Op::Seq;
    wrap.t.loc = p.t.loc;
    wrap.t.window = w;
    wrap.h = p.h + 1;
    check_height(wrap.h, loc);
    wrap.t.kids.push_back(std::move(p.t));
    p = std::move(wrap);
  }

  // lhs OP rhs with n-ary flattening (see top). `loc` is the operator's.
  Parsed combine(Op op, Parsed lhs, Parsed rhs, double delay, SourceLoc loc) const {
    auto flattenable = [op](const Term& t) { return t.op == op && !t.window && t.kids.size() >= 2; };
    Parsed node;
    if (flattenable(lhs.t)) {
      node = std::move(lhs);
      reserve_for_long_run(node.t.kids);
    } else {
      node.t.op = op;
      node.t.loc = lhs.t.loc;
      node.h = lhs.h + 1;
      node.t.kids.push_back(std::move(lhs.t));
    }
    if (op == Op::Sync) node.t.delays.push_back(delay);
    node.t.op_locs.push_back(loc);
    if (op != Op::StartAfter && flattenable(rhs.t)) {
      node.h = std::max(node.h, rhs.h);
      node.t.op_locs.insert(node.t.op_locs.end(), rhs.t.op_locs.begin(), rhs.t.op_locs.end());
      for (Term& k : rhs.t.kids) node.t.kids.push_back(std::move(k));
      if (op == Op::Sync) node.t.delays.insert(node.t.delays.end(), rhs.t.delays.begin(), rhs.t.delays.end());
    } else {
      node.h = std::max(node.h, rhs.h + 1);
      node.t.kids.push_back(std::move(rhs.t));
    }
    check_height(node.h, loc);
    return node;
  }

  // A long run `a . b . c ...` (10 MB specs) would reallocate its kid vector
  // by doubling, touching about twice the memory it finally needs. Once a run
  // is long, grow it to the upper bound of what the rest of the input can
  // hold instead (every further operand needs at least two bytes: an
  // operator and an objective), by at most 9x at a time so that untouched
  // capacity stays bounded.
  void reserve_for_long_run(std::vector<Term>& kids) const {
    constexpr std::size_t kLongRun = 4096;
    if (kids.size() < kLongRun || kids.size() < kids.capacity()) return;
    kids.reserve(kids.size() + std::min(lex_.remaining() / 2 + 1, 8 * kids.size()));
  }

  Parsed make_atom(std::string task, SourceLoc loc) {
    Parsed p;
    p.t.op = Op::Atom;
    p.t.task = std::move(task);
    p.t.loc = loc;
    p.t.atom = next_atom_++;
    return p;
  }

  Lexer lex_;
  int depth_ = 0;  // open parentheses / prefix operators
  int next_atom_ = 0;
};

// ---------------------------------------------------------------------------
// Infix

const std::string kObjective = "an objective or '('";

class InfixParser : ParserBase {
 public:
  explicit InfixParser(std::string_view text) : ParserBase(text, false) {}

  Term parse() {
    Parsed p = term();
    const Token& t = lex_.peek();
    if (t.kind == Tok::RParen) {
      fail(t.loc, "expected an operator or end of input but found unmatched ')'", "an operator or end of input");
    }
    if (t.kind != Tok::End) fail_expected(t, "an operator or end of input");
    return std::move(p.t);
  }

 private:
  Parsed term() {
    Parsed p = alt();
    while (lex_.peek().kind == Tok::S) {
      Token op = lex_.next();
      double d = sync_delay();
      p = combine(Op::Sync, std::move(p), alt(), d, op.loc);
    }
    return p;
  }

  Parsed alt() {
    Parsed p = par();
    while (lex_.peek().kind == Tok::Plus) {
      Token op = lex_.next();
      p = combine(Op::Alt, std::move(p), par(), 0, op.loc);
    }
    return p;
  }

  Parsed par() {
    Parsed p = seq();
    while (lex_.peek().kind == Tok::OrOr) {
      Token op = lex_.next();
      p = combine(Op::Par, std::move(p), seq(), 0, op.loc);
    }
    return p;
  }

  Parsed seq() {
    Parsed p = postfix();
    while (lex_.peek().kind == Tok::Dot || lex_.peek().kind == Tok::Tilde) {
      Token op = lex_.next();
      p = combine(op.kind == Tok::Dot ? Op::Seq : Op::StartAfter, std::move(p), postfix(), 0, op.loc);
    }
    return p;
  }

  Parsed postfix() {
    Parsed p = atom();
    for (;;) {
      const Token& t = lex_.peek();
      if (t.kind == Tok::WinAbs || t.kind == Tok::WinRel) {
        Token open = lex_.next();
        add_window(p, window(open, 1.0), open.loc);
      } else if (t.kind == Tok::Id && t.text == "within") {
        Token kw = lex_.next();
        expect(Tok::LParen, "'(' after 'within'");
        double hi = number("time");
        expect(Tok::RParen, "')'");
        add_window(p, Window{false, 0, hi}, kw.loc);
      } else {
        return p;
      }
    }
  }

  Parsed atom() {
    Token t = lex_.peek();
    if (t.kind == Tok::Id) {
      lex_.next();
      Parsed p = make_atom(std::string(t.text), t.loc);
      if (lex_.peek().kind == Tok::At) {
        lex_.next();
        const Token& v = lex_.peek();
        if (v.kind != Tok::Id) fail_expected(v, "a vehicle after '@'");
        p.t.vehicle = std::string(v.text);
        lex_.next();
      }
      return p;
    }
    if (t.kind == Tok::LParen) {
      lex_.next();
      if (++depth_ > kMaxNesting) fail_nesting(t.loc);
      Parsed p = term();
      const Token& close = lex_.peek();
      if (close.kind == Tok::End) {
        fail(close.loc,
             fmt::format("expected ')' to close the '(' at {}:{} but found end of input", t.loc.line, t.loc.column),
             "')'");
      }
      if (close.kind != Tok::RParen) fail_expected(close, "an operator or ')'");
      lex_.next();
      --depth_;
      return p;
    }
    fail_expected(t, kObjective);
  }
};

// ---------------------------------------------------------------------------
// UxAS prefix syntax

const std::string kUxasTerm = "a UxAS objective (p<digits>) or a prefix operator";

bool is_uxas_atom(std::string_view s) {
  return s.size() >= 2 && s[0] == 'p' && std::all_of(s.begin() + 1, s.end(), is_digit);
}

class UxasParser : ParserBase {
 public:
  explicit UxasParser(std::string_view text) : ParserBase(text, true) {}

  Term parse() {
    Parsed p = chain();
    const Token& t = lex_.peek();
    if (t.kind != Tok::End) fail_expected(t, "'S' or end of input");
    return std::move(p.t);
  }

 private:
  Parsed chain() {
    Parsed p = prefix();
    while (lex_.peek().kind == Tok::S) {
      Token op = lex_.next();
      double d = sync_delay();
      p = combine(Op::Sync, std::move(p), prefix(), d, op.loc);
    }
    return p;
  }

  static bool starts_term(Tok k) {
    return k == Tok::Id || k == Tok::SeqOpen || k == Tok::ParOpen || k == Tok::AltOpen || k == Tok::AfterOpen;
  }

  Parsed prefix() {
    Token t = lex_.peek();
    Parsed p;
    if (t.kind == Tok::Id) {
      if (!is_uxas_atom(t.text)) fail_expected(t, kUxasTerm);
      lex_.next();
      p = make_atom(std::string(t.text.substr(1)), t.loc);
    } else if (starts_term(t.kind)) {
      lex_.next();
      if (++depth_ > kMaxNesting) fail_nesting(t.loc);
      Op op = t.kind == Tok::SeqOpen ? Op::Seq
              : t.kind == Tok::ParOpen ? Op::Par
              : t.kind == Tok::AltOpen ? Op::Alt
                                       : Op::StartAfter;
      p = chain();
      for (;;) {
        const Token& k = lex_.peek();
        if (k.kind == Tok::RParen) break;
        if (k.kind == Tok::End) {
          fail(k.loc,
               fmt::format("expected an operand or ')' to close the '{}' at {}:{} but found end of input", t.text,
                           t.loc.line, t.loc.column),
               "an operand or ')'");
        }
        if (!starts_term(k.kind)) fail_expected(k, "an operand or ')'");
        SourceLoc loc = k.loc;
        p = combine(op, std::move(p), chain(), 0, loc);
      }
      lex_.next();
      --depth_;
      if (p.t.op == op && !p.t.window && p.t.kids.size() >= 2) p.t.loc = t.loc;
    } else {
      fail_expected(t, kUxasTerm);
    }
    while (lex_.peek().kind == Tok::WinAbs || lex_.peek().kind == Tok::WinRel) {
      Token open = lex_.next();
      add_window(p, window(open, 1000.0), open.loc);
    }
    return p;
  }
};

}  // namespace

// ---------------------------------------------------------------------------
// Syntax detection

namespace detail {

Syntax detect_syntax(std::string_view text) {
  std::size_t i = 0;
  auto prefix_op_at = [&](std::size_t j) {
    return j + 1 < text.size() && text[j + 1] == '(' &&
           (text[j] == '.' || text[j] == '|' || text[j] == '+' || text[j] == '~');
  };
  while (i < text.size() && is_space(text[i])) ++i;
  if (i >= text.size()) return Syntax::Infix;
  if (prefix_op_at(i)) return Syntax::Uxas;
  // Otherwise UxAS only if the text is made of p<digits> atoms, S, prefix
  // operators, ')' and bracketed numbers (windows, delays).
  while (i < text.size()) {
    char c = text[i];
    if (is_space(c) || c == ')') {
      ++i;
    } else if (prefix_op_at(i)) {
      i += 2;
    } else if (c == '[' || ((c == '_' || c == '-') && i + 1 < text.size() && text[i + 1] == '[')) {
      std::size_t close = text.find(']', i);
      if (close == std::string_view::npos) return Syntax::Infix;
      i = close + 1;
    } else {
      std::size_t len = id_length(text, i);
      if (len == 0) return Syntax::Infix;
      std::string_view word = text.substr(i, len);
      if (word != "S" && !is_uxas_atom(word)) return Syntax::Infix;
      i += len;
    }
  }
  return Syntax::Uxas;
}

}  // namespace detail

Term parse_infix(std::string_view text) { return InfixParser(text).parse(); }

Term parse_uxas(std::string_view text) { return UxasParser(text).parse(); }

Term parse(std::string_view text, Syntax syntax) {
  if (syntax == Syntax::Auto) syntax = detail::detect_syntax(text);
  return syntax == Syntax::Uxas ? parse_uxas(text) : parse_infix(text);
}

}  // namespace spaplan::spec
