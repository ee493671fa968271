// The scenarios shipped in scenarios/ (JSON files and UxAS folders), loaded
// as the command line loads them: a test including this header links
// spaplan::pipeline.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "spaplan/mission/scenario.hpp"
#include "spaplan/pipeline/scenario.hpp"  // pipeline::load_scenario (JSON files and UxAS folders)

namespace spaplan::testing {

inline std::string source_dir() { return SPAPLAN_SOURCE_DIR; }

inline mission::Scenario load(const std::string& relative) { return pipeline::load_scenario(source_dir() + "/" + relative); }

// Every scenario under scenarios/: JSON files and folders of UxAS messages.
inline std::vector<std::string> scenario_paths() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  const fs::path root = fs::path(source_dir()) / "scenarios";
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
    if (e.is_directory()) {
      bool has_xml = false;
      for (const auto& f : fs::directory_iterator(e.path()))
        if (f.path().extension() == ".xml") has_xml = true;
      if (has_xml) out.push_back(e.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The objectives the MILP and `exact` differential tests check the i-th
// shipped scenario with: both; in the sanitizer build one, alternating, so
// that every scenario and both objectives are still checked. There these
// tests are Cbc's work (its LU factorization allocates and frees large
// arrays, which ASan's allocator maps and unmaps each time: ten times
// slower than the normal build, 0.7% of it in our code; docs/reliability.md,
// "CI time"), and the normal build, in the same CI run, checks both.
inline std::vector<mission::CostKind> objectives_for(std::size_t i) {
#ifdef SPAPLAN_SANITIZED
  return {i % 2 == 0 ? mission::CostKind::Cumulative : mission::CostKind::Minmax};
#else
  (void)i;
  return {mission::CostKind::Cumulative, mission::CostKind::Minmax};
#endif
}

}  // namespace spaplan::testing
