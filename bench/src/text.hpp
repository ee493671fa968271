// Text helpers shared by the runner and the CSV code of bench/.
#pragma once

#include <charconv>
#include <optional>
#include <string_view>
#include <system_error>
#include <string>
#include <vector>

#include "spaplan/bench/runner.hpp"

namespace spaplan::bench::detail {

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

inline std::vector<std::string_view> split_on(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  for (;;) {
    auto p = s.find(sep);
    out.push_back(s.substr(0, p));
    if (p == std::string_view::npos) return out;
    s.remove_prefix(p + 1);
  }
}

template <class T>
std::optional<T> to_number(std::string_view s) {
  T v{};
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// A CSV row; exact: shortest round-trip digits (the pipe from a solve
// process), otherwise the published fixed digits (report.cpp).
std::string format_row(const Row& r, bool exact);

}  // namespace spaplan::bench::detail
