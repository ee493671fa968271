// The pipeline around a planner: limits, solve and verify, the stats as
// written, the record of a solve without a plan.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "spaplan/mission/mission.hpp"
#include "spaplan/pipeline/pipeline.hpp"
#include "spaplan/pipeline/registry.hpp"
#include "spaplan/pipeline/scenario.hpp"

using namespace spaplan;

namespace {

struct Fixture {
  mission::Mission m;
  schedule::Problem p;
  explicit Fixture(const char* rel)
      : m(pipeline::load_scenario(std::string(SPAPLAN_SOURCE_DIR) + "/" + rel)),
        p(schedule::bind(m, m.scenario().objective, m.scenario().dot)) {}
};

}  // namespace

TEST_CASE("pipeline: limits become one termination") {
  pipeline::Limits l;
  CHECK_FALSE(pipeline::termination(l, nullptr).nodes_allowed());
  l.cfg_nodes = 7;
  CHECK(pipeline::node_limit_from_cfg(l));
  CHECK(pipeline::termination(l, nullptr).nodes_allowed() == 7);
  l.node_limit = 3;  // the command line wins over the cfg
  CHECK_FALSE(pipeline::node_limit_from_cfg(l));
  CHECK(pipeline::termination(l, nullptr).nodes_allowed() == 3);
  l.time_limit = 0;
  CHECK(pipeline::termination(l, nullptr).time_left() == 0.0);
  std::atomic<bool> flag{true};
  const auto t = pipeline::termination({}, &flag);
  CHECK(t.should_stop());
  CHECK(t.reason() == schedule::Status::Interrupted);
}

TEST_CASE("pipeline: a solve is verified, its stats finished") {
  Fixture f("scenarios/paper/example-3-2.json");
  auto planner = pipeline::make_planner("bnb");
  const schedule::Termination stop;
  pipeline::Verified v = pipeline::solve_verified(*planner, f.p, {}, stop);
  REQUIRE(v.result.plan);
  CHECK(v.violations.empty());
  CHECK(v.result.status == schedule::Status::Optimal);
  schedule::Plan plan = *v.result.plan;
  pipeline::finish_stats(plan, stop, false);
  CHECK(plan.stats.contains("seconds"));
  CHECK(plan.stats.contains("seconds_to_best"));
  pipeline::finish_stats(plan, stop, true);
  CHECK_FALSE(plan.stats.contains("seconds"));
  CHECK_FALSE(plan.stats.contains("seconds_to_first"));
  CHECK_FALSE(plan.stats.contains("seconds_to_best"));
  CHECK(plan.stats.contains("nodes"));
}

TEST_CASE("pipeline: a solve without a plan: the record and the exit code") {
  Fixture f("scenarios/paper/example-3-2.json");
  const auto dir = std::filesystem::temp_directory_path() / "spaplan-test-pipeline";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "none.json").string();
  std::filesystem::remove(out);
  schedule::SolveResult r;
  r.status = schedule::Status::NodeLimit;
  std::ostringstream err;
  CHECK(pipeline::report_no_plan(f.p, "bnb", r, out, err) == pipeline::kNoPlan);
  CHECK(err.str().rfind("no plan found (status node_limit)", 0) == 0);
  const schedule::Plan rec = schedule::read_plan_file(out);
  CHECK(rec.vehicles.empty());
  CHECK(rec.status == schedule::Status::NodeLimit);
  CHECK(rec.stats["plan_found"] == false);
  // A proven infeasibility and a failed call leave the file alone.
  std::filesystem::remove(out);
  r.status = schedule::Status::Infeasible;
  CHECK(pipeline::report_no_plan(f.p, "bnb", r, out, err) == pipeline::kInfeasible);
  r.call = schedule::CallStatus::Error;
  CHECK(pipeline::report_no_plan(f.p, "bnb", r, out, err) == pipeline::kBadInput);
  CHECK_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

TEST_CASE("pipeline: the words of the overriding options") {
  CHECK(pipeline::objective_or("minmax", mission::CostKind::Cumulative) == mission::CostKind::Minmax);
  CHECK(pipeline::objective_or("", mission::CostKind::Minmax) == mission::CostKind::Minmax);
  CHECK(pipeline::dot_or("assignment", mission::DotSemantics::Completion) == mission::DotSemantics::Assignment);
  CHECK(pipeline::dot_or("", mission::DotSemantics::Assignment) == mission::DotSemantics::Assignment);
  CHECK(pipeline::loiter_of("circle") == schedule::LoiterPattern::Circle);
  CHECK(pipeline::loiter_of("hexagon") == schedule::LoiterPattern::Hexagon);
  mission::Scenario s;
  s.travel = mission::TravelModel::Auto;
  pipeline::set_travel(s, "");
  CHECK(s.travel == mission::TravelModel::Auto);
  pipeline::set_travel(s, "dubins");
  CHECK(s.travel == mission::TravelModel::Dubins);
}
