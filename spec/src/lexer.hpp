// The spec's characters, tokens and lexer (parser.cpp), shared by its infix
// and UxAS prefix parsers. Private to spec/.
#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "internal.hpp"
#include "spaplan/spec/parser.hpp"

namespace spaplan::spec::lexer_detail {

// ---------------------------------------------------------------------------
// Characters

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
inline bool is_id_start(char c) { return is_alpha(c) || is_digit(c) || c == '_'; }
inline bool is_id_char(char c) { return is_id_start(c) || c == '-'; }
inline bool is_number_char(char c) { return is_alpha(c) || is_digit(c) || c == '.' || c == '+' || c == '-'; }

// Length of the id starting at text[i] (0 if none starts there).
inline std::size_t id_length(std::string_view text, std::size_t i) {
  auto glued_window = [&](std::size_t j) {
    return (text[j] == '_' || text[j] == '-') && j + 1 < text.size() && text[j + 1] == '[';
  };
  if (i >= text.size() || !is_id_start(text[i]) || glued_window(i)) return 0;
  std::size_t j = i + 1;
  while (j < text.size() && is_id_char(text[j]) && !glued_window(j)) ++j;
  return j - i;
}

inline std::string line_of(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t start = 0;
  if (offset > 0) {
    std::size_t nl = text.rfind('\n', offset - 1);
    if (nl != std::string_view::npos) start = nl + 1;
  }
  std::size_t end = text.find('\n', offset);
  if (end == std::string_view::npos) end = text.size();
  if (end > start && text[end - 1] == '\r') --end;
  return std::string(text.substr(start, end - start));
}

// ---------------------------------------------------------------------------
// Tokens

enum class Tok {
  Id,
  S,
  At,
  Plus,
  OrOr,
  Dot,
  Tilde,
  LParen,
  RParen,
  LBracket,
  RBracket,
  Comma,
  WinAbs,     // _[
  WinRel,     // -[
  SeqOpen,    // .(   UxAS only
  ParOpen,    // |(   UxAS only
  AltOpen,    // +(   UxAS only
  AfterOpen,  // ~(   UxAS only
  End,
  Bad,
};

struct Token {
  Tok kind = Tok::End;
  std::string_view text;
  SourceLoc loc;
};

inline std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  if (s.size() > kMax) return fmt::format("'{}...'", s.substr(0, kMax));
  return fmt::format("'{}'", s);
}

inline std::string describe(const Token& t, bool uxas) {
  switch (t.kind) {
    case Tok::End:
      return "end of input";
    case Tok::Bad: {
      unsigned char c = static_cast<unsigned char>(t.text[0]);
      if (c == '|' && !uxas) return "invalid character '|' (parallel composition is '||')";
      if (c >= 0x21 && c < 0x7f) return fmt::format("invalid character '{}'", t.text[0]);
      return fmt::format("invalid byte 0x{:02X}", static_cast<unsigned>(c));
    }
    default:
      return quoted(t.text);
  }
}

class Lexer {
 public:
  Lexer(std::string_view text, bool uxas) : text_(text), uxas_(uxas) {}

  std::string_view text() const { return text_; }
  bool uxas() const { return uxas_; }
  std::size_t remaining() const { return text_.size() - pos_; }

  const Token& peek() {
    if (!buf_) buf_ = lex();
    return *buf_;
  }
  Token next() {
    Token t = peek();
    buf_.reset();
    return t;
  }

  // Scans a raw number (see the file comment). Must not be called while a
  // token is buffered. Returns an empty text when no number starts here.
  Token raw_number() {
    skip_space();
    Token t;
    t.loc = here();
    std::size_t j = pos_;
    while (j < text_.size() && is_number_char(text_[j])) ++j;
    t.kind = Tok::Id;
    t.text = text_.substr(pos_, j - pos_);
    advance(j - pos_);
    if (!t.text.empty()) last_end_ = here();
    return t;
  }

  [[noreturn]] void fail(SourceLoc loc, std::string message, std::string expected) const {
    throw ParseError(loc, std::move(message), std::move(expected), line_of(text_, loc.offset));
  }

 private:
  SourceLoc here() const { return SourceLoc{line_, col_, pos_}; }

  void advance(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k, ++pos_) {
      if (text_[pos_] == '\n') {
        ++line_;
        col_ = 1;
      } else {
        ++col_;
      }
    }
  }

  void skip_space() {
    std::size_t j = pos_;
    while (j < text_.size() && is_space(text_[j])) ++j;
    advance(j - pos_);
  }

  Token make(Tok kind, std::size_t len) {
    Token t{kind, text_.substr(pos_, len), here()};
    advance(len);
    last_end_ = here();
    return t;
  }

  Token lex() {
    skip_space();
    if (pos_ >= text_.size()) return Token{Tok::End, {}, last_end_};
    char c = text_[pos_];
    char n = pos_ + 1 < text_.size() ? text_[pos_ + 1] : '\0';
    static constexpr std::pair<char, Tok> kPunctuation[] = {{'(', Tok::LParen},   {')', Tok::RParen}, {'[', Tok::LBracket},
                                                            {']', Tok::RBracket}, {',', Tok::Comma},  {'@', Tok::At}};
    for (const auto& [ch, kind] : kPunctuation)
      if (c == ch) return make(kind, 1);
    switch (c) {
      case '+':
        return uxas_ && n == '(' ? make(Tok::AltOpen, 2) : make(Tok::Plus, 1);
      case '.':
        return uxas_ && n == '(' ? make(Tok::SeqOpen, 2) : make(Tok::Dot, 1);
      case '~':
        return uxas_ && n == '(' ? make(Tok::AfterOpen, 2) : make(Tok::Tilde, 1);
      case '|':
        if (uxas_) return n == '(' ? make(Tok::ParOpen, 2) : make(Tok::Bad, 1);
        return n == '|' ? make(Tok::OrOr, 2) : make(Tok::Bad, 1);
      case '_':
        if (n == '[') return make(Tok::WinAbs, 2);
        break;
      case '-':
        return n == '[' ? make(Tok::WinRel, 2) : make(Tok::Bad, 1);
      default:
        break;
    }
    std::size_t len = id_length(text_, pos_);
    if (len == 0) return make(Tok::Bad, 1);
    return make(len == 1 && c == 'S' ? Tok::S : Tok::Id, len);
  }

  std::string_view text_;
  bool uxas_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
  SourceLoc last_end_{1, 1, 0};  // just after the last token: where End is reported
  std::optional<Token> buf_;
};

}  // namespace spaplan::spec::lexer_detail
