// `amase-plan` (a plan's synchronized starts held for AMASE),
// `amase-scenario` (a plan's MissionCommands into an AMASE scenario) and
// `flown-check` (an AMASE record against the plan). docs/uxas.md.
#include <fmt/format.h>

#include <iostream>

#include "common.hpp"
#include "spaplan/flight/check.hpp"
#include "spaplan/flight/sync_holds.hpp"
#include "spaplan/interop/amase.hpp"
#include "spaplan/interop/lmcp.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/render/render.hpp"

namespace spaplan::app {

namespace {

struct ScenarioArgs {
  std::string scenario, response, output;
  double duration = 0;
  double command_time = -1;
  std::string holds = "release";
};

int run_amase_scenario(const ScenarioArgs& a) {
  interop::AmaseScenarioOptions o;
  o.duration = a.duration;
  o.command_time = a.command_time;
  o.holds = a.holds == "duration" ? interop::AmaseScenarioOptions::Holds::Duration
                                  : interop::AmaseScenarioOptions::Holds::Release;
  // Read in order, so a missing scenario is reported before the response.
  const std::string scenario = read_text(a.scenario, "cannot read the file");
  const std::string response = read_text(a.response, "cannot read the file");
  const interop::AmaseScenario s = interop::amase_scenario_with_commands(scenario, a.scenario, response, a.response, o);
  write_file_atomic(a.output, s.xml);
  std::cerr << fmt::format("{}: {} MissionCommand(s) at simulation time {:.3f} s", a.output, s.vehicles.size(),
                           s.command_time);
  if (s.releases > 0) std::cerr << fmt::format("; {} release(s) ending holds at their planned times", s.releases);
  if (s.loiters_rewritten > 0)
    std::cerr << fmt::format("; {} LoiterAction Duration(s) in seconds, as AMASE reads them", s.loiters_rewritten);
  std::cerr << "\n";
  return kOk;
}

struct PlanArgs {
  std::string scenario, plan, output, lmcp, dot, travel;
};

int run_amase_plan(const PlanArgs& a) {
  mission::Scenario s = load_scenario(a.scenario);
  const schedule::Plan plan = schedule::read_plan_file(a.plan);
  set_travel(s, a.travel);
  mission::Mission m(std::move(s));
  const schedule::Problem p = schedule::bind(m, plan.objective, dot_or(a.dot, m.scenario().dot));
  auto report = [](const std::vector<std::string>& errs, const std::string& what) {
    for (const auto& e : errs) std::cout << e << "\n";
    std::cerr << fmt::format("{}: {} violation{}\n", what, errs.size(), errs.size() == 1 ? "" : "s");
  };
  if (auto errs = schedule::verify(p, plan); !errs.empty()) {
    report(errs, "invalid plan");
    return kVerifyFailed;
  }
  const flight::SyncHoldResult r = flight::with_sync_holds(p, plan);
  // Every plan written is verified: a delay that breaks the spec (a window,
  // a bounded `~`) is refused.
  if (auto errs = schedule::verify(p, r.plan); !errs.empty()) {
    report(errs, "the plan with sync holds is invalid");
    return kVerifyFailed;
  }
  for (const std::string& line : r.moved) std::cerr << "sync start moved: " << line << "\n";
  if (r.moved.empty()) std::cerr << "every synchronized start already holds long enough\n";
  write_file_atomic(a.output, schedule::write_plan_json(r.plan));
  if (!a.lmcp.empty()) write_file_atomic(a.lmcp, interop::write_automation_response(m.scenario(), r.plan));
  std::cout << fmt::format("valid: {} plan of {} ({} cost {:.6g})\n", r.plan.method, r.plan.scenario,
                           mission::to_string(r.plan.objective), r.plan.cost);
  return kOk;
}

struct CheckArgs {
  std::string scenario, plan, record, dot, travel, svg;
  double tolerance = 5;
  double capture = -1;
  double offset = -1;
};

int run_flown_check(const CheckArgs& a) {
  mission::Scenario s = load_scenario(a.scenario);
  const schedule::Plan plan = schedule::read_plan_file(a.plan);
  set_travel(s, a.travel);
  const interop::LocalFrame frame = interop::LocalFrame::of(s);
  mission::Mission m(std::move(s));
  const auto dot = dot_or(a.dot, m.scenario().dot);
  const schedule::Problem p = schedule::bind(m, plan.objective, dot);
  const interop::AmaseRecord record = interop::read_amase_record(a.record);
  flight::CheckOptions o;
  o.sync_tolerance = a.tolerance;
  o.capture_radius = a.capture;
  if (a.offset >= 0) o.time_offset = a.offset;
  const flight::FlightReport r = flight::check_flight(p, plan, frame, record, o);
  std::cout << flight::format_report(r, o);
  if (!a.svg.empty()) {
    render::MapOptions mo;
    mo.tracks = flight::flown_tracks(plan, frame, record, r.time_offset);
    write_file_atomic(a.svg, render::render_svg_map(p, plan, mo));
  }
  return r.ok() ? kOk : kVerifyFailed;
}

}  // namespace

void add_amase_commands(CLI::App& app, Runner& run) {
  auto* ap = app.add_subcommand("amase-plan",
                                "Hold every vehicle of each synchronized start long enough for AMASE to start them "
                                "together (the start moves later where needed); writes the verified plan");
  auto pa = std::make_shared<PlanArgs>();
  ap->add_option("SCENARIO", pa->scenario, "Scenario file or UxAS folder the plan was made for")->required();
  ap->add_option("PLAN", pa->plan, "Plan file (JSON)")->required();
  ap->add_option("-o,--output", pa->output, "Write the plan with the holds here (JSON)")->required();
  ap->add_option("--lmcp", pa->lmcp, "Also write its AutomationResponse (LMCP XML) here");
  ap->add_option("--dot", pa->dot, "Meaning of `.` (default: the scenario's)")
      ->check(CLI::IsMember({"completion", "assignment"}));
  ap->add_option("--travel", pa->travel, "Travel model the plan was made with (default: the scenario's)")
      ->check(CLI::IsMember({"euclid", "visibility", "dubins"}));
  ap->callback([&run, pa] { run = [pa] { return run_amase_plan(*pa); }; });

  auto* sc = app.add_subcommand("amase-scenario", "Put a plan's MissionCommands into an AMASE scenario as events");
  auto s = std::make_shared<ScenarioArgs>();
  sc->add_option("SCENARIO", s->scenario, "AMASE scenario (XML)")->required();
  sc->add_option("RESPONSE", s->response, "AutomationResponse (LMCP XML, as `solve --lmcp` writes)")->required();
  sc->add_option("-o,--output", s->output, "Write the scenario here")->required();
  sc->add_option("--duration", s->duration, "Set ScenarioDuration, s (default: keep)")->check(CLI::NonNegativeNumber);
  sc->add_option("--command-time", s->command_time,
                 "Simulation time of the commands, s (default: that of the scenario's last event)")
      ->check(CLI::NonNegativeNumber);
  sc->add_option("--holds", s->holds,
                 "How holds end: at their planned time (the command re-sent then) or after the LoiterAction "
                 "Duration counted by AMASE")
      ->check(CLI::IsMember({"release", "duration"}))
      ->capture_default_str();
  sc->callback([&run, s] { run = [s] { return run_amase_scenario(*s); }; });

  auto* fc = app.add_subcommand("flown-check",
                                "Check an AMASE record against the plan: order, start times, synchronized starts "
                                "(exit 0 kept, 1 broken)");
  auto c = std::make_shared<CheckArgs>();
  fc->add_option("SCENARIO", c->scenario, "Scenario file or UxAS folder the plan was made for")->required();
  fc->add_option("PLAN", c->plan, "Plan file (JSON)")->required();
  fc->add_option("RECORD", c->record, "AMASE record (the XML its --output or ScenarioOutput saves)")->required();
  fc->add_option("--tolerance", c->tolerance, "Largest spread of synchronized starts, s")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  fc->add_option("--capture-radius", c->capture, "Distance that counts as reaching an entry point, m (default: "
                                                 "2 turn radii + 25 m)")
      ->check(CLI::NonNegativeNumber);
  fc->add_option("--time-offset", c->offset,
                 "Simulation time of the plan's time 0, s (default: the record's first MissionCommand)")
      ->check(CLI::NonNegativeNumber);
  fc->add_option("--svg", c->svg, "Write a map of the plan with the flown tracks (SVG) here");
  fc->add_option("--dot", c->dot, "Meaning of `.` (default: the scenario's)")
      ->check(CLI::IsMember({"completion", "assignment"}));
  fc->add_option("--travel", c->travel, "Travel model the plan was made with (default: the scenario's)")
      ->check(CLI::IsMember({"euclid", "visibility", "dubins"}));
  fc->callback([&run, c] { run = [c] { return run_flown_check(*c); }; });
}

}  // namespace spaplan::app
