// `bench --external`: an outside program run on every instance, its plan
// verified and scored like a built-in method's (external.hpp).
#include "spaplan/bench/external.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/verify.hpp"
#include "child.hpp"

namespace spaplan::bench {

namespace {

bool name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.';
}

}  // namespace

std::vector<External> parse_externals(const std::vector<std::string>& args, const std::vector<std::string>& methods) {
  std::vector<External> out;
  int unnamed = 0;
  for (const auto& a : args) {
    External e;
    const auto eq = a.find('=');
    if (eq != std::string::npos && eq > 0 && std::all_of(a.begin(), a.begin() + static_cast<long>(eq), name_char)) {
      e.name = a.substr(0, eq);
      e.command = a.substr(eq + 1);
    } else {
      ++unnamed;
      e.name = unnamed == 1 ? "external" : fmt::format("external{}", unnamed);
      e.command = a;
    }
    if (e.command.find_first_not_of(" \t") == std::string::npos)
      throw std::invalid_argument(fmt::format("\"{}\": empty command", a));
    if (e.command.find("{plan}") == std::string::npos)
      throw std::invalid_argument(
          fmt::format("\"{}\": the command has no {{plan}} (where it must write its plan)", a));
    const bool taken = std::find(methods.begin(), methods.end(), e.name) != methods.end() ||
                       std::any_of(out.begin(), out.end(), [&](const External& x) { return x.name == e.name; });
    if (taken) throw std::invalid_argument(fmt::format("\"{}\": the name \"{}\" is taken (a method or another --external)", a, e.name));
    out.push_back(std::move(e));
  }
  return out;
}

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string substitute(const std::string& command, const std::string& scenario, const std::string& plan,
                       double time_limit) {
  const std::pair<std::string, std::string> subs[] = {
      {"{scenario}", shell_quote(scenario)}, {"{plan}", shell_quote(plan)}, {"{time_limit}", fmt::format("{}", time_limit)}};
  std::string out;
  for (std::size_t i = 0; i < command.size();) {
    bool done = false;
    for (const auto& [key, value] : subs)
      if (command.compare(i, key.size(), key) == 0) {
        out += value;
        i += key.size();
        done = true;
        break;
      }
    if (!done) out += command[i++];
  }
  return out;
}

OutsideResult score_plan(const schedule::Problem& p, const schedule::Plan& plan, const Row& base) {
  OutsideResult out;
  Row& r = out.row;
  r = base;
  r.cost.reset();
  r.lower_bound.reset();  // its claims prove nothing here
  r.gap.reset();
  auto invalid = [&](std::vector<std::string> why) {
    out.violations = std::move(why);
    r.status = "error";
    const std::size_t n = out.violations.size();
    std::vector<std::string> first(out.violations.begin(), out.violations.begin() + static_cast<long>(std::min<std::size_t>(3, n)));
    r.message = fmt::format("plan fails verification ({} violation{}): {}{}", n, n == 1 ? "" : "s",
                            fmt::join(first, "; "), n > 3 ? "; ..." : "");
    out.report = fmt::format("INVALID PLAN: {} on {} ({} violation{}):", r.method, r.instance, n, n == 1 ? "" : "s");
    for (const auto& v : out.violations) out.report += "\n  " + v;
  };
  if (plan.vehicles.empty() && !std::isfinite(plan.cost)) {
    invalid({fmt::format("no plan: the file records a solve{} that found none (status {})",
                         plan.method.empty() ? "" : " by " + plan.method, schedule::to_string(plan.status))});
    return out;
  }
  if (plan.objective != p.cost) {
    invalid({fmt::format("objective: the plan is scored as {} cost, this report scores {}",
                         mission::to_string(plan.objective), mission::to_string(p.cost))});
    return out;
  }
  auto errs = schedule::verify(p, plan);
  if (!errs.empty()) {
    invalid(std::move(errs));
    return out;
  }
  r.status = schedule::to_string(schedule::Status::Feasible);
  r.cost = plan.cost;  // the verifier checked it against the schedule
  r.nodes.reset();
  r.message.clear();
  std::vector<std::string> claims;
  if (plan.status != schedule::Status::Feasible) claims.push_back(fmt::format("status {}", schedule::to_string(plan.status)));
  if (std::isfinite(plan.lower_bound) && plan.lower_bound > 0)
    claims.push_back(fmt::format("lower bound {:.6g}", plan.lower_bound));
  if (!claims.empty()) r.message = fmt::format("its own claims ({}) not counted", fmt::join(claims, ", "));
  return out;
}

namespace {

// The last lines of a program's stderr, on one line, for a message.
std::string tail_of(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ' || t.back() == '\r')) t.pop_back();
  if (t.size() > 400) t = "..." + t.substr(t.size() - 400);
  std::replace(t.begin(), t.end(), '\n', ' ');
  std::replace(t.begin(), t.end(), '\r', ' ');
  return t.empty() ? "(no stderr)" : "stderr: " + t;
}

// A fresh folder for one run's files.
std::filesystem::path make_temp_folder() {
  const char* tmp = std::getenv("TMPDIR");
  std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/spaplan-external-XXXXXX";
  if (!::mkdtemp(templ.data()))
    throw std::runtime_error(fmt::format("cannot create a temporary folder {}: {}", templ, std::strerror(errno)));
  return templ;
}

struct Ran {
  bool started = false;
  bool killed = false;   // past time_limit + grace
  bool stopped = false;  // the stop flag
  int status = 0;        // waitpid's
  double seconds = 0;
  std::string err;       // the end of its stderr
};

bool has_exited(pid_t pid) {
  siginfo_t info{};
  // WNOWAIT: the shell stays a zombie, so its process group id stays ours
  // until the leftovers in the group are killed.
  if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0) return errno != EINTR;
  return info.si_pid == pid;
}

[[noreturn]] void exec_child(const std::string& command, int err_fd) {
  ::setpgid(0, 0);
  for (int sig : {SIGINT, SIGPIPE, SIGTERM, SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL}) std::signal(sig, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  const int null_fd = ::open("/dev/null", O_RDWR);
  if (null_fd >= 0) {
    ::dup2(null_fd, 0);
    ::dup2(null_fd, 1);
  }
  ::dup2(err_fd, 2);
  ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
  ::_exit(127);
}

Ran run_command(const std::string& command, const BenchOptions& o) {
  Ran ran;
  int fds[2];
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = detail::fork_with_pipe(fds, &ran.err);
  if (pid < 0) return ran;
  if (pid == 0) {
    ::close(fds[0]);
    exec_child(command, fds[1]);
  }
  ran.started = true;
  ::setpgid(pid, pid);  // also here: no race with the first kill
  ::close(fds[1]);
  int fd = fds[0];
  const double wall = o.time_limit + o.grace;
  auto read_some = [&] {
    char buf[4096];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) return;
    if (n <= 0) {
      ::close(fd);
      fd = -1;
      return;
    }
    ran.err.append(buf, static_cast<std::size_t>(n));
    if (ran.err.size() > 65536) ran.err.erase(0, ran.err.size() - 4096);
  };
  for (;;) {
    if (has_exited(pid)) break;
    if (o.stop && o.stop->load()) {
      ran.stopped = true;
      break;
    }
    const double left = wall - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) {
      ran.killed = true;
      break;
    }
    pollfd p{fd, POLLIN, 0};
    const int rc = ::poll(&p, fd >= 0 ? 1 : 0, static_cast<int>(std::min(left * 1000 + 1, 50.0)));
    if (rc > 0) read_some();
  }
  // The shell has ended or must: end whatever is left in its group too.
  ::kill(-pid, SIGKILL);
  while (::waitpid(pid, &ran.status, 0) < 0 && errno == EINTR) {
  }
  ran.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The group is gone, so the pipe ends at once (unless a process left the
  // group holding it: then give up after a second).
  const auto drain0 = std::chrono::steady_clock::now();
  while (fd >= 0 && std::chrono::steady_clock::now() - drain0 < std::chrono::seconds(1)) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) > 0) read_some();
  }
  if (fd >= 0) ::close(fd);
  return ran;
}

}  // namespace

OutsideResult run_external(const External& e, const mission::Scenario& scenario, const schedule::Problem& p,
                           const Row& base, const BenchOptions& o) {
  OutsideResult out;
  Row& r = out.row;
  r = base;
  r.method = e.name;
  std::filesystem::path dir;
  try {
    dir = make_temp_folder();
  } catch (const std::exception& ex) {
    r.status = "error";
    r.message = ex.what();
    return out;
  }
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{dir};
  const std::string scenario_file = (dir / "scenario.json").string();
  const std::string plan_file = (dir / "plan.json").string();
  {
    // The scenario as the instance is scored: the bench's objective.
    mission::Scenario s = scenario;
    s.objective = p.cost;
    s.dot = p.dot;
    std::FILE* f = std::fopen(scenario_file.c_str(), "wb");
    const std::string text = mission::write_scenario_json(s);
    const bool ok = f && std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (f) std::fclose(f);
    if (!ok) {
      r.status = "error";
      r.message = fmt::format("cannot write {}", scenario_file);
      return out;
    }
  }
  const Ran ran = run_command(substitute(e.command, scenario_file, plan_file, o.time_limit), o);
  r.seconds = ran.seconds;
  r.status = "error";
  if (!ran.started) {
    r.message = ran.err;
    return out;
  }
  if (ran.stopped) {
    r.status = schedule::to_string(schedule::Status::Interrupted);
    r.message = "interrupted";
    return out;
  }
  if (ran.killed) {
    r.status = schedule::to_string(schedule::Status::TimeLimit);
    r.message = fmt::format("killed: still running {} s after the time limit of {} s; {}", o.grace, o.time_limit,
                            tail_of(ran.err));
    out.report = fmt::format("KILLED: {} on {} ran past its time limit of {} s", e.name, r.instance, o.time_limit);
    return out;
  }
  if (WIFSIGNALED(ran.status)) {
    r.message = fmt::format("the command died of signal {} ({}); {}", WTERMSIG(ran.status),
                            ::strsignal(WTERMSIG(ran.status)), tail_of(ran.err));
    return out;
  }
  if (WIFEXITED(ran.status) && WEXITSTATUS(ran.status) != 0) {
    r.message = fmt::format("the command exited with code {}; {}", WEXITSTATUS(ran.status), tail_of(ran.err));
    return out;
  }
  std::error_code ec;
  if (!std::filesystem::exists(plan_file, ec)) {
    r.message = fmt::format("the command wrote no plan file; {}", tail_of(ran.err));
    return out;
  }
  schedule::Plan plan;
  try {
    plan = schedule::read_plan_file(plan_file);
  } catch (const std::exception& ex) {
    // Name the plan by its placeholder: the temporary path is gone.
    std::string what = ex.what();
    if (what.rfind(plan_file, 0) == 0) what = "{plan}" + what.substr(plan_file.size());
    r.message = fmt::format("unreadable plan: {}", what);
    return out;
  }
  const double seconds = r.seconds;
  out = score_plan(p, plan, r);
  out.row.seconds = seconds;
  return out;
}

}  // namespace spaplan::bench
