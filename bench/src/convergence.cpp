#include "spaplan/bench/convergence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace spaplan::bench {

std::optional<double> seconds_to_within(const Row& r, double fraction) {
  if (r.trajectory.empty()) return std::nullopt;
  const double final_cost = r.trajectory.back().second;
  for (const auto& [t, c] : r.trajectory)
    if (c <= final_cost * (1 + fraction) + 1e-9 * std::max(1.0, std::abs(final_cost))) return t;
  return r.trajectory.back().first;
}

std::string write_convergence_csv(const std::vector<Row>& rows) {
  std::string out = "instance,family,method,seconds,cost\n";
  for (const Row& r : rows)
    for (const auto& [t, c] : r.trajectory) out += fmt::format("{},{},{},{:.4f},{:.3f}\n", r.instance, r.family, r.method, t, c);
  return out;
}

std::string write_convergence_markdown(const std::vector<Row>& rows) {
  std::string out =
      "| instance | method | start | final | s to within 1% of final | s to final | s used |\n"
      "|---|---|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    if (r.trajectory.empty()) continue;
    out += fmt::format("| {} | {} | {:.1f} | {:.1f} | {:.2f} | {:.2f} | {:.1f} |\n", r.instance, r.method,
                       r.trajectory.front().second, r.trajectory.back().second, *seconds_to_within(r, 0.01),
                       r.trajectory.back().first, r.seconds);
  }
  return out;
}

std::vector<ChartLine> chart_lines(const std::vector<Row>& rows, const std::string& family) {
  std::map<std::string, double> best;
  for (const Row& r : rows)
    if (r.cost && r.status != "error") {
      auto [it, fresh] = best.emplace(r.instance, *r.cost);
      if (!fresh) it->second = std::min(it->second, *r.cost);
    }
  std::vector<ChartLine> out;
  for (const Row& r : rows) {
    if (r.family != family || r.trajectory.empty() || !best.count(r.instance)) continue;
    out.push_back({fmt::format("{} {}", r.instance, r.method), r.trajectory, best[r.instance], r.seconds});
  }
  return out;
}

}  // namespace spaplan::bench
