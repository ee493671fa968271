// The registry of planners: the one place that maps a --method name to a
// planner, and where their declared capabilities and options are gathered
// (docs/architecture.md, "Adding a planner").
#include "spaplan/pipeline/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "spaplan/bnb/planners.hpp"
#include "spaplan/formulation/planners.hpp"
#include "spaplan/lns/lns.hpp"
#include "spaplan/schedule/enumerate.hpp"

namespace spaplan::pipeline {

namespace {
using Make = std::unique_ptr<schedule::Planner> (*)();
template <class P>
std::unique_ptr<schedule::Planner> make() {
  return std::make_unique<P>();
}
// In the order of `--help` and of bench's default methods.
const Make kPlanners[] = {make<schedule::EnumeratePlanner>, make<bnb::GreedyPlanner>,        make<bnb::BnbPlanner>,
                          make<bnb::Alg1Planner>,          make<formulation::MilpPlanner>, make<formulation::ExactPlanner>,
                          make<lns::LnsPlanner>};
}  // namespace

const std::vector<schedule::PlannerSpecs>& planner_specs() {
  static const std::vector<schedule::PlannerSpecs> kSpecs = [] {
    std::vector<schedule::PlannerSpecs> out;
    for (Make m : kPlanners) out.push_back(m()->specs());
    return out;
  }();
  return kSpecs;
}

const schedule::PlannerSpecs* find_planner(const std::string& method) {
  for (const auto& s : planner_specs())
    if (s.name == method) return &s;
  return nullptr;
}

std::unique_ptr<schedule::Planner> make_planner(const std::string& method) {
  const auto& specs = planner_specs();
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].name == method) return kPlanners[i]();
  return nullptr;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> out;
  for (const auto& s : planner_specs()) out.push_back(s.name);
  return out;
}

std::vector<RegisteredOption> planner_options() {
  std::vector<RegisteredOption> out;
  for (const auto& s : planner_specs()) {
    for (const auto& o : s.options) {
      auto it = std::find_if(out.begin(), out.end(), [&](const RegisteredOption& r) { return r.spec.name == o.name; });
      if (it == out.end()) it = out.insert(out.end(), {o, {}});
      it->methods.push_back(s.name);
    }
  }
  return out;
}

const RegisteredOption* find_option(const std::vector<RegisteredOption>& all, const std::string& name) {
  for (const auto& r : all)
    if (r.spec.name == name) return &r;
  return nullptr;
}

std::vector<std::string> refining_methods() {
  std::vector<std::string> out;
  for (const auto& s : planner_specs())
    if (s.refines) out.push_back(s.name);
  return out;
}

namespace {

const char* yes(bool b) { return b ? "yes" : "no"; }

std::string range_of(const schedule::OptionSpec& o) {
  switch (o.type) {
    case schedule::OptionType::Bool: return "true, false";
    case schedule::OptionType::Choice: return fmt::format("{}", fmt::join(o.choices, ", "));
    default: break;
  }
  if (o.min && o.max) return fmt::format("{} to {}", *o.min, *o.max);
  if (o.min) return fmt::format(">= {}", *o.min);
  if (o.max) return fmt::format("<= {}", *o.max);
  return "any";
}

}  // namespace

std::string planners_markdown() {
  std::string out =
      "| method | exact (completion / assignment) | `--dot assignment` | windows, `~` | proves infeasible | bounds "
      "when stopped | refines | what it does |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : planner_specs())
    out += fmt::format("| `{}` | {} / {} | {} | {} | {} | {} | {} | {} |\n", s.name, yes(s.exact_completion),
                       yes(s.exact_assignment), yes(s.dot_assignment), yes(s.windows), yes(s.proves_infeasible),
                       yes(s.proves_bounds), yes(s.refines), s.summary);
  return out;
}

std::string options_markdown() {
  std::string out =
      "| option | flag | type | values | default | methods | meaning |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : planner_options()) {
    const auto& o = r.spec;
    std::vector<std::string> methods;
    for (const auto& m : r.methods) methods.push_back("`" + m + "`");
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", o.name,
                       o.flag.empty() ? std::string("(API only)") : "`" + o.flag + "`", schedule::to_string(o.type),
                       range_of(o), o.default_text, fmt::join(methods, ", "), o.help);
  }
  return out;
}

}  // namespace spaplan::pipeline
