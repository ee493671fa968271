#include "spaplan/schedule/options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace spaplan::schedule {

const char* to_string(OptionType t) {
  switch (t) {
    case OptionType::Bool: return "bool";
    case OptionType::Int: return "integer";
    case OptionType::Double: return "number";
    case OptionType::Choice: return "choice";
  }
  return "?";
}

namespace {

std::string range_text(const OptionSpec& s) {
  if (s.min && s.max) return fmt::format("in [{}, {}]", *s.min, *s.max);
  if (s.min) return fmt::format(">= {}", *s.min);
  if (s.max) return fmt::format("<= {}", *s.max);
  return "";
}

bool in_range(const OptionSpec& s, double v) { return (!s.min || v >= *s.min) && (!s.max || v <= *s.max); }

std::string expected(const OptionSpec& spec) {
  switch (spec.type) {
    case OptionType::Bool: return "true or false";
    case OptionType::Int: return fmt::format("an integer {}", range_text(spec));
    case OptionType::Double: return fmt::format("a finite number {}", range_text(spec));
    case OptionType::Choice: return fmt::format("one of {}", fmt::join(spec.choices, ", "));
  }
  return "?";
}

bool valid(const OptionSpec& spec, const OptionValue& v) {
  switch (spec.type) {
    case OptionType::Bool: return std::holds_alternative<bool>(v);
    case OptionType::Int: {
      const long long* x = std::get_if<long long>(&v);
      return x && in_range(spec, static_cast<double>(*x));
    }
    case OptionType::Double: {
      const double* x = std::get_if<double>(&v);
      return x && std::isfinite(*x) && in_range(spec, *x);
    }
    case OptionType::Choice: {
      const std::string* x = std::get_if<std::string>(&v);
      return x && std::find(spec.choices.begin(), spec.choices.end(), *x) != spec.choices.end();
    }
  }
  return false;
}

}  // namespace

bool check_option(const OptionSpec& spec, const OptionValue& v, std::string* error) {
  if (valid(spec, v)) return true;
  if (error) *error = fmt::format("{}: expected {}", spec.name, expected(spec));
  return false;
}

std::optional<OptionValue> parse_option(const OptionSpec& spec, const std::string& text, std::string* error) {
  std::optional<OptionValue> v;
  switch (spec.type) {
    case OptionType::Bool:
      if (text == "true" || text == "on" || text == "1") v = true;
      if (text == "false" || text == "off" || text == "0") v = false;
      break;
    case OptionType::Int: {
      long long x = 0;
      auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
      if (ec == std::errc() && end == text.data() + text.size()) v = x;
      break;
    }
    case OptionType::Double: {
      double x = 0;
      auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
      if (ec == std::errc() && end == text.data() + text.size()) v = x;
      break;
    }
    case OptionType::Choice:
      v = text;
      break;
  }
  if (!v || !valid(spec, *v)) {
    if (error) *error = fmt::format("{}: expected {}, got \"{}\"", spec.name, expected(spec), text);
    return std::nullopt;
  }
  return v;
}

std::string set_from_text(OptionValues& values, const std::vector<OptionSpec>& specs, const std::string& name,
                          const std::string& text) {
  for (const OptionSpec& s : specs) {
    if (s.name != name) continue;
    std::string why;
    auto v = parse_option(s, text, &why);
    if (!v) return why;
    values.set(name, *v);
    return {};
  }
  return fmt::format("{}: not an option of this method", name);
}

}  // namespace spaplan::schedule
