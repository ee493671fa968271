// The verifier shares no code with the planners' term structure
// (schedule/src/verify_term.hpp). This file is built once with the real
// schedule library and once per broken structure module
// (SPAPLAN_STRUCTURE_MUTANT, see schedule/src/structure.cpp and
// tests/schedule/CMakeLists.txt): the verifier's object code is the same in
// all of them. Each case is solved by enumerate, whose timing
// (earliest_timing) reads the term through the structure module. With the
// real module every plan is accepted; with a broken one the planner still
// reports an optimal plan, and the verifier rejects exactly the cases that
// touch the broken rule.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "spaplan/testing/instances.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"

#ifndef SPAPLAN_STRUCTURE_MUTANT
#define SPAPLAN_STRUCTURE_MUTANT 0
#endif

using namespace spaplan;

namespace {

const char* kVehicles = R"([{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [0, 100], "speed": 10}])";
const char* kTasks = R"([{"id": "A", "position": [100, 0], "duration": 5},
                         {"id": "B", "position": [0, 200], "duration": 7}])";

struct Case {
  const char* spec;
  int rule;                // the mutant that breaks it (0: none)
  const char* rejection;   // part of the verifier's message then
};

// v1 reaches A at 10 (A: 10-15), v2 reaches B at 10.
const Case kCases[] = {
    {"A@v1 S B@v2", 1, "`S` at 1:6: B@v2 (atom 1) starts at 10 before A@v1 (atom 0) ends at 15"},
    {"A@v1 . B@v2 -[100,200]", 2, "B@v2 (atom 1) starts at 100, before 115 (100 s after the end of A@v1"},
    {"A@v1 . B@v2", 3, "`.` at 1:6: B@v2 (atom 1) starts at 10 before A@v1 (atom 0) ends at 15"},
    {"A@v1 || B@v2 _[50,200]", 0, ""},
    {"A@v1 ~ B@v2 -[20,200]", 2, "B@v2 (atom 1) starts at 20, before 30 (20 s after the start of A@v1 (atom 0) at 10)"},
};

}  // namespace

TEST_CASE("the verifier rejects the plans of a broken structure module, and only those") {
  INFO("structure module: " << (SPAPLAN_STRUCTURE_MUTANT == 0 ? "the real one" : "mutant")
                            << " " << SPAPLAN_STRUCTURE_MUTANT);
  int rejected = 0;
  for (const Case& c : kCases) {
    INFO("spec: " << c.spec);
    auto f = testing::make_instance(kVehicles, kTasks, c.spec);
    schedule::EnumeratePlanner planner;
    auto r = planner.solve(f.problem, {}, {});
    // The planner's own timing accepts its plan either way.
    REQUIRE(r.plan);
    REQUIRE(r.status == schedule::Status::Optimal);
    const auto errs = schedule::verify(f.problem, *r.plan);
    if (c.rule == SPAPLAN_STRUCTURE_MUTANT && c.rule != 0) {
      ++rejected;
      REQUIRE_FALSE(errs.empty());
      bool named = false;
      for (const auto& e : errs) named = named || e.find(c.rejection) != std::string::npos;
      INFO("first error: " << errs.front());
      CHECK(named);
    } else {
      INFO((errs.empty() ? std::string() : errs.front()));
      CHECK(errs.empty());
    }
  }
  // Every mutant breaks at least one case (else this test proves nothing).
  CHECK((rejected == 0) == (SPAPLAN_STRUCTURE_MUTANT == 0));
}
