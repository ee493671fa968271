// LMCP binary <-> LMCP XML, driven by the schema (lmcp_schema.cpp).
#include <fmt/format.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "lmcp_schema.hpp"
#include "spaplan/interop/lmcp_wire.hpp"
#include "spaplan/mission/scenario.hpp"
#include "xml_util.hpp"

namespace spaplan::interop::lmcp {

namespace {

using schema::FieldDef;
using schema::Kind;
using schema::TypeDef;

constexpr std::uint32_t kControl = 0x4c4d4350;  // "LMCP"
constexpr std::size_t kHeader = 8;
constexpr std::size_t kChecksum = 4;
// Objects nest (a zone in a weather report, actions in waypoints in
// commands); deeper than this is not an LMCP message but an attack on the
// stack.
constexpr int kMaxDepth = 32;

std::uint32_t checksum(std::string_view bytes) {
  std::uint32_t sum = 0;
  for (unsigned char c : bytes) sum += c;
  return sum;
}

// ------------------------------------------------------------ decoding

class Decoder {
 public:
  explicit Decoder(std::string_view b) : b_(b) {}

  std::uint64_t uint(std::size_t n) {
    need(n);
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < n; ++k) v = (v << 8) | static_cast<unsigned char>(b_[pos_ + k]);
    pos_ += n;
    return v;
  }
  std::string bytes(std::size_t n) {
    need(n);
    std::string s(b_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  std::size_t pos() const { return pos_; }

  // Object (with its not-null flag) into `field` (an element named after the
  // field, or an array's element). Returns false for null.
  bool object(pugi::xml_node parent, const TypeDef* declared, int depth) {
    const std::size_t at = pos_;
    const auto flag = uint(1);
    if (flag == 0) return false;
    if (flag != 1) fail(at, fmt::format("expected a not-null flag 0 or 1, got {}", flag));
    const std::uint64_t series = uint(8);
    const auto type = static_cast<std::uint32_t>(uint(4));
    const auto version = static_cast<std::uint16_t>(uint(2));
    const TypeDef* t = schema::find(series, type);
    if (!t) fail(at, fmt::format("unknown LMCP object (series {}, type {})", schema::series_name(series), type));
    if (version != t->version) {
      fail(at, fmt::format("{} of series {} version {}, expected version {}", t->name, t->series, version, t->version));
    }
    if (declared && !t->is_a(declared)) fail(at, fmt::format("expected a {} here, got a {}", declared->name, t->name));
    if (depth > kMaxDepth) fail(at, fmt::format("objects nested deeper than {}", kMaxDepth));
    pugi::xml_node n = parent.append_child(t->name.c_str());
    n.append_attribute("Series").set_value(t->series.c_str());
    path_.push_back(t->name);
    for (const FieldDef* f : t->fields) {
      path_.push_back(f->name);
      pugi::xml_node fn = n.append_child(f->name.c_str());
      field(fn, *f, depth);
      // A null object: an empty field element, or none where null is the
      // default (as lmcplib's toXML writes it; both read back as null).
      if (f->kind == Kind::Object && !f->array && f->null_default && !fn.first_child()) n.remove_child(fn);
      path_.pop_back();
    }
    path_.pop_back();
    return true;
  }

  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    std::string path;
    for (const auto& p : path_) path += (path.empty() ? "" : "/") + p;
    throw WireError(path.empty() ? fmt::format("byte {}: {}", at, what) : fmt::format("byte {} ({}): {}", at, path, what));
  }

 private:
  void need(std::size_t n) {
    if (n > b_.size() - pos_) fail(pos_, fmt::format("the message ends here, {} more bytes expected", n - (b_.size() - pos_)));
  }

  void field(pugi::xml_node n, const FieldDef& f, int depth) {
    if (!f.array) {
      value(n, f, depth);
      return;
    }
    const auto count = uint(2);
    for (std::uint64_t k = 0; k < count; ++k) {
      if (f.kind == Kind::Object) {
        object(n, f.object, depth + 1);  // a null item has no XML form: dropped
      } else {
        value(n.append_child(item_name(f).c_str()), f, depth);
      }
    }
  }

  static std::string item_name(const FieldDef& f) { return f.kind == Kind::Enum ? f.en->name : f.ref; }

  void value(pugi::xml_node n, const FieldDef& f, int depth) {
    auto text = [&](const std::string& s) { n.text().set(s.c_str()); };
    const std::size_t at = pos_;
    switch (f.kind) {
      case Kind::Bool: {
        const auto v = uint(1);
        if (v > 1) fail(at, fmt::format("expected a bool 0 or 1, got {}", v));
        text(v ? "true" : "false");
        break;
      }
      case Kind::Byte:
      case Kind::Char: text(std::to_string(uint(1))); break;
      case Kind::Int16: text(std::to_string(static_cast<std::int16_t>(uint(2)))); break;
      case Kind::UInt16: text(std::to_string(uint(2))); break;
      case Kind::Int32: text(std::to_string(static_cast<std::int32_t>(uint(4)))); break;
      case Kind::UInt32: text(std::to_string(uint(4))); break;
      case Kind::Int64: text(std::to_string(static_cast<std::int64_t>(uint(8)))); break;
      case Kind::Real32:
        // The float's exact value (shortest as a double), so readers that
        // parse doubles get what was sent.
        text(fmt::format("{}", static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(uint(4))))));
        break;
      case Kind::Real64: text(fmt::format("{}", std::bit_cast<double>(uint(8)))); break;
      case Kind::String: text(bytes(uint(2))); break;
      case Kind::Enum: {
        const auto v = static_cast<std::int32_t>(uint(4));
        const std::string* name = f.en->name_of(v);
        if (!name) fail(at, fmt::format("{} has no value {}", f.en->name, v));
        text(*name);
        break;
      }
      case Kind::Object:
        object(n, f.object, depth + 1);  // null: the field element stays empty
        break;
    }
  }

  std::string_view b_;
  std::size_t pos_ = 0;
  std::vector<std::string> path_;
};

// ------------------------------------------------------------ encoding

class Encoder {
 public:
  explicit Encoder(const xml::File& f) : f_(f) {}
  std::string out;

  void uint(std::uint64_t v, std::size_t n) {
    for (std::size_t k = n; k-- > 0;) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
  }

  const TypeDef* type_of(pugi::xml_node n, const std::string& series) const {
    const pugi::xml_attribute a = n.attribute("Series");
    const std::string s = a ? a.value() : series;
    const TypeDef* t = schema::find(s, n.name());
    if (!t) f_.fail(n, fmt::format("{} is not an LMCP object of series {} that this tool knows", n.name(), s));
    return t;
  }

  // n is the object's element, or empty for a default object of `declared`.
  void object(pugi::xml_node n, const TypeDef* t, int depth) {
    if (depth > kMaxDepth) f_.fail(n, fmt::format("objects nested deeper than {}", kMaxDepth));
    uint(1, 1);
    uint(t->series_id, 8);
    uint(t->type, 4);
    uint(t->version, 2);
    for (const FieldDef* fd : t->fields) field(n, *fd, depth);
  }

 private:
  void field(pugi::xml_node obj, const FieldDef& fd, int depth) {
    std::vector<pugi::xml_node> occurrences;
    if (obj)
      for (pugi::xml_node c : obj.children(fd.name.c_str())) occurrences.push_back(c);
    if (!fd.array) {
      if (occurrences.empty()) {
        default_value(fd, obj, depth);
      } else {
        value(occurrences.back(), fd, depth);
      }
      return;
    }
    std::vector<pugi::xml_node> items;
    for (pugi::xml_node o : occurrences)
      for (pugi::xml_node c : o.children())
        if (c.type() == pugi::node_element) items.push_back(c);
    if (items.size() > 0xffff) f_.fail(occurrences.back(), fmt::format("{} items, LMCP arrays hold at most 65535", items.size()));
    uint(items.size(), 2);
    for (pugi::xml_node c : items) {
      if (fd.kind == Kind::Object) {
        const TypeDef* t = type_of(c, fd.object->series);
        if (!t->is_a(fd.object)) f_.fail(c, fmt::format("expected a {} (or a kind of it)", fd.object->name));
        object(c, t, depth + 1);
      } else {
        primitive(c, c.text().get(), fd);
      }
    }
  }

  void default_value(const FieldDef& fd, pugi::xml_node where, int depth) {
    if (fd.kind == Kind::Object) {
      if (fd.null_default) {
        uint(0, 1);
      } else {
        object(pugi::xml_node(), fd.object, depth + 1);
      }
      return;
    }
    primitive(where, fd.default_text, fd);
  }

  void value(pugi::xml_node n, const FieldDef& fd, int depth) {
    if (fd.kind != Kind::Object) {
      // Files in the wild wrap a value in its type's element
      // (<Direction><LoiterDirection>Clockwise</LoiterDirection></Direction>).
      pugi::xml_node inner = n.find_child([](pugi::xml_node c) { return c.type() == pugi::node_element; });
      primitive(inner ? inner : n, (inner ? inner : n).text().get(), fd);
      return;
    }
    pugi::xml_node child;
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      if (child) f_.fail(c, "expected one object in this field");
      child = c;
    }
    if (!child) {
      uint(0, 1);  // an empty field element: a null object
      return;
    }
    const TypeDef* t = type_of(child, fd.object->series);
    if (!t->is_a(fd.object)) f_.fail(child, fmt::format("expected a {} (or a kind of it)", fd.object->name));
    object(child, t, depth + 1);
  }

  long long integer(pugi::xml_node n, const std::string& s, long long lo, long long hi, const char* what) {
    if (s.empty()) return 0;
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (end != s.c_str() + s.size() || errno == ERANGE || v < lo || v > hi) {
      f_.fail(n, fmt::format("expected {} from {} to {}, got \"{}\"", what, lo, hi, s));
    }
    return v;
  }

  void primitive(pugi::xml_node n, std::string s, const FieldDef& fd) {
    if (fd.kind != Kind::String) {  // strings keep their spaces
      while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
      while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(0, 1);
    }
    switch (fd.kind) {
      case Kind::Bool:
        if (s == "true" || s == "1") {
          uint(1, 1);
        } else if (s.empty() || s == "false" || s == "0") {
          uint(0, 1);
        } else {
          f_.fail(n, fmt::format("expected true or false, got \"{}\"", s));
        }
        break;
      case Kind::Byte:
      case Kind::Char: uint(static_cast<std::uint64_t>(integer(n, s, 0, 255, "a byte")), 1); break;
      case Kind::Int16: uint(static_cast<std::uint16_t>(integer(n, s, -32768, 32767, "an int16")), 2); break;
      case Kind::UInt16: uint(static_cast<std::uint64_t>(integer(n, s, 0, 65535, "a uint16")), 2); break;
      case Kind::Int32:
        uint(static_cast<std::uint32_t>(integer(n, s, std::numeric_limits<std::int32_t>::min(),
                                                std::numeric_limits<std::int32_t>::max(), "an int32")),
             4);
        break;
      case Kind::UInt32: uint(static_cast<std::uint64_t>(integer(n, s, 0, 0xffffffffLL, "a uint32")), 4); break;
      case Kind::Int64:
        uint(static_cast<std::uint64_t>(integer(n, s, std::numeric_limits<long long>::min(),
                                                std::numeric_limits<long long>::max(), "an int64")),
             8);
        break;
      case Kind::Real32: uint(std::bit_cast<std::uint32_t>(static_cast<float>(real(n, s, true))), 4); break;
      case Kind::Real64: uint(std::bit_cast<std::uint64_t>(real(n, s, false)), 8); break;
      case Kind::String:
        if (s.size() > 0xffff) f_.fail(n, fmt::format("a string of {} bytes, LMCP strings hold at most 65535", s.size()));
        uint(s.size(), 2);
        out += s;
        break;
      case Kind::Enum: {
        std::int32_t v = 0;
        if (!s.empty() && !fd.en->value_of(s, v)) {
          const long long x = integer(n, s, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max(),
                                      fmt::format("a {} name or number", fd.en->name).c_str());
          if (!fd.en->name_of(static_cast<std::int32_t>(x))) f_.fail(n, fmt::format("{} has no value {}", fd.en->name, x));
          v = static_cast<std::int32_t>(x);
        }
        uint(static_cast<std::uint32_t>(v), 4);
        break;
      }
      case Kind::Object: break;  // not a primitive
    }
  }

  double real(pugi::xml_node n, const std::string& s, bool single) {
    if (s.empty()) return 0;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v) ||
        (single && !std::isfinite(static_cast<float>(v)))) {
      f_.fail(n, fmt::format("expected a finite {} number, got \"{}\"", single ? "real32" : "real64", s));
    }
    return v;
  }

  const xml::File& f_;
};

pugi::xml_node root_object(const xml::File& f) {
  const auto messages = f.messages();
  if (messages.size() != 1) {
    throw mission::InputError(f.display(), fmt::format("expected one LMCP object, found {}", messages.size()));
  }
  return messages.front();
}

}  // namespace

Decoded unpack(std::string_view m) {
  if (m.size() < kHeader + kChecksum) {
    throw WireError(fmt::format("byte 0: an LMCP message of {} bytes, shorter than its header and checksum (12)", m.size()));
  }
  Decoder head(m);
  const auto control = head.uint(4);
  if (control != kControl) throw WireError("byte 0: expected the LMCP control string \"LMCP\"");
  const auto size = head.uint(4);
  if (size != m.size() - kHeader - kChecksum) {
    throw WireError(fmt::format("byte 4: the header gives an object of {} bytes, the message holds {}", size,
                                m.size() - kHeader - kChecksum));
  }
  Decoder tail(m.substr(m.size() - kChecksum));
  const auto sum = static_cast<std::uint32_t>(tail.uint(4));
  const std::uint32_t computed = checksum(m.substr(0, m.size() - kChecksum));
  if (sum != 0 && sum != computed) {
    throw WireError(fmt::format("byte {}: checksum {}, but the bytes sum to {}", m.size() - kChecksum, sum, computed));
  }
  const std::string_view body = m.substr(kHeader, static_cast<std::size_t>(size));
  Decoded d;
  if (body.size() >= 15 && body[0] == 1) {
    Decoder peek(body);
    peek.uint(1);
    const std::uint64_t series = peek.uint(8);
    d.type_id = static_cast<std::uint32_t>(peek.uint(4));
    d.series = schema::series_name(series);
    if (!schema::find(series, d.type_id)) return d;  // unknown: the caller skips it
  }
  Decoder dec(body);
  pugi::xml_document doc;
  try {
    if (!dec.object(doc, nullptr, 0)) return d;  // a null object
  } catch (const WireError& e) {
    // Positions in the message, not in its body.
    std::string what = e.what();
    if (what.rfind("byte ", 0) == 0) {
      const std::size_t end = what.find_first_not_of("0123456789", 5);
      what = fmt::format("byte {}{}", std::stoull(what.substr(5, end - 5)) + kHeader, what.substr(end));
    }
    throw WireError(what);
  }
  if (dec.pos() != body.size()) {
    throw WireError(fmt::format("byte {}: the object ends here, but the header gives {} more bytes", dec.pos() + kHeader,
                                body.size() - dec.pos()));
  }
  const pugi::xml_node root = doc.first_child();
  const TypeDef* t = schema::find(root.attribute("Series").value(), root.name());
  d.series = t->series;
  d.type = t->name;
  d.full_name = t->full_name();
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_indent | pugi::format_no_declaration, pugi::encoding_utf8);
  d.xml = out.str();
  return d;
}

std::string pack(const std::string& xml_text, const std::string& source) {
  const xml::File f = xml::File::parse(xml_text, source);
  const pugi::xml_node root = root_object(f);
  Encoder e(f);
  const TypeDef* t = e.type_of(root, "CMASI");
  e.object(root, t, 0);
  if (e.out.size() > 0xffffffffULL) throw mission::InputError(source, "the object is over 4 GiB");
  std::string m;
  m.reserve(e.out.size() + kHeader + kChecksum);
  for (std::uint64_t v : {std::uint64_t{kControl}, std::uint64_t{e.out.size()}})
    for (int k = 3; k >= 0; --k) m.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
  m += e.out;
  const std::uint32_t sum = checksum(m);
  for (int k = 3; k >= 0; --k) m.push_back(static_cast<char>((sum >> (8 * k)) & 0xff));
  return m;
}

std::vector<std::string> known_types(const std::string& series) { return schema::names(series); }

std::string full_name_of(const std::string& xml_text, const std::string& source) {
  const xml::File f = xml::File::parse(xml_text, source);
  const pugi::xml_node root = root_object(f);
  const pugi::xml_attribute a = root.attribute("Series");
  const TypeDef* t = schema::find(a ? a.value() : "CMASI", root.name());
  if (!t) f.fail(root, fmt::format("{} is not an LMCP object this tool knows", root.name()));
  return t->full_name();
}

}  // namespace spaplan::interop::lmcp
