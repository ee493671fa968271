// The critical removal of lns (lns/src/moves.cpp, docs/algorithms.md "Large
// neighbourhood search"): it takes out placed objectives only, at most q,
// the same ones for the same seed; from the chain that ends a vehicle's
// route late, so that over seeds the last objective of the vehicle that
// ends last is among them; and the greedy repair puts them back into a
// plan that schedule::earliest_timing times.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "lns_test_util.hpp"
#include "parts.hpp"
#include "spaplan/bench/generator.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"

using namespace spaplan;
using lns::detail::Removal;
using lns::detail::Solution;

namespace {

bool placed_in(const Solution& s, int atom) {
  for (const auto& r : s.seq)
    for (const auto& st : r)
      if (st.atom == atom) return true;
  return false;
}

}  // namespace

TEST_CASE("lns critical removal: the late chain and its neighbours, put back into a timed plan") {
  for (const char* family : {"parallel", "chain", "sync", "mixed"}) {
    auto in = testing::instance_from_scenario(bench::generate({family, 4, 24, 5}), mission::CostKind::Minmax);
    const schedule::Problem& p = in.problem;
    INFO(family);
    Solution s;
    REQUIRE(testing::greedy_solution(p, s));
    lns::detail::TermIndex ti(p.term, p.atom_count());
    lns::detail::Legs legs(p);
    // The objective that ends last, by the plan's timing.
    int last = -1;
    double latest = -1;
    for (std::size_t v = 0; v < s.seq.size(); ++v) {
      if (s.seq[v].empty()) continue;
      const auto& st = s.seq[v].back();
      const double e = s.start[static_cast<std::size_t>(st.atom)] + legs.choice(st.atom, static_cast<int>(v), st.option).duration;
      if (e > latest) latest = e, last = st.atom;
    }
    REQUIRE(last >= 0);
    const std::vector<double> rank = lns::detail::global_order(s, ti);
    int with_last = 0, timed = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const int q = 2 + static_cast<int>(seed % 7);
      Solution a = s, b = s;
      lns::detail::Rng ra(seed), rb(seed);
      const auto out = lns::detail::remove_atoms(Removal::Critical, q, a, ti, legs, ra);
      const auto again = lns::detail::remove_atoms(Removal::Critical, q, b, ti, legs, rb);
      CHECK(out == again);
      REQUIRE(!out.empty());
      CHECK(static_cast<int>(out.size()) <= q);
      auto sorted = out;
      std::sort(sorted.begin(), sorted.end());
      CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
      for (int x : out) {
        CHECK(placed_in(s, x));
        CHECK_FALSE(placed_in(a, x));
        CHECK(a.selected[static_cast<std::size_t>(x)]);  // still selected: to be inserted again
      }
      with_last += std::find(out.begin(), out.end(), last) != out.end();
      if (!lns::detail::insert_atoms(p, out, a, ti, legs, rank, nullptr, false)) continue;
      for (int x : out) CHECK(placed_in(a, x));
      timed += schedule::earliest_timing(p, schedule::Assignment{a.seq}).feasible;
    }
    CHECK(with_last > 0);
    CHECK(timed > 0);
  }
}

// The waits estimate follows a delay to the objectives on other vehicles
// that wait for the freed one. B (v2) waits for A through `.`; A is freed
// from v3. Appended to v1 after X it adds least to v1's route, but ends
// late and delays B, so v2; before X it delays nothing and ends v1 only a
// little later. Travel and task time alone cannot tell the two apart by B.
TEST_CASE("lns insertion: the waits estimate counts the delay of what waits on another vehicle") {
  auto in = testing::make_instance(
      R"([{"id": "v1", "position": [0, 0], "speed": 10},
          {"id": "v2", "position": [2000, 0], "speed": 10},
          {"id": "v3", "position": [1000, 0], "speed": 10}])",
      R"([{"id": "A", "position": [100, 0], "duration": 10},
          {"id": "B", "position": [2000, 0], "duration": 800},
          {"id": "X", "position": [0, 0], "duration": 500}])",
      "A . B@v2 || X@v1", mission::CostKind::Minmax);
  const schedule::Problem& p = in.problem;
  lns::detail::TermIndex ti(p.term, p.atom_count());
  lns::detail::Legs legs(p);
  const int a = 0, b = 1, x = 2;
  Solution s;
  s.seq = {{{x, 0}}, {{b, 0}}, {{a, 0}}};
  s.selected = {1, 1, 1};
  const auto t = schedule::earliest_timing(p, schedule::Assignment{s.seq});
  REQUIRE(t.feasible);
  CHECK(t.cost == Approx(900));  // A ends at 100 on v3, B runs from 100 to 900
  s.cost = t.cost;
  s.start = t.start;
  const std::vector<double> rank = lns::detail::global_order(s, ti);
  s.seq[2].clear();  // A freed
  auto repaired = [&](bool waits) {
    Solution c = s;
    REQUIRE(lns::detail::insert_atoms(p, {a}, c, ti, legs, rank, nullptr, waits));
    const auto timed = schedule::earliest_timing(p, schedule::Assignment{c.seq});
    REQUIRE(timed.feasible);
    return std::make_pair(c.seq[0], timed.cost);
  };
  const auto [with, with_cost] = repaired(true);
  REQUIRE(with.size() == 2);
  CHECK(with[0].atom == a);           // before X: A ends at 20
  CHECK(with_cost == Approx(820));    // B from 20 to 820, X from 30 to 530
  const auto [plain, plain_cost] = repaired(false);
  REQUIRE(plain.size() == 2);
  CHECK(plain[1].atom == a);          // after X: A ends at 520
  CHECK(plain_cost == Approx(1320));  // B from 520 to 1320
}

namespace {

// Every pair's order and must-end-before, by the pair table and by the
// paths: the first pair where they differ ("" when none).
std::string differ(const schedule::Problem& p) {
  const lns::detail::TermIndex table(p.term, p.atom_count()), paths(p.term, p.atom_count(), false);
  for (int x = 0; x < p.atom_count(); ++x)
    for (int y = 0; y < p.atom_count(); ++y) {
      bool same = table.order(x, y) == paths.order(x, y) && table.before(x, y) == paths.before(x, y);
      for (bool completion : {false, true})
        same = same && table.must_end_before(x, y, completion) == paths.must_end_before(x, y, completion);
      if (!same) return std::to_string(x) + ", " + std::to_string(y);
    }
  return "";
}

}  // namespace

// TermIndex answers order questions from a table of every pair filled once
// (lns/src/parts.cpp); the walk down the two atoms' paths is the reference.
TEST_CASE("lns term index: the pair table agrees with the paths") {
  rc::prop("random terms with + || . S ~ and windows", [] {
    const auto r = *testing::gen_random_spec(12, *rc::gen::arbitrary<bool>());
    RC_LOG() << r.spec << "\n";
    const testing::Instance in =
        testing::make_instance(r.vehicles, r.tasks, r.spec, mission::CostKind::Minmax, mission::DotSemantics::Completion);
    RC_ASSERT(differ(in.problem) == "");
  });
  for (const char* family : {"parallel", "chain", "sync", "mixed"}) {
    INFO(family);
    const auto in = testing::instance_from_scenario(bench::generate({family, 4, 40, 3}), mission::CostKind::Minmax);
    CHECK(differ(in.problem) == "");
  }
}
