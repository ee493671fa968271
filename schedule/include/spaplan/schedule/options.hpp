// Typed planner options: each is declared once (name, type, range, default,
// help) in the specs of the planners that read it (PlannerSpecs::options);
// the planner registry gathers the declarations for the API, the CLI's
// `--help` and the table in docs/algorithms.md ("Planner options").
#pragma once

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace spaplan::schedule {

enum class OptionType { Bool, Int, Double, Choice };
const char* to_string(OptionType);

struct OptionSpec {
  std::string name;   // the key in SolveOptions, e.g. "energy_weight"
  std::string flag;   // its command-line flag, e.g. "--energy-weight"; empty: API only
  OptionType type = OptionType::Choice;
  std::vector<std::string> choices;  // Choice: the allowed words
  std::optional<double> min;         // Int, Double: inclusive range
  std::optional<double> max;
  std::string default_text;          // what the planner does when it is not set
  std::string help;
};

using OptionValue = std::variant<bool, long long, double, std::string>;

// `text` read as a value of `spec`'s type and range; nullopt and *error
// (saying what was expected) when it is not one.
std::optional<OptionValue> parse_option(const OptionSpec& spec, const std::string& text, std::string* error);
// Whether `v` has `spec`'s type and lies in its range (else *error says why).
bool check_option(const OptionSpec& spec, const OptionValue& v, std::string* error);

// The options a solve was given, by name; a planner reads those its specs
// declare and ignores the others.
class OptionValues {
 public:
  void set(const std::string& name, OptionValue v) { values_[name] = std::move(v); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  const std::map<std::string, OptionValue>& all() const { return values_; }
  // Typed reads: nullopt when unset. A value of another type than asked is
  // a programming error the registry prevents (check_option); it reads as unset.
  std::optional<bool> get_bool(const std::string& name) const { return get<bool>(name); }
  std::optional<long long> get_int(const std::string& name) const { return get<long long>(name); }
  std::optional<double> get_double(const std::string& name) const { return get<double>(name); }
  std::optional<std::string> get_choice(const std::string& name) const { return get<std::string>(name); }

 private:
  template <class T>
  std::optional<T> get(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    if (const T* v = std::get_if<T>(&it->second)) return *v;
    return std::nullopt;
  }
  std::map<std::string, OptionValue> values_;
};

// Sets `name` from text, read by its declaration in `specs`. Returns "" when
// set, else what went wrong (an undeclared name, or what was expected).
std::string set_from_text(OptionValues& values, const std::vector<OptionSpec>& specs, const std::string& name,
                          const std::string& text);

}  // namespace spaplan::schedule
