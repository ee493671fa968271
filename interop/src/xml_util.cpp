#include "xml_util.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "lmcp_schema.hpp"

namespace spaplan::interop::xml {

namespace {

std::string trimmed(const char* s) {
  std::string t(s);
  const auto first = t.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = t.find_last_not_of(" \t\r\n");
  return t.substr(first, last - first + 1);
}

std::string quoted(const std::string& s) {
  constexpr std::size_t kMax = 40;
  return s.size() > kMax ? fmt::format("\"{}...\"", s.substr(0, kMax)) : fmt::format("\"{}\"", s);
}

}  // namespace

std::string where_in(const std::string& display, const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return fmt::format("{}:{}:{}", display, line, offset - line_start + 1);
}

File::File(std::string text, std::string display)
    : text_(std::move(text)), display_(std::move(display)), doc_(std::make_unique<pugi::xml_document>()) {}

File File::load(const std::string& path, const std::string& display) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw mission::InputError(display, fmt::format("cannot read: {}", std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), display);
}

File File::parse(std::string text, const std::string& display) {
  File f(std::move(text), display);
  f.parse_text();
  return f;
}

void File::parse_text() {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  // Comments and processing instructions are dropped (parse_default); the
  // files carry commented-out alternatives of real fields.
  const pugi::xml_parse_result r =
      doc_->load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!r) {
    throw mission::InputError(where_in(display_, text_, static_cast<std::size_t>(std::max<std::ptrdiff_t>(r.offset, 0))),
                              fmt::format("malformed XML: {}", r.description()));
  }
}

std::vector<pugi::xml_node> File::messages() const {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node n : doc_->children())
    if (n.type() == pugi::node_element) out.push_back(n);
  return out;
}

std::string File::where(pugi::xml_node n) const {
  std::ptrdiff_t off = n.offset_debug();
  if (off < 0) return display_;
  std::size_t o = static_cast<std::size_t>(off);
  // offset_debug points at the element name; show the '<' before it.
  if (o > 0 && o <= text_.size() && text_[o - 1] == '<') --o;
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), o);
  const std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());
  return fmt::format("{}:{}:{}", display_, line, o - line_starts_[line - 1] + 1);
}

std::string File::path_of(pugi::xml_node n) {
  std::vector<std::string> names;
  for (pugi::xml_node p = n; p && p.type() == pugi::node_element; p = p.parent()) names.emplace_back(p.name());
  std::string out;
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    if (!out.empty()) out += '/';
    out += *it;
  }
  return out;
}

void File::fail(pugi::xml_node n, const std::string& what) const {
  throw mission::InputError(where(n), fmt::format("{}: {}", path_of(n), what));
}

pugi::xml_node File::find(pugi::xml_node parent, const char* name) {
  pugi::xml_node last;
  for (pugi::xml_node c : parent.children(name)) last = c;
  return last;
}

pugi::xml_node File::require(pugi::xml_node parent, const char* name) const {
  pugi::xml_node c = find(parent, name);
  if (!c) fail(parent, fmt::format("missing <{}>", name));
  return c;
}

pugi::xml_node File::object(pugi::xml_node field) const {
  pugi::xml_node only;
  int count = 0;
  for (pugi::xml_node c : field.children())
    if (c.type() == pugi::node_element) {
      only = c;
      ++count;
    }
  if (count != 1) fail(field, count == 0 ? "missing the object inside" : "expected one object inside, got several");
  return only;
}

namespace {

// Whether element n holds a real32: a <real32> array item, or a field that
// the LMCP schema declares real32 in the struct its parent
// element names.
bool is_real32(pugi::xml_node n) {
  if (std::string_view(n.name()) == "real32") return true;
  const pugi::xml_node p = n.parent();
  if (p.type() != pugi::node_element) return false;
  // The series the element names, else CMASI's or IMPACT's type of that name.
  const std::string series = p.attribute("Series").value();
  const lmcp::schema::TypeDef* t = nullptr;
  if (!series.empty()) {
    t = lmcp::schema::find(series, p.name());
  } else {
    for (const char* s : {"CMASI", "IMPACT"})
      if ((t = lmcp::schema::find(s, p.name()))) break;
  }
  if (!t) return false;
  for (const lmcp::schema::FieldDef* f : t->fields)
    if (f->name == n.name()) return f->kind == lmcp::schema::Kind::Real32 && !f->array;
  return false;
}

}  // namespace

double File::parse_number(pugi::xml_node n) const {
  const std::string t = trimmed(n.child_value());
  if (t.empty()) fail(n, "expected a number, got nothing");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) {
    fail(n, fmt::format("expected a finite number, got {}", quoted(t)));
  }
  if (real32_ && is_real32(n)) {
    const float f = static_cast<float>(v);
    if (!std::isfinite(f)) fail(n, fmt::format("{} is out of range for a real32", quoted(t)));
    return static_cast<double>(f);
  }
  return v;
}

long long File::parse_integer(pugi::xml_node n) const {
  const std::string t = trimmed(n.child_value());
  if (t.empty()) fail(n, "expected an integer, got nothing");
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (end != t.c_str() + t.size() || errno == ERANGE) fail(n, fmt::format("expected an integer, got {}", quoted(t)));
  return v;
}

double File::number(pugi::xml_node parent, const char* name) const { return parse_number(require(parent, name)); }

std::optional<double> File::optional_number(pugi::xml_node parent, const char* name) const {
  pugi::xml_node c = find(parent, name);
  if (!c) return std::nullopt;
  return parse_number(c);
}

long long File::integer(pugi::xml_node parent, const char* name) const { return parse_integer(require(parent, name)); }

std::optional<long long> File::optional_integer(pugi::xml_node parent, const char* name) const {
  pugi::xml_node c = find(parent, name);
  if (!c) return std::nullopt;
  return parse_integer(c);
}

std::string File::text(pugi::xml_node parent, const char* name) const {
  pugi::xml_node c = find(parent, name);
  return c ? trimmed(c.child_value()) : std::string();
}

long long File::id(pugi::xml_node parent, const char* name) const {
  pugi::xml_node c = require(parent, name);
  const long long v = parse_integer(c);
  if (v <= 0) fail(c, fmt::format("expected a positive id, got {}", v));
  return v;
}

std::vector<long long> File::id_list(pugi::xml_node parent, const char* name) const {
  std::vector<long long> out;
  for (pugi::xml_node list : parent.children(name)) {
    for (pugi::xml_node item : list.children()) {
      if (item.type() != pugi::node_element) continue;
      const long long v = parse_integer(item);
      if (v <= 0) fail(item, fmt::format("expected a positive id, got {}", v));
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    }
  }
  return out;
}

}  // namespace spaplan::interop::xml
