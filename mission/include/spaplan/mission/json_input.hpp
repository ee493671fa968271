// Strict JSON input shared by every reader of the project's JSON files (the
// scenario, plan and states readers): files, JSON text with line:column
// errors and duplicate-key detection, JSON paths, and typed getters whose
// errors name the path. Header-only; every error is a mission::InputError.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "spaplan/mission/scenario.hpp"

namespace spaplan::mission::json_input {

using json = nlohmann::json;

[[noreturn]] inline void fail(const std::string& where, const std::string& what) { throw InputError(where, what); }

// ---------------------------------------------------------------- paths

inline bool is_plain_key(std::string_view k) {
  if (k.empty()) return false;
  return std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

// A string as a JSON literal (for messages); invalid UTF-8 is replaced.
inline std::string quote(const std::string& s) {
  return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

// `path.key`, or `path["odd key"]` for keys that are not plain words.
inline std::string member(const std::string& path, const std::string& key) {
  if (is_plain_key(key)) return path.empty() ? key : path + "." + key;
  return path + "[" + quote(key) + "]";
}

inline std::string element(const std::string& path, std::size_t i) { return fmt::format("{}[{}]", path, i); }

// The message of an error without its `where: ` prefix.
inline std::string message_of(const InputError& e) {
  std::string w = e.what();
  if (!e.where().empty() && w.compare(0, e.where().size() + 2, e.where() + ": ") == 0) return w.substr(e.where().size() + 2);
  return w;
}

// The same error located inside `source` (a file name): `source: where: what`.
inline InputError in_source(const InputError& e, const std::string& source) {
  return InputError(e.where().empty() ? source : source + ": " + e.where(), message_of(e));
}

// ---------------------------------------------------------------- values

inline std::string number_text(double v) { return fmt::format("{}", v); }

// What was found, for `expected X, got Y` messages.
inline std::string describe(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case json::value_t::number_integer: return std::to_string(j.get<std::int64_t>());
    case json::value_t::number_unsigned: return std::to_string(j.get<std::uint64_t>());
    case json::value_t::number_float: return number_text(j.get<double>());
    case json::value_t::string: {
      std::string s = j.get<std::string>();
      if (s.size() > 40) {
        std::size_t cut = 37;
        while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // UTF-8 boundary
        s = s.substr(0, cut) + "...";
      }
      return quote(s);
    }
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::binary: return "binary data";
    case json::value_t::discarded: break;
  }
  return "nothing";
}

// Optimal string alignment distance, for "did you mean" hints.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

using Keys = std::initializer_list<std::string_view>;

inline std::string join(Keys keys) {
  std::string out;
  for (std::string_view k : keys) {
    if (!out.empty()) out += ", ";
    out += k;
  }
  return out;
}

inline bool contains(Keys keys, std::string_view k) { return std::find(keys.begin(), keys.end(), k) != keys.end(); }

// Rejects keys outside `allowed`:
//   vehicles[0].sped: unknown key (did you mean "speed"?); allowed keys: id, ...
// `context` follows "unknown key", e.g. " for a point task".
inline void check_keys(const json& obj, const std::string& path, Keys allowed, std::string_view context = {}) {
  for (const auto& item : obj.items()) {
    const std::string& key = item.key();
    if (contains(allowed, key)) continue;
    std::string hint;
    std::size_t best = 3;
    for (std::string_view a : allowed) {
      const std::size_t dist = edit_distance(key, a);
      if (dist < best && dist < std::max(key.size(), a.size())) {
        best = dist;
        hint = fmt::format(" (did you mean \"{}\"?)", a);
      }
    }
    fail(member(path, key), fmt::format("unknown key{}{}; allowed keys: {}", context, hint, join(allowed)));
  }
}

inline const json* find(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

inline const json& require(const json& obj, const std::string& path, const char* key) {
  const json* v = find(obj, key);
  if (v == nullptr) fail(member(path, key), "missing required field");
  return *v;
}

inline const json& as_object(const json& j, const std::string& path) {
  if (!j.is_object()) fail(path, fmt::format("expected an object, got {}", describe(j)));
  return j;
}

// An object with no keys outside `allowed` (check_keys).
inline const json& as_object(const json& j, const std::string& path, Keys allowed) {
  as_object(j, path);
  check_keys(j, path, allowed);
  return j;
}

// The top-level object of a file holding `what` ("the plan"), with no keys
// outside `allowed`.
inline const json& as_document(const json& j, const char* what, Keys allowed) {
  if (!j.is_object()) fail("", fmt::format("expected a JSON object ({}), got {}", what, describe(j)));
  check_keys(j, "", allowed);
  return j;
}

inline const json& as_array(const json& j, const std::string& path) {
  if (!j.is_array()) fail(path, fmt::format("expected an array, got {}", describe(j)));
  return j;
}

inline std::string get_string(const json& j, const std::string& path) {
  if (!j.is_string()) fail(path, "expected a string");
  return j.get<std::string>();
}

inline bool get_bool(const json& j, const std::string& path) {
  if (!j.is_boolean()) fail(path, fmt::format("expected true or false, got {}", describe(j)));
  return j.get<bool>();
}

// What a number must be; `expected` completes "expected ...".
struct NumberRule {
  const char* expected;
  bool (*ok)(double);
};
inline constexpr NumberRule kFinite{"a finite number", [](double v) { return std::isfinite(v); }};
inline constexpr NumberRule kPositive{"a positive finite number", [](double v) { return std::isfinite(v) && v > 0; }};
inline constexpr NumberRule kNonNegative{"a non-negative finite number",
                                         [](double v) { return std::isfinite(v) && v >= 0; }};

// The same check for numbers set in code: `path: expected R, got v`.
inline void check_number(double v, const std::string& path, const NumberRule& rule) {
  if (!rule.ok(v)) fail(path, fmt::format("expected {}, got {}", rule.expected, number_text(v)));
}

// Strict: a JSON number (not a string or bool) that satisfies `rule`.
inline double get_number(const json& j, const std::string& path, const NumberRule& rule = kFinite) {
  if (!j.is_number()) fail(path, fmt::format("expected {}, got {}", rule.expected, describe(j)));
  const double v = j.get<double>();
  if (!rule.ok(v)) fail(path, fmt::format("expected {}, got {}", rule.expected, describe(j)));
  return v;
}

// A JSON integer (no fraction, no exponent form) in [lo, INT_MAX].
inline int get_int(const json& j, const std::string& path, int lo) {
  const char* expected = lo == 0 ? "a non-negative integer" : "an integer";
  bool ok = false;
  if (j.is_number_unsigned()) {
    ok = j.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX) && lo <= INT_MAX;
  } else if (j.is_number_integer()) {
    const std::int64_t v = j.get<std::int64_t>();
    ok = v >= lo && v <= INT_MAX;
  }
  if (!ok) fail(path, fmt::format("expected {}, got {}", expected, describe(j)));
  return static_cast<int>(j.get<std::int64_t>());
}

// [x, y] with finite numbers.
inline Point get_point(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) fail(path, "expected [x, y]");
  const Point p{j[0].get<double>(), j[1].get<double>()};
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail(path, "expected [x, y]");
  return p;
}

inline std::vector<Point> get_points(const json& j, const std::string& path) {
  if (!j.is_array()) fail(path, fmt::format("expected an array of [x, y] points, got {}", describe(j)));
  std::vector<Point> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(get_point(j[i], element(path, i)));
  return out;
}

// One of `names` (a string); returns its index.
inline std::size_t get_choice(const json& j, const std::string& path, Keys names) {
  std::string list;
  for (std::string_view n : names) list += (list.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    auto it = std::find(names.begin(), names.end(), s);
    if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  }
  fail(path, fmt::format("expected one of {}, got {}", list, describe(j)));
}

// ---------------------------------------------------------------- members
// The getters above applied to a member of `obj`, with the member's path
// (`path.key`) in their errors.

// Optional members: calls `read` with the value and its path when present.
template <class F>
void if_present(const json& obj, const std::string& path, const char* key, F&& read) {
  if (const json* v = find(obj, key)) read(*v, member(path, key));
}

inline std::string require_string(const json& obj, const std::string& path, const char* key) {
  return get_string(require(obj, path, key), member(path, key));
}
inline double require_number(const json& obj, const std::string& path, const char* key,
                             const NumberRule& rule = kFinite) {
  return get_number(require(obj, path, key), member(path, key), rule);
}
inline Point require_point(const json& obj, const std::string& path, const char* key) {
  return get_point(require(obj, path, key), member(path, key));
}
inline std::vector<Point> require_points(const json& obj, const std::string& path, const char* key) {
  return get_points(require(obj, path, key), member(path, key));
}
// The array `j` (at `path`), each element read by `read(element, its path)`.
template <class F>
auto read_list(const json& j, const std::string& path, F&& read) {
  as_array(j, path);
  std::vector<std::decay_t<decltype(read(j, path))>> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(read(j[i], element(path, i)));
  return out;
}
// An optional number: `out` is set when the member is present (else kept).
template <class T>
void read_number(const json& obj, const std::string& path, const char* key, const NumberRule& rule, T& out) {
  if_present(obj, path, key, [&](const json& x, const std::string& p) { out = get_number(x, p, rule); });
}

// ---------------------------------------------------------------- text

// 1-based line and column (in UTF-8 characters) of the byte at `offset`.
inline std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  const std::size_t nl = offset == 0 ? std::string::npos : text.rfind('\n', offset - 1);
  const std::size_t begin = nl == std::string::npos ? 0 : nl + 1;
  std::size_t column = 1;
  for (std::size_t i = begin; i < offset; ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
  }
  return {line, column};
}

// nlohmann's message without "[json.exception.parse_error.101] parse error
// at line 1, column 5: " (we compute our own location).
inline std::string clean_json_message(std::string m) {
  if (m.rfind("[json.exception.", 0) == 0) {
    const std::size_t p = m.find("] ");
    if (p != std::string::npos) m.erase(0, p + 2);
  }
  if (m.rfind("parse error", 0) == 0) {
    const std::size_t p = m.find(": ");
    if (p != std::string::npos) m.erase(0, p + 2);
  }
  return m;
}

// Deepest nesting of arrays and objects accepted (ours are a few levels
// deep; the limit keeps recursive copies and dumps of the DOM cheap).
inline constexpr std::size_t kMaxDepth = 256;

// Byte offset of the bracket that opens nesting level kMaxDepth + 1.
inline std::size_t too_deep_offset(const std::string& text) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return text.size();
}

// Builds the DOM like nlohmann's own parser, but rejects duplicate keys
// (nlohmann silently keeps the last) and deep nesting, and records where a
// syntax error is.
class StrictBuilder final : public nlohmann::json_sax<json> {
 public:
  json root;
  bool failed = false;
  bool too_deep = false;
  std::size_t error_position = 0;  // nlohmann: count of bytes read, the last one being the culprit
  std::string error_message;

  bool null() override { return put(json(nullptr)); }
  bool boolean(bool v) override { return put(json(v)); }
  bool number_integer(number_integer_t v) override { return put(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
  bool number_float(number_float_t v, const string_t& /*text*/) override { return put(json(v)); }
  bool string(string_t& v) override { return put(json(std::move(v))); }
  bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t /*n*/) override { return open(json::object()); }
  bool start_array(std::size_t /*n*/) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    json& top = *stack_.back().first;
    if (top.contains(k)) fail(member(stack_.back().second, k), "duplicate key");
    slot_ = &top[k];
    key_ = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string& /*last_token*/, const nlohmann::json::exception& ex) override {
    failed = true;
    error_position = position;
    error_message = clean_json_message(ex.what());
    return false;
  }

 private:
  json* place(json&& v, std::string* path) {
    if (stack_.empty()) {
      root = std::move(v);
      if (path != nullptr) path->clear();
      return &root;
    }
    auto& [top, top_path] = stack_.back();
    if (top->is_array()) {
      if (path != nullptr) *path = element(top_path, top->size());
      top->push_back(std::move(v));
      return &top->back();
    }
    if (path != nullptr) *path = member(top_path, key_);
    *slot_ = std::move(v);
    return slot_;
  }
  bool put(json&& v) {
    place(std::move(v), nullptr);
    return true;
  }
  bool open(json&& v) {
    if (stack_.size() >= kMaxDepth) {
      too_deep = true;
      return false;
    }
    std::string path;
    json* p = place(std::move(v), &path);
    stack_.emplace_back(p, std::move(path));
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  std::vector<std::pair<json*, std::string>> stack_;  // open containers and their paths
  json* slot_ = nullptr;                              // value of the last key
  std::string key_;
};

// Parses JSON text. Syntax errors: `source:LINE:COL: invalid JSON: ...`;
// duplicate keys: `path.key: duplicate key`, or `source: path.key: ...`
// with prefix_paths.
inline json parse_text(const std::string& text, const std::string& source, bool prefix_paths) {
  StrictBuilder b;
  try {
    json::sax_parse(text, &b);
  } catch (const InputError& e) {
    if (prefix_paths) throw in_source(e, source);
    throw;
  }
  if (b.failed) {
    const auto [line, column] = line_column(text, b.error_position > 0 ? b.error_position - 1 : 0);
    fail(fmt::format("{}:{}:{}", source, line, column), "invalid JSON: " + b.error_message);
  }
  if (b.too_deep) {
    const auto [line, column] = line_column(text, too_deep_offset(text));
    fail(fmt::format("{}:{}:{}", source, line, column), fmt::format("invalid JSON: nested deeper than {} levels", kMaxDepth));
  }
  return std::move(b.root);
}

// The whole file; `kind` names what was expected ("scenario", "plan").
inline std::string read_file(const std::string& path, const char* kind) {
  if (path.empty()) fail("\"\"", "cannot open file: empty file name");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, fmt::format("is a directory, expected a {} file", kind));
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    const int err = errno;
    fail(path, fmt::format("cannot open file: {}", std::strerror(err)));
  }
  std::string text;
  char buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool bad = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (bad) fail(path, fmt::format("cannot read file: {}", std::strerror(err)));
  return text;
}

}  // namespace spaplan::mission::json_input
