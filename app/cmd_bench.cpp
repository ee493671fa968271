#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <unistd.h>

#include "common.hpp"
#include "spaplan/bench/convergence.hpp"
#include "spaplan/bench/external.hpp"
#include "spaplan/bench/runner.hpp"
#include "spaplan/render/render.hpp"

namespace spaplan::app {

namespace {

struct BenchArgs {
  std::vector<std::string> scenarios;  // files instead of the generated grid
  std::string families = bench::kDefaultFamily;
  std::string vehicles = "2,3";
  std::string tasks = "4,6";
  std::string seeds = "1,2,3";
  std::string methods;  // default: every registered method
  double time_limit = 10;
  std::string objective;
  std::string csv, md, shard;
  std::string convergence;  // a folder for the convergence table, CSV and charts
  std::vector<std::string> from_csv;
  std::vector<std::string> externals;  // --external [NAME=]CMD
  bool no_header = false;
  bool in_process = false;
  bool deterministic = false;
  double grace = 10;
};

std::vector<int> int_list(const std::string& text, const char* what, long long lo, long long hi) {
  std::vector<int> out;
  for (long long v : bench::parse_int_list(text, what)) {
    if (v < lo || v > hi) throw mission::InputError(what, fmt::format("{} is out of range {}..{}", v, lo, hi));
    out.push_back(static_cast<int>(v));
  }
  return out;
}

void write_output(const std::string& path, const std::string& text) {
  if (path == "-")
    std::cout << text;
  else
    write_file_atomic(path, text);
}

// `--convergence DIR`: the table of times to within 1%, the trajectories
// and one chart per family (bench/convergence.hpp).
void write_convergence(const std::string& dir, const std::vector<bench::Row>& rows, double time_limit) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw mission::InputError("--convergence", fmt::format("cannot create folder {}: {}", dir, ec.message()));
  const std::filesystem::path d(dir);
  write_file_atomic((d / "convergence.csv").string(), bench::write_convergence_csv(rows));
  write_file_atomic((d / "convergence.md").string(), bench::write_convergence_markdown(rows));
  std::vector<std::string> families;
  for (const auto& r : rows)
    if (!r.trajectory.empty() && std::find(families.begin(), families.end(), r.family) == families.end())
      families.push_back(r.family);
  for (const auto& f : families) {
    std::vector<render::ConvergenceSeries> series;
    for (auto& l : bench::chart_lines(rows, f)) series.push_back({l.name, l.points, l.reference, l.end});
    render::ConvergenceOptions co;
    co.t_max = std::max(1.0, time_limit);
    const std::string name = f.empty() ? "scenarios" : f;
    write_file_atomic((d / fmt::format("convergence-{}.svg", name)).string(),
                      render::render_convergence(fmt::format("{}: best plan so far, above the best of the run", name),
                                                 series, co));
  }
}

int run_bench_cmd(const BenchArgs& a, bool grid_given) {
  // Report mode: render concatenated shard CSVs, run nothing.
  if (!a.from_csv.empty()) {
    std::vector<bench::Row> rows;
    for (const auto& f : a.from_csv) {
      try {
        auto more = bench::read_csv(read_text(f, "cannot open file"), f);
        rows.insert(rows.end(), more.begin(), more.end());
      } catch (const std::invalid_argument& e) {
        throw mission::InputError("--from-csv", e.what());
      }
    }
    std::vector<std::string> methods = a.methods.empty() ? std::vector<std::string>{} : bench::parse_word_list(a.methods);
    const std::string md = bench::write_markdown(rows, methods);
    if (!a.csv.empty()) write_output(a.csv, bench::write_csv(rows, !a.no_header));
    write_output(a.md.empty() ? "-" : a.md, md);
    return kOk;
  }

  bench::BenchOptions o;
  const auto known = planner_names();
  o.methods = a.methods.empty() ? known : bench::parse_word_list(a.methods);
  if (o.methods.empty()) throw mission::InputError("--methods", "no method given");
  for (const auto& m : o.methods)
    if (!pipeline::find_planner(m))
      throw mission::InputError("--methods",
                                fmt::format("unknown method \"{}\" (known: {})", m, fmt::join(known, ", ")));
  try {
    o.externals = bench::parse_externals(a.externals, o.methods);
  } catch (const std::invalid_argument& e) {
    throw mission::InputError("--external", e.what());
  }
  o.make = [](const std::string& m) { return make_planner(m); };
  o.time_limit = a.time_limit;
  o.isolate = !a.in_process;
  o.grace = a.grace;
  o.objective = mission::cost_kind_from_string(a.objective);

  // The instances: the scenario files given, else the generated grid.
  std::vector<bench::Instance> instances;
  bench::Shard shard;
  try {
    if (!a.shard.empty()) shard = bench::parse_shard(a.shard);
    if (!a.scenarios.empty()) {
      if (grid_given)
        throw mission::InputError("bench", "give scenario files or --family/--vehicles/--tasks/--seeds, not both");
      for (const auto& f : bench::shard_slice(a.scenarios, shard)) instances.push_back(bench::make_instance(load_scenario(f)));
    } else {
      const auto families = bench::parse_word_list(a.families);
      const auto& fams = bench::family_names();
      for (const auto& f : families)
        if (std::find(fams.begin(), fams.end(), f) == fams.end())
          throw mission::InputError("--family",
                                    fmt::format("unknown family \"{}\" (known: {})", f, fmt::join(fams, ", ")));
      std::vector<std::uint64_t> seeds;
      for (long long s : bench::parse_int_list(a.seeds, "--seeds")) {
        if (s < 0) throw mission::InputError("--seeds", "seeds are non-negative");
        seeds.push_back(static_cast<std::uint64_t>(s));
      }
      auto specs = bench::grid(families, int_list(a.vehicles, "--vehicles", 1, bench::kMaxVehicles),
                               int_list(a.tasks, "--tasks", 1, bench::kMaxTasks), seeds);
      for (const auto& s : bench::shard_slice(specs, shard)) instances.push_back(bench::make_instance(s));
    }
  } catch (const std::invalid_argument& e) {
    throw mission::InputError("bench", e.what());
  }

  // A progress line only for a person watching (stderr is a terminal).
  const bool tty = ::isatty(2) != 0;
  bool line_open = false;
  if (tty)
    o.progress = [&line_open](std::size_t i, std::size_t n, const std::string& inst, const std::string& m) {
      std::cerr << fmt::format("\r[{}/{}] {} {} ...\x1b[K", i, n, inst, m) << std::flush;
      line_open = true;
    };
  o.report = [&line_open](const std::string& text) {
    if (line_open) std::cerr << "\n";
    line_open = false;
    std::cerr << text << "\n";
  };
  install_sigint_handler();
  o.stop = &interrupted();

  bench::BenchSummary sum = bench::run_bench(instances, o);
  if (line_open) std::cerr << "\r\x1b[K";
  if (a.deterministic)
    for (auto& r : sum.rows) r.seconds = 0;

  if (!a.csv.empty()) write_output(a.csv, bench::write_csv(sum.rows, !a.no_header));
  if (!a.convergence.empty()) write_convergence(a.convergence, sum.rows, a.time_limit);
  std::vector<std::string> columns = o.methods;
  for (const auto& e : o.externals) columns.push_back(e.name);
  if (!a.md.empty() || a.csv.empty()) write_output(a.md.empty() ? "-" : a.md, bench::write_markdown(sum.rows, columns));
  std::size_t errors = 0;
  for (const auto& r : sum.rows) errors += r.status == "error";
  std::cerr << fmt::format(
      "bench: {} instances, {} runs, {} error rows, {} verification failures, {} bound conflicts, {} crashes{}{}\n",
      sum.rows.size() / std::max<std::size_t>(1, columns.size()), sum.rows.size(), errors, sum.verify_failures,
      sum.bound_conflicts, sum.crashes,
      o.externals.empty() ? "" : fmt::format(", {} invalid external plans", sum.outside_invalid),
      sum.interrupted ? " (interrupted)" : "");
  // Any of these is a bug in a method: exit 4 (internal error), after the
  // tables are written.
  if (sum.verify_failures || sum.bound_conflicts || sum.crashes) return kInternal;
  if (sum.interrupted) return kInterrupted;
  // An invalid plan from an external program is its bug, not ours: exit 1
  // as `verify` and `gap` do.
  return sum.outside_invalid ? kVerifyFailed : kOk;
}

}  // namespace

void add_bench_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "bench", "Run methods on seeded instances (or scenario files); verified results as CSV and markdown");
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("SCENARIO", a->scenarios, "Scenario files to run instead of the generated grid");
  auto* fam = cmd->add_option("--family", a->families, "Instance families, comma-separated")->capture_default_str();
  auto* veh = cmd->add_option("--vehicles", a->vehicles, "Vehicle counts, e.g. 2,3 or 2-4")->capture_default_str();
  auto* tsk = cmd->add_option("--tasks", a->tasks, "Task counts, e.g. 4,8,12")->capture_default_str();
  auto* sds = cmd->add_option("--seeds", a->seeds, "Seeds, e.g. 1,2,3 or 1-10")->capture_default_str();
  cmd->add_option("--methods", a->methods, "Methods, comma-separated (default: every registered method)");
  cmd->add_option("--time-limit", a->time_limit, "Seconds per method and instance")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--objective", a->objective, "Cost (default: the scenario's)")
      ->check(CLI::IsMember({"cumulative", "minmax"}));
  cmd->add_option("--csv", a->csv, "Write one row per instance and method here (- for stdout)");
  cmd->add_option("--md", a->md, "Write the markdown tables here (default: stdout unless --csv is given)");
  cmd->add_option("--convergence", a->convergence,
                  "Write the anytime methods' convergence here (a folder): the time to within 1% of the final "
                  "plan (convergence.md), the new best plans (convergence.csv), one chart per family (SVG)");
  cmd->add_flag("--no-header", a->no_header, "Leave the CSV header out (to append shards)");
  cmd->add_option("--shard", a->shard, "Run only the I-th of N disjoint slices of the instances (I in 1..N)");
  cmd->add_flag("--in-process", a->in_process,
                "Solve in this process (for a debugger) instead of one child process per solve, which turns a "
                "crash into an error row");
  cmd->add_flag("--deterministic", a->deterministic,
                "Write every wall-clock time as 0, so that two runs' CSVs can be compared byte for byte");
  cmd->add_option("--grace", a->grace, "Kill a solve still running this many seconds after its time limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--external", a->externals,
                  "Also run this program on every instance: [NAME=]'CMD {scenario} {plan}' through /bin/sh "
                  "({time_limit} too); its plan is verified and scored (repeatable; docs/results.md)")
      ->allow_extra_args(false);  // one command per --external: scenario files may follow
  cmd->add_option("--from-csv", a->from_csv, "Render the markdown from these CSV files (concatenated shards); run nothing");
  cmd->callback([&run, a, fam, veh, tsk, sds] {
    const bool grid_given = fam->count() + veh->count() + tsk->count() + sds->count() > 0;
    run = [a, grid_given] { return run_bench_cmd(*a, grid_given); };
  });
}

}  // namespace spaplan::app
