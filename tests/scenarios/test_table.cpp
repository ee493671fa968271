// Every row of expected_costs.csv: scenario, objective, dot, expected
// optimal cost. Each exact method that can run on the instance must prove
// exactly that optimum, and its plan must verify.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "spaplan/pipeline/registry.hpp"
#include "spaplan/pipeline/scenario.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {

struct Row {
  std::string scenario, objective, dot;
  double cost = 0;
  std::vector<std::string> methods;
};

std::vector<Row> read_table() {
  std::ifstream in(std::string(SPAPLAN_SOURCE_DIR) + "/tests/scenarios/expected_costs.csv");
  REQUIRE(in);
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    Row r;
    std::string cost, methods;
    std::getline(ss, r.scenario, ',');
    std::getline(ss, r.objective, ',');
    std::getline(ss, r.dot, ',');
    std::getline(ss, cost, ',');
    std::getline(ss, methods, ',');
    r.cost = std::stod(cost);
    std::stringstream ms(methods);
    for (std::string m; std::getline(ms, m, ' ');)
      if (!m.empty()) r.methods.push_back(m);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("scenario table: every exact method proves the expected optimum") {
  for (const auto& row : read_table()) {
    mission::Mission m(pipeline::load_scenario(std::string(SPAPLAN_SOURCE_DIR) + "/" + row.scenario));
    auto cost = row.objective == "minmax" ? mission::CostKind::Minmax : mission::CostKind::Cumulative;
    auto dot = row.dot == "assignment" ? mission::DotSemantics::Assignment : mission::DotSemantics::Completion;
    auto p = schedule::bind(m, cost, dot);
    for (const auto& method : row.methods) {
      INFO(fmt::format("{} {} {} --method {}", row.scenario, row.objective, row.dot, method));
      auto planner = pipeline::make_planner(method);
      REQUIRE(planner);
      auto r = planner->solve(p, {}, {});
      REQUIRE(r.plan);
      CHECK(r.status == schedule::Status::Optimal);
      CHECK(r.plan->cost == Approx(row.cost).epsilon(1e-6));
      CHECK(r.plan->lower_bound == Approx(row.cost).epsilon(1e-6));
      CHECK(schedule::verify(p, *r.plan).empty());
    }
  }
}
