// `spaplan options`: the planners' declared capabilities and options (the
// registry's tables; `--markdown` is what docs/algorithms.md shows).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>

#include "common.hpp"

namespace spaplan::app {

namespace {

int run_options(bool markdown) {
  if (markdown) {
    std::cout << pipeline::planners_markdown() << "\n" << pipeline::options_markdown();
    return kOk;
  }
  for (const auto& s : pipeline::planner_specs()) {
    std::vector<std::string> can;
    if (s.exact_completion && s.exact_assignment) can.push_back("exact");
    else if (s.exact_completion) can.push_back("exact (completion)");
    if (!s.dot_assignment) can.push_back("no --dot assignment");
    if (s.proves_infeasible) can.push_back("proves infeasible");
    if (s.proves_bounds) can.push_back("bounds");
    if (s.refines) can.push_back("refines");
    std::cout << fmt::format("{:<10} {}\n{:<10} [{}]\n", s.name, s.summary, "", fmt::join(can, ", "));
  }
  std::cout << "\n";
  for (const auto& r : pipeline::planner_options())
    std::cout << fmt::format("{:<14} {:<16} {:<8} default {:<8} ({}) {}\n", r.spec.name,
                             r.spec.flag.empty() ? "(API only)" : r.spec.flag, schedule::to_string(r.spec.type),
                             r.spec.default_text, fmt::join(r.methods, ", "), r.spec.help);
  return kOk;
}

}  // namespace

void add_options_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("options", "List the planners, what each can do, and their options");
  auto markdown = std::make_shared<bool>(false);
  cmd->add_flag("--markdown", *markdown, "Print the tables of docs/algorithms.md (\"Planners and their options\")");
  cmd->callback([&run, markdown] { run = [markdown] { return run_options(*markdown); }; });
}

}  // namespace spaplan::app
