// The registry of planners: the one place that maps a --method name to a
// planner, and where their declared capabilities and options are gathered
// (docs/architecture.md, "Adding a planner").
#include "spaplan/pipeline/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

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

// The built-in planners, then those registered (register_planner), each
// with its specs read once.
struct Registry {
  std::vector<schedule::PlannerSpecs> specs;
  std::vector<PlannerFactory> make;
};
Registry& registry() {
  static Registry r = [] {
    Registry out;
    for (Make m : kPlanners) {
      out.specs.push_back(m()->specs());
      out.make.emplace_back(m);
    }
    return out;
  }();
  return r;
}

bool valid_name(const std::string& n) {
  if (n.empty()) return false;
  for (char c : n)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_' ||
          c == '-'))
      return false;
  return true;
}
}  // namespace

const std::vector<schedule::PlannerSpecs>& planner_specs() { return registry().specs; }

const schedule::PlannerSpecs* find_planner(const std::string& method) {
  for (const auto& s : planner_specs())
    if (s.name == method) return &s;
  return nullptr;
}

std::unique_ptr<schedule::Planner> make_planner(const std::string& method) {
  const Registry& r = registry();
  for (std::size_t i = 0; i < r.specs.size(); ++i)
    if (r.specs[i].name == method) return r.make[i]();
  return nullptr;
}

void register_planner(PlannerFactory factory) {
  if (!factory) throw std::invalid_argument("register_planner: no factory");
  std::unique_ptr<schedule::Planner> probe = factory();
  if (!probe) throw std::invalid_argument("register_planner: the factory returned no planner");
  schedule::PlannerSpecs specs = probe->specs();
  if (!valid_name(specs.name))
    throw std::invalid_argument(fmt::format(
        "register_planner: method name \"{}\" (expected lower-case letters, digits, '_' and '-')", specs.name));
  if (find_planner(specs.name))
    throw std::invalid_argument(fmt::format("register_planner: method \"{}\" is already registered", specs.name));
  // An option that two planners declare must mean the same to both: the
  // CLI has one flag for it.
  for (const auto& o : specs.options)
    for (const auto& other : planner_specs())
      for (const auto& q : other.options)
        if (q.name == o.name && (q.type != o.type || q.flag != o.flag))
          throw std::invalid_argument(fmt::format("register_planner: option \"{}\" of \"{}\" is declared by \"{}\" "
                                                  "with another type or flag",
                                                  o.name, specs.name, other.name));
  Registry& r = registry();
  r.specs.push_back(std::move(specs));
  r.make.push_back(std::move(factory));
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
