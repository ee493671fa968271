// Problem 3.6 of the paper as a property: the order checks of `verify`
// accept a schedule exactly when every observation of it (every
// linearization of its intervals) is a trace of the term.
#include <catch2/catch.hpp>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

#include "spaplan/testing/instances.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {

// A random fully parenthesised infix term over atoms T0@v1 ... (each task
// used once so the atom index is the task number).
std::string random_term(int& next, int depth) {
  if (depth == 0 || *rc::gen::inRange(0, 3) == 0) return "T" + std::to_string(next++) + "@v1";
  static const char* ops[] = {" + ", " || ", " . ", " S "};
  const char* op = ops[*rc::gen::inRange(0, 4)];
  int n = *rc::gen::inRange(2, 4);
  std::string out = "(";
  for (int i = 0; i < n; ++i) out += (i ? op : "") + random_term(next, depth - 1);
  return out + ")";
}

}  // namespace

TEST_CASE("order checks accept exactly when every observation is a trace") {
  rc::prop("observation equivalence", [] {
    int next = 0;
    std::string spec = random_term(next, 3);
    RC_PRE(next <= 7);
    std::string tasks = "[";
    for (int i = 0; i < next; ++i)
      tasks += (i ? "," : "") + std::string(R"({"id": "T)") + std::to_string(i) + R"(", "position": [0, 0]})";
    tasks += "]";
    auto f = testing::make_instance(R"([{"id": "v1", "position": [0, 0], "speed": 10}])", tasks, spec);
    // A random selection (sometimes not a valid resolution) and random
    // intervals with positive durations on a coarse grid, so that ties and
    // overlaps are frequent.
    schedule::Plan plan;
    plan.vehicles.push_back({"v1", 0, {}, {}});
    for (int a = 0; a < next; ++a) {
      if (*rc::gen::inRange(0, 5) == 0) continue;
      schedule::ScheduledObjective so;
      so.task = "T" + std::to_string(a);
      so.vehicle = "v1";
      so.atom = a;
      so.start = *rc::gen::inRange(0, 6);
      so.end = so.start + *rc::gen::inRange(1, 3);
      so.arrive = so.start;
      plan.vehicles[0].schedule.push_back(so);
    }
    bool order_ok = schedule::order_violations(f.problem, plan).empty();
    bool traces_ok = schedule::every_observation_is_trace(f.problem, plan);
    RC_ASSERT(order_ok == traces_ok);
  });
}
