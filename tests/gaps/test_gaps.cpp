// Optimality gaps on the committed instance set (scenarios/generated):
// every method of the registry runs on every instance through the bench
// runner; no heuristic beats the optimum enumerate proves, and every exact
// method proves it. Grows as methods are registered.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "spaplan/pipeline/registry.hpp"
#include "spaplan/pipeline/scenario.hpp"
#include "spaplan/bench/runner.hpp"

using namespace spaplan;

namespace {

// The methods that must prove optimality on these small instances: those
// whose specs say they are exact under the instance's `.`. Any other
// registered method is treated as a heuristic.
bool is_exact(const std::string& m, mission::DotSemantics dot) {
  const schedule::PlannerSpecs* s = pipeline::find_planner(m);
  return s && s->exact(dot);
}

std::vector<std::string> instance_files() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(SPAPLAN_SOURCE_DIR) / "scenarios" / "generated"))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("optimality gaps on scenarios/generated") {
  const auto methods = pipeline::planner_names();
  for (const char* required : {"enumerate", "greedy", "bnb"})
    REQUIRE(std::find(methods.begin(), methods.end(), required) != methods.end());
  const auto files = instance_files();
  REQUIRE(files.size() >= 10);

  bench::BenchOptions o;
  // enumerate first: its proven optimum is the reference.
  o.methods = {"enumerate"};
  for (const auto& m : methods)
    if (m != "enumerate") o.methods.push_back(m);
  o.make = [](const std::string& m) { return pipeline::make_planner(m); };
  o.time_limit = 60;  // generous: these solve in well under a second
  std::vector<std::string> reports;
  o.report = [&](const std::string& s) { reports.push_back(s); };

  for (const auto& f : files) {
    bench::BenchSummary sum;
    mission::Scenario scenario = pipeline::load_scenario(f);
    const mission::DotSemantics dot = scenario.dot;
    const auto rows = bench::run_instance(bench::make_instance(std::move(scenario)), o, sum);
    INFO(f);
    CHECK(sum.verify_failures == 0);
    CHECK(sum.bound_conflicts == 0);
    for (const auto& r : reports) UNSCOPED_INFO(r);
    reports.clear();
    REQUIRE(rows.size() == o.methods.size());
    REQUIRE(rows[0].method == "enumerate");
    REQUIRE(rows[0].status == "optimal");
    REQUIRE(rows[0].cost);
    const double opt = *rows[0].cost;
    for (const auto& r : rows) {
      INFO(fmt::format("{} on {}: status {}, cost {}, bound {}, {} ({:.3f} s)", r.method, r.instance, r.status,
                       r.cost ? fmt::format("{:.6f}", *r.cost) : "-",
                       r.lower_bound ? fmt::format("{:.6f}", *r.lower_bound) : "-", r.message, r.seconds));
      CHECK(r.cost);
      if (!r.cost) continue;  // (the status and message say why)
      CHECK(*r.cost >= opt - 1e-6);
      if (r.lower_bound) CHECK(*r.lower_bound <= opt + 1e-6);
      if (is_exact(r.method, dot)) {
        CHECK(r.status == "optimal");
        CHECK(r.gap.value_or(1) == Approx(0).margin(1e-9));
        CHECK(*r.cost == Approx(opt).epsilon(1e-9));
      } else if (r.status == "optimal") {
        CHECK(*r.cost == Approx(opt).epsilon(1e-9));  // a heuristic may only claim optimality when it holds
      }
    }
  }
}
