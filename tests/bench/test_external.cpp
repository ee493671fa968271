// Plans made elsewhere: --external arguments, command substitution, the
// scoring of a foreign plan, external programs in a bench run, gap reports.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "spaplan/bench/external.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/enumerate.hpp"

using namespace spaplan;

TEST_CASE("external arguments: names, defaults, refusals") {
  auto e = bench::parse_externals({"mine=./h {scenario} {plan}", "./g {plan}", "X=1 ./f {plan}", "./k {plan}"},
                                  {"exact"});
  REQUIRE(e.size() == 4);
  CHECK(e[0].name == "mine");
  CHECK(e[0].command == "./h {scenario} {plan}");
  CHECK(e[1].name == "external");
  CHECK(e[1].command == "./g {plan}");
  CHECK(e[2].name == "X");  // a leading NAME= always names the column
  CHECK(e[3].name == "external2");
  CHECK_THROWS_AS(bench::parse_externals({"./h {scenario}"}, {}), std::invalid_argument);       // no {plan}
  CHECK_THROWS_AS(bench::parse_externals({"a= "}, {}), std::invalid_argument);                  // empty
  CHECK_THROWS_AS(bench::parse_externals({"exact=./h {plan}"}, {"exact"}), std::invalid_argument);  // a method's
  CHECK_THROWS_AS(bench::parse_externals({"a=x {plan}", "a=y {plan}"}, {}), std::invalid_argument);
}

TEST_CASE("commands: placeholders replaced, paths shell-quoted") {
  CHECK(bench::shell_quote("a b") == "'a b'");
  CHECK(bench::shell_quote("it's") == "'it'\\''s'");
  CHECK(bench::substitute("p {scenario} -o {plan} -t {time_limit} ${HOME} {x}", "/t/s.json", "/t/p q.json", 2.5) ==
        "p '/t/s.json' -o '/t/p q.json' -t 2.5 ${HOME} {x}");
}

namespace {

struct Solved {
  bench::Instance inst;
  mission::Mission mission;
  schedule::Problem problem;
  schedule::Plan plan;
  explicit Solved(bench::InstanceSpec spec)
      : inst(bench::make_instance(spec)), mission(inst.scenario),
        problem(schedule::bind(mission, inst.scenario.objective, inst.scenario.dot)) {
    auto r = schedule::EnumeratePlanner().solve(problem, {}, {});
    REQUIRE(r.plan);
    plan = *r.plan;
  }
};

bench::Row base_row(const std::string& method) {
  bench::Row r;
  r.instance = "i";
  r.method = method;
  return r;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = (std::filesystem::temp_directory_path() / name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  REQUIRE(f);
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
  return path;
}

}  // namespace

TEST_CASE("a foreign plan is scored only when it verifies, its claims ignored") {
  Solved s({"mixed", 2, 3, 1});
  REQUIRE(s.plan.optimal());
  auto ok = bench::score_plan(s.problem, s.plan, base_row("x"));
  CHECK(ok.violations.empty());
  CHECK(ok.row.status == "feasible");  // not the file's "optimal": that is a claim
  REQUIRE(ok.row.cost);
  CHECK(*ok.row.cost == s.plan.cost);
  CHECK_FALSE(ok.row.lower_bound);
  CHECK(ok.row.message.find("not counted") != std::string::npos);

  schedule::Plan lying = s.plan;
  lying.cost *= 0.5;
  auto bad = bench::score_plan(s.problem, lying, base_row("x"));
  CHECK(bad.row.status == "error");
  CHECK_FALSE(bad.row.cost);
  CHECK_FALSE(bad.row.gap);
  REQUIRE_FALSE(bad.violations.empty());
  CHECK(bad.row.message.rfind("plan fails verification", 0) == 0);
  CHECK(bad.row.message.find("cost: reported") != std::string::npos);

  schedule::Plan other = s.plan;
  other.objective = mission::CostKind::Minmax;
  CHECK(bench::score_plan(s.problem, other, base_row("x")).row.status == "error");
}

TEST_CASE("bench with externals: scored beside the methods, never a bound") {
  Solved s({"mixed", 2, 3, 1});
  const std::string good = write_temp("spaplan-test-external-good.json", schedule::write_plan_json(s.plan));
  schedule::Plan lying = s.plan;
  lying.cost *= 0.5;
  lying.lower_bound = lying.cost;  // a claim that would break the best bound if counted
  const std::string bad = write_temp("spaplan-test-external-bad.json", schedule::write_plan_json(lying));
  bench::BenchOptions o;
  o.methods = {"enumerate"};
  o.make = [](const std::string& m) -> std::unique_ptr<schedule::Planner> {
    if (m == "enumerate") return std::make_unique<schedule::EnumeratePlanner>();
    return nullptr;
  };
  o.externals = bench::parse_externals({"copy=cat {scenario} > /dev/null && cp " + bench::shell_quote(good) + " {plan}",
                                        "bad=cp " + bench::shell_quote(bad) + " {plan}", "none=true {plan}",
                                        "fails=echo nope >&2 && exit 7 # {plan}", "sleeps=sleep 20 # {plan}"},
                                       o.methods);
  o.time_limit = 0.2;
  o.grace = 0.2;
  auto sum = bench::run_bench({s.inst}, o);
  REQUIRE(sum.rows.size() == 6);
  CHECK(sum.bound_conflicts == 0);
  CHECK(sum.verify_failures == 0);
  CHECK(sum.outside_invalid == 1);
  const auto& r = sum.rows;
  CHECK(r[0].status == "optimal");
  CHECK(r[1].method == "copy");
  CHECK(r[1].status == "feasible");  // not proven by it, though its cost meets enumerate's optimum
  CHECK(r[1].message.rfind("an optimum: the verified cost meets the proven bound", 0) == 0);
  REQUIRE(r[1].gap);
  CHECK(*r[1].gap == 0);
  CHECK_FALSE(r[1].lower_bound);
  CHECK(r[2].status == "error");
  CHECK_FALSE(r[2].cost);
  CHECK(r[2].message.find("cost: reported") != std::string::npos);
  CHECK(r[3].message.rfind("the command wrote no plan file", 0) == 0);
  CHECK(r[4].message == "the command exited with code 7; stderr: nope");
  CHECK(r[5].status == "time_limit");
  CHECK(r[5].message.rfind("killed", 0) == 0);
  CHECK_FALSE(r[5].cost);
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST_CASE("gap reports: the best proven bound, or the user's") {
  Solved s({"mixed", 2, 3, 1});
  schedule::Plan lying = s.plan;
  lying.cost *= 0.5;
  bench::GapOptions o;
  o.bench.methods = {"enumerate"};
  o.bench.make = [](const std::string&) { return std::make_unique<schedule::EnumeratePlanner>(); };
  auto rep = bench::gap_report(s.inst, {{"a.json", s.plan}, {"b.json", lying}}, o);
  REQUIRE(rep.rows.size() == 3);
  CHECK_FALSE(rep.user_bound);
  CHECK(rep.bound == s.plan.cost);
  CHECK(rep.plans == std::vector<std::string>{"", "a.json", "b.json"});
  CHECK(rep.rows[1].method == "enumerate (a.json)");  // the bounding method has the name
  CHECK(rep.rows[1].status == "feasible");
  CHECK(rep.rows[1].message.rfind("an optimum", 0) == 0);
  CHECK(rep.rows[1].gap == 0.0);
  CHECK(rep.rows[2].status == "error");
  CHECK_FALSE(rep.rows[2].cost);
  CHECK(rep.summary.outside_invalid == 1);
  CHECK(bench::write_gap_markdown(rep).find("proven by enumerate") != std::string::npos);

  o.user_bound = s.plan.cost / 2;
  rep = bench::gap_report(s.inst, {{"a.json", s.plan}}, o);
  REQUIRE(rep.rows.size() == 1);
  CHECK(rep.rows[0].method == "enumerate");
  CHECK(rep.rows[0].status == "feasible");  // a bound not proven here proves no optimum
  CHECK(*rep.rows[0].gap == Approx(0.5));
  CHECK(bench::write_gap_markdown(rep).find("yours, not proven here") != std::string::npos);
}
