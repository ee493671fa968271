// Every registered planner honours a stop condition that has already fired:
// the SIGINT flag, a time limit of 0 and a node limit of 0. Deterministic
// (no clock is read by the test): the condition holds at the first check.
// Whatever plan comes back must verify and carry the same status.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "spaplan/pipeline/registry.hpp"
#include "spaplan/pipeline/scenario.hpp"  // pipeline::make_planner, pipeline::planner_names
#include "spaplan/bench/generator.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;
using schedule::Status;

namespace {

struct Fixture {
  mission::Mission m;
  schedule::Problem p;
  explicit Fixture(const std::string& file)
      : m(mission::read_scenario_file((std::filesystem::path(SPAPLAN_SOURCE_DIR) / file).string())),
        p(schedule::bind(m, mission::CostKind::Cumulative, mission::DotSemantics::Completion)) {}
};

// Runs every planner under `stop`; `expected` is the status a planner that
// checks the condition must report. The instances are large enough that no
// planner finishes before its first check (searches poll every so many
// nodes): a chain of 30 tasks on 5 vehicles, and for enumerate (which
// refuses that) 181 440 candidate schedules. greedy's single dive may finish
// first.
void check_all(const schedule::Termination& stop, Status expected) {
  Fixture big("tests/reliability/data/chain-v5-t30.json");
  Fixture small("tests/reliability/data/parallel-v3-t7.json");
  for (const std::string& name : pipeline::planner_names()) {
    auto planner = pipeline::make_planner(name);
    REQUIRE(planner);
    const Fixture& f = name == "enumerate" ? small : big;
    schedule::SolveResult r;
    REQUIRE_NOTHROW(r = planner->solve(f.p, {}, stop));
    INFO(name << ": status " << r.word() << ", " << r.message);
    if (name == "greedy") {
      CHECK((r.status == expected || r.status == Status::Feasible || r.status == Status::Optimal));
    } else {
      CHECK(r.status == expected);
    }
    if (r.plan) {
      CHECK(r.plan->status == r.status);
      CHECK_FALSE(r.plan->optimal());
      CHECK(schedule::verify(f.p, *r.plan).empty());
    } else {
      CHECK_FALSE(r.message.empty());  // says why there is no plan
    }
  }
}

}  // namespace

TEST_CASE("every planner stops on a raised SIGINT flag", "[reliability][limits]") {
  std::atomic<bool> flag{true};
  check_all(schedule::Termination::flag(&flag), Status::Interrupted);
}

TEST_CASE("every planner stops on a time limit of 0", "[reliability][limits]") {
  check_all(schedule::Termination::time_limit(0), Status::TimeLimit);
}

namespace {

// Every planner (milp and exact also with --refine ipopt) on a generated
// 16-vehicle, 400-task instance of each family, under a stop condition that
// has already fired: every stage (the tree search's tables, the MILP's
// model, Cbc, the refinement) must see it, so the status names the
// condition, and nothing is claimed. Regression (issue 10, item 6): at this
// size the tree search's set-up, the MILP's model and Cbc's root LP ran to
// their end first (minutes), so this test took that long; it asserts the
// statuses only. enumerate refuses instances this large outright, and only
// enumerate (issue 14: the tree search refused the wide synchronized starts
// of mixed and sync).
void check_all_at_size(const schedule::Termination& stop, Status expected) {
  for (const std::string family : {"parallel", "chain", "sync", "mixed"}) {
    mission::Mission m(bench::generate({family, 16, 400, 1}));
    const schedule::Problem p = schedule::bind(m, mission::CostKind::Cumulative, mission::DotSemantics::Completion);
    std::vector<std::pair<std::string, bool>> runs;
    for (const std::string& name : pipeline::planner_names()) runs.emplace_back(name, false);
    runs.emplace_back("milp", true);
    runs.emplace_back("exact", true);
    for (const auto& [name, refine] : runs) {
      auto planner = pipeline::make_planner(name);
      REQUIRE(planner);
      schedule::SolveOptions o;
      if (refine) o.values.set("refine", std::string("ipopt"));
      schedule::SolveResult r;
      REQUIRE_NOTHROW(r = planner->solve(p, o, stop));
      INFO(family << ", " << name << (refine ? " --refine ipopt" : "") << ": status "
                  << schedule::to_string(r.status) << ", " << r.message);
      CHECK(r.status != Status::Infeasible);
      CHECK(r.status != Status::Optimal);
      if (name == "enumerate") {
        CHECK_FALSE(r.ok());
        CHECK_THAT(r.message, Catch::Contains("too large"));
      } else if (name == "greedy") {
        CHECK((r.status == expected || r.status == Status::Feasible));
      } else {
        CHECK(r.ok());
        CHECK(r.status == expected);
      }
      if (r.plan) {
        CHECK(r.plan->status == r.status);
        CHECK_FALSE(r.plan->optimal());
        CHECK(r.plan->lower_bound <= r.plan->cost + 1e-6);
        CHECK(schedule::verify(p, *r.plan).empty());
      } else {
        CHECK_FALSE(r.message.empty());
      }
    }
  }
}

}  // namespace

TEST_CASE("every planner stops at size on a time limit of 0", "[reliability][limits]") {
  check_all_at_size(schedule::Termination::time_limit(0), Status::TimeLimit);
}

TEST_CASE("every planner stops at size on a raised SIGINT flag", "[reliability][limits]") {
  std::atomic<bool> flag{true};
  check_all_at_size(schedule::Termination::flag(&flag), Status::Interrupted);
}

// No refusal by size (issue 14): greedy, alg1, bnb and exact each return a
// verified plan on a generated 16-vehicle, 400-task instance of every
// family (the wide synchronized starts of mixed and sync were refused for
// their joint choices). greedy runs to its end; alg1, bnb and exact with a
// node limit of 0 (the tree search's dive: deterministic), exact also with
// a time limit, since its MILP stage takes whatever time it is given (a
// third of it; the set-up and the dive take about half a second on 16 x
// 400, a few seconds under ASan).
TEST_CASE("greedy, alg1, bnb and exact plan every generated family at 16 x 400", "[reliability][limits][size]") {
  for (const std::string family : {"parallel", "chain", "sync", "mixed"}) {
    mission::Mission m(bench::generate({family, 16, 400, 1}));
    const schedule::Problem p = schedule::bind(m, mission::CostKind::Cumulative, mission::DotSemantics::Completion);
    for (const std::string name : {"greedy", "alg1", "bnb", "exact"}) {
      auto planner = pipeline::make_planner(name);
      REQUIRE(planner);
      // The clock starts here, for this run only.
      const schedule::Termination stop =
          name == "greedy" ? schedule::Termination()
          : name == "exact" ? schedule::Termination::time_limit(8) | schedule::Termination::node_limit(0)
                            : schedule::Termination::node_limit(0);
      schedule::SolveResult r;
      REQUIRE_NOTHROW(r = planner->solve(p, {}, stop));
      INFO(family << ", " << name << ": status " << schedule::to_string(r.status) << ", " << r.message);
      CHECK(r.ok());
      CHECK(r.status != Status::Infeasible);
      REQUIRE(r.plan);
      CHECK(r.plan->lower_bound <= r.plan->cost + 1e-6);
      CHECK(schedule::verify(p, *r.plan).empty());
    }
  }
}

TEST_CASE("milp and exact stopped by a short limit report no infeasibility and a bound below the cost",
          "[reliability][limits]") {
  // 3 vehicles x 100 parallel tasks: neither proves anything in 0.3 s.
  mission::Mission m(bench::generate({"parallel", 3, 100, 1}));
  const schedule::Problem p = schedule::bind(m, mission::CostKind::Cumulative, mission::DotSemantics::Completion);
  for (const std::string name : {"milp", "exact"}) {
    auto planner = pipeline::make_planner(name);
    const auto r = planner->solve(p, {}, schedule::Termination::time_limit(0.3));
    INFO(name << ": status " << schedule::to_string(r.status) << ", " << r.message);
    CHECK(r.status == Status::TimeLimit);
    REQUIRE(r.plan);
    CHECK(r.plan->lower_bound <= r.plan->cost + 1e-6);
    CHECK(r.plan->stats["gap"].get<double>() >= 0);
    CHECK(schedule::verify(p, *r.plan).empty());
  }
}
