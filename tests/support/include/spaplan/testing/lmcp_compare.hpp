// Comparing LMCP XML objects by meaning: the same type, the same fields
// (in any order, as lmcplib's toXML lists a subtype's fields first) with
// the same values (numbers compared as numbers), array items in order.
#pragma once

#include <pugixml.hpp>

#include <cstdlib>
#include <string>

namespace spaplan::testing {

inline std::string lmcp_trim(const char* s) {
  std::string t(s);
  const auto a = t.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  return t.substr(a, t.find_last_not_of(" \t\r\n") - a + 1);
}

inline bool lmcp_same_text(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* ea = nullptr;
  char* eb = nullptr;
  const double da = std::strtod(a.c_str(), &ea);
  const double db = std::strtod(b.c_str(), &eb);
  if (a.empty() || b.empty() || *ea || *eb) return false;
  // real64 exactly; real32 printed by Java's Float.toString may be longer
  // than the shortest form, so equal as floats.
  return da == db || std::strtof(a.c_str(), nullptr) == std::strtof(b.c_str(), nullptr);
}

// "" when equal, else the path of the first difference. With `subset`,
// only the fields both give are compared (files in the wild leave fields
// out, and some carry misspelt ones that LMCP readers ignore). Items of a
// primitive array are compared by value, whatever their element name.
inline std::string lmcp_diff(pugi::xml_node expected, pugi::xml_node actual, bool subset, const std::string& path = "",
                             bool check_name = true) {
  const std::string here = path + "/" + expected.name();
  const bool objects = expected.attribute("Series") || actual.attribute("Series");
  if ((check_name || objects) && std::string(expected.name()) != actual.name()) return here + ": got " + actual.name();
  const bool is_object = expected.attribute("Series");
  std::vector<pugi::xml_node> ec, ac;
  for (pugi::xml_node c : expected.children())
    if (c.type() == pugi::node_element) ec.push_back(c);
  for (pugi::xml_node c : actual.children())
    if (c.type() == pugi::node_element) ac.push_back(c);
  if (is_object) {
    // A field given twice: arrays merge, values keep the last (as readers do).
    auto field = [](pugi::xml_node obj, const char* name, pugi::xml_document& merged) {
      pugi::xml_node last;
      int count = 0;
      for (pugi::xml_node c : obj.children(name)) {
        last = c;
        ++count;
      }
      if (count <= 1 || !last.first_child() || last.first_child().type() != pugi::node_element) return last;
      pugi::xml_node m = merged.append_child(name);
      for (pugi::xml_node c : obj.children(name))
        for (pugi::xml_node i : c.children())
          if (i.type() == pugi::node_element) m.append_copy(i);
      return m;
    };
    for (pugi::xml_node f : ec) {
      pugi::xml_document m1, m2;
      pugi::xml_node e = field(expected, f.name(), m1);
      if (e != f && std::string(e.name()) == f.name() && e.parent() == expected) continue;  // compared at its last occurrence
      pugi::xml_node g = field(actual, f.name(), m2);
      if (!g) {
        if (subset) continue;
        return here + "/" + f.name() + ": missing";
      }
      if (std::string d = lmcp_diff(e, g, subset, here); !d.empty()) return d;
    }
    if (!subset)
      for (pugi::xml_node g : ac)
        if (!expected.child(g.name())) return here + "/" + g.name() + ": not expected";
    return "";
  }
  // A value wrapped in its type's element in a file (<Direction>
  // <LoiterDirection>Clockwise</LoiterDirection></Direction>) is that value.
  if (subset && ec.size() == 1 && ac.empty() && !ec[0].attribute("Series") && !ec[0].first_child().next_sibling() &&
      ec[0].first_child().type() == pugi::node_pcdata)
    return lmcp_same_text(lmcp_trim(ec[0].text().get()), lmcp_trim(actual.text().get()))
               ? ""
               : here + ": expected \"" + lmcp_trim(ec[0].text().get()) + "\", got \"" + lmcp_trim(actual.text().get()) + "\"";
  if (ec.empty() && ac.empty()) {
    const std::string a = lmcp_trim(expected.text().get()), b = lmcp_trim(actual.text().get());
    if (subset && a.empty()) return "";  // an empty field in a file: its default
    return lmcp_same_text(a, b) ? "" : here + ": expected \"" + a + "\", got \"" + b + "\"";
  }
  if (ec.size() != ac.size()) return here + ": " + std::to_string(ec.size()) + " items expected, got " + std::to_string(ac.size());
  for (std::size_t k = 0; k < ec.size(); ++k)
    if (std::string d = lmcp_diff(ec[k], ac[k], subset, here + "[" + std::to_string(k) + "]", false); !d.empty())
      return d;
  return "";
}

inline std::string lmcp_diff_text(const std::string& expected, const std::string& actual, bool subset) {
  pugi::xml_document a, b;
  if (!a.load_string(expected.c_str())) return "expected XML does not parse";
  if (!b.load_string(actual.c_str())) return "actual XML does not parse";
  pugi::xml_node ea = a.document_element(), eb = b.document_element();
  if (!ea || !eb) return "an empty document";
  return lmcp_diff(ea, eb, subset);
}

}  // namespace spaplan::testing
