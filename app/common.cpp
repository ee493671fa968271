#include "common.hpp"

#include <fmt/format.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>

namespace spaplan::app {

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

void add_plan_flags(CLI::App& cmd, PlanFlags& f, const PlanFlagTexts& t) {
  cmd.add_option("--method", f.method, t.method)->check(CLI::IsMember(planner_names()))->capture_default_str();
  cmd.add_option("--objective", f.objective, t.objective)->check(CLI::IsMember({"cumulative", "minmax"}));
  cmd.add_option("--dot", f.dot, t.dot)->check(CLI::IsMember({"completion", "assignment"}));
  cmd.add_option("-o,--output", f.output, t.output);
  if (t.after_output) t.after_output(cmd);
  cmd.add_option("--travel", f.travel, t.travel)->check(CLI::IsMember({"euclid", "visibility", "dubins"}));
  cmd.add_option("--svg", f.svg, t.svg);
  cmd.add_option("--gantt", f.gantt, t.gantt);
  cmd.add_flag("--json", f.json, "Print the plan as JSON instead of a summary");
  cmd.add_flag("-q,--quiet", f.quiet, "Print nothing on success");
  cmd.add_flag("--deterministic", f.deterministic, "Leave wall-clock figures out of stats (bit-for-bit output)");
  cmd.add_flag("--verbose", f.verbose, "Show solver logs on stderr");
  cmd.add_option("--node-limit", f.limits.node_limit, "Stop the search after N nodes (0: first incumbent)")
      ->check(t.nodes);
  cmd.add_option("--time-limit", f.limits.time_limit, "Stop after S seconds with the best plan so far")
      ->check(t.seconds);
  cmd.add_option("--memory-limit", f.limits.memory_limit_mb, "Search memory ceiling in MiB")->check(t.mib);
  cmd.add_option("--loiter", f.loiter, "Loiter pattern drawn in waypoints")
      ->check(CLI::IsMember({"hexagon", "circle"}))
      ->capture_default_str();
  add_uxas_options(cmd, f.uxas);
}

schedule::SolveOptions solve_options(const PlanFlags& f) {
  schedule::SolveOptions o;
  o.loiter = loiter_of(f.loiter);
  o.verbose = f.verbose;
  if (f.verbose) o.log = [](const std::string& line) { std::cerr << line << "\n"; };
  return o;
}

void print_plan(const PlanFlags& f, const schedule::Plan& plan, const std::string& json,
                std::optional<double> replanned_at) {
  if (f.json)
    std::cout << json;
  else if (!f.quiet)
    print_summary(plan, std::cout, replanned_at);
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
  for (const pipeline::RegisteredOption& r : pipeline::planner_options()) {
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

std::string read_text(const std::string& path, const char* failure) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw mission::InputError(path, failure);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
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
