// Helpers of the UxAS import tests (test_import, test_import_tasks).
#pragma once

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/scenario.hpp"

namespace spaplan::testing {

inline const mission::Task& task(const mission::Scenario& s, const std::string& id) {
  auto it = std::find_if(s.tasks.begin(), s.tasks.end(), [&](const auto& t) { return t.id == id; });
  REQUIRE(it != s.tasks.end());
  return *it;
}

inline bool has_warning(const interop::ImportResult& r, const std::string& part) {
  return std::any_of(r.warnings.begin(), r.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

// The import's error message ("(no error)" when it succeeds).
inline std::string error_of(const std::string& dir, const interop::ImportOptions& o = {}) {
  try {
    interop::import_uxas(dir, o);
  } catch (const mission::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace spaplan::testing
