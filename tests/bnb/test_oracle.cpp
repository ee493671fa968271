// bnb against the exhaustive oracle on every scenario file enumerate can
// run, for both costs and both meanings of `.`.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "spaplan/bnb/planners.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

TEST_CASE("bnb proves enumerate's optimum on the scenarios") {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(SPAPLAN_SOURCE_DIR) / "scenarios";
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  int compared = 0;
  for (const auto& file : files) {
    std::unique_ptr<mission::Mission> m;
    try {
      m = std::make_unique<mission::Mission>(mission::read_scenario_file(file.string()));
    } catch (const std::exception&) {
      continue;  // not a scenario of this format
    }
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      for (auto dot : {mission::DotSemantics::Completion, mission::DotSemantics::Assignment}) {
        schedule::Problem p;
        try {
          p = schedule::bind(*m, cost, dot);
        } catch (const std::exception&) {
          continue;  // operators the solvers do not support yet
        }
        if (!(schedule::enumerate_candidates(p) <= schedule::EnumeratePlanner::kMaxCandidates)) continue;
        INFO(fmt::format("{} {} {}", file.string(), mission::to_string(cost), mission::to_string(dot)));
        schedule::EnumeratePlanner en;
        bnb::BnbPlanner bb;
        auto e = en.solve(p, {}, {});
        auto b = bb.solve(p, {}, {});
        REQUIRE(e.ok());
        if (e.status == schedule::Status::Infeasible) {
          CHECK(b.status == schedule::Status::Infeasible);
          continue;
        }
        REQUIRE(b.plan);
        CHECK(b.status == schedule::Status::Optimal);
        CHECK(std::abs(b.plan->cost - e.plan->cost) <= 1e-6 * std::max(1.0, e.plan->cost));
        CHECK(schedule::verify(p, *b.plan).empty());
        ++compared;
      }
    }
  }
  CHECK(compared >= 8);  // the paper's examples at least
}
