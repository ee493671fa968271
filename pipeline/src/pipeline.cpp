#include "spaplan/pipeline/pipeline.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include "spaplan/interop/lmcp.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/pipeline/registry.hpp"
#include "spaplan/render/render.hpp"
#include "spaplan/schedule/verify.hpp"

namespace spaplan::pipeline {

bool node_limit_from_cfg(const Limits& l) { return l.node_limit < 0 && l.cfg_nodes && *l.cfg_nodes >= 0; }

schedule::Termination termination(const Limits& l, const std::atomic<bool>* stop) {
  schedule::Termination t = schedule::Termination::flag(stop);
  if (l.time_limit >= 0) t = t | schedule::Termination::time_limit(l.time_limit);
  // UxAS's NumberNodesMaximum means what spaplan's node limit means (0: the
  // first plan); a limit given on the command line wins.
  if (l.node_limit >= 0)
    t = t | schedule::Termination::node_limit(l.node_limit);
  else if (node_limit_from_cfg(l))
    t = t | schedule::Termination::node_limit(*l.cfg_nodes);
  if (l.memory_limit_mb > 0)
    t = t | schedule::Termination::memory_limit(static_cast<std::size_t>(l.memory_limit_mb * 1024 * 1024));
  return t;
}

Verified solve_verified(schedule::Planner& planner, const schedule::Problem& p, const schedule::SolveOptions& o,
                        const schedule::Termination& stop) {
  Verified v;
  const auto t0 = std::chrono::steady_clock::now();
  v.result = planner.solve(p, o, stop);
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Every plan is checked against the semantics before it is printed.
  if (v.result.plan) v.violations = schedule::verify(p, *v.result.plan);
  return v;
}

int report_violations(const std::string& what, const std::vector<std::string>& violations, std::ostream& err) {
  err << fmt::format("internal error: {} fails verification ({} violations):\n", what, violations.size());
  for (const auto& e : violations) err << "  " << e << "\n";
  return kInternal;
}

void drop_wall_clock(nlohmann::json& stats, const std::string& method) {
  const schedule::PlannerSpecs* specs = find_planner(method);
  schedule::drop_wall_clock(stats, specs ? specs->stats : std::vector<schedule::StatSpec>{});
}

void finish_stats(schedule::Plan& plan, const schedule::Termination& stop, bool deterministic) {
  plan.stats["seconds"] = stop.elapsed();
  if (deterministic) drop_wall_clock(plan.stats, plan.method);
}

std::string write_outputs(const schedule::Problem& p, const schedule::Plan& plan, const Outputs& out) {
  std::string text = schedule::write_plan_json(plan);
  if (!out.plan.empty()) write_file_atomic(out.plan, text);
  if (!out.lmcp.empty()) write_file_atomic(out.lmcp, interop::write_automation_response(p.m().scenario(), plan));
  // Pictures only of a verified plan (the callers verified it).
  if (!out.svg.empty()) write_file_atomic(out.svg, render::render_svg_map(p, plan));
  if (!out.gantt.empty()) write_file_atomic(out.gantt, render::render_gantt(p, plan));
  return text;
}

int report_no_plan(const schedule::Problem& p, const std::string& method, const schedule::SolveResult& r,
                   const std::string& output, std::ostream& err) {
  using schedule::Status;
  const Status st = r.status;
  if (!r.ok()) {
    err << "error: " << (r.message.empty() ? "no plan found" : r.message) << "\n";
  } else if (st == Status::Infeasible) {
    err << "infeasible: " << r.message << "\n";
  } else {
    err << fmt::format("no plan found (status {}): {}\n", schedule::to_string(st),
                       r.message.empty() ? "the solve stopped before it found one; nothing was proven" : r.message);
  }
  // Exit 5 only: a script must not read an earlier run's plan as this
  // run's. Bad input and a proven infeasibility leave an existing file as
  // it was ("nothing lost", docs/reliability.md).
  if (!output.empty() && r.ok() && st != Status::Infeasible && st != Status::Interrupted) {
    schedule::Plan rec;
    rec.scenario = p.m().scenario().name;
    rec.spec = p.m().scenario().spec;
    rec.objective = p.cost;
    rec.dot = p.dot;
    rec.method = method;
    rec.cost = std::numeric_limits<double>::infinity();
    rec.lower_bound = -std::numeric_limits<double>::infinity();  // none claimed
    rec.status = st;
    rec.stats = {{"plan_found", false}, {"message", r.message}};
    write_file_atomic(output, schedule::write_plan_json(rec));
  }
  if (!r.ok()) return kBadInput;
  if (st == Status::Infeasible) return kInfeasible;
  if (st == Status::Interrupted) return kInterrupted;
  return kNoPlan;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  fs::path target(path);
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw mission::InputError(path, "is a directory, expected a file name to write");
  fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fs::path tmp = dir / fmt::format(".{}.tmp.{}", target.filename().string(), ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw mission::InputError(path, fmt::format("cannot write: {}", std::strerror(errno)));
    out << content;
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw mission::InputError(path, "write failed");
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw mission::InputError(path, fmt::format("cannot write: {}", ec.message()));
  }
}

}  // namespace spaplan::pipeline
