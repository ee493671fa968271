// `spaplan serve`: the planner on the LMCP bus (service/).
#include <fmt/format.h>

#include <cmath>
#include <csignal>
#include <iostream>

#include "common.hpp"
#include "spaplan/service/service.hpp"

namespace spaplan::app {

namespace {

// The flags are read straight into the service's options; the rest here.
struct ServeArgs {
  service::Options o;
  std::string messages;
  std::string method = "bnb";
  std::string objective;
  std::string holds = "ms";
};

// CLI11's PositiveNumber lets NaN through (see cmd_solve.cpp).
CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v <= 0)
          return fmt::format("expected a positive finite number of seconds, got \"{}\"", text);
        return {};
      },
      "SECONDS");
}

int run_serve(const ServeArgs& a) {
  service::Options o = a.o;
  o.loiter_seconds = a.holds == "seconds";
  o.release_holds = a.holds == "release";
  o.objective = mission::cost_kind_from_string(a.objective);
  const std::string method = a.method;
  o.make_planner = [method] { return make_planner(method); };
  o.stop = &interrupted();
  service::Service svc(o);
  if (!a.messages.empty()) svc.preload(a.messages);
  install_sigint_handler();
  // Also end cleanly on SIGTERM (how test harnesses stop a service).
  std::signal(SIGTERM, [](int) { interrupted().store(true); });
  const int rc = service::run(svc, o);
  const service::Counters& c = svc.counters();
  std::cerr << fmt::format(
      "serve: stopped after {} connections: {} frames ({} bad), {} bad messages, {} skipped, {} requests, {} responses, "
      "{} replans, {} failed{}\n",
      c.connections, c.frames, c.bad_frames, c.bad_messages, c.skipped, c.requests, c.responses, c.replans, c.failures,
      c.releases > 0 ? fmt::format(", {} releases sent", c.releases) : "");
  return rc == 0 && interrupted().load() ? kInterrupted : rc;
}

}  // namespace

void add_serve_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("serve", "Plan on the LMCP bus: answer AutomationRequests from AMASE or UxAS over TCP");
  cmd->footer(
      "Connects to HOST:PORT (AMASE's TcpServer listens on 5555, where UxAS's LmcpObjectNetworkTcpBridge connects), "
      "reads sentinel-framed LMCP, keeps the vehicle configurations and states, tasks, zones and regions it hears, "
      "and answers each AutomationRequest with a verified AutomationResponse. A RemoveEntities naming planned "
      "vehicles replans the rest of the plan. Bad frames are logged and skipped; a lost connection is retried. "
      "Each request's messages and answer are kept in --work-dir/request-N (docs/formats.md, \"LMCP on the wire\").");
  auto a = std::make_shared<ServeArgs>();
  cmd->add_option("--host", a->o.host, "LMCP server to connect to")->capture_default_str();
  cmd->add_option("--port", a->o.port, "Its TCP port")->check(CLI::Range(1, 65535))->capture_default_str();
  cmd->add_option("--messages", a->messages,
                  "Folder of LMCP XML messages (e.g. a UxAS MessagesToSend) to start from, as if received");
  cmd->add_option("--uxas-cfg", a->o.import.uxas_cfg,
                  "UxAS configuration (its CostFunction and NumberNodesMaximum), or none (default: the one "
                  "import-uxas finds for --messages)");
  cmd->add_option("--method", a->method, "Planner")->check(CLI::IsMember(planner_names()))->capture_default_str();
  cmd->add_option("--objective", a->objective, "Cost (default: the imported scenario's)")
      ->check(CLI::IsMember({"cumulative", "minmax"}));
  cmd->add_option("--travel", a->o.travel, "Travel between tasks, as for solve")
      ->check(CLI::IsMember({"euclid", "visibility", "dubins"}));
  cmd->add_option("--time-limit", a->o.time_limit, "Planning time per request (and per replan), seconds")
      ->check(positive_seconds())
      ->capture_default_str();
  cmd->add_option("--node-limit", a->o.node_limit, "Also stop each search after N nodes (repeatable answers)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--holds", a->holds,
                  "How holds are sent: LoiterAction Durations in ms (CMASI, as UxAS) or in seconds (what AMASE's "
                  "LoiterControl counts), or release: indefinite loiters, each ended by its command sent again at "
                  "its planned time by the simulator's clock (for AMASE, as amase-scenario --holds release)")
      ->check(CLI::IsMember({"ms", "seconds", "release"}))
      ->capture_default_str();
  cmd->add_flag("--sync-holds", a->o.sync_holds,
                "Hold every vehicle of each synchronized start long enough for AMASE to start them together, as "
                "amase-plan does (the held plan is verified; if it fails, the plan without holds is sent)");
  cmd->add_option("--work-dir", a->o.work_dir, "Where each request's messages, plan and response are kept "
                                             "(default: a spaplan-serve folder in the temporary directory)");
  cmd->add_option("--retry-max", a->o.retry_max, "Longest wait between reconnection attempts, seconds")
      ->check(positive_seconds())
      ->capture_default_str();
  cmd->add_option("--max-connections", a->o.max_connections, "Stop after this many connections have ended")
      ->check(CLI::PositiveNumber);
  cmd->callback([&run, a] { run = [a] { return run_serve(*a); }; });
}

}  // namespace spaplan::app
