// The UxAS configuration file (<UxAS> root, `cfg*.xml` in the OpenUxAS
// examples): the AssignmentTreeBranchBoundService settings and the send
// times of SendMessagesService. What UxAS does with them is in OpenUxAS
// src/cpp/Services/AssignmentTreeBranchBoundBase.cpp (read, not copied):
//   CostFunction "CUMULATIVE" is the total, any other text (or none) MINMAX;
//   NumberNodesMaximum (default 0) stops the search once that many nodes
//   were visited and a complete assignment exists; negative: no limit.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>

#include "uxas_records.hpp"

namespace spaplan::interop::detail {

namespace {

namespace fs = std::filesystem;
using mission::InputError;
using xml::File;

// Element names from <UxAS> down to `n`, for messages.
std::string service_path(pugi::xml_node n) {
  return fmt::format("UxAS/Service[@Type=\"{}\"]", n.attribute("Type").value());
}

long long integer_attribute(const File& f, pugi::xml_node n, const char* name) {
  const std::string text = n.attribute(name).value();
  long long v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
    throw InputError(f.where(n), fmt::format("{}: {}: expected an integer, got \"{}\"", service_path(n), name, text));
  }
  return v;
}

struct Parsed {
  std::optional<mission::CostKind> objective;
  std::optional<long long> nodes;
  std::string where;
  std::map<std::string, long long> sends;
};

Parsed parse(const File& f, std::vector<std::string>& warnings) {
  Parsed p;
  const pugi::xml_node root = f.doc().document_element();
  for (pugi::xml_node s : root.children("Service")) {
    const std::string type = s.attribute("Type").value();
    if (type == "AssignmentTreeBranchBoundService") {
      p.where = f.where(s);
      const std::string cost = s.attribute("CostFunction").value();
      p.objective = cost == "CUMULATIVE" ? mission::CostKind::Cumulative : mission::CostKind::Minmax;
      if (!cost.empty() && cost != "CUMULATIVE" && cost != "MINMAX") {
        warnings.push_back(
            fmt::format("{}: CostFunction \"{}\" is neither CUMULATIVE nor MINMAX; UxAS then uses MINMAX, "
                        "and so does spaplan",
                        f.where(s), cost));
      }
      p.nodes = s.attribute("NumberNodesMaximum").empty() ? 0 : integer_attribute(f, s, "NumberNodesMaximum");
    } else if (type == "SendMessagesService") {
      for (pugi::xml_node m : s.children("Message")) {
        const std::string name = m.attribute("MessageFileName").value();
        if (name.empty()) continue;
        const long long t = m.attribute("SendTime_ms").empty() ? 0 : integer_attribute(f, m, "SendTime_ms");
        auto [it, fresh] = p.sends.emplace(fs::path(name).filename().string(), t);
        if (!fresh) it->second = std::max(it->second, t);
      }
    }
  }
  return p;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// `*cfg*.xml` files directly in `folder`, sorted.
std::vector<fs::path> candidates(const fs::path& folder) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = lower(it->path().filename().string());
    if (it->is_regular_file(ec) && name.find("cfg") != std::string::npos && name.size() > 4 &&
        name.substr(name.size() - 4) == ".xml") {
      out.push_back(it->path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string settings(const Parsed& p) {
  return fmt::format("CostFunction {}, NumberNodesMaximum {}", mission::to_string(*p.objective), *p.nodes);
}

}  // namespace

bool is_uxas_cfg(const File& f) { return std::string(f.doc().document_element().name()) == "UxAS"; }

UxasConfig load_uxas_config(const std::string& dir, const std::string& cfg, std::vector<std::string>& warnings) {
  UxasConfig out;
  if (cfg == "none") return out;
  std::vector<std::pair<std::string, Parsed>> found;
  if (!cfg.empty()) {
    const File f = File::load(cfg, cfg);
    if (!is_uxas_cfg(f)) {
      throw InputError(f.where(f.doc().document_element()), "expected a UxAS configuration file (a <UxAS> element)");
    }
    found.emplace_back(cfg, parse(f, warnings));
  } else {
    // Beside the messages: in the folder, then in its parent (OpenUxAS
    // examples keep MessagesToSend/ next to cfg_*.xml).
    // Named from the folder as given, as the messages are. The parent only
    // for a MessagesToSend folder (the OpenUxAS layout): elsewhere a cfg
    // lying one level up (in /tmp, say) belongs to something else.
    const fs::path given = fs::path(dir).lexically_normal();
    std::vector<fs::path> folders = {given};
    std::error_code ec;
    if (lower(fs::weakly_canonical(given, ec).filename().string()) == "messagestosend") {
      folders.push_back((given / "..").lexically_normal());
    }
    for (const fs::path& folder : folders) {
      for (const fs::path& p : candidates(folder.empty() ? fs::path(".") : folder)) {
        const File f = File::load(p.string(), p.lexically_normal().generic_string());
        if (is_uxas_cfg(f)) found.emplace_back(f.display(), parse(f, warnings));
      }
      if (!found.empty()) break;
    }
  }
  // Send times from every file (OpenUxAS 06 sends from a second cfg).
  for (const auto& [file, p] : found)
    for (const auto& [name, t] : p.sends) {
      auto [it, fresh] = out.send_times.emplace(name, t);
      if (!fresh) it->second = std::max(it->second, t);
    }
  const std::pair<std::string, Parsed>* chosen = nullptr;
  for (const auto& entry : found) {
    if (!entry.second.objective) continue;
    if (!chosen) {
      chosen = &entry;
    } else if (*chosen->second.objective != *entry.second.objective || *chosen->second.nodes != *entry.second.nodes) {
      throw InputError(dir, fmt::format("the UxAS configuration files {} ({}) and {} ({}) disagree; choose one with "
                                        "--uxas-cfg FILE",
                                        chosen->first, settings(chosen->second), entry.first, settings(entry.second)));
    }
  }
  if (chosen) {
    out.file = chosen->first;
    out.objective = chosen->second.objective;
    out.number_nodes_maximum = chosen->second.nodes;
    out.assignment_where = chosen->second.where;
  } else if (!found.empty()) {
    out.file = found.front().first;
    warnings.push_back(
        fmt::format("the UxAS configuration {} has no AssignmentTreeBranchBoundService: its objective and "
                    "node budget are not known, spaplan's defaults are used",
                    out.file));
  }
  return out;
}

}  // namespace spaplan::interop::detail
