// The child process that holds Cbc's hard deadline (solvers/src/child.cpp):
// what the parent keeps when the child outlives the deadline or is asked to
// stop, and the message framing.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <string>
#include <vector>

#include "child.hpp"
#include "result_pack.hpp"

using namespace spaplan::solvers::detail;

namespace {

std::vector<Message> got;
void keep(const Message& m) { got.push_back(m); }

}  // namespace

TEST_CASE("child: every message arrives whole and in order") {
  got.clear();
  auto work = [](Channel& ch) {
    ch.send(1, "first");
    ch.send(2, std::string(300000, 'x'));  // more than a pipe holds at once
    ch.send(3, Packer().num(2.5).i64(-7).str("s").nums({1, 2, 3}).bytes());
  };
  const ChildRun run = run_in_child(work, keep, Clock::now() + std::chrono::seconds(60), nullptr, {});
  REQUIRE(run.started);
  CHECK(run.exited);
  CHECK_FALSE(run.killed);
  REQUIRE(got.size() == 3);
  CHECK(got[0].type == 1);
  CHECK(got[0].bytes == "first");
  CHECK(got[1].bytes.size() == 300000);
  Unpacker u(got[2].bytes);
  CHECK(u.num() == 2.5);
  CHECK(u.i64() == -7);
  CHECK(u.str() == "s");
  CHECK(u.nums() == std::vector<double>{1, 2, 3});
  CHECK(u.ok());
  CHECK_FALSE((u.num(), u.ok()));  // reading past the end is flagged, not undefined
}

TEST_CASE("child: past the deadline it is killed and what it sent is kept") {
  got.clear();
  auto work = [](Channel& ch) {
    ch.send(7, "incumbent");
    for (;;) ::pause();  // a solver that never polls its stop again
  };
  const ChildRun run =
      run_in_child(work, keep, Clock::now() + std::chrono::milliseconds(200), nullptr, std::chrono::seconds(0));
  REQUIRE(run.started);
  CHECK(run.killed);
  CHECK_FALSE(run.exited);
  REQUIRE(got.size() == 1);
  CHECK(got[0].bytes == "incumbent");
}

TEST_CASE("child: a stop request reaches the child, which answers by itself") {
  got.clear();
  auto work = [](Channel& ch) {
    while (!ch.stop_asked()) ::usleep(1000);
    ch.send(5, "stopped");
  };
  int polls = 0;
  auto stop = [&polls] { return ++polls > 3; };
  const ChildRun run =
      run_in_child(work, keep, Clock::now() + std::chrono::seconds(60), stop, std::chrono::seconds(30));
  REQUIRE(run.started);
  CHECK(run.stop_seen);
  CHECK(run.exited);
  CHECK_FALSE(run.killed);
  REQUIRE(got.size() == 1);
  CHECK(got[0].bytes == "stopped");
}

TEST_CASE("child: a MilpResult comes back field for field") {
  spaplan::solvers::MilpResult r;
  r.ok = true;
  r.message = "a message";
  r.status = spaplan::solvers::SolveStatus::TimeLimit;
  r.objective = 12.5;
  r.bound = -3.25;
  r.solution = {1, 0, 2.5};
  r.start_valid = true;
  r.start_accepted = false;
  r.start_improved = true;
  r.cbc_start_objective = 99;
  r.row_duals = {0.5};
  r.nodes = 42;
  r.seconds = 0.125;
  const auto back = unpack_result(pack_result(r));
  REQUIRE(back);
  CHECK(back->ok == r.ok);
  CHECK(back->message == r.message);
  CHECK(back->status == r.status);
  CHECK(back->objective == r.objective);
  CHECK(back->bound == r.bound);
  CHECK(back->solution == r.solution);
  CHECK(back->start_valid == r.start_valid);
  CHECK(back->start_accepted == r.start_accepted);
  CHECK(back->start_improved == r.start_improved);
  CHECK(back->cbc_start_objective == r.cbc_start_objective);
  CHECK(back->row_duals == r.row_duals);
  CHECK(back->nodes == r.nodes);
  CHECK(back->seconds == r.seconds);
  // A cut-off message (the child killed while it wrote) is no result.
  const std::string bytes = pack_result(r);
  CHECK_FALSE(unpack_result(bytes.substr(0, bytes.size() / 2)));
}
