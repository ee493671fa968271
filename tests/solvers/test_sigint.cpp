// A SIGINT that arrives while Clp or Cbc runs in this process reaches the
// caller's handler. Clp's initialSolve puts a handler of its own in place for
// the length of the solve (it only ends its own iterations) and then the
// caller's back, so a Ctrl-C met there used to be lost: `exact` ran on after
// it (solvers/src/sigint_hold.hpp). The signal is raised from inside the
// solve, through the stop request that the solver polls, so the test does
// not depend on timing.
#include <catch2/catch.hpp>

#include <atomic>
#include <csignal>
#include <random>
#include <string>

#include "spaplan/solvers/milp.hpp"

using namespace spaplan::solvers;

namespace {

std::atomic<bool> got_sigint{false};
extern "C" void on_sigint(int) { got_sigint = true; }

// The caller's handler, for the length of one test.
struct CallerHandler {
  CallerHandler() {
    got_sigint = false;
    old = std::signal(SIGINT, on_sigint);
  }
  ~CallerHandler() { std::signal(SIGINT, old); }
  void (*old)(int);
};

// A dense random LP that takes the dual simplex many iterations.
MilpModel dense_lp(int rows, int cols, bool integer) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(1, 10);
  MilpModel m;
  for (int j = 0; j < cols; ++j)
    integer ? m.add_binary(-u(rng), "x" + std::to_string(j)) : m.add_continuous(0, 1, -u(rng), "x" + std::to_string(j));
  for (int i = 0; i < rows; ++i) {
    std::vector<Term> row;
    for (int j = 0; j < cols; ++j) row.push_back({j, u(rng)});
    m.add_row(row, -kInf, 5.0 * cols / 2, "r" + std::to_string(i));
  }
  return m;
}

// A stop request that raises SIGINT at its k-th call and never asks itself.
StopRequest raise_at(int k, int& calls) {
  return [k, &calls] {
    if (++calls == k) std::raise(SIGINT);
    return false;
  };
}

}  // namespace

TEST_CASE("a SIGINT during Clp's LP reaches the caller's handler and stops the LP") {
  CallerHandler h;
  int calls = 0;
  MilpOptions o;
  o.stop_requested = raise_at(1, calls);  // at the first simplex iteration's event
  const MilpResult r = make_clp_solver()->solve(dense_lp(60, 120, false), o);
  CHECK(got_sigint);  // delivered when the solve returned
  REQUIRE(r.ok);
  CHECK(r.status == SolveStatus::Interrupted);
  CHECK(calls >= 1);
}

TEST_CASE("an LP without a SIGINT is solved as before") {
  CallerHandler h;
  MilpOptions o;
  o.stop_requested = [] { return false; };
  const MilpResult r = make_clp_solver()->solve(dense_lp(60, 120, false), o);
  CHECK_FALSE(got_sigint);
  REQUIRE(r.ok);
  CHECK(r.status == SolveStatus::Optimal);
}

TEST_CASE("a SIGINT during Cbc in this process reaches the caller's handler and stops Cbc") {
  for (int k : {1, 3, 10, 40}) {
    INFO("SIGINT at the stop request's call " << k);
    CallerHandler h;
    int calls = 0;
    MilpOptions o;
    o.in_process = true;
    o.stop_requested = raise_at(k, calls);
    const MilpResult r = make_cbc_solver()->solve(dense_lp(20, 40, true), o);
    REQUIRE(calls >= k);  // (the request was polled that often: the signal was raised)
    CHECK(got_sigint);
    REQUIRE(r.ok);
    CHECK(r.status == SolveStatus::Interrupted);
  }
}
