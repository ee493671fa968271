// The Cbc backend on small textbook MILPs.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <random>
#include <tuple>
#include <utility>

#include "spaplan/solvers/milp.hpp"

using namespace spaplan::solvers;

namespace {

struct Knapsack {
  std::vector<double> value, weight;
  double capacity = 0;
};

// max value . x  s.t.  weight . x <= capacity, as a minimization.
MilpModel knapsack_model(const Knapsack& k) {
  MilpModel m;
  std::vector<Term> row;
  for (std::size_t i = 0; i < k.value.size(); ++i) {
    int x = m.add_binary(-k.value[i], "x" + std::to_string(i));
    row.push_back({x, k.weight[i]});
  }
  m.add_row(row, -kInf, k.capacity, "capacity");
  return m;
}

double brute_force(const Knapsack& k) {
  const std::size_t n = k.value.size();
  double best = 0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    double v = 0, w = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (mask & (1u << i)) {
        v += k.value[i];
        w += k.weight[i];
      }
    if (w <= k.capacity) best = std::max(best, v);
  }
  return best;
}

Knapsack random_knapsack(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(1, 60);
  Knapsack k;
  double total = 0;
  for (int i = 0; i < n; ++i) {
    k.value.push_back(d(rng));
    k.weight.push_back(d(rng));
    total += k.weight.back();
  }
  k.capacity = std::floor(total / 2);
  return k;
}

// Strongly correlated values (value = weight + 10): the LP bound is weak
// and branch and bound needs many nodes.
Knapsack correlated_knapsack(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(20, 100);
  Knapsack k;
  double total = 0;
  for (int i = 0; i < n; ++i) {
    k.weight.push_back(d(rng));
    k.value.push_back(k.weight.back() + 10);
    total += k.weight.back();
  }
  k.capacity = std::floor(total / 2) + 0.5;
  return k;
}

// Cornuejols-Dawande market split: equality rows with slacks whose sum is
// minimized. Branch and bound struggles with it for a long time.
MilpModel market_split(unsigned seed, int rows, int cols, std::vector<double>* start) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 99);
  MilpModel m;
  std::vector<int> x;
  for (int j = 0; j < cols; ++j) x.push_back(m.add_binary(0, "x" + std::to_string(j)));
  start->assign(cols, 0.0);
  for (int i = 0; i < rows; ++i) {
    std::vector<Term> row;
    double sum = 0;
    for (int j = 0; j < cols; ++j) {
      double a = d(rng);
      row.push_back({x[j], a});
      sum += a;
    }
    const double rhs = std::floor(sum / 2);
    int sp = m.add_continuous(0, kInf, 1, "s+" + std::to_string(i));
    int sm = m.add_continuous(0, kInf, 1, "s-" + std::to_string(i));
    row.push_back({sp, 1});
    row.push_back({sm, -1});
    m.add_row(row, rhs, rhs);
    start->push_back(rhs);  // s+ = rhs with x = 0
    start->push_back(0);
  }
  return m;
}

// Captures what is written to the process's stdout while f runs.
template <class F>
std::string capture_stdout(F f) {
  std::fflush(stdout);
  FILE* tmp = std::tmpfile();
  const int saved = dup(1);
  dup2(fileno(tmp), 1);
  f();
  std::fflush(stdout);
  dup2(saved, 1);
  close(saved);
  std::rewind(tmp);
  std::string out;
  char buf[512];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, tmp)) > 0) out.append(buf, n);
  std::fclose(tmp);
  return out;
}

}  // namespace

TEST_CASE("cbc solves a knapsack to optimality") {
  for (unsigned seed : {1u, 2u, 3u}) {
    Knapsack k = random_knapsack(seed, 14);
    MilpModel m = knapsack_model(k);
    auto r = make_cbc_solver()->solve(m, {});
    INFO("seed " << seed);
    REQUIRE(r.ok);
    CHECK(r.status == SolveStatus::Optimal);
    CHECK(r.objective == Approx(-brute_force(k)));
    CHECK(r.bound == Approx(r.objective));
    REQUIRE(r.solution.size() == k.value.size());
    CHECK(m.max_violation(r.solution) < 1e-6);
  }
}

TEST_CASE("cbc uses a given starting solution and keeps the objective offset") {
  Knapsack k{{15, 10, 9, 5}, {1, 5, 3, 4}, 8};
  MilpModel m = knapsack_model(k);
  m.set_objective_offset(100);
  m.set_initial_solution({1, 1, 0, 0});  // value 25, feasible
  auto r = make_cbc_solver()->solve(m, {});
  REQUIRE(r.ok);
  CHECK(r.start_accepted);
  CHECK(r.status == SolveStatus::Optimal);
  CHECK(r.objective == Approx(100 - 29));
}

TEST_CASE("cbc returns an optimal start it cannot beat, proven") {
  // The start is the optimum: with it as the cutoff Cbc finds nothing
  // better, and the start comes back as the proven optimum.
  for (unsigned seed : {1u, 2u, 3u}) {
    Knapsack k = random_knapsack(seed, 12);
    MilpModel plain = knapsack_model(k);
    auto opt = make_cbc_solver()->solve(plain, {});
    REQUIRE(opt.status == SolveStatus::Optimal);
    MilpModel m = knapsack_model(k);
    m.set_objective_offset(7);
    m.set_initial_solution(opt.solution);
    auto r = make_cbc_solver()->solve(m, {});
    INFO("seed " << seed);
    REQUIRE(r.ok);
    CHECK(r.start_accepted);
    CHECK(r.status == SolveStatus::Optimal);
    CHECK(r.objective == Approx(opt.objective + 7));
    CHECK(r.bound == Approx(r.objective));
    REQUIRE(r.solution.size() == opt.solution.size());
    CHECK(m.max_violation(r.solution) < 1e-9);
  }
}

TEST_CASE("cbc ignores an infeasible starting solution") {
  Knapsack k{{15, 10, 9, 5}, {1, 5, 3, 4}, 8};
  MilpModel m = knapsack_model(k);
  m.set_initial_solution({1, 1, 1, 1});  // over capacity
  std::vector<std::string> lines;
  MilpOptions o;
  o.log = [&](const std::string& l) { lines.push_back(l); };
  auto r = make_cbc_solver()->solve(m, o);
  CHECK_FALSE(r.start_accepted);
  CHECK(r.status == SolveStatus::Optimal);
  CHECK(r.objective == Approx(-29));
  CHECK_FALSE(lines.empty());
}

TEST_CASE("cbc proves infeasibility") {
  SECTION("integer infeasible, LP feasible") {
    MilpModel m;
    int x = m.add_binary(1), y = m.add_binary(1);
    m.add_row({{x, 2}, {y, 2}}, 1, 1);  // 2x + 2y = 1
    auto r = make_cbc_solver()->solve(m, {});
    REQUIRE(r.ok);
    CHECK(r.status == SolveStatus::Infeasible);
    CHECK(r.solution.empty());
  }
  SECTION("LP infeasible") {
    MilpModel m;
    int x = m.add_variable({0, 10, true, 1, "x"});
    int y = m.add_continuous(0, 10, 1, "y");
    m.add_row({{x, 1}, {y, 1}}, 25, kInf);
    auto r = make_cbc_solver()->solve(m, {});
    REQUIRE(r.ok);
    CHECK(r.status == SolveStatus::Infeasible);
  }
}

TEST_CASE("cbc stops at the time limit with the best solution and a bound") {
  std::vector<double> start;
  MilpModel m = market_split(7, 4, 34, &start);
  m.set_initial_solution(start);
  MilpOptions o;
  o.time_limit = 0.5;
  auto r = make_cbc_solver()->solve(m, o);
  REQUIRE(r.ok);
  CHECK(r.status == SolveStatus::TimeLimit);
  REQUIRE_FALSE(r.solution.empty());
  CHECK(m.max_violation(r.solution) < 1e-6);
  CHECK(r.objective <= m.objective_value(start) + 1e-9);
  CHECK(r.bound <= r.objective + 1e-9);
  CHECK(r.bound >= 0 - 1e-9);
}

TEST_CASE("cbc stops when the caller asks it to") {
  std::vector<double> start;
  MilpModel m = market_split(7, 4, 34, &start);
  m.set_initial_solution(start);
  MilpOptions o;
  o.stop_requested = [] { return true; };
  o.time_limit = 30;  // a safety net only: the request stops it at the first node
  auto r = make_cbc_solver()->solve(m, o);
  REQUIRE(r.ok);
  CHECK(r.status == SolveStatus::Interrupted);
  CHECK_FALSE(r.solution.empty());
}

TEST_CASE("cbc stops at the node limit") {
  std::vector<double> start;
  MilpModel m = market_split(7, 4, 34, &start);
  m.set_initial_solution(start);
  MilpOptions o;
  o.node_limit = 50;
  o.time_limit = 30;
  auto r = make_cbc_solver()->solve(m, o);
  REQUIRE(r.ok);
  CHECK(r.status == SolveStatus::NodeLimit);
  CHECK_FALSE(r.solution.empty());
  CHECK(r.nodes <= 60);
}

TEST_CASE("cbc is quiet by default and logs to the sink when given one") {
  Knapsack k = random_knapsack(4, 12);
  MilpModel m = knapsack_model(k);
  std::string out = capture_stdout([&] { make_cbc_solver()->solve(m, {}); });
  CHECK(out.empty());
  std::vector<std::string> lines;
  MilpOptions o;
  o.log = [&](const std::string& l) { lines.push_back(l); };
  out = capture_stdout([&] { make_cbc_solver()->solve(m, o); });
  CHECK_FALSE(lines.empty());
}

TEST_CASE("the model reports its violations") {
  MilpModel m;
  int x = m.add_binary(1, "x");
  int y = m.add_continuous(0, 5, 0, "y");
  m.add_row({{x, 1}, {y, 1}}, -kInf, 3, "cap");
  CHECK(m.max_violation(std::vector<double>{1, 2}) == 0);
  CHECK(m.max_violation(std::vector<double>{0.5, 0}) == Approx(0.5));
  CHECK(m.describe_violation(std::vector<double>{1, 4}, 1e-9).find("cap") != std::string::npos);
}

TEST_CASE("cbc holds a valid start as its incumbent, read back from cbc") {
  // Regression (issue 10, item 5): the start used to be only a cutoff, Cbc
  // logged "best objective 1e+50" and start_accepted meant our own check.
  Knapsack k{{15, 10, 9, 5}, {1, 5, 3, 4}, 8};
  MilpModel m = knapsack_model(k);
  m.set_objective_offset(100);
  m.set_initial_solution({1, 1, 0, 0});  // value 25; the optimum is 29
  std::vector<std::string> lines;
  MilpOptions o;
  o.log = [&](const std::string& l) { lines.push_back(l); };
  auto r = make_cbc_solver()->solve(m, o);
  REQUIRE(r.ok);
  CHECK(r.start_valid);
  CHECK(r.start_accepted);
  CHECK(r.cbc_start_objective == Approx(100 - 25));
  CHECK(r.start_improved);
  CHECK(r.status == SolveStatus::Optimal);
  CHECK(r.objective == Approx(100 - 29));
  for (const std::string& l : lines) {
    INFO(l);
    CHECK(l.find("1e+50") == std::string::npos);
  }
}

TEST_CASE("cbc keeps a start it cannot beat and says it was not improved") {
  for (unsigned seed : {1u, 2u}) {
    Knapsack k = random_knapsack(seed, 12);
    auto opt = make_cbc_solver()->solve(knapsack_model(k), {});
    REQUIRE(opt.status == SolveStatus::Optimal);
    MilpModel m = knapsack_model(k);
    m.set_initial_solution(opt.solution);
    auto r = make_cbc_solver()->solve(m, {});
    INFO("seed " << seed);
    CHECK(r.start_accepted);
    CHECK(r.cbc_start_objective == Approx(opt.objective));
    CHECK_FALSE(r.start_improved);
    CHECK(r.status == SolveStatus::Optimal);
    CHECK(r.objective == Approx(opt.objective));
  }
}

TEST_CASE("an invalid start is neither valid nor accepted") {
  Knapsack k{{15, 10, 9, 5}, {1, 5, 3, 4}, 8};
  MilpModel m = knapsack_model(k);
  m.set_initial_solution({1, 1, 1, 1});
  auto r = make_cbc_solver()->solve(m, {});
  CHECK_FALSE(r.start_valid);
  CHECK_FALSE(r.start_accepted);
  CHECK_FALSE(r.start_improved);
}

TEST_CASE("cbc stopped at any point claims nothing it did not prove") {
  // The stop request fires at its k-th poll: Cbc's events and Clp's simplex
  // iterations poll it, so some k stop an LP midway (the root LP among
  // them), others the search between nodes. Whatever the point, the status
  // is never infeasible, an optimum is the true one, and the bound never
  // exceeds the optimum. Deterministic: Cbc polls in the same order.
  for (unsigned seed : {5u, 6u}) {
    const Knapsack k = correlated_knapsack(seed, 30);
    auto truth = make_cbc_solver()->solve(knapsack_model(k), {});
    REQUIRE(truth.status == SolveStatus::Optimal);
    int total = 0;
    MilpOptions count;
    count.stop_requested = [&] { return ++total < 0; };
    count.in_process = true;  // the polls counted here, not in a child
    make_cbc_solver()->solve(knapsack_model(k), count);
    for (bool with_start : {false, true}) {
      MilpModel m = knapsack_model(k);
      std::vector<double> start(k.value.size(), 0.0);  // nothing packed: feasible, value 0
      if (with_start) m.set_initial_solution(start);
      int seen_lp_stop = 0;
      for (int at = 1, prev = 1; at <= total + 1; std::tie(at, prev) = std::make_pair(at + prev, at)) {
        int calls = 0;
        MilpOptions o;
        o.stop_requested = [&] { return ++calls >= at; };
        o.in_process = true;
        auto r = make_cbc_solver()->solve(m, o);
        INFO("seed " << seed << ", start " << with_start << ", stop at poll " << at << " of " << total << ": "
                     << to_string(r.status) << ", " << r.message);
        REQUIRE(r.ok);
        seen_lp_stop += r.message.find("LP") != std::string::npos;
        CHECK(r.status != SolveStatus::Infeasible);
        CHECK(r.status != SolveStatus::Error);
        CHECK(r.bound <= truth.objective + 1e-6);
        if (r.status == SolveStatus::Optimal) CHECK(r.objective == Approx(truth.objective));
        if (!r.solution.empty()) {
          CHECK(m.max_violation(r.solution) <= 1e-6);
          CHECK(r.bound <= r.objective + 1e-9);
        }
        if (with_start) {
          REQUIRE_FALSE(r.solution.empty());
          CHECK(r.objective <= 0 + 1e-9);
        }
      }
      CHECK(seen_lp_stop > 0);  // the LP paths were exercised
    }
  }
}

TEST_CASE("cbc with a deadline already passed returns the start and claims nothing") {
  std::vector<double> start;
  MilpModel m = market_split(7, 4, 34, &start);
  m.set_initial_solution(start);
  MilpOptions o;
  o.time_limit = 0;
  auto r = make_cbc_solver()->solve(m, o);
  REQUIRE(r.ok);
  CHECK(r.status == SolveStatus::TimeLimit);
  CHECK(r.solution == start);
  CHECK(r.bound == -kInf);
}
