// `spaplan gap`: plan files made elsewhere, verified and scored against the
// best bound proven on their scenario (external.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "spaplan/bench/external.hpp"
#include "spaplan/mission/mission.hpp"

namespace spaplan::bench {

namespace {

// The method column of a plan's row: its method, else its file name; the
// file joins it when another row already has that name.
std::string label_of(const PlanFile& f, const std::vector<Row>& rows) {
  const std::string file = std::filesystem::path(f.path).filename().string();
  std::string label = f.plan.method.empty() ? file : f.plan.method;
  const bool taken = std::any_of(rows.begin(), rows.end(), [&](const Row& r) { return r.method == label; });
  return taken ? fmt::format("{} ({})", label, f.path) : label;
}

}  // namespace

GapReport gap_report(const Instance& inst, const std::vector<PlanFile>& plans, const GapOptions& o) {
  if (!o.bench.externals.empty()) throw std::invalid_argument("gap: externals are not run here");
  GapReport rep;
  rep.instance = inst.name;
  const mission::Mission mission(inst.scenario);
  const schedule::Problem problem =
      schedule::bind(mission, o.bench.objective.value_or(inst.scenario.objective), mission.scenario().dot);
  rep.objective = problem.cost;
  rep.dot = problem.dot;

  if (!o.user_bound) {
    // The bounding methods exactly as bench runs them (child processes,
    // time limit, grace); finish_instance below scores the plans.
    BenchOptions bo = o.bench;
    bo.progress = nullptr;
    std::vector<Row> bound_rows = run_instance(inst, bo, rep.summary);
    if (rep.summary.interrupted) return rep;
    for (auto& r : bound_rows) {
      rep.rows.push_back(std::move(r));
      rep.plans.emplace_back();
    }
  }
  const std::size_t first_plan = rep.rows.size();
  Row base = row_of(inst);
  for (const auto& a : problem.atoms) base.objectives += static_cast<int>(a.vehicles.size());
  for (const auto& f : plans) {
    base.method = label_of(f, rep.rows);
    OutsideResult res = score_plan(problem, f.plan, base);
    rep.summary.outside_invalid += !res.violations.empty();
    if (!res.report.empty() && o.bench.report) o.bench.report(fmt::format("{}: {}", f.path, res.report));
    rep.rows.push_back(std::move(res.row));
    rep.plans.push_back(f.path);
  }

  if (o.user_bound) {
    // Not proven here: gaps only, no optimality and no cross-checks.
    rep.bound = *o.user_bound;
    rep.user_bound = true;
    for (auto& r : rep.rows)
      if (r.cost) {
        r.gap = gap_to(*r.cost, rep.bound);
        if (*r.cost < rep.bound - 1e-6 * std::max(1.0, std::abs(*r.cost)))
          r.message = fmt::format("the verified cost is below your bound {:.6g}{}{}", rep.bound,
                                  r.message.empty() ? "" : "; ", r.message);
      }
    return rep;
  }
  // Interrupted or not, the bound rows are whole here (run_instance drops a
  // partial instance).
  finish_instance(rep.rows, first_plan, inst.name, o.bench, rep.summary);
  rep.bound = best_bound(rep.rows);
  return rep;
}

namespace {

std::string cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string write_gap_markdown(const GapReport& r) {
  std::string out = fmt::format("Gap report for {} ({} cost, `.` as {}).\n\n", cell(r.instance),
                                mission::to_string(r.objective), mission::to_string(r.dot));
  if (r.user_bound) {
    out += fmt::format("Bound: {:.6g}, given with --bound: yours, not proven here.", r.bound);
  } else {
    std::vector<std::string> by;
    for (std::size_t k = 0; k < r.rows.size(); ++k)
      if (r.plans[k].empty() && r.rows[k].status != "error" && r.rows[k].lower_bound &&
          *r.rows[k].lower_bound == r.bound)
        by.push_back(r.rows[k].method);
    if (by.empty())
      out += "Bound: none proven (0) by the bounding methods; each gap is then 100%, an upper bound on the true gap.";
    else
      out += fmt::format("Bound: {:.6g}, proven by {}.", r.bound, fmt::join(by, ", "));
  }
  out += " gap = (cost - bound) / cost. Plans are verified before they are scored; an invalid plan has no cost and "
         "no gap, and a plan's own status and lower bound are not counted.\n\n";
  out += "| instance | method | plan | status | cost | lower bound | gap | message |\n";
  out += "|---|---|---|---|---:|---:|---:|---|\n";
  auto num = [](const std::optional<double>& v) { return v ? fmt::format("{:.3f}", *v) : std::string(); };
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    const Row& row = r.rows[k];
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", cell(row.instance), cell(row.method),
                       r.plans[k].empty() ? "(bound)" : cell(r.plans[k]), cell(row.status), num(row.cost),
                       num(row.lower_bound), row.gap ? fmt::format("{:.2f}%", 100 * *row.gap) : std::string(),
                       cell(row.message));
  }
  return out;
}

}  // namespace spaplan::bench
