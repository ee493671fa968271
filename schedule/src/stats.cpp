#include "spaplan/schedule/stats.hpp"

#include <algorithm>

namespace spaplan::schedule {

const char* to_string(StatKind k) {
  switch (k) {
    case StatKind::Count: return "count";
    case StatKind::Number: return "number";
    case StatKind::Seconds: return "seconds";
    case StatKind::Text: return "text";
    case StatKind::Flag: return "flag";
    case StatKind::List: return "list";
    case StatKind::Object: return "object";
  }
  return "?";
}

const std::vector<StatSpec>& common_stats() {
  static const std::vector<StatSpec> kCommon = {
      {"seconds", StatKind::Seconds, "wall-clock time of the whole solve"},
      {"replan", StatKind::Object, "replan: the time, the previous method, what was kept and replanned, lost vehicles"},
  };
  return kCommon;
}

const StatSpec* find_stat(const std::vector<StatSpec>& specs, const std::string& key) {
  for (const auto* list : {&specs, &common_stats()})
    for (const StatSpec& s : *list)
      if (s.key == key) return &s;
  return nullptr;
}

bool stat_matches(const StatSpec& spec, const nlohmann::json& v) {
  switch (spec.kind) {
    case StatKind::Count: return v.is_number_integer();
    case StatKind::Number: return v.is_number() || v.is_null();  // null: a non-finite figure
    case StatKind::Seconds:
      // Or a list of them (the times of a trajectory).
      if (v.is_array()) return std::all_of(v.begin(), v.end(), [](const nlohmann::json& x) { return x.is_number(); });
      return v.is_number() || v.is_null();
    case StatKind::Text: return v.is_string();
    case StatKind::Flag: return v.is_boolean();
    case StatKind::List: return v.is_array();
    case StatKind::Object: return v.is_object();
  }
  return false;
}

void drop_wall_clock(nlohmann::json& stats, const std::vector<StatSpec>& specs) {
  for (auto it = stats.begin(); it != stats.end();) {
    const StatSpec* s = find_stat(specs, it.key());
    if (s && s->kind == StatKind::Seconds)
      it = stats.erase(it);
    else
      ++it;
  }
}

}  // namespace spaplan::schedule
