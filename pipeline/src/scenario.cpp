#include "spaplan/pipeline/scenario.hpp"

#include <filesystem>
#include <iostream>

#include "spaplan/interop/uxas.hpp"

namespace spaplan::pipeline {

mission::Scenario load_scenario(const std::string& path, std::string* spec_origin, const UxasChoice& uxas,
                                std::optional<long long>* node_limit, std::vector<std::string>* warnings) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) return mission::read_scenario_file(path);
  interop::ImportOptions o;
  o.uxas_cfg = uxas.cfg;
  o.request = uxas.request;
  interop::ImportResult r = interop::import_uxas(path, o);
  for (const std::string& w : r.warnings)
    if (warnings)
      warnings->push_back(w);
    else
      std::cerr << "warning: " << w << "\n";
  if (spec_origin && !r.request_file.empty()) *spec_origin = r.request_file + ": TaskRelationships";
  if (node_limit) *node_limit = r.node_limit;
  return std::move(r.scenario);
}

void set_travel(mission::Scenario& s, const std::string& travel) {
  if (auto t = mission::travel_from_string(travel)) s.travel = *t;
}

mission::CostKind objective_or(const std::string& word, mission::CostKind fallback) {
  return mission::cost_kind_from_string(word).value_or(fallback);
}

mission::DotSemantics dot_or(const std::string& word, mission::DotSemantics fallback) {
  return mission::dot_from_string(word).value_or(fallback);
}

schedule::LoiterPattern loiter_of(const std::string& word) {
  return word == "circle" ? schedule::LoiterPattern::Circle : schedule::LoiterPattern::Hexagon;
}

}  // namespace spaplan::pipeline
