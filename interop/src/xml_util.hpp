// Reading LMCP XML: a parsed file that turns pugixml offsets into
// line:column and every problem into a mission::InputError naming the file,
// the place and the element path (`PointSearchTask/SearchLocation`).
#pragma once

#include <pugixml.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spaplan/mission/scenario.hpp"

namespace spaplan::interop::xml {

class File {
 public:
  // `display` names the file in messages. Throws InputError on unreadable or
  // malformed files ("FILE:LINE:COL: malformed XML: ...").
  static File load(const std::string& path, const std::string& display);
  static File parse(std::string text, const std::string& display);

  const std::string& display() const { return display_; }
  const pugi::xml_document& doc() const { return *doc_; }
  // Top-level elements (an LMCP file normally holds one message).
  std::vector<pugi::xml_node> messages() const;

  // "FILE:LINE:COL" of an element.
  std::string where(pugi::xml_node n) const;
  // Element names from the message down to n, e.g. "LineSearchTask/PointList".
  static std::string path_of(pugi::xml_node n);
  [[noreturn]] void fail(pugi::xml_node n, const std::string& what) const;

  // The last child element with this name (LMCP readers keep the last value
  // of a repeated field), or an empty node.
  static pugi::xml_node find(pugi::xml_node parent, const char* name);
  // As find, but a missing child is an error naming the parent's path.
  pugi::xml_node require(pugi::xml_node parent, const char* name) const;
  // The only element child (the object inside an object-typed field, e.g.
  // <Location><Location3D>), or an error.
  pugi::xml_node object(pugi::xml_node field) const;

  // Field values. Missing optional fields give nullopt; text that is not a
  // finite number, or out of range, is an error.
  double number(pugi::xml_node parent, const char* name) const;
  std::optional<double> optional_number(pugi::xml_node parent, const char* name) const;
  long long integer(pugi::xml_node parent, const char* name) const;
  std::optional<long long> optional_integer(pugi::xml_node parent, const char* name) const;
  std::string text(pugi::xml_node parent, const char* name) const;  // "" when missing
  // An id (int64 field) that must be a positive integer.
  long long id(pugi::xml_node parent, const char* name) const;
  // The integers of every occurrence of an array field, in order, without
  // repeats. Files in the wild split one list over repeated elements
  // (<TaskList><int64>1</int64></TaskList><TaskList>...), so they are merged.
  std::vector<long long> id_list(pugi::xml_node parent, const char* name) const;

  // LMCP's numbers as UxAS's objects hold them: a field the schema declares
  // real32 (and a <real32> array item) is rounded to a float, as the LMCP
  // wire carries it, so a message file and the same message decoded from
  // the wire read the same numbers. Off by default (AMASE files, plans).
  void set_real32_as_float(bool on) { real32_ = on; }

  double parse_number(pugi::xml_node n) const;
  long long parse_integer(pugi::xml_node n) const;

 private:
  File(std::string text, std::string display);
  void parse_text();
  std::string text_;
  std::string display_;
  std::vector<std::size_t> line_starts_;
  std::unique_ptr<pugi::xml_document> doc_;
  bool real32_ = false;
};

std::string where_in(const std::string& display, const std::string& text, std::size_t offset);

}  // namespace spaplan::interop::xml
