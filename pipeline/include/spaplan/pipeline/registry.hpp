// The registry of planners: the one place that maps a --method name to a
// planner, and where their declared specs and options are gathered
// (docs/architecture.md, "Adding a planner").
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "spaplan/schedule/planner.hpp"

namespace spaplan::pipeline {

// Each planner's declared specs, in registry order (that of --help and of
// bench's default methods).
const std::vector<schedule::PlannerSpecs>& planner_specs();
// Null / empty for an unknown method.
const schedule::PlannerSpecs* find_planner(const std::string& method);
std::unique_ptr<schedule::Planner> make_planner(const std::string& method);
std::vector<std::string> planner_names();

// Adds a planner after the built-in ones (docs/api.md, "Your own planner"):
// it then has a --method name, bench runs it, and its plans are verified
// like every other. Its specs are read once, from a planner the factory
// makes now. Throws std::invalid_argument for a name that is not
// [a-z0-9_-]+ or already taken, or an option another planner declares with
// another type or flag. Register before solving (not thread-safe).
using PlannerFactory = std::function<std::unique_ptr<schedule::Planner>()>;
void register_planner(PlannerFactory factory);
// The methods whose specs say they refine.
std::vector<std::string> refining_methods();

// Every option a planner declares, once, with the methods that read it.
struct RegisteredOption {
  schedule::OptionSpec spec;
  std::vector<std::string> methods;
};
std::vector<RegisteredOption> planner_options();
const RegisteredOption* find_option(const std::vector<RegisteredOption>& all, const std::string& name);

// The tables of docs/algorithms.md ("Planners and their options"), as
// `spaplan options --markdown` prints them.
std::string planners_markdown();
std::string options_markdown();

}  // namespace spaplan::pipeline
