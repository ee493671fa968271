// The runner: lists, shards, CSV, gaps, verification of every plan.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <thread>

#include "spaplan/bench/convergence.hpp"
#include "spaplan/bench/runner.hpp"
#include "spaplan/schedule/enumerate.hpp"

using namespace spaplan;

TEST_CASE("integer lists with ranges") {
  CHECK(bench::parse_int_list("1,2,5-8", "x") == std::vector<long long>{1, 2, 5, 6, 7, 8});
  CHECK(bench::parse_int_list(" 3 , 4 ", "x") == std::vector<long long>{3, 4});
  CHECK(bench::parse_int_list("-2", "x") == std::vector<long long>{-2});
  CHECK_THROWS_AS(bench::parse_int_list("", "x"), std::invalid_argument);
  CHECK_THROWS_AS(bench::parse_int_list("1,a", "x"), std::invalid_argument);
  CHECK_THROWS_AS(bench::parse_int_list("5-3", "x"), std::invalid_argument);
  CHECK(bench::parse_word_list("greedy, bnb,,milp") == std::vector<std::string>{"greedy", "bnb", "milp"});
}

TEST_CASE("shard specs: I/N") {
  auto s = bench::parse_shard("2/5");
  CHECK(s.index == 2);
  CHECK(s.count == 5);
  for (const char* bad : {"0/3", "4/3", "1/0", "3", "a/b", "1/3/4", ""})
    CHECK_THROWS_AS(bench::parse_shard(bad), std::invalid_argument);
}

TEST_CASE("shards partition the instances") {
  const auto all = bench::grid({"mixed", "sync"}, {2, 3}, {4, 6, 8}, {1, 2, 3});
  REQUIRE(all.size() == 36);
  CHECK(all.front() == bench::InstanceSpec{"mixed", 2, 4, 1});
  CHECK(all[1] == bench::InstanceSpec{"mixed", 2, 4, 2});
  for (int n = 1; n <= 8; ++n) {
    std::multiset<std::string> seen;
    for (int i = 1; i <= n; ++i) {
      const auto part = bench::shard_slice(all, {i, n});
      // Slices are balanced and keep the order of the full list.
      CHECK(part.size() >= all.size() / n);
      CHECK(part.size() <= all.size() / n + 1);
      for (std::size_t k = 1; k < part.size(); ++k)
        CHECK(std::find(all.begin(), all.end(), part[k - 1]) < std::find(all.begin(), all.end(), part[k]));
      for (const auto& s : part) seen.insert(s.name());
    }
    CHECK(seen.size() == all.size());  // union = full set
    for (const auto& s : all) CHECK(seen.count(s.name()) == 1);  // disjoint
  }
}

TEST_CASE("CSV columns, quoting and round trip") {
  CHECK(bench::csv_header() ==
        "instance,family,vehicles,tasks,seed,objectives,method,status,cost,lower_bound,gap,seconds,nodes,message\n");
  bench::Row r;
  r.instance = "mixed-v2-t4-s1";
  r.family = "mixed";
  r.vehicles = 2;
  r.tasks = 4;
  r.seed = 1;
  r.objectives = 7;
  r.method = "bnb";
  r.status = "optimal";
  r.cost = 1234.5678;
  r.lower_bound = 1200.0;
  r.gap = 0.0277;
  r.seconds = 0.25;
  r.nodes = 42;
  r.message = "a, \"quoted\"\nnote";
  const std::string line = bench::csv_row(r);
  CHECK(line ==
        "mixed-v2-t4-s1,mixed,2,4,1,7,bnb,optimal,1234.568,1200.000,0.027700,0.2500,42,\"a, \"\"quoted\"\" note\"\n");
  bench::Row e = r;
  e.method = "enumerate";
  e.status = "error";
  e.cost.reset();
  e.lower_bound.reset();
  e.gap.reset();
  e.nodes.reset();
  e.message = "too large";
  CHECK(bench::csv_row(e) == "mixed-v2-t4-s1,mixed,2,4,1,7,enumerate,error,,,,0.2500,,too large\n");
  // Concatenated shards (headers repeated) read back.
  const std::string text = bench::write_csv({r}) + bench::write_csv({e});
  auto rows = bench::read_csv(text);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].message == "a, \"quoted\" note");
  CHECK(rows[0].cost == Approx(1234.568));
  CHECK(rows[0].nodes == 42);
  CHECK_FALSE(rows[1].cost);
  CHECK(rows[1].status == "error");
  CHECK(bench::write_csv(rows, false) == bench::csv_row(rows[0]) + bench::csv_row(rows[1]));
  CHECK_THROWS_AS(bench::read_csv("a,b\n"), std::invalid_argument);
}

namespace {

// Test planners around enumerate: an honest one, one whose plans lie about
// their cost (fail verification), one that throws, one that claims a bound
// it cannot have.
struct Wrap : schedule::Planner {
  enum Mode { Honest, Lying, Throwing, Overbound, Crashing, Hanging, Anytime } mode;
  explicit Wrap(Mode m) : mode(m) {}
  schedule::PlannerSpecs specs() const override {
    schedule::PlannerSpecs s;
    s.name = "wrap";
    return s;
  }
  schedule::SolveResult solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                              const schedule::Termination& s) override {
    if (mode == Throwing) throw std::runtime_error("boom");
    if (mode == Crashing) std::abort();
    if (mode == Hanging) std::this_thread::sleep_for(std::chrono::seconds(30));  // ignores `s`
    auto r = schedule::EnumeratePlanner().solve(p, o, s);
    if (mode == Lying && r.plan) r.plan->cost *= 0.5;
    if (mode == Anytime && r.plan) {
      // An anytime method's stats: its new best plans by round and by time.
      r.plan->stats["trajectory"] = {{0, 2 * r.plan->cost}, {7, 1.005 * r.plan->cost}, {9, r.plan->cost}};
      r.plan->stats["trajectory_seconds"] = {0.125, 0.25, 0.5};
    }
    if (mode == Overbound && r.plan) {
      // Stopped without a plan, claiming a bound above the optimum.
      r.status = schedule::Status::TimeLimit;
      r.lower_bound = r.plan->cost * 2;
      r.plan.reset();
    }
    return r;
  }
};

bench::PlannerFactory factory() {
  return [](const std::string& m) -> std::unique_ptr<schedule::Planner> {
    if (m == "enumerate") return std::make_unique<schedule::EnumeratePlanner>();
    if (m == "honest") return std::make_unique<Wrap>(Wrap::Honest);
    if (m == "lying") return std::make_unique<Wrap>(Wrap::Lying);
    if (m == "throwing") return std::make_unique<Wrap>(Wrap::Throwing);
    if (m == "overbound") return std::make_unique<Wrap>(Wrap::Overbound);
    if (m == "crashing") return std::make_unique<Wrap>(Wrap::Crashing);
    if (m == "hanging") return std::make_unique<Wrap>(Wrap::Hanging);
    if (m == "anytime") return std::make_unique<Wrap>(Wrap::Anytime);
    return nullptr;
  };
}

std::vector<bench::Instance> small_instances() {
  std::vector<bench::Instance> out;
  for (const auto& s : bench::grid({"mixed", "chain"}, {2}, {3, 4}, {1, 2})) out.push_back(bench::make_instance(s));
  return out;
}

}  // namespace

TEST_CASE("run_bench: rows, gaps, verification, errors") {
  bench::BenchOptions o;
  o.methods = {"enumerate", "honest", "lying", "throwing"};
  o.make = factory();
  std::vector<std::string> reports;
  o.report = [&](const std::string& s) { reports.push_back(s); };
  std::vector<std::string> progress;
  o.progress = [&](std::size_t i, std::size_t n, const std::string& inst, const std::string& m) {
    progress.push_back(fmt::format("[{}/{}] {} {}", i, n, inst, m));
  };
  const auto instances = small_instances();
  auto sum = bench::run_bench(instances, o);
  REQUIRE(sum.rows.size() == instances.size() * 4);
  CHECK(progress.size() == sum.rows.size());
  CHECK(progress.front() == "[1/32] mixed-v2-t3-s1 enumerate");
  CHECK(progress.back() == "[32/32] chain-v2-t4-s2 throwing");
  CHECK(sum.verify_failures == static_cast<int>(instances.size()));
  CHECK(sum.bound_conflicts == 0);
  CHECK_FALSE(sum.interrupted);
  CHECK(reports.size() == instances.size());
  for (const auto& r : sum.rows) {
    INFO(r.instance << " " << r.method);
    CHECK(r.objectives > 0);
    if (r.method == "enumerate" || r.method == "honest") {
      CHECK(r.status == "optimal");
      REQUIRE(r.gap);
      CHECK(*r.gap == Approx(0).margin(1e-12));
      CHECK(r.nodes);  // enumerate's candidates
    } else {
      CHECK(r.status == "error");
      CHECK_FALSE(r.cost);
      CHECK_FALSE(r.gap);
    }
    if (r.method == "lying") CHECK(r.message.rfind("plan fails verification", 0) == 0);
    if (r.method == "throwing") CHECK(r.message == "boom");
  }
  const std::string md = bench::write_markdown(sum.rows, o.methods);
  CHECK(md.find("| enumerate |") != std::string::npos);
  CHECK(md.find("mixed-v2-t3-s1") != std::string::npos);
  o.methods = {"enumerate", "nope"};
  CHECK_THROWS_AS(bench::run_bench(instances, o), std::invalid_argument);
}

TEST_CASE("run_bench: a bound above a verified cost is a conflict") {
  bench::BenchOptions o;
  o.methods = {"enumerate", "overbound"};
  o.make = factory();
  int reports = 0;
  o.report = [&](const std::string&) { ++reports; };
  auto sum = bench::run_bench({bench::make_instance({"mixed", 2, 3, 1})}, o);
  CHECK(sum.bound_conflicts == 1);
  CHECK(reports == 1);
}

TEST_CASE("sharded runs give the rows of the unsharded run") {
  bench::BenchOptions o;
  o.methods = {"enumerate", "honest"};
  o.make = factory();
  const auto instances = small_instances();
  auto strip = [](std::vector<bench::Row> rows) {
    std::vector<std::string> out;
    for (auto& r : rows) {
      r.seconds = 0;
      out.push_back(bench::csv_row(r));
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto full = strip(bench::run_bench(instances, o).rows);
  std::vector<bench::Row> merged;
  for (int i = 1; i <= 3; ++i) {
    auto part = bench::run_bench(bench::shard_slice(instances, {i, 3}), o).rows;
    merged.insert(merged.end(), part.begin(), part.end());
  }
  CHECK(strip(merged) == full);
}

TEST_CASE("a raised stop flag ends the sweep with whole instances only") {
  std::atomic<bool> stop{false};
  bench::BenchOptions o;
  o.methods = {"enumerate", "honest"};
  o.make = factory();
  o.stop = &stop;
  o.progress = [&](std::size_t i, std::size_t, const std::string&, const std::string&) {
    if (i == 4) stop = true;  // during the second instance
  };
  auto sum = bench::run_bench(small_instances(), o);
  CHECK(sum.interrupted);
  CHECK(sum.rows.size() == 2);  // the first instance, complete
}

TEST_CASE("isolated solves: a crash is an error row, a hang is killed") {
  bench::BenchOptions o;
  o.methods = {"crashing", "hanging", "enumerate", "lying"};
  o.make = factory();
  o.time_limit = 0.1;
  o.grace = 0.5;
  std::vector<std::string> reports;
  o.report = [&](const std::string& s) { reports.push_back(s); };
  REQUIRE(o.isolate);
  auto sum = bench::run_bench({bench::make_instance({"mixed", 2, 3, 1})}, o);
  REQUIRE(sum.rows.size() == 4);
  CHECK(sum.crashes == 1);
  CHECK(sum.verify_failures == 1);
  CHECK(sum.rows[0].status == "error");
  CHECK(sum.rows[0].message.rfind("crashed: signal 6", 0) == 0);
  CHECK(sum.rows[1].status == "time_limit");
  CHECK(sum.rows[1].message.rfind("killed", 0) == 0);
  CHECK(sum.rows[1].seconds < 5);
  CHECK(sum.rows[2].status == "optimal");
  REQUIRE(sum.rows[2].cost);
  REQUIRE(sum.rows[2].gap);
  CHECK(*sum.rows[2].gap == 0);  // full precision through the pipe
  CHECK(sum.rows[3].status == "error");
  REQUIRE(reports.size() == 3);
  CHECK(reports[0].rfind("CRASHED", 0) == 0);
  CHECK(reports[1].rfind("KILLED", 0) == 0);
  CHECK(reports[2].rfind("VERIFICATION FAILED", 0) == 0);
  // In process, the same enumerate row (but for its time).
  o.isolate = false;
  o.methods = {"enumerate"};
  auto here = bench::run_bench({bench::make_instance({"mixed", 2, 3, 1})}, o);
  REQUIRE(here.rows.size() == 1);
  here.rows[0].seconds = sum.rows[2].seconds;
  CHECK(bench::csv_row(here.rows[0]) == bench::csv_row(sum.rows[2]));
}

TEST_CASE("run_bench: an anytime method's trajectory, in and out of process, and its convergence tables") {
  for (bool isolate : {false, true}) {
    bench::BenchOptions o;
    o.methods = {"enumerate", "anytime"};
    o.make = factory();
    o.isolate = isolate;
    auto sum = bench::run_bench({bench::make_instance({"chain", 2, 3, 1})}, o);
    REQUIRE(sum.rows.size() == 2);
    INFO("isolate " << isolate);
    CHECK(sum.rows[0].trajectory.empty());
    const auto& r = sum.rows[1];
    REQUIRE(r.cost);
    REQUIRE(r.trajectory.size() == 3);
    CHECK(r.trajectory[0].first == 0.125);
    CHECK(r.trajectory[0].second == Approx(2 * *r.cost));
    CHECK(r.trajectory[2].second == Approx(*r.cost));
    // Within 1% of the final plan from the second entry on.
    CHECK(bench::seconds_to_within(r, 0.01) == 0.25);
    CHECK_FALSE(bench::seconds_to_within(sum.rows[0], 0.01));
    const std::string csv = bench::write_convergence_csv(sum.rows);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 4);  // header and three entries
    CHECK_THAT(csv, Catch::StartsWith("instance,family,method,seconds,cost\nchain-v2-t3-s1,chain,anytime,0.1250,"));
    CHECK_THAT(bench::write_convergence_markdown(sum.rows), Catch::Contains("| chain-v2-t3-s1 | anytime |"));
    const auto lines = bench::chart_lines(sum.rows, "chain");
    REQUIRE(lines.size() == 1);
    CHECK(lines[0].reference == Approx(*r.cost));
    CHECK(bench::chart_lines(sum.rows, "sync").empty());
    // The CSV stays as it was: no trajectory column.
    CHECK(bench::read_csv(bench::write_csv(sum.rows)).size() == 2);
  }
}
