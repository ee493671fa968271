// Convergence of the anytime methods in a bench run (`spaplan bench
// --convergence DIR`, docs/results.md): the time to come within 1% of the
// final plan, the trajectories as CSV, and the data of one chart per family.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "spaplan/bench/runner.hpp"

namespace spaplan::bench {

// When the trajectory first came within `fraction` of its last cost
// (nullopt when the row has none).
std::optional<double> seconds_to_within(const Row& r, double fraction);

// instance,family,method,seconds,cost: one line per new best plan.
std::string write_convergence_csv(const std::vector<Row>& rows);

// Per row with a trajectory: its start and final cost, the time to within
// 1% of the final plan and the time to the final plan.
std::string write_convergence_markdown(const std::vector<Row>& rows);

// One chart's lines: the rows of `family` with a trajectory, each against
// the best cost of its instance over all rows.
struct ChartLine {
  std::string name;
  std::vector<std::pair<double, double>> points;
  double reference = 0;
  double end = 0;
};
std::vector<ChartLine> chart_lines(const std::vector<Row>& rows, const std::string& family);

}  // namespace spaplan::bench
