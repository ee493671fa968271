// Typed plan stats: every key a planner writes into Plan::stats is declared
// (PlannerSpecs::stats, plus the common ones below) with its kind, so that
// `--deterministic` leaves out exactly the wall-clock figures and the docs
// can list them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace spaplan::schedule {

enum class StatKind {
  Count,    // an integer count (nodes, rows)
  Number,   // a figure that is the same on every run (a cost, a bound)
  Seconds,  // wall-clock time: differs between runs, left out by --deterministic
  Text,     // a word or message
  Flag,     // true / false
  List,     // an array
  Object    // a nested object (its own keys are described in docs/formats.md)
};
const char* to_string(StatKind);

struct StatSpec {
  std::string key;
  StatKind kind = StatKind::Number;
  std::string help;
};

// The stats of any plan, whatever its planner: "seconds" (the whole solve)
// and those of a replan.
const std::vector<StatSpec>& common_stats();

// The declaration of `key` in `specs` or the common ones; null when undeclared.
const StatSpec* find_stat(const std::vector<StatSpec>& specs, const std::string& key);

// Whether a JSON value has the declared kind.
bool stat_matches(const StatSpec& spec, const nlohmann::json& value);

// `--deterministic`: removes the wall-clock figures (kind Seconds) from a
// plan's stats, reading the kinds from `specs` and the common ones.
void drop_wall_clock(nlohmann::json& stats, const std::vector<StatSpec>& specs);

}  // namespace spaplan::schedule
