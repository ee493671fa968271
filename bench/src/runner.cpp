#include "spaplan/bench/runner.hpp"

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
#include <stdexcept>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/verify.hpp"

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

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_on(std::string_view s, char sep) {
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

}  // namespace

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

std::string format_row(const Row& r, bool exact);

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
  schedule::Termination stop = schedule::Termination::time_limit(o.time_limit);
  if (o.stop) stop = stop | schedule::Termination::flag(o.stop);
  schedule::SolveResult res;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    res = planner->solve(problem, schedule::SolveOptions{}, stop);
  } catch (const std::bad_alloc&) {
    res = {};
    res.message = "out of memory";
  } catch (const std::exception& e) {
    // A method that throws is a row with status error, not a crash.
    res = {};
    res.message = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.status = schedule::to_string(res.status);
  r.message = res.message;
  if (res.plan) {
    const schedule::Plan& plan = *res.plan;
    // Every plan is checked before it counts; a failure is a bug.
    auto errs = schedule::verify(problem, plan);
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
    }
  } else if (res.status != schedule::Status::Error && res.status != schedule::Status::Infeasible &&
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
  if (::pipe(fds) != 0) return solve_here(problem, base, o);
  std::cout.flush();  // the child must not write the parent's buffered output again
  std::cerr.flush();
  std::fflush(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return solve_here(problem, base, o);
  }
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
    write_all(fds[1], "R " + format_row(out.row, true));
    write_all(fds[1], fmt::format("V {}\n", out.verify_failures));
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
  out.report = data.substr(eol2 + 1);
  return out;
}

}  // namespace

std::vector<Row> run_instance(const Instance& inst, const BenchOptions& o, BenchSummary& sum, std::size_t run0,
                              std::size_t runs) {
  Row base;
  base.instance = inst.name;
  base.family = inst.family;
  base.vehicles = inst.vehicles;
  base.tasks = inst.tasks;
  base.seed = inst.seed;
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
  for (std::size_t k = 0; k < o.methods.size(); ++k) {
    if (o.stop && o.stop->load()) {
      sum.interrupted = true;
      return {};
    }
    if (o.progress) o.progress(run0 + k + 1, runs, inst.name, o.methods[k]);
    Row r = base;
    r.method = o.methods[k];
    if (!bind_error.empty()) {
      r.status = "error";
      r.message = bind_error;
      rows.push_back(std::move(r));
      continue;
    }
    Outcome out = o.isolate ? solve_isolated(problem, r, o) : solve_here(problem, r, o);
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

  // Gaps to the best proven bound of the instance, and the cross-checks a
  // correct set of methods never trips.
  const double lb = best_bound(rows);
  const Row* cheapest = nullptr;
  const Row* tightest = nullptr;
  for (auto& r : rows) {
    if (r.cost) {
      r.gap = gap_to(*r.cost, lb);
      if (!cheapest || *r.cost < *cheapest->cost) cheapest = &r;
    }
    if (r.status != "error" && r.lower_bound && (!tightest || *r.lower_bound > *tightest->lower_bound)) tightest = &r;
  }
  if (cheapest && tightest && lb > *cheapest->cost + 1e-6 * std::max(1.0, std::abs(*cheapest->cost))) {
    ++sum.bound_conflicts;
    if (o.report)
      o.report(fmt::format("BOUND CONFLICT on {}: {} proves a lower bound {:.6f} above the verified cost {:.6f} of {}",
                           inst.name, tightest->method, lb, *cheapest->cost, cheapest->method));
  }
  if (cheapest)
    for (const auto& r : rows)
      if (r.status == "infeasible") {
        ++sum.bound_conflicts;
        if (o.report)
          o.report(fmt::format("BOUND CONFLICT on {}: {} says infeasible, but {} found a verified plan", inst.name,
                               r.method, cheapest->method));
      }
  return rows;
}

BenchSummary run_bench(const std::vector<Instance>& instances, const BenchOptions& o) {
  BenchSummary sum;
  const std::size_t runs = instances.size() * o.methods.size();
  for (std::size_t i = 0; i < instances.size(); ++i) {
    auto rows = run_instance(instances[i], o, sum, i * o.methods.size(), runs);
    if (sum.interrupted) break;
    for (auto& r : rows) sum.rows.push_back(std::move(r));
  }
  return sum;
}

// ---------------------------------------------------------------- CSV

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> cols{"instance", "family",      "vehicles", "tasks",  "seed",
                                             "objectives", "method",    "status",   "cost",   "lower_bound",
                                             "gap",        "seconds",   "nodes",    "message"};
  return cols;
}

std::string csv_header() { return fmt::format("{}\n", fmt::join(csv_columns(), ",")); }

namespace {

std::string quote(const std::string& s) {
  std::string flat = s;
  std::replace(flat.begin(), flat.end(), '\n', ' ');  // one row per line
  std::replace(flat.begin(), flat.end(), '\r', ' ');
  if (flat.find_first_of(",\"") == std::string::npos) return flat;
  std::string out = "\"";
  for (char c : flat) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Splits one CSV line (RFC 4180 quotes; no embedded newlines).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

namespace {

// exact: shortest round-trip digits (the pipe from a solve process);
// otherwise fixed digits (the published CSV).
std::string format_row(const Row& r, bool exact) {
  auto num = [exact](const std::optional<double>& v, int digits) {
    if (!v) return std::string();
    return exact ? fmt::format("{}", *v) : fmt::format("{:.{}f}", *v, digits);
  };
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", quote(r.instance), quote(r.family), r.vehicles,
                     r.tasks, r.seed, r.objectives, quote(r.method), quote(r.status), num(r.cost, 3),
                     num(r.lower_bound, 3), num(r.gap, 6), num(r.seconds, 4),
                     r.nodes ? std::to_string(*r.nodes) : std::string(), quote(r.message));
}

}  // namespace

std::string csv_row(const Row& r) { return format_row(r, false); }

std::string write_csv(const std::vector<Row>& rows, bool header) {
  std::string out = header ? csv_header() : std::string();
  for (const auto& r : rows) out += csv_row(r);
  return out;
}

std::vector<Row> read_csv(const std::string& text, const std::string& source) {
  std::vector<Row> rows;
  const std::string header = csv_header().substr(0, csv_header().size() - 1);
  std::size_t line_no = 0;
  for (auto sv : split_on(text, '\n')) {
    ++line_no;
    std::string line(sv);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line == header) continue;  // concatenated shards repeat the header
    auto f = csv_fields(line);
    auto bad = [&](const std::string& why) {
      return std::invalid_argument(fmt::format("{}:{}: {}", source, line_no, why));
    };
    if (f.size() != csv_columns().size())
      throw bad(fmt::format("expected {} columns, found {}", csv_columns().size(), f.size()));
    auto num = [&](const std::string& s, const char* col) -> std::optional<double> {
      if (s.empty()) return std::nullopt;
      try {
        std::size_t used = 0;
        double v = std::stod(s, &used);
        if (used != s.size()) throw std::invalid_argument(s);
        return v;
      } catch (const std::exception&) {
        throw bad(fmt::format("column {}: \"{}\" is not a number", col, s));
      }
    };
    auto integer = [&](const std::string& s, const char* col) -> long long {
      auto v = to_number<long long>(s);
      if (!v) throw bad(fmt::format("column {}: \"{}\" is not an integer", col, s));
      return *v;
    };
    Row r;
    r.instance = f[0];
    r.family = f[1];
    r.vehicles = static_cast<int>(integer(f[2], "vehicles"));
    r.tasks = static_cast<int>(integer(f[3], "tasks"));
    auto seed = to_number<std::uint64_t>(f[4]);
    if (!seed) throw bad(fmt::format("column seed: \"{}\" is not an integer", f[4]));
    r.seed = *seed;
    r.objectives = static_cast<int>(integer(f[5], "objectives"));
    r.method = f[6];
    r.status = f[7];
    r.cost = num(f[8], "cost");
    r.lower_bound = num(f[9], "lower_bound");
    r.gap = num(f[10], "gap");
    r.seconds = num(f[11], "seconds").value_or(0);
    if (!f[12].empty()) r.nodes = integer(f[12], "nodes");
    r.message = f[13];
    rows.push_back(std::move(r));
  }
  return rows;
}

// ---------------------------------------------------------------- markdown

namespace {

std::string seconds_text(double s) {
  if (s < 0.001) return "<0.001 s";
  if (s < 10) return fmt::format("{:.3f} s", s);
  return fmt::format("{:.1f} s", s);
}

std::string percent(double gap) { return fmt::format("{:.2f}%", 100 * gap); }

std::string md_cell(std::string s) {
  // A '|' inside a cell would split it.
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string write_markdown(const std::vector<Row>& rows, std::vector<std::string> methods) {
  if (methods.empty())
    for (const auto& r : rows)
      if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
  // Instances in order of first appearance, each with its rows by method.
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, const Row*>> by;
  for (const auto& r : rows) {
    if (!by.count(r.instance)) order.push_back(r.instance);
    by[r.instance][r.method] = &r;
  }
  auto any_row = [&](const std::string& inst) { return by[inst].begin()->second; };
  auto best_lb = [&](const std::string& inst) {
    std::vector<Row> rs;
    for (const auto& [m, r] : by[inst]) rs.push_back(*r);
    return best_bound(rs);
  };

  std::string out;
  // Summary per method.
  out += "Per method. gap: (cost - best bound) / cost, the best bound being the largest lower bound any method "
         "proved on the instance; errors include crashes and plans that failed verification.\n\n";
  out += "| method | runs | plans | proven optimal | errors | mean gap | max gap | mean time | max time |\n";
  out += "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& m : methods) {
    int runs = 0, plans = 0, optimal = 0, errors = 0;
    double gsum = 0, gmax = 0, tsum = 0, tmax = 0;
    for (const auto& r : rows) {
      if (r.method != m) continue;
      ++runs;
      tsum += r.seconds;
      tmax = std::max(tmax, r.seconds);
      if (r.status == "error") ++errors;
      if (r.status == "optimal") ++optimal;
      if (r.cost) ++plans;
      if (r.gap) {
        gsum += *r.gap;
        gmax = std::max(gmax, *r.gap);
      }
    }
    if (!runs) continue;
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(m), runs, plans, optimal, errors,
                       plans ? percent(gsum / plans) : "—", plans ? percent(gmax) : "—", seconds_text(tsum / runs),
                       seconds_text(tmax));
  }

  // Per size: how many instances each method proves optimal, its mean gap
  // and its longest run.
  out += "\nPer size. Each cell: proven optimal / runs, mean gap, mean time (max time).\n\n";
  out += "| family | V | T | instances | objectives | ";
  for (const auto& m : methods) out += md_cell(m) + " | ";
  out += "\n|---|---:|---:|---:|---:|";
  for (std::size_t i = 0; i < methods.size(); ++i) out += "---|";
  out += "\n";
  std::vector<std::tuple<std::string, int, int>> sizes;
  for (const auto& inst : order) {
    const Row* r = any_row(inst);
    auto key = std::make_tuple(r->family, r->vehicles, r->tasks);
    if (std::find(sizes.begin(), sizes.end(), key) == sizes.end()) sizes.push_back(key);
  }
  for (const auto& [fam, v, t] : sizes) {
    std::vector<std::string> insts;
    long long objs = 0;
    for (const auto& inst : order) {
      const Row* r = any_row(inst);
      if (r->family == fam && r->vehicles == v && r->tasks == t) {
        insts.push_back(inst);
        objs += r->objectives;
      }
    }
    const auto n = static_cast<long long>(insts.size());
    out += fmt::format("| {} | {} | {} | {} | {:.1f} | ", md_cell(fam.empty() ? "—" : fam), v, t, n,
                       static_cast<double>(objs) / static_cast<double>(n));
    for (const auto& m : methods) {
      int opt_count = 0, plans = 0, errors = 0, ran = 0;
      double gsum = 0, tsum = 0, tmax = 0;
      for (const auto& inst : insts) {
        auto it = by[inst].find(m);
        if (it == by[inst].end()) continue;
        const Row& r = *it->second;
        ++ran;
        tsum += r.seconds;
        tmax = std::max(tmax, r.seconds);
        if (r.status == "optimal") ++opt_count;
        if (r.status == "error") ++errors;
        if (r.gap) {
          ++plans;
          gsum += *r.gap;
        }
      }
      if (!ran) {
        out += " | ";
        continue;
      }
      std::string cell = fmt::format("{}/{} opt", opt_count, ran);
      if (plans) cell += fmt::format(", gap {}", percent(gsum / plans));
      if (errors) cell += fmt::format(", {} err", errors);
      cell += fmt::format(", {} (max {})", seconds_text(tsum / ran), seconds_text(tmax));
      out += cell + " | ";
    }
    out += "\n";
  }

  // Per instance: cost and gap.
  out += "\nPer instance: cost (gap to the best bound); * marks a proven optimum.\n\n";
  out += "| instance | objectives | best bound | ";
  for (const auto& m : methods) out += md_cell(m) + " | ";
  out += "\n|---|---:|---:|";
  for (std::size_t i = 0; i < methods.size(); ++i) out += "---:|";
  out += "\n";
  for (const auto& inst : order) {
    out += fmt::format("| {} | {} | {:.1f} | ", md_cell(inst), any_row(inst)->objectives, best_lb(inst));
    for (const auto& m : methods) {
      auto it = by[inst].find(m);
      if (it == by[inst].end()) {
        out += " | ";
        continue;
      }
      const Row& r = *it->second;
      if (r.cost)
        out += fmt::format("{:.1f} ({}){} | ", *r.cost, percent(r.gap.value_or(0)), r.status == "optimal" ? " *" : "");
      else
        out += md_cell(r.status) + " | ";
    }
    out += "\n";
  }

  // Per instance: time, nodes and status.
  out += "\nPer instance: time, nodes (enumerate: candidate schedules), status.\n\n";
  out += "| instance | ";
  for (const auto& m : methods) out += md_cell(m) + " | ";
  out += "\n|---|";
  for (std::size_t i = 0; i < methods.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& inst : order) {
    out += "| " + md_cell(inst) + " | ";
    for (const auto& m : methods) {
      auto it = by[inst].find(m);
      if (it == by[inst].end()) {
        out += " | ";
        continue;
      }
      const Row& r = *it->second;
      std::string cell = seconds_text(r.seconds);
      if (r.nodes) cell += fmt::format(", {} nodes", *r.nodes);
      cell += ", " + r.status;
      out += md_cell(cell) + " | ";
    }
    out += "\n";
  }
  // The cells are written "x | "; drop the trailing blanks of each line.
  std::string tidy;
  for (auto line : split_on(out, '\n')) {
    while (!line.empty() && line.back() == ' ') line.remove_suffix(1);
    tidy += line;
    tidy += '\n';
  }
  tidy.pop_back();  // split_on yields an empty last piece after the final newline
  return tidy;
}

}  // namespace spaplan::bench
