// Parsers for the infix syntax (ours) and the prefix syntax of UxAS files.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "spaplan/spec/ast.hpp"

namespace spaplan::spec {

enum class Syntax { Infix, Uxas, Auto };

// A parse error with its location, the offending line, a caret under the
// column and what was expected there. what() is the full multi-line message:
//   spec:1:9: error: expected an objective or '(' but found ')'
//     A@v1 + )
//            ^
class ParseError : public std::runtime_error {
 public:
  ParseError(SourceLoc loc, std::string message, std::string expected, std::string source_line);
  const SourceLoc& loc() const { return loc_; }
  const std::string& expected() const { return expected_; }
  const std::string& message() const { return message_; }

 private:
  SourceLoc loc_;
  std::string message_;
  std::string expected_;
};

// Deepest parenthesis/operator nesting accepted; deeper input is a ParseError
// (never a stack overflow).
inline constexpr int kMaxNesting = 1000;

// Parses a term. Atoms are numbered in written order. Auto picks UxAS syntax
// when the text uses prefix operators `.(`, `|(`, `+(`, `~(` or `p<digits>`
// atoms only, infix otherwise.
Term parse(std::string_view text, Syntax syntax = Syntax::Auto);
Term parse_infix(std::string_view text);
Term parse_uxas(std::string_view text);

// Canonical infix form with minimal parentheses: parse(print(t)) == t.
std::string print(const Term& t);

// An indented tree, one node per line, for `spaplan parse`.
std::string print_tree(const Term& t);

// What a relative window is measured from (docs/semantics.md, "Timing
// constraints"): the mission start when nothing precedes its term, else the
// end (`.`, `S`) or the start (`~`) of what precedes the operator at `at`.
enum class WindowFrom { MissionStart, EndOf, StartOf };
// The window `w` on `node` as messages name it, e.g. "window -[0,5] on `b`
// at 1:5 (measured from the end of what precedes the operator at 1:3)"; the
// term is printed without its window and cut to 40 characters.
std::string describe_window(const Term& node, const Window& w, WindowFrom from, SourceLoc at);

}  // namespace spaplan::spec
