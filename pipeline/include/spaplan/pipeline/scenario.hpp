// Reading what a command plans: a scenario file or a UxAS folder, and the
// words of the options that override the scenario's choices.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "spaplan/mission/scenario.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::pipeline {

// The import's --uxas-cfg and --request (defaults: the cfg found beside the
// folder, the request it sends last).
struct UxasChoice {
  std::string cfg;
  std::string request;
};

// Reads a scenario: a JSON file, or a folder of UxAS messages (imported
// with the default options; import warnings go to stderr, one line each,
// or to *warnings when given).
// For a folder, *spec_origin is set to where its spec came from
// ("FILE: TaskRelationships"), to relocate spec errors there, and
// *node_limit receives the cfg's NumberNodesMaximum when there is one.
// Throws mission::InputError.
mission::Scenario load_scenario(const std::string& path, std::string* spec_origin = nullptr, const UxasChoice& uxas = {},
                                std::optional<long long>* node_limit = nullptr,
                                std::vector<std::string>* warnings = nullptr);

// `--travel euclid|visibility|dubins` over the scenario's model ("" keeps it).
void set_travel(mission::Scenario& s, const std::string& travel);
// `--objective`, `--dot` ("" or another word keeps the fallback) and `--loiter`.
mission::CostKind objective_or(const std::string& word, mission::CostKind fallback);
mission::DotSemantics dot_or(const std::string& word, mission::DotSemantics fallback);
schedule::LoiterPattern loiter_of(const std::string& word);

}  // namespace spaplan::pipeline
