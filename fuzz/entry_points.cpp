#include "entry_points.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include <unistd.h>

// The plan reader's JSON front end is private to mission/ and schedule/; the
// plan target uses it exactly as read_plan_file does (minus the file).
#include "spaplan/mission/json_input.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/mission/scenario.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/spec/parser.hpp"
#include "spaplan/spec/semantics.hpp"
#ifdef SPAPLAN_FUZZ_HAVE_UXAS
#include "spaplan/interop/uxas.hpp"
#endif

#ifndef SPAPLAN_FUZZ_PLAN_SCENARIO
#error "SPAPLAN_FUZZ_PLAN_SCENARIO must name fuzz/plan-scenario.json"
#endif

namespace spaplan::fuzz {

namespace {

using mission::CostKind;
using mission::DotSemantics;

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

[[noreturn]] void bug(const std::string& what, std::string_view input = {}) {
  std::string shown(input.substr(0, 300));
  throw Bug(input.empty() ? what : fmt::format("{}\n  input (first 300 bytes): {}", what, shown));
}

// --------------------------------------------------------- error checks
// A rejected input must say where the problem is.

Result rejected(const std::string& what) {
  if (what.empty()) bug("an error with an empty message");
  return {Outcome::Rejected, first_line(what)};
}

Result check(const spec::ParseError& e, std::string_view text) {
  const spec::SourceLoc& l = e.loc();
  if (l.line < 1 || l.column < 1 || l.offset > text.size())
    bug(fmt::format("ParseError at {}:{} (offset {}) outside the {}-byte text: {}", l.line, l.column, l.offset,
                    text.size(), e.what()));
  if (first_line(e.what()).rfind(fmt::format("spec:{}:{}: error: ", l.line, l.column), 0) != 0)
    bug(fmt::format("ParseError message does not start with its location: {}", e.what()));
  return rejected(e.what());
}

Result check(const schedule::BindError& e) {
  if (e.loc().line < 1 || e.loc().column < 1) bug(fmt::format("BindError without a location: {}", e.what()));
  return rejected(e.what());
}

Result check(const mission::InputError& e) {
  if (e.where().empty()) bug(fmt::format("InputError that names no place: {}", e.what()));
  return rejected(e.what());
}

// --------------------------------------------------------- spec

void check_atoms(const spec::Term& t) {
  auto atoms = spec::atoms(t);
  if (static_cast<int>(atoms.size()) != spec::atom_count(t)) bug("atoms() and atom_count() disagree");
  for (std::size_t i = 0; i < atoms.size(); ++i)
    if (atoms[i]->atom != static_cast<int>(i))
      bug(fmt::format("atom {} in written order is numbered {}", i, atoms[i]->atom));
}

void check_round_trip(const spec::Term& t, std::string_view input) {
  const std::string printed = spec::print(t);
  spec::Term again;
  try {
    again = spec::parse(printed, spec::Syntax::Auto);
  } catch (const spec::ParseError& e) {
    bug(fmt::format("print(t) does not parse back: {}\n  printed: {}", first_line(e.what()), printed.substr(0, 300)),
        input);
  }
  if (!(again == t)) bug(fmt::format("parse(print(t)) != t\n  printed: {}", printed.substr(0, 300)), input);
  if (spec::print(again) != printed) bug("print(parse(print(t))) != print(t)", input);
  (void)spec::print_tree(t);
}

// One maximal run of the single-step semantics, always taking the first
// enabled atom: a state that has not terminated must enable some atom, and
// every enabled atom must step (no deadlock, no lost atom).
void check_semantics(const spec::Term& t, std::string_view input) {
  const int n = spec::atom_count(t);
  if (n > 200) return;  // each step copies the residual term: keep it cheap
  spec::State s = t;
  for (int steps = 0; !spec::terminated(s); ++steps) {
    if (steps > n) bug("the semantics performs more steps than there are atoms", input);
    std::vector<int> en = spec::enabled(s);
    if (en.empty()) bug("a state that has not terminated enables no atom", input);
    auto next = spec::step(s, en.front());
    if (!next) bug(fmt::format("atom {} is enabled but cannot step", en.front()), input);
    s = std::move(*next);
  }
}

// --------------------------------------------------------- scenario

// The plan as `spaplan solve -o` writes it and `spaplan verify` reads it back.
schedule::Plan through_file(const schedule::Plan& plan) {
  namespace ji = mission::json_input;
  const std::string text = schedule::write_plan_json(plan);
  schedule::Plan back;
  try {
    back = schedule::plan_from_json(ji::parse_text(text, "written.json", true), "written.json");
  } catch (const mission::InputError& e) {
    bug(fmt::format("a written plan does not read back: {}", e.what()));
  }
  if (schedule::write_plan_json(back) != text) bug("write_plan_json(read(write_plan_json(p))) differs");
  return back;
}

void solve_small(const schedule::Problem& p, std::string_view input) {
  // enumerate is exhaustive; keep each input to a few milliseconds.
  if (!(schedule::enumerate_candidates(p) <= 64)) return;
  schedule::EnumeratePlanner planner;
  schedule::SolveResult r = planner.solve(p, {}, schedule::Termination::node_limit(100000));
  if (!r.plan) return;  // infeasible: the reason is in r.message
  auto errs = schedule::verify(p, *r.plan);
  if (!errs.empty()) bug(fmt::format("the enumerate plan fails verification: {}", errs.front()), input);
  auto errs2 = schedule::verify(p, through_file(*r.plan));
  if (!errs2.empty()) bug(fmt::format("the written enumerate plan fails verification: {}", errs2.front()), input);
}

// --------------------------------------------------------- plan fixture

struct PlanFixture {
  std::optional<mission::Mission> mission;
  // By cost x dot.
  std::vector<schedule::Problem> problems;

  PlanFixture() {
    mission.emplace(mission::read_scenario_file(SPAPLAN_FUZZ_PLAN_SCENARIO));
    for (CostKind c : {CostKind::Cumulative, CostKind::Minmax})
      for (DotSemantics d : {DotSemantics::Completion, DotSemantics::Assignment})
        problems.push_back(schedule::bind(*mission, c, d));
  }
};

const PlanFixture& plan_fixture() {
  static const PlanFixture f;
  return f;
}

}  // namespace

Result run_spec(std::string_view input) {
  Result r{Outcome::Rejected, {}};
  for (spec::Syntax syntax : {spec::Syntax::Infix, spec::Syntax::Uxas, spec::Syntax::Auto}) {
    try {
      spec::Term t = spec::parse(input, syntax);
      check_atoms(t);
      check_round_trip(t, input);
      check_semantics(t, input);
      if (syntax == spec::Syntax::Auto) r = {Outcome::Accepted, {}};
    } catch (const spec::ParseError& e) {
      Result rej = check(e, input);
      if (syntax == spec::Syntax::Auto) r = rej;
    }
  }
  return r;
}

Result run_scenario(std::string_view input) {
  mission::Scenario s;
  try {
    s = mission::parse_scenario_json(std::string(input), "input.json");
  } catch (const mission::InputError& e) {
    return check(e);
  }
  // The writer's output is a valid scenario and a fixed point.
  const std::string written = mission::write_scenario_json(s);
  try {
    if (mission::write_scenario_json(mission::parse_scenario_json(written, "written.json")) != written)
      bug("write_scenario_json(parse(write_scenario_json(s))) differs", input);
  } catch (const mission::InputError& e) {
    bug(fmt::format("a written scenario does not read back: {}", e.what()), input);
  }
  const std::string spec_text = s.spec;  // ParseError locations are in it
  try {
    mission::Mission m(std::move(s));
    for (CostKind c : {CostKind::Cumulative, CostKind::Minmax}) {
      for (DotSemantics d : {DotSemantics::Completion, DotSemantics::Assignment}) {
        schedule::Problem p = schedule::bind(m, c, d);
        solve_small(p, input);
      }
    }
  } catch (const spec::ParseError& e) {
    return check(e, spec_text);
  } catch (const schedule::BindError& e) {
    return check(e);
  } catch (const mission::InputError& e) {
    return check(e);
  }
  return {Outcome::Accepted, {}};
}

Result run_plan(std::string_view input) {
  namespace ji = mission::json_input;
  const PlanFixture& fx = plan_fixture();
  schedule::Plan plan;
  try {
    plan = schedule::plan_from_json(ji::parse_text(std::string(input), "input.json", true), "input.json");
  } catch (const mission::InputError& e) {
    return check(e);
  }
  for (const schedule::Problem& p : fx.problems) {
    if (p.cost != plan.objective) continue;
    (void)schedule::verify(p, plan);
    (void)schedule::order_violations(p, plan);
    // Exponential in the executed objectives; the fixture has seven atoms.
    (void)schedule::every_observation_is_trace(p, plan);
  }
  (void)through_file(plan);
  return {Outcome::Accepted, {}};
}

#ifdef SPAPLAN_FUZZ_HAVE_UXAS
Result run_uxas(std::string_view input) {
  namespace fs = std::filesystem;
  // A private folder per process (libFuzzer may run several jobs).
  static const fs::path dir = fs::temp_directory_path() / fmt::format("spaplan-fuzz-uxas.{}", ::getpid());
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  // Split on `==> NAME <==` lines; NAME is reduced to a safe file name.
  std::vector<std::pair<std::string, std::string>> files;
  std::size_t pos = 0;
  std::string name = "message.xml";
  std::string body;
  while (pos <= input.size()) {
    std::size_t eol = input.find('\n', pos);
    if (eol == std::string_view::npos) eol = input.size();
    std::string_view line = input.substr(pos, eol - pos);
    if (line.size() >= 8 && line.substr(0, 4) == "==> " && line.substr(line.size() - 4) == " <==") {
      if (!body.empty() || !files.empty()) files.emplace_back(name, std::move(body));
      body.clear();
      name.clear();
      for (char c : line.substr(4, line.size() - 8))
        name += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.') ? c : '_';
      if (name.empty() || name[0] == '.') name = "m" + name;
      name = fmt::format("{:03}-{}", files.size(), name);
    } else {
      body.append(line);
      if (eol < input.size()) body += '\n';
    }
    pos = eol + 1;
  }
  files.emplace_back(name, std::move(body));
  for (const auto& [n, text] : files) {
    std::ofstream out(dir / n, std::ios::binary);
    out << text;
  }
  Result r;
  try {
    interop::ImportResult imported = interop::import_uxas(dir.string());
    // What `spaplan import` would write must be a valid scenario file.
    const std::string written = mission::write_scenario_json(imported.scenario);
    try {
      (void)mission::parse_scenario_json(written, "imported.json");
    } catch (const mission::InputError& e) {
      bug(fmt::format("an imported scenario does not read back: {}", e.what()), input);
    }
    r = {Outcome::Accepted, {}};
  } catch (const mission::InputError& e) {
    r = check(e);
  }
  fs::remove_all(dir, ec);
  return r;
}
#endif

std::span<const Target> targets() {
  static const Target kTargets[] = {
      {"spec", run_spec},
      {"scenario", run_scenario},
      {"plan", run_plan},
#ifdef SPAPLAN_FUZZ_HAVE_UXAS
      {"uxas", run_uxas},
#endif
  };
  return kTargets;
}

}  // namespace spaplan::fuzz
