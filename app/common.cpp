#include "common.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>

#include <unistd.h>

#include "spaplan/interop/uxas.hpp"

namespace spaplan::app {

void set_travel(mission::Scenario& s, const std::string& travel) {
  if (auto t = mission::travel_from_string(travel)) s.travel = *t;
}

mission::CostKind objective_or(const std::string& word, mission::CostKind fallback) {
  return mission::cost_kind_from_string(word).value_or(fallback);
}

mission::DotSemantics dot_or(const std::string& word, mission::DotSemantics fallback) {
  return mission::dot_from_string(word).value_or(fallback);
}

schedule::LoiterPattern loiter_of(const std::string& word) {
  return word == "circle" ? schedule::LoiterPattern::Circle : schedule::LoiterPattern::Hexagon;
}

void print_summary(const schedule::Plan& plan, std::ostream& os, std::optional<double> replanned_at) {
  os << fmt::format("scenario {}  {}method {}  objective {}  status {}\n", plan.scenario,
                    replanned_at ? fmt::format("replanned at {}  ", *replanned_at) : std::string(), plan.method,
                    mission::to_string(plan.objective), schedule::to_string(plan.status));
  // A gap only where a bound was proven and the cost is positive.
  if (!std::isfinite(plan.lower_bound)) {
    os << fmt::format("cost {:.1f}  lower bound none  gap none", plan.cost);
  } else if (plan.cost > 0) {
    os << fmt::format("cost {:.1f}  lower bound {:.1f}  gap {:.2f}%", plan.cost, plan.lower_bound,
                      100 * (plan.cost - plan.lower_bound) / plan.cost);
  } else {
    os << fmt::format("cost {:.1f}  lower bound {:.1f}  gap {}", plan.cost, plan.lower_bound,
                      plan.lower_bound >= plan.cost ? "0.00%" : "none");
  }
  // `exact`: which stage proved the bound.
  if (auto it = plan.stats.find("proved_by"); it != plan.stats.end() && it->is_string())
    os << "  proved by " << it->get<std::string>();
  os << "\n";
  for (const auto& v : plan.vehicles) {
    os << fmt::format("vehicle {}  completion {:.1f}\n", v.id, v.completion);
    for (const auto& s : v.schedule) {
      os << fmt::format("  {:<10} atom {:<3} arrive {:>9.1f}  start {:>9.1f}  end {:>9.1f}  loiter {:>8.1f}", s.task,
                        s.atom, s.arrive, s.start, s.end, s.loiter);
      if (replanned_at) os << (s.start < *replanned_at ? "  past" : "  new");
      os << "\n";
    }
  }
}

int report_no_plan(const schedule::Problem& p, const std::string& method, const schedule::SolveResult& r,
                   const std::string& output, std::ostream& err) {
  using schedule::Status;
  const Status st = r.status;
  if (st == Status::Infeasible) {
    err << "infeasible: " << r.message << "\n";
  } else if (st == Status::Error) {
    err << "error: " << (r.message.empty() ? "no plan found" : r.message) << "\n";
  } else {
    err << fmt::format("no plan found (status {}): {}\n", schedule::to_string(st),
                       r.message.empty() ? "the solve stopped before it found one; nothing was proven" : r.message);
  }
  // Exit 5 only: a script must not read an earlier run's plan as this
  // run's. Bad input and a proven infeasibility leave an existing file as
  // it was ("nothing lost", docs/reliability.md).
  if (!output.empty() && st != Status::Error && st != Status::Infeasible && st != Status::Interrupted) {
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
  if (st == Status::Infeasible) return kInfeasible;
  if (st == Status::Interrupted) return kInterrupted;
  if (st == Status::Error) return kBadInput;
  return kNoPlan;
}

void drop_wall_clock(nlohmann::json& stats, const std::string& method) {
  const schedule::PlannerSpecs* specs = find_planner(method);
  schedule::drop_wall_clock(stats, specs ? specs->stats : std::vector<schedule::StatSpec>{});
}

mission::Scenario load_scenario(const std::string& path, std::string* spec_origin, const UxasChoice& uxas,
                                std::optional<long long>* node_limit) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) return mission::read_scenario_file(path);
  interop::ImportOptions o;
  o.uxas_cfg = uxas.cfg;
  o.request = uxas.request;
  interop::ImportResult r = interop::import_uxas(path, o);
  for (const std::string& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (spec_origin && !r.request_file.empty()) *spec_origin = r.request_file + ": TaskRelationships";
  if (node_limit) *node_limit = r.node_limit;
  return std::move(r.scenario);
}

void add_uxas_options(CLI::App& cmd, UxasChoice& uxas) {
  cmd.add_option("--uxas-cfg", uxas.cfg,
                 "UxAS configuration file for a folder of messages (default: *cfg*.xml in the folder, or beside a "
                 "MessagesToSend folder; "
                 "\"none\": ignore it)");
  cmd.add_option("--request", uxas.request,
                 "Automation request to plan when the folder has several: its file name (default: the one the UxAS "
                 "cfg sends last)");
}

namespace {

// The validator of an option's flag: CLI11's own where one fits (their
// messages are the ones users have seen), else the declared range.
CLI::Validator validator_of(const schedule::OptionSpec& o) {
  if (o.type == schedule::OptionType::Choice) return CLI::IsMember(o.choices);
  if (o.type == schedule::OptionType::Double && o.min && *o.min == 0 && !o.max) return CLI::NonNegativeNumber;
  return CLI::Validator(
      [o](std::string& text) -> std::string {
        std::string why;
        return schedule::parse_option(o, text, &why) ? std::string() : why;
      },
      schedule::to_string(o.type));
}

}  // namespace

void add_planner_options(CLI::App& cmd, const std::shared_ptr<schedule::OptionValues>& values) {
  for (const RegisteredOption& r : planner_options()) {
    const schedule::OptionSpec& o = r.spec;
    if (o.flag.empty()) continue;
    cmd.add_option_function<std::string>(
           o.flag,
           [values, o](const std::string& text) {
             if (o.type == schedule::OptionType::Double) {
               double v = 0;
               CLI::detail::lexical_cast(text, v);  // validated above
               values->set(o.name, v);
             } else if (auto v = schedule::parse_option(o, text, nullptr)) {
               values->set(o.name, *v);
             }
           },
           o.help)
        ->check(validator_of(o))
        ->type_name(o.type == schedule::OptionType::Double ? "FLOAT"
                    : o.type == schedule::OptionType::Int  ? "INT"
                                                           : "TEXT");
  }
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

std::atomic<bool>& interrupted() {
  static std::atomic<bool> flag{false};
  return flag;
}

namespace {
extern "C" void on_sigint(int) { interrupted().store(true); }
}  // namespace

void install_sigint_handler() { std::signal(SIGINT, on_sigint); }

}  // namespace spaplan::app
