#include "spaplan/bench/runner.hpp"
#include "spaplan/bench/external.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <new>
#include <sstream>
#include <stdexcept>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/pipeline/pipeline.hpp"
#include "child.hpp"
#include "text.hpp"

namespace spaplan::bench {

Instance make_instance(const InstanceSpec& spec) {
  Instance i;
  i.name = spec.name();
  i.family = spec.family;
  i.vehicles = spec.vehicles;
  i.tasks = spec.tasks;
  i.seed = spec.seed;
  i.scenario = generate(spec);
  return i;
}

Instance make_instance(mission::Scenario scenario) {
  Instance i;
  i.name = scenario.name;
  if (auto spec = parse_instance_name(scenario.name)) {
    i.family = spec->family;
    i.seed = spec->seed;
  }
  // The sizes are those of the file, whatever its name says.
  i.vehicles = static_cast<int>(scenario.vehicles.size());
  i.tasks = static_cast<int>(scenario.tasks.size());
  i.scenario = std::move(scenario);
  return i;
}
using detail::split_on;
using detail::to_number;
using detail::trim;

std::vector<long long> parse_int_list(std::string_view text, std::string_view what) {
  std::vector<long long> out;
  for (auto item : split_on(text, ',')) {
    item = trim(item);
    if (item.empty()) continue;
    // A range "a-b" (a leading '-' would be a negative number: not a range).
    const auto dash = item.find('-', 1);
    if (dash != std::string_view::npos) {
      auto a = to_number<long long>(trim(item.substr(0, dash)));
      auto b = to_number<long long>(trim(item.substr(dash + 1)));
      if (!a || !b || *a > *b)
        throw std::invalid_argument(fmt::format("{}: bad range \"{}\" (expected A-B with A <= B)", what, item));
      if (*b - *a > 100000) throw std::invalid_argument(fmt::format("{}: range \"{}\" is too long", what, item));
      for (long long v = *a; v <= *b; ++v) out.push_back(v);
    } else {
      auto v = to_number<long long>(item);
      if (!v) throw std::invalid_argument(fmt::format("{}: \"{}\" is not an integer", what, item));
      out.push_back(*v);
    }
  }
  if (out.empty()) throw std::invalid_argument(fmt::format("{}: empty list", what));
  return out;
}

std::vector<std::string> parse_word_list(std::string_view text) {
  std::vector<std::string> out;
  for (auto item : split_on(text, ','))
    if (!trim(item).empty()) out.emplace_back(trim(item));
  return out;
}

std::vector<InstanceSpec> grid(const std::vector<std::string>& families, const std::vector<int>& vehicles,
                               const std::vector<int>& tasks, const std::vector<std::uint64_t>& seeds) {
  std::vector<InstanceSpec> out;
  for (const auto& f : families)
    for (int v : vehicles)
      for (int t : tasks)
        for (auto s : seeds) out.push_back({f, v, t, s});
  return out;
}

Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  std::optional<int> i, n;
  if (slash != std::string_view::npos) {
    i = to_number<int>(trim(text.substr(0, slash)));
    n = to_number<int>(trim(text.substr(slash + 1)));
  }
  if (!i || !n || *n < 1 || *i < 1 || *i > *n)
    throw std::invalid_argument(fmt::format("--shard: expected I/N with 1 <= I <= N, got \"{}\"", text));
  return {*i, *n};
}

double gap_to(double cost, double bound) { return cost > 0 ? (cost - bound) / cost : 0.0; }

double best_bound(const std::vector<Row>& rows) {
  double lb = 0;
  for (const auto& r : rows)
    if (r.status != "error" && r.lower_bound) lb = std::max(lb, *r.lower_bound);
  return lb;
}

namespace {

std::optional<long long> nodes_of(const nlohmann::json& stats) {
  for (const char* key : {"nodes", "candidates"}) {
    auto it = stats.find(key);
    if (it != stats.end() && it->is_number()) return it->get<long long>();
  }
  return std::nullopt;
}

// The new best plans of an anytime method: (seconds, cost) from
// `trajectory_seconds` and `trajectory` ([round, cost] pairs), when both
// are there and agree in length.
std::vector<std::pair<double, double>> trajectory_of(const nlohmann::json& stats) {
  std::vector<std::pair<double, double>> out;
  auto t = stats.find("trajectory_seconds");
  auto c = stats.find("trajectory");
  if (t == stats.end() || c == stats.end() || !t->is_array() || !c->is_array() || t->size() != c->size()) return out;
  for (std::size_t i = 0; i < t->size(); ++i) {
    const auto& pair = (*c)[i];
    if (!(*t)[i].is_number() || !pair.is_array() || pair.size() != 2 || !pair[1].is_number()) return {};
    out.push_back({(*t)[i].get<double>(), pair[1].get<double>()});
  }
  return out;
}

// What one solve produced: its row, and the loud reports it calls for.
struct Outcome {
  Row row;
  int verify_failures = 0;
  int crashes = 0;
  std::string report;
};

// Solves and verifies in this process.
Outcome solve_here(const schedule::Problem& problem, const Row& base, const BenchOptions& o) {
  Outcome out;
  Row& r = out.row;
  r = base;
  auto planner = o.make ? o.make(r.method) : nullptr;
  if (!planner) throw std::invalid_argument(fmt::format("unknown method \"{}\"", r.method));
  pipeline::Limits limits;
  limits.time_limit = o.time_limit;
  const schedule::Termination stop = pipeline::termination(limits, o.stop);
  pipeline::Verified v;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    v = pipeline::solve_verified(*planner, problem, schedule::SolveOptions{}, stop);
  } catch (const std::bad_alloc&) {
    v = {};
    v.result = schedule::SolveResult::failure("out of memory");
  } catch (const std::exception& e) {
    // A method that throws is a row with status error, not a crash.
    v = {};
    v.result = schedule::SolveResult::failure(e.what());
  }
  if (!v.result.plan && v.seconds == 0)
    v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const schedule::SolveResult& res = v.result;
  r.seconds = v.seconds;
  r.status = res.word();
  r.message = res.message;
  if (res.plan) {
    const schedule::Plan& plan = *res.plan;
    // Every plan is checked before it counts; a failure is a bug.
    const auto& errs = v.violations;
    if (!errs.empty()) {
      ++out.verify_failures;
      out.report = fmt::format("VERIFICATION FAILED: {} on {} ({} violations):", r.method, r.instance, errs.size());
      for (const auto& e : errs) out.report += "\n  " + e;
      r.status = "error";
      r.message = fmt::format("plan fails verification ({} violations): {}", errs.size(), errs.front());
    } else {
      r.cost = plan.cost;
      if (std::isfinite(plan.lower_bound)) r.lower_bound = plan.lower_bound;  // else none proven
      r.nodes = nodes_of(plan.stats);
      r.trajectory = trajectory_of(plan.stats);
    }
  } else if (res.ok() && res.status != schedule::Status::Infeasible &&
             res.lower_bound > 0 && std::isfinite(res.lower_bound)) {
    r.lower_bound = res.lower_bound;  // stopped without a plan, with a bound
  }
  return out;
}

void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// Solves in a child process, so a method that crashes (a segfault in a
// solver library) or ignores its time limit costs one row, not the sweep.
// The child sends its row back through a pipe (full precision), then its
// counters and its report.
Outcome solve_isolated(const schedule::Problem& problem, const Row& base, const BenchOptions& o) {
  if (!o.make || !o.make(base.method)) throw std::invalid_argument(fmt::format("unknown method \"{}\"", base.method));
  int fds[2];
  std::string no_child;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = detail::fork_with_pipe(fds, &no_child);
  if (pid < 0) return solve_here(problem, base, o);  // no child to be had: solve here
  if (pid == 0) {
    ::close(fds[0]);
    // Default actions, so a crash ends the child instead of running the
    // parent's handlers (Catch2 installs some in the tests).
    for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL}) std::signal(sig, SIG_DFL);
    Outcome out;
    try {
      out = solve_here(problem, base, o);
    } catch (const std::exception& e) {
      out.row = base;
      out.row.status = "error";
      out.row.message = e.what();
    }
    write_all(fds[1], "R " + detail::format_row(out.row, true));
    write_all(fds[1], fmt::format("V {}\n", out.verify_failures));
    // The trajectory (not a CSV column): "T s c s c ...".
    std::string traj = "T";
    for (const auto& [t, c] : out.row.trajectory) traj += fmt::format(" {} {}", t, c);
    write_all(fds[1], traj + "\n");
    write_all(fds[1], out.report);
    ::close(fds[1]);
    ::_exit(0);  // no atexit handlers, no stdio flush: those belong to the parent
  }
  ::close(fds[1]);
  std::string data;
  bool killed = false;
  const double wall = o.time_limit + o.grace;
  for (;;) {
    const double left = wall - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) {
      ::kill(pid, SIGKILL);
      killed = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int rc = ::poll(&p, 1, static_cast<int>(std::min(left * 1000 + 1, 1000.0)));
    if (rc < 0 && errno != EINTR) break;
    if (rc <= 0) continue;  // timeout slice, or a signal (SIGINT: the child stops by itself)
    char buf[4096];
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the child is done
    data.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Outcome out;
  out.row = base;
  out.row.seconds = elapsed;
  if (killed) {
    out.row.status = schedule::to_string(schedule::Status::TimeLimit);
    out.row.message = fmt::format("killed: still running {:.0f} s after the time limit", o.grace);
    out.report = fmt::format("KILLED: {} on {} ignored its time limit of {} s", base.method, base.instance,
                             o.time_limit);
    return out;
  }
  if (WIFSIGNALED(status)) {
    ++out.crashes;
    out.row.status = "error";
    out.row.message = fmt::format("crashed: signal {} ({})", WTERMSIG(status), ::strsignal(WTERMSIG(status)));
    out.report = fmt::format("CRASHED: {} on {}: {}", base.method, base.instance, out.row.message);
    return out;
  }
  // Parse "R <row>\nV <n>\n<report>".
  const auto eol = data.find('\n');
  const auto eol2 = eol == std::string::npos ? eol : data.find('\n', eol + 1);
  if (data.rfind("R ", 0) != 0 || eol2 == std::string::npos || data.compare(eol + 1, 2, "V ") != 0) {
    ++out.crashes;
    out.row.status = "error";
    out.row.message = fmt::format("the solve process ended ({}) without a result",
                                  WIFEXITED(status) ? fmt::format("exit code {}", WEXITSTATUS(status)) : "?");
    out.report = fmt::format("CRASHED: {} on {}: {}", base.method, base.instance, out.row.message);
    return out;
  }
  auto rows = read_csv(data.substr(2, eol - 1), "solve process");
  if (rows.size() == 1) out.row = rows.front();
  out.verify_failures = std::atoi(data.c_str() + eol + 3);
  std::size_t rest = eol2 + 1;
  if (data.compare(rest, 1, "T") == 0) {
    const auto eol3 = data.find('\n', rest);
    std::istringstream in(data.substr(rest + 1, eol3 == std::string::npos ? std::string::npos : eol3 - rest - 1));
    double t = 0, c = 0;
    while (in >> t >> c) out.row.trajectory.push_back({t, c});
    rest = eol3 == std::string::npos ? data.size() : eol3 + 1;
  }
  out.report = data.substr(rest);
  return out;
}

}  // namespace

Row row_of(const Instance& inst) {
  Row r;
  r.instance = inst.name;
  r.family = inst.family;
  r.vehicles = inst.vehicles;
  r.tasks = inst.tasks;
  r.seed = inst.seed;
  return r;
}

std::vector<Row> run_instance(const Instance& inst, const BenchOptions& o, BenchSummary& sum, std::size_t run0,
                              std::size_t runs) {
  Row base = row_of(inst);
  // Bound once for all methods. A scenario that does not bind is an error
  // row for every method (the generator's tests rule this out for its own).
  std::optional<mission::Mission> mission;
  schedule::Problem problem;
  std::string bind_error;
  try {
    mission.emplace(inst.scenario);
    problem = schedule::bind(*mission, o.objective.value_or(inst.scenario.objective), mission->scenario().dot);
    for (const auto& a : problem.atoms) base.objectives += static_cast<int>(a.vehicles.size());
  } catch (const std::exception& e) {
    bind_error = e.what();
  }

  std::vector<Row> rows;
  const std::size_t runs_here = o.methods.size() + o.externals.size();
  for (std::size_t k = 0; k < runs_here; ++k) {
    if (o.stop && o.stop->load()) {
      sum.interrupted = true;
      return {};
    }
    const bool outside = k >= o.methods.size();
    Row r = base;
    r.method = outside ? o.externals[k - o.methods.size()].name : o.methods[k];
    if (o.progress) o.progress(run0 + k + 1, runs, inst.name, r.method);
    if (!bind_error.empty()) {
      r.status = "error";
      r.message = bind_error;
      rows.push_back(std::move(r));
      continue;
    }
    Outcome out;
    if (outside) {
      OutsideResult ext = run_external(o.externals[k - o.methods.size()], inst.scenario, problem, r, o);
      out.row = std::move(ext.row);
      out.report = std::move(ext.report);
      sum.outside_invalid += !ext.violations.empty();
    } else {
      out = o.isolate ? solve_isolated(problem, r, o) : solve_here(problem, r, o);
    }
    if (o.stop && o.stop->load()) {
      // Interrupted mid-instance: drop the instance rather than write a
      // partial one whose gaps would differ from a complete run.
      sum.interrupted = true;
      return {};
    }
    sum.verify_failures += out.verify_failures;
    sum.crashes += out.crashes;
    if (!out.report.empty() && o.report) o.report(out.report);
    rows.push_back(std::move(out.row));
  }
  finish_instance(rows, o.methods.size(), inst.name, o, sum);
  return rows;
}

void finish_instance(std::vector<Row>& rows, std::size_t first_outside, const std::string& instance,
                     const BenchOptions& o, BenchSummary& sum) {
  // Outside rows never carry a bound (score_plan drops their claims), so
  // the best bound is the methods' alone.
  const double lb = best_bound(rows);
  const Row* cheapest = nullptr;
  const Row* tightest = nullptr;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    Row& r = rows[k];
    if (r.cost) {
      r.gap = gap_to(*r.cost, lb);
      if (!cheapest || *r.cost < *cheapest->cost) cheapest = &r;
      if (k >= first_outside && *r.cost <= lb + 1e-6 * std::max(1.0, std::abs(*r.cost))) {
        // Said in the message only: the status stays the plan's own
        // (feasible), as for a built-in heuristic that happens to hit it.
        r.gap = 0.0;
        r.message = fmt::format("an optimum: the verified cost meets the proven bound {:.6g}{}{}", lb,
                                r.message.empty() ? "" : "; ", r.message);
      }
    }
    if (r.status != "error" && r.lower_bound && (!tightest || *r.lower_bound > *tightest->lower_bound)) tightest = &r;
  }
  if (cheapest && tightest && lb > *cheapest->cost + 1e-6 * std::max(1.0, std::abs(*cheapest->cost))) {
    ++sum.bound_conflicts;
    if (o.report)
      o.report(fmt::format("BOUND CONFLICT on {}: {} proves a lower bound {:.6f} above the verified cost {:.6f} of {}",
                           instance, tightest->method, lb, *cheapest->cost, cheapest->method));
  }
  if (cheapest)
    for (const auto& r : rows)
      if (r.status == "infeasible") {
        ++sum.bound_conflicts;
        if (o.report)
          o.report(fmt::format("BOUND CONFLICT on {}: {} says infeasible, but {} found a verified plan", instance,
                               r.method, cheapest->method));
      }
}

BenchSummary run_bench(const std::vector<Instance>& instances, const BenchOptions& o) {
  BenchSummary sum;
  const std::size_t per = o.methods.size() + o.externals.size();
  const std::size_t runs = instances.size() * per;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    auto rows = run_instance(instances[i], o, sum, i * per, runs);
    if (sum.interrupted) break;
    for (auto& r : rows) sum.rows.push_back(std::move(r));
  }
  return sum;
}

}  // namespace spaplan::bench
